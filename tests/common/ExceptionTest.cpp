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

TEST(SingleLine, CapsQuotedTextAt200BytesAndSaysHowMuchIsLeftOut) {
    // A 10 MB name in quotes keeps its first 200 bytes and "… (9999800 more bytes)"; the text
    // around the quotes is kept whole.
    const std::string name(10'000'000, 'n');
    EXPECT_EQ(singleLine("p.yaml: name: \"" + name + "\" is too long"),
              "p.yaml: name: \"" + std::string(200, 'n') + "\u2026 (9999800 more bytes)\" is too long");
    const std::string digits(400, '9');
    EXPECT_EQ(singleLine("--seed: \"" + digits + "\" is not an integer"),
              "--seed: \"" + std::string(200, '9') + "\u2026 (200 more bytes)\" is not an integer");
    const std::string short200(200, 's');
    EXPECT_EQ(singleLine("\"" + short200 + "\""), "\"" + short200 + "\"");
}

TEST(SingleLine, CutsNeverSplitAUtf8Character) {
    // 199 ASCII bytes then a two-byte e-acute: the cut at 200 would split it, so it falls at 199.
    const std::string quoted = std::string(199, 'a') + "\xc3\xa9" + std::string(10, 'b');
    EXPECT_EQ(singleLine("\"" + quoted + "\""), "\"" + std::string(199, 'a') + "\u2026 (12 more bytes)\"");
}

TEST(SingleLine, CapsTheWholeLineAt2000Bytes) {
    const std::string line = singleLine(std::string(5000, 'x'));
    EXPECT_EQ(line, std::string(2000, 'x') + "\u2026 (3000 more bytes)");
    EXPECT_EQ(singleLine(line), line);
}

TEST(SingleLine, CappingTwiceChangesNothing) {
    const std::string once = singleLine("a: \"" + std::string(1000, 'q') + "\": b");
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
