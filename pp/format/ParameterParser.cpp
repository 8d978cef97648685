#include "format/ParameterParser.h"

#include "base/NearName.h"
#include "format/BuiltinNames.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace ppfx::format {

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',';
}

// Splits on whitespace and commas.
std::vector<std::string_view> tokens(std::string_view text) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isSpace(text[i])) {
            ++i;
        }
        std::size_t j = i;
        while (j < text.size() && !isSpace(text[j])) {
            ++j;
        }
        if (j > i) {
            out.push_back(text.substr(i, j - i));
        }
        i = j;
    }
    return out;
}

bool parseNumber(std::string_view tok, double& out) {
    if (!tok.empty() && tok.front() == '+') {
        tok.remove_prefix(1);
    }
    // Cg/HLSL-style "1.0f" suffixes appear in hand-written files; accept them.
    if (tok.size() > 1 && (tok.back() == 'f' || tok.back() == 'F') &&
        tok.find_first_of("0123456789") != std::string_view::npos) {
        tok.remove_suffix(1);
    }
    auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
    return ec == std::errc() && p == tok.data() + tok.size();
}

struct ReservedRule {
    std::string_view base;
    bool array;
    ParamType type;
};
constexpr ReservedRule kReserved[] = {
    {builtin::SourceColor, false, ParamType::Texture},
    {builtin::SceneColor, false, ParamType::Texture},
    {builtin::ScaleX, false, ParamType::Float},
    {builtin::ScaleY, false, ParamType::Float},
    {builtin::fScaleX, false, ParamType::Float},
    {builtin::fScaleY, false, ParamType::Float},
    {builtin::PixelKernel, true, ParamType::Float2},
    {builtin::TexelKernel, true, ParamType::Float2},
    {builtin::TargetDimension, false, ParamType::Float2},
    {builtin::EffectWeight, false, ParamType::Float},
    {builtin::Timer, false, ParamType::Float},
};

} // namespace

bool splitArrayName(std::string_view name, std::string& base, int& index) {
    const std::size_t open = name.find('[');
    if (open == std::string_view::npos) {
        if (name.find(']') != std::string_view::npos) {
            return false;
        }
        base = std::string(name);
        index = -1;
        return !base.empty();
    }
    if (open == 0 || name.back() != ']' || name.find('[', open + 1) != std::string_view::npos) {
        return false;
    }
    std::string_view digits = name.substr(open + 1, name.size() - open - 2);
    if (digits.empty() || digits.size() > 6) {
        return false;
    }
    int v = 0;
    auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec != std::errc() || p != digits.data() + digits.size() || v < 0) {
        return false;
    }
    base = std::string(name.substr(0, open));
    index = v;
    return true;
}

bool parseValues(std::string_view text, ParamType type, std::vector<double>& out, std::string& problem) {
    const int want = componentCount(type);
    std::vector<std::string_view> toks = tokens(text);
    out.clear();
    if (static_cast<int>(toks.size()) != want) {
        problem = std::string(paramTypeName(type)) + " needs " + std::to_string(want) +
                  (want == 1 ? " number" : " numbers") + ", got " + std::to_string(toks.size());
        return false;
    }
    for (std::string_view t : toks) {
        double v = 0;
        if (!parseNumber(t, v)) {
            // from_chars refuses 1e999 as out of range: that is a non-finite value, not a typo.
            const bool huge = t.find_first_not_of("+-0123456789.eE") == std::string_view::npos &&
                              t.find_first_of("0123456789") != std::string_view::npos;
            problem = huge ? "non-finite value '" + std::string(t) + "' (beyond the float range)"
                           : "'" + std::string(t) + "' is not a number";
            return false;
        }
        if (std::isfinite(v) && std::fabs(v) > 3.4028234663852886e38) {
            problem =
                "non-finite value '" + std::string(t) + "' (beyond the float range; it would become Inf)";
            return false;
        }
        if (!std::isfinite(v)) {
            problem = "non-finite value '" + std::string(t) + "' (NaN and Inf are not allowed in parameters)";
            return false;
        }
        if (isIntegerType(type) && (v != std::floor(v) || std::fabs(v) > 2147483647.0)) {
            problem = "'" + std::string(t) + "' is not an integer";
            return false;
        }
        out.push_back(v);
    }
    return true;
}

