#include "plan/ChainPlan.h"

#include "format/BuiltinNames.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfx::plan {

const char* spaceName(Space s) {
    return s == Space::Srgb ? "srgb" : "linear";
}

Space workingSpace(format::TextureFormat f) {
    return format::isFloatFormat(f) ? Space::Linear : Space::Srgb;
}

const char* stepKindName(StepKind k) {
    switch (k) {
    case StepKind::Ingest:
        return "ingest";
    case StepKind::Convert:
        return "convert";
    case StepKind::Pass:
        return "pass";
    case StepKind::Egress:
        return "egress";
    }
    return "pass";
}

double passScale(const runtime::ParameterBlock& params, bool y) {
    const std::string a(y ? builtin::ScaleY : builtin::ScaleX);
    const std::string b(y ? builtin::fScaleY : builtin::fScaleX);
    if (params.has(a)) {
        return params.scalar(a, 1.0);
    }
    return params.scalar(b, 1.0);
}

int scaledSize(int base, double cumulativeScale) {
    const double exact = static_cast<double>(base) * cumulativeScale;
    const double nearest = std::round(exact);
    const double v = std::fabs(exact - nearest) <= 1e-6 ? nearest : std::ceil(exact);
    if (!(v >= 1.0)) {
        return 1;
    }
    return v > 2147483647.0 ? 2147483647 : static_cast<int>(v);
}

double targetFiniteLimit(const Step& st) {
    switch (st.targetType) {
    case TargetType::F16:
        return 65504.0;
    case TargetType::F32:
        return static_cast<double>(std::numeric_limits<float>::max());
    case TargetType::U8:
    case TargetType::U16:
        return 0.0;
    case TargetType::Chain:
        break;
    }
    switch (st.format) {
    case format::TextureFormat::R16G16B16A16F:
        return 65504.0;
    case format::TextureFormat::R32G32B32A32F:
        return static_cast<double>(std::numeric_limits<float>::max());
    case format::TextureFormat::R8G8B8:
    case format::TextureFormat::R8G8B8A8:
        break;
    }
    return 0.0;
}

bool targetIsEightBit(const Step& st) {
    if (st.targetType != TargetType::Chain) {
        return st.targetType == TargetType::U8;
    }
    return st.format == format::TextureFormat::R8G8B8 || st.format == format::TextureFormat::R8G8B8A8;
}

std::size_t slotBytes(const Slot& s) {
    std::size_t bpp = 4;
    switch (s.targetType) {
    case TargetType::Chain:
        bpp = static_cast<std::size_t>(format::targetBytesPerPixel(s.format));
        break;
    case TargetType::U8:
        bpp = 4;
        break;
    case TargetType::U16:
    case TargetType::F16:
        bpp = 8;
        break;
    case TargetType::F32:
        bpp = 16;
        break;
    }
    return static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height) * bpp;
}

std::size_t ChainPlan::targetBytes() const {
    std::size_t total = 0;
    for (const Slot& s : slots) {
        total += slotBytes(s);
    }
    return total;
}

namespace {

const PassSampling& samplingOf(const PlanOptions& options, int pass) {
    static const PassSampling unknown;
    return pass >= 0 && static_cast<std::size_t>(pass) < options.sampling.size()
               ? options.sampling[static_cast<std::size_t>(pass)]
               : unknown;
}

// Keeps the steps for which keep is true, renumbering the references between them (a reference to a removed
// step becomes `merged[old]`, the step that took its place, or -1).
void compactSteps(ChainPlan& plan, const std::vector<bool>& keep, const std::vector<int>& mergedInto) {
    std::vector<int> index(plan.steps.size(), -1);
    std::vector<Step> out;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        if (keep[i]) {
            index[i] = static_cast<int>(out.size());
            out.push_back(plan.steps[i]);
        }
    }
    auto map = [&](int r) {
        if (r < 0) {
            return r;
        }
        const int target = keep[static_cast<std::size_t>(r)] ? r : mergedInto[static_cast<std::size_t>(r)];
        return target < 0 ? -1 : index[static_cast<std::size_t>(target)];
    };
    for (Step& st : out) {
        st.source = map(st.source);
        st.scene = map(st.scene);
    }
    plan.outputStep = map(plan.outputStep);
    plan.steps = std::move(out);
}

