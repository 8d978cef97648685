// Runs a program as a child process (fork/exec) and captures its standard output, standard error and exit
// status. Used by the end-to-end tests of the ppfx command.
#pragma once

#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace ppfx::test {

struct ProcessResult {
    int exitCode = -1;            // the child's exit status; -1 when it did not exit normally
    int signal = 0;               // the signal that ended it, 0 when it exited
    bool timedOut = false;        // killed after the timeout
    bool startFailed = false;     // fork or exec failed (exitCode is then 127)
    long long maxResidentKiB = 0; // its peak resident memory (ru_maxrss of wait4), 0 when unknown
    std::string out;              // everything it wrote to stdout
    std::string err;              // everything it wrote to stderr
};

struct ProcessOptions {
    std::string workingDirectory; // empty: the current one
    double timeoutSeconds = 120.0;
    std::string stdinText; // written to the child's stdin, which is then closed
    std::vector<std::string>
        extraEnvironment; // "NAME=VALUE" entries added to (or replacing in) the environment
    // RLIMIT_AS of the child, 0: unchanged. Allocations past it fail, as they would on a machine out of
    // memory.
    unsigned long addressSpaceBytes = 0;
};

// Runs program (a path, not looked up in PATH) with args (argv[1..]). Never throws; a failure to start is
// reported in the result.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const ProcessOptions& options = {});

// A child that runs while the caller watches it (samples its memory, waits for its files, kills it). Its
// output is collected on a thread from the start, so a chatty child never blocks on a full pipe meanwhile.
// The timeout of options counts from the start; the destructor kills and reaps a child still running.
class ChildProcess {
public:
    ChildProcess(const std::string& program, const std::vector<std::string>& args,
                 const ProcessOptions& options = {});
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ~ChildProcess();

    // -1 when it did not start (wait() then says why).
    [[nodiscard]] int pid() const { return pid_; }
    // Sends signal to the child and what it started, unless it has been waited for (its PID may be reused).
    void kill(int signal) const;
    // Waits for the exit and returns what it wrote; the second call returns the same result.
    ProcessResult wait();

private:
    int pid_ = -1;
    bool reaped_ = false;
    ProcessResult result_;
    std::thread collector_;
};

// A number of kB from the child's /proc/PID/status, e.g. "VmRSS" (resident now) or "VmHWM" (the peak);
// nullopt once the process has exited (a zombie has no memory lines) or where /proc is missing.
std::optional<long long> procStatusKiB(int pid, const std::string& field);

// A shell-like rendering of a command line, for failure messages.
std::string commandLine(const std::string& program, const std::vector<std::string>& args);

} // namespace ppfx::test
