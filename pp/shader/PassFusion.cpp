#include "shader/PassFusion.h"

#include "base/SourceText.h"
#include "shader/GlslScanner.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <set>
#include <sstream>
#include <unordered_set>

namespace ppfx::shader {

namespace {

constexpr std::string_view kPrecisions[] = {"highp", "mediump", "lowp"};
constexpr std::string_view kInterpolations[] = {"flat", "smooth", "noperspective", "centroid"};
constexpr std::string_view kContractInputs[] = {"vTexCoord", "vSourcePixel", "vScenePixel"};

// "layout ( ... )" (up to the first ')', as the expression "layout\s*\([^)]*\)\s*" had it) if the word here
// is layout, then rest. Every "layout(" before the same ')' continues from there: once that continuation
// failed, it is not tried again, so that many of them before one ')' cost one try (the linear bound of
// GlslScanner.h).
class OptionalLayoutThen {
public:
    explicit OptionalLayoutThen(std::function<bool(GlslScanner&)> rest) : rest_(std::move(rest)) {}
    bool operator()(GlslScanner& s) {
        if (!s.word("layout")) {
            return rest_(s);
        }
        s.skipBlanks();
        if (!s.punct('(') || !s.past(')')) {
            return false;
        }
        const std::size_t close = s.pos();
        if (close == failedAfter_) {
            return false;
        }
        s.skipBlanks();
        if (!rest_(s)) {
            failedAfter_ = close;
            return false;
        }
        return true;
    }

private:
    std::function<bool(GlslScanner&)> rest_;
    std::size_t failedAfter_ = std::string_view::npos;
};

// (?:(?:highp|mediump|lowp)\s+)?: a precision qualifier and its blanks, or nothing.
void skipPrecision(GlslScanner& s) {
    const std::size_t at = s.pos();
    if (!(s.wordOf(kPrecisions) && s.blanks())) {
        s.seek(at);
    }
}

// The declarations of the contract's inputs, which the fused program declares once:
// [layout(...)] [flat|smooth|noperspective|centroid ...] in [precision] TYPE
// vTexCoord|vSourcePixel|vScenePixel;
GlslPattern contractInputDeclaration() {
    auto afterQualifiers = [failedAt = std::string_view::npos](GlslScanner& s) mutable {
        s.skipWordsWithBlanks(kInterpolations);
        const std::size_t at = s.pos();
        if (at == failedAt) {
            return false; // the starts inside one run of qualifiers all arrive here
        }
        if (!(s.word("in") && s.blanks())) {
            failedAt = at;
            return false;
        }
        const std::size_t afterIn = s.pos();
        auto typeAndName = [&s] {
            return !s.anyWord().empty() && s.blanks() && s.wordOf(kContractInputs) &&
                   (s.skipBlanks(), s.punct(';'));
        };
        // The precision is optional: "in highp vTexCoord;" has it as its type (the expression backtracked).
        const bool withPrecision = s.wordOf(kPrecisions) && s.blanks() && typeAndName();
        if (withPrecision) {
            return true;
        }
        s.seek(afterIn);
        if (!typeAndName()) {
            failedAt = at;
            return false;
        }
        return true;
    };
    return OptionalLayoutThen(afterQualifiers);
}

// A pass's own output declaration: [layout(...)] out [precision] vec4 name;
GlslPattern outputDeclaration(const std::string& name) {
    return OptionalLayoutThen([name](GlslScanner& s) {
        if (!(s.word("out") && s.blanks())) {
            return false;
        }
        skipPrecision(s);
        return s.word("vec4") && s.blanks() && s.word(name) && (s.skipBlanks(), s.punct(';'));
    });
}

// The identifiers of a piece of text, in order.
std::vector<std::string> identifiers(const std::string& s) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < s.size();) {
        if (isWordChar(s[i]) && std::isdigit(static_cast<unsigned char>(s[i])) == 0) {
            std::size_t e = i;
            while (e < s.size() && isWordChar(s[e])) {
                ++e;
            }
            out.push_back(s.substr(i, e - i));
            i = e;
        } else if (isWordChar(s[i])) {
            while (i < s.size() && isWordChar(s[i])) {
                ++i; // a number (and its suffix)
            }
        } else {
            ++i;
        }
    }
    return out;
}

// Removes every "(...)" and "[...]" group (nested), so declarators are left with their names.
std::string withoutGroups(const std::string& s, char open, char close) {
    std::string out;
    int depth = 0;
    for (char c : s) {
        if (c == open) {
            ++depth;
        } else if (c == close) {
            depth = std::max(0, depth - 1);
        } else if (depth == 0) {
            out += c;
        }
    }
    return out;
}

