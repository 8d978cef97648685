#include "renderer/RendererFile.h"

#include "base/NearName.h"
#include "format/ParameterParser.h"
#include "format/XmlDocument.h"

#include <algorithm>
#include <sstream>

namespace ppfx::deferred {

namespace {

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) {
        s += (s.empty() ? "" : ", ") + x;
    }
    return s;
}

RendererPassDef defaultsOf(const PassType& t) {
    RendererPassDef p;
    p.type = &t;
    p.enabled = t.enabledByDefault;
    for (const PassChoice& c : t.choices) {
        p.choices[c.name] = c.values.front();
    }
    for (const PassParameter& d : t.parameters) {
        format::ParameterDef def;
        def.name = d.name;
        def.baseName = d.name;
        def.type = d.type;
        def.values = d.defaults;
        p.parameters.push_back(def);
    }
    return p;
}

std::optional<bool> parseBool(std::string_view v) {
    if (v == "true" || v == "1") {
        return true;
    }
    if (v == "false" || v == "0") {
        return false;
    }
    return std::nullopt;
}

} // namespace

const format::ParameterDef* RendererPassDef::parameter(std::string_view name) const {
    for (const format::ParameterDef& p : parameters) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

const RendererPassDef* RendererDef::find(std::string_view type) const {
    for (const RendererPassDef& p : passes) {
        if (p.type != nullptr && p.type->name == type) {
            return &p;
        }
    }
    return nullptr;
}

RendererDef defaultRenderer() {
    RendererDef r;
    for (const PassType& t : passCatalogue()) {
        r.passes.push_back(defaultsOf(t));
    }
    return r;
}

std::optional<RendererDef> parseRendererFile(const std::string& path, const format::SearchPaths& paths,
                                             Diagnostics& diags) {
    std::optional<SourceText> src = SourceText::load(path, diags, "PPD029");
    if (!src) {
        return std::nullopt;
    }
    return parseRendererText(path, src->text(), paths, diags);
}

std::optional<RendererDef> parseRendererText(const std::string& path, const std::string& text,
                                             const format::SearchPaths& paths, Diagnostics& diags) {
    const std::size_t before = diags.errorCount();
    std::unique_ptr<format::XmlDocument> doc = format::XmlDocument::parse(SourceText(path, text), diags);
    if (!doc) {
        return std::nullopt;
    }
    doc->checkDuplicateAttributes("PPD032", diags);
    pugi::xml_node root = doc->root();
    if (std::string_view(root.name()) != "SceneRenderer") {
        diags.error(
            "PPD020", doc->locate(root),
            std::string("the root element of a scene-renderer file must be <SceneRenderer>, found <") +
                root.name() + ">");
        return std::nullopt;
    }
    format::checkVersion(*doc, root, diags);
    RendererDef def;
    def.path = path;
    const std::string baseDir = format::parentDir(path);
    auto unknownAttribute = [&](pugi::xml_node el, pugi::xml_attribute a) {
        diags.warning("PPD026", doc->locate(el, a),
                      std::string("unknown attribute '") + a.name() + "' on <" + el.name() + "> is ignored");
    };
    for (pugi::xml_attribute a : root.attributes()) {
        if (std::string_view(a.name()) != "Version") {
            unknownAttribute(root, a);
        }
    }
    for (pugi::xml_node el : root.children()) {
        if (el.type() != pugi::node_element) {
            continue;
        }
        const std::string_view name = el.name();
        if (name == "General") {
            for (pugi::xml_attribute a : el.attributes()) {
                const std::string_view an = a.name();
                if (an == "GBuffer") {
                    if (auto p = gbufferPrecisionFromName(a.value())) {
                        def.precision = *p;
                    } else {
                        diags.error("PPD028", doc->locate(el, a),
                                    std::string("GBuffer must be FP16 or FP32, got \"") + a.value() + "\"");
                    }
                } else if (an == "EnvironmentMap") {
                    if (auto r = format::resolveFile(a.value(), baseDir, paths.textureRoots)) {
                        def.environmentMap = *r;
                    } else {
                        Diagnostic& d =
                            diags.error("PPD028", doc->locate(el, a),
                                        std::string("environment map not found: '") + a.value() + "'");
                        format::noteSearchedPlaces(d, a.value(), baseDir, paths.textureRoots);
                    }
                } else {
                    unknownAttribute(el, a);
                }
            }
            continue;
        }
        if (name != "Pass") {
            diags.error("PPD025", doc->locate(el),
                        "unknown element <" + std::string(name) + ">" +
                            didYouMean(name, {"General", "Pass"}) +
                            " (a scene-renderer file holds <General> and <Pass>)");
            continue;
        }
        pugi::xml_attribute typeAttr = el.attribute("Type");
        std::vector<std::string> known;
        for (const PassType& t : passCatalogue()) {
            known.push_back(t.name);
        }
        if (!typeAttr || *typeAttr.value() == '\0') {
            diags.error("PPD021", doc->locate(el), "<Pass> needs a Type (one of " + join(known) + ")");
            continue;
        }
        const PassType* type = findPassType(typeAttr.value());
        if (type == nullptr) {
            diags.error("PPD021", doc->locate(el, typeAttr),
                        std::string("unknown pass type '") + typeAttr.value() + "'" +
                            didYouMean(typeAttr.value(), known) + " (known: " + join(known) + ")");
            continue;
        }
        RendererPassDef pass = defaultsOf(*type);
        pass.enabled = true; // a pass the file names runs unless it says Enabled="false"
        pass.location = doc->locate(el);
        for (pugi::xml_attribute a : el.attributes()) {
            const std::string an = a.name();
            if (an == "Type") {
                continue;
            }
            if (an == "Enabled") {
                if (auto b = parseBool(a.value())) {
                    pass.enabled = *b;
                } else {
                    diags.error("PPD024", doc->locate(el, a),
                                std::string("Enabled must be true or false, got \"") + a.value() + "\"");
                }
                continue;
            }
            if (an == "Flags") {
                std::stringstream ss(a.value());
                std::string f;
                while (std::getline(ss, f, '|')) {
                    f.erase(0, f.find_first_not_of(" \t"));
                    f.erase(f.find_last_not_of(" \t") + 1);
                    if (f.empty()) {
                        continue;
                    }
                    if (std::find(type->flags.begin(), type->flags.end(), f) == type->flags.end()) {
                        diags.error("PPD023", doc->locate(el, a),
                                    "unknown flag '" + f + "' of " + type->name +
                                        (type->flags.empty() ? " (it has none)"
                                                             : " (known: " + join(type->flags) + ")"));
                    } else {
                        pass.flags.insert(f);
                    }
                }
                continue;
            }
            const PassChoice* choice = nullptr;
            for (const PassChoice& c : type->choices) {
                choice = c.name == an ? &c : choice;
            }
            if (choice != nullptr) {
                if (std::find(choice->values.begin(), choice->values.end(), a.value()) ==
                    choice->values.end()) {
                    diags.error("PPD024", doc->locate(el, a),
                                an + " of " + type->name + " must be one of " + join(choice->values) +
                                    ", got \"" + a.value() + "\"");
                } else {
                    pass.choices[an] = a.value();
                }
                continue;
            }
            unknownAttribute(el, a);
        }
        for (pugi::xml_node c : el.children()) {
            if (c.type() != pugi::node_element) {
                continue;
            }
            std::optional<format::ParameterDef> p = format::parseParameter(*doc, c, baseDir, paths, diags);
            if (!p) {
                continue;
            }
            format::ParameterDef* slot = nullptr;
            for (format::ParameterDef& q : pass.parameters) {
                slot = q.name == p->name ? &q : slot;
            }
            if (slot == nullptr) {
                std::vector<std::string> names;
                for (const PassParameter& q : type->parameters) {
                    names.push_back(q.name);
                }
                diags.error("PPD022", p->location,
                            type->name + " has no parameter '" + p->name + "'" + didYouMean(p->name, names) +
                                (names.empty() ? " (it has none)" : " (it has " + join(names) + ")"));
            } else if (slot->type != p->type) {
                diags.error("PPD022", p->location,
                            "parameter '" + p->name + "' of " + type->name + " is a " +
                                format::paramTypeName(slot->type) + ", not a " +
                                format::paramTypeName(p->type));
            } else {
                *slot = *p;
            }
        }
        def.passes.push_back(std::move(pass));
    }
    // Order and combination: everything reads the GBuffer, so it comes first; AO is one technique per run.
    std::map<std::string, const RendererPassDef*> seen;
    bool firstEnabled = true;
    for (const RendererPassDef& p : def.passes) {
        if (auto it = seen.find(p.type->name); it != seen.end()) {
            Diagnostic& d = diags.error("PPD027", p.location, "pass type " + p.type->name + " appears twice");
            d.notes.push_back(Diagnostic{Severity::Note, "", it->second->location, "first one here", {}});
            continue;
        }
        seen[p.type->name] = &p;
        if (p.enabled && firstEnabled && p.type->name != "GBuffer") {
            diags.error("PPD027", p.location,
                        "the first enabled pass must be GBuffer (every other pass reads it), found " +
                            p.type->name);
        }
        firstEnabled = firstEnabled && !p.enabled;
    }
    const RendererPassDef* hbao = def.find("HBAO");
    const RendererPassDef* hdao = def.find("HDAO");
    if (hbao != nullptr && hdao != nullptr && hbao->enabled && hdao->enabled) {
        diags.error("PPD027", hdao->location,
                    "HBAO and HDAO are both enabled: one ambient occlusion per run");
    }
    if (def.find("GBuffer") == nullptr || !def.find("GBuffer")->enabled) {
        diags.error("PPD027", doc->locate(root), "the file has no enabled GBuffer pass");
    }
    if (diags.errorCount() > before) {
        return std::nullopt;
    }
    return def;
}

} // namespace ppfx::deferred
