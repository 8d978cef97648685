// The .pp parse stage: every diagnostic code of ChainParser and XmlDocument, at its exact file:line:col, with
// its severity and whether parsing fails, plus the positive cases (the seed's example, DOCTYPE subsets, the
// four texture formats, inline parameter overrides).
#include "format/ChainParser.h"

#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "base/Diagnostic.h"
#include "classes/Builtins.h"
#include "format/Limits.h"
#include "format/XmlDocument.h"
#include "runtime/Registries.h"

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

class ChainParserTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::scratchDir(std::string("chain-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        test::writeFile(dir / "m.mat", "<Material Version=\"1\"/>\n");
        effects::registerBuiltins(registries);
        classes.known = [this](std::string_view n) { return registries.classes.find(n) != nullptr; };
        classes.all = registries.classes.names();
    }

    std::optional<ChainDef> parse(const std::string& text, const std::string& name = "c.pp") {
        path = (dir / name).string();
        test::writeFile(path, text);
        return parseChainFile(path, paths, classes, diags);
    }

    fs::path dir;
    std::string path;
    SearchPaths paths;
    runtime::Registries registries;
    ClassNames classes;
    Diagnostics diags;
};

// ----------------------------------------------------------------------------------------------------------
// Positive cases

TEST_F(ChainParserTest, SeedExampleHasThreePassesWithTheirClasses) {
    const std::string seed = (test::sourceDir() / "effects" / "SeedExample.pp").string();
    std::optional<ChainDef> c =
        parseChainFile(seed, SearchPaths::forDataDir(test::sourceDir().string()), classes, diags);
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    EXPECT_EQ(c->format, TextureFormat::R8G8B8);
    ASSERT_EQ(c->passes.size(), 3u);
    EXPECT_EQ(c->passes[0].materialRef, "PostProcess/ColorEdgeDetect.mat");
    EXPECT_EQ(c->passes[1].materialRef, "PostProcess/ColorInverse.mat");
    EXPECT_EQ(c->passes[2].materialRef, "PostProcess/ColorOldFilm.mat");
    EXPECT_EQ(c->passes[0].className, "");
    EXPECT_EQ(c->passes[1].className, "");
    EXPECT_EQ(c->passes[2].className, "PostProcessOldFilm");
    EXPECT_EQ(fs::path(c->passes[2].materialPath).filename(), "ColorOldFilm.mat");
    EXPECT_TRUE(fs::is_regular_file(c->passes[2].materialPath));
    EXPECT_EQ(c->passes[0].location.line, 4);
    EXPECT_EQ(c->passes[0].location.column, 3);
    EXPECT_EQ(c->passes[2].classLocation.line, 6);
    EXPECT_EQ(c->passes[2].classLocation.column, 9);
}

TEST_F(ChainParserTest, InternalDoctypeSubsetParsesIdentically) {
    const std::string body = "<PostProcess Version=\"1\">\n"
                             "  <General TextureFormat=\"R16G16B16A16F\"/>\n"
                             "  <Pass Material=\"m.mat\"/>\n"
                             "  <Pass Material=\"m.mat\" Class=\"PostProcessOldFilm\"/>\n"
                             "</PostProcess>\n";
    const std::string doctype =
        "<!DOCTYPE PostProcess [ <!ELEMENT General EMPTY> <!ATTLIST General TextureFormat CDATA #IMPLIED> "
        "<!ELEMENT Pass EMPTY> <!ATTLIST Pass Material CDATA #REQUIRED> ]>\n";
    std::optional<ChainDef> plain = parse("<?xml version=\"1.0\"?>\n" + body, "plain.pp");
    ASSERT_TRUE(plain.has_value()) << formatDiagnostics(diags);
    Diagnostics d2;
    const std::string withPath = (dir / "doctype.pp").string();
    test::writeFile(withPath, "<?xml version=\"1.0\"?>\n" + doctype + body);
    std::optional<ChainDef> withDoctype = parseChainFile(withPath, paths, classes, d2);
    ASSERT_TRUE(withDoctype.has_value()) << formatDiagnostics(d2);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    EXPECT_TRUE(d2.empty()) << formatDiagnostics(d2);
    EXPECT_EQ(withDoctype->format, plain->format);
    EXPECT_EQ(withDoctype->format, TextureFormat::R16G16B16A16F);
    ASSERT_EQ(withDoctype->passes.size(), plain->passes.size());
    ASSERT_EQ(plain->passes.size(), 2u);
    for (std::size_t i = 0; i < plain->passes.size(); ++i) {
        EXPECT_EQ(withDoctype->passes[i].materialRef, plain->passes[i].materialRef);
        EXPECT_EQ(withDoctype->passes[i].materialPath, plain->passes[i].materialPath);
        EXPECT_EQ(withDoctype->passes[i].className, plain->passes[i].className);
        // The DOCTYPE takes one more line; positions shift by exactly that line.
        EXPECT_EQ(withDoctype->passes[i].location.line, plain->passes[i].location.line + 1);
        EXPECT_EQ(withDoctype->passes[i].location.column, plain->passes[i].location.column);
    }
}

