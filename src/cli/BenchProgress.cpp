#include "BenchProgress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace cmgp::cli {

namespace {

constexpr int kBarWidth = 24;  // characters between the brackets
constexpr long long kSecondsPerMinute = 60;
constexpr long long kSecondsPerHour = 3600;
// Erases the terminal line the cursor is on and returns to its start (ANSI "erase in line").
const char* const kClearLine = "\r\033[K";

}  // namespace

std::string formatDuration(double seconds) {
    const auto total = static_cast<long long>(std::ceil(std::max(0.0, seconds)));
    std::ostringstream out;
    if (total < kSecondsPerMinute) {
        out << total << " s";
    } else if (total < kSecondsPerHour) {
        out << total / kSecondsPerMinute << " min " << total % kSecondsPerMinute << " s";
    } else {
        out << total / kSecondsPerHour << " h " << (total % kSecondsPerHour) / kSecondsPerMinute << " min";
    }
    return out.str();
}

BenchProgress::Mode BenchProgress::modeFor(bool quiet) {
    if (quiet) return Mode::kQuiet;
    return ::isatty(STDERR_FILENO) == 1 ? Mode::kBar : Mode::kLines;
}

BenchProgress::BenchProgress(Mode mode, std::uint64_t totalRuns, double timeLimit, unsigned jobs)
    : mode_(mode), totalRuns_(totalRuns), timeLimit_(timeLimit), jobs_(std::max(1u, jobs)) {
    redraw();
}

void BenchProgress::runFinished(bool solved, bool valid) {
    ++done_;
    solved_ += solved ? 1 : 0;
    valid_ += valid ? 1 : 0;
    redraw();
}

std::string BenchProgress::barText() const {
    const auto filled = totalRuns_ == 0 ? kBarWidth : static_cast<int>(kBarWidth * done_ / totalRuns_);
    std::ostringstream out;
    out << "[" << std::string(static_cast<std::size_t>(filled), '#')
        << std::string(static_cast<std::size_t>(kBarWidth - filled), '-') << "] " << done_ << "/" << totalRuns_
        << " runs, " << solved_ << " solved, " << valid_ << " valid";
    if (done_ < totalRuns_) {
        // The pace so far predicts the rest; before the first run ends, the time limit bounds it.
        const double remaining = static_cast<double>(totalRuns_ - done_);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double left = done_ > 0 ? elapsed / static_cast<double>(done_) * remaining : timeLimit_ * remaining / jobs_;
        out << ", about " << formatDuration(left) << " left";
    }
    return out.str();
}

void BenchProgress::print(const std::string& line) {
    if (mode_ == Mode::kQuiet) return;
    if (mode_ == Mode::kBar) std::cerr << kClearLine;
    std::cerr << line << "\n";
    drawn_ = false;
    redraw();
}

void BenchProgress::redraw() {
    if (mode_ != Mode::kBar) return;
    std::cerr << kClearLine << "cmgp: bench " << barText() << std::flush;
    drawn_ = true;
}

void BenchProgress::finish() {
    if (mode_ == Mode::kBar && drawn_) std::cerr << kClearLine << std::flush;
    drawn_ = false;
}

}  // namespace cmgp::cli
