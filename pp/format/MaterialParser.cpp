#include "format/MaterialParser.h"

#include "base/NearName.h"
#include "format/Limits.h"
#include "format/ParameterParser.h"
#include "format/XmlDocument.h"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace ppfx::format {

namespace {

bool isValidDefineName(std::string_view n) {
    if (n.empty() || (n[0] >= '0' && n[0] <= '9')) {
        return false;
    }
    for (char c : n) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
            return false;
        }
    }
    return n.rfind("GL_", 0) != 0 && n.rfind("__", 0) != 0; // reserved by GLSL
}

bool parseShader(const XmlDocument& doc, pugi::xml_node el, const std::string& baseDir,
                 const SearchPaths& paths, ShaderRef& out, Diagnostics& diags) {
    bool ok = true;
    out.location = doc.locate(el);
    auto resolve = [&](pugi::xml_attribute a, std::string& target) {
        if (auto r = resolveFile(a.value(), baseDir, paths.shaderRoots)) {
            target = *r;
        } else {
            Diagnostic& d = diags.error("PPM012", doc.locate(el, a),
                                        std::string("shader file not found: '") + a.value() +
                                            "' (looked beside the material and in the shader roots)");
            noteSearchedPlaces(d, a.value(), baseDir, paths.shaderRoots);
            ok = false;
        }
    };
    std::vector<std::string_view> given; // a repeated attribute is PPM023 (XmlDocument), not resolved again
    for (pugi::xml_attribute a : el.attributes()) {
        std::string_view n = a.name();
        if (std::find(given.begin(), given.end(), n) != given.end()) {
            continue;
        }
        given.push_back(n);
        if (n == "Fragment") {
            resolve(a, out.fragment);
        } else if (n == "Vertex") {
            resolve(a, out.vertex);
        } else {
            diags.warning("PPM014", doc.locate(el, a),
                          "unknown attribute '" + std::string(n) + "' on <Shader> is ignored" +
                              didYouMean(n, {"Fragment", "Vertex"}));
        }
    }
    if (!el.attribute("Fragment")) {
        diags.error("PPM011", out.location, "<Shader> needs a Fragment attribute naming the fragment shader");
        ok = false;
    }
    std::set<std::string> seen;
    for (pugi::xml_node c : el.children()) {
        if (c.type() != pugi::node_element) {
            continue;
        }
        if (std::string_view(c.name()) != "Define") {
            diags.error("PPM017", doc.locate(c),
                        std::string("unexpected <") + c.name() +
                            "> inside <Shader> (only <Define> is allowed)");
            ok = false;
            continue;
        }
        std::string name = c.attribute("Name").value();
        if (!isValidDefineName(name)) {
            diags.error("PPM017", doc.locate(c),
                        "<Define> needs a Name that is a GLSL identifier, got \"" + name + "\"");
            ok = false;
            continue;
        }
        if (!seen.insert(name).second) {
            diags.error("PPM008", doc.locate(c), "define '" + name + "' is given twice");
            ok = false;
            continue;
        }
        std::string value = c.attribute("Value") ? c.attribute("Value").value() : "1";
        if (value.find_first_of("\r\n") != std::string::npos) {
            diags.error("PPM017", doc.locate(c, c.attribute("Value")),
                        "a define's value must be on one line");
            ok = false;
            continue;
        }
        out.defines.emplace_back(std::move(name), std::move(value));
    }
    return ok;
}

} // namespace

std::optional<MaterialDef> parseMaterialFile(const std::string& path, const SearchPaths& paths,
                                             Diagnostics& diags, const SourceLocation& from) {
    std::optional<SourceText> src = SourceText::load(path, diags, "PPM020", from);
    if (!src) {
        return std::nullopt;
    }
    return parseMaterialText(path, src->text(), paths, diags);
}

