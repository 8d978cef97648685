// The .mat parse stage: every parameter type, arrays, textures (files and generators), the shader element,
// and every diagnostic code of MaterialParser and ParameterParser at its exact file:line:col.
#include "format/MaterialParser.h"

#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "base/Diagnostic.h"
#include "format/Limits.h"
#include "format/ParameterParser.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <optional>
#include <string>

namespace {

using ppfx::test::countCode;
using ppfx::test::hasDiagAt;

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::format;

std::string where(const SourceLocation& l) {
    return l.file + ":" + std::to_string(l.line) + ":" + std::to_string(l.column);
}

// Line 1 is <Material>, line 2 the shader, parameters start on line 3.
std::string material(const std::string& params) {
    return "<Material Version=\"1\">\n"
           "  <Shader Fragment=\"s.frag\"/>\n" +
           params + "</Material>\n";
}

class MaterialParserTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::scratchDir(std::string("mat-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        test::writeFile(dir / "s.frag", "void main() {}\n");
        test::writeFile(dir / "tex.png", "not really a png");
    }

    std::optional<MaterialDef> parse(const std::string& text, const std::string& name = "m.mat") {
        path = (dir / name).string();
        test::writeFile(path, text);
        return parseMaterialFile(path, paths, diags);
    }

    fs::path dir;
    std::string path;
    SearchPaths paths;
    Diagnostics diags;
};

// ----------------------------------------------------------------------------------------------------------
// Positive cases

TEST_F(MaterialParserTest, EveryParameterType) {
    std::optional<MaterialDef> m = parse(material("  <Float Name=\"f\">1.5</Float>\n"
                                                  "  <Float2 Name=\"f2\">1 -2</Float2>\n"
                                                  "  <Float3 Name=\"f3\">1,2, 3</Float3>\n"
                                                  "  <Float4 Name=\"f4\">\n 1.0f 2e1\r\n +3 -4.5 </Float4>\n"
                                                  "  <Integer Name=\"i\">7</Integer>\n"
                                                  "  <Integer2 Name=\"i2\">-1 2</Integer2>\n"
                                                  "  <Integer3 Name=\"i3\">1 2 3</Integer3>\n"
                                                  "  <Integer4 Name=\"i4\">1 2 3 2147483647</Integer4>\n"
                                                  "  <Float3x3 Name=\"m3\">1 2 3 4 5 6 7 8 9</Float3x3>\n"
                                                  "  <Float4x4 Name=\"m4\">1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 "
                                                  "16</Float4x4>\n"
                                                  "  <Texture Name=\"t\">tex.png</Texture>\n"));
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    const struct {
        const char* name;
        ParamType type;
        std::vector<double> values;
    } expected[] = {
        {"f", ParamType::Float, {1.5}},
        {"f2", ParamType::Float2, {1, -2}},
        {"f3", ParamType::Float3, {1, 2, 3}},
        {"f4", ParamType::Float4, {1, 20, 3, -4.5}},
        {"i", ParamType::Integer, {7}},
        {"i2", ParamType::Integer2, {-1, 2}},
        {"i3", ParamType::Integer3, {1, 2, 3}},
        {"i4", ParamType::Integer4, {1, 2, 3, 2147483647}},
        {"m3", ParamType::Float3x3, {1, 2, 3, 4, 5, 6, 7, 8, 9}},
        {"m4", ParamType::Float4x4, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 16}},
    };
    ASSERT_EQ(m->parameters.size(), std::size(expected) + 1);
    for (std::size_t i = 0; i < std::size(expected); ++i) {
        const ParameterDef& p = m->parameters[i];
        EXPECT_EQ(p.name, expected[i].name);
        EXPECT_EQ(p.baseName, expected[i].name);
        EXPECT_EQ(p.index, -1);
        EXPECT_EQ(p.type, expected[i].type) << p.name;
        EXPECT_EQ(p.values, expected[i].values) << p.name;
        EXPECT_EQ(static_cast<int>(p.values.size()), componentCount(p.type));
        EXPECT_EQ(where(p.location), path + ":" + std::to_string(3 + i + (i > 3 ? 2 : 0)) + ":3") << p.name;
    }
    const ParameterDef* t = m->find("t");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->type, ParamType::Texture);
    EXPECT_TRUE(t->values.empty());
    EXPECT_EQ(fs::path(t->texture.file), (dir / "tex.png").lexically_normal());
    EXPECT_TRUE(t->texture.generator.empty());
    EXPECT_EQ(t->texture.filter, Filter::Linear);
    EXPECT_EQ(t->texture.wrap, Wrap::Clamp);
    EXPECT_EQ(fs::path(m->shader.fragment), (dir / "s.frag").lexically_normal());
    EXPECT_TRUE(m->shader.vertex.empty());
}

