// The diagnostic codes are a documented interface: every code the sources report is in docs/formats.md's
// table, and the table lists no code the sources never report.
#include "TestSupport.h"

#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <set>
#include <sstream>

namespace ppfx::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::set<std::string> codesInSources() {
    std::set<std::string> codes;
    const std::regex re("\"(PP[A-Z][0-9]{3})\"");
    for (const char* root : {"pp", "effects", "deferred", "viewer"}) {
        for (const auto& e : std::filesystem::recursive_directory_iterator(sourceDir() / root)) {
            const auto ext = e.path().extension();
            if (ext != ".cpp" && ext != ".h") {
                continue;
            }
            const std::string text = slurp(e.path());
            for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) {
                codes.insert((*it)[1]);
            }
        }
    }
    return codes;
}

std::set<std::string> codesInDocs() {
    std::set<std::string> codes;
    const std::string text = slurp(sourceDir() / "docs/formats.md");
    const std::regex re("\\n\\| (PP[A-Z][0-9]{3}) \\|");
    for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) {
        codes.insert((*it)[1]);
    }
    return codes;
}

TEST(DocsCodesTest, EveryReportedCodeIsDocumented) {
    const std::set<std::string> docs = codesInDocs();
    ASSERT_GT(docs.size(), 40u);
    for (const std::string& c : codesInSources()) {
        EXPECT_TRUE(docs.count(c)) << c << " is reported by the sources but missing from docs/formats.md";
    }
}

TEST(DocsCodesTest, EveryDocumentedCodeIsReported) {
    const std::set<std::string> src = codesInSources();
    for (const std::string& c : codesInDocs()) {
        EXPECT_TRUE(src.count(c)) << c << " is documented in docs/formats.md but no source reports it";
    }
}

} // namespace
} // namespace ppfx::test
