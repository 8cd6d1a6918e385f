// NumericRange: the check and the text of one interval agree at its ends.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cmgp/common/NumericRange.h"

namespace cmgp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

TEST(NumericRange, ClosedEndsAreIncluded) {
    const NumericRange range{0.0, 1.0};
    EXPECT_TRUE(range.contains(0.0));
    EXPECT_TRUE(range.contains(1.0));
    EXPECT_FALSE(range.contains(-1e-12));
    EXPECT_FALSE(range.contains(1.0 + 1e-12));
    EXPECT_FALSE(range.contains(std::nan("")));
    EXPECT_EQ(range.text(), "[0, 1]");
}

TEST(NumericRange, OpenAndInfiniteEndsAreExcluded) {
    const NumericRange positive{0.0, kInfinity, /*lowOpen=*/true};
    EXPECT_FALSE(positive.contains(0.0));
    EXPECT_TRUE(positive.contains(1e-300));
    EXPECT_FALSE(positive.contains(kInfinity));
    EXPECT_EQ(positive.text(), "(0, inf)");

    const NumericRange everything{};
    EXPECT_TRUE(everything.contains(-1e308));
    EXPECT_FALSE(everything.contains(-kInfinity));
    EXPECT_FALSE(everything.contains(kInfinity));
    EXPECT_EQ(everything.text(), "(-inf, inf)");
    EXPECT_EQ((NumericRange{0.0, kInfinity}).text(), "[0, inf)");
}

TEST(NumericRange, TextShowsIntegerBoundsInFull) {
    EXPECT_EQ((NumericRange{0.0, 4294967295.0}).text(), "[0, 4294967295]");
    EXPECT_EQ((NumericRange{1e-7, 1.9e-3}).text(), "[1e-07, 0.0019]");
}

}  // namespace
}  // namespace cmgp
