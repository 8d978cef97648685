// Runs a program as a child process (fork/exec) and captures its standard output, standard error and exit
// status. Used by the end-to-end tests of the ppfx command.
#pragma once

#include <string>
#include <vector>

namespace ppfx::test {

struct ProcessResult {
    int exitCode = -1;        // the child's exit status; -1 when it did not exit normally
    int signal = 0;           // the signal that ended it, 0 when it exited
    bool timedOut = false;    // killed after the timeout
    bool startFailed = false; // fork or exec failed (exitCode is then 127)
    std::string out;          // everything it wrote to stdout
    std::string err;          // everything it wrote to stderr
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

// A shell-like rendering of a command line, for failure messages.
std::string commandLine(const std::string& program, const std::vector<std::string>& args);

} // namespace ppfx::test
