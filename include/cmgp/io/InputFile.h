#pragma once

/// \file
/// \brief Reading input files (problems and plans) with a size limit, so that an endless or huge
/// input (`/dev/zero`) is refused with one line instead of exhausting memory.

#include <cstddef>
#include <string>

namespace cmgp {

/// The default input limit [bytes]: 256 MiB, three times a problem with 10^6 boxes (82 MB), and
/// small enough that parsing it (a few times its size) fits a small machine.
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{256} << 20;

/// The variable that overrides kDefaultMaxInputBytes: a whole number of bytes >= 1.
inline constexpr const char* kMaxInputBytesVariable = "CMGP_MAX_INPUT_BYTES";

/// \brief The limit in force [bytes]: CMGP_MAX_INPUT_BYTES if set, else kDefaultMaxInputBytes.
/// @throws cmgp::Exception when the variable is set to anything else
std::size_t maxInputBytes();

/// \brief The file's bytes; reading stops once `maxBytes` is passed, so an endless input ends promptly.
/// @throws cmgp::Exception "<path>: cannot read: <reason>", the reason for a file too large being
///         "larger than the input limit of N bytes (set CMGP_MAX_INPUT_BYTES to raise it)"
std::string readInputFile(const std::string& path, std::size_t maxBytes);

/// \brief readInputFile(path, maxInputBytes()).
/// @throws cmgp::Exception as maxInputBytes() and readInputFile()
std::string readInputFile(const std::string& path);

}  // namespace cmgp
