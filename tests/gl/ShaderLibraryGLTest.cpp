// Every shader the project ships compiles and links on the GL driver with nothing in its log: no error and
// no warning (a PPS005 warning is printed by every command that builds the program, to users who cannot act
// on it). The shaders and their variants are enumerated from what is on disk and from the renderer itself,
// never from a list in this file, so a new shader, material, define or pass flag is covered without
// editing it:
// - every .frag under shaders/ with its vertex shader, with combinations of the macros their conditionals
//   test (a combination the shader itself rejects with #error is not a variant);
// - every material under materials/ with its <Define>s, as a chain pass compiles it;
// - every program the deferred renderer builds for the project's test scenes, with the default
//   scene-renderer file and with each pass alone under each of its flags and choices.
// Programs go through the engine's own path: shader::preprocessShader (with the output-rule epilogue where
// a chain pass gets it) and gpu::Program::build, on the one context of GlHarness.
#include "GlHarness.h"
#include "TestSupport.h"
#include "format/MaterialParser.h"
#include "gpu/Program.h"
#include "renderer/PassCatalogue.h"
#include "renderer/SceneRenderer.h"
#include "scene/SceneLoader.h"
#include "shader/ShaderSource.h"
#include "testscenes/TestScenes.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;
using Defines = std::vector<std::pair<std::string, std::string>>;

constexpr const char* kEpilogue = "common/epilogue.glsl"; // what ChainInstance appends to every pass
constexpr const char* kBuiltinVertex = "common/fullscreen.vert";

struct Program {
    std::string vertex; // resolved paths
    std::string fragment;
    Defines defines;
    bool epilogue = false;

    bool operator<(const Program& o) const {
        return std::tie(vertex, fragment, defines, epilogue) <
               std::tie(o.vertex, o.fragment, o.defines, o.epilogue);
    }
};

std::string describe(const Program& p) {
    std::string s = p.fragment + " + " + p.vertex + " [";
    for (const auto& [name, value] : p.defines) {
        s += ' ' + name + (value == "1" ? "" : '=' + value);
    }
    return s + (p.epilogue ? " ] with the epilogue" : " ]");
}

// What building a program gave: nothing in the log, a failure its own #error directive declares (a
// combination of macros the shader is not meant for), or anything else, which is what the engine reported.
struct BuildResult {
    bool clean = false;
    bool declaredInvalid = false;
    std::string log;
};

// True when the log quotes the text of one of the code's #error directives.
bool quotesAnErrorDirective(const std::string& code, const std::string& log) {
    static const std::regex directive(R"(^\s*#\s*error\s+(.*\S))");
    std::istringstream in(code);
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, directive) && log.find(m[1].str()) != std::string::npos) {
            return true;
        }
    }
    return false;
}

// A define no shader tests, with a value new in every build. Mesa's shader cache skips the compiler for a
// source it has seen before (in this process or an earlier one), and then the info log is empty: a warning
// would be reported once only, and the check would pass on the next run with the same defect.
std::pair<std::string, std::string> uncachedDefine() {
    static const std::string run =
        std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
    static unsigned builds = 0;
    return {"PPFX_SHADER_LIBRARY_BUILD", run + "_" + std::to_string(++builds)};
}

BuildResult build(const Program& p, const format::SearchPaths& paths) {
    Diagnostics diags;
    Defines defines = p.defines;
    defines.push_back(uncachedDefine());
    auto v = shader::preprocessShader(p.vertex, shader::Stage::Vertex, defines, paths, diags);
    auto f = shader::preprocessShader(p.fragment, shader::Stage::Fragment, defines, paths, diags, {},
                                      p.epilogue ? kEpilogue : "");
    const bool built = v && f && gpu::Program::build(*v, *f, diags).has_value();
    BuildResult r;
    r.clean = built && diags.empty();
    r.log = (built ? "" : "not built\n") + formatDiagnostics(diags);
    r.declaredInvalid = !built && f && quotesAnErrorDirective(f->code, r.log);
    return r;
}

// Expects every program clean, except those whose own #error says the combination is not a variant when
// allowInvalid; returns how many were such.
std::size_t expectClean(const std::vector<Program>& programs, const format::SearchPaths& paths,
                        bool allowInvalid = false) {
    glContext();
    std::size_t invalid = 0;
    for (const Program& p : programs) {
        const BuildResult r = build(p, paths);
        if (allowInvalid && r.declaredInvalid) {
            ++invalid;
            continue;
        }
        EXPECT_TRUE(r.clean) << describe(p) << ":\n" << r.log;
    }
    return invalid;
}