TEST_F(ChainParserTest, EachTextureFormatValue) {
    const std::pair<const char*, TextureFormat> cases[] = {
        {"R8G8B8", TextureFormat::R8G8B8},
        {"R8G8B8A8", TextureFormat::R8G8B8A8},
        {"R16G16B16A16F", TextureFormat::R16G16B16A16F},
        {"R32G32B32A32F", TextureFormat::R32G32B32A32F},
    };
    for (const auto& [name, fmt] : cases) {
        Diagnostics d;
        std::optional<ChainDef> c =
            parseChainText((dir / "f.pp").string(),
                           std::string("<PostProcess Version=\"1\"><General TextureFormat=\"") + name +
                               "\"/><Pass Material=\"m.mat\" TextureFormat=\"" + name + "\"/></PostProcess>",
                           paths, classes, d);
        ASSERT_TRUE(c.has_value()) << name << "\n" << formatDiagnostics(d);
        EXPECT_TRUE(d.empty()) << formatDiagnostics(d);
        EXPECT_EQ(c->format, fmt) << name;
        ASSERT_TRUE(c->passes[0].format.has_value());
        EXPECT_EQ(*c->passes[0].format, fmt) << name;
        EXPECT_STREQ(textureFormatName(fmt), name);
    }
    // Without <General> the seed's default applies and no pass overrides it.
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\"><Pass Material=\"m.mat\"/></PostProcess>");
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->format, TextureFormat::R8G8B8);
    EXPECT_FALSE(c->passes[0].format.has_value());
}

TEST_F(ChainParserTest, PassParameterOverrideIsParsed) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\">\n"
                                      "    <Float Name=\"EffectWeight\">0.5</Float>\n"
                                      "  </Pass>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    ASSERT_EQ(c->passes.size(), 1u);
    ASSERT_EQ(c->passes[0].overrides.size(), 1u);
    const ParameterDef& o = c->passes[0].overrides[0];
    EXPECT_EQ(o.name, "EffectWeight");
    EXPECT_EQ(o.type, ParamType::Float);
    ASSERT_EQ(o.values.size(), 1u);
    EXPECT_EQ(o.values[0], 0.5);
    EXPECT_EQ(where(o.location), path + ":3:5");
}

TEST_F(ChainParserTest, MaterialResolvedBesideTheChainThenInRoots) {
    test::writeFile(dir / "roots" / "PostProcess" / "r.mat", "<Material/>");
    paths.materialRoots = {(dir / "roots").string()};
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\"><Pass Material=\"PostProcess/r.mat\"/>"
                                      "<Pass Material=\"m.mat\"/></PostProcess>");
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(fs::path(c->passes[0].materialPath),
              (dir / "roots" / "PostProcess" / "r.mat").lexically_normal());
    EXPECT_EQ(fs::path(c->passes[1].materialPath), (dir / "m.mat").lexically_normal());
}

// ----------------------------------------------------------------------------------------------------------
// XML and version diagnostics

TEST_F(ChainParserTest, PPX001MalformedXml) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "  <Pass Material=\"m.mat\" <\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    ASSERT_EQ(diags.errorCount(), 1u) << formatDiagnostics(diags);
    EXPECT_EQ(diags.all()[0].code, "PPX001");
    EXPECT_EQ(diags.all()[0].location.file, path);
    EXPECT_EQ(diags.all()[0].location.line, 3);
    EXPECT_EQ(diags.all()[0].location.column, 26); // the stray '<'
    EXPECT_EQ(diags.all()[0].severity, Severity::Error);
}

