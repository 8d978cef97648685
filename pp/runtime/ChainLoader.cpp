#include "runtime/ChainLoader.h"

#include "base/NearName.h"
#include "format/ChainParser.h"
#include "format/MaterialParser.h"
#include "format/ParameterParser.h"
#include "image/ImageFile.h"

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

SourceLocation LoadedChain::location() const {
    return chains.empty() ? SourceLocation{} : SourceLocation{chains.front().path, 0, 0};
}

ControllerScope LoadedChain::scopeOf(const LoadedController& c) {
    ControllerScope scope;
    for (int i = c.firstPass; i < c.firstPass + c.passCount; ++i) {
        scope.passes.push_back(&passes[static_cast<std::size_t>(i)].params);
    }
    return scope;
}

void configureControllers(LoadedChain& chain) {
    for (std::size_t k = 0; k < chain.controllers.size(); ++k) {
        const LoadedController& c = chain.controllers[k];
        const ControllerScope scope = chain.scopeOf(c);
        // Every value this controller sets records it (ParamValue::pushedBy), also one equal to what was
        // there.
        for (ParameterBlock* p : scope.passes) {
            p->markPushes(static_cast<int>(k));
        }
        for (std::size_t i = 0; i < scope.passes.size(); ++i) {
            const bool last = i + 1 == scope.passes.size();
            scope.setPass(i, "EffectWeight", {last ? c.attributes.scalar("EffectWeight", 1.0) : 1.0});
        }
        if (c.info != nullptr && c.info->configure) {
            c.info->configure(c.attributes, scope);
        }
        for (ParameterBlock* p : scope.passes) {
            p->markPushes(-1);
        }
    }
}

namespace {

const AttributeDef* findAttribute(const PassClassInfo& info, const std::string& name) {
    for (const AttributeDef& a : info.attributes) {
        if (a.name == name) {
            return &a;
        }
    }
    return nullptr;
}

std::vector<std::string> attributeNames(const PassClassInfo& info) {
    std::vector<std::string> names;
    for (const AttributeDef& a : info.attributes) {
        names.push_back(a.name);
    }
    return names;
}

std::vector<std::string> parameterNames(const ParameterBlock& params) {
    std::vector<std::string> names;
    for (const auto& [name, value] : params.all()) {
        names.push_back(name);
    }
    return names;
}

std::string attributeList(const PassClassInfo& info) {
    std::string list;
    for (const AttributeDef& a : info.attributes) {
        list += (list.empty() ? "" : ", ") + a.name;
    }
    return list;
}

bool applyControllerOverride(LoadedChain& chain, const ParamOverride& o, Diagnostics& diags) {
    const SourceLocation where{"--set " + o.target + "." + o.param, 0, 0};
    for (LoadedController& c : chain.controllers) {
        if (c.className != o.target) {
            continue;
        }
        const AttributeDef* a = findAttribute(*c.info, o.param);
        if (a == nullptr) {
            diags.error("PPR007", where,
                        "class " + o.target + " has no attribute '" + o.param + "'" +
                            didYouMean(o.param, attributeNames(*c.info)) + " (it has " +
                            attributeList(*c.info) + ")");
            return false;
        }
        ParamValue v;
        v.type = a->type;
        v.origin = where;
        std::string problem;
        if (!format::parseValues(o.value, a->type, v.values, problem)) {
            diags.error("PPR007", where, problem);
            return false;
        }
        c.attributes.set(o.param, v, problem);
    }
    return true;
}

} // namespace

