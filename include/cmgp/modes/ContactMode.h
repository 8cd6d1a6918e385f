#pragma once

/// \file
/// \brief Contact states and contact modes, with their one-letter and JSON names.
///
/// For a contact with inward normal n and tangent t = (n_y, -n_x), and v_n, v_t the normal and
/// tangential velocity of the object's material point (docs/mechanics.md 1.3):
/// fixed (f): v_n = 0, v_t = 0; separate (s): v_n > 0; right-slide (r): v_n = 0, v_t > 0;
/// left-slide (l): v_n = 0, v_t < 0. A mode holds one state per contact, in contact-detector order.

#include <string>
#include <vector>

namespace cmgp {

/// The state of one contact under a motion (paper eq. 2).
enum class ContactState {
    kFixed,       ///< f: v_n = 0, v_t = 0; force inside the friction cone
    kSeparate,    ///< s: v_n > 0; no force
    kRightSlide,  ///< r: v_n = 0, v_t > 0; force on the cone edge, friction along -t
    kLeftSlide    ///< l: v_n = 0, v_t < 0; force on the cone edge, friction along +t
};

/// 'f', 's', 'r' or 'l'.
char contactStateLetter(ContactState state);
/// The plan format's name: "fixed", "separate", "right-slide" or "left-slide" (a static string).
const char* contactStateName(ContactState state);
/// @throws cmgp::Exception for a character other than 'f', 's', 'r' or 'l'
ContactState contactStateFromLetter(char letter);
/// @throws cmgp::Exception for a string other than the four names of contactStateName()
ContactState contactStateFromName(const std::string& name);
/// True for the states that keep the contact closed (v_n = 0): fixed and the two slides.
bool isContacting(ContactState state);

/// One ContactState per contact, in contact-detector order; letter k of its string form is contact k.
class ContactMode {
public:
    /// No contacts: free motion.
    ContactMode() = default;
    /// One state per contact, in contact-detector order.
    explicit ContactMode(std::vector<ContactState> states) : states_(std::move(states)) {}
    /// From letters such as "fsr"; "" is the empty mode.
    /// @throws cmgp::Exception on an unknown letter
    static ContactMode fromString(const std::string& letters);

    /// The number of contacts.
    std::size_t size() const { return states_.size(); }
    /// No contacts.
    bool empty() const { return states_.empty(); }
    /// `i` < size(), not checked.
    ContactState operator[](std::size_t i) const { return states_[i]; }
    /// For assignment; `i` < size(), not checked.
    ContactState& operator[](std::size_t i) { return states_[i]; }
    /// In contact-detector order.
    const std::vector<ContactState>& states() const { return states_; }

    /// One letter per contact, e.g. "fsr"; "" for the empty mode.
    std::string toString() const;
    /// True when every contact is separate, including the empty mode.
    bool allSeparate() const;

    /// Same size and states.
    friend bool operator==(const ContactMode& a, const ContactMode& b) { return a.states_ == b.states_; }
    /// !(a == b).
    friend bool operator!=(const ContactMode& a, const ContactMode& b) { return !(a == b); }
    /// Lexicographic order of the letter strings (the order of enumerateContactModes()).
    friend bool operator<(const ContactMode& a, const ContactMode& b) { return a.toString() < b.toString(); }

private:
    std::vector<ContactState> states_;
};

}  // namespace cmgp
