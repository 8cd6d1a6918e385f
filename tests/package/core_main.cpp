// Consumer of cmgp::core alone (no OMPL): loads a problem and prints its derived quantities.
// Usage: core_consumer PROBLEM.yaml

#include <exception>
#include <iostream>

#include "cmgp/io/ProblemLoader.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: core_consumer PROBLEM.yaml\n";
        return 1;
    }
    try {
        const cmgp::Problem problem = cmgp::loadProblem(argv[1]);
        std::cout << problem.name << ": " << problem.objectOutline.vertices().size() << " outline vertices, weight "
                  << problem.weight() << " N\n";
    } catch (const std::exception& error) {
        std::cerr << "core_consumer: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