// Splits at commas outside parentheses and brackets.
std::vector<std::string> splitDeclarators(const std::string& s) {
    std::vector<std::string> parts;
    std::string cur;
    int depth = 0;
    for (char c : s) {
        if (c == '(' || c == '[') {
            ++depth;
        } else if (c == ')' || c == ']') {
            --depth;
        }
        if (c == ',' && depth == 0) {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

const std::set<std::string>& nonNames() {
    static const std::set<std::string> words = {
        "uniform", "const",    "in",        "out",      "inout",     "flat",    "smooth", "noperspective",
        "highp",   "mediump",  "lowp",      "precise",  "invariant", "struct",  "layout", "buffer",
        "shared",  "readonly", "writeonly", "coherent", "volatile",  "restrict"};
    return words;
}

// decl without its "layout ( ... )" qualifiers (balanced parentheses; an unclosed one runs to the end).
std::string withoutLayout(const std::string& decl) {
    std::string out;
    std::size_t i = 0;
    while (i < decl.size()) {
        const bool word = decl.compare(i, 6, "layout") == 0 && (i == 0 || !isWordChar(decl[i - 1])) &&
                          (i + 6 >= decl.size() || !isWordChar(decl[i + 6]));
        if (word) {
            std::size_t j = i + 6;
            while (j < decl.size() && std::isspace(static_cast<unsigned char>(decl[j])) != 0) {
                ++j;
            }
            if (j < decl.size() && decl[j] == '(') {
                int depth = 0;
                for (; j < decl.size(); ++j) {
                    if (decl[j] == '(') {
                        ++depth;
                    } else if (decl[j] == ')' && --depth == 0) {
                        ++j;
                        break;
                    }
                }
                out += ' ';
                i = j;
                continue;
            }
        }
        out += decl[i++];
    }
    return out;
}

// The names one file-scope declaration (text up to its ';' or '{') introduces.
void declarationNames(std::string decl, bool opensBrace, std::vector<std::string>& names,
                      std::unordered_set<std::string>& seen) {
    // layout(...) qualifiers carry parentheses that are not a function's. Removed by hand: a regex would
    // recurse once per character of a long unclosed "layout(" (a stack overflow the fuzzer found).
    decl = withoutLayout(decl);
    const std::vector<std::string> ids = identifiers(decl);
    if (ids.empty() || ids.front() == "precision") {
        return;
    }
    auto add = [&](const std::string& n) {
        if (!n.empty() && nonNames().count(n) == 0 && seen.insert(n).second) {
            names.push_back(n);
        }
    };
    const std::size_t eq = decl.find('=');
    const std::string head = decl.substr(0, eq);
    const std::size_t paren = head.find('(');
    if (paren != std::string::npos) {
        // A function definition or prototype: the name is the identifier just before its parameter list.
        const std::vector<std::string> before = identifiers(head.substr(0, paren));
        if (!before.empty()) {
            add(before.back());
        }
        return;
    }
    if (std::find(ids.begin(), ids.end(), "in") != ids.end()) {
        return; // a shader input: its name must stay the vertex shader's (the builder declares them once)
    }
    if (opensBrace) {
        // "struct Name {" or an interface block "uniform Name {": the type or block name.
        if (!ids.empty()) {
            add(ids.back());
        }
        return;
    }
    const std::vector<std::string> parts = splitDeclarators(decl);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        std::string lhs = parts[i].substr(0, parts[i].find('='));
        lhs = withoutGroups(lhs, '[', ']');
        const std::vector<std::string> v = identifiers(lhs);
        if (!v.empty()) {
            add(v.back());
        }
    }
}

} // namespace

std::string stripComments(const std::string& text) {
    // Comments become one space (so tokens stay apart) and their newlines (so lines stay where they were).
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '/' && text.compare(i, 2, "//") == 0) {
            out += ' ';
            while (i < text.size() && text[i] != '\n') {
                ++i;
            }
            if (i < text.size()) {
                out += '\n';
            }
        } else if (text[i] == '/' && text.compare(i, 2, "/*") == 0) {
            out += ' ';
            i += 2;
            while (i < text.size() && !(text[i] == '*' && text.compare(i, 2, "*/") == 0)) {
                if (text[i] == '\n') {
                    out += '\n';
                }
                ++i;
            }
            ++i; // the '/' of "*/"
        } else {
            out += text[i];
        }
    }
    return out;
}

