// The effect library's documentation keeps up with the library: a page and a gallery picture per effect, and
// every special class listed.
#include "TestSupport.h"
#include "classes/Builtins.h"
#include "effects/DeferredClasses.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(DocsEffectsTest, EveryEffectHasAPageAPictureAndARowInTheIndex) {
    const std::string index = slurp(sourceDir() / "docs/effects.md");
    int count = 0;
    for (const auto& e : fs::directory_iterator(sourceDir() / "effects")) {
        if (e.path().extension() != ".pp") {
            continue;
        }
        ++count;
        const std::string name = e.path().stem().string();
        EXPECT_TRUE(fs::exists(sourceDir() / "docs/effects" / (name + ".md")))
            << "no docs/effects/" << name << ".md";
        EXPECT_TRUE(fs::exists(sourceDir() / "docs/gallery" / (name + ".png")))
            << "no gallery picture of " << name << " (run make gallery)";
        EXPECT_NE(index.find("(effects/" + name + ".md)"), std::string::npos)
            << name << " missing from docs/effects.md";
    }
    EXPECT_EQ(count, 41);
}

TEST(DocsEffectsTest, EverySpecialClassIsListed) {
    runtime::Registries r;
    effects::registerBuiltins(r);
    deferred::registerDeferredClasses(r);
    const std::string index = slurp(sourceDir() / "docs/effects.md");
    ASSERT_GE(r.classes.names().size(), 36u);
    for (const std::string& c : r.classes.names()) {
        EXPECT_NE(index.find("| " + c + " |"), std::string::npos) << c << " missing from docs/effects.md";
    }
}

} // namespace
} // namespace ppfx::test
