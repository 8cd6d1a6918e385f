#include "cmgp/modes/ContactMode.h"

#include <algorithm>

#include "cmgp/common/Exception.h"

namespace cmgp {

char contactStateLetter(ContactState state) {
    switch (state) {
        case ContactState::kFixed:
            return 'f';
        case ContactState::kSeparate:
            return 's';
        case ContactState::kRightSlide:
            return 'r';
        case ContactState::kLeftSlide:
            return 'l';
    }
    return '?';
}

const char* contactStateName(ContactState state) {
    switch (state) {
        case ContactState::kFixed:
            return "fixed";
        case ContactState::kSeparate:
            return "separate";
        case ContactState::kRightSlide:
            return "right-slide";
        case ContactState::kLeftSlide:
            return "left-slide";
    }
    return "?";
}

ContactState contactStateFromLetter(char letter) {
    switch (letter) {
        case 'f':
            return ContactState::kFixed;
        case 's':
            return ContactState::kSeparate;
        case 'r':
            return ContactState::kRightSlide;
        case 'l':
            return ContactState::kLeftSlide;
        default:
            throw Exception(std::string("unknown contact-mode letter '") + letter + "' (expected f, s, r or l)");
    }
}

ContactState contactStateFromName(const std::string& name) {
    for (ContactState s :
         {ContactState::kFixed, ContactState::kSeparate, ContactState::kRightSlide, ContactState::kLeftSlide}) {
        if (name == contactStateName(s)) return s;
    }
    throw Exception("unknown contact mode \"" + name +
                    "\" (expected \"fixed\", \"separate\", \"right-slide\" or \"left-slide\")");
}

bool isContacting(ContactState state) { return state != ContactState::kSeparate; }

ContactMode ContactMode::fromString(const std::string& letters) {
    std::vector<ContactState> states;
    states.reserve(letters.size());
    for (char c : letters) states.push_back(contactStateFromLetter(c));
    return ContactMode(std::move(states));
}

std::string ContactMode::toString() const {
    std::string letters;
    letters.reserve(states_.size());
    for (ContactState s : states_) letters.push_back(contactStateLetter(s));
    return letters;
}

bool ContactMode::allSeparate() const {
    return std::all_of(states_.begin(), states_.end(), [](ContactState s) { return s == ContactState::kSeparate; });
}

}  // namespace cmgp
