#include "gpu/DriverLogLine.h"

#include <climits>

namespace ppfx::gpu {

namespace {

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

// A cursor over one log line.
struct Cursor {
    std::string_view s;
    std::size_t i = 0;

    void blanks() {
        while (i < s.size() && isBlank(s[i])) {
            ++i;
        }
    }
    bool punct(char c) {
        if (i < s.size() && s[i] == c) {
            ++i;
            return true;
        }
        return false;
    }
    bool starts(std::string_view w) {
        if (s.compare(i, w.size(), w) == 0) {
            i += w.size();
            return true;
        }
        return false;
    }
    // \d+, saturated at INT_MAX.
    bool number(int& value) {
        const std::size_t from = i;
        long long v = 0;
        for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) {
            v = v >= INT_MAX ? INT_MAX : v * 10 + (s[i] - '0');
        }
        value = static_cast<int>(v > INT_MAX ? INT_MAX : v);
        return i > from;
    }
    // \s*(.*)$: the rest after its leading blanks, which must not hold a line break ('.' matches none).
    bool message(std::string& out) {
        blanks();
        const std::string_view rest = s.substr(i);
        if (rest.find_first_of("\r\n") != std::string_view::npos) {
            return false;
        }
        out = std::string(rest);
        return true;
    }
};

// ^\s*(\d+):(\d+)\((\d+)\):\s*(error|warning|info)[^:]*:\s*(.*)$
std::optional<DriverLogLine> parseMesa(std::string_view line) {
    Cursor c{line};
    DriverLogLine l;
    c.blanks();
    if (!(c.number(l.sourceString) && c.punct(':') && c.number(l.line) && c.punct('(') &&
          c.number(l.column) && c.punct(')') && c.punct(':'))) {
        return std::nullopt;
    }
    c.blanks();
    l.error = c.starts("error");
    if (!l.error && !c.starts("warning") && !c.starts("info")) {
        return std::nullopt;
    }
    const std::size_t colon = line.find(':', c.i);
    if (colon == std::string_view::npos) {
        return std::nullopt;
    }
    c.i = colon + 1;
    if (!c.message(l.message)) {
        return std::nullopt;
    }
    return l;
}

// ^\s*(\d+)\((\d+)\)\s*:\s*(error|warning)\s*(\S*)\s*:?\s*(.*)$ (the greedy reading is the one that matches,
// if any does: the message starts after the code, e.g. "C0000:", and its blanks).
std::optional<DriverLogLine> parseNvidia(std::string_view line) {
    Cursor c{line};
    DriverLogLine l;
    c.blanks();
    if (!(c.number(l.sourceString) && c.punct('(') && c.number(l.line) && c.punct(')'))) {
        return std::nullopt;
    }
    c.blanks();
    if (!c.punct(':')) {
        return std::nullopt;
    }
    c.blanks();
    l.error = c.starts("error");
    if (!l.error && !c.starts("warning")) {
        return std::nullopt;
    }
    c.blanks();
    while (c.i < line.size() && !isBlank(line[c.i])) {
        ++c.i;
    }
    c.blanks();
    c.punct(':');
    if (!c.message(l.message)) {
        return std::nullopt;
    }
    return l;
}

} // namespace

std::optional<DriverLogLine> DriverLogLine::parse(std::string_view line) {
    std::optional<DriverLogLine> l = parseMesa(line);
    return l ? l : parseNvidia(line);
}

} // namespace ppfx::gpu
