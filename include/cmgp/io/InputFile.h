#pragma once

/// \file
/// \brief Reading input files (problems and plans) with a size limit, so that an endless or huge
/// input (`/dev/zero`, a runaway generator) is refused with a clear message instead of exhausting
/// memory.

#include <cstddef>
#include <string>

namespace cmgp {

/// The default limit on the size of one input file [bytes]: 256 MiB, three times the 82 MB
/// of a problem with 10^6 boxes, and small enough that reading it (and parsing it, a few times its
/// size) fits the memory of a small machine.
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{256} << 20;

/// Overrides kDefaultMaxInputBytes: a whole number of bytes >= 1.
inline constexpr const char* kMaxInputBytesVariable = "CMGP_MAX_INPUT_BYTES";

/// \brief The input size limit in force [bytes]: CMGP_MAX_INPUT_BYTES when it is set, else
/// kDefaultMaxInputBytes.
/// @throws cmgp::Exception "CMGP_MAX_INPUT_BYTES: expected a whole number of bytes >= 1, got \"...\""
///         when the variable is set to anything else
std::size_t maxInputBytes();

/// \brief Reads a whole input file (bytes unchanged), refusing one larger than `maxBytes`. Reading
/// stops as soon as the limit is passed, so an endless input (a device, a pipe) ends promptly.
/// @throws cmgp::Exception "<path>: cannot read: <reason>" when the file is missing, is a directory
///         or cannot be read, and "<path>: cannot read: larger than the input limit of N bytes
///         (set CMGP_MAX_INPUT_BYTES to raise it)" when it is too large
std::string readInputFile(const std::string& path, std::size_t maxBytes);

/// \brief readInputFile() with the limit in force, maxInputBytes().
/// @throws cmgp::Exception as maxInputBytes() and readInputFile(path, maxBytes)
std::string readInputFile(const std::string& path);

}  // namespace cmgp
