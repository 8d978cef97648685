#include "shader/ShaderSource.h"

#include "base/SourceText.h"
#include "shader/Conditionals.h"
#include "shader/GlslScanner.h"

#include <algorithm>
#include <sstream>
#include <unordered_set>

namespace ppfx::shader {

namespace {

std::string_view trimLeft(std::string_view s) {
    std::size_t i = s.find_first_not_of(" \t");
    return i == std::string_view::npos ? std::string_view() : s.substr(i);
}

// Expands includes as the compiler's preprocessor will see them: the conditionals are followed
// (shader/Conditionals.h) with the defines of the head, so an #include in a branch not taken is left out, as
// its #pragma once would otherwise hide the file from a later include that is taken.
class Expander {
public:
    Expander(const format::SearchPaths& paths, Diagnostics& diags,
             const std::vector<std::pair<std::string, std::string>>& defines)
        : paths_(paths), diags_(diags), conditions_(defines) {}

    bool expand(const SourceText& src, int depth) {
        const int fileIndex = static_cast<int>(files_.size());
        files_.push_back(src.path());
        stack_.push_back(src.path());
        std::istringstream in(src.text());
        std::string line;
        int lineNo = 0;
        bool ok = true;
        bool seenCode = false;
        while (std::getline(in, line)) {
            ++lineNo;
            if (!line.empty() && line.back() == '\r') {
                line.pop_back();
            }
            const auto [d, rest] = splitDirective(line);
            const SourceLocation here{src.path(), lineNo, static_cast<int>(line.find('#')) + 1};
            conditions_.directive(d, rest, 0);
            const bool skipped = !conditions_.active() && !conditions_.uncertain();
            if (d == "version") {
                // Only the runtime writes #version; a file may repeat the one it is written for.
                std::string r(rest);
                r.erase(r.find_last_not_of(" \t") + 1);
                if (depth > 0 || seenCode || !(r == "450" || r == "450 core")) {
                    diags_.error("PPS010", here,
                                 depth > 0 || seenCode
                                     ? "#version may only appear at the top of the main shader file"
                                     : "unsupported '#version " + r +
                                           "': ppfx shaders are GLSL 4.50 core (#version 450 core)");
                    ok = false;
                }
                emit("", fileIndex, lineNo);
                continue;
            }
            if (skipped && (d == "include" || d == "pragma")) {
                emit("", fileIndex, lineNo); // in a branch not taken: the compiler never sees it
                continue;
            }
            if (d == "pragma" && trimLeft(rest).rfind("once", 0) == 0) {
                onceFiles_.push_back(src.path());
                emit("", fileIndex, lineNo);
                continue;
            }
            if (d == "include") {
                ok = include(rest, src, here, depth) && ok;
                continue;
            }
            if (!trimLeft(line).empty() && trimLeft(line).rfind("//", 0) != 0) {
                seenCode = true;
            }
            emit(line, fileIndex, lineNo);
        }
        stack_.pop_back();
        return ok;
    }

    // Expands a file found in the shader roots (the runtime's own additions) as if the main file included
    // it at its end.
    bool append(const std::string& name, std::string_view prefix) {
        std::optional<std::string> resolved = format::resolveFile(name, "", paths_.shaderRoots);
        if (!resolved) {
            diags_.error("PPS011", {},
                         "the built-in shader '" + name +
                             "' is not in any shader root; set PPFX_DATA_DIR or --data-dir to the ppfx data "
                             "folder");
            return false;
        }
        std::optional<SourceText> text = SourceText::load(*resolved, diags_, "PPS011", {});
        if (!text) {
            return false;
        }
        emitGenerated(prefix);
        return expand(*text, 1);
    }

    // Lines the runtime writes itself (no file holds them), each ending in a line break.
    void emitGenerated(std::string_view text) {
        out_ << text;
        lines_.insert(lines_.end(), static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
                      LineOrigin{});
    }

    std::string code() const { return out_.str(); }
    const std::vector<std::string>& files() const { return files_; }
    const std::vector<LineOrigin>& lines() const { return lines_; }

private:
    void emit(std::string_view text, int file, int line) {
        out_ << text << "\n";
        lines_.push_back(LineOrigin{file, line});
    }