// Leaves out every step whose output nothing reads: the passes before one that does not sample SourceColor
// (a pass reading only SceneColor starts the chain afresh), and an Ingest step no pass needs.
void removeUnreadSteps(ChainPlan& plan, const runtime::LoadedChain& chain, const PlanOptions& options) {
    std::vector<Step>& steps = plan.steps;
    std::vector<bool> needed(steps.size(), false);
    if (plan.outputStep >= 0) {
        needed[static_cast<std::size_t>(plan.outputStep)] = true;
    }
    for (std::size_t i = steps.size(); i-- > 0;) {
        if (!needed[i]) {
            continue;
        }
        const Step& st = steps[i];
        const PassSampling& sm = samplingOf(options, st.pass);
        const bool readsSource = st.kind != StepKind::Pass || sm.usesSource;
        const bool readsScene = st.kind == StepKind::Pass && sm.usesScene;
        if (readsSource && st.source >= 0) {
            needed[static_cast<std::size_t>(st.source)] = true;
        }
        if (readsScene && st.scene >= 0) {
            needed[static_cast<std::size_t>(st.scene)] = true;
        }
    }
    if (std::all_of(needed.begin(), needed.end(), [](bool b) { return b; })) {
        return;
    }
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (!needed[i] && steps[i].kind == StepKind::Pass) {
            int reader = -1; // the first needed pass after it, which does not read what came before
            for (std::size_t j = i + 1; j < steps.size() && reader < 0; ++j) {
                if (needed[j] && steps[j].kind == StepKind::Pass) {
                    reader = steps[j].pass;
                }
            }
            const std::string by = reader >= 0 ? "pass " + std::to_string(reader) + " (" +
                                                     chain.passes[static_cast<std::size_t>(reader)].name() +
                                                     ") does not sample SourceColor"
                                               : "nothing reads it";
            plan.skipped.push_back({steps[i].pass, "its output is not read: " + by});
        }
    }
    compactSteps(plan, needed, std::vector<int>(steps.size(), -1));
}

// Merges each per-pixel pass into the step before it where that step is the pass it reads, with the same
// size and format: one program then runs both (shader/PassFusion.h).
void fuseSteps(ChainPlan& plan, const PlanOptions& options) {
    std::vector<Step>& steps = plan.steps;
    std::vector<bool> keep(steps.size(), true);
    std::vector<int> mergedInto(steps.size(), -1);
    int head = -1; // the step the current group merges into
    int units = 0;
    for (std::size_t j = 0; j < steps.size(); ++j) {
        Step& st = steps[j];
        if (st.kind != StepKind::Pass) {
            head = -1;
            continue;
        }
        const PassSampling& sm = samplingOf(options, st.pass);
        bool joins = false;
        if (head >= 0) {
            const Step& h = steps[static_cast<std::size_t>(head)];
            const int prev = static_cast<int>(j) - 1;
            const bool readsHead =
                st.source == prev && (prev == head || mergedInto[static_cast<std::size_t>(prev)] == head);
            joins = readsHead && sm.fusable && sm.perPixelSource && !sm.sourceRect && st.scaleX == 1.0 &&
                    st.scaleY == 1.0 && st.width == h.width && st.height == h.height &&
                    st.format == h.format && st.targetType == h.targetType &&
                    units + sm.textureUnits <= options.maxFusedTextureUnits &&
                    static_cast<int>(h.fused.size()) + 2 <= options.maxFusedPasses;
        }
        if (joins) {
            Step& h = steps[static_cast<std::size_t>(head)];
            h.fused.push_back(FusedStage{st.pass, h.format, h.outputLimit, h.ditherAmplitude, h.ditherSalt});
            h.format = st.format;
            h.space = st.space;
            h.outputLimit = st.outputLimit;
            h.ditherAmplitude = st.ditherAmplitude;
            h.ditherSalt = st.ditherSalt;
            units += sm.textureUnits;
            keep[j] = false;
            mergedInto[j] = head;
            continue;
        }
        head = sm.fusable ? static_cast<int>(j) : -1;
        units = 1 + sm.textureUnits; // the first pass's SourceColor, and its own textures
    }
    compactSteps(plan, keep, mergedInto);
}

} // namespace