std::vector<fs::path> filesUnder(const fs::path& dir, const std::string& extension) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file() && e.path().extension() == extension) {
            files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

// ---- shader files and the macros they test ----

// The macros the expanded code's #ifdef, #ifndef, #if and #elif lines test, in order of appearance, less
// those the code defines itself (include guards, main) and the runtime's reserved PPFX_ and GL_ names.
std::vector<std::string> testedMacros(const std::string& code) {
    static const std::regex conditional(R"(^\s*#\s*(ifdef|ifndef|if|elif)\b(.*)$)");
    static const std::regex defineLine(R"(^\s*#\s*define\s+(\w+))");
    static const std::regex identifier(R"([A-Za-z_]\w*)");
    std::vector<std::string> names;
    std::set<std::string> defined;
    std::istringstream in(code);
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, defineLine)) {
            defined.insert(m[1]);
        } else if (std::regex_search(line, m, conditional)) {
            const std::string rest = m[2];
            for (std::sregex_iterator it(rest.begin(), rest.end(), identifier), end; it != end; ++it) {
                const std::string name = it->str();
                if (name != "defined" && name.rfind("PPFX_", 0) != 0 && name.rfind("GL_", 0) != 0 &&
                    std::find(names.begin(), names.end(), name) == names.end()) {
                    names.push_back(name);
                }
            }
        }
    }
    names.erase(
        std::remove_if(names.begin(), names.end(), [&](const std::string& n) { return defined.count(n); }),
        names.end());
    return names;
}

// Every subset up to kExhaustive macros; beyond, every subset of at most two macros and every complement
// of one (each macro alone and with all the others, each pair together): a pairwise cover.
constexpr std::size_t kExhaustive = 6;

std::vector<Defines> defineSets(const std::vector<std::string>& names) {
    const std::size_t n = names.size();
    std::set<std::vector<bool>> chosen;
    if (n <= kExhaustive) {
        for (unsigned bits = 0; bits < (1u << n); ++bits) {
            std::vector<bool> on(n);
            for (std::size_t i = 0; i < n; ++i) {
                on[i] = ((bits >> i) & 1u) != 0;
            }
            chosen.insert(on);
        }
    } else {
        for (std::size_t i = 0; i <= n; ++i) {
            for (std::size_t j = i; j <= n; ++j) {
                std::vector<bool> on(n, false);
                if (i < n) {
                    on[i] = true;
                }
                if (j < n) {
                    on[j] = true;
                }
                chosen.insert(on);
                on.flip();
                chosen.insert(on);
            }
        }
    }
    std::vector<Defines> sets;
    for (const std::vector<bool>& on : chosen) {
        Defines d;
        for (std::size_t i = 0; i < n; ++i) {
            if (on[i]) {
                d.emplace_back(names[i], "1");
            }
        }
        sets.push_back(std::move(d));
    }
    return sets;
}

// The vertex shader a fragment shader is drawn with: the one of the same name in its folder
// (GBuffer.frag, GBuffer.vert), else one in its folder that no fragment shader shares a name with
// (deferred/screen.vert), else the runtime's built-in one.
std::string vertexFor(const fs::path& fragment, const format::SearchPaths& paths) {
    fs::path same = fragment;
    same.replace_extension(".vert");
    if (fs::exists(same)) {
        return same.string();
    }
    for (const fs::path& v : filesUnder(fragment.parent_path(), ".vert")) {
        fs::path frag = v;
        if (v.parent_path() == fragment.parent_path() && !fs::exists(frag.replace_extension(".frag"))) {
            return v.string();
        }
    }
    return *format::resolveFile(kBuiltinVertex, "", paths.shaderRoots);
}

std::vector<std::string> macrosOf(const std::string& file, shader::Stage stage,
                                  const format::SearchPaths& paths) {
    Diagnostics diags;
    auto s = shader::preprocessShader(file, stage, {}, paths, diags);
    if (!s) {
        ADD_FAILURE() << file << ": " << formatDiagnostics(diags);
        return {};
    }
    return testedMacros(s->code);
}

// Each fragment shader with each define set, plain (as the deferred core, the conversions and the viewer
// build it), and also with the epilogue when a material names it (as a chain pass builds it).
std::vector<Program> fileVariants(const fs::path& shaderDir, const std::set<std::string>& passShaders,
                                  const format::SearchPaths& paths) {
    std::vector<Program> programs;
    for (const fs::path& frag : filesUnder(shaderDir, ".frag")) {
        const std::string vertex = vertexFor(frag, paths);
        std::vector<std::string> macros = macrosOf(frag.string(), shader::Stage::Fragment, paths);
        for (const std::string& m : macrosOf(vertex, shader::Stage::Vertex, paths)) {
            if (std::find(macros.begin(), macros.end(), m) == macros.end()) {
                macros.push_back(m);
            }
        }
        for (const Defines& d : defineSets(macros)) {
            programs.push_back({vertex, frag.string(), d, false});
            if (passShaders.count(frag.string()) != 0) {
                programs.push_back({vertex, frag.string(), d, true});
            }
        }
    }
    return programs;
}

