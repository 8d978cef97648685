#include "shader/UniformScan.h"

#include <cctype>
#include <climits>
#include <map>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace ppfx::shader {

namespace {

using Macros = std::map<std::string, std::string, std::less<>>;
constexpr std::string_view kFunctionLike = "\x01(function-like)"; // a replacement no expression can be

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

// A recursive-descent evaluator of #if expressions, C's precedence from || down to unary operators.
class ConditionParser {
public:
    ConditionParser(std::string_view text, const Macros& macros, int depth)
        : text_(text), macros_(macros), depth_(depth) {}

    std::optional<long long> parseAll() {
        std::optional<long long> v = binary(0);
        skip();
        if (!v || i_ != text_.size()) {
            return std::nullopt;
        }
        return v;
    }

private:
    void skip() {
        while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[i_])) != 0) {
            ++i_;
        }
    }
    bool eat(std::string_view op) {
        skip();
        if (text_.compare(i_, op.size(), op) != 0) {
            return false;
        }
        // "<" must not take the first half of "<<" or "<=", "&" of "&&", and so on.
        const std::size_t after = i_ + op.size();
        if (op.size() == 1 && after < text_.size()) {
            const char n = text_[after];
            if ((op == "<" || op == ">") && (n == op[0] || n == '=')) {
                return false;
            }
            if ((op == "&" || op == "|") && n == op[0]) {
                return false;
            }
            if (op == "!" && n == '=') {
                return false;
            }
        }
        i_ = after;
        return true;
    }
    std::string_view identifier() {
        skip();
        const std::size_t from = i_;
        if (i_ < text_.size() && isIdentStart(text_[i_])) {
            while (i_ < text_.size() && isIdentChar(text_[i_])) {
                ++i_;
            }
        }
        return text_.substr(from, i_ - from);
    }

    // Levels of binary operators, loosest first; an empty operator ends a level.
    static constexpr std::string_view kLevels[][6] = {
        {"||"},       {"&&"},     {"|"},           {"^"}, {"&"}, {"==", "!="}, {"<=", ">=", "<", ">"},
        {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"},
    };
    static constexpr int kLevelCount = static_cast<int>(sizeof(kLevels) / sizeof(kLevels[0]));

    std::optional<long long> binary(int level) {
        if (level == kLevelCount) {
            return unary();
        }
        std::optional<long long> left = binary(level + 1);
        while (left) {
            std::string_view op;
            for (std::string_view candidate : kLevels[level]) {
                if (!candidate.empty() && eat(candidate)) {
                    op = candidate;
                    break;
                }
            }
            if (op.empty()) {
                return left;
            }
            const std::optional<long long> right = binary(level + 1);
            if (!right) {
                return std::nullopt;
            }
            left = apply(op, *left, *right);
        }
        return left;
    }

    static std::optional<long long> apply(std::string_view op, long long a, long long b) {
        if ((op == "/" || op == "%") && b == 0) {
            return std::nullopt;
        }
        if ((op == "<<" || op == ">>") && (b < 0 || b > 62)) {
            return std::nullopt;
        }
        // Unsigned arithmetic: a wrap is what the preprocessor's 64-bit arithmetic would give, not UB.
        const auto ua = static_cast<unsigned long long>(a);
        const auto ub = static_cast<unsigned long long>(b);
        if (op == "||")
            return (a != 0 || b != 0) ? 1 : 0;
        if (op == "&&")
            return (a != 0 && b != 0) ? 1 : 0;
        if (op == "|")
            return a | b;
        if (op == "^")
            return a ^ b;
        if (op == "&")
            return a & b;
        if (op == "==")
            return a == b ? 1 : 0;
        if (op == "!=")
            return a != b ? 1 : 0;
        if (op == "<=")
            return a <= b ? 1 : 0;
        if (op == ">=")
            return a >= b ? 1 : 0;
        if (op == "<")
            return a < b ? 1 : 0;
        if (op == ">")
            return a > b ? 1 : 0;
        if (op == "<<")
            return static_cast<long long>(ua << ub);
        if (op == ">>")
            return a >> b;
        if (op == "+")
            return static_cast<long long>(ua + ub);
        if (op == "-")
            return static_cast<long long>(ua - ub);
        if (op == "*")
            return static_cast<long long>(ua * ub);
        if (op == "/")
            return (a == LLONG_MIN && b == -1) ? a : a / b;
        return (a == LLONG_MIN && b == -1) ? 0 : a % b;
    }

    std::optional<long long> unary() {
        // Each '(' and unary operator recurses: a bound on their nesting keeps adversarial input off the
        // stack's end (no shader nests 256 deep).
        if (++nesting_ > kMaxNesting) {
            return std::nullopt;
        }
        std::optional<long long> v = unaryOperand();
        --nesting_;
        return v;
    }

    std::optional<long long> unaryOperand() {
        if (eat("!")) {
            const auto v = unary();
            return v ? std::optional<long long>(*v == 0 ? 1 : 0) : std::nullopt;
        }
        if (eat("-")) {
            const auto v = unary();
            return v ? std::optional<long long>(
                           static_cast<long long>(0ULL - static_cast<unsigned long long>(*v)))
                     : std::nullopt;
        }
        if (eat("+")) {
            return unary();
        }
        if (eat("~")) {
            const auto v = unary();
            return v ? std::optional<long long>(~*v) : std::nullopt;
        }
        return primary();
    }

    std::optional<long long> primary() {
        if (eat("(")) {
            const std::optional<long long> v = binary(0);
            return v && eat(")") ? v : std::nullopt;
        }
        skip();
        if (i_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i_])) != 0) {
            return number();
        }
        const std::string_view id = identifier();
        if (id.empty()) {
            return std::nullopt;
        }
        if (id == "defined") {
            const bool paren = eat("(");
            const std::string_view name = identifier();
            if (name.empty() || (paren && !eat(")"))) {
                return std::nullopt;
            }
            return macros_.count(name) != 0 ? 1 : 0;
        }
        const auto m = macros_.find(id);
        if (m == macros_.end()) {
            return 0;
        }
        if (m->second == kFunctionLike || depth_ >= 16) {
            return std::nullopt;
        }
        return ConditionParser(m->second, macros_, depth_ + 1).parseAll();
    }

    std::optional<long long> number() {
        const std::size_t from = i_;
        while (i_ < text_.size() && isIdentChar(text_[i_])) {
            ++i_;
        }
        std::string digits(text_.substr(from, i_ - from));
        while (!digits.empty() && (digits.back() == 'u' || digits.back() == 'U' || digits.back() == 'l' ||
                                   digits.back() == 'L')) {
            digits.pop_back();
        }
        std::size_t used = 0;
        try {
            const unsigned long long v = std::stoull(digits, &used, 0);
            return used == digits.size() ? std::optional<long long>(static_cast<long long>(v)) : std::nullopt;
        } catch (const std::exception&) {
            return std::nullopt;
        }
    }

    static constexpr int kMaxNesting = 256;
    std::string_view text_;
    const Macros& macros_;
    int depth_;
    int nesting_ = 0;
    std::size_t i_ = 0;
};

