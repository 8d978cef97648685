#include "shader/Conditionals.h"

#include <cctype>
#include <climits>
#include <stdexcept>

namespace ppfx::shader {

namespace {

constexpr std::string_view kFunctionLike = "\x01(function-like)"; // a replacement no expression can be

bool isIdentStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool isIdentChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

std::string_view trim(std::string_view s) {
    const std::size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string_view::npos) {
        return {};
    }
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string_view identifier(std::string_view s) {
    std::size_t e = 0;
    while (e < s.size() && isIdentChar(s[e])) {
        ++e;
    }
    return s.substr(0, e);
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

} // namespace

std::optional<long long> evaluateWithMacros(std::string_view expression, const Macros& macros) {
    return evaluate(expression, macros);
}

std::optional<long long> evaluateCondition(std::string_view expression,
                                           const std::vector<std::pair<std::string, std::string>>& macros) {
    Macros m;
    for (const auto& [name, value] : macros) {
        m[name] = value;
    }
    return evaluate(expression, m);
}

std::pair<std::string_view, std::string_view> splitDirective(std::string_view line) {
    line = trim(line);
    if (line.empty() || line[0] != '#') {
        return {};
    }
    line = trim(line.substr(1));
    const std::string_view name = identifier(line);
    return {name, trim(line.substr(name.size()))};
}

ConditionalState::ConditionalState(const std::vector<std::pair<std::string, std::string>>& defines) {
    for (const auto& [name, value] : defines) {
        macros_[name] = value;
    }
}

bool ConditionalState::uncertain() const {
    for (const Group& g : stack_) {
        if (g.uncertain) {
            return true;
        }
    }
    return false;
}

void ConditionalState::directive(std::string_view name, std::string_view rest, int line) {
    if (name == "ifdef" || name == "ifndef" || name == "if") {
        Group g;
        g.parentActive = active();
        if (!g.parentActive) {
            g.taken = true;
        } else {
            decide(g, name == "if" ? evaluate(rest, macros_)
                                   : std::optional<long long>((macros_.count(identifier(rest)) != 0) ==
                                                              (name == "ifdef")));
        }
        stack_.push_back(g);
    } else if (name == "elif" && !stack_.empty()) {
        Group& g = stack_.back();
        if (g.uncertain) {
            g.active = g.parentActive;
        } else if (g.taken) {
            g.active = false;
        } else {
            decide(g, evaluate(rest, macros_));
        }
    } else if (name == "else" && !stack_.empty()) {
        Group& g = stack_.back();
        g.active = g.parentActive && (g.uncertain || !g.taken);
        g.taken = true;
    } else if (name == "endif" && !stack_.empty()) {
        stack_.pop_back();
    } else if (name == "define" && active()) {
        define(rest, line);
    } else if (name == "undef" && active()) {
        const std::string n(identifier(rest));
        macros_.erase(n);
        changes_.push_back({line, n, std::nullopt});
    }
}

void ConditionalState::decide(Group& g, std::optional<long long> value) {
    if (!value) {
        g.uncertain = true;
        g.active = true;
        g.taken = true;
        return;
    }
    g.active = *value != 0;
    g.taken = g.active;
}

void ConditionalState::define(std::string_view rest, int line) {
    const std::string_view name = identifier(rest);
    if (name.empty()) {
        return;
    }
    const std::string_view after = rest.substr(name.size());
    std::string value =
        !after.empty() && after[0] == '(' ? std::string(kFunctionLike) : std::string(trim(after));
    macros_[std::string(name)] = value;
    changes_.push_back({line, std::string(name), std::move(value)});
}

} // namespace ppfx::shader
