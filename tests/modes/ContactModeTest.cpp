#include "cmgp/modes/ContactMode.h"

#include <gtest/gtest.h>

#include <string>

#include "cmgp/common/Exception.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

const ContactState kAllStates[] = {ContactState::kFixed, ContactState::kSeparate, ContactState::kRightSlide,
                                   ContactState::kLeftSlide};

TEST(ContactMode, LettersAndNamesFollowThePlanFormat) {
    EXPECT_EQ(contactStateLetter(ContactState::kFixed), 'f');
    EXPECT_EQ(contactStateLetter(ContactState::kSeparate), 's');
    EXPECT_EQ(contactStateLetter(ContactState::kRightSlide), 'r');
    EXPECT_EQ(contactStateLetter(ContactState::kLeftSlide), 'l');
    EXPECT_STREQ(contactStateName(ContactState::kFixed), "fixed");
    EXPECT_STREQ(contactStateName(ContactState::kSeparate), "separate");
    EXPECT_STREQ(contactStateName(ContactState::kRightSlide), "right-slide");
    EXPECT_STREQ(contactStateName(ContactState::kLeftSlide), "left-slide");
}

TEST(ContactMode, LetterAndNameConversionsRoundTrip) {
    for (ContactState s : kAllStates) {
        EXPECT_EQ(contactStateFromLetter(contactStateLetter(s)), s);
        EXPECT_EQ(contactStateFromName(contactStateName(s)), s);
    }
}

TEST(ContactMode, OnlySeparateIsNotContacting) {
    EXPECT_TRUE(isContacting(ContactState::kFixed));
    EXPECT_TRUE(isContacting(ContactState::kRightSlide));
    EXPECT_TRUE(isContacting(ContactState::kLeftSlide));
    EXPECT_FALSE(isContacting(ContactState::kSeparate));
}

TEST(ContactMode, UnknownLetterThrows) {
    CMGP_EXPECT_THROW_WITH(contactStateFromLetter('x'), "unknown contact-mode letter 'x'");
    CMGP_EXPECT_THROW_WITH(contactStateFromLetter('F'), "expected f, s, r or l");
    EXPECT_THROW(contactStateFromLetter(' '), Exception);
}

TEST(ContactMode, UnknownNameThrows) {
    CMGP_EXPECT_THROW_WITH(contactStateFromName("sticking"), "unknown contact mode \"sticking\"");
    CMGP_EXPECT_THROW_WITH(contactStateFromName("Fixed"), "\"right-slide\"");
    CMGP_EXPECT_THROW_WITH(contactStateFromName(""), "unknown contact mode");
}

TEST(ContactMode, FromStringAndToStringRoundTrip) {
    const ContactMode mode = ContactMode::fromString("fsrl");
    ASSERT_EQ(mode.size(), 4u);
    EXPECT_EQ(mode[0], ContactState::kFixed);
    EXPECT_EQ(mode[1], ContactState::kSeparate);
    EXPECT_EQ(mode[2], ContactState::kRightSlide);
    EXPECT_EQ(mode[3], ContactState::kLeftSlide);
    EXPECT_EQ(mode.toString(), "fsrl");
    EXPECT_EQ(ContactMode(mode.states()), mode);
}

TEST(ContactMode, FromStringRejectsUnknownLetters) {
    CMGP_EXPECT_THROW_WITH(ContactMode::fromString("fsx"), "'x'");
    CMGP_EXPECT_THROW_WITH(ContactMode::fromString("f s"), "' '");
}

TEST(ContactMode, EmptyModeIsAllSeparate) {
    const ContactMode empty;
    EXPECT_TRUE(empty.empty());
    EXPECT_EQ(empty.toString(), "");
    EXPECT_TRUE(empty.allSeparate());
    EXPECT_EQ(ContactMode::fromString(""), empty);
}

TEST(ContactMode, AllSeparateNeedsEveryContactSeparate) {
    EXPECT_TRUE(ContactMode::fromString("sss").allSeparate());
    EXPECT_FALSE(ContactMode::fromString("ssf").allSeparate());
    EXPECT_FALSE(ContactMode::fromString("r").allSeparate());
}

TEST(ContactMode, ComparisonsFollowLetters) {
    EXPECT_EQ(ContactMode::fromString("fr"), ContactMode::fromString("fr"));
    EXPECT_NE(ContactMode::fromString("fr"), ContactMode::fromString("fl"));
    EXPECT_NE(ContactMode::fromString("f"), ContactMode::fromString("ff"));
    // Ordering is that of the letter strings: "ff" < "fs" < "ll" < "rr" < "ss".
    EXPECT_LT(ContactMode::fromString("ff"), ContactMode::fromString("fs"));
    EXPECT_LT(ContactMode::fromString("fs"), ContactMode::fromString("ll"));
    EXPECT_LT(ContactMode::fromString("ll"), ContactMode::fromString("rr"));
    EXPECT_LT(ContactMode::fromString("rr"), ContactMode::fromString("ss"));
    EXPECT_FALSE(ContactMode::fromString("ss") < ContactMode::fromString("ss"));
}

TEST(ContactMode, StatesAreMutableThroughIndex) {
    ContactMode mode = ContactMode::fromString("ff");
    mode[1] = ContactState::kLeftSlide;
    EXPECT_EQ(mode.toString(), "fl");
}

}  // namespace
}  // namespace cmgp