std::optional<long long> evaluate(std::string_view expression, const Macros& macros) {
    return ConditionParser(expression, macros, 0).parseAll();
}

// One #if/#ifdef/#ifndef group being read.
struct Conditional {
    bool parentActive = true;
    bool active = false;
    bool taken = false;     // a branch of the group was taken (the rest are not)
    bool uncertain = false; // a condition of the group could not be evaluated: every branch may be taken
};

std::string_view trim(std::string_view s) {
    const std::size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string_view::npos) {
        return {};
    }
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The code with the lines of branches not taken and every directive blanked, and per line whether it is
// taken for certain. The macros are those in force at the end.
struct ActiveText {
    std::string text;
    std::vector<bool> certain;
    Macros macros;
    // Every #define and #undef carried out, in order (line 1-based; no value: #undef), so that an array
    // size is evaluated with the macros of its declaration's line (MacroReplay).
    struct Change {
        int line = 0;
        std::string name;
        std::optional<std::string> value;
    };
    std::vector<Change> changes;
};

// The macros line by line, for lines asked in increasing order: each change is applied once.
class MacroReplay {
public:
    explicit MacroReplay(const ActiveText& a) : changes_(a.changes) {}
    const Macros& at(int line) {
        for (; next_ < changes_.size() && changes_[next_].line <= line; ++next_) {
            const ActiveText::Change& c = changes_[next_];
            if (c.value) {
                macros_[c.name] = *c.value;
            } else {
                macros_.erase(c.name);
            }
        }
        return macros_;
    }

private:
    const std::vector<ActiveText::Change>& changes_;
    std::size_t next_ = 0;
    Macros macros_;
};

