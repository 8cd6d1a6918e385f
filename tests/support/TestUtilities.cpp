#include "support/TestUtilities.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cmgp::test {

::testing::AssertionResult matricesNear(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected,
                                        double tolerance) {
    if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
        return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols() << " vs "
                                             << expected.rows() << "x" << expected.cols();
    }
    const double error = actual.size() == 0 ? 0.0 : (actual - expected).cwiseAbs().maxCoeff();
    if (error <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "max |difference| " << error << " > " << tolerance << "\nactual:\n"
                                         << actual << "\nexpected:\n"
                                         << expected;
}

std::string problemPath(const std::string& stem) { return std::string(CMGP_PROBLEMS_DIR) + "/" + stem + ".yaml"; }

std::string blockOnSlopeProblem(const std::string& mu) {
    return R"(format: cmgp-problem/1
name: slope
world: {type: vertical, gravity: [0.0, -10.0]}
object:
  pieces:
    - [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
  mass: 1.0
environment:
  - {name: slope, box: {center: [0.5, -0.8660254037844386], size: [20.0, 2.0], angle: 0.5235987755982988}}
friction: {environment: )" +
           mu + R"(, manipulator: 0.8}
fingers: {count: 1, radius: 0.1}
start: [-0.25, 0.4330127018922193, 0.5235987755982988]
goal: {pose: [-0.25, 0.4330127018922193, 0.5235987755982988], tolerance: [0.1, 0.1, 0.1]}
bounds: [[-5.0, 5.0], [-5.0, 5.0], [-3.2, 3.2]]
)";
}

std::vector<std::string> referenceProblemPaths() {
    std::vector<std::string> paths;
    for (const auto& entry : std::filesystem::directory_iterator(CMGP_PROBLEMS_DIR)) {
        if (entry.path().extension() == ".yaml") paths.push_back(entry.path().string());
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

namespace {
struct TempRoot {
    std::filesystem::path path;
    TempRoot() {
        std::string pattern = (std::filesystem::temp_directory_path() / "cmgp-test-XXXXXX").string();
        path = ::mkdtemp(pattern.data());
    }
    ~TempRoot() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};
}  // namespace

std::string makeTempDir() {
    static TempRoot root;
    static int counter = 0;
    const auto dir = root.path / std::to_string(counter++);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

CommandResult runCmgp(const std::string& arguments) {
    const std::string dir = makeTempDir();
    const std::string outPath = dir + "/stdout";
    const std::string errPath = dir + "/stderr";
    const std::string command =
        std::string("'") + CMGP_EXECUTABLE + "' " + arguments + " >'" + outPath + "' 2>'" + errPath + "' </dev/null";
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = readFile(outPath);
    result.err = readFile(errPath);
    return result;
}

CommandResult runCmgpBounded(const std::string& arguments, int hangSeconds, const std::string& environment) {
    const std::string dir = makeTempDir();
    const std::string command = environment + "timeout -k 5 " + std::to_string(hangSeconds) + " '" +
                                CMGP_EXECUTABLE + "' " + arguments + " >'" + dir + "/out' 2>'" + dir +
                                "/err' </dev/null";
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // timeout(1) exits 124 when the command hung and reports a signal of the child as 128 + signal.
    if (result.exitCode > 128) result.exitCode = -1;
    result.out = readFile(dir + "/out");
    result.err = readFile(dir + "/err");
    return result;
}

}  // namespace cmgp::test
