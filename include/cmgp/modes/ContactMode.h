#pragma once

/// \file
/// \brief Contact states and contact modes, with their one-letter and JSON names; v_n, v_t are the
/// object's material point velocity along the inward normal n and t = (n_y, -n_x) (docs/mechanics.md 1.3).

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

char contactStateLetter(ContactState state);  ///< 'f', 's', 'r' or 'l'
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

    std::size_t size() const { return states_.size(); }  ///< the number of contacts
    bool empty() const { return states_.empty(); }  ///< no contacts
    ContactState operator[](std::size_t i) const { return states_[i]; }  ///< `i` < size(), not checked
    ContactState& operator[](std::size_t i) { return states_[i]; }  ///< for assignment; `i` < size(), not checked
    const std::vector<ContactState>& states() const { return states_; }  ///< in contact-detector order

    std::string toString() const;  ///< one letter per contact, e.g. "fsr"; "" for the empty mode
    bool allSeparate() const;  ///< true when every contact is separate, including the empty mode

    /// Same size and states.
    friend bool operator==(const ContactMode& a, const ContactMode& b) { return a.states_ == b.states_; }
    friend bool operator!=(const ContactMode& a, const ContactMode& b) { return !(a == b); }  ///< !(a == b)
    /// Lexicographic order of the letter strings (the order of enumerateContactModes()).
    friend bool operator<(const ContactMode& a, const ContactMode& b) { return a.toString() < b.toString(); }

private:
    std::vector<ContactState> states_;
};

}  // namespace cmgp