TEST_F(ChainParserTest, PPX001NoRootElement) {
    std::optional<ChainDef> c = parse("<?xml version=\"1.0\"?>\n<!-- nothing -->\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(diags.has("PPX001")) << formatDiagnostics(diags);
    EXPECT_EQ(diags.errorCount(), 1u);
    EXPECT_TRUE(hasDiagAt(diags, "PPX001", Severity::Error, path, 2, 17)); // the end of the text
}

TEST_F(ChainParserTest, PPV001MissingVersionWarns) {
    std::optional<ChainDef> c = parse("<?xml version=\"1.0\"?>\n"
                                      "<PostProcess>\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPV001", Severity::Warning, path, 2, 1));
    EXPECT_EQ(diags.errorCount(), 0u);
    EXPECT_EQ(c->passes.size(), 1u);
}

TEST_F(ChainParserTest, PPV001VersionZeroWarns) {
    std::optional<ChainDef> c = parse("<PostProcess  Version=\"0\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPV001", Severity::Warning, path, 1, 15));
    EXPECT_EQ(diags.errorCount(), 0u);
}

TEST_F(ChainParserTest, PPV003VersionTwoIsUnsupported) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"2\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPV003", Severity::Error, path, 1, 14));
    EXPECT_EQ(diags.errorCount(), 1u);
}

TEST_F(ChainParserTest, PPV002NegativeVersion) {
    std::optional<ChainDef> c = parse("<PostProcess\n    Version=\"-1\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPV002", Severity::Error, path, 2, 5));
}

TEST_F(ChainParserTest, PPV002NonIntegerVersion) {
    for (const char* v : {"abc", "1.0", "", "1x"}) {
        Diagnostics d;
        std::optional<ChainDef> c = parseChainText((dir / "v.pp").string(),
                                                   std::string("<PostProcess Version=\"") + v +
                                                       "\"><Pass Material=\"m.mat\"/></PostProcess>",
                                                   paths, classes, d);
        EXPECT_FALSE(c.has_value()) << v;
        ASSERT_EQ(d.all().size(), 1u) << v << "\n" << formatDiagnostics(d);
        EXPECT_EQ(d.all()[0].code, "PPV002") << v;
        EXPECT_EQ(d.all()[0].severity, Severity::Error);
        EXPECT_EQ(d.all()[0].location.line, 1);
        EXPECT_EQ(d.all()[0].location.column, 14);
    }
}

TEST_F(ChainParserTest, VersionOneIsQuiet) {
    std::optional<ChainDef> c =
        parse("<PostProcess Version=\" 1 \"><Pass Material=\"m.mat\"/></PostProcess>");
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
}

// ----------------------------------------------------------------------------------------------------------
// Chain structure diagnostics

TEST_F(ChainParserTest, PPC001WrongRootElement) {
    std::optional<ChainDef> c = parse("<?xml version=\"1.0\"?>\n"
                                      "  <Chain Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</Chain>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC001", Severity::Error, path, 2, 3));
}

TEST_F(ChainParserTest, PPC006UnknownTextureFormat) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <General TextureFormat=\"RGBA8\"/>\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC006", Severity::Error, path, 2, 12));
    EXPECT_EQ(diags.all()[0].message.find("did you mean"), std::string::npos) << diags.all()[0].message;
}

TEST_F(ChainParserTest, PPC006WrongCaseHintsTheRightName) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <General TextureFormat=\"r16g16b16a16f\"/>\n"
                                      "  <Pass Material=\"m.mat\" TextureFormat=\"r8g8b8a8\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    ASSERT_EQ(diags.errorCount(), 2u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPC006", Severity::Error, path, 2, 12));
    EXPECT_TRUE(hasDiagAt(diags, "PPC006", Severity::Error, path, 3, 26));
    EXPECT_NE(diags.all()[0].message.find("did you mean R16G16B16A16F?"), std::string::npos)
        << diags.all()[0].message;
    EXPECT_NE(diags.all()[1].message.find("did you mean R8G8B8A8?"), std::string::npos)
        << diags.all()[1].message;
}

TEST_F(ChainParserTest, PPC007SecondGeneralIsIgnoredWithNote) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <General TextureFormat=\"R8G8B8A8\"/>\n"
                                      "  <General TextureFormat=\"R32G32B32A32F\"/>\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC007", Severity::Warning, path, 3, 3));
    EXPECT_EQ(c->format, TextureFormat::R8G8B8A8); // the first one counts
    const Diagnostic& d = diags.all()[0];
    ASSERT_EQ(d.notes.size(), 1u);
    EXPECT_EQ(where(d.notes[0].location), path + ":2:3");
}

