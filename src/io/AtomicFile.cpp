#include "cmgp/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "cmgp/common/Exception.h"

namespace cmgp {

namespace {

// Mode of a newly created file before the umask is applied (the same as fopen's).
constexpr mode_t kNewFileMode = 0666;
// How many temporary names to try before giving up (another writer may hold one).
constexpr int kMaxTemporaryAttempts = 100;
// Symbolic links followed from an output path to its target, as the kernel's own limit (ELOOP).
constexpr int kMaxSymlinkHops = 40;
// Temporary files a process can have open for writing at once, each at most kMaxTemporaryPath bytes
// long (PATH_MAX); the signal path removes every one of them.
constexpr std::size_t kMaxTemporaries = 16;
constexpr std::size_t kMaxTemporaryPath = 4096;

namespace fs = std::filesystem;

std::string errnoText(int error) { return std::strerror(error); }

[[noreturn]] void throwWriteError(const std::string& path, const std::string& reason) {
    throw Exception(path + ": cannot write: " + reason);
}

// The directory part of `path` ("." when there is none), for fsync after the rename.
std::string directoryOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

// Closes a descriptor exactly once, on every exit path.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() { close(); }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }
    /// Closes now; returns 0 or the errno of a failed close.
    int close() {
        if (fd_ < 0) return 0;
        const int result = ::close(fd_);
        fd_ = -1;
        return result == 0 ? 0 : errno;
    }

private:
    int fd_{-1};
};

// Writes all bytes, retrying short writes and EINTR; returns 0 or an errno.
int writeAll(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t written = ::write(fd, data, size);
        if (written < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        data += written;
        size -= static_cast<std::size_t>(written);
    }
    return 0;
}

// The temporary files being written, for unlinkPendingTemporaries(). A slot is kFree, kClaimed while
// its name is copied in, or kPending while the file may exist; the signal path reads only kPending
// slots, so it never sees a half-written name.
enum SlotState : int { kFree = 0, kClaimed = 1, kPending = 2 };
struct TemporarySlot {
    std::atomic<int> state{kFree};
    std::array<char, kMaxTemporaryPath> path{};
};
std::array<TemporarySlot, kMaxTemporaries> temporarySlots;

// Records `path` before the file is created; nullptr when every slot is taken or the name does not
// fit (the file is then written unregistered).
TemporarySlot* registerTemporary(const std::string& path) {
    if (path.size() >= kMaxTemporaryPath) return nullptr;
    for (TemporarySlot& slot : temporarySlots) {
        int expected = kFree;
        if (!slot.state.compare_exchange_strong(expected, kClaimed)) continue;
        std::memcpy(slot.path.data(), path.c_str(), path.size() + 1);
        slot.state.store(kPending);
        return &slot;
    }
    return nullptr;
}

// Frees a slot once its file has been renamed or removed.
class TemporaryRegistration {
public:
    explicit TemporaryRegistration(const std::string& path) : slot_(registerTemporary(path)) {}
    ~TemporaryRegistration() {
        if (slot_ != nullptr) slot_->state.store(kFree);
    }
    TemporaryRegistration(const TemporaryRegistration&) = delete;
    TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

private:
    TemporarySlot* slot_;
};

// How an output path is written: replaced atomically at `path`, or written straight through to it
// (a device, a pipe, a socket) or to an inherited descriptor (/dev/stdout, /dev/fd/N, /proc/self/fd/N).
struct Destination {
    std::string path;
    std::optional<int> descriptor;
    bool atomic{true};
};

// The descriptor a /proc/<pid>/fd/N link names (reached through /dev/stdout or /dev/fd/N), if `link` is one.
std::optional<int> descriptorLink(const fs::path& link) {
    std::error_code error;
    const fs::path directory = fs::canonical(link.parent_path().empty() ? fs::path(".") : link.parent_path(), error);
    if (error || directory.filename() != "fd" || directory.parent_path().parent_path() != "/proc") return std::nullopt;
    const std::string name = link.filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    try {
        return std::stoi(name);
    } catch (const std::out_of_range&) {
        return std::nullopt;
    }
}

// Follows the symbolic links of `path` to the file they name (which need not exist yet).
Destination destinationOf(const std::string& path) {
    fs::path current = path;
    std::error_code error;
    for (int hop = 0; hop < kMaxSymlinkHops && fs::is_symlink(current, error); ++hop) {
        if (const auto descriptor = descriptorLink(current)) return {path, descriptor, false};
        const fs::path target = fs::read_symlink(current, error);
        if (error) break;
        current = target.is_absolute() ? target : current.parent_path() / target;
    }
    // Devices, pipes and sockets are written through; a directory goes the atomic way, where the
    // rename fails and leaves it as it was.
    struct stat status {};
    const bool special =
        ::stat(current.c_str(), &status) == 0 && !S_ISREG(status.st_mode) && !S_ISDIR(status.st_mode);
    return {current.string(), std::nullopt, !special};
}

// Writes `contents` to a file that is not replaced: an inherited descriptor or a device, pipe or socket.
void writeThrough(const std::string& path, const Destination& destination, const std::string& contents) {
    if (destination.descriptor) {
        const int error = writeAll(*destination.descriptor, contents.data(), contents.size());
        if (error != 0) throwWriteError(path, errnoText(error));
        return;
    }
    FileDescriptor file(::open(destination.path.c_str(), O_WRONLY | O_CLOEXEC));
    if (file.get() < 0) throwWriteError(path, errnoText(errno));
    int error = writeAll(file.get(), contents.data(), contents.size());
    const int closeError = file.close();
    if (error == 0) error = closeError;
    if (error != 0) throwWriteError(path, errnoText(error));
}

// Replaces the regular file (or new path) `target` through a temporary file and a rename; errors name `path`.
void replaceAtomically(const std::string& path, const std::string& target, const std::string& contents) {
    static std::atomic<unsigned long> counter{0};
    std::string temporary;
    std::optional<TemporaryRegistration> registration;
    int fd = -1;
    for (int attempt = 0; attempt < kMaxTemporaryAttempts && fd < 0; ++attempt) {
        temporary = target + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
        registration.reset();
        registration.emplace(temporary);
        fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, kNewFileMode);
        if (fd < 0 && errno != EEXIST) throwWriteError(path, errnoText(errno));
    }
    if (fd < 0) throwWriteError(path, "no free temporary file name");

    FileDescriptor file(fd);
    int error = writeAll(file.get(), contents.data(), contents.size());
    if (error == 0 && ::fsync(file.get()) != 0) error = errno;
    const int closeError = file.close();
    if (error == 0) error = closeError;
    if (error == 0 && std::rename(temporary.c_str(), target.c_str()) != 0) error = errno;
    if (error != 0) {
        ::unlink(temporary.c_str());
        throwWriteError(path, errnoText(error));
    }

    // Make the rename itself durable. The new file is already complete and in place, so a
    // directory that cannot be synced (some file systems refuse) is not an error.
    const int directory = ::open(directoryOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (directory >= 0) {
        FileDescriptor directoryFile(directory);
        ::fsync(directoryFile.get());
    }
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
    if (path.empty()) throwWriteError(path, "empty file name");
    const Destination destination = destinationOf(path);
    if (destination.atomic) {
        replaceAtomically(path, destination.path, contents);
    } else {
        writeThrough(path, destination, contents);
    }
}

std::string writeTarget(const std::string& path) { return destinationOf(path).path; }

void unlinkPendingTemporaries() noexcept {
    for (TemporarySlot& slot : temporarySlots) {
        if (slot.state.load() == kPending) ::unlink(slot.path.data());
    }
}

}  // namespace cmgp
