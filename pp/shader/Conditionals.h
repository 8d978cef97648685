// The preprocessor conditionals of GLSL as ppfx follows them without a compiler: #ifdef, #ifndef, #if and
// #elif with C's integer expressions, #else, #endif, #define and #undef of object-like macros. Used where
// ppfx must know which branches the compiler will take: the include expander (an #include in a branch not
// taken is not expanded, so its #pragma once does not hide the file from a later include) and the uniform
// scan. A condition it cannot evaluate (a function-like macro, `?:`) leaves the group "uncertain": every
// branch is then taken as possibly active.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ppfx::shader {

using Macros = std::map<std::string, std::string, std::less<>>;

// The value of a preprocessor #if expression with the given object-like macros (name -> replacement), or
// nothing when it uses what ppfx does not evaluate (function-like macros, `?:`, a division by zero, nesting
// deeper than 256). An identifier that is no macro is 0, as the C preprocessor has it.
std::optional<long long> evaluateWithMacros(std::string_view expression, const Macros& macros);
std::optional<long long> evaluateCondition(std::string_view expression,
                                           const std::vector<std::pair<std::string, std::string>>& macros);

// Every #define and #undef carried out, in order (no value: #undef).
struct MacroChange {
    int line = 0;
    std::string name;
    std::optional<std::string> value;
};

class ConditionalState {
public:
    explicit ConditionalState(const std::vector<std::pair<std::string, std::string>>& defines = {});

    // One directive: its name ("ifdef", "define", ...) and the rest of its line, at `line` (recorded with
    // the macro changes). Other directives are ignored.
    void directive(std::string_view name, std::string_view rest, int line);
    // Lines here are compiled (for certain, unless uncertain()).
    [[nodiscard]] bool active() const { return stack_.empty() || stack_.back().active; }
    [[nodiscard]] bool uncertain() const;
    [[nodiscard]] const Macros& macros() const { return macros_; }
    [[nodiscard]] const std::vector<MacroChange>& changes() const { return changes_; }

private:
    struct Group {
        bool parentActive = true;
        bool active = false;
        bool taken = false;     // a branch of the group was taken (the rest are not)
        bool uncertain = false; // a condition of the group could not be evaluated: every branch may be taken
    };
    static void decide(Group& g, std::optional<long long> value);
    void define(std::string_view rest, int line);

    Macros macros_;
    std::vector<MacroChange> changes_;
    std::vector<Group> stack_;
};

// The name and the rest of a directive line ("#  ifdef X" -> "ifdef", "X"), or an empty name when the line
// is no directive.
std::pair<std::string_view, std::string_view> splitDirective(std::string_view line);

} // namespace ppfx::shader