TEST_F(MaterialParserTest, TextureFileIsRelativeToTheMaterial) {
    // Same name beside the material and in a texture root: beside wins; a root is used when beside has none.
    test::writeFile(dir / "sub" / "s.frag", "void main() {}\n");
    test::writeFile(dir / "sub" / "tex.png", "beside");
    test::writeFile(dir / "roots" / "tex.png", "root");
    test::writeFile(dir / "roots" / "only.png", "root");
    paths.textureRoots = {(dir / "roots").string()};
    std::optional<MaterialDef> m = parse(material("  <Texture Name=\"a\">tex.png</Texture>\n"
                                                  "  <Texture Name=\"b\"> only.png </Texture>\n"
                                                  "  <Texture Name=\"c\">../tex.png</Texture>\n"),
                                         "sub/m.mat");
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(fs::path(m->find("a")->texture.file), (dir / "sub" / "tex.png").lexically_normal());
    EXPECT_EQ(fs::path(m->find("b")->texture.file), (dir / "roots" / "only.png").lexically_normal());
    EXPECT_EQ(fs::path(m->find("c")->texture.file), (dir / "tex.png").lexically_normal());
}

TEST_F(MaterialParserTest, TextureGeneratorWithArgumentsAndSampling) {
    std::optional<MaterialDef> m =
        parse(material("  <Texture Size=\"64\" Name=\"Blips\" Create=\"OldFilmBlips\" Wrap=\"Repeat\" "
                       "Filter=\"Nearest\" Seed=\"3\"/>\n"
                       "  <Texture Name=\"m\" Wrap=\"Mirror\" Filter=\"Linear\">tex.png</Texture>\n"
                       "  <Texture Name=\"SourceColor\"/>\n"
                       "  <Texture Name=\"SceneColor\" Filter=\"Nearest\"></Texture>\n"));
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    const TextureSource& b = m->find("Blips")->texture;
    EXPECT_EQ(b.generator, "OldFilmBlips");
    EXPECT_TRUE(b.file.empty());
    EXPECT_EQ(b.args, (std::map<std::string, std::string>{{"Size", "64"}, {"Seed", "3"}}));
    EXPECT_EQ(b.wrap, Wrap::Repeat);
    EXPECT_EQ(b.filter, Filter::Nearest);
    EXPECT_EQ(m->find("m")->texture.wrap, Wrap::Mirror);
    EXPECT_TRUE(m->find("SourceColor")->texture.file.empty());
    EXPECT_EQ(m->find("SceneColor")->texture.filter, Filter::Nearest);
}

