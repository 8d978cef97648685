#include "format/ChainParser.h"

#include "base/NearName.h"
#include "base/SourceText.h"
#include "format/Limits.h"
#include "format/MaterialResolver.h"
#include "format/ParameterParser.h"
#include "format/XmlDocument.h"

#include <algorithm>

namespace ppfx::format {

namespace {

std::string formatNameList() {
    return "R8G8B8, R8G8B8A8, R16G16B16A16F or R32G32B32A32F";
}

std::optional<TextureFormat> parseFormatAttribute(const XmlDocument& doc, pugi::xml_node el,
                                                  pugi::xml_attribute a, Diagnostics& diags) {
    std::string_view v = a.value();
    if (auto f = textureFormatFromName(v)) {
        return f;
    }
    std::string hint;
    std::string upper(v);
    std::transform(upper.begin(), upper.end(), upper.begin(),
                   [](unsigned char c) { return std::toupper(c); });
    if (auto f = textureFormatFromName(upper)) {
        hint = "; names are case-sensitive: did you mean " + std::string(textureFormatName(*f)) + "?";
    } else {
        hint = didYouMean(v, {"R8G8B8", "R8G8B8A8", "R16G16B16A16F", "R32G32B32A32F"});
    }
    diags.error("PPC006", doc.locate(el, a),
                "unknown TextureFormat \"" + std::string(v) + "\" (expected " + formatNameList() + ")" +
                    hint);
    return std::nullopt;
}

void warnUnknownAttributes(const XmlDocument& doc, pugi::xml_node el,
                           std::initializer_list<std::string_view> known, Diagnostics& diags) {
    for (pugi::xml_attribute a : el.attributes()) {
        if (std::find(known.begin(), known.end(), std::string_view(a.name())) == known.end()) {
            diags.warning("PPC010", doc.locate(el, a),
                          std::string("unknown attribute '") + a.name() + "' on <" + el.name() +
                              "> is ignored" +
                              didYouMean(a.name(), std::vector<std::string>(known.begin(), known.end())));
        }
    }
}

} // namespace

std::optional<ChainDef> parseChainFile(const std::string& path, const SearchPaths& paths,
                                       const ClassNames& classes, Diagnostics& diags) {
    std::optional<SourceText> src = SourceText::load(path, diags, "PPC013");
    if (!src) {
        return std::nullopt;
    }
    return parseChainText(path, src->text(), paths, classes, diags);
}

std::optional<ChainDef> parseChainText(const std::string& path, const std::string& text,
                                       const SearchPaths& paths, const ClassNames& classes,
                                       Diagnostics& diags) {
    const std::size_t errorsBefore = diags.errorCount();
    std::unique_ptr<XmlDocument> doc = XmlDocument::parse(SourceText(path, text), diags);
    if (!doc) {
        return std::nullopt;
    }
    doc->checkDuplicateAttributes("PPC022", diags);
    pugi::xml_node root = doc->root();
    if (std::string_view(root.name()) != "PostProcess") {
        diags.error("PPC001", doc->locate(root),
                    std::string("the root element of a chain must be <PostProcess>, found <") + root.name() +
                        ">");
        return std::nullopt;
    }
    if (!doc->doctypeName().empty() && doc->doctypeName() != "PostProcess") {
        diags.warning("PPC014", doc->doctypeLocation(),
                      "DOCTYPE names '" + doc->doctypeName() + "' but the root element is <PostProcess>");
    }
    checkVersion(*doc, root, diags);
    warnUnknownAttributes(*doc, root, {"Version"}, diags);

    ChainDef chain;
    chain.path = path;
    const std::string baseDir = parentDir(path);
    pugi::xml_node firstGeneral;
    auto checkClass = [&](const std::string& name, const SourceLocation& where) {
        if (classes.known && classes.known(name)) {
            return true;
        }
        std::string list;
        for (const std::string& c : classes.all) {
            list += (list.empty() ? "" : ", ") + c;
        }
        diags.error("PPC011", where,
                    "unknown special pass class '" + name + "'" + didYouMean(name, classes.all) +
                        (list.empty() ? std::string() : " (known: " + list + ")"));
        return false;
    };
    int passCount = 0;
    for (pugi::xml_node el : root.children()) {
        if (el.type() == pugi::node_pcdata &&
            std::string_view(el.value()).find_first_not_of(" \t\r\n") != std::string_view::npos) {
            diags.warning("PPC015", doc->locate(el), "text inside <PostProcess> is ignored");
            continue;
        }
        if (el.type() != pugi::node_element) {
            continue;
        }
        const std::string_view name = el.name();
        if (name == "General") {
            if (firstGeneral) {
                Diagnostic& d = diags.warning("PPC007", doc->locate(el),
                                              "a second <General> is ignored (only the first one counts)");
                d.notes.push_back(
                    Diagnostic{Severity::Note, "", doc->locate(firstGeneral), "first <General> is here", {}});
                continue;
            }
            firstGeneral = el;
            warnUnknownAttributes(*doc, el, {"TextureFormat"}, diags);
            pugi::xml_attribute tf = el.attribute("TextureFormat");
            if (!tf || *tf.value() == '\0') {
                diags.warning("PPC016", doc->locate(el),
                              "<General> without a TextureFormat: the chain uses the default R8G8B8");
            } else if (auto f = parseFormatAttribute(*doc, el, tf, diags)) {
                chain.format = *f;
            }
            if (el.first_child()) {
                diags.warning("PPC015", doc->locate(el.first_child()),
                              "<General> is empty by definition; its content is ignored");
            }
        } else if (name == "Pass") {
            PassDef pass;
            pass.location = doc->locate(el);
            if (++passCount > kMaxPassesPerChain) {
                if (passCount == kMaxPassesPerChain + 1) { // once, at the first pass beyond the limit
                    diags.error("PPC021", pass.location,
                                "more than " + std::to_string(kMaxPassesPerChain) + " passes in one chain");
                }
                continue;
            }
            warnUnknownAttributes(*doc, el, {"Material", "Class", "TextureFormat"}, diags);
            pugi::xml_attribute mat = el.attribute("Material");
            if (!mat || *mat.value() == '\0') {
                diags.error("PPC008", pass.location, "<Pass> needs a Material attribute naming a .mat file");
            } else {
                pass.materialRef = mat.value();
                pass.materialLocation = doc->locate(el, mat);
                std::string lookedFor;
                if (auto r = resolveMaterial(pass.materialRef, baseDir, paths, lookedFor)) {
                    pass.materialPath = r->path;
                } else {
                    Diagnostic& d =
                        diags.error("PPC013", pass.materialLocation,
                                    "material not found: '" + pass.materialRef + "'" +
                                        (lookedFor != pass.materialRef
                                             ? " (the original's effect; looked for '" + lookedFor + "')"
                                             : "") +
                                        " (looked beside the chain and in the material roots)");
                    noteSearchedPlaces(d, lookedFor, baseDir, paths.materialRoots);
                }
            }
            if (pugi::xml_attribute cls = el.attribute("Class")) {
                pass.className = cls.value();
                pass.classLocation = doc->locate(el, cls);
                if (checkClass(pass.className, pass.classLocation)) {
                    chain.controllers.push_back(ControllerDef{pass.className,
                                                              {},
                                                              static_cast<int>(chain.passes.size()),
                                                              pass.location,
                                                              pass.classLocation});
                }
            }
            if (pugi::xml_attribute tf = el.attribute("TextureFormat")) {
                pass.format = parseFormatAttribute(*doc, el, tf, diags);
            }
            for (pugi::xml_node c : el.children()) {
                if (c.type() == pugi::node_element) {
                    if (auto p = parseParameter(*doc, c, baseDir, paths, diags)) {
                        pass.overrides.push_back(std::move(*p));
                    }
                } else if (c.type() == pugi::node_pcdata && std::string_view(c.value()).find_first_not_of(
                                                                " \t\r\n") != std::string_view::npos) {
                    diags.warning("PPC015", doc->locate(c), "text inside <Pass> is ignored");
                }
            }
            chain.passes.push_back(std::move(pass));
        } else if (name == "Controller") {
            ControllerDef c;
            c.location = doc->locate(el);
            warnUnknownAttributes(*doc, el, {"Class"}, diags);
            pugi::xml_attribute cls = el.attribute("Class");
            if (!cls || *cls.value() == '\0') {
                diags.error("PPC019", c.location,
                            "<Controller> needs a Class attribute naming a special class");
                continue;
            }
            c.className = cls.value();
            c.classLocation = doc->locate(el, cls);
            const bool known = checkClass(c.className, c.classLocation);
            for (pugi::xml_node a : el.children()) {
                if (a.type() == pugi::node_element) {
                    if (auto p = parseParameter(*doc, a, baseDir, paths, diags)) {
                        const std::string problem =
                            known && classes.checkAttribute
                                ? classes.checkAttribute(c.className, p->name, p->type)
                                : "";
                        if (!problem.empty()) {
                            diags.error("PPC020", p->location, problem);
                            continue;
                        }
                        c.attributes.push_back(std::move(*p));
                    }
                }
            }
            if (known) {
                chain.controllers.push_back(std::move(c));
            }
        } else {
            diags.error("PPC009", doc->locate(el),
                        "unknown element <" + std::string(name) + ">" +
                            didYouMean(name, {"General", "Pass", "Controller"}) +
                            " (a chain holds <General>, <Controller> and <Pass> elements)");
        }
    }
    if (chain.passes.empty() && diags.errorCount() == errorsBefore) {
        diags.warning("PPC012", doc->locate(root), "the chain has no <Pass>: it copies its input unchanged");
    }
    if (diags.errorCount() > errorsBefore) {
        return std::nullopt;
    }
    return chain;
}

} // namespace ppfx::format
