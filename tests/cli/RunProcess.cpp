#include "RunProcess.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <poll.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace ppfx::test {

namespace {

void closeFd(int& fd) {
    if (fd >= 0) {
        ::close(fd);
        fd = -1;
    }
}

} // namespace

std::string commandLine(const std::string& program, const std::vector<std::string>& args) {
    auto quote = [](const std::string& s) {
        if (!s.empty() && s.find_first_of(" \t\n'\"\\$") == std::string::npos) {
            return s;
        }
        std::string q = "'";
        for (char c : s) {
            q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        }
        return q + "'";
    };
    std::string line = quote(program);
    for (const std::string& a : args) {
        line += " " + quote(a);
    }
    return line;
}

namespace {

struct Spawned {
    int pid = -1;
    int in = -1; // the parent's ends of the three pipes
    int out = -1;
    int err = -1;
};

// Starts the child with its three standard streams on pipes. On failure, fills result (startFailed, 127).
Spawned spawn(const std::string& program, const std::vector<std::string>& args, const ProcessOptions& options,
              ProcessResult& result) {
    // Everything the child needs is prepared before fork: after it, only async-signal-safe calls.
    std::vector<std::string> storage;
    storage.push_back(program);
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) {
        argv.push_back(s.data());
    }
    argv.push_back(nullptr);
    std::vector<std::string> envStorage;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry(*e);
        const std::string name = entry.substr(0, entry.find('='));
        bool replaced = false;
        for (const std::string& x : options.extraEnvironment) {
            replaced = replaced || x.substr(0, x.find('=')) == name;
        }
        if (!replaced) {
            envStorage.push_back(entry);
        }
    }
    envStorage.insert(envStorage.end(), options.extraEnvironment.begin(), options.extraEnvironment.end());
    std::vector<char*> envp;
    for (std::string& s : envStorage) {
        envp.push_back(s.data());
    }
    envp.push_back(nullptr);
    const char* cwd = options.workingDirectory.empty() ? nullptr : options.workingDirectory.c_str();

    Spawned s;
    int outPipe[2] = {-1, -1};
    int errPipe[2] = {-1, -1};
    int inPipe[2] = {-1, -1};
    if (::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0 ||
        ::pipe2(inPipe, O_CLOEXEC) != 0) {
        for (int* p : {outPipe, errPipe, inPipe}) {
            closeFd(p[0]);
            closeFd(p[1]);
        }
        result.startFailed = true;
        result.exitCode = 127;
        result.err = std::string("pipe: ") + std::strerror(errno);
        return s;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
        for (int* p : {outPipe, errPipe, inPipe}) {
            closeFd(p[0]);
            closeFd(p[1]);
        }
        result.startFailed = true;
        result.exitCode = 127;
        result.err = std::string("fork: ") + std::strerror(errno);
        return s;
    }
    if (pid == 0) {
        // The child: its own process group, so a timeout can kill what it started too.
        ::setpgid(0, 0);
        ::dup2(inPipe[0], STDIN_FILENO);
        ::dup2(outPipe[1], STDOUT_FILENO);
        ::dup2(errPipe[1], STDERR_FILENO);
        if (cwd != nullptr && ::chdir(cwd) != 0) {
            static const char msg[] = "runProcess: chdir failed\n";
            (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
            ::_exit(127);
        }
        if (options.addressSpaceBytes > 0) {
            const rlimit limit{options.addressSpaceBytes, options.addressSpaceBytes};
            ::setrlimit(RLIMIT_AS, &limit);
        }
        ::execve(argv[0], argv.data(), envp.data());
        // Async-signal-safe: the message and errno in decimal, by hand.
        const int e = errno;
        char msg[64] = "runProcess: exec failed, errno ";
        std::size_t n = std::strlen(msg);
        char digits[12];
        int d = 0;
        for (int v = e; d == 0 || v > 0; v /= 10) {
            digits[d++] = static_cast<char>('0' + v % 10);
        }
        while (d > 0) {
            msg[n++] = digits[--d];
        }
        msg[n++] = '\n';
        (void)!::write(STDERR_FILENO, msg, n);
        ::_exit(127);
    }
    closeFd(inPipe[0]);
    closeFd(outPipe[1]);
    closeFd(errPipe[1]);
    s.pid = pid;
    s.in = inPipe[1];
    s.out = outPipe[0];
    s.err = errPipe[0];
    return s;
}

