#include "accuracy/ChainReference.h"

#include "image/Colour.h"
#include "image/ImageFile.h"

#include <algorithm>
#include <cmath>

namespace ppfx::accuracy {

namespace {

constexpr double kHalfMax = 65504.0;

void convertSpace(reference::RefImage& img, plan::Space from, plan::Space to) {
    if (from == to) {
        return;
    }
    for (reference::Rgba& p : img.pixels) {
        for (int k = 0; k < 3; ++k) {
            p[k] = to == plan::Space::Linear ? image::srgbToLinear(p[k]) : image::linearToSrgb(p[k]);
        }
    }
}

double clamp01(double v) {
    return std::isnan(v) ? v : std::clamp(v, 0.0, 1.0);
}

} // namespace

ChainReference::ChainReference(const reference::ReferenceRegistry& references,
                               const runtime::Registries& registries, std::uint64_t seed)
    : references_(references), registries_(registries), seed_(seed) {}

std::vector<std::string> ChainReference::missingReferences(const runtime::LoadedChain& chain) const {
    std::vector<std::string> out;
    for (const runtime::LoadedPass& p : chain.passes) {
        const std::string name = p.name();
        if (references_.find(name) == nullptr && std::find(out.begin(), out.end(), name) == out.end()) {
            out.push_back(name);
        }
    }
    return out;
}

void ChainReference::applyTargetRange(reference::RefImage& img, const plan::Step& step) {
    enum class Range { Unorm, Half, Float } range = Range::Float;
    bool opaque = false;
    switch (step.targetType) {
    case plan::TargetType::U8:
    case plan::TargetType::U16:
        range = Range::Unorm;
        break;
    case plan::TargetType::F16:
        range = Range::Half;
        break;
    case plan::TargetType::F32:
        range = Range::Float;
        break;
    case plan::TargetType::Chain:
        switch (step.format) {
        case format::TextureFormat::R8G8B8:
            opaque = true; // the target's alpha stays 1 whatever is drawn
            range = Range::Unorm;
            break;
        case format::TextureFormat::R8G8B8A8:
            range = Range::Unorm;
            break;
        case format::TextureFormat::R16G16B16A16F:
            range = Range::Half;
            break;
        case format::TextureFormat::R32G32B32A32F:
            range = Range::Float;
            break;
        }
        break;
    }
    for (reference::Rgba& p : img.pixels) {
        for (int k = 0; k < 4; ++k) {
            if (range == Range::Unorm) {
                p[k] = clamp01(p[k]);
            } else if (range == Range::Half && std::isfinite(p[k])) {
                p[k] = std::clamp(p[k], -kHalfMax, kHalfMax);
            }
        }
        if (opaque) {
            p[3] = 1.0;
        }
    }
}

const reference::RefImage* ChainReference::texture(const format::TextureSource& source,
                                                   const SourceLocation& where, Diagnostics& diags) {
    std::string key = source.generator.empty() ? "file:" + source.file : "gen:" + source.generator;
    if (!source.generator.empty()) {
        for (const auto& [k, v] : source.args) {
            key += ";" + k + "=" + v;
        }
    }
    if (auto it = textures_.find(key); it != textures_.end()) {
        return &it->second;
    }
    std::optional<image::Image> img;
    if (!source.generator.empty()) {
        const runtime::TextureGeneratorInfo* g = registries_.textures.find(source.generator);
        if (g == nullptr) {
            diags.error("PPM013", where, "unknown texture generator '" + source.generator + "'");
            return nullptr;
        }
        img = g->generate(source.args, seed_, where, diags);
    } else {
        img = image::readImage(source.file, diags);
    }
    if (!img) {
        return nullptr;
    }
    return &textures_.emplace(key, reference::fromImage(*img)).first->second;
}

std::optional<ChainReferenceResult> ChainReference::run(const runtime::LoadedChain& chain,
                                                        const plan::ChainPlan& plan,
                                                        const reference::RefImage& input, Diagnostics& diags,
                                                        const std::map<int, reference::RefImage>& ingested) {
    if (input.width != plan.inputWidth || input.height != plan.inputHeight) {
        diags.error("PPR020", {},
                    "internal: the reference's input is " + std::to_string(input.width) + "x" +
                        std::to_string(input.height) + ", the plan's " + std::to_string(plan.inputWidth) +
                        "x" + std::to_string(plan.inputHeight));
        return std::nullopt;
    }
    std::vector<reference::RefImage> results(plan.steps.size());
    auto imageOf = [&](int step) -> const reference::RefImage& {
        return step < 0 ? input : results[static_cast<std::size_t>(step)];
    };
    for (std::size_t si = 0; si < plan.steps.size(); ++si) {
        const plan::Step& st = plan.steps[si];
        reference::RefImage out;
        if (auto given = ingested.find(static_cast<int>(si));
            st.kind == plan::StepKind::Ingest && given != ingested.end()) {
            out = given->second;
            if (out.width != st.width || out.height != st.height) {
                diags.error("PPR020", {}, "internal: an ingested input of the wrong size");
                return std::nullopt;
            }
        } else if (st.kind != plan::StepKind::Pass) {
            out = imageOf(st.source);
            convertSpace(out, st.fromSpace, st.space);
        } else {
            // Every pass the step runs, a fused step's in order: each later one reads the value before it as
            // the target it would have had stores it (its range; the float64 reference does not round).
            reference::RefImage stageInput;
            for (std::size_t k = 0; k <= st.fused.size(); ++k) {
                const int passIndex = k == 0 ? st.pass : st.fused[k - 1].pass;
                if (k > 0) {
                    plan::Step stored;
                    stored.format = st.fused[k - 1].format;
                    applyTargetRange(out, stored);
                    stageInput = std::move(out);
                }
                const runtime::LoadedPass& pass = chain.passes[static_cast<std::size_t>(passIndex)];
                const reference::ReferenceFunction* fn = references_.find(pass.name());
                if (fn == nullptr) {
                    diags.error("PPR020", pass.def.location,
                                "pass " + std::to_string(passIndex) + " (" + pass.name() +
                                    ") has no float64 reference: the accuracy report cannot measure it");
                    return std::nullopt;
                }
                reference::ReferenceInputs in;
                in.source = k == 0 ? &imageOf(st.source) : &stageInput;
                in.scene = &imageOf(st.scene);
                in.params = &pass.params;
                in.width = st.width;
                in.height = st.height;
                for (const auto& [name, value] : pass.params.all()) {
                    if (value.type != format::ParamType::Texture || name == "SourceColor" ||
                        name == "SceneColor") {
                        continue;
                    }
                    const reference::RefImage* t = texture(value.texture, value.origin, diags);
                    if (t == nullptr) {
                        return std::nullopt;
                    }
                    in.textures[name] = *t;
                }
                out = (*fn)(in);
                if (out.width != st.width || out.height != st.height) {
                    diags.error("PPR020", pass.def.location,
                                "internal: the reference of " + pass.name() + " returned " +
                                    std::to_string(out.width) + "x" + std::to_string(out.height) + " for a " +
                                    std::to_string(st.width) + "x" + std::to_string(st.height) + " target");
                    return std::nullopt;
                }
            }
        }
        applyTargetRange(out, st);
        results[si] = std::move(out);
    }
    ChainReferenceResult r;
    if (plan.outputStep < 0) {
        r.working = input;
        r.output = input;
        return r;
    }
    const plan::Step& last = plan.steps[static_cast<std::size_t>(plan.outputStep)];
    r.workingStep = last.kind == plan::StepKind::Egress ? last.source : plan.outputStep;
    r.working = imageOf(r.workingStep);
    r.output = std::move(results[static_cast<std::size_t>(plan.outputStep)]);
    return r;
}

} // namespace ppfx::accuracy
