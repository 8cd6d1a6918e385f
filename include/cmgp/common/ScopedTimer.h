#pragma once

/// \file
/// \brief Wall time of a scope added to a total that another thread may read while it runs.

#include <atomic>
#include <chrono>

namespace cmgp {

/// Adds the wall time from construction to destruction to an atomic total [s], which must outlive
/// the timer.
class ScopedTimer {
public:
    /// Starts timing.
    explicit ScopedTimer(std::atomic<double>& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
    ~ScopedTimer() {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        double current = total_.load();
        while (!total_.compare_exchange_weak(current, current + elapsed)) {
        }
    }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    std::atomic<double>& total_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace cmgp