bool checkReservedParameter(const ParameterDef& p, Diagnostics& diags) {
    for (const ReservedRule& r : kReserved) {
        if (p.baseName != r.base) {
            continue;
        }
        if (r.array != (p.index >= 0) || p.type != r.type) {
            diags.error("PPM015", p.location,
                        "reserved parameter '" + p.name + "' must be " + (r.array ? "an array of " : "a ") +
                            paramTypeName(r.type) +
                            (r.array ? " elements named " + std::string(r.base) + "[n]" : ""));
            return false;
        }
        const bool isScale = r.base == builtin::ScaleX || r.base == builtin::ScaleY ||
                             r.base == builtin::fScaleX || r.base == builtin::fScaleY;
        if (isScale && !(p.values[0] > 0.0 && p.values[0] <= 1e4)) {
            diags.error("PPM016", p.location,
                        "scale " + p.name + " must be in (0, 10000], got " + std::to_string(p.values[0]));
            return false;
        }
        return true;
    }
    return true;
}

std::optional<ParameterDef> parseParameter(const XmlDocument& doc, pugi::xml_node element,
                                           const std::string& baseDir, const SearchPaths& paths,
                                           Diagnostics& diags) {
    const SourceLocation where = doc.locate(element);
    std::optional<ParamType> type = paramTypeFromName(element.name());
    if (!type) {
        diags.error(
            "PPM003", where,
            std::string("unknown parameter type <") + element.name() + ">" +
                didYouMean(element.name(), {"Float", "Float2", "Float3", "Float4", "Integer", "Integer2",
                                            "Integer3", "Integer4", "Float3x3", "Float4x4", "Texture"}) +
                " (expected Float, Float2..4, Integer, Integer2..4, Float3x3, Float4x4 or Texture)");
        return std::nullopt;
    }
    ParameterDef p;
    p.type = *type;
    p.location = where;
    pugi::xml_attribute nameAttr = element.attribute("Name");
    if (!nameAttr || *nameAttr.value() == '\0') {
        diags.error("PPM004", where, std::string("<") + element.name() + "> has no Name attribute");
        return std::nullopt;
    }
    p.name = nameAttr.value();
    if (!splitArrayName(p.name, p.baseName, p.index)) {
        diags.error("PPM009", doc.locate(element, nameAttr),
                    "malformed parameter name '" + p.name +
                        "' (arrays are written Name[n], n a non-negative integer)");
        return std::nullopt;
    }
    bool ok = true;
    auto unknownAttribute = [&](pugi::xml_attribute a) {
        const std::vector<std::string> known =
            p.type == ParamType::Texture
                ? std::vector<std::string>{"Name", "Create", "Filter", "Wrap", "Size"}
                : std::vector<std::string>{"Name", "Min", "Max", "Step"};
        diags.warning("PPM014", doc.locate(element, a),
                      std::string("unknown attribute '") + a.name() + "' on <" + element.name() +
                          "> is ignored" + didYouMean(a.name(), known));
    };
    if (p.type != ParamType::Texture) {
        for (pugi::xml_attribute a : element.attributes()) {
            const std::string_view an = a.name();
            if (an == "Name") {
                continue;
            }
            if (an == "Min" || an == "Max" || an == "Step") {
                std::vector<double> v;
                std::string problem;
                if (!parseValues(a.value(), ParamType::Float, v, problem) ||
                    (an == "Step" && !(v[0] > 0.0))) {
                    diags.error("PPM021", doc.locate(element, a),
                                "annotation " + std::string(an) + " of '" + p.name +
                                    "' must be one finite number" + (an == "Step" ? " above 0" : ""));
                    ok = false;
                    continue;
                }
                (an == "Min" ? p.minValue : an == "Max" ? p.maxValue : p.step) = v[0];
                continue;
            }
            unknownAttribute(a);
        }
        if (p.minValue && p.maxValue && *p.minValue > *p.maxValue) {
            diags.error("PPM021", where, "parameter '" + p.name + "': Min is above Max");
            ok = false;
        }
        std::string problem;
        if (!parseValues(element.child_value(), p.type, p.values, problem)) {
            const bool nonFinite = problem.rfind("non-finite", 0) == 0;
            diags.error(nonFinite ? "PPM007"
                                  : (problem.find("needs") != std::string::npos ? "PPM005" : "PPM006"),
                        doc.locateText(element), "parameter '" + p.name + "': " + problem);
            return std::nullopt;
        }
    } else {
        TextureSource& t = p.texture;
        for (pugi::xml_attribute a : element.attributes()) {
            std::string_view an = a.name();
            std::string_view av = a.value();
            if (an == "Name") {
                continue;
            }
            if (an == "Filter") {
                if (av == "Linear") {
                    t.filter = Filter::Linear;
                } else if (av == "Nearest") {
                    t.filter = Filter::Nearest;
                } else {
                    diags.error("PPM019", doc.locate(element, a),
                                "Filter must be Linear or Nearest, got \"" + std::string(av) + "\"");
                    ok = false;
                }
            } else if (an == "Wrap") {
                if (av == "Clamp") {
                    t.wrap = Wrap::Clamp;
                } else if (av == "Repeat") {
                    t.wrap = Wrap::Repeat;
                } else if (av == "Mirror") {
                    t.wrap = Wrap::Mirror;
                } else {
                    diags.error("PPM019", doc.locate(element, a),
                                "Wrap must be Clamp, Repeat or Mirror, got \"" + std::string(av) + "\"");
                    ok = false;
                }
            } else if (an == "Create") {
                t.generator = std::string(av);
            } else if (!t.generator.empty() || element.attribute("Create")) {
                // Any other attribute is an argument of the generator; the generator validates it.
                t.args[std::string(an)] = std::string(av);
            } else {
                unknownAttribute(a);
            }
        }
        std::string value = element.child_value();
        const std::size_t b = value.find_first_not_of(" \t\r\n");
        const std::size_t e = value.find_last_not_of(" \t\r\n");
        value = b == std::string::npos ? std::string() : value.substr(b, e - b + 1);
        const bool runtimeInput = p.name == builtin::SourceColor || p.name == builtin::SceneColor;
        if (!t.generator.empty() && !value.empty()) {
            diags.error("PPM013", doc.locateText(element),
                        "texture '" + p.name + "' names both a file and Create=\"" + t.generator + "\"");
            ok = false;
        } else if (runtimeInput && (!value.empty() || !t.generator.empty())) {
            diags.error("PPM015", where,
                        "'" + p.name + "' is bound by the runtime; it takes no file or generator");
            ok = false;
        } else if (!runtimeInput && t.generator.empty()) {
            if (value.empty()) {
                diags.error("PPM013", where,
                            "texture '" + p.name + "' names no file (and no Create generator)");
                ok = false;
            } else if (auto resolved = resolveFile(value, baseDir, paths.textureRoots)) {
                t.file = *resolved;
            } else {
                Diagnostic& d = diags.error("PPM013", doc.locateText(element),
                                            "texture file not found: '" + value +
                                                "' (looked beside the file and in the texture roots)");
                noteSearchedPlaces(d, value, baseDir, paths.textureRoots);
                ok = false;
            }
        }
    }
    if (!ok || !checkReservedParameter(p, diags)) {
        return std::nullopt;
    }
    return p;
}

} // namespace ppfx::format
