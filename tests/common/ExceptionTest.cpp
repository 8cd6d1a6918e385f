#include "cmgp/common/Exception.h"

#include <gtest/gtest.h>

#include <string>

namespace cmgp {
namespace {

TEST(SingleLine, EscapesEveryControlCharacter) {
    EXPECT_EQ(singleLine("a\nb\rc\td"), "a\\nb\\rc\\td");
    EXPECT_EQ(singleLine(std::string("\x00\x01\x1f\x7f", 4)), "\\x00\\x01\\x1f\\x7f");
    EXPECT_EQ(singleLine("\x1b[31mred"), "\\x1b[31mred");
}

TEST(SingleLine, KeepsPrintableTextAndUtf8) {
    const std::string text = "steps[0].pose: expected [x, y, theta], got \"\\n\" (\xc3\xa9)";
    EXPECT_EQ(singleLine(text), text);
    EXPECT_EQ(singleLine(""), "");
}

TEST(SingleLine, IsIdempotent) {
    const std::string once = singleLine("two\nlines\x01");
    EXPECT_EQ(singleLine(once), once);
}

TEST(Exception, MessageIsOneLine) {
    const Exception error("p.yaml: \"a\nb\": unknown key");
    EXPECT_STREQ(error.what(), "p.yaml: \"a\\nb\": unknown key");
    try {
        CMGP_THROW_UNLESS(false, "line one\nline " << 2);
        FAIL() << "CMGP_THROW_UNLESS did not throw";
    } catch (const Exception& thrown) {
        EXPECT_STREQ(thrown.what(), "line one\\nline 2");
    }
}

}  // namespace
}  // namespace cmgp