std::vector<std::string> fileScopeNames(const std::string& plain) {
    std::vector<std::string> names;
    std::unordered_set<std::string> seen; // names, for a linear time on many declarations
    std::string chunk;
    int depth = 0;
    bool lineStart = true;
    bool directive = false;
    for (char c : plain) {
        if (c == '\n') {
            lineStart = true;
            directive = false;
            if (depth == 0) {
                chunk += ' ';
            }
            continue;
        }
        if (lineStart && c != ' ' && c != '\t') {
            lineStart = false;
            directive = c == '#';
        }
        if (directive) {
            continue; // preprocessor lines declare nothing the compiler sees by name here
        }
        if (c == '{') {
            if (depth == 0) {
                declarationNames(chunk, true, names, seen);
                chunk.clear();
            }
            ++depth;
            continue;
        }
        if (c == '}') {
            depth = std::max(0, depth - 1);
            continue;
        }
        if (depth > 0) {
            continue;
        }
        if (c == ';') {
            declarationNames(chunk, false, names, seen);
            chunk.clear();
            continue;
        }
        chunk += c;
    }
    return names;
}

int replacePixelReads(std::string& plain, const std::string& value) {
    // The reads of SourceColor at this fragment's own pixel. texture() at vTexCoord is one only when the
    // source has the target's size; the planner fuses only such passes (no scale).
    static const GlslPattern reads[] = {
        [](GlslScanner& s) {
            return s.tokens({"texture", "(", "SourceColor", ",", "vTexCoord", ")"});
        },
        [](GlslScanner& s) {
            return s.tokens(
                {"ppfx_texelAtPixel", "(", "SourceColor", ",", "vTexCoord", ",", "TargetDimension", ")"});
        },
        [](GlslScanner& s) {
            return s.tokens({"texelFetch", "(", "SourceColor", ",", "ivec2", "(", "gl_FragCoord", ".", "xy",
                             ")", ",", "0", ")"});
        },
    };
    int count = 0;
    for (const GlslPattern& read : reads) {
        count += replaceMatches(plain, read, [&](std::string_view m) {
            // Keep the line count: a read written over several lines leaves its newlines behind.
            return value + std::string(static_cast<std::size_t>(std::count(m.begin(), m.end(), '\n')), '\n');
        });
    }
    return count;
}

FusionTraits analyseFusion(const std::string& text) {
    FusionTraits t;
    const std::string lines = stripComments(text);
    t.globals = fileScopeNames(lines);
    // The scans below see the text with every blank run made one space. A shader with a run longer than any
    // real one is not fused: a limit from when they were regular expressions, which recursed once per
    // character of a run; kept so that what ppfx explain reports does not change.
    std::size_t run = 0;
    std::size_t longest = 0;
    std::string plain;
    plain.reserve(lines.size());
    for (char c : lines) {
        const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
        run = space ? run + 1 : 0;
        longest = std::max(longest, run);
        if (!(space && !plain.empty() && plain.back() == ' ')) {
            plain += space ? ' ' : c;
        }
    }
    if (longest > 4096) {
        t.reason = "it has a run of more than 4096 blank characters";
        return t;
    }
    if (hasWord(plain, "discard")) {
        t.reason = "it uses discard";
        return t;
    }
    if (vec4Outputs(plain).size() > 1) {
        t.reason = "it declares several outputs";
        return t;
    }
    t.fusable = true;
    if (hasWord(plain, "vSourcePixel") || hasWord(plain, "ppfx_SourceSize")) {
        t.reason = "it uses vSourcePixel";
        return t;
    }
    std::string rest = plain;
    replacePixelReads(rest, "ppfx_fusedSource");
    // Its declaration, "uniform [precision] sampler2D SourceColor;", is not a use.
    replaceMatches(
        rest,
        [](GlslScanner& s) {
            if (!(s.word("uniform") && s.blanks())) {
                return false;
            }
            skipPrecision(s);
            return s.word("sampler2D") && s.blanks() && s.word("SourceColor") &&
                   (s.skipBlanks(), s.punct(';'));
        },
        [](std::string_view) { return std::string(" "); });
    if (hasWord(rest, "SourceColor")) {
        t.reason = "it samples SourceColor away from its own pixel";
        return t;
    }
    t.perPixelSource = true;
    return t;
}

std::string fusedPrefix(std::size_t stage) {
    return "ppfx_f" + std::to_string(stage) + "_";
}

std::string stageLimitUniform(std::size_t stage) {
    return "ppfx_StageLimit" + std::to_string(stage);
}
std::string stageDitherUniform(std::size_t stage) {
    return "ppfx_StageDither" + std::to_string(stage);
}
std::string stageSaltUniform(std::size_t stage) {
    return "ppfx_StageSalt" + std::to_string(stage);
}

