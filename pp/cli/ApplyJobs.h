// The work list of `ppfx apply`: which input goes to which output. One input and an output file is the
// single-image form; several inputs (-i repeated, --input-list) write each into an output folder, named after
// the input. --shard K/N keeps every N-th job from the K-th (0-based) so N independent processes (GNU
// parallel, Slurm array tasks, Kubernetes Indexed Jobs) split one list without talking to each other, and
// --skip-existing drops jobs whose output is already there (a killed batch resumes). Decided before any
// image is read, so a bad list costs nothing.
#pragma once

#include "base/Diagnostic.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::cli {

struct ApplyJob {
    std::string input;
    std::string output;
};

struct Shard {
    int index = 0; // 0 <= index < count
    int count = 1;
};

// "K/N" with 0 <= K < N; nullopt for anything else.
std::optional<Shard> parseShard(const std::string& text);

struct JobListOptions {
    std::vector<std::string> inputs; // -i, in order
    std::string inputList;           // --input-list: one path per line ('#' comments, blank lines skipped)
    std::string output;              // -o: a file (one input) or a folder
    std::string extension; // --ext: the output type in folder mode (".png"); empty keeps the input's
    Shard shard;
    bool skipExisting = false;
};

struct JobList {
    std::vector<ApplyJob> jobs;
    bool batch = false;      // folder mode: per-job failures do not stop the others
    std::size_t skipped = 0; // dropped by --skip-existing
    std::size_t total = 0;   // jobs before --shard and --skip-existing
};

// Errors (nothing is read or written then): PPR013 (an unreadable or empty input list, no input, an output
// folder that is a file, two inputs that would write the same output), PPI005 (an output type ppfx cannot
// write), PPR003 (an output that would overwrite an input).
std::optional<JobList> buildJobList(const JobListOptions& o, Diagnostics& diags);

} // namespace ppfx::cli
