#include "viewer/Script.h"

#include <fstream>
#include <map>
#include <sstream>

namespace ppfx::viewer {

std::optional<std::vector<ScriptCommand>> readScript(const std::string& path, Diagnostics& diags) {
    std::ifstream in(path);
    if (!in) {
        diags.error("PPR011", SourceLocation{path, 0, 0}, "cannot read the script");
        return std::nullopt;
    }
    // verb -> (min, max) argument count
    static const std::map<std::string, std::pair<int, int>> verbs = {
        {"frames", {1, 1}},       {"screenshot", {1, 1}}, {"copy", {2, 2}},   {"wait-reload", {0, 1}},
        {"status", {1, 1}},       {"probe", {3, 3}},      {"set", {1, 1}},    {"quit", {0, 0}},
        {"gbuffer-view", {1, 1}}, {"pass", {2, 2}},       {"edit", {1, 1}},   {"save", {0, 0}},
        {"bypass", {2, 2}},       {"drop", {1, 1}},       {"layout", {1, 1}}, {"resize", {2, 2}},
    };
    std::vector<ScriptCommand> out;
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
        ++line;
        std::istringstream words(text);
        ScriptCommand c;
        c.line = line;
        if (!(words >> c.verb) || c.verb[0] == '#') {
            continue;
        }
        for (std::string w; words >> w;) {
            c.args.push_back(w);
        }
        const auto it = verbs.find(c.verb);
        const SourceLocation where{path, line, 1};
        if (it == verbs.end()) {
            diags.error("PPR011", where, "unknown script command '" + c.verb + "'");
            continue;
        }
        const int n = static_cast<int>(c.args.size());
        if (n < it->second.first || n > it->second.second) {
            diags.error("PPR011", where,
                        "'" + c.verb + "' takes " + std::to_string(it->second.first) +
                            (it->second.first == it->second.second
                                 ? ""
                                 : " to " + std::to_string(it->second.second)) +
                            " argument(s), got " + std::to_string(n));
            continue;
        }
        out.push_back(std::move(c));
    }
    if (diags.hasErrors()) {
        return std::nullopt;
    }
    return out;
}

} // namespace ppfx::viewer
