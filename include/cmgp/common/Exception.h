#pragma once

/// \file
/// \brief cmgp's exception type and its two checking macros, one per tier of docs/contributing.md,
/// "Errors" (numerical and search outcomes are values, never thrown).

#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cmgp {

/// `text` with each control character (a byte below 0x20, or 0x7f) as a C-style escape: a
/// backslash and n, r or t, else x and two hex digits; other bytes are kept.
std::string escapeControlCharacters(const std::string& text);

/// \brief `text` on one line and of bounded length, so that a line break quoted from a file, key or
/// argument cannot break the one-line "cmgp: error: <file>: <field path>: <what>" contract and a
/// 10 MB name is not echoed whole: control characters escaped (escapeControlCharacters()), each
/// double-quoted value cut to 200 bytes and the line to 2000, at a UTF-8 character boundary and
/// marked "… (N more bytes)". Every error message passes through it.
std::string singleLine(const std::string& text);

/// `text` as the readers quote a key or a value of a file in a message: at most 60 bytes, cut at a
/// UTF-8 character boundary and marked "… (N more bytes)".
std::string clipForMessage(const std::string& text);

/// `value` as messages quote a number: 6 significant digits, with a decimal point whatever the
/// locale.
std::string showNumber(double value);

/// \brief The exception for bad input at load time or at a public entry point; a std::runtime_error,
/// like ompl::Exception, so OMPL's Benchmark catches it. Loader messages read
/// "<file>: <field path>: <what is wrong>".
class Exception : public std::runtime_error {
public:
    /// what() returns singleLine(what).
    explicit Exception(const std::string& what) : std::runtime_error(singleLine(what)) {}
};

}  // namespace cmgp

/// \brief Throws cmgp::Exception unless `condition` holds; `message` is streamed into its text, e.g.
/// `"mu = " << mu << " is negative"`.
/// @throws cmgp::Exception with the streamed message when `condition` is false
#define CMGP_THROW_UNLESS(condition, message)        \
    do {                                             \
        if (!(condition)) {                          \
            std::ostringstream cmgpMessageStream;    \
            cmgpMessageStream << message;            \
            throw ::cmgp::Exception(cmgpMessageStream.str()); \
        }                                            \
    } while (false)

/// An internal invariant: assert(), compiled out under NDEBUG.
#define CMGP_ASSERT(condition) assert(condition)