std::optional<MaterialDef> parseMaterialText(const std::string& path, const std::string& text,
                                             const SearchPaths& paths, Diagnostics& diags) {
    const std::size_t errorsBefore = diags.errorCount();
    std::unique_ptr<XmlDocument> doc = XmlDocument::parse(SourceText(path, text), diags);
    if (!doc) {
        return std::nullopt;
    }
    doc->checkDuplicateAttributes("PPM023", diags);
    pugi::xml_node root = doc->root();
    if (std::string_view(root.name()) != "Material") {
        diags.error("PPM001", doc->locate(root),
                    std::string("the root element of a material must be <Material>, found <") + root.name() +
                        ">");
        return std::nullopt;
    }
    if (!doc->doctypeName().empty() && doc->doctypeName() != "Material") {
        diags.warning("PPC014", doc->doctypeLocation(),
                      "DOCTYPE names '" + doc->doctypeName() + "' but the root element is <Material>");
    }
    checkVersion(*doc, root, diags);
    for (pugi::xml_attribute a : root.attributes()) {
        if (std::string_view(a.name()) != "Version") {
            diags.warning("PPM014", doc->locate(root, a),
                          std::string("unknown attribute '") + a.name() + "' on <Material> is ignored" +
                              didYouMean(a.name(), {"Version"}));
        }
    }

    MaterialDef def;
    def.path = path;
    const std::string baseDir = parentDir(path);
    bool haveShader = false;
    // Name -> position in def.parameters: the duplicate and array checks stay linear in the file's size.
    std::unordered_map<std::string, std::size_t> byName;
    bool tooMany = false;
    // Parameters may sit directly under <Material> or grouped in <Parameters>, as in the original's .plfx.
    auto handleParameter = [&](pugi::xml_node el) {
        if (tooMany) {
            return;
        }
        std::optional<ParameterDef> p = parseParameter(*doc, el, baseDir, paths, diags);
        if (!p) {
            return;
        }
        if (const auto first = byName.find(p->name); first != byName.end()) {
            Diagnostic& d =
                diags.error("PPM008", p->location, "parameter '" + p->name + "' is declared twice");
            d.notes.push_back(Diagnostic{
                Severity::Note, "", def.parameters[first->second].location, "first declared here", {}});
            return;
        }
        if (p->index >= kMaxArrayElements) {
            diags.error("PPM022", p->location,
                        "array element '" + p->name + "' is beyond the limit of " +
                            std::to_string(kMaxArrayElements) + " elements per array");
            tooMany = true; // one error, not one per element after it
            return;
        }
        if (def.parameters.size() >= static_cast<std::size_t>(kMaxParametersPerMaterial)) {
            diags.error("PPM022", p->location,
                        "more than " + std::to_string(kMaxParametersPerMaterial) +
                            " parameters in one material");
            tooMany = true;
            return;
        }
        byName.emplace(p->name, def.parameters.size());
        def.parameters.push_back(std::move(*p));
    };
    for (pugi::xml_node el : root.children()) {
        if (el.type() == pugi::node_pcdata &&
            std::string_view(el.value()).find_first_not_of(" \t\r\n") != std::string_view::npos) {
            diags.warning("PPM014", doc->locate(el), "text inside <Material> is ignored");
            continue;
        }
        if (el.type() != pugi::node_element) {
            continue;
        }
        std::string_view name = el.name();
        if (name == "Shader") {
            if (haveShader) {
                diags.error("PPM017", doc->locate(el),
                            "a material has exactly one <Shader>; this is a second one");
                continue;
            }
            haveShader = true;
            parseShader(*doc, el, baseDir, paths, def.shader, diags);
        } else if (name == "Parameters") {
            for (pugi::xml_node c : el.children()) {
                if (c.type() == pugi::node_element) {
                    handleParameter(c);
                }
            }
        } else {
            handleParameter(el);
        }
    }
    if (!haveShader) {
        diags.error("PPM011", doc->locate(root), "the material has no <Shader Fragment=\"...\"/> element");
    }
    // Kernels must be contiguous from 0: the runtime fills TexelKernel[n] for n = 0, 1, ... (a hole would
    // silently drop the taps after it, as in the original).
    for (const ParameterDef& p : def.parameters) {
        if (p.index > 0 && byName.count(p.baseName + "[" + std::to_string(p.index - 1) + "]") == 0) {
            diags.error("PPM010", p.location,
                        "array element '" + p.name + "' has no predecessor " + p.baseName + "[" +
                            std::to_string(p.index - 1) + "]; array elements must be numbered 0, 1, 2, ...");
        }
    }
    if (diags.errorCount() > errorsBefore) {
        return std::nullopt;
    }
    return def;
}

} // namespace ppfx::format
