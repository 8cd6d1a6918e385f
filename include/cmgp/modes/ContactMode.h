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

/// \brief The state of one contact under a motion (paper eq. 2).
enum class ContactState {
    kFixed,       ///< f: v_n = 0, v_t = 0; force inside the friction cone
    kSeparate,    ///< s: v_n > 0; no force
    kRightSlide,  ///< r: v_n = 0, v_t > 0; force on the cone edge, friction along -t
    kLeftSlide    ///< l: v_n = 0, v_t < 0; force on the cone edge, friction along +t
};

/// \brief The one-letter name of a state.
/// @param[in] state a contact state
/// @return 'f', 's', 'r' or 'l'
char contactStateLetter(ContactState state);
/// \brief The plan format's name of a state.
/// @param[in] state a contact state
/// @return "fixed", "separate", "right-slide" or "left-slide" (a static string)
const char* contactStateName(ContactState state);
/// \brief The inverse of contactStateLetter().
/// @param[in] letter 'f', 's', 'r' or 'l'
/// @return the state of that letter
/// @throws cmgp::Exception for any other character
ContactState contactStateFromLetter(char letter);
/// \brief The inverse of contactStateName().
/// @param[in] name "fixed", "separate", "right-slide" or "left-slide"
/// @return the state of that name
/// @throws cmgp::Exception for any other string
ContactState contactStateFromName(const std::string& name);
/// \brief Whether a state keeps the contact closed.
/// @param[in] state a contact state
/// @return true for fixed and the two sliding states (v_n = 0), false for separate
bool isContacting(ContactState state);

/// \brief One ContactState per contact; letter k of its string form is contact k.
class ContactMode {
public:
    /// \brief The empty mode (no contacts: free motion).
    ContactMode() = default;
    /// \brief A mode from its states.
    /// @param[in] states one state per contact, in contact-detector order
    explicit ContactMode(std::vector<ContactState> states) : states_(std::move(states)) {}
    /// \brief A mode from its letters.
    /// @param[in] letters one of f, s, r, l per contact, e.g. "fsr"; "" is the empty mode
    /// @return the mode, letter k giving contact k
    /// @throws cmgp::Exception on an unknown letter
    static ContactMode fromString(const std::string& letters);

    /// \brief The number of contacts.
    /// @return the number of states
    std::size_t size() const { return states_.size(); }
    /// \brief Whether the mode has no contacts.
    /// @return size() == 0
    bool empty() const { return states_.empty(); }
    /// \brief The state of one contact.
    /// @param[in] i contact index, < size() (not checked)
    /// @return the state of contact i
    ContactState operator[](std::size_t i) const { return states_[i]; }
    /// \brief The state of one contact, for assignment.
    /// @param[in] i contact index, < size() (not checked)
    /// @return a reference to the state of contact i
    ContactState& operator[](std::size_t i) { return states_[i]; }
    /// \brief All states.
    /// @return one state per contact, in contact-detector order
    const std::vector<ContactState>& states() const { return states_; }

    /// \brief The compact form.
    /// @return one letter per contact, e.g. "fsr"; "" for the empty mode
    std::string toString() const;
    /// \brief Whether no contact stays closed.
    /// @return true when every contact is separate, including the empty mode
    bool allSeparate() const;

    /// \brief Equality of all states.
    /// @param[in] a first mode
    /// @param[in] b second mode
    /// @return true when a and b have the same size and states
    friend bool operator==(const ContactMode& a, const ContactMode& b) { return a.states_ == b.states_; }
    /// \brief Inequality.
    /// @param[in] a first mode
    /// @param[in] b second mode
    /// @return !(a == b)
    friend bool operator!=(const ContactMode& a, const ContactMode& b) { return !(a == b); }
    /// \brief Lexicographic order of the letter strings (the order of enumerateContactModes()).
    /// @param[in] a first mode
    /// @param[in] b second mode
    /// @return a.toString() < b.toString()
    friend bool operator<(const ContactMode& a, const ContactMode& b) { return a.toString() < b.toString(); }

private:
    std::vector<ContactState> states_;
};

}  // namespace cmgp
