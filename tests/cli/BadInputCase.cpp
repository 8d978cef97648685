#include "BadInputCase.h"

#include "CliSupport.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace ppfx::test {

namespace {

std::vector<std::string> words(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string w; in >> w;) {
        out.push_back(w);
    }
    return out;
}

std::string trimmed(const std::string& s) {
    const std::size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) {
        return {};
    }
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// {source} and {effects} name the repository's folders, so that a case can run a shipped chain.
std::string expanded(std::string arg) {
    const std::pair<std::string, std::string> vars[] = {{"{source}", sourceDir().string()},
                                                        {"{effects}", (sourceDir() / "effects").string()}};
    for (const auto& [key, value] : vars) {
        for (std::size_t at = arg.find(key); at != std::string::npos; at = arg.find(key, at + value.size())) {
            arg.replace(at, key.size(), value);
        }
    }
    return arg;
}

BadInputCase parseCase(const std::filesystem::path& dir) {
    BadInputCase c;
    c.name = dir.filename().string();
    c.dir = dir;
    std::ifstream in(dir / "case.txt");
    if (!in) {
        c.problem = "no case.txt";
        return c;
    }
    int lineNo = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        line = trimmed(line);
        if (line.empty()) {
            continue;
        }
        if (line[0] == '#') {
            if (c.what.empty()) {
                c.what = trimmed(line.substr(1));
            }
            continue;
        }
        const std::size_t colon = line.find(':');
        if (colon == std::string::npos) {
            c.problem = "case.txt:" + std::to_string(lineNo) + ": expected 'key: value'";
            return c;
        }
        const std::string key = trimmed(line.substr(0, colon));
        const std::string value = trimmed(line.substr(colon + 1));
        if (key == "run") {
            for (const std::string& w : words(value)) {
                c.args.push_back(expanded(w));
            }
        } else if (key == "exit") {
            c.exitCode = std::stoi(value);
        } else if (key == "code") {
            c.code = value;
        } else if (key == "warning") {
            // A silent mistake made loud: the command succeeds (exit 0, no error unless said) but warns.
            c.code = value;
            c.severity = "warning";
            c.exitCode = 0;
            c.errors = 0;
        } else if (key == "errors") {
            c.errors = std::stoi(value);
        } else if (key == "stderr") {
            c.stderrHas.push_back(value);
        } else if (key == "make") {
            c.makes.push_back(words(value));
        } else if (key == "env") {
            c.env.push_back(value);
        } else if (key == "gl") {
            c.gl = value == "yes";
        } else {
            c.problem = "case.txt:" + std::to_string(lineNo) + ": unknown key '" + key + "'";
            return c;
        }
    }
    if (c.args.empty() || c.code.empty() || c.what.empty()) {
        c.problem = "case.txt needs a '# what it is' line, 'run:' and 'code:'";
    }
    return c;
}

bool writeBytes(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << bytes;
    return static_cast<bool>(out);
}