TEST_F(MaterialParserTest, ArraysAndParametersGroup) {
    std::optional<MaterialDef> m = parse(material("  <Parameters>\n"
                                                  "    <Float2 Name=\"PixelKernel[0]\">0 1</Float2>\n"
                                                  "    <Float2 Name=\"PixelKernel[1]\">1 0</Float2>\n"
                                                  "  </Parameters>\n"
                                                  "  <Float2 Name=\"PixelKernel[2]\">0 -1</Float2>\n"
                                                  "  <Float Name=\"W[0]\">1</Float>\n"));
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(m->arrayLength("PixelKernel"), 3);
    EXPECT_EQ(m->arrayLength("W"), 1);
    EXPECT_EQ(m->arrayLength("Missing"), 0);
    const ParameterDef* k = m->find("PixelKernel[2]");
    ASSERT_NE(k, nullptr);
    EXPECT_EQ(k->baseName, "PixelKernel");
    EXPECT_EQ(k->index, 2);
    EXPECT_EQ(k->values, (std::vector<double>{0, -1}));
    EXPECT_EQ(where(m->find("PixelKernel[0]")->location), path + ":4:5");
}

TEST_F(MaterialParserTest, ShaderWithVertexAndDefines) {
    test::writeFile(dir / "shroot" / "postprocess" / "x.vert", "void main() {}\n");
    paths.shaderRoots = {(dir / "shroot").string()};
    std::optional<MaterialDef> m = parse("<Material Version=\"1\">\n"
                                         "  <Shader Fragment=\"s.frag\" Vertex=\"postprocess/x.vert\">\n"
                                         "    <Define Name=\"TAPS\" Value=\"4\"/>\n"
                                         "    <Define Name=\"USE_ALPHA\"/>\n"
                                         "    <Define Name=\"A_0\" Value=\"vec3(1.0, 2.0, 3.0)\"/>\n"
                                         "  </Shader>\n"
                                         "</Material>\n");
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(fs::path(m->shader.vertex), (dir / "shroot" / "postprocess" / "x.vert").lexically_normal());
    using Defs = std::vector<std::pair<std::string, std::string>>;
    EXPECT_EQ(m->shader.defines, (Defs{{"TAPS", "4"}, {"USE_ALPHA", "1"}, {"A_0", "vec3(1.0, 2.0, 3.0)"}}));
    EXPECT_EQ(where(m->shader.location), path + ":2:3");
}

TEST_F(MaterialParserTest, ReservedNamesWithTheirTypesAreAccepted) {
    std::optional<MaterialDef> m = parse(material("  <Float Name=\"ScaleX\">0.25</Float>\n"
                                                  "  <Float Name=\"fScaleY\">10000</Float>\n"
                                                  "  <Float2 Name=\"TargetDimension\">0 0</Float2>\n"
                                                  "  <Float2 Name=\"TexelKernel[0]\">0 0</Float2>\n"
                                                  "  <Float Name=\"EffectWeight\">1</Float>\n"
                                                  "  <Float Name=\"Timer\">0</Float>\n"));
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty());
}

// ----------------------------------------------------------------------------------------------------------
// Diagnostics

TEST_F(MaterialParserTest, EditorAnnotationsMinMaxStep) {
    std::optional<MaterialDef> m =
        parse(material("  <Float Name=\"Gain\" Min=\"0\" Max=\"4\" Step=\"0.05\">1</Float>\n"
                       "  <Float2 Name=\"Offset\">0 0</Float2>\n"));
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(diags.all().size(), 0u) << formatDiagnostics(diags);
    const ParameterDef* g = m->find("Gain");
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->minValue, 0.0);
    EXPECT_EQ(g->maxValue, 4.0);
    EXPECT_EQ(g->step, 0.05);
    EXPECT_FALSE(m->find("Offset")->minValue.has_value());
}