// Feeds stdin, then reads both output streams until they close or the deadline passes (the child is then
// killed). Closes the three descriptors.
void collect(Spawned& s, const ProcessOptions& options, std::chrono::steady_clock::time_point deadline,
             ProcessResult& result) {
    // Feed stdin (small texts only: written before reading, then closed).
    if (!options.stdinText.empty()) {
        std::signal(SIGPIPE, SIG_IGN);
        std::size_t done = 0;
        while (done < options.stdinText.size()) {
            const ssize_t n = ::write(s.in, options.stdinText.data() + done, options.stdinText.size() - done);
            if (n < 0 && errno == EINTR) {
                continue;
            }
            if (n <= 0) {
                break;
            }
            done += static_cast<std::size_t>(n);
        }
    }
    closeFd(s.in);

    int fds[2] = {s.out, s.err};
    std::string* sinks[2] = {&result.out, &result.err};
    char buf[65536];
    while (fds[0] >= 0 || fds[1] >= 0) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            result.timedOut = true;
            ::kill(-s.pid, SIGKILL);
            ::kill(s.pid, SIGKILL);
            break;
        }
        pollfd pfd[2];
        int count = 0;
        int which[2];
        for (int i = 0; i < 2; ++i) {
            if (fds[i] >= 0) {
                pfd[count] = pollfd{fds[i], POLLIN, 0};
                which[count] = i;
                ++count;
            }
        }
        const int r = ::poll(pfd, static_cast<nfds_t>(count),
                             static_cast<int>(std::min<long long>(left.count(), 1000)));
        if (r < 0) {
            if (errno == EINTR) {
                continue;
            }
            break;
        }
        for (int k = 0; k < count; ++k) {
            if ((pfd[k].revents & (POLLIN | POLLHUP | POLLERR)) == 0) {
                continue;
            }
            const int i = which[k];
            const ssize_t n = ::read(fds[i], buf, sizeof buf);
            if (n > 0) {
                sinks[i]->append(buf, static_cast<std::size_t>(n));
            } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
                closeFd(fds[i]);
            }
        }
    }
    closeFd(fds[0]);
    closeFd(fds[1]);
    s.out = -1;
    s.err = -1;
}

// Waits for the child and records how it ended.
void reap(int pid, ProcessResult& result) {
    int status = 0;
    rusage usage{};
    while (::wait4(pid, &status, 0, &usage) < 0) {
        if (errno != EINTR) {
            result.exitCode = -1;
            return;
        }
    }
    result.maxResidentKiB = usage.ru_maxrss; // kB on Linux
    if (WIFEXITED(status)) {
        result.exitCode = WEXITSTATUS(status);
        if (result.exitCode == 127 && result.err.find("runProcess: exec failed") != std::string::npos) {
            result.startFailed = true;
        }
    } else if (WIFSIGNALED(status)) {
        result.signal = WTERMSIG(status);
        result.exitCode = -1;
    }
}

std::chrono::steady_clock::time_point deadlineOf(const ProcessOptions& options) {
    return std::chrono::steady_clock::now() +
           std::chrono::milliseconds(static_cast<long long>(options.timeoutSeconds * 1000.0));
}

} // namespace

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const ProcessOptions& options) {
    ProcessResult result;
    const auto deadline = deadlineOf(options);
    Spawned s = spawn(program, args, options, result);
    if (s.pid < 0) {
        return result;
    }
    collect(s, options, deadline, result);
    reap(s.pid, result);
    return result;
}

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& args,
                           const ProcessOptions& options) {
    const auto deadline = deadlineOf(options);
    Spawned s = spawn(program, args, options, result_);
    pid_ = s.pid;
    if (pid_ >= 0) {
        collector_ =
            std::thread([this, s, options, deadline]() mutable { collect(s, options, deadline, result_); });
    }
}

ChildProcess::~ChildProcess() {
    if (pid_ >= 0 && !reaped_) {
        kill(SIGKILL);
        wait();
    }
}

void ChildProcess::kill(int signal) const {
    if (pid_ >= 0 && !reaped_) {
        ::kill(-pid_, signal);
        ::kill(pid_, signal);
    }
}

ProcessResult ChildProcess::wait() {
    if (collector_.joinable()) {
        collector_.join();
    }
    if (pid_ >= 0 && !reaped_) {
        reap(pid_, result_);
        reaped_ = true;
    }
    return result_;
}

std::optional<long long> procStatusKiB(int pid, const std::string& field) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    const std::string key = field + ":";
    while (std::getline(in, line)) {
        if (line.compare(0, key.size(), key) == 0) {
            return std::stoll(line.substr(key.size())); // "VmRSS:\t  123456 kB"
        }
    }
    return std::nullopt;
}

} // namespace ppfx::test
