// docs/authoring.md, run as written: its files are written where it says, in document order, and every
// command of its `console` blocks is run in one scratch folder with ppfx and ppfx-view on the PATH
// (ppfx-view under xvfb-run); each must succeed and print exactly the lines the page shows after it, where
// "…" stands for any text (a time). So the page cannot drift from what the programs do.
#include "CliSupport.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace ppfx::test;

const char* kXvfbRun = "/usr/bin/xvfb-run";

struct Step {
    int line = 0;        // in the page, for messages
    std::string file;    // a file to write (its text in `text`), or
    std::string command; // a command to run, printing `expected`
    std::string text;
    std::vector<std::string> expected;
};

std::vector<Step> readPage(const fs::path& page) {
    std::ifstream in(page);
    std::vector<Step> steps;
    std::string line;
    std::string pendingFile;
    bool inBlock = false;
    bool console = false;
    bool fileBlock = false; // the block right after a "file:" marker
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (!inBlock && line.rfind("<!-- file: ", 0) == 0) {
            pendingFile = line.substr(11, line.find(" -->") - 11);
        } else if (!inBlock && line.rfind("```", 0) == 0) {
            inBlock = true;
            console = line == "```console";
            fileBlock = !pendingFile.empty();
            if (fileBlock) {
                steps.push_back(Step{n, pendingFile, "", "", {}});
                pendingFile.clear();
            }
        } else if (inBlock && line == "```") {
            inBlock = false;
            console = false;
            fileBlock = false;
        } else if (inBlock && console) {
            if (line.rfind("$ ", 0) == 0) {
                steps.push_back(Step{n, "", line.substr(2), "", {}});
            } else if (!steps.empty()) {
                steps.back().expected.push_back(line);
            }
        } else if (inBlock && fileBlock) {
            steps.back().text += line + "\n";
        }
    }
    return steps;
}

// A line of output against the page's line: equal but for "…", which matches any text.
bool matches(const std::string& actual, const std::string& expected) {
    const std::string ellipsis = "\u2026";
    std::size_t at = 0;
    std::size_t from = 0;
    bool first = true;
    while (true) {
        const std::size_t e = expected.find(ellipsis, from);
        const std::string piece =
            expected.substr(from, e == std::string::npos ? std::string::npos : e - from);
        if (first) {
            if (actual.compare(0, piece.size(), piece) != 0) {
                return false;
            }
            at = piece.size();
            first = false;
        } else if (e == std::string::npos) {
            return actual.size() >= at + piece.size() &&
                   actual.compare(actual.size() - piece.size(), piece.size(), piece) == 0;
        } else {
            const std::size_t found = actual.find(piece, at);
            if (found == std::string::npos) {
                return false;
            }
            at = found + piece.size();
        }
        if (e == std::string::npos) {
            return at == actual.size();
        }
        from = e + ellipsis.size();
    }
}

TEST(AuthoringDocTest, EveryStepOfTheFirstHourRunsAndPrintsWhatThePageSays) {
    if (!fs::exists(kXvfbRun)) {
        GTEST_SKIP() << kXvfbRun << " is absent (Debian package xvfb; cmake/setup-deps.sh installs it)";
    }
    const fs::path page = sourceDir() / "docs" / "authoring.md";
    const std::vector<Step> steps = readPage(page);
    ASSERT_GE(steps.size(), 10u) << "the page's steps were not found";
    const fs::path dir = scratchDir("authoring-doc");
    fs::copy_file(sourceDir() / "tests" / "data" / "sample.png", dir / "sample.png");
    const std::string path = fs::path(PPFX_BINARY).parent_path().string() + ":" +
                             fs::path(PPFX_VIEWER).parent_path().string() + ":/usr/bin:/bin";
    for (const Step& s : steps) {
        const std::string where = page.string() + ":" + std::to_string(s.line);
        if (!s.file.empty()) {
            fs::create_directories((dir / s.file).parent_path());
            std::ofstream(dir / s.file) << s.text;
            continue;
        }
        const bool viewer = s.command.rfind("ppfx-view ", 0) == 0;
        ProcessOptions o;
        o.workingDirectory = dir.string();
        o.timeoutSeconds = 120.0;
        o.extraEnvironment = {"PATH=" + path};
        const std::string shell = (viewer ? std::string("xvfb-run -a ") : std::string()) + s.command;
        const ProcessResult r = runProcess("/bin/sh", {"-c", "{ " + shell + "; } 2>&1"}, o);
        ASSERT_EQ(r.exitCode, 0) << where << ": $ " << s.command << "\n" << r.out << r.err;
        const std::vector<std::string> got = textLines(r.out);
        bool same = got.size() == s.expected.size();
        for (std::size_t i = 0; same && i < got.size(); ++i) {
            same = matches(got[i], s.expected[i]);
        }
        std::string want;
        for (const std::string& e : s.expected) {
            want += e + "\n";
        }
        EXPECT_TRUE(same) << where << ": $ " << s.command << "\nthe page says:\n"
                          << want << "it printed:\n"
                          << r.out;
    }
}

TEST(AuthoringDocTest, TheEllipsisMatchesAnyTextAndNothingElseDoes) {
    EXPECT_TRUE(matches("written in 0.21 s", "written in \u2026 s"));
    EXPECT_TRUE(matches("abc", "abc"));
    EXPECT_TRUE(matches("a-x-b", "a\u2026b"));
    EXPECT_TRUE(matches("ab", "a\u2026b"));
    EXPECT_FALSE(matches("written in 0.21 ms", "written in \u2026 s"));
    EXPECT_FALSE(matches("abcd", "abc"));
    EXPECT_FALSE(matches("xabc", "abc"));
    EXPECT_FALSE(matches("a-x-", "a\u2026b"));
}

} // namespace
