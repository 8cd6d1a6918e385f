#include "BenchWorkers.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

#include "cmgp/common/Exception.h"

namespace cmgp::cli {

namespace {

constexpr int kIdlePeriodMilliseconds = 1000;
constexpr std::size_t kReadChunk = 65536;
// A worker's exit status after a run whose record it sent, and after an exception in the run.
constexpr int kWorkerDone = 0;
constexpr int kWorkerFailed = 1;
// First byte of a worker's message.
constexpr char kRecordTag = 'R';
constexpr char kFailureTag = 'F';

// Length-prefixed strings ("<length>:<bytes>"), so any byte may appear in a value.
void putString(std::ostream& out, const std::string& text) { out << text.size() << ':' << text; }

std::string getString(std::istream& in) {
    std::size_t length = 0;
    char colon = 0;
    CMGP_THROW_UNLESS(in >> length && in.get(colon) && colon == ':', "malformed worker message");
    std::string text(length, '\0');
    CMGP_THROW_UNLESS(in.read(text.data(), static_cast<std::streamsize>(length)), "truncated worker message");
    return text;
}

void putMap(std::ostream& out, const std::map<std::string, std::string>& map) {
    out << map.size() << ' ';
    for (const auto& [key, value] : map) {
        putString(out, key);
        putString(out, value);
    }
}

std::map<std::string, std::string> getMap(std::istream& in) {
    std::size_t size = 0;
    CMGP_THROW_UNLESS(in >> size && in.get(), "malformed worker message");
    std::map<std::string, std::string> map;
    for (std::size_t i = 0; i < size; ++i) {
        std::string key = getString(in);
        map[key] = getString(in);
    }
    return map;
}

std::string serialize(const RunRecord& record) {
    std::ostringstream out;
    out.precision(17);
    out << kRecordTag << record.seconds << ' ';
    putString(out, record.warning);
    putString(out, record.setupInfo);
    putMap(out, record.properties);
    putMap(out, record.common);
    out << record.progressNames.size() << ' ';
    for (const std::string& name : record.progressNames) putString(out, name);
    out << record.progress.size() << ' ';
    for (const auto& sample : record.progress) putMap(out, sample);
    return out.str();
}

RunRecord deserialize(const std::string& message) {
    std::istringstream in(message.substr(1));
    RunRecord record;
    CMGP_THROW_UNLESS(in >> record.seconds && in.get(), "malformed worker message");
    record.warning = getString(in);
    record.setupInfo = getString(in);
    record.properties = getMap(in);
    record.common = getMap(in);
    std::size_t names = 0;
    CMGP_THROW_UNLESS(in >> names && in.get(), "malformed worker message");
    for (std::size_t i = 0; i < names; ++i) record.progressNames.push_back(getString(in));
    std::size_t samples = 0;
    CMGP_THROW_UNLESS(in >> samples && in.get(), "malformed worker message");
    for (std::size_t i = 0; i < samples; ++i) record.progress.push_back(getMap(in));
    return record;
}

void writeAll(int fd, const std::string& text) {
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        written += static_cast<std::size_t>(n);
    }
}

// The body of a worker process: never returns.
[[noreturn]] void workerMain(int fd, std::size_t index, const std::function<RunRecord(std::size_t)>& work) {
    int status = kWorkerDone;
    std::string message;
    try {
        message = serialize(work(index));
    } catch (const std::exception& error) {
        message = std::string(1, kFailureTag) + error.what();
        status = kWorkerFailed;
    }
    writeAll(fd, message);
    ::close(fd);
    // _exit: the parent's static destructors and stdio buffers belong to the parent.
    ::_exit(status);
}

struct Worker {
    std::size_t index;
    pid_t pid;
    int fd;
    std::string message;
};

WorkerOutcome finish(Worker& worker) {
    ::close(worker.fd);
    int status = 0;
    while (::waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
    }
    WorkerOutcome outcome;
    if (!worker.message.empty() && worker.message[0] == kRecordTag && WIFEXITED(status) &&
        WEXITSTATUS(status) == kWorkerDone) {
        try {
            outcome.record = deserialize(worker.message);
            return outcome;
        } catch (const Exception& error) {
            outcome.failure = error.what();
            return outcome;
        }
    }
    if (!worker.message.empty() && worker.message[0] == kFailureTag) {
        outcome.failure = worker.message.substr(1);
    } else if (WIFSIGNALED(status)) {
        outcome.failure = "killed by signal " + std::to_string(WTERMSIG(status));
    } else {
        outcome.failure = "exited with status " + std::to_string(WEXITSTATUS(status)) + " without a result";
    }
    return outcome;
}

}  // namespace

void runInWorkers(std::size_t count, unsigned jobs, const std::function<RunRecord(std::size_t)>& work,
                  const std::function<void(std::size_t, const WorkerOutcome&)>& done, const std::function<void()>& idle) {
    std::vector<Worker> active;
    std::size_t next = 0;
    while (next < count || !active.empty()) {
        while (next < count && active.size() < jobs) {
            int fds[2];
            CMGP_THROW_UNLESS(::pipe(fds) == 0, "cannot create a pipe: " << std::strerror(errno));
            std::cout.flush();
            std::cerr.flush();
            const pid_t pid = ::fork();
            CMGP_THROW_UNLESS(pid >= 0, "cannot start a worker process: " << std::strerror(errno));
            if (pid == 0) {
                ::close(fds[0]);
                for (const Worker& other : active) ::close(other.fd);
                workerMain(fds[1], next, work);
            }
            ::close(fds[1]);
            active.push_back({next, pid, fds[0], {}});
            ++next;
        }
        std::vector<pollfd> polled;
        for (const Worker& worker : active) polled.push_back({worker.fd, POLLIN, 0});
        const int ready = ::poll(polled.data(), polled.size(), kIdlePeriodMilliseconds);
        CMGP_THROW_UNLESS(ready >= 0 || errno == EINTR, "cannot wait for the workers: " << std::strerror(errno));
        idle();
        if (ready <= 0) continue;
        for (std::size_t k = polled.size(); k-- > 0;) {
            if ((polled[k].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
            char buffer[kReadChunk];
            const ssize_t n = ::read(active[k].fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n > 0) {
                active[k].message.append(buffer, static_cast<std::size_t>(n));
                continue;
            }
            Worker worker = active[k];
            active.erase(active.begin() + static_cast<std::ptrdiff_t>(k));
            done(worker.index, finish(worker));
        }
    }
}

}  // namespace cmgp::cli
