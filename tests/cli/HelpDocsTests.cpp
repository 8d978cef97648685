// The docs name every option the programs take: each option (long and short form) that a program's --help
// prints must appear in the section of the doc that describes that program. ppfx's commands are in
// docs/cli.md ("## `ppfx check ...`" and so on; the options every command shares once, under "Common
// options"), `ppfx render` in docs/deferred.md, ppfx-view in docs/viewer.md, ppfx-make-scenes in
// docs/deferred.md. The help is read as CLI11 prints it, so a new option or a new subcommand is checked
// without touching this file.
#include "CliSupport.h"

#include <algorithm>
#include <cctype>
#include <gtest/gtest.h>
#include <regex>
#include <set>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace ppfx::test;

std::string readDoc(const std::string& name) {
    const std::optional<std::string> text = fileBytes(sourceDir() / "docs" / name);
    EXPECT_TRUE(text.has_value()) << "cannot read docs/" << name;
    return text.value_or("");
}

// The lines of one block of CLI11's help ("Options:", "Subcommands:"): from its title to the next blank line.
std::vector<std::string> helpBlock(const std::string& help, const std::string& title) {
    std::vector<std::string> block;
    bool inside = false;
    for (const std::string& line : textLines(help)) {
        if (!inside) {
            inside = line == title;
        } else if (line.empty()) {
            break;
        } else {
            block.push_back(line);
        }
    }
    return block;
}

// Every name of every option in CLI11's "Options:" block. An entry is "  -i,--input TEXT ...   description";
// a description that does not fit beside the names goes on the next line, indented further, so only lines
// with exactly two spaces before a '-' name options.
std::vector<std::string> helpOptions(const std::string& help) {
    std::vector<std::string> names;
    for (const std::string& line : helpBlock(help, "Options:")) {
        if (line.size() < 3 || line.compare(0, 3, "  -") != 0) {
            continue;
        }
        std::stringstream forms(line.substr(2, line.find(' ', 2) - 2));
        for (std::string name; std::getline(forms, name, ',');) {
            names.push_back(name);
        }
    }
    return names;
}

// The subcommands CLI11 lists in the root's help: "  name   description".
std::vector<std::string> helpSubcommands(const std::string& help) {
    std::vector<std::string> names;
    for (const std::string& line : helpBlock(help, "Subcommands:")) {
        if (line.size() > 2 && line.compare(0, 2, "  ") == 0 && line[2] != ' ') {
            names.push_back(line.substr(2, line.find(' ', 2) - 2));
        }
    }
    return names;
}

int headingLevel(const std::string& line) {
    const std::size_t hashes = line.find_first_not_of('#');
    return hashes != std::string::npos && hashes > 0 && line[hashes] == ' ' ? static_cast<int>(hashes) : 0;
}

// Whether a heading names `needle` in backticks, as "`ppfx check FILE...`" names "ppfx check" (and
// "`ppfx accuracy`" does not name "ppfx a").
bool namesProgram(const std::string& heading, const std::string& needle) {
    const std::size_t at = heading.find("`" + needle);
    if (at == std::string::npos) {
        return false;
    }
    const std::size_t end = at + 1 + needle.size();
    return end < heading.size() && (heading[end] == '`' || heading[end] == ' ');
}

// The Markdown section whose heading holds `needle` in backticks (or, with an empty needle, the text before
// the first "## " heading): up to the next heading of the same or a higher level, its subsections included.
// Fenced code blocks are part of the text but their '#' lines are not headings. Empty when there is none.
std::string docSection(const std::string& doc, const std::string& needle) {
    std::string out;
    bool started = needle.empty();
    int level = started ? 2 : 0; // of the section being copied: the intro ends at the first "## "
    bool fenced = false;
    for (const std::string& line : textLines(doc)) {
        if (line.rfind("```", 0) == 0) {
            fenced = !fenced;
        }
        const int h = fenced ? 0 : headingLevel(line);
        if (started && h > 0 && h <= level && !(needle.empty() && h == 1)) {
            break;
        }
        if (!started && h > 0 && namesProgram(line, needle)) {
            started = true;
            level = h;
        }
        if (started) {
            out += line + "\n";
        }
    }
    return out;
}