class ConditionalReader {
public:
    ActiveText read(const std::string& code) {
        std::istringstream in(blankComments(code));
        std::string line;
        while (std::getline(in, line)) {
            const std::string_view t = trim(line);
            if (!t.empty() && t[0] == '#') {
                directive(trim(t.substr(1)), static_cast<int>(out_.certain.size()) + 1);
                out_.text += '\n';
                out_.certain.push_back(true);
                continue;
            }
            out_.text += active() ? line : std::string();
            out_.text += '\n';
            out_.certain.push_back(!uncertain());
        }
        return std::move(out_);
    }

private:
    bool active() const { return stack_.empty() || stack_.back().active; }
    bool uncertain() const {
        for (const Conditional& c : stack_) {
            if (c.uncertain) {
                return true;
            }
        }
        return false;
    }

    void directive(std::string_view d, int line) {
        std::size_t e = 0;
        while (e < d.size() && isIdentChar(d[e])) {
            ++e;
        }
        const std::string_view name = d.substr(0, e);
        const std::string_view rest = trim(d.substr(e));
        if (name == "ifdef" || name == "ifndef" || name == "if") {
            Conditional c;
            c.parentActive = active();
            if (!c.parentActive) {
                c.taken = true;
            } else {
                decide(c, name == "if" ? evaluate(rest, out_.macros)
                                       : std::optional<long long>((macros().count(identifier(rest)) != 0) ==
                                                                  (name == "ifdef")));
            }
            stack_.push_back(c);
        } else if (name == "elif" && !stack_.empty()) {
            Conditional& c = stack_.back();
            if (c.uncertain) {
                c.active = c.parentActive;
            } else if (c.taken) {
                c.active = false;
            } else {
                decide(c, evaluate(rest, out_.macros));
            }
        } else if (name == "else" && !stack_.empty()) {
            Conditional& c = stack_.back();
            c.active = c.parentActive && (c.uncertain || !c.taken);
            c.taken = true;
        } else if (name == "endif" && !stack_.empty()) {
            stack_.pop_back();
        } else if (name == "define" && active()) {
            define(rest, line);
        } else if (name == "undef" && active()) {
            const std::string n(identifier(rest));
            out_.macros.erase(n);
            out_.changes.push_back({line, n, std::nullopt});
        }
    }

    static void decide(Conditional& c, std::optional<long long> value) {
        if (!value) {
            c.uncertain = true;
            c.active = true;
            c.taken = true;
            return;
        }
        c.active = *value != 0;
        c.taken = c.active;
    }

    static std::string_view identifier(std::string_view s) {
        std::size_t e = 0;
        while (e < s.size() && isIdentChar(s[e])) {
            ++e;
        }
        return s.substr(0, e);
    }

    void define(std::string_view rest, int line) {
        const std::string_view name = identifier(rest);
        if (name.empty()) {
            return;
        }
        const std::string_view after = rest.substr(name.size());
        std::string value =
            !after.empty() && after[0] == '(' ? std::string(kFunctionLike) : std::string(trim(after));
        out_.macros[std::string(name)] = value;
        out_.changes.push_back({line, std::string(name), std::move(value)});
    }

    const Macros& macros() const { return out_.macros; }

    ActiveText out_;
    std::vector<Conditional> stack_;
};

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
            const std::optional<long long> n = evaluate(size, macros.at(d.line));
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

std::optional<long long> evaluateCondition(std::string_view expression,
                                           const std::vector<std::pair<std::string, std::string>>& macros) {
    Macros m;
    for (const auto& [name, value] : macros) {
        m[name] = value;
    }
    return evaluate(expression, m);
}

std::vector<UniformDecl> declaredUniforms(const ShaderSource& source) {
    const ActiveText active = ConditionalReader().read(source.code);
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
