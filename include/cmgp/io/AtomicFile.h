#pragma once

/// \file
/// \brief Writing whole files atomically (reading: io/InputFile.h).

#include <string>

namespace cmgp {

/// \brief Replaces `path` with `contents` through a temporary file in the same directory, fsync and
/// rename, so that readers see the old file or the whole new one. A symbolic link is followed and
/// stays a link; a device, pipe or inherited descriptor (`/dev/null`, `/dev/stdout`) is written
/// straight through. New files get 0666 minus the umask.
/// @throws cmgp::Exception "<path>: cannot write: <reason>", with `path` left as it was
void writeFileAtomically(const std::string& path, const std::string& contents);

/// The file writeFileAtomically(path, ...) writes: `path` with its links followed (even to a file
/// that does not exist yet), or `path` itself for an inherited descriptor.
std::string writeTarget(const std::string& path);

/// Removes the temporary files writeFileAtomically() is writing now; async-signal-safe, for a
/// signal handler that then re-raises, so that an interrupted run leaves no `*.tmp.PID.N`.
void unlinkPendingTemporaries() noexcept;

}  // namespace cmgp
