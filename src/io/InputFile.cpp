#include "cmgp/io/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>

#include "cmgp/common/Exception.h"

namespace cmgp {

namespace {

// Bytes read per read() call.
constexpr std::size_t kReadChunk = std::size_t{1} << 16;

[[noreturn]] void throwReadError(const std::string& path, const std::string& reason) {
    throw Exception(path + ": cannot read: " + reason);
}

[[noreturn]] void throwTooLarge(const std::string& path, std::size_t maxBytes) {
    throwReadError(path, "larger than the input limit of " + std::to_string(maxBytes) + " bytes (set " +
                             kMaxInputBytesVariable + " to raise it)");
}

// Closes a descriptor on every exit path.
class ReadDescriptor {
public:
    explicit ReadDescriptor(int fd) : fd_(fd) {}
    ~ReadDescriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    ReadDescriptor(const ReadDescriptor&) = delete;
    ReadDescriptor& operator=(const ReadDescriptor&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

// Refuses a directory, and a regular file already known to be too large (without reading it).
void checkKind(const std::string& path, int fd, std::size_t maxBytes) {
    struct stat status {};
    if (::fstat(fd, &status) != 0) throwReadError(path, std::strerror(errno));
    if (S_ISDIR(status.st_mode)) throwReadError(path, std::strerror(EISDIR));
    if (S_ISREG(status.st_mode) && static_cast<unsigned long long>(status.st_size) > maxBytes) {
        throwTooLarge(path, maxBytes);
    }
}

}  // namespace

std::size_t maxInputBytes() {
    const char* value = std::getenv(kMaxInputBytesVariable);
    if (value == nullptr) return kDefaultMaxInputBytes;
    const char* last = value + std::strlen(value);
    std::size_t bytes = 0;
    const auto result = std::from_chars(value, last, bytes);
    if (result.ec != std::errc() || result.ptr != last || bytes == 0) {
        throw Exception(std::string(kMaxInputBytesVariable) + ": expected a whole number of bytes >= 1, got \"" +
                        value + "\"");
    }
    return bytes;
}

std::string readInputFile(const std::string& path, std::size_t maxBytes) {
    if (path.empty()) throwReadError(path, "empty file name");
    const ReadDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (file.get() < 0) throwReadError(path, std::strerror(errno));
    checkKind(path, file.get(), maxBytes);

    std::string text;
    char buffer[kReadChunk];
    while (true) {
        const ssize_t count = ::read(file.get(), buffer, sizeof buffer);
        if (count < 0) {
            if (errno == EINTR) continue;
            throwReadError(path, std::strerror(errno));
        }
        if (count == 0) return text;
        if (static_cast<std::size_t>(count) > maxBytes - text.size()) throwTooLarge(path, maxBytes);
        text.append(buffer, static_cast<std::size_t>(count));
    }
}

std::string readInputFile(const std::string& path) { return readInputFile(path, maxInputBytes()); }

}  // namespace cmgp