    bool include(std::string_view rest, const SourceText& from, const SourceLocation& here, int depth) {
        if (rest.size() < 2 || !((rest[0] == '"' && rest.find('"', 1) != std::string_view::npos) ||
                                 (rest[0] == '<' && rest.find('>', 1) != std::string_view::npos))) {
            diags_.error("PPS007", here, "malformed #include: write #include \"file.glsl\"");
            return false;
        }
        const char close = rest[0] == '"' ? '"' : '>';
        std::string name(rest.substr(1, rest.find(close, 1) - 1));
        std::optional<std::string> resolved =
            format::resolveFile(name, format::parentDir(from.path()), paths_.shaderRoots);
        if (!resolved) {
            Diagnostic& d = diags_.error("PPS001", here, "include file not found: '" + name + "'");
            format::noteSearchedPlaces(d, name, format::parentDir(from.path()), paths_.shaderRoots);
            return false;
        }
        if (std::find(onceFiles_.begin(), onceFiles_.end(), *resolved) != onceFiles_.end()) {
            return true;
        }
        if (std::find(stack_.begin(), stack_.end(), *resolved) != stack_.end()) {
            Diagnostic& d =
                diags_.error("PPS002", here, "include cycle: '" + *resolved + "' includes itself");
            for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
                d.notes.push_back(
                    Diagnostic{Severity::Note, "", SourceLocation{*it, 0, 0}, "included from here", {}});
            }
            return false;
        }
        if (depth + 1 > kMaxIncludeDepth) {
            diags_.error("PPS003", here, "includes nested deeper than " + std::to_string(kMaxIncludeDepth));
            return false;
        }
        std::optional<SourceText> text = SourceText::load(*resolved, diags_, "PPS011", here);
        if (!text) {
            return false;
        }
        return expand(*text, depth + 1);
    }

    const format::SearchPaths& paths_;
    Diagnostics& diags_;
    std::ostringstream out_;
    std::vector<LineOrigin> lines_;
    std::vector<std::string> files_;
    std::vector<std::string> stack_;
    std::vector<std::string> onceFiles_;
    ConditionalState conditions_;
};

// The runtime's head (every line of it generated) before the expanded files.
ShaderSource assemble(const std::string& head, const Expander& ex, Stage stage) {
    ShaderSource s;
    s.stage = stage;
    s.code = head + ex.code();
    s.files = ex.files();
    s.lines.assign(static_cast<std::size_t>(std::count(head.begin(), head.end(), '\n')), LineOrigin{});
    s.lines.insert(s.lines.end(), ex.lines().begin(), ex.lines().end());
    return s;
}

} // namespace

SourceLocation ShaderSource::locate(int line, int column) const {
    const std::string main = files.empty() ? std::string() : files.front();
    if (line < 1 || line > static_cast<int>(lines.size())) {
        return SourceLocation{main, 0, 0};
    }
    const LineOrigin& o = lines[static_cast<std::size_t>(line - 1)];
    if (o.file < 0 || o.file >= static_cast<int>(files.size())) {
        return SourceLocation{main, 0, 0}; // a line the runtime wrote: the shader as a whole
    }
    return SourceLocation{files[static_cast<std::size_t>(o.file)], o.line, column};
}