// ---- materials ----

std::vector<Program> materialPrograms(const fs::path& materialDir, const format::SearchPaths& paths) {
    std::vector<Program> programs;
    const std::string builtin = *format::resolveFile(kBuiltinVertex, "", paths.shaderRoots);
    for (const fs::path& mat : filesUnder(materialDir, ".mat")) {
        Diagnostics diags;
        std::optional<format::MaterialDef> def = format::parseMaterialFile(mat.string(), paths, diags);
        if (!def) {
            ADD_FAILURE() << mat << ": " << formatDiagnostics(diags);
            continue;
        }
        const format::ShaderRef& s = def->shader;
        programs.push_back({s.vertex.empty() ? builtin : s.vertex, s.fragment, s.defines, true});
    }
    return programs;
}

// ---- the deferred renderer ----

// The project's test scenes, loaded by the real loader, and the showcase room once more with an
// environment image (the background, the cube map and the Fresnel reflection of the environment).
const std::vector<std::pair<std::string, std::unique_ptr<deferred::Scene>>>& scenes() {
    static const auto all = [] {
        std::vector<std::pair<std::string, std::unique_ptr<deferred::Scene>>> out;
        const fs::path dir = scratchDir("shader-library-scenes");
        auto load = [&](const std::string& name, const fs::path& file, const std::string& environment) {
            Diagnostics diags;
            deferred::SceneLoadOptions options;
            options.environmentPath = environment;
            auto scene = deferred::loadScene(file.string(), diags, options);
            if (!scene) {
                ADD_FAILURE() << name << ": " << formatDiagnostics(diags);
                return;
            }
            out.emplace_back(name, std::make_unique<deferred::Scene>(std::move(*scene)));
        };
        for (const deferred::testscenes::TestScene& t : deferred::testscenes::testScenes()) {
            const fs::path file = dir / (t.name + ".glb");
            std::string error;
            if (!t.write(file, error)) {
                ADD_FAILURE() << t.name << ": " << error;
                continue;
            }
            load(t.name, file, "");
            if (t.name == "room") {
                load("room with an environment", file, (testDataDir() / "sample-hdr.exr").string());
            }
        }
        return out;
    }();
    return all;
}

struct RendererCase {
    std::string name;
    deferred::RendererDef def;
};

deferred::RendererPassDef* passOf(deferred::RendererDef& r, const std::string& type) {
    for (deferred::RendererPassDef& p : r.passes) {
        if (p.type->name == type) {
            return &p;
        }
    }
    return nullptr;
}

// The GBuffer and pass `type` alone, the other passes disabled (so HDAO runs without HBAO).
deferred::RendererDef alone(const std::string& type) {
    deferred::RendererDef r = deferred::defaultRenderer();
    for (deferred::RendererPassDef& p : r.passes) {
        p.enabled = p.type->name == "GBuffer" || p.type->name == type;
        p.flags.clear();
    }
    return r;
}

// The default file, then for every pass type of the catalogue: alone, with each flag, with all its flags,
// and with each value of each choice.
std::vector<RendererCase> rendererCases() {
    std::vector<RendererCase> cases{{"the default scene renderer", deferred::defaultRenderer()}};
    for (const deferred::PassType& t : deferred::passCatalogue()) {
        cases.push_back({t.name + " alone", alone(t.name)});
        for (const std::string& f : t.flags) {
            cases.push_back({t.name + " Flags=" + f, alone(t.name)});
            passOf(cases.back().def, t.name)->flags = {f};
        }
        if (t.flags.size() > 1) {
            cases.push_back({t.name + " with all its flags", alone(t.name)});
            passOf(cases.back().def, t.name)->flags = {t.flags.begin(), t.flags.end()};
        }
        for (const deferred::PassChoice& c : t.choices) {
            for (std::size_t v = 1; v < c.values.size(); ++v) {
                cases.push_back({t.name + " " + c.name + "=" + c.values[v], alone(t.name)});
                passOf(cases.back().def, t.name)->choices[c.name] = c.values[v];
            }
        }
    }
    return cases;
}

// The programs a renderer built, as the test builds them.
void addCompiled(const deferred::SceneRenderer& r, const format::SearchPaths& paths, std::set<Program>& out) {
    for (const deferred::ShaderCache::Compiled& c : r.shaders().compiled()) {
        out.insert({*format::resolveFile(c.vertex, "", paths.shaderRoots),
                    *format::resolveFile(c.fragment, "", paths.shaderRoots), c.defines, false});
    }
}

// ---- the tests ----