bool applyOverride(LoadedChain& chain, const ParamOverride& o, Diagnostics& diags) {
    for (const LoadedController& c : chain.controllers) {
        if (c.className == o.target) {
            return applyControllerOverride(chain, o, diags);
        }
    }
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
                            "'" + didYouMean(o.param, parameterNames(p.params)));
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
        std::vector<std::string> targets;
        for (const LoadedPass& p : chain.passes) {
            targets.push_back(p.name());
        }
        for (const LoadedController& c : chain.controllers) {
            targets.push_back(c.className);
        }
        diags.error("PPR007", where,
                    "no pass " + std::string(isIndex ? "with index " : "uses a material named ") + o.target +
                        (isIndex ? std::string() : didYouMean(o.target, targets)));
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
    classes.checkAttribute = [&](std::string_view cls, std::string_view attr,
                                 format::ParamType type) -> std::string {
        const PassClassInfo* info = registries.classes.find(cls);
        const AttributeDef* def = info == nullptr ? nullptr : findAttribute(*info, std::string(attr));
        if (def == nullptr) {
            return "class " + std::string(cls) + " has no attribute '" + std::string(attr) + "'" +
                   (info == nullptr ? std::string() : didYouMean(attr, attributeNames(*info))) + " (it has " +
                   (info == nullptr ? std::string() : attributeList(*info)) + ")";
        }
        if (def->type != type) {
            return "attribute '" + std::string(attr) + "' of " + std::string(cls) + " is a " +
                   format::paramTypeName(def->type) + ", not a " + format::paramTypeName(type);
        }
        return {};
    };

    LoadedChain out;
    std::map<std::string, std::shared_ptr<const format::MaterialDef>> cache; // each file parsed once
    for (const std::string& file : chainFiles) {
        std::optional<format::ChainDef> chain = format::parseChainFile(file, paths, classes, diags);
        if (!chain) {
            continue;
        }
        const int firstPass = static_cast<int>(out.passes.size());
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
                                  "material '" + lp.name() + "' declares no parameter '" + o.name + "'" +
                                      didYouMean(o.name, parameterNames(lp.params)) +
                                      "; the pass sets it anyway");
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
        const int chainPasses = static_cast<int>(out.passes.size()) - firstPass;
        for (const format::ControllerDef& cd : chain->controllers) {
            LoadedController lc;
            lc.className = cd.className;
            lc.info = registries.classes.find(cd.className);
            lc.firstPass = firstPass;
            lc.passCount = chainPasses;
            lc.pass = cd.pass;
            lc.location = cd.location;
            if (lc.info == nullptr) {
                continue; // reported by the parser
            }
            for (const AttributeDef& a : lc.info->attributes) {
                ParamValue v;
                v.type = a.type;
                v.values = a.defaults;
                std::string problem;
                lc.attributes.set(a.name, v, problem);
            }
            // The parser has checked every attribute against the class (PPC020, through ClassNames).
            for (const format::ParameterDef& a : cd.attributes) {
                std::string problem;
                lc.attributes.set(a.name, ParamValue{a.type, a.values, a.texture, a.location}, problem);
            }
            out.controllers.push_back(std::move(lc));
        }
        out.chains.push_back(std::move(*chain));
    }
    if (diags.errorCount() > before) {
        return std::nullopt;
    }
    // Controller attributes first, then the controllers' pushes, then the passes' own --set values, so what a
    // user sets on a pass wins over what a controller derives.
    auto isControllerTarget = [&](const ParamOverride& o) {
        for (const LoadedController& c : out.controllers) {
            if (c.className == o.target) {
                return true;
            }
        }
        return false;
    };
    for (const ParamOverride& o : overrides) {
        if (isControllerTarget(o)) {
            applyOverride(out, o, diags);
        }
    }
    configureControllers(out);
    // Controllers derive scales from their attributes (Strength, LetterSize, ...): hold those to the same
    // rule as scales written in a material.
    for (const LoadedController& c : out.controllers) {
        for (int i = c.firstPass; i < c.firstPass + c.passCount; ++i) {
            for (const char* axis : {"ScaleX", "ScaleY", "fScaleX", "fScaleY"}) {
                const ParamValue* v = out.passes[static_cast<std::size_t>(i)].params.find(axis);
                if (v != nullptr && !(v->values[0] > 0.0 && v->values[0] <= 1e4)) {
                    diags.error("PPM016", c.location,
                                c.className + " sets " + axis + " of pass " +
                                    std::to_string(i - c.firstPass) + " to " + std::to_string(v->values[0]) +
                                    ", outside (0, 10000]");
                }
            }
        }
    }
    for (const ParamOverride& o : overrides) {
        if (!isControllerTarget(o)) {
            applyOverride(out, o, diags);
        }
    }
    if (diags.errorCount() > before) {
        return std::nullopt;
    }
    return out;
}

int outputChannels(const LoadedChain& chain, int inputChannels, const std::string& outputPath) {
    const bool inputAlpha = inputChannels == 2 || inputChannels == 4;
    const bool chainAlpha = chain.passes.empty() || format::hasAlpha(chain.passes.back().format);
    return inputAlpha && chainAlpha && image::fileSupportsAlpha(outputPath) ? 4 : 3;
}

} // namespace ppfx::runtime