TEST_F(MaterialParserTest, PPM021BadAnnotations) {
    EXPECT_FALSE(parse(material("  <Float Name=\"A\" Min=\"2\" Max=\"1\">1</Float>\n")).has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM021", Severity::Error, path, 3, 3));
    diags = Diagnostics();
    EXPECT_FALSE(parse(material("  <Float Name=\"A\" Step=\"0\">1</Float>\n")).has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM021", Severity::Error, path, 3, 19)); // the attribute
    diags = Diagnostics();
    EXPECT_FALSE(parse(material("  <Float Name=\"A\" Max=\"inf\">1</Float>\n")).has_value());
    EXPECT_EQ(countCode(diags, "PPM021"), 1);
}

TEST_F(MaterialParserTest, PPM001WrongRoot) {
    std::optional<MaterialDef> m = parse("<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\"/>\n");
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM001", Severity::Error, path, 2, 1));
}

TEST_F(MaterialParserTest, PPC014DoctypeNamesAnotherRoot) {
    std::optional<MaterialDef> m = parse("<!DOCTYPE PostProcess>\n" + material(""));
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPC014", Severity::Warning, path, 1, 11)); // the name
}

TEST_F(MaterialParserTest, VersionRulesApplyToMaterials) {
    std::optional<MaterialDef> m = parse("<Material>\n  <Shader Fragment=\"s.frag\"/>\n</Material>\n");
    ASSERT_TRUE(m.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPV001", Severity::Warning, path, 1, 1));
    Diagnostics d2;
    EXPECT_FALSE(
        parseMaterialText(path, "<Material Version=\"3\"><Shader Fragment=\"s.frag\"/></Material>", paths, d2)
            .has_value());
    EXPECT_TRUE(hasDiagAt(d2, "PPV003", Severity::Error, path, 1, 11));
}

TEST_F(MaterialParserTest, PPM003UnknownParameterType) {
    std::optional<MaterialDef> m = parse(material("  <Float Name=\"a\">1</Float>\n"
                                                  "  <Double Name=\"b\">1</Double>\n"
                                                  "   <float Name=\"c\">1</float>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM003", Severity::Error, path, 4, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPM003", Severity::Error, path, 5, 4));
}

TEST_F(MaterialParserTest, PPM004MissingName) {
    std::optional<MaterialDef> m = parse(material("  <Float>1</Float>\n"
                                                  "  <Texture Name=\"\">tex.png</Texture>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM004", Severity::Error, path, 3, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPM004", Severity::Error, path, 4, 3));
}

TEST_F(MaterialParserTest, PPM005WrongNumberOfValues) {
    std::optional<MaterialDef> m =
        parse(material("  <Float2 Name=\"a\">1</Float2>\n"
                       "  <Float3x3 Name=\"b\">\n     1 2 3 4 5 6 7 8 9 10</Float3x3>\n"
                       "  <Float Name=\"c\"/>\n"
                       "  <Float Name=\"d\">1</Float>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM005"), 3u);
    EXPECT_TRUE(hasDiagAt(diags, "PPM005", Severity::Error, path, 3, 20));
    EXPECT_TRUE(hasDiagAt(diags, "PPM005", Severity::Error, path, 5, 6));
    // No text at all: the element itself, not whatever follows it.
    EXPECT_TRUE(hasDiagAt(diags, "PPM005", Severity::Error, path, 6, 3));
    EXPECT_NE(diags.all()[0].message.find("Float2 needs 2 numbers, got 1"), std::string::npos)
        << diags.all()[0].message;
}

TEST_F(MaterialParserTest, PPM006NotANumber) {
    std::optional<MaterialDef> m = parse(material("  <Float Name=\"a\">abc</Float>\n"
                                                  "  <Integer Name=\"b\">1.5</Integer>\n"
                                                  "  <Float2 Name=\"c\">1 2x</Float2>\n"
                                                  "  <Integer Name=\"d\">4294967296</Integer>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM006"), 4u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPM006", Severity::Error, path, 3, 19));
    EXPECT_TRUE(hasDiagAt(diags, "PPM006", Severity::Error, path, 4, 21));
    EXPECT_TRUE(hasDiagAt(diags, "PPM006", Severity::Error, path, 5, 20));
    EXPECT_TRUE(hasDiagAt(diags, "PPM006", Severity::Error, path, 6, 21));
}

TEST_F(MaterialParserTest, PPM007NonFiniteValues) {
    std::optional<MaterialDef> m =
        parse(material("  <Float Name=\"a\">nan</Float>\n"
                       "  <Float2 Name=\"b\">1 inf</Float2>\n"
                       "  <Float Name=\"c\">-Infinity</Float>\n"
                       "  <Float4x4 Name=\"d\">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 NaN</Float4x4>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM007"), 4u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPM007", Severity::Error, path, 3, 19));
    EXPECT_TRUE(hasDiagAt(diags, "PPM007", Severity::Error, path, 4, 20));
    EXPECT_TRUE(hasDiagAt(diags, "PPM007", Severity::Error, path, 5, 19));
    EXPECT_TRUE(hasDiagAt(diags, "PPM007", Severity::Error, path, 6, 22));
}

TEST_F(MaterialParserTest, PPM007ValuesBeyondTheFloatRange) {
    std::optional<MaterialDef> m = parse(material("  <Float Name=\"a\">1e999</Float>\n"
                                                  "  <Float Name=\"b\">-4e38</Float>\n"
                                                  "  <Float Name=\"c\">3e38</Float>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM007"), 2u) << formatDiagnostics(diags); // 3e38 still fits a float
    EXPECT_TRUE(hasDiagAt(diags, "PPM007", Severity::Error, path, 3, 19));
    EXPECT_TRUE(hasDiagAt(diags, "PPM007", Severity::Error, path, 4, 19));
}

TEST_F(MaterialParserTest, PPM008DuplicateParameterAndDefine) {
    std::optional<MaterialDef> m = parse("<Material Version=\"1\">\n"
                                         "  <Shader Fragment=\"s.frag\">\n"
                                         "    <Define Name=\"N\" Value=\"1\"/>\n"
                                         "    <Define Name=\"N\" Value=\"2\"/>\n"
                                         "  </Shader>\n"
                                         "  <Float Name=\"a\">1</Float>\n"
                                         "  <Parameters><Float Name=\"a\">2</Float></Parameters>\n"
                                         "</Material>\n");
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM008"), 2u);
    EXPECT_TRUE(hasDiagAt(diags, "PPM008", Severity::Error, path, 4, 5));
    EXPECT_TRUE(hasDiagAt(diags, "PPM008", Severity::Error, path, 7, 15));
    const Diagnostic& dup = diags.all()[1];
    ASSERT_EQ(dup.notes.size(), 1u);
    EXPECT_EQ(where(dup.notes[0].location), path + ":6:3");
}

TEST_F(MaterialParserTest, PPM009MalformedArrayNames) {
    for (const char* name :
         {"K[", "K[]", "K[-1]", "K[1", "K]1", "[0]", "K[0][1]", "K[a]", "K[0]x", "K[1234567]"}) {
        Diagnostics d;
        const std::string text = material(std::string("  <Float2 Name=\"") + name + "\">0 0</Float2>\n");
        std::optional<MaterialDef> m = parseMaterialText((dir / "m.mat").string(), text, paths, d);
        EXPECT_FALSE(m.has_value()) << name;
        ASSERT_EQ(d.all().size(), 1u) << name << "\n" << formatDiagnostics(d);
        EXPECT_EQ(d.all()[0].code, "PPM009") << name;
        EXPECT_EQ(d.all()[0].severity, Severity::Error);
        EXPECT_EQ(d.all()[0].location.line, 3) << name;
        EXPECT_EQ(d.all()[0].location.column, 11) << name;
    }
}

TEST_F(MaterialParserTest, PPM010ArrayHoles) {
    std::optional<MaterialDef> m = parse(material("  <Float2 Name=\"PixelKernel[0]\">0 0</Float2>\n"
                                                  "  <Float2 Name=\"PixelKernel[2]\">0 0</Float2>\n"
                                                  "  <Float Name=\"W[1]\">0</Float>\n"
                                                  "  <Float Name=\"V[1]\">0</Float>\n"
                                                  "  <Float Name=\"V[0]\">0</Float>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM010"), 2u) << formatDiagnostics(diags); // V is complete, in any order
    EXPECT_TRUE(hasDiagAt(diags, "PPM010", Severity::Error, path, 4, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPM010", Severity::Error, path, 5, 3));
}

TEST_F(MaterialParserTest, PPM011NoShaderOrNoFragment) {
    std::optional<MaterialDef> m =
        parse("<Material Version=\"1\">\n  <Float Name=\"a\">1</Float>\n</Material>\n");
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM011", Severity::Error, path, 1, 1));
    Diagnostics d2;
    m = parseMaterialText(path, "<Material Version=\"1\">\n   <Shader Vertex=\"s.frag\"/>\n</Material>\n",
                          paths, d2);
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(hasDiagAt(d2, "PPM011", Severity::Error, path, 2, 4));
}

TEST_F(MaterialParserTest, PPM012ShaderNotFound) {
    std::optional<MaterialDef> m = parse(
        "<Material Version=\"1\">\n  <Shader Vertex=\"s.frag\" Fragment=\"nope.frag\"/>\n</Material>\n");
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM012", Severity::Error, path, 2, 27));
    EXPECT_EQ(diags.errorCount(), 1u);
}

TEST_F(MaterialParserTest, PPM013TextureProblems) {
    std::optional<MaterialDef> m =
        parse(material("  <Texture Name=\"a\" Create=\"OldFilmBlips\">tex.png</Texture>\n"
                       "  <Texture Name=\"b\"/>\n"
                       "  <Texture Name=\"c\">\n    missing.png\n  </Texture>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM013"), 3u);
    EXPECT_TRUE(hasDiagAt(diags, "PPM013", Severity::Error, path, 3, 43));
    EXPECT_TRUE(hasDiagAt(diags, "PPM013", Severity::Error, path, 4, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPM013", Severity::Error, path, 6, 5));
}

TEST_F(MaterialParserTest, PPM014UnknownAttributesAndTextWarn) {
    std::optional<MaterialDef> m = parse("<Material Version=\"1\" Author=\"x\">\n"
                                         "  <Shader Fragment=\"s.frag\" Geometry=\"g.geom\"/>\n"
                                         "  <Float Name=\"a\" Unit=\"px\">1</Float>\n"
                                         "  <Texture Name=\"t\" Size=\"4\">tex.png</Texture>\n"
                                         "  hello\n"
                                         "</Material>\n");
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(diags.errorCount(), 0u);
    EXPECT_EQ(countCode(diags, "PPM014"), 5u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPM014", Severity::Warning, path, 1, 23));
    EXPECT_TRUE(hasDiagAt(diags, "PPM014", Severity::Warning, path, 2, 29));
    EXPECT_TRUE(hasDiagAt(diags, "PPM014", Severity::Warning, path, 3, 19));
    EXPECT_TRUE(hasDiagAt(diags, "PPM014", Severity::Warning, path, 4, 21));
    EXPECT_TRUE(hasDiagAt(diags, "PPM014", Severity::Warning, path, 5, 3));
}

TEST_F(MaterialParserTest, PPM015ReservedNamesHaveFixedTypes) {
    std::optional<MaterialDef> m = parse(material("  <Float2 Name=\"ScaleX\">1 1</Float2>\n"
                                                  "  <Float Name=\"PixelKernel[0]\">1</Float>\n"
                                                  "  <Float2 Name=\"PixelKernel\">1 1</Float2>\n"
                                                  "  <Float4 Name=\"EffectWeight\">1 1 1 1</Float4>\n"
                                                  "  <Float Name=\"SourceColor\">1</Float>\n"
                                                  "  <Texture Name=\"SceneColor\">tex.png</Texture>\n"
                                                  "  <Integer2 Name=\"TargetDimension\">1 1</Integer2>\n"
                                                  "  <Float Name=\"Timer[0]\">0</Float>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM015"), 8u) << formatDiagnostics(diags);
    for (int line = 3; line <= 10; ++line) {
        EXPECT_TRUE(hasDiagAt(diags, "PPM015", Severity::Error, path, line, 3)) << line;
    }
}

TEST_F(MaterialParserTest, PPM016ScalesMustBePositiveAndBounded) {
    std::optional<MaterialDef> m = parse(material("  <Float Name=\"ScaleX\">0</Float>\n"
                                                  "  <Float Name=\"fScaleY\">-0.5</Float>\n"
                                                  "  <Float Name=\"ScaleY\">10001</Float>\n"
                                                  "  <Float Name=\"fScaleX\">0.5</Float>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM016"), 3u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPM016", Severity::Error, path, 3, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPM016", Severity::Error, path, 4, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPM016", Severity::Error, path, 5, 3));
}

TEST_F(MaterialParserTest, PPM017ShaderElementProblems) {
    std::optional<MaterialDef> m = parse("<Material Version=\"1\">\n"
                                         "  <Shader Fragment=\"s.frag\">\n"
                                         "    <Include File=\"x\"/>\n"
                                         "    <Define Name=\"1X\"/>\n"
                                         "    <Define Name=\"GL_X\"/>\n"
                                         "    <Define Name=\"__X\"/>\n"
                                         "    <Define Name=\"OK\" Value=\"a&#10;b\"/>\n"
                                         "  </Shader>\n"
                                         "  <Shader Fragment=\"s.frag\"/>\n"
                                         "</Material>\n");
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM017"), 6u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPM017", Severity::Error, path, 3, 5));
    EXPECT_TRUE(hasDiagAt(diags, "PPM017", Severity::Error, path, 4, 5));
    EXPECT_TRUE(hasDiagAt(diags, "PPM017", Severity::Error, path, 5, 5));
    EXPECT_TRUE(hasDiagAt(diags, "PPM017", Severity::Error, path, 6, 5));
    EXPECT_TRUE(hasDiagAt(diags, "PPM017", Severity::Error, path, 7, 23));
    EXPECT_TRUE(hasDiagAt(diags, "PPM017", Severity::Error, path, 9, 3));
}

TEST_F(MaterialParserTest, PPM019BadFilterOrWrap) {
    std::optional<MaterialDef> m =
        parse(material("  <Texture Name=\"a\" Filter=\"Bilinear\">tex.png</Texture>\n"
                       "  <Texture Name=\"b\" Wrap=\"clamp\">tex.png</Texture>\n"));
    EXPECT_FALSE(m.has_value());
    EXPECT_EQ(countCode(diags, "PPM019"), 2u);
    EXPECT_TRUE(hasDiagAt(diags, "PPM019", Severity::Error, path, 3, 21));
    EXPECT_TRUE(hasDiagAt(diags, "PPM019", Severity::Error, path, 4, 21));
}

TEST_F(MaterialParserTest, PPM020MaterialFileUnreadable) {
    const SourceLocation from{"chain.pp", 3, 9};
    std::optional<MaterialDef> m = parseMaterialFile((dir / "none.mat").string(), paths, diags, from);
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM020", Severity::Error, "chain.pp", 3, 9));
    Diagnostics d2;
    EXPECT_FALSE(parseMaterialFile(dir.string(), paths, d2).has_value()); // a folder
    EXPECT_TRUE(hasDiagAt(d2, "PPM020", Severity::Error, dir.string(), 0, 0));
}

TEST_F(MaterialParserTest, PPX001MalformedMaterial) {
    std::optional<MaterialDef> m =
        parse("<Material Version=\"1\">\n  <Float Name=\"a\">1</Flaot>\n</Material>\n");
    EXPECT_FALSE(m.has_value());
    ASSERT_EQ(diags.all().size(), 1u);
    EXPECT_EQ(diags.all()[0].code, "PPX001");
    EXPECT_TRUE(hasDiagAt(diags, "PPX001", Severity::Error, path, 2, 22)); // the mismatched end tag's name
}

TEST_F(MaterialParserTest, AllProblemsOfAFileAreReportedAtOnce) {
    std::optional<MaterialDef> m = parse(material("  <Float Name=\"a\">x</Float>\n"
                                                  "  <Vec2 Name=\"b\">1 2</Vec2>\n"
                                                  "  <Float Name=\"K[2]\">1</Float>\n"));
    EXPECT_FALSE(m.has_value());
    ASSERT_EQ(diags.errorCount(), 3u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPM006", Severity::Error, path, 3, 19));
    EXPECT_TRUE(hasDiagAt(diags, "PPM003", Severity::Error, path, 4, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPM010", Severity::Error, path, 5, 3));
}

TEST(ParameterParserTest, SplitArrayName) {
    std::string base;
    int index = 0;
    EXPECT_TRUE(splitArrayName("PixelKernel[12]", base, index));
    EXPECT_EQ(base, "PixelKernel");
    EXPECT_EQ(index, 12);
    EXPECT_TRUE(splitArrayName("Amount", base, index));
    EXPECT_EQ(base, "Amount");
    EXPECT_EQ(index, -1);
    EXPECT_FALSE(splitArrayName("", base, index));
    EXPECT_FALSE(splitArrayName("A[x]", base, index));
    EXPECT_FALSE(splitArrayName("A]", base, index));
}

TEST(ParameterParserTest, ParseValues) {
    std::vector<double> v;
    std::string problem;
    EXPECT_TRUE(parseValues("1, 2,3", ParamType::Float3, v, problem));
    EXPECT_EQ(v, (std::vector<double>{1, 2, 3}));
    EXPECT_FALSE(parseValues("1 2", ParamType::Float3, v, problem));
    EXPECT_EQ(problem, "Float3 needs 3 numbers, got 2");
    EXPECT_FALSE(parseValues("inf", ParamType::Float, v, problem));
    EXPECT_EQ(problem.rfind("non-finite", 0), 0u) << problem;
    EXPECT_FALSE(parseValues("2.5", ParamType::Integer, v, problem));
    EXPECT_EQ(problem, "'2.5' is not an integer");
}

} // namespace

namespace {

// Limits (docs/robustness.md): an array may run to index 4095; the element after that is one PPM022 at its
// line, and the elements after it are not reported again.
std::string kernel(int n) {
    std::string body;
    for (int i = 0; i < n; ++i) {
        body += "  <Float2 Name=\"K[" + std::to_string(i) + "]\">0 0</Float2>\n";
    }
    return body;
}

} // namespace

TEST_F(MaterialParserTest, PPM022ArraysEndAtTheLimit) {
    std::optional<MaterialDef> m = parse(material(kernel(format::kMaxArrayElements)));
    ASSERT_TRUE(m.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(m->arrayLength("K"), format::kMaxArrayElements);

    Diagnostics d;
    m = parseMaterialText(path, material(kernel(format::kMaxArrayElements + 500)), paths, d);
    EXPECT_FALSE(m.has_value());
    ASSERT_EQ(d.all().size(), 1u) << formatDiagnostics(d);
    EXPECT_TRUE(hasDiagAt(d, "PPM022", Severity::Error, path, 3 + format::kMaxArrayElements, 3));
}

TEST_F(MaterialParserTest, PPM022TooManyParameters) {
    std::string body;
    for (int i = 0; i <= format::kMaxParametersPerMaterial; ++i) {
        body += "  <Float Name=\"p" + std::to_string(i) + "\">0</Float>\n";
    }
    std::optional<MaterialDef> m = parse(material(body));
    EXPECT_FALSE(m.has_value());
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPM022", Severity::Error, path, 3 + format::kMaxParametersPerMaterial, 3));
}
