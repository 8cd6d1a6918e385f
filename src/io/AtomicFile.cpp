#include "cmgp/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "cmgp/common/Exception.h"

namespace cmgp {

namespace {

// Mode of a newly created file before the umask is applied (the same as fopen's).
constexpr mode_t kNewFileMode = 0666;
// Bytes read per read() call.
constexpr std::size_t kReadChunk = 1 << 16;
// How many temporary names to try before giving up (another writer may hold one).
constexpr int kMaxTemporaryAttempts = 100;

std::string errnoText(int error) { return std::strerror(error); }

[[noreturn]] void throwWriteError(const std::string& path, const std::string& reason) {
    throw Exception(path + ": cannot write: " + reason);
}

[[noreturn]] void throwReadError(const std::string& path, const std::string& reason) {
    throw Exception(path + ": cannot read: " + reason);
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

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
    static std::atomic<unsigned long> counter{0};
    if (path.empty()) throwWriteError(path, "empty file name");

    std::string temporary;
    int fd = -1;
    for (int attempt = 0; attempt < kMaxTemporaryAttempts && fd < 0; ++attempt) {
        temporary = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
        fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, kNewFileMode);
        if (fd < 0 && errno != EEXIST) throwWriteError(path, errnoText(errno));
    }
    if (fd < 0) throwWriteError(path, "no free temporary file name");

    FileDescriptor file(fd);
    int error = writeAll(file.get(), contents.data(), contents.size());
    if (error == 0 && ::fsync(file.get()) != 0) error = errno;
    const int closeError = file.close();
    if (error == 0) error = closeError;
    if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
    if (error != 0) {
        ::unlink(temporary.c_str());
        throwWriteError(path, errnoText(error));
    }

    // Make the rename itself durable. The new file is already complete and in place, so a
    // directory that cannot be synced (some file systems refuse) is not an error.
    const int directory = ::open(directoryOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (directory >= 0) {
        FileDescriptor directoryFile(directory);
        ::fsync(directoryFile.get());
    }
}

std::string readTextFile(const std::string& path) {
    if (path.empty()) throwReadError(path, "empty file name");
    FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (file.get() < 0) throwReadError(path, errnoText(errno));
    struct stat status {};
    if (::fstat(file.get(), &status) != 0) throwReadError(path, errnoText(errno));
    if (S_ISDIR(status.st_mode)) throwReadError(path, errnoText(EISDIR));

    std::string text;
    char buffer[kReadChunk];
    while (true) {
        const ssize_t count = ::read(file.get(), buffer, sizeof buffer);
        if (count < 0) {
            if (errno == EINTR) continue;
            throwReadError(path, errnoText(errno));
        }
        if (count == 0) break;
        text.append(buffer, static_cast<std::size_t>(count));
    }
    return text;
}

}  // namespace cmgp