TEST_F(ChainParserTest, PPC008PassWithoutMaterial) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Pass/>\n"
                                      "    <Pass Material=\"\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_EQ(countCode(diags, "PPC008"), 2u);
    EXPECT_TRUE(hasDiagAt(diags, "PPC008", Severity::Error, path, 2, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPC008", Severity::Error, path, 3, 5));
}

TEST_F(ChainParserTest, PPC009UnknownElement) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "  <Passs Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC009", Severity::Error, path, 3, 3));
}

TEST_F(ChainParserTest, PPC010UnknownAttributesWarn) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\" Author=\"me\">\n"
                                      "  <General TextureFormat=\"R8G8B8\" Size=\"2\"/>\n"
                                      "  <Pass Material=\"m.mat\"\n"
                                      "        Matrial=\"x.mat\"/>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(countCode(diags, "PPC010"), 3u);
    EXPECT_TRUE(hasDiagAt(diags, "PPC010", Severity::Warning, path, 1, 26));
    EXPECT_TRUE(hasDiagAt(diags, "PPC010", Severity::Warning, path, 2, 35));
    EXPECT_TRUE(hasDiagAt(diags, "PPC010", Severity::Warning, path, 4, 9));
}

TEST_F(ChainParserTest, PPC011UnknownClassListsKnownOnes) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\" Class=\"PostProcessNewFilm\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC011", Severity::Error, path, 2, 26));
    EXPECT_NE(diags.all()[0].message.find("PostProcessOldFilm"), std::string::npos) << diags.all()[0].message;
}

TEST_F(ChainParserTest, PPC012NoPassWarns) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <General TextureFormat=\"R8G8B8A8\"/>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(c->passes.empty());
    EXPECT_TRUE(hasDiagAt(diags, "PPC012", Severity::Warning, path, 1, 1));
    EXPECT_EQ(diags.all().size(), 1u);
}

TEST_F(ChainParserTest, PPC013MaterialNotFound) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "  <Pass Class=\"PostProcessOldFilm\" Material=\"missing.mat\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC013", Severity::Error, path, 3, 36));
    EXPECT_EQ(diags.errorCount(), 1u);
}

TEST_F(ChainParserTest, PPC013ChainFileNotFound) {
    const std::string missing = (dir / "nothing.pp").string();
    std::optional<ChainDef> c = parseChainFile(missing, paths, classes, diags);
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC013", Severity::Error, missing, 0, 0));
}

TEST_F(ChainParserTest, PPC014DoctypeNamesAnotherRoot) {
    std::optional<ChainDef> c = parse("<?xml version=\"1.0\"?>\n"
                                      "<!DOCTYPE Material>\n"
                                      "<PostProcess Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC014", Severity::Warning, path, 2, 11)); // the name
}

TEST_F(ChainParserTest, PPC015TextAndContentAreIgnored) {
    std::optional<ChainDef> c =
        parse("<PostProcess Version=\"1\">\n"
              "  stray text\n"
              "  <General TextureFormat=\"R8G8B8\"><Pass Material=\"m.mat\"/></General>\n"
              "  <Pass Material=\"m.mat\">words</Pass>\n"
              "</PostProcess>\n");
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(countCode(diags, "PPC015"), 3u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPC015", Severity::Warning, path, 2, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPC015", Severity::Warning, path, 3, 35));
    EXPECT_TRUE(hasDiagAt(diags, "PPC015", Severity::Warning, path, 4, 26));
    EXPECT_EQ(c->passes.size(), 1u); // the Pass inside General does not count
}

TEST_F(ChainParserTest, PPC016GeneralWithoutFormat) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      " <General/>\n"
                                      " <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPC016", Severity::Warning, path, 2, 2));
    EXPECT_EQ(c->format, TextureFormat::R8G8B8);
}

TEST_F(ChainParserTest, BadPassOverrideFailsTheChain) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Pass Material=\"m.mat\">\n"
                                      "    <Float Name=\"EffectWeight\">0.5 0.5</Float>\n"
                                      "  </Pass>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    EXPECT_TRUE(hasDiagAt(diags, "PPM005", Severity::Error, path, 3, 32));
}

