#include "cmgp/io/AtomicFile.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cmgp/common/Exception.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

namespace fs = std::filesystem;

// Names of every entry in a directory, to prove no temporary file is left behind.
std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(AtomicFile, WritesNewFileWithExactBytes) {
    const std::string dir = test::makeTempDir();
    const std::string path = dir + "/out.json";
    const std::string contents = std::string("line 1\nline 2\0with nul\n", 23) + std::string(200000, 'x');
    writeFileAtomically(path, contents);
    EXPECT_EQ(test::readFile(path), contents);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"out.json"});
}

TEST(AtomicFile, ReplacesExistingFile) {
    const std::string dir = test::makeTempDir();
    const std::string path = test::writeFile(dir, "plan.json", std::string(1000, 'o'));
    writeFileAtomically(path, "new");
    EXPECT_EQ(test::readFile(path), "new");
    writeFileAtomically(path, "");
    EXPECT_EQ(test::readFile(path), "");
    EXPECT_EQ(entries(dir), std::vector<std::string>{"plan.json"});
}

TEST(AtomicFile, NewFileModeFollowsUmask) {
    // Expected: 0666 & ~umask, as for a file created by fopen().
    const mode_t mask = ::umask(0);
    ::umask(mask);
    const std::string path = test::makeTempDir() + "/mode.txt";
    writeFileAtomically(path, "x");
    struct stat status {};
    ASSERT_EQ(::stat(path.c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 0777, 0666 & ~mask);
}

TEST(AtomicFile, WriteIntoMissingDirectoryThrows) {
    const std::string dir = test::makeTempDir();
    const std::string path = dir + "/missing/out.json";
    CMGP_EXPECT_THROW_WITH(writeFileAtomically(path, "x"), path + ": cannot write: No such file or directory");
    EXPECT_TRUE(entries(dir).empty());
}

TEST(AtomicFile, FailedRenameRemovesTemporaryAndKeepsTarget) {
    // The target is a non-empty directory: the temporary is written, the rename fails, and the
    // temporary must be gone afterwards while the directory is untouched.
    const std::string dir = test::makeTempDir();
    const std::string target = dir + "/target";
    fs::create_directories(target);
    test::writeFile(target, "keep.txt", "kept");
    CMGP_EXPECT_THROW_WITH(writeFileAtomically(target, "x"), target + ": cannot write: ");
    EXPECT_EQ(entries(dir), std::vector<std::string>{"target"});
    EXPECT_EQ(test::readFile(target + "/keep.txt"), "kept");
}

TEST(AtomicFile, EmptyPathThrows) {
    CMGP_EXPECT_THROW_WITH(writeFileAtomically("", "x"), ": cannot write: empty file name");
}

TEST(AtomicFile, ErrorsAreCmgpExceptions) {
    EXPECT_THROW(writeFileAtomically(test::makeTempDir() + "/a/b", "x"), Exception);
}

TEST(AtomicFile, SymbolicLinksAreFollowedAndStayLinks) {
    const std::string dir = test::makeTempDir();
    const std::string target = test::writeFile(dir, "target.json", "old");
    fs::create_symlink("target.json", dir + "/link.json");
    fs::create_symlink("new.json", dir + "/dangling.json");
    EXPECT_EQ(writeTarget(dir + "/link.json"), dir + "/target.json");
    EXPECT_EQ(writeTarget(dir + "/dangling.json"), dir + "/new.json");
    writeFileAtomically(dir + "/link.json", "replaced");
    writeFileAtomically(dir + "/dangling.json", "created");
    EXPECT_TRUE(fs::is_symlink(dir + "/link.json"));
    EXPECT_TRUE(fs::is_symlink(dir + "/dangling.json"));
    EXPECT_EQ(test::readFile(target), "replaced");
    EXPECT_EQ(test::readFile(dir + "/new.json"), "created");
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"dangling.json", "link.json", "new.json", "target.json"}));
}

TEST(AtomicFile, DevicesAndPipesAreWrittenStraightThrough) {
    writeFileAtomically("/dev/null", "discarded");
    struct stat status {};
    ASSERT_EQ(::lstat("/dev/null", &status), 0);
    EXPECT_TRUE(S_ISCHR(status.st_mode));

    int pipeFds[2];
    ASSERT_EQ(::pipe(pipeFds), 0);
    const std::string name = "/proc/self/fd/" + std::to_string(pipeFds[1]);
    EXPECT_EQ(writeTarget(name), name);
    writeFileAtomically(name, "through the pipe");
    ::close(pipeFds[1]);
    char buffer[64] = {};
    const ssize_t count = ::read(pipeFds[0], buffer, sizeof buffer);
    ::close(pipeFds[0]);
    EXPECT_EQ(std::string(buffer, count > 0 ? static_cast<std::size_t>(count) : 0), "through the pipe");
}

// Exit status of the child whose SIGXFSZ handler ran.
constexpr int kHandlerRan = 42;

extern "C" void removeTemporariesAndExit(int) {
    unlinkPendingTemporaries();
    _exit(kHandlerRan);
}

TEST(AtomicFile, SignalPathRemovesThePendingTemporary) {
    // A child limited to 16-byte files writes 1000 bytes: the write raises SIGXFSZ while the
    // temporary exists; the handler removes it and exits. The previous file is kept, nothing else.
    const std::string dir = test::makeTempDir();
    const std::string path = test::writeFile(dir, "plan.json", "previous");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const rlimit limit{16, 16};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        std::signal(SIGXFSZ, removeTemporariesAndExit);
        try {
            writeFileAtomically(path, std::string(1000, 'x'));
        } catch (const std::exception&) {
            _exit(1);
        }
        _exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), kHandlerRan);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"plan.json"});
    EXPECT_EQ(test::readFile(path), "previous");
}

}  // namespace
}  // namespace cmgp