std::optional<ShaderSource> buildFusedShader(const std::vector<FusionStage>& stages,
                                             const format::SearchPaths& paths, Diagnostics& diags) {
    if (stages.size() < 2) {
        diags.error("PPS012", {}, "internal: a fused program needs at least two passes");
        return std::nullopt;
    }
    std::vector<SourcePart> parts;
    std::vector<std::string> ownOutputs(stages.size()); // per stage: its own output, renamed; empty: shared
    // The shader contract's inputs and shared output, declared once for every stage (a stage's own
    // declarations of the inputs are removed below), and the value a later stage reads.
    parts.push_back({"<fused prologue>", "#include \"common/postprocess.glsl\"\n"
                                         "vec4 ppfx_fusedSource; // the previous stage's stored value\n"});
    for (std::size_t k = 0; k < stages.size(); ++k) {
        const FusionStage& st = stages[k];
        std::optional<SourceText> text = SourceText::load(st.fragmentPath, diags, "PPS011", {});
        if (!text) {
            return std::nullopt;
        }
        const FusionTraits traits = analyseFusion(text->text());
        if (!traits.fusable || (k > 0 && !traits.perPixelSource)) {
            diags.error("PPS012", {st.fragmentPath, 0, 0}, "cannot fuse this pass: " + traits.reason);
            return std::nullopt;
        }
        std::string plain = stripComments(text->text());
        if (k > 0) {
            replacePixelReads(plain, "ppfx_fusedSource");
        }
        replaceMatches(plain, contractInputDeclaration(), [](std::string_view) { return std::string(" "); });
        const std::string prefix = fusedPrefix(k);
        // A pass that declares its own output keeps it as a plain global of its own (renamed with its other
        // names); the generated main reads it there.
        const std::vector<std::string> own = vec4Outputs(plain);
        if (!own.empty()) {
            replaceMatches(plain, outputDeclaration(own.front()),
                           [&](std::string_view) { return "vec4 " + own.front() + ";"; });
            ownOutputs[k] = prefix + own.front();
        }
        std::ostringstream open;
        std::ostringstream close;
        open << "#define main " << prefix << "main\n";
        close << "#undef main\n";
        for (const std::string& g : traits.globals) {
            if (g != "main") {
                open << "#define " << g << " " << prefix << g << "\n";
                close << "#undef " << g << "\n";
            }
        }
        for (const auto& [name, value] : st.defines) {
            open << "#define " << name << " " << value << "\n";
            close << "#undef " << name << "\n";
        }
        parts.push_back({"<fused stage " + std::to_string(k) + ">", open.str()});
        parts.push_back({st.fragmentPath, plain});
        parts.push_back({"<fused stage " + std::to_string(k) + " end>", close.str()});
    }
    // The program's one output: the one the stages' shared files declare (common/postprocess.glsl's
    // fragColor), else one of its own. A stage without its own output writes that one.
    std::optional<ShaderSource> body = preprocessParts(parts, Stage::Fragment, paths, diags);
    if (!body) {
        return std::nullopt;
    }
    const std::vector<std::string> outputs = vec4Outputs(body->code);
    if (outputs.size() > 1) {
        diags.error("PPS012", {stages.front().fragmentPath, 0, 0},
                    "cannot fuse these passes: their files declare " + std::to_string(outputs.size()) +
                        " vec4 outputs");
        return std::nullopt;
    }
    std::ostringstream main;
    main << "#include \"common/output.glsl\"\n";
    std::string out = outputs.empty() ? std::string() : outputs.front();
    if (out.empty()) {
        out = "ppfx_fusedOutput";
        main << "layout(location = 0) out vec4 " << out << ";\n";
    }
    for (std::size_t k = 0; k < stages.size(); ++k) {
        if (ownOutputs[k].empty()) {
            if (outputs.empty()) {
                diags.error("PPS012", {stages[k].fragmentPath, 0, 0},
                            "cannot fuse this pass: it declares no vec4 output");
                return std::nullopt;
            }
            ownOutputs[k] = out;
        }
    }
    for (std::size_t k = 0; k + 1 < stages.size(); ++k) {
        main << "uniform float " << stageLimitUniform(k) << ";\n"
             << "uniform float " << stageDitherUniform(k) << ";\n"
             << "uniform uint " << stageSaltUniform(k) << ";\n";
    }
    main << "void main() {\n";
    for (std::size_t k = 0; k < stages.size(); ++k) {
        main << "    " << fusedPrefix(k) << "main();\n";
        if (k + 1 < stages.size()) {
            main << "    ppfx_fusedSource = ppfx_storeAs(ppfx_outputRule(" << ownOutputs[k] << ", "
                 << stageLimitUniform(k) << ", " << stageDitherUniform(k) << ", " << stageSaltUniform(k)
                 << "), " << static_cast<int>(stages[k].store) << ");\n";
        }
    }
    main << "    " << out << " = ppfx_applyOutputRule(" << ownOutputs.back() << ");\n}\n";
    parts.push_back({"<fused main>", main.str()});
    std::optional<ShaderSource> s = preprocessParts(parts, Stage::Fragment, paths, diags);
    if (s) {
        s->wrappedOutput = out;
    }
    return s;
}

} // namespace ppfx::shader
