#pragma once

/**
 * \file
 * \brief cmgp's exception type and its two checking macros.
 *
 * Three tiers of errors: CMGP_ASSERT for invariants (debug builds only); CMGP_THROW_UNLESS for bad
 * input at public entry points (throws cmgp::Exception, a std::runtime_error, which OMPL's
 * Benchmark catches); numerical and search outcomes are returned as values, never thrown.
 */

#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cmgp {

/// The exception thrown for bad input. Loader messages read "<file>: <field path>: <what>".
class Exception : public std::runtime_error {
public:
    explicit Exception(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace cmgp

/// Throws cmgp::Exception with the streamed message unless `condition` holds.
#define CMGP_THROW_UNLESS(condition, message)        \
    do {                                             \
        if (!(condition)) {                          \
            std::ostringstream cmgpMessageStream;    \
            cmgpMessageStream << message;            \
            throw ::cmgp::Exception(cmgpMessageStream.str()); \
        }                                            \
    } while (false)

/// Checks an internal invariant in debug builds.
#define CMGP_ASSERT(condition) assert(condition)