std::string makeOne(const std::vector<std::string>& m, const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    const auto need = [&](std::size_t n) { return m.size() == n + 1; };
    const std::string& what = m.front();
    std::error_code ec;
    if (what == "empty" && need(1)) {
        return writeBytes(dir / m[1], "") ? "" : "cannot write " + m[1];
    }
    if (what == "dir" && need(1)) {
        fs::create_directories(dir / m[1], ec);
        return ec ? ec.message() : "";
    }
    if (what == "unreadable" && need(1)) { // the runner skips such cases for root, who reads every file
        fs::permissions(dir / m[1], fs::perms::none, ec);
        return ec ? ec.message() : "";
    }
    if (what == "fifo" && need(1)) {
        return ::mkfifo((dir / m[1]).c_str(), 0644) == 0 ? "" : "mkfifo failed";
    }
    if (what == "symlink" && need(2)) {
        fs::create_symlink(m[2], dir / m[1], ec);
        return ec ? ec.message() : "";
    }
    if (what == "hardlink" && need(2)) {
        fs::create_hard_link(dir / m[2], dir / m[1], ec);
        return ec ? ec.message() : "";
    }
    if (what == "copy" && need(2)) {
        fs::copy_file(dir / m[1], dir / m[2], ec);
        return ec ? ec.message() : "";
    }
    if (what == "truncate" && need(3)) {
        const std::optional<std::string> src = fileBytes(dir / m[1]);
        const std::size_t n = std::stoul(m[2]);
        if (!src || src->size() <= n) {
            return "truncate: " + m[1] + " is missing or not longer than " + m[2] + " bytes";
        }
        return writeBytes(dir / m[3], src->substr(0, n)) ? "" : "cannot write " + m[3];
    }
    if (what == "patch" && need(3)) {
        std::optional<std::string> bytes = fileBytes(dir / m[1]);
        const std::size_t at = std::stoul(m[2]);
        const std::string& hex = m[3];
        if (!bytes || hex.size() % 2 != 0 || at + hex.size() / 2 > bytes->size()) {
            return "patch: bad offset or hex for " + m[1];
        }
        for (std::size_t i = 0; i < hex.size() / 2; ++i) {
            (*bytes)[at + i] = static_cast<char>(std::stoi(hex.substr(2 * i, 2), nullptr, 16));
        }
        return writeBytes(dir / m[1], *bytes) ? "" : "cannot write " + m[1];
    }
    if (what == "random" && need(2)) {
        // xorshift seeded by the name: the same bytes on every run.
        std::uint64_t s = std::hash<std::string>{}(m[1]) | 1;
        std::string bytes(std::stoul(m[2]), '\0');
        for (char& b : bytes) {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            b = static_cast<char>(s >> 56);
        }
        return writeBytes(dir / m[1], bytes) ? "" : "cannot write " + m[1];
    }
    if (what == "image" && need(4)) {
        const int w = std::stoi(m[2]);
        const int h = std::stoi(m[3]);
        const int ch = std::stoi(m[4]);
        const bool ok =
            writeTestImage(dir / m[1], w, h, ch, image::PixelType::U8, image::Encoding::Srgb,
                           [](int x, int y, int c) { return ((x * 5 + y * 3 + c * 7) % 16) / 15.0f; });
        return ok ? "" : "cannot write image " + m[1];
    }
    if (what == "includes" && need(2)) {
        const int depth = std::stoi(m[2]);
        const std::string stem = fs::path(m[1]).stem().string();
        for (int i = 0; i <= depth; ++i) {
            const std::string name = i == 0 ? m[1] : stem + "-" + std::to_string(i) + ".glsl";
            const std::string next = stem + "-" + std::to_string(i + 1) + ".glsl";
            const std::string text = i < depth ? "#include \"" + next + "\"\n" : "// the deepest file\n";
            if (!writeBytes(dir / name, text)) {
                return "cannot write " + name;
            }
        }
        return "";
    }
    if (what == "passes" && need(3)) {
        std::string text = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n";
        for (int i = 0, n = std::stoi(m[2]); i < n; ++i) {
            text += "  <Pass Material=\"" + m[3] + "\" />\n";
        }
        return writeBytes(dir / m[1], text + "</PostProcess>\n") ? "" : "cannot write " + m[1];
    }
    if (what == "kernel" && need(2)) {
        // A blur material with COUNT taps, TAPS defined to match: an array no GPU has uniform space for.
        const int n = std::stoi(m[2]);
        std::string text = "<?xml version=\"1.0\"?>\n<Material Version=\"1\">\n  <Shader "
                           "Fragment=\"postprocess/ColorBlur.frag\">\n    <Define Name=\"TAPS\" Value=\"" +
                           m[2] + "\" />\n  </Shader>\n  <Float Name=\"BloomScale\">1.0</Float>\n";
        for (int i = 0; i < n; ++i) {
            const std::string k = std::to_string(i);
            text += "  <Float2 Name=\"PixelKernel[" + k + "]\">" + k + " 0</Float2>\n";
        }
        for (int i = 0; i < n; ++i) {
            text += "  <Float Name=\"BlurWeight[" + std::to_string(i) + "]\">0.00001</Float>\n";
        }
        return writeBytes(dir / m[1], text + "</Material>\n") ? "" : "cannot write " + m[1];
    }
    return "unknown or malformed make line: " + what;
}

} // namespace

std::vector<BadInputCase> loadBadInputCases(const std::filesystem::path& root) {
    std::vector<BadInputCase> cases;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(root, ec)) {
        if (e.is_directory()) {
            cases.push_back(parseCase(e.path()));
        }
    }
    std::sort(cases.begin(), cases.end(),
              [](const BadInputCase& a, const BadInputCase& b) { return a.name < b.name; });
    return cases;
}

std::string makeInputs(const BadInputCase& c, const std::filesystem::path& dir) {
    for (const std::vector<std::string>& m : c.makes) {
        if (m.empty()) {
            return "empty make line";
        }
        try {
            if (std::string problem = makeOne(m, dir); !problem.empty()) {
                return problem;
            }
        } catch (const std::exception& e) { // std::stoi on a malformed number
            return "make " + m.front() + ": " + e.what();
        }
    }
    return "";
}

} // namespace ppfx::test