// Whether the text names the option as a word of its own: `--frame` is not named by `--frames`, nor `-o` by
// `--output` or `foo-o`.
bool mentions(const std::string& text, const std::string& option) {
    auto isNameChar = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_';
    };
    for (std::size_t at = text.find(option); at != std::string::npos; at = text.find(option, at + 1)) {
        const bool startOk = at == 0 || !isNameChar(text[at - 1]);
        const std::size_t end = at + option.size();
        if (startOk && (end == text.size() || !isNameChar(text[end]))) {
            return true;
        }
    }
    return false;
}

std::string helpOf(const std::string& program, const std::vector<std::string>& args) {
    ProcessOptions po;
    po.timeoutSeconds = 60.0;
    // No display: --help must not need one (ppfx-view reads its options before it opens a window).
    po.extraEnvironment = {"DISPLAY=", "WAYLAND_DISPLAY="};
    std::vector<std::string> all = args;
    all.push_back("--help");
    const ProcessResult r = runProcess(program, all, po);
    EXPECT_EQ(r.exitCode, 0) << commandLine(program, all) << "\n" << r.out << r.err;
    return r.out;
}

// Each option of the help that neither the command's section nor the shared one names, as a failure that
// names the option, the program and the doc.
void expectDocumented(const std::string& what, const std::vector<std::string>& options,
                      const std::string& docName, const std::string& section,
                      const std::string& shared = {}) {
    ASSERT_FALSE(section.empty()) << "docs/" << docName << " has no section for " << what;
    // -h,--help at least: an empty list means the help was not parsed, not that all is documented.
    ASSERT_GE(options.size(), 2u) << "no options read from the help of " << what;
    for (const std::string& option : options) {
        EXPECT_TRUE(mentions(section, option) || mentions(shared, option))
            << what << " --help prints " << option << ", which its section of docs/" << docName
            << " does not mention";
    }
}

const std::string kCommonHeading = "Common options";

