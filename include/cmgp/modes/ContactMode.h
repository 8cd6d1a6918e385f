#pragma once

/**
 * \file
 * \brief Contact states and contact modes, with their one-letter and JSON names.
 *
 * For a contact with inward normal n and tangent t = (n_y, -n_x), and v_n, v_t the normal and
 * tangential velocity of the object's material point (docs/mechanics.md 1.3):
 * fixed (f): v_n = 0, v_t = 0; separate (s): v_n > 0; right-slide (r): v_n = 0, v_t > 0;
 * left-slide (l): v_n = 0, v_t < 0. A mode holds one state per contact, in contact-detector order.
 */

#include <string>
#include <vector>

namespace cmgp {

/// The state of one contact under a motion (paper eq. 2).
enum class ContactState { kFixed, kSeparate, kRightSlide, kLeftSlide };

/// 'f', 's', 'r' or 'l'.
char contactStateLetter(ContactState state);
/// "fixed", "separate", "right-slide" or "left-slide" (the plan format's names).
const char* contactStateName(ContactState state);
/// Inverse of contactStateLetter(). @throws cmgp::Exception for any other character.
ContactState contactStateFromLetter(char letter);
/// Inverse of contactStateName(). @throws cmgp::Exception for any other string.
ContactState contactStateFromName(const std::string& name);
/// True for fixed and the two sliding states (v_n = 0).
bool isContacting(ContactState state);

/// One ContactState per contact; letter k of its string form is contact k.
class ContactMode {
public:
    ContactMode() = default;
    explicit ContactMode(std::vector<ContactState> states) : states_(std::move(states)) {}
    /// From letters, e.g. "fsr". @throws cmgp::Exception on an unknown letter.
    static ContactMode fromString(const std::string& letters);

    std::size_t size() const { return states_.size(); }
    bool empty() const { return states_.empty(); }
    ContactState operator[](std::size_t i) const { return states_[i]; }
    ContactState& operator[](std::size_t i) { return states_[i]; }
    const std::vector<ContactState>& states() const { return states_; }

    /// Letters, e.g. "fsr"; the empty mode (no contacts) is "".
    std::string toString() const;
    /// True when every contact is separate (including the empty mode).
    bool allSeparate() const;

    friend bool operator==(const ContactMode& a, const ContactMode& b) { return a.states_ == b.states_; }
    friend bool operator!=(const ContactMode& a, const ContactMode& b) { return !(a == b); }
    friend bool operator<(const ContactMode& a, const ContactMode& b) { return a.toString() < b.toString(); }

private:
    std::vector<ContactState> states_;
};

}  // namespace cmgp