std::optional<ChainPlan> planChain(const runtime::LoadedChain& chain, int width, int height,
                                   image::Encoding inputEncoding, const PlanOptions& options,
                                   Diagnostics& diags) {
    ChainPlan plan;
    plan.inputWidth = width;
    plan.inputHeight = height;
    plan.inputSpace =
        options.inputSpace.value_or(inputEncoding == image::Encoding::Srgb ? Space::Srgb : Space::Linear);

    std::vector<Step>& steps = plan.steps;
    // SceneColor per working space: the raw input where the spaces agree, else one Ingest step.
    int sceneSrgb = plan.inputSpace == Space::Srgb ? -1 : -2;
    int sceneLinear = plan.inputSpace == Space::Linear ? -1 : -2;
    for (const runtime::LoadedPass& p : chain.passes) {
        const Space s = workingSpace(p.format);
        int& scene = s == Space::Srgb ? sceneSrgb : sceneLinear;
        if (scene == -2) {
            Step in;
            in.kind = StepKind::Ingest;
            in.width = width;
            in.height = height;
            in.format = p.format;
            in.space = s;
            in.fromSpace = plan.inputSpace;
            scene = static_cast<int>(steps.size());
            steps.push_back(in);
        }
    }

    int current = -1; // step holding the image so far (-1: the input)
    Space currentSpace = plan.inputSpace;
    int curW = width;
    int curH = height;
    double cumX = 1.0;
    double cumY = 1.0;
    bool ok = true;
    for (std::size_t i = 0; i < chain.passes.size(); ++i) {
        const runtime::LoadedPass& p = chain.passes[i];
        const Space s = workingSpace(p.format);
        const int scene = s == Space::Srgb ? sceneSrgb : sceneLinear;
        int source = current;
        if (currentSpace != s) {
            if (current == -1) {
                source = scene; // the input already converted for SceneColor serves as the first source too
            } else {
                Step cv;
                cv.kind = StepKind::Convert;
                cv.width = curW;
                cv.height = curH;
                cv.format = p.format;
                cv.space = s;
                cv.fromSpace = currentSpace;
                cv.source = current;
                cv.scene = scene;
                source = static_cast<int>(steps.size());
                steps.push_back(cv);
            }
        }
        Step st;
        st.kind = StepKind::Pass;
        st.pass = static_cast<int>(i);
        st.scaleX = passScale(p.params, false);
        st.scaleY = passScale(p.params, true);
        cumX *= st.scaleX;
        cumY *= st.scaleY;
        st.width = scaledSize(width, cumX);
        st.height = scaledSize(height, cumY);
        st.format = p.format;
        st.space = s;
        st.fromSpace = s;
        st.source = source;
        st.scene = scene;
        if (st.width > options.maxTargetSize || st.height > options.maxTargetSize) {
            diags.error("PPR006", p.def.location,
                        "pass " + std::to_string(i) + " (" + p.name() + ") needs a " +
                            std::to_string(st.width) + "x" + std::to_string(st.height) +
                            " target, above the GPU limit of " + std::to_string(options.maxTargetSize));
            ok = false;
        }
        current = static_cast<int>(steps.size());
        currentSpace = s;
        curW = st.width;
        curH = st.height;
        steps.push_back(st);
    }
    if (!ok) {
        return std::nullopt;
    }
    // The readback reads the output type; a step is needed where the space differs, or where the final image
    // is still the raw input of another type (no passes at all).
    const bool needEgress = currentSpace != options.outputSpace;
    if (needEgress) {
        Step eg;
        eg.kind = StepKind::Egress;
        eg.width = curW;
        eg.height = curH;
        eg.format = current >= 0 ? steps[static_cast<std::size_t>(current)].format
                                 : format::TextureFormat::R32G32B32A32F;
        switch (options.outputType) {
        case image::PixelType::U8:
            eg.targetType = TargetType::U8;
            break;
        case image::PixelType::U16:
            eg.targetType = TargetType::U16;
            break;
        case image::PixelType::F16:
            eg.targetType = TargetType::F16;
            break;
        case image::PixelType::F32:
            eg.targetType = TargetType::F32;
            break;
        }
        eg.space = options.outputSpace;
        eg.fromSpace = currentSpace;
        eg.source = current;
        eg.scene = current;
        current = static_cast<int>(steps.size());
        steps.push_back(eg);
    }
    plan.outputStep = current;
    plan.outputWidth = curW;
    plan.outputHeight = curH;
    removeUnreadSteps(plan, chain, options);
    plan.unfusedSteps = static_cast<int>(steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
        Step& st = steps[i];
        st.outputLimit = targetFiniteLimit(st);
        st.ditherAmplitude = options.dither && targetIsEightBit(st) ? kDitherAmplitude : 0.0;
        st.ditherSalt = static_cast<unsigned>(i);
    }
    if (options.fuse) {
        fuseSteps(plan, options);
    }

    // Liveness: an output lives until the last step that reads it; the final output until the readback.
    for (std::size_t i = 0; i < steps.size(); ++i) {
        for (int r : {steps[i].source, steps[i].scene}) {
            if (r >= 0) {
                steps[static_cast<std::size_t>(r)].lastUse =
                    std::max(steps[static_cast<std::size_t>(r)].lastUse, static_cast<int>(i));
            }
        }
    }
    if (plan.outputStep >= 0) {
        steps[static_cast<std::size_t>(plan.outputStep)].lastUse = static_cast<int>(steps.size());
    }
    // A pass output is sampled by exactly one step, the next one; its texture target follows that reader.
    for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
        const Step& next = steps[i + 1];
        if (next.source == static_cast<int>(i) && next.kind == StepKind::Pass &&
            static_cast<std::size_t>(next.pass) < options.sampling.size()) {
            steps[i].rectOutput = options.sampling[static_cast<std::size_t>(next.pass)].sourceRect;
        }
    }
    plan.slotsWithoutReuse = static_cast<int>(steps.size());
    // Slots: reuse a free target of the same size and format; a target is free once its owner's last reader
    // ran.
    std::vector<int> owner; // slot -> step whose output it holds
    for (std::size_t i = 0; i < steps.size(); ++i) {
        Step& st = steps[i];
        int chosen = -1;
        for (std::size_t s = 0; s < plan.slots.size(); ++s) {
            const Slot& sl = plan.slots[s];
            const Step& holder = steps[static_cast<std::size_t>(owner[s])];
            const bool free = holder.lastUse < static_cast<int>(i);
            if (free && sl.width == st.width && sl.height == st.height && sl.format == st.format &&
                sl.targetType == st.targetType && sl.rect == st.rectOutput) {
                chosen = static_cast<int>(s);
                break;
            }
        }
        if (chosen < 0) {
            chosen = static_cast<int>(plan.slots.size());
            plan.slots.push_back(Slot{st.width, st.height, st.format, st.targetType, st.rectOutput});
            owner.push_back(static_cast<int>(i));
        }
        owner[static_cast<std::size_t>(chosen)] = static_cast<int>(i);
        st.slot = chosen;
    }
    if (options.maxTargetBytes > 0 && plan.targetBytes() > options.maxTargetBytes) {
        const auto mib = [](std::size_t b) { return std::to_string((b + (1u << 20) - 1) >> 20) + " MiB"; };
        diags.error("PPR014", chain.location(),
                    "the chain's render targets need " + mib(plan.targetBytes()) + " for a " +
                        std::to_string(width) + "x" + std::to_string(height) + " input, above the limit of " +
                        mib(options.maxTargetBytes) + " (--max-gpu-memory)");
        return std::nullopt;
    }
    return plan;
}

} // namespace ppfx::plan
