#pragma once

/// \file
/// \brief Writing whole files: atomic replacement, clear errors (reading is io/InputFile.h).

#include <string>

namespace cmgp {

/// \brief Replaces the file at `path` with `contents` atomically: the text is written to a fresh
/// temporary file in the same directory, flushed to disk (fsync) and renamed over `path`, so
/// readers see either the old file or the whole new one, never a truncated one. New files get the
/// mode 0666 minus the process umask.
///
/// Only regular files and new paths are replaced. A symbolic link is followed to its target, which is
/// replaced (the link stays a link); a character device, pipe or socket (`/dev/null`, a FIFO) is
/// written straight through, and so is an inherited descriptor named through `/dev/stdout`,
/// `/dev/fd/N` or `/proc/self/fd/N`. While a temporary file exists its name is registered for
/// unlinkPendingTemporaries(). The directory of `path` must exist; `contents` are written unchanged.
/// @throws cmgp::Exception "<path>: cannot write: <reason>" on any failure; the temporary file is
///         removed and `path` is left as it was
void writeFileAtomically(const std::string& path, const std::string& contents);

/// \brief The file writeFileAtomically(path, ...) writes: `path` with its symbolic links followed
/// (through links that do not exist yet, too), or `path` itself when it names an inherited
/// descriptor (`/dev/stdout`, `/dev/fd/N`).
std::string writeTarget(const std::string& path);

/// \brief Removes every temporary file writeFileAtomically() is writing at this moment.
///
/// Async-signal-safe (it only reads a fixed-size registry and calls unlink()), for a SIGINT, SIGTERM
/// or SIGHUP handler that then re-raises the signal: an interrupted write leaves no `*.tmp.PID.N`
/// behind and the destination as it was.
void unlinkPendingTemporaries() noexcept;

}  // namespace cmgp