TEST_F(ChainParserTest, AllProblemsOfAFileAreReportedAtOnce) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <General TextureFormat=\"RGB\"/>\n"
                                      "  <Pass/>\n"
                                      "  <Effect/>\n"
                                      "  <Pass Material=\"m.mat\"/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    ASSERT_EQ(diags.all().size(), 3u) << formatDiagnostics(diags);
    EXPECT_EQ(diags.errorCount(), 3u);
    EXPECT_TRUE(hasDiagAt(diags, "PPC006", Severity::Error, path, 2, 12));
    EXPECT_TRUE(hasDiagAt(diags, "PPC008", Severity::Error, path, 3, 3));
    EXPECT_TRUE(hasDiagAt(diags, "PPC009", Severity::Error, path, 4, 3));
}

TEST_F(ChainParserTest, FormatDiagnosticIsGccStyle) {
    std::optional<ChainDef> c = parse("<PostProcess Version=\"1\">\n"
                                      "  <Passes/>\n"
                                      "</PostProcess>\n");
    EXPECT_FALSE(c.has_value());
    ASSERT_EQ(diags.all().size(), 1u);
    EXPECT_EQ(formatDiagnostic(diags.all()[0]),
              path + ":2:3: error[PPC009]: unknown element <Passes> (did you mean 'Pass'?) (a chain holds "
                     "<General>, <Controller> and <Pass> elements)\n");
    Diagnostic w{Severity::Warning, "PPC012", {"a.pp", 0, 0}, "msg", {}};
    w.notes.push_back(Diagnostic{Severity::Note, "", {"b.pp", 3, 0}, "here", {}});
    EXPECT_EQ(formatDiagnostic(w), "a.pp: warning[PPC012]: msg\n  b.pp:3: note: here\n");
}

TEST(XmlDocumentTest, LocatesNodesAttributesAndText) {
    Diagnostics diags;
    const std::string text = "<A>\n"
                             "\t<B  x = '1'  y=\"a>b\" z=\"2\">\n"
                             "   value</B>\n"
                             "</A>\n";
    std::unique_ptr<format::XmlDocument> doc = format::XmlDocument::parse(SourceText("t.xml", text), diags);
    ASSERT_TRUE(doc);
    pugi::xml_node b = doc->root().child("B");
    EXPECT_EQ(where(doc->locate(b)), "t.xml:2:2");
    EXPECT_EQ(where(doc->locate(b, b.attribute("x"))), "t.xml:2:6");
    EXPECT_EQ(where(doc->locate(b, b.attribute("y"))), "t.xml:2:15");
    EXPECT_EQ(where(doc->locate(b, b.attribute("z"))), "t.xml:2:23");
    EXPECT_EQ(where(doc->locateText(b)), "t.xml:3:4");
}

TEST(XmlDocumentTest, ParseIntegerIsStrict) {
    long long v = 0;
    EXPECT_TRUE(format::parseInteger(" 42 ", v));
    EXPECT_EQ(v, 42);
    EXPECT_TRUE(format::parseInteger("+7", v));
    EXPECT_EQ(v, 7);
    EXPECT_TRUE(format::parseInteger("-3", v));
    EXPECT_EQ(v, -3);
    EXPECT_FALSE(format::parseInteger("", v));
    EXPECT_FALSE(format::parseInteger("1.5", v));
    EXPECT_FALSE(format::parseInteger("12abc", v));
    EXPECT_FALSE(format::parseInteger("abc", v));
}

} // namespace

// Limits (docs/robustness.md): 1024 passes parse; the 1025th is one PPC021 at its element.
TEST_F(ChainParserTest, PPC021MoreThanTheMaximumPasses) {
    const auto chainOf = [](int n) {
        std::string text = "<PostProcess Version=\"1\">\n";
        for (int i = 0; i < n; ++i) {
            text += "  <Pass Material=\"m.mat\" />\n";
        }
        return text + "</PostProcess>\n";
    };
    std::optional<ChainDef> c = parse(chainOf(kMaxPassesPerChain));
    ASSERT_TRUE(c.has_value()) << formatDiagnostics(diags);
    EXPECT_EQ(c->passes.size(), static_cast<std::size_t>(kMaxPassesPerChain));

    diags = Diagnostics{};
    c = parse(chainOf(kMaxPassesPerChain + 10));
    EXPECT_FALSE(c.has_value());
    EXPECT_EQ(countCode(diags, "PPC021"), 1u) << formatDiagnostics(diags);
    EXPECT_TRUE(hasDiagAt(diags, "PPC021", Severity::Error, path, kMaxPassesPerChain + 2, 3));
}
