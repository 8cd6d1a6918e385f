#pragma once

/**
 * \file
 * \brief Whole-file text I/O: atomic replacement on write, clear errors on read.
 */

#include <string>

namespace cmgp {

/**
 * \brief Replaces the file at `path` with `contents` atomically: the text is written to a fresh
 * temporary file in the same directory, flushed to disk (fsync) and renamed over `path`, so
 * readers see either the old file or the whole new one, never a truncated one. New files get the
 * mode 0666 minus the process umask.
 * @param[in] path destination file; its directory must exist
 * @param[in] contents the complete new contents (bytes, written unchanged)
 * @throws cmgp::Exception "<path>: cannot write: <reason>" on any failure; the temporary file is
 *         removed and `path` is left as it was
 */
void writeFileAtomically(const std::string& path, const std::string& contents);

/**
 * \brief Reads a whole file into a string (bytes unchanged).
 * @param[in] path file to read
 * @return the file's contents
 * @throws cmgp::Exception "<path>: cannot read: <reason>" when the file is missing, is a
 *         directory, or cannot be read
 */
std::string readTextFile(const std::string& path);

}  // namespace cmgp
