// The generated large problems of examples/problems/large/ (scripts/generate-large-problems.py):
// the generator reproduces the committed files from their default arguments, its size parameters
// change the obstacle count, and `cmgp plan` solves each problem with a valid plan within an
// iteration cap (exit status 0: solved and the plan passes `cmgp check`).

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

const char* const kLargeProblems[] = {"large_maze_push", "large_shelf_book", "large_bin_clutter"};

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string generator() { return std::string(CMGP_PROBLEMS_DIR) + "/../../scripts/generate-large-problems.py"; }

// Runs the generator with `arguments` into a new directory; returns the directory.
std::string generate(const std::string& arguments) {
    const std::string dir = test::makeTempDir();
    const std::string command = "python3 " + quoted(generator()) + " --out " + quoted(dir) + " " + arguments;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return dir;
}

std::size_t environmentEntries(const std::string& yaml) {
    const std::regex entry("\n  - \\{name: ");
    return static_cast<std::size_t>(std::distance(std::sregex_iterator(yaml.begin(), yaml.end(), entry),
                                                  std::sregex_iterator()));
}

TEST(LargeProblems, TheGeneratorReproducesTheCommittedFiles) {
    const std::string dir = generate("");
    for (const char* name : kLargeProblems) {
        const std::string committed = test::readFile(test::problemPath(std::string("large/") + name));
        EXPECT_EQ(test::readFile(dir + "/" + name + ".yaml"), committed)
            << name << ": regenerate with scripts/generate-large-problems.py";
    }
}

TEST(LargeProblems, SizeParametersSetTheObstacleCounts) {
    const std::string dir = generate("--seed 5 --maze-cells 2 --books 4 --pebbles 7");
    // A perfect 2 x 2 maze keeps the border (4 sides of 10 bricks of 0.5 m, 40 bricks) and one of
    // its 4 inner walls (the other 3 join the 4 cells): 6 bricks from the border to the centre, one
    // of them a border brick.
    EXPECT_EQ(environmentEntries(test::readFile(dir + "/large_maze_push.yaml")), 45u);
    // Shelf: 4 boards, 2 sides, 3 levels of 4 books. Bin: floor, 2 walls, 7 pebbles, 3 pegs.
    EXPECT_EQ(environmentEntries(test::readFile(dir + "/large_shelf_book.yaml")), 4u + 2u + 3u * 4u);
    EXPECT_EQ(environmentEntries(test::readFile(dir + "/large_bin_clutter.yaml")), 3u + 7u + 3u);
    for (const char* name : kLargeProblems) {
        // One iteration: the problem loads and the planner starts (exit 0 solved, 2 not yet).
        const auto r = test::runCmgp("plan " + quoted(dir + "/" + name + ".yaml") +
                                     " --seed 1 --max-iterations 1 --quiet --out /dev/null");
        EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 2) << name << ": " << r.err;
    }
}

TEST(LargeProblems, EachIsSolvedWithAValidPlanWithinAnIterationCap) {
    // The maze needs the most: seeds 1-20 all solve it within 4000 iterations, 6 of them within 1000.
    // The planner's plan is checked unsimplified (the simplifier's result is checked by its own tests).
    for (const char* name : kLargeProblems) {
        const auto r = test::runCmgp("plan " + quoted(test::problemPath(std::string("large/") + name)) +
                                     " --seed 11 --max-iterations 4000 --simplify-time 0 --quiet --out /dev/null");
        EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
    }
}

}  // namespace
}  // namespace cmgp
