// EndHDR: the HDR image into display values (hdr/EndHdrStage.h). Reads the current image, writes the other
// one and makes it current; the .pp chains and the output file take it from there.
#include "hdr/EndHdrStage.h"
#include "passes/PassRegistry.h"

#include <cstdio>

namespace ppfx::deferred {

namespace {

EndHdrSettings settingsFor(const RendererPassDef& def, const SceneFeatures& features,
                           GBufferPrecision precision) {
    EndHdrSettings s = EndHdrSettings::fromPass(def);
    s.maskBackground = !features.environment;
    s.bloomFormat = precision == GBufferPrecision::Half ? GL_RGBA16F : GL_RGBA32F;
    return s;
}

void plan(const PlanContext& ctx, PassPlan& p) {
    const EndHdrSettings s = settingsFor(ctx.def, ctx.features, ctx.renderer.precision);
    if (s.automaticAverage && s.maskBackground) {
        p.gbufferReads = kReadRT1;
    }
    p.variants.push_back("EndHDR.frag: " + definesText(EndHdrStage::finalDefines(s)));
    if (s.automaticAverage) {
        for (const auto& [w, h] : LuminanceReduction::levelSizes(ctx.width, ctx.height)) {
            p.targets.push_back(targetSpec("EndHDR.luminance", w, h, GL_RGBA32F));
        }
    }
    if (EndHdrStage::bloomRuns(s)) {
        const auto [w, h] = DownscaleBlur::size(ctx.width, ctx.height, s.bloomDownscale);
        p.targets.push_back(targetSpec("EndHDR.bloomA", w, h, s.bloomFormat));
        p.targets.push_back(targetSpec("EndHDR.bloomB", w, h, s.bloomFormat));
    }
}

class EndHdrPass final : public DeferredPass {
public:
    explicit EndHdrPass(EndHdrStage stage) : stage_(std::move(stage)) {}

    void render(FrameState& f) override {
        last_ = stage_.render(f.targets.current().texture.get(), f.targets.other(), f.time.dt, f.emptyVao,
                              f.targets.rt(1));
        f.targets.swap();
    }

    [[nodiscard]] std::string summary() const override {
        char line[256];
        if (!stage_.settings().automaticAverage) {
            std::snprintf(line, sizeof line, "fixed average luminance %.6g", last_.adapted);
        } else {
            std::snprintf(line, sizeof line,
                          "log-average luminance %.6g over %llu pixels (%llu background, %llu non-finite, "
                          "%llu negative "
                          "left out), adapted %.6g",
                          last_.measured.average, static_cast<unsigned long long>(last_.measured.counted),
                          static_cast<unsigned long long>(last_.background),
                          static_cast<unsigned long long>(last_.measured.excludedNonFinite),
                          static_cast<unsigned long long>(last_.measured.excludedNegative), last_.adapted);
        }
        return line;
    }
    [[nodiscard]] const EndHdrFrame& last() const { return last_; }

private:
    EndHdrStage stage_;
    EndHdrFrame last_;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    EndHdrStage stage;
    if (!stage.create(s.plan.width, s.plan.height, settingsFor(s.def, s.plan.features, s.plan.precision),
                      s.shaders, s.diags)) {
        return nullptr;
    }
    return std::make_unique<EndHdrPass>(std::move(stage));
}

} // namespace

void registerEndHdrPass(PassRegistry& r) {
    r.add({"EndHDR", plan, create});
}

} // namespace ppfx::deferred
