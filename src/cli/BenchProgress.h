#pragma once

// What `cmgp bench` tells the user while it runs: on a terminal a live progress bar on standard
// error (runs done, solved and valid so far, time left) with each configuration's summary line
// printed above it; elsewhere (a log file, a pipe) only the summary lines; nothing when quiet.

#include <chrono>
#include <cstdint>
#include <string>

namespace cmgp::cli {

class BenchProgress {
public:
    enum class Mode { kBar, kLines, kQuiet };

    /// kBar when standard error is a terminal, else kLines; kQuiet when `quiet`.
    static Mode modeFor(bool quiet);

    /// @param totalRuns runs of this process; @param timeLimit [s] per run; @param jobs runs at once
    BenchProgress(Mode mode, std::uint64_t totalRuns, double timeLimit, unsigned jobs);

    /// Counts a finished run (`valid`: its plan passes `cmgp check`) and redraws the bar.
    void runFinished(bool solved, bool valid);
    /// Prints a line (a summary, a warning) above the bar, or alone without one; not when quiet.
    void print(const std::string& line);
    /// Redraws the bar (the time left counts down between runs).
    void redraw();
    /// Removes the bar.
    void finish();

    /// "[#####-----] 12/40 runs, 9 solved, 7 valid, about 2 min 10 s left" for the counts so far.
    std::string barText() const;

private:
    Mode mode_;
    std::uint64_t totalRuns_;
    double timeLimit_;
    unsigned jobs_;
    std::uint64_t done_{0};
    std::uint64_t solved_{0};
    std::uint64_t valid_{0};
    std::chrono::steady_clock::time_point start_{std::chrono::steady_clock::now()};
    bool drawn_{false};
};

/// "42 s", "3 min 5 s", "2 h 10 min" for a duration in seconds (rounded up to whole seconds).
std::string formatDuration(double seconds);

}  // namespace cmgp::cli