TEST(ShaderLibraryGL, TheScanFindsTheMacrosAShaderTestsThroughItsIncludes) {
    const std::string code = "#version 450 core\n#define PPFX_FRAGMENT 1\n#ifndef GUARD_H\n#define GUARD_H\n"
                             "#endif\n#ifdef A\n#elif defined(B) || !defined(A)\n#endif\n#if C && GL_ARB_x\n"
                             "#endif\n";
    EXPECT_EQ(testedMacros(code), (std::vector<std::string>{"A", "B", "C"}));
    EXPECT_EQ(defineSets({"A", "B"}).size(), 4u);
    // Beyond the exhaustive limit every pair of macros is on together and off together.
    const std::vector<std::string> many{"A", "B", "C", "D", "E", "F", "G"};
    const std::vector<Defines> sets = defineSets(many);
    for (const std::string& a : many) {
        for (const std::string& b : many) {
            auto has = [](const Defines& d, const std::string& n) {
                return std::any_of(d.begin(), d.end(), [&](const auto& e) { return e.first == n; });
            };
            EXPECT_TRUE(std::any_of(sets.begin(), sets.end(),
                                    [&](const Defines& d) { return has(d, a) && has(d, b); }));
            EXPECT_TRUE(std::any_of(sets.begin(), sets.end(),
                                    [&](const Defines& d) { return !has(d, a) && !has(d, b); }));
        }
    }
}

// The check itself can fail: the defect HBAO.frag had (a global assigned in one function and read in one
// above it) is reported by this driver as a PPS005 warning, which the check turns into a failure.
TEST(ShaderLibraryGL, TheCheckReportsAWarningOfTheDriver) {
    glContext();
    const fs::path dir = scratchDir("shader-library-warning");
    const std::string frag =
        writeFile(dir / "Uninitialised.frag",
                  "out vec4 fragColor;\nivec2 size;\nfloat half_() { return vec2(size).x * 0.5; }\n"
                  "void main() {\n    size = ivec2(gl_FragCoord.xy);\n"
                  "    fragColor = vec4(half_());\n}\n")
            .string();
    const format::SearchPaths paths = searchPaths();
    const Program p{*format::resolveFile(kBuiltinVertex, "", paths.shaderRoots), frag, {}, false};
    const BuildResult r = build(p, paths);
    EXPECT_FALSE(r.clean);
    EXPECT_NE(r.log.find("PPS005"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("Uninitialised.frag:3"), std::string::npos) << r.log;
}

TEST(ShaderLibraryGL, EveryShaderFileCompilesWithEveryCombinationOfItsMacros) {
    const format::SearchPaths paths = searchPaths();
    std::set<std::string> passShaders;
    for (const Program& p : materialPrograms(sourceDir() / "materials", paths)) {
        passShaders.insert(p.fragment);
    }
    const std::vector<Program> programs = fileVariants(sourceDir() / "shaders", passShaders, paths);
    // The AO shaders' variants are among them (a scan that found nothing would pass vacuously).
    const std::string hbao = (sourceDir() / "shaders" / "deferred" / "HBAO.frag").string();
    const Defines both{{"NORMALS", "1"}, {"BLUR", "1"}};
    EXPECT_TRUE(std::any_of(programs.begin(), programs.end(),
                            [&](const Program& p) { return p.fragment == hbao && p.defines == both; }));
    const std::size_t invalid = expectClean(programs, paths, true);
    std::cout << programs.size() << " programs of the shader files, " << invalid
              << " of them combinations the shader's #error rules out\n";
}

TEST(ShaderLibraryGL, EveryMaterialCompilesAsAChainPass) {
    const format::SearchPaths paths = searchPaths();
    const std::vector<Program> programs = materialPrograms(sourceDir() / "materials", paths);
    EXPECT_EQ(programs.size(), filesUnder(sourceDir() / "materials", ".mat").size());
    expectClean(programs, paths);
}

TEST(ShaderLibraryGL, EveryProgramTheDeferredRendererBuildsCompilesWithoutWarnings) {
    glContext();
    const format::SearchPaths paths = searchPaths();
    const deferred::PassRegistry passes = deferred::builtinPasses();
    std::set<Program> programs;
    for (const RendererCase& c : rendererCases()) {
        for (const auto& [name, scene] : scenes()) {
            Diagnostics diags;
            auto r =
                deferred::SceneRenderer::create(*scene, c.def, {32, 18, {}}, paths, passes, false, diags);
            EXPECT_TRUE(r && diags.empty()) << name << ", " << c.name << ":\n" << formatDiagnostics(diags);
            if (r) {
                addCompiled(*r, paths, programs);
            }
        }
    }
    // Built again, as the renderer's ShaderCache builds them, where the driver's cache cannot hide a log.
    expectClean({programs.begin(), programs.end()}, paths);
    std::cout << programs.size() << " distinct programs built by the renderer\n";
}

} // namespace
} // namespace ppfx::test