std::vector<std::string> vec4Outputs(const std::string& code) {
    // Comments out, then the declarations at brace depth 0: "[layout(...)] out [qualifiers] vec4 NAME;".
    std::string plain;
    plain.reserve(code.size());
    for (std::size_t i = 0; i < code.size(); ++i) {
        if (code[i] == '/' && code.compare(i, 2, "//") == 0) {
            i = code.find('\n', i);
            if (i == std::string::npos) {
                break;
            }
        } else if (code[i] == '/' && code.compare(i, 2, "/*") == 0) {
            i = code.find("*/", i + 2);
            if (i == std::string::npos) {
                break;
            }
            ++i;
            plain += ' ';
            continue;
        }
        plain += code[i];
    }
    static constexpr std::string_view qualifiers[] = {"highp", "mediump", "lowp", "flat", "smooth"};
    std::string_view name;
    const GlslPattern decl = [&name](GlslScanner& s) {
        if (!(s.word("out") && s.blanks())) {
            return false;
        }
        s.skipWordsWithBlanks(qualifiers);
        if (!(s.word("vec4") && s.blanks())) {
            return false;
        }
        name = s.identifier();
        return !name.empty() && (s.skipBlanks(), s.punct(';'));
    };
    std::vector<std::string> names;
    std::unordered_set<std::string_view> seen;
    const std::string_view text(plain);
    int depth = 0;
    std::size_t from = 0;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        const bool end = i == text.size();
        if (end || text[i] == '{' || text[i] == '}') {
            if (depth == 0) {
                forEachMatch(text.substr(from, i - from), decl, [&](std::size_t, std::size_t) {
                    if (seen.insert(name).second) {
                        names.emplace_back(name);
                    }
                });
            }
            if (!end) {
                depth += text[i] == '{' ? 1 : -1;
                from = i + 1;
            }
        }
    }
    return names;
}

std::optional<ShaderSource>
preprocessShaderText(const std::string& path, const std::string& text, Stage stage,
                     const std::vector<std::pair<std::string, std::string>>& defines,
                     const format::SearchPaths& paths, Diagnostics& diags, const std::string& epilogue) {
    std::vector<std::pair<std::string, std::string>> known = defines;
    known.emplace_back(stage == Stage::Vertex ? "PPFX_VERTEX" : "PPFX_FRAGMENT", "1");
    Expander ex(paths, diags, known);
    if (!ex.expand(SourceText(path, text), 0)) {
        return std::nullopt;
    }
    std::string wrapped;
    if (!epilogue.empty()) {
        const std::vector<std::string> outputs = vec4Outputs(ex.code());
        if (outputs.size() == 1) {
            wrapped = outputs[0];
            if (!ex.append(epilogue, "#undef main\n#define PPFX_OUTPUT " + wrapped + "\n")) {
                return std::nullopt;
            }
        }
    }
    std::ostringstream head;
    head << "#version 450 core\n";
    for (const auto& [name, value] : defines) {
        head << "#define " << name << " " << value << "\n";
    }
    head << (stage == Stage::Vertex ? "#define PPFX_VERTEX 1\n" : "#define PPFX_FRAGMENT 1\n");
    if (!wrapped.empty()) {
        head << "#define main ppfx_pass_main\n";
    }
    ShaderSource s = assemble(head.str(), ex, stage);
    s.defines = defines;
    s.wrappedOutput = wrapped;
    return s;
}

std::optional<ShaderSource> preprocessParts(const std::vector<SourcePart>& parts, Stage stage,
                                            const format::SearchPaths& paths, Diagnostics& diags) {
    Expander ex(paths, diags, {{stage == Stage::Vertex ? "PPFX_VERTEX" : "PPFX_FRAGMENT", "1"}});
    bool ok = true;
    for (const SourcePart& part : parts) {
        ok = ex.expand(SourceText(part.path, part.text), 0) && ok;
    }
    if (!ok) {
        return std::nullopt;
    }
    ShaderSource s =
        assemble(std::string("#version 450 core\n") +
                     (stage == Stage::Vertex ? "#define PPFX_VERTEX 1\n" : "#define PPFX_FRAGMENT 1\n"),
                 ex, stage);
    return s;
}

std::optional<ShaderSource> preprocessShader(const std::string& path, Stage stage,
                                             const std::vector<std::pair<std::string, std::string>>& defines,
                                             const format::SearchPaths& paths, Diagnostics& diags,
                                             const SourceLocation& requestedFrom,
                                             const std::string& epilogue) {
    std::optional<SourceText> text = SourceText::load(path, diags, "PPS011", requestedFrom);
    if (!text) {
        return std::nullopt;
    }
    return preprocessShaderText(path, text->text(), stage, defines, paths, diags, epilogue);
}

} // namespace ppfx::shader
