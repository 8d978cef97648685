// Every chain and material the repository ships loads cleanly: no error, no warning.
#include "TestSupport.h"
#include "classes/Builtins.h"
#include "effects/DeferredClasses.h"
#include "format/MaterialParser.h"
#include "runtime/ChainLoader.h"
#include "shader/ShaderSource.h"

#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesWithExtension(const fs::path& root, const std::string& ext) {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.is_regular_file() && e.path().extension() == ext) {
            out.push_back(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(CorpusTest, EveryShippedChainLoadsWithoutDiagnostics) {
    runtime::Registries reg;
    effects::registerBuiltins(reg);
    deferred::registerDeferredClasses(reg);
    const auto paths = format::SearchPaths::forDataDir(sourceDir().string());
    const auto chains = filesWithExtension(sourceDir() / "effects", ".pp");
    ASSERT_GE(chains.size(), 7u);
    for (const fs::path& p : chains) {
        Diagnostics d;
        auto chain = runtime::loadChains({p.string()}, paths, reg, {}, d);
        EXPECT_TRUE(chain) << p;
        EXPECT_TRUE(d.empty()) << p << ":\n" << formatDiagnostics(d);
        if (chain) {
            EXPECT_FALSE(chain->passes.empty()) << p;
        }
    }
}

TEST(CorpusTest, EveryShippedMaterialParsesAndItsShadersPreprocess) {
    const auto paths = format::SearchPaths::forDataDir(sourceDir().string());
    const auto materials = filesWithExtension(sourceDir() / "materials", ".mat");
    ASSERT_GE(materials.size(), 5u);
    for (const fs::path& p : materials) {
        Diagnostics d;
        auto m = format::parseMaterialFile(p.string(), paths, d);
        ASSERT_TRUE(m) << p << ":\n" << formatDiagnostics(d);
        auto s = shader::preprocessShader(m->shader.fragment, shader::Stage::Fragment, m->shader.defines,
                                          paths, d);
        EXPECT_TRUE(s) << p;
        EXPECT_TRUE(d.empty()) << p << ":\n" << formatDiagnostics(d);
    }
}

} // namespace
} // namespace ppfx::test
