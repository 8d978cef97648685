#include "viewer/ControllerSaver.h"

#include "viewer/ParameterSaver.h"

#include <algorithm>

namespace ppfx::viewer {

namespace {

const runtime::ParamValue* valueOf(const runtime::LoadedChain& chain, const EditKey& e) {
    const auto pass = static_cast<std::size_t>(e.first);
    return pass < chain.passes.size() ? chain.passes[pass].params.find(e.second) : nullptr;
}

// A value unlike the attribute's, to see which pushed values follow it. Positive stays positive (scales).
std::vector<double> perturbed(std::vector<double> values) {
    for (double& v : values) {
        v = v * 2.0 + 1.0;
    }
    return values;
}

bool isSetOnCommandLine(const runtime::ParamValue& v) {
    return v.origin.line <= 0 && v.origin.file.rfind("--set", 0) == 0;
}

} // namespace

runtime::LoadedChain ControllerSaver::pushed(int k, const runtime::ParameterBlock& attributes) const {
    runtime::LoadedChain copy = tuned_;
    copy.controllers[static_cast<std::size_t>(k)].attributes = attributes;
    runtime::configureControllers(copy); // as loadChains: every class in order, so later pushes win as there
    return copy;
}

const std::vector<double>& ControllerSaver::tunedValue(const EditKey& e) const {
    return valueOf(tuned_, e)->values;
}

std::string ControllerSaver::describe(const EditKey& e) const {
    return "'" + e.second + "' of pass " + std::to_string(e.first) + " (" +
           tuned_.passes[static_cast<std::size_t>(e.first)].name() + ")";
}

std::string ControllerSaver::copyingAttribute(int k, const EditKey& e) const {
    const runtime::LoadedController& c = tuned_.controllers[static_cast<std::size_t>(k)];
    const std::vector<double>& want = tunedValue(e);
    for (const runtime::AttributeDef& a : c.info->attributes) {
        if (static_cast<std::size_t>(format::componentCount(a.type)) != want.size()) {
            continue;
        }
        runtime::ParameterBlock attrs = c.attributes;
        attrs.setFloats(a.name, want);
        const runtime::LoadedChain after = pushed(k, attrs);
        const runtime::ParamValue* got = valueOf(after, e);
        if (got != nullptr && got->values == want) {
            return a.name;
        }
    }
    return {};
}

std::string ControllerSaver::whyNot(int k, const EditKey& e) const {
    const runtime::LoadedController& c = tuned_.controllers[static_cast<std::size_t>(k)];
    const std::vector<double> now = valueOf(pushed(k, c.attributes), e)->values;
    std::string from;
    for (const runtime::AttributeDef& a : c.info->attributes) {
        runtime::ParameterBlock attrs = c.attributes;
        attrs.setFloats(a.name, perturbed(attrs.find(a.name)->values));
        if (valueOf(pushed(k, attrs), e)->values != now) {
            from += (from.empty() ? "" : ", ") + a.name;
        }
    }
    if (!from.empty()) {
        return c.className + " derives it from its attribute(s) " + from +
               " (it is not a copy of one), so no attribute value gives exactly the tuned value: tune " +
               from + " in the .pp's <Controller Class=\"" + c.className + "\"> instead";
    }
    if (e.second == "EffectWeight") {
        return c.className +
               " gives it the fixed weight 1 at every load (the EffectWeight rule: every pass but the "
               "chain's "
               "last gets 1; only the last pass's weight is the class's EffectWeight attribute)";
    }
    return c.className + " sets it at every load to a value none of its attributes changes";
}

std::string ControllerSaver::sideEffects(int k, const runtime::ParameterBlock& attributes,
                                         const std::vector<EditKey>& edits) const {
    const runtime::LoadedChain after = pushed(k, attributes);
    std::string list;
    for (std::size_t p = 0; p < tuned_.passes.size(); ++p) {
        for (const auto& [name, value] : tuned_.passes[p].params.all()) {
            const EditKey key{static_cast<int>(p), name};
            if (value.pushedBy != k || std::find(edits.begin(), edits.end(), key) != edits.end()) {
                continue;
            }
            if (valueOf(after, key)->values != value.values) {
                list += (list.empty() ? "" : ", ") + describe(key);
            }
        }
    }
    return list;
}

std::vector<EditKey> ControllerSaver::save(int k, const std::vector<EditKey>& edits,
                                           Diagnostics& diags) const {
    const runtime::LoadedController& c = tuned_.controllers[static_cast<std::size_t>(k)];
    auto refuse = [&](const EditKey& e, const std::string& why) {
        diags.error("PPR012", c.location, "cannot save " + describe(e) + ": " + why);
    };
    std::vector<EditKey> held;
    std::vector<EditKey> toSave;
    const runtime::LoadedChain now = pushed(k, c.attributes);
    for (const EditKey& e : edits) {
        if (valueOf(now, e)->values == tunedValue(e)) {
            held.push_back(e); // the class pushes this value already: nothing to write
        } else if (c.pass >= 0) {
            refuse(e, c.className + " sets it at every load, and is named by <Pass Class=\"" + c.className +
                          "\">, which holds no attributes: add a <Controller Class=\"" + c.className +
                          "\"> element to the .pp to tune it");
        } else {
            toSave.push_back(e);
        }
    }
    runtime::ParameterBlock attrs = c.attributes;
    std::vector<Choice> choices;
    for (const EditKey& e : toSave) {
        const std::string a = copyingAttribute(k, e);
        if (a.empty()) {
            refuse(e, whyNot(k, e));
            continue;
        }
        const runtime::ParamValue* given = c.attributes.find(a);
        if (isSetOnCommandLine(*given)) {
            refuse(e, "it is " + c.className + "'s attribute " + a + ", given by " + given->origin.file +
                          ", which wins over the file at every load");
            continue;
        }
        const auto same =
            std::find_if(choices.begin(), choices.end(), [&](const Choice& ch) { return ch.attribute == a; });
        if (same != choices.end() && tunedValue(same->edit) != tunedValue(e)) {
            refuse(e, "it is " + c.className + "'s attribute " + a + ", as is " + describe(same->edit) +
                          ", tuned to another value: give them the same value");
            continue;
        }
        attrs.setFloats(a, tunedValue(e));
        choices.push_back({e, a});
    }
    if (choices.empty()) {
        return held;
    }
    if (const std::string others = sideEffects(k, attrs, toSave); !others.empty()) {
        refuse(choices.front().edit, "it is " + c.className + "'s attribute " + choices.front().attribute +
                                         ", which the class also pushes into " + others +
                                         ": tune those alike to save");
        return held;
    }
    if (write(k, choices, attrs, diags)) {
        for (const Choice& ch : choices) {
            held.push_back(ch.edit);
        }
    }
    return held;
}

bool ControllerSaver::write(int k, const std::vector<Choice>& choices,
                            const runtime::ParameterBlock& attributes, Diagnostics& diags) const {
    const runtime::LoadedController& c = tuned_.controllers[static_cast<std::size_t>(k)];
    std::vector<std::string> written;
    bool ok = true;
    // Elements the .pp has first: their text changes in place. Then the new ones, which add lines after them.
    for (const bool inFile : {true, false}) {
        for (const Choice& ch : choices) {
            const runtime::ParamValue* given = c.attributes.find(ch.attribute);
            if (std::find(written.begin(), written.end(), ch.attribute) != written.end() ||
                (given->origin.line > 0) != inFile) {
                continue;
            }
            runtime::ParamValue v = *given;
            v.values = attributes.find(ch.attribute)->values;
            ok = (inFile ? saveParameter(ch.attribute, v, diags)
                         : addParameterElement(c.location, "Controller", ch.attribute, v, diags)) &&
                 ok;
            written.push_back(ch.attribute);
        }
    }
    return ok;
}

} // namespace ppfx::viewer
