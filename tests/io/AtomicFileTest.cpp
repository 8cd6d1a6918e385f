#include "cmgp/io/AtomicFile.h"

#include <sys/stat.h>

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
    EXPECT_EQ(readTextFile(path), contents);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"out.json"});
}

TEST(AtomicFile, ReplacesExistingFile) {
    const std::string dir = test::makeTempDir();
    const std::string path = test::writeFile(dir, "plan.json", std::string(1000, 'o'));
    writeFileAtomically(path, "new");
    EXPECT_EQ(readTextFile(path), "new");
    writeFileAtomically(path, "");
    EXPECT_EQ(readTextFile(path), "");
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
    EXPECT_EQ(readTextFile(target + "/keep.txt"), "kept");
}

TEST(AtomicFile, EmptyPathThrows) {
    CMGP_EXPECT_THROW_WITH(writeFileAtomically("", "x"), ": cannot write: empty file name");
    CMGP_EXPECT_THROW_WITH(readTextFile(""), ": cannot read: empty file name");
}

TEST(AtomicFile, ReadMissingFileThrows) {
    const std::string path = test::makeTempDir() + "/absent.yaml";
    CMGP_EXPECT_THROW_WITH(readTextFile(path), path + ": cannot read: No such file or directory");
}

TEST(AtomicFile, ReadDirectoryThrows) {
    const std::string dir = test::makeTempDir();
    CMGP_EXPECT_THROW_WITH(readTextFile(dir), dir + ": cannot read: Is a directory");
}

TEST(AtomicFile, ReadThroughNonDirectoryThrows) {
    // A path whose parent is a regular file cannot be opened (ENOTDIR), whoever runs the test.
    const std::string file = test::writeFile(test::makeTempDir(), "plain.txt", "x");
    const std::string path = file + "/child";
    CMGP_EXPECT_THROW_WITH(readTextFile(path), path + ": cannot read: Not a directory");
}

TEST(AtomicFile, ErrorsAreCmgpExceptions) {
    EXPECT_THROW(readTextFile(test::makeTempDir() + "/absent"), Exception);
    EXPECT_THROW(writeFileAtomically(test::makeTempDir() + "/a/b", "x"), Exception);
}

}  // namespace
}  // namespace cmgp
