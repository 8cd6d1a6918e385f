#pragma once

// Runs the runs of `cmgp bench` in worker processes, at most N at once: each run gets a fresh
// process (a copy of the parent), so it seeds OMPL's random number generator with its own seed and
// draws the same numbers however many runs go in parallel and whichever finishes first.

#include <ompl/tools/benchmark/Benchmark.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cmgp::cli {

/// What one run sends back from its worker process.
struct RunRecord {
    ompl::tools::Benchmark::RunProperties properties;  ///< the run's columns
    ompl::tools::Benchmark::RunProgressData progress;  ///< its progress samples (may be empty)
    std::vector<std::string> progressNames;            ///< the planner's progress property names
    ompl::tools::Benchmark::RunProperties common;      ///< the planner's and the space's parameters
    std::string setupInfo;                             ///< the Benchmark's setup information
    double seconds{0.0};                               ///< [s] the Benchmark's duration of the run
    std::string warning;                               ///< e.g. why no plan could be built, or empty
};

/// The outcome of one worker: its record, or why it has none.
struct WorkerOutcome {
    std::optional<RunRecord> record;
    std::string failure;  ///< e.g. "killed by signal 9", when there is no record
};

/**
 * Runs `work(i)` for i = 0 .. count - 1, each in a worker process forked from this one, at most
 * `jobs` at once, started in the order of i. In this process, calls `done(i, outcome)` as each
 * worker ends (in the order they end) and `idle()` about once a second while waiting. An exception
 * `work` throws ends its worker with a failure naming it. Standard output and error are flushed
 * before each fork; the workers share standard error.
 * @throws cmgp::Exception when a pipe or a process cannot be created
 */
void runInWorkers(std::size_t count, unsigned jobs, const std::function<RunRecord(std::size_t)>& work,
                  const std::function<void(std::size_t, const WorkerOutcome&)>& done, const std::function<void()>& idle);

}  // namespace cmgp::cli
