// One case of the bad-input corpus (tests/badinput/README.md): a folder under tests/badinput/cases holding
// the inputs and a case.txt that says which ppfx command to run on them and how it must fail. The runner
// (BadInputCliTests.cpp) copies the shared inputs (tests/badinput/common) and the case's files into a fresh
// folder, makes the inputs that cannot be committed (FIFOs, links, folders, generated files), runs the
// command there and checks the outcome.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace ppfx::test {

struct BadInputCase {
    std::string name;                   // the folder's name, e.g. "chain-unclosed-element"
    std::filesystem::path dir;          // the case's folder
    std::string what;                   // the first comment line of case.txt
    std::vector<std::string> args;      // ppfx's arguments, run in the scratch folder
    int exitCode = 1;                   // expected exit status
    std::string code;                   // the diagnostic code the error (or warning) must carry
    std::string severity = "error";     // "warning" for a case whose command succeeds with a warning
    int errors = 1;                     // how many "error[" lines stderr must hold
    std::vector<std::string> stderrHas; // substrings stderr must contain (file:line:col, the message)
    std::vector<std::vector<std::string>> makes; // generator lines (see makeInputs)
    std::vector<std::string> env;                // extra "NAME=VALUE" entries
    bool gl = false;                             // the failure is only reached with a GL context
    std::string problem;                         // non-empty when case.txt itself is malformed
};

// gtest prints a case by its name.
inline void PrintTo(const BadInputCase& c, std::ostream* os) {
    *os << c.name;
}

// Every case under root (sorted by name); malformed case files are returned with `problem` set, so that
// their test fails instead of vanishing.
std::vector<BadInputCase> loadBadInputCases(const std::filesystem::path& root);

// Runs the case's generator lines in dir. Returns an error message, empty on success.
//   empty NAME                 a zero-length file
//   dir NAME                   a folder
//   unreadable NAME            takes every permission away (such cases are skipped when run as root)
//   fifo NAME                  a named pipe (reading it would block forever)
//   symlink NAME TARGET        a symbolic link
//   hardlink NAME TARGET       a second name of an existing file
//   copy SRC NAME              a copy of a file
//   truncate SRC BYTES NAME    the first BYTES bytes of SRC
//   patch FILE OFFSET HEX      overwrites bytes of FILE at OFFSET (corrupting a valid file in place)
//   random NAME BYTES          deterministic pseudo-random bytes (seeded by the name)
//   image NAME W H CHANNELS    an 8-bit sRGB image written by ppfx's own writer (type from the extension)
//   includes NAME DEPTH        NAME includes NAME-1.glsl, which includes NAME-2.glsl, ... DEPTH levels deep
//   passes NAME COUNT MATERIAL a chain of COUNT passes of MATERIAL
//   kernel NAME COUNT          a blur material of COUNT taps (PixelKernel and BlurWeight arrays)
std::string makeInputs(const BadInputCase& c, const std::filesystem::path& dir);

} // namespace ppfx::test
