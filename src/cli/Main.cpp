// The cmgp executable: `cmgp <subcommand> [arguments]`. Errors are one line on stderr,
// "cmgp: error: <file>: <field>: <what>", with the exit codes of docs/cli.md.

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "Command.h"
#include "cmgp/common/Exception.h"
#include "cmgp/io/AtomicFile.h"

namespace {

// Spaces between the longest subcommand name and the descriptions of the top-level help.
constexpr std::size_t kHelpColumnGap = 2;

// One line per subcommand: its name and what it does.
void printUsage(std::ostream& out) {
    out << "usage: cmgp <subcommand> [arguments]   (cmgp <subcommand> --help for details)\n"
           "       cmgp --version\n\n"
           "Contact-mode guided quasistatic manipulation planning in 2D (Cheng et al., ICRA 2021).\n\n"
           "subcommands:\n";
    std::size_t width = 0;
    for (const auto& [name, command] : cmgp::cli::commands()) width = std::max(width, name.size());
    for (const auto& [name, command] : cmgp::cli::commands()) {
        out << "  " << std::left << std::setw(static_cast<int>(width + kHelpColumnGap)) << name << command.summary
            << "\n";
    }
}

// "cmgp 0.1.0 (OMPL 1.5.2)".
void printVersion(std::ostream& out) {
    out << "cmgp " << CMGP_VERSION << " (OMPL " << cmgp::cli::omplVersion() << ")\n";
}

// Prints one error line on stderr, "cmgp: <kind>: <message>"; the message is made one line.
void printError(const char* kind, const std::string& message) {
    std::cerr << "cmgp: " << kind << ": " << cmgp::singleLine(message) << "\n";
}

// The signals that end a run early (SIGXFSZ: a write beyond the file-size limit); their handler
// removes the temporary files being written.
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGXFSZ};

// Removes pending temporary files, then dies of the signal with its default action (the
// disposition was reset on entry, SA_RESETHAND, so the re-raised signal is delivered on return).
extern "C" void removeTemporariesAndReraise(int signal) {
    const int savedErrno = errno;
    cmgp::unlinkPendingTemporaries();
    errno = savedErrno;
    std::raise(signal);
}

// Installs the handler for every cleanup signal the process does not ignore (nohup ignores
// SIGHUP, a shell's background job SIGINT: they stay ignored).
void installSignalCleanup() {
    struct sigaction action {};
    action.sa_handler = removeTemporariesAndReraise;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    for (const int signal : kCleanupSignals) {
        struct sigaction current {};
        if (sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
        sigaction(signal, &action, nullptr);
    }
}

// A closed standard stream is reopened read-only on /dev/null: no file the program opens can take
// its descriptor, and a write to it fails (and is reported) instead of going to that file.
void reserveStandardStreams() {
    for (const int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO}) {
        if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
            const int reopened = ::open("/dev/null", O_RDONLY);
            if (reopened >= 0 && reopened != fd) {
                ::dup2(reopened, fd);
                ::close(reopened);
            }
        }
    }
}

// Exit code after a subcommand: its own, unless standard output could not be written.
int checkStandardOutput(int exitCode) {
    errno = 0;
    std::cout.flush();
    if (std::cout) return exitCode;
    const int error = errno;
    printError("error", std::string("standard output: cannot write: ") +
                            (error != 0 ? std::strerror(error) : "the stream failed"));
    return cmgp::cli::kBadInput;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace cmgp::cli;
    reserveStandardStreams();
    installSignalCleanup();
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" || arguments[0] == "help") {
        printUsage(arguments.empty() ? std::cerr : std::cout);
        return checkStandardOutput(arguments.empty() ? kBadInput : kSuccess);
    }
    if (arguments[0] == "--version") {
        printVersion(std::cout);
        return checkStandardOutput(kSuccess);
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
            return checkStandardOutput(kSuccess);
        }
    }
    try {
        return checkStandardOutput(command.run(rest));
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
