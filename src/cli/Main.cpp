// The cmgp executable: `cmgp <subcommand> [arguments]`. Errors are one line on stderr,
// "cmgp: error: <file>: <field>: <what>", with the exit codes of spec/cli.md.

#include <iostream>
#include <string>
#include <vector>

#include "Command.h"
#include "cmgp/common/Exception.h"

namespace {

void printUsage(std::ostream& out) {
    out << "usage: cmgp <subcommand> [arguments]   (cmgp <subcommand> --help for details)\n\n"
           "Contact-mode guided quasistatic manipulation planning in 2D (Cheng et al., ICRA 2021).\n\n"
           "subcommands:\n";
    for (const auto& [name, command] : cmgp::cli::commands()) {
        out << "  cmgp " << name << " " << command.synopsis << "\n";
    }
}

// Prints one error line on stderr, "cmgp: <kind>: <message>"; the message is made one line.
void printError(const char* kind, const std::string& message) {
    std::cerr << "cmgp: " << kind << ": " << cmgp::singleLine(message) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    using namespace cmgp::cli;
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" || arguments[0] == "help") {
        printUsage(arguments.empty() ? std::cerr : std::cout);
        return arguments.empty() ? kBadInput : kSuccess;
    }
    const auto it = commands().find(arguments[0]);
    if (it == commands().end()) {
        printError("error", arguments[0] + ": unknown subcommand (see cmgp --help)");
        return kBadInput;
    }
    const Command& command = it->second;
    const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
    for (const std::string& argument : rest) {
        if (argument == "--help" || argument == "-h") {
            std::cout << "usage: cmgp " << command.name << " " << command.synopsis << "\n\n" << command.help;
            return kSuccess;
        }
    }
    try {
        return command.run(rest);
    } catch (const UsageError& error) {
        printError("error", error.what());
        return kBadInput;
    } catch (const cmgp::Exception& error) {
        printError("error", error.what());
        return kBadInput;
    } catch (const std::exception& error) {
        printError("internal error", error.what());
        return kInternalError;
    }
}
