#pragma once

// The options of `cmgp bench`, from a benchmark file (`--file BENCH.yaml`, format `cmgp-bench/1`)
// and the command line, which overrides the file.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "BenchConfiguration.h"

namespace cmgp::cli {

/// Which slice of the (problem, configuration, run) matrix this process runs: cells i with i mod count == index.
struct Shard {
    std::uint64_t index{0};  ///< 0-based (K - 1)
    std::uint64_t count{1};  ///< N
};

inline constexpr std::uint64_t kDefaultRuns = 10;
/// At most this many runs per configuration and problem: the run matrix is held in memory.
inline constexpr std::uint64_t kMaxRuns = 1000000;
/// At most this many runs at once (worker processes).
inline constexpr std::uint64_t kMaxJobs = 1024;
inline constexpr double kDefaultTimeLimit = 30.0;  // [s] per run
inline const char* const kDefaultLog = "cmgp-bench.log";

/// Everything a benchmark needs to run.
struct BenchOptions {
    std::vector<std::string> problems;  ///< problem files; empty: the default directory
    std::uint64_t runs{kDefaultRuns};
    double timeLimit{kDefaultTimeLimit};  ///< [s] per run
    BenchSettings settings;               ///< --set and --max-iterations
    std::vector<PlannerConfiguration> configurations;  ///< empty: the default planners
    std::optional<std::uint64_t> seed;
    unsigned jobs{1};
    std::string log{kDefaultLog};
    Shard shard;
};

/**
 * Reads a benchmark file into `options` (the command line is applied after). Keys: `format:
 * cmgp-bench/1` (required), `problems` (paths relative to the file), `runs`, `time_limit`,
 * `max_iterations`, `seed`, `jobs`, `log` (relative to the file), `set` (a map KEY: VALUE for every
 * planner) and `planners` (a list of {name, planner, set}, name defaulting to planner).
 * @throws UsageError "<file>: <field>: <what is wrong>" (one line)
 */
void readBenchFile(const std::string& path, BenchOptions& options);

}  // namespace cmgp::cli
