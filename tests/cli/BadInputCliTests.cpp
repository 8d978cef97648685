// The bad-input corpus (tests/badinput): every case runs one ppfx command on a folder of broken inputs and
// must end with exactly the expected error, the expected exit code, no crash and no hang, and the folder
// exactly as it was: no output, no temporary, every input unchanged (compared byte for byte, links and FIFOs
// included). Cases that only fail once a GL context exists form the suite "Gl" (labels cli;gl;badinput), the
// others "Cpu" (cli;cpu;badinput).
#include "BadInputCase.h"
#include "CliSupport.h"

#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace ppfx::test;

fs::path corpusRoot() {
    return sourceDir() / "tests" / "badinput";
}

// What a folder holds, recursively: per relative path its kind and, for files, the bytes; for links, the
// target. Two equal snapshots mean nothing was written, removed or changed.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> s;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        const fs::path rel = fs::relative(it->path(), dir);
        const fs::file_status st = it->symlink_status();
        if (fs::is_symlink(st)) {
            s[rel.string()] = "link -> " + fs::read_symlink(it->path()).string();
        } else if (fs::is_directory(st)) {
            s[rel.string()] = "folder";
        } else if (fs::is_regular_file(st)) {
            s[rel.string()] = "file " + fileBytes(it->path()).value_or("<unreadable>");
        } else {
            s[rel.string()] = "other"; // a FIFO: never opened, it would block
        }
    }
    return s;
}

std::string differences(const std::map<std::string, std::string>& before,
                        const std::map<std::string, std::string>& after) {
    std::ostringstream d;
    for (const auto& [path, what] : after) {
        const auto b = before.find(path);
        if (b == before.end()) {
            d << "  left behind: " << path << "\n";
        } else if (b->second != what) {
            d << "  changed: " << path << "\n";
        }
    }
    for (const auto& [path, what] : before) {
        if (after.count(path) == 0) {
            d << "  removed: " << path << "\n";
        }
    }
    return d.str();
}

int countOf(const std::string& text, const std::string& needle) {
    int n = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
        ++n;
    }
    return n;
}

std::vector<BadInputCase> casesOf(bool gl) {
    std::vector<BadInputCase> out;
    for (BadInputCase& c : loadBadInputCases(corpusRoot() / "cases")) {
        if (c.gl == gl) {
            out.push_back(std::move(c));
        }
    }
    return out;
}

std::string testName(const ::testing::TestParamInfo<BadInputCase>& info) {
    std::string n = info.param.name;
    for (char& ch : n) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) {
            ch = '_';
        }
    }
    return n;
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, IsRejectedWithOneClearErrorAndNothingWritten) {
    const BadInputCase& c = GetParam();
    ASSERT_TRUE(c.problem.empty()) << c.dir << ": " << c.problem;
    for (const std::vector<std::string>& m : c.makes) {
        if (m.front() == "unreadable" && ::geteuid() == 0) {
            GTEST_SKIP() << "run as root, who may read a file without permissions";
        }
    }
    const fs::path dir = scratchDir("badinput-" + c.name);
    std::error_code ec;
    fs::copy(corpusRoot() / "common", dir, fs::copy_options::recursive, ec);
    ASSERT_FALSE(ec) << ec.message();
    for (const auto& e : fs::directory_iterator(c.dir)) {
        if (e.path().filename() != "case.txt") {
            fs::copy(e.path(), dir / e.path().filename(),
                     fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
            ASSERT_FALSE(ec) << e.path() << ": " << ec.message();
        }
    }
    const std::string made = makeInputs(c, dir);
    ASSERT_TRUE(made.empty()) << c.name << ": " << made;

    const auto before = snapshot(dir);
    ProcessOptions o;
    o.workingDirectory = dir.string();
    o.timeoutSeconds = 120.0;
    o.extraEnvironment = c.env;
    const ProcessResult r = runProcess(ppfxBinary().string(), c.args, o);
    const std::string what = c.name + ": " + c.what + "\n" + describe(c.args, r);

    EXPECT_FALSE(r.timedOut) << "hung\n" << what;
    EXPECT_EQ(r.signal, 0) << "crashed\n" << what;
    EXPECT_EQ(r.exitCode, c.exitCode) << what;
    const std::string expected = c.severity + "[" + c.code + "]";
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected " << expected << "\n" << what;
    EXPECT_EQ(countOf(r.err, "error["), c.errors) << "expected " << c.errors << " error(s)\n" << what;
    for (const std::string& s : c.stderrHas) {
        EXPECT_NE(r.err.find(s), std::string::npos) << "expected '" << s << "' in stderr\n" << what;
    }
    for (const char* crash : {"Sanitizer", "terminate called", "Assertion", "Segmentation"}) {
        EXPECT_EQ(r.err.find(crash), std::string::npos) << what;
    }
    const std::string diff = differences(before, snapshot(dir));
    EXPECT_TRUE(diff.empty()) << "the folder changed:\n" << diff << what;
}

INSTANTIATE_TEST_SUITE_P(Cpu, BadInput, ::testing::ValuesIn(casesOf(false)), testName);
INSTANTIATE_TEST_SUITE_P(Gl, BadInput, ::testing::ValuesIn(casesOf(true)), testName);

// The corpus is what the issue asked for: at least 60 named cases, every one with an explanation.
TEST(BadInputCorpus, HoldsAtLeastSixtyDescribedCases) {
    const std::vector<BadInputCase> all = loadBadInputCases(corpusRoot() / "cases");
    EXPECT_GE(all.size(), 60u);
}

} // namespace
