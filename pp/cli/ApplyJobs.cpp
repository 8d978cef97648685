#include "cli/ApplyJobs.h"

#include "image/ImageFile.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>

namespace ppfx::cli {

namespace fs = std::filesystem;

std::optional<Shard> parseShard(const std::string& text) {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) {
        return std::nullopt;
    }
    Shard s;
    const char* b = text.data();
    const auto [pk, ek] = std::from_chars(b, b + slash, s.index);
    const auto [pn, en] = std::from_chars(b + slash + 1, b + text.size(), s.count);
    if (ek != std::errc() || pk != b + slash || en != std::errc() || pn != b + text.size() || s.count < 1 ||
        s.index < 0 || s.index >= s.count) {
        return std::nullopt;
    }
    return s;
}

namespace {

bool readInputList(const std::string& path, std::vector<std::string>& out, Diagnostics& diags) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) { // a FIFO would block, a folder reads as empty
        diags.error("PPR013", SourceLocation{path, 0, 0},
                    std::filesystem::exists(path, ec)
                        ? "cannot read the input list: not a regular file (a folder, a pipe or a device)"
                        : "cannot read the input list: no such file");
        return false;
    }
    std::ifstream in(path);
    if (!in) {
        diags.error("PPR013", SourceLocation{path, 0, 0}, "cannot read the input list");
        return false;
    }
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') {
            continue;
        }
        const std::size_t last = line.find_last_not_of(" \t");
        std::string p = line.substr(first, last - first + 1);
        // Relative names in a list are relative to the list's folder, so a list travels with its images.
        if (fs::path(p).is_relative()) {
            p = (fs::path(path).parent_path() / p).lexically_normal().string();
        }
        out.push_back(p);
    }
    return true;
}

} // namespace

std::optional<JobList> buildJobList(const JobListOptions& o, Diagnostics& diags) {
    std::vector<std::string> inputs = o.inputs;
    if (!o.inputList.empty() && !readInputList(o.inputList, inputs, diags)) {
        return std::nullopt;
    }
    if (inputs.empty()) {
        diags.error("PPR013", SourceLocation{o.inputList, 0, 0}, "no input images (the list is empty)");
        return std::nullopt;
    }
    JobList list;
    std::error_code ec;
    list.batch = inputs.size() > 1 || !o.inputList.empty() || fs::is_directory(o.output, ec);
    const SourceLocation outLoc{o.output, 0, 0};
    if (!list.batch) {
        if (!o.extension.empty()) {
            diags.error("PPR013", outLoc,
                        "--ext names the output type of a folder of outputs; -o is a file here");
            return std::nullopt;
        }
        list.jobs.push_back({inputs[0], o.output});
    } else {
        if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec)) {
            diags.error("PPR013", outLoc, "with several inputs -o must be a folder, and this is a file");
            return std::nullopt;
        }
        std::map<std::string, std::string> claimed; // output -> the input that writes it
        for (const std::string& in : inputs) {
            std::string ext = o.extension.empty() ? fs::path(in).extension().string() : o.extension;
            if (!ext.empty() && ext[0] != '.') {
                ext = "." + ext;
            }
            const std::string out = (fs::path(o.output) / fs::path(in).stem()).string() + ext;
            auto [it, fresh] = claimed.emplace(out, in);
            if (!fresh) {
                diags.error("PPR013", SourceLocation{in, 0, 0},
                            "writes the same output as '" + it->second + "' (" + out +
                                "); give the inputs distinct names");
                return std::nullopt;
            }
            list.jobs.push_back({in, out});
        }
    }
    for (const ApplyJob& j : list.jobs) {
        if (!image::isSupportedExtension(j.output)) {
            diags.error("PPI005", SourceLocation{j.output, 0, 0},
                        "unsupported output file type (use .png, .jpg, .exr, .hdr, .tif)");
            return std::nullopt;
        }
        if (image::sameFile(j.input, j.output)) {
            diags.error("PPR003", SourceLocation{j.output, 0, 0},
                        "the output would overwrite the input '" + j.input + "'; choose another name");
            return std::nullopt;
        }
    }
    list.total = list.jobs.size();
    std::vector<ApplyJob> kept;
    for (std::size_t i = 0; i < list.jobs.size(); ++i) {
        if (static_cast<int>(i % static_cast<std::size_t>(o.shard.count)) != o.shard.index) {
            continue;
        }
        if (o.skipExisting && fs::exists(list.jobs[i].output, ec)) {
            ++list.skipped;
            continue;
        }
        kept.push_back(list.jobs[i]);
    }
    list.jobs = std::move(kept);
    return list;
}

} // namespace ppfx::cli
