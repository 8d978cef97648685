#include "shader/UniformScan.h"

#include "shader/Conditionals.h"

#include <cctype>
#include <climits>
#include <map>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace ppfx::shader {

namespace {

bool isIdentStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool isIdentChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Comments become blanks (line breaks kept), so every position stays where the driver counts it.
std::string blankComments(std::string_view code) {
    std::string out(code);
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            for (; i < out.size() && out[i] != '\n'; ++i) {
                out[i] = ' ';
            }
        } else if (out[i] == '/' && out[i + 1] == '*') {
            std::size_t j = i;
            for (; j < out.size() && !(j >= i + 4 && code[j - 1] == '/' && code[j - 2] == '*'); ++j) {
                if (out[j] != '\n') {
                    out[j] = ' ';
                }
            }
            i = j - 1;
        }
    }
    return out;
}

// The code with the lines of branches not taken and every directive blanked, per line whether it is taken
// for certain, and the macro changes on the way.
struct ActiveText {
    std::string text;
    std::vector<bool> certain;
    std::vector<MacroChange> changes;
};

// The macros line by line, for lines asked in increasing order: each change is applied once.
class MacroReplay {
public:
    explicit MacroReplay(const ActiveText& a) : changes_(a.changes) {}
    const Macros& at(int line) {
        for (; next_ < changes_.size() && changes_[next_].line <= line; ++next_) {
            const MacroChange& c = changes_[next_];
            if (c.value) {
                macros_[c.name] = *c.value;
            } else {
                macros_.erase(c.name);
            }
        }
        return macros_;
    }

private:
    const std::vector<MacroChange>& changes_;
    std::size_t next_ = 0;
    Macros macros_;
};

ActiveText readActive(const std::string& code) {
    ActiveText out;
    ConditionalState state;
    std::istringstream in(blankComments(code));
    std::string line;
    while (std::getline(in, line)) {
        const auto [name, rest] = splitDirective(line);
        if (!name.empty()) {
            state.directive(name, rest, static_cast<int>(out.certain.size()) + 1);
            out.text += '\n';
            out.certain.push_back(true);
            continue;
        }
        out.text += state.active() ? line : std::string();
        out.text += '\n';
        out.certain.push_back(!state.uncertain());
    }
    out.changes = state.changes();
    return out;
}

struct Token {
    std::string_view text;
    int line = 0;
    int column = 0;
};

std::vector<Token> tokenize(std::string_view text) {
    std::vector<Token> tokens;
    int line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            lineStart = ++i;
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(c)) != 0) {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        if (isIdentChar(c)) {
            while (j < text.size() && isIdentChar(text[j])) {
                ++j;
            }
        }
        tokens.push_back(Token{text.substr(i, j - i), line, static_cast<int>(i - lineStart) + 1});
        i = j;
    }
    return tokens;
}

// Reads the declaration after a global "uniform" at tokens[i]; returns the index past its ';'.
std::size_t readDeclaration(const std::vector<Token>& t, std::size_t i, const ActiveText& active,
                            MacroReplay& macros, std::vector<UniformDecl>& out) {
    static const std::unordered_set<std::string_view> qualifiers = {"highp", "mediump", "lowp", "precise"};
    ++i;
    while (i < t.size() && qualifiers.count(t[i].text) != 0) {
        ++i;
    }
    if (i >= t.size() || !isIdentStart(t[i].text[0])) {
        return i;
    }
    const std::string type(t[i].text);
    ++i;
    if (i < t.size() && t[i].text == "{") { // a uniform block: ppfx sets none of its members
        for (int depth = 0; i < t.size(); ++i) {
            depth += t[i].text == "{" ? 1 : t[i].text == "}" ? -1 : 0;
            if (depth == 0 && t[i].text == ";") {
                return i + 1;
            }
        }
        return i;
    }
    while (i < t.size() && isIdentStart(t[i].text[0])) {
        UniformDecl d;
        d.name = std::string(t[i].text);
        d.type = type;
        d.line = t[i].line;
        d.column = t[i].column;
        const auto lineIndex = static_cast<std::size_t>(d.line - 1);
        d.certain = lineIndex < active.certain.size() && active.certain[lineIndex];
        ++i;
        if (i < t.size() && t[i].text == "[") {
            std::string size;
            for (++i; i < t.size() && t[i].text != "]"; ++i) {
                size += std::string(t[i].text) + " ";
            }
            const std::optional<long long> n = evaluateWithMacros(size, macros.at(d.line));
            d.arraySize = n && *n > 0 && *n < (1 << 20) ? static_cast<int>(*n) : -1;
            ++i;
        }
        // An initializer ("= 1.0" or "= vec2(1, 2)") up to the next ',' or ';' outside parentheses.
        for (int paren = 0; i < t.size() && !(paren == 0 && (t[i].text == "," || t[i].text == ";")); ++i) {
            paren += t[i].text == "(" ? 1 : t[i].text == ")" ? -1 : 0;
        }
        out.push_back(std::move(d));
        if (i < t.size() && t[i].text == ",") {
            ++i;
            continue;
        }
        break;
    }
    return i < t.size() && t[i].text == ";" ? i + 1 : i;
}

} // namespace

std::vector<UniformDecl> declaredUniforms(const ShaderSource& source) {
    const ActiveText active = readActive(source.code);
    const std::vector<Token> tokens = tokenize(active.text);
    std::vector<UniformDecl> found;
    MacroReplay macros(active);
    int depth = 0;
    for (std::size_t i = 0; i < tokens.size();) {
        const std::string_view w = tokens[i].text;
        if (w == "{" || w == "}") {
            depth += w == "{" ? 1 : -1;
        } else if (depth == 0 && w == "uniform") {
            i = readDeclaration(tokens, i, active, macros, found);
            continue;
        }
        ++i;
    }
    std::unordered_map<std::string_view, int> mentions; // every identifier of the code taken, counted
    for (const Token& t : tokens) {
        if (isIdentStart(t.text[0])) {
            ++mentions[t.text];
        }
    }
    std::unordered_map<std::string, int> declarations;
    for (const UniformDecl& d : found) {
        ++declarations[d.name];
    }
    std::vector<UniformDecl> unique;
    std::unordered_set<std::string> seen;
    for (UniformDecl& d : found) {
        if (seen.insert(d.name).second) {
            d.used = mentions[d.name] > declarations[d.name];
            unique.push_back(std::move(d));
        }
    }
    return unique;
}

} // namespace ppfx::shader