// cli.md's "Common options" section: what every ppfx command takes.
std::string commonSection(const std::string& cli) {
    const std::size_t at = cli.find("## " + kCommonHeading);
    if (at == std::string::npos) {
        return {};
    }
    const std::size_t end = cli.find("\n## ", at + 1);
    return cli.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

TEST(HelpDocsTest, MatcherTellsOptionsApart) {
    EXPECT_TRUE(mentions("`--frame N`, `--fps F`", "--frame"));
    EXPECT_FALSE(mentions("`--frames N`", "--frame"));
    EXPECT_FALSE(mentions("`--output`", "-o"));
    EXPECT_TRUE(mentions("`-i IN`, `-o OUT`", "-o"));
    EXPECT_FALSE(mentions("the x-o y", "-o"));
    const std::string doc = "# T\nintro --version\n## `ppfx a`\n--x\n### sub\n--y\n## `ppfx b`\n--z\n"
                            "```\n# not a heading\n```\n--w\n";
    EXPECT_EQ(docSection(doc, "ppfx a"), "## `ppfx a`\n--x\n### sub\n--y\n");
    EXPECT_EQ(docSection(doc, "ppfx b"), "## `ppfx b`\n--z\n```\n# not a heading\n```\n--w\n");
    EXPECT_EQ(docSection(doc, ""), "# T\nintro --version\n");
    EXPECT_EQ(docSection(doc, "ppfx c"), "");
}

TEST(HelpDocsTest, HelpIsParsedAsCli11PrintsIt) {
    const std::string help = "Usage: x [OPTIONS]\n\nPositionals:\n  in TEXT    input\n\nOptions:\n"
                             "  -h,--help                   Print this help message and exit\n"
                             "  --depth TEXT:{8,16}\n                              -- not an option\n"
                             "  --frame INT Excludes: --time\n\nSubcommands:\n  check   a\n  apply   b\n";
    EXPECT_EQ(helpOptions(help), (std::vector<std::string>{"-h", "--help", "--depth", "--frame"}));
    EXPECT_EQ(helpSubcommands(help), (std::vector<std::string>{"check", "apply"}));
}

TEST(HelpDocsTest, EveryPpfxOptionIsInItsSectionOfTheDocs) {
    const std::string ppfx = ppfxBinary().string();
    const std::string cli = readDoc("cli.md");
    const std::string deferred = readDoc("deferred.md");
    const std::string shared = commonSection(cli);
    ASSERT_FALSE(shared.empty()) << "docs/cli.md has no \"## " << kCommonHeading << "\" section";
    const std::string rootHelp = helpOf(ppfx, {});
    expectDocumented("ppfx", helpOptions(rootHelp), "cli.md", docSection(cli, ""), shared);
    const std::vector<std::string> commands = helpSubcommands(rootHelp);
    for (const char* known : {"check", "apply", "explain", "render", "accuracy"}) {
        EXPECT_NE(std::find(commands.begin(), commands.end(), known), commands.end())
            << "ppfx --help does not list " << known;
    }
    for (const std::string& command : commands) {
        const std::string help = helpOf(ppfx, {command});
        const bool render = command == "render";
        const std::string& doc = render ? deferred : cli;
        expectDocumented("ppfx " + command, helpOptions(help), render ? "deferred.md" : "cli.md",
                         docSection(doc, "ppfx " + command), shared);
    }
}

// The shared section holds what every command takes, so that it cannot stand in for a command's own section.
TEST(HelpDocsTest, CommonOptionsAreEveryCommands) {
    const std::string ppfx = ppfxBinary().string();
    const std::string shared = commonSection(readDoc("cli.md"));
    const std::regex optionWord("`(--?[A-Za-z][A-Za-z0-9-]*)");
    std::set<std::string> listed;
    for (auto it = std::sregex_iterator(shared.begin(), shared.end(), optionWord);
         it != std::sregex_iterator(); ++it) {
        listed.insert((*it)[1].str());
    }
    ASSERT_FALSE(listed.empty()) << "no options in the \"" << kCommonHeading << "\" section of docs/cli.md";
    for (const std::string& command : helpSubcommands(helpOf(ppfx, {}))) {
        const std::vector<std::string> options = helpOptions(helpOf(ppfx, {command}));
        for (const std::string& option : listed) {
            EXPECT_NE(std::find(options.begin(), options.end(), option), options.end())
                << "docs/cli.md lists " << option << " as common to every command, but ppfx " << command
                << " --help has no " << option;
        }
    }
}

TEST(HelpDocsTest, EveryViewerOptionIsInTheViewerDoc) {
    const std::string doc = readDoc("viewer.md");
    expectDocumented("ppfx-view", helpOptions(helpOf(PPFX_VIEWER, {})), "viewer.md",
                     docSection(doc, "ppfx-view"));
}

// ppfx-make-scenes prints a one-line usage of its own ("usage: ppfx-make-scenes OUTDIR [NAME...] | --list").
TEST(HelpDocsTest, EveryMakeScenesOptionIsInTheDeferredDoc) {
    const std::string help = helpOf(PPFX_MAKE_SCENES, {});
    std::vector<std::string> options = {"-h", "--help"};
    const std::regex optionWord("(^|[\\s\\[|])(--?[A-Za-z][A-Za-z0-9-]*)");
    for (auto it = std::sregex_iterator(help.begin(), help.end(), optionWord); it != std::sregex_iterator();
         ++it) {
        options.push_back((*it)[2].str());
    }
    ASSERT_GT(options.size(), 2u) << "no options read from: " << help;
    expectDocumented("ppfx-make-scenes", options, "deferred.md",
                     docSection(readDoc("deferred.md"), "ppfx-make-scenes"));
}

} // namespace
