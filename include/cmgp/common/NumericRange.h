#pragma once

/// \file
/// \brief The interval a numeric parameter must lie in: one definition gives both the check and the
/// text that help and error messages print.

#include <limits>
#include <sstream>
#include <string>

namespace cmgp {

/// [low, high], or (low, high] when lowOpen; infinite ends are open.
struct NumericRange {
    double low{-std::numeric_limits<double>::infinity()};  ///< lower end
    double high{std::numeric_limits<double>::infinity()};  ///< upper end (included when finite)
    bool lowOpen{false};                                     ///< whether `low` itself is excluded

    /// NaN never lies inside.
    bool contains(double value) const {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        const bool aboveLow = lowOpen || low == -kInfinity ? value > low : value >= low;
        const bool belowHigh = high == kInfinity ? value < high : value <= high;
        return aboveLow && belowHigh;
    }

    /// "[0, 1]", "(0, inf)", "[0, inf)", "(-inf, inf)".
    std::string text() const {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        // Enough digits for any 32-bit integer bound, few enough that 0.1 prints as 0.1.
        constexpr int kTextDigits = 12;
        std::ostringstream out;
        out.precision(kTextDigits);
        out << (lowOpen || low == -kInfinity ? "(" : "[");
        if (low == -kInfinity) {
            out << "-inf";
        } else {
            out << low;
        }
        out << ", ";
        if (high == kInfinity) {
            out << "inf)";
        } else {
            out << high << "]";
        }
        return out.str();
    }
};

}  // namespace cmgp
