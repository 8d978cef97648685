#include "runtime/ChainLoader.h"

#include "format/ChainParser.h"
#include "format/MaterialParser.h"
#include "format/ParameterParser.h"

#include <filesystem>
#include <map>

namespace ppfx::runtime {

std::string LoadedPass::name() const {
    return std::filesystem::path(def.materialPath.empty() ? def.materialRef : def.materialPath)
        .stem()
        .string();
}

bool parseOverride(const std::string& text, ParamOverride& out, std::string& problem) {
    const std::size_t eq = text.find('=');
    const std::size_t dot = text.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
        problem = "expected MATERIAL.PARAM=VALUE (or PASSINDEX.PARAM=VALUE), got '" + text + "'";
        return false;
    }
    out.target = text.substr(0, dot);
    out.param = text.substr(dot + 1, eq - dot - 1);
    out.value = text.substr(eq + 1);
    return true;
}

bool applyOverride(LoadedChain& chain, const ParamOverride& o, Diagnostics& diags) {
    const SourceLocation where{"--set " + o.target + "." + o.param, 0, 0};
    bool isIndex = !o.target.empty() && o.target.find_first_not_of("0123456789") == std::string::npos;
    int matched = 0;
    for (std::size_t i = 0; i < chain.passes.size(); ++i) {
        LoadedPass& p = chain.passes[i];
        if (isIndex ? std::to_string(i) != o.target : p.name() != o.target) {
            continue;
        }
        ++matched;
        const ParamValue* existing = p.params.find(o.param);
        format::ParamType type = format::ParamType::Float;
        if (existing != nullptr) {
            type = existing->type;
        } else if (o.param != "EffectWeight") {
            diags.error("PPR007", where,
                        "pass " + std::to_string(i) + " (" + p.name() + ") has no parameter '" + o.param +
                            "'");
            return false;
        }
        if (type == format::ParamType::Texture) {
            diags.error("PPR007", where, "texture parameters cannot be set from the command line");
            return false;
        }
        ParamValue v;
        v.type = type;
        v.origin = where;
        std::string problem;
        if (!format::parseValues(o.value, type, v.values, problem)) {
            diags.error("PPR007", where, problem);
            return false;
        }
        format::ParameterDef check;
        check.name = o.param;
        check.type = type;
        check.values = v.values;
        check.location = where;
        format::splitArrayName(o.param, check.baseName, check.index);
        if (!format::checkReservedParameter(check, diags)) {
            return false;
        }
        p.params.set(o.param, v, problem);
    }
    if (matched == 0) {
        diags.error("PPR007", where,
                    "no pass " + std::string(isIndex ? "with index " : "uses a material named ") + o.target);
        return false;
    }
    return true;
}

std::optional<LoadedChain> loadChains(const std::vector<std::string>& chainFiles,
                                      const format::SearchPaths& paths, const Registries& registries,
                                      const std::vector<ParamOverride>& overrides, Diagnostics& diags) {
    const std::size_t before = diags.errorCount();
    format::ClassNames classes;
    classes.known = [&](std::string_view n) { return registries.classes.find(n) != nullptr; };
    classes.all = registries.classes.names();

    LoadedChain out;
    std::map<std::string, std::shared_ptr<const format::MaterialDef>> cache; // each file parsed once
    for (const std::string& file : chainFiles) {
        std::optional<format::ChainDef> chain = format::parseChainFile(file, paths, classes, diags);
        if (!chain) {
            continue;
        }
        for (const format::PassDef& pd : chain->passes) {
            LoadedPass lp;
            lp.def = pd;
            lp.chainPath = chain->path;
            lp.format = pd.format.value_or(chain->format);
            auto it = cache.find(pd.materialPath);
            if (it == cache.end()) {
                std::optional<format::MaterialDef> m =
                    format::parseMaterialFile(pd.materialPath, paths, diags, pd.materialLocation);
                it = cache
                         .emplace(pd.materialPath,
                                  m ? std::make_shared<const format::MaterialDef>(std::move(*m)) : nullptr)
                         .first;
            }
            if (!it->second) {
                continue;
            }
            lp.material = it->second;
            lp.params = ParameterBlock::fromMaterial(*lp.material);
            for (const format::ParameterDef& o : pd.overrides) {
                std::string problem;
                if (!lp.params.has(o.name)) {
                    // Allowed (the shader may have the uniform), but a typo would otherwise go unnoticed.
                    diags.warning("PPC018", o.location,
                                  "material '" + lp.name() + "' declares no parameter '" + o.name +
                                      "'; the pass sets it anyway");
                }
                if (!lp.params.set(o.name, ParamValue{o.type, o.values, o.texture, o.location}, problem)) {
                    diags.error("PPC017", o.location, problem);
                }
            }
            for (const auto& [name, value] : lp.params.all()) {
                if (value.type == format::ParamType::Texture && !value.texture.generator.empty() &&
                    registries.textures.find(value.texture.generator) == nullptr) {
                    std::string list;
                    for (const std::string& g : registries.textures.names()) {
                        list += (list.empty() ? "" : ", ") + g;
                    }
                    diags.error("PPM013", value.origin,
                                "unknown texture generator '" + value.texture.generator +
                                    "' (known: " + list + ")");
                }
            }
            out.passes.push_back(std::move(lp));
        }
        out.chains.push_back(std::move(*chain));
    }
    if (diags.errorCount() > before) {
        return std::nullopt;
    }
    for (const ParamOverride& o : overrides) {
        applyOverride(out, o, diags);
    }
    if (diags.errorCount() > before) {
        return std::nullopt;
    }
    return out;
}

} // namespace ppfx::runtime
