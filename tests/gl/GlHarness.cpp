#include "GlHarness.h"

#include "TestSupport.h"
#include "classes/Builtins.h"
#include "effects/DeferredClasses.h"
#include "gpu/ImageTransfer.h"
#include "runtime/ChainLoader.h"

#include <cmath>

namespace ppfx::test {

gpu::EglContext& glContext() {
    static std::unique_ptr<gpu::EglContext> ctx = [] {
        Diagnostics d;
        auto c = gpu::EglContext::create({}, d);
        if (!c) {
            ADD_FAILURE() << "no EGL context: " << formatDiagnostics(d);
            std::abort();
        }
        return c;
    }();
    ctx->makeCurrent();
    return *ctx;
}

const runtime::Registries& registries() {
    static const runtime::Registries r = [] {
        runtime::Registries x;
        effects::registerBuiltins(x);
        deferred::registerDeferredClasses(x);
        return x;
    }();
    return r;
}

format::SearchPaths searchPaths() {
    return format::SearchPaths::forDataDir(sourceDir().string());
}

std::optional<ChainRun> runChain(const std::vector<std::string>& chainFiles, const image::Image& input,
                                 const runtime::FrameTime& time, int channels, bool dither, bool fuse) {
    glContext();
    Diagnostics diags;
    auto chain = runtime::loadChains(chainFiles, searchPaths(), registries(), {}, diags);
    if (!chain) {
        ADD_FAILURE() << formatDiagnostics(diags);
        return std::nullopt;
    }
    return runLoadedChain(std::move(*chain), input, time, channels, dither, fuse);
}

std::optional<ChainRun> runLoadedChain(runtime::LoadedChain loaded, const image::Image& input,
                                       const runtime::FrameTime& time, int channels, bool dither, bool fuse) {
    glContext();
    Diagnostics diags;
    ChainRun run;
    std::optional<runtime::LoadedChain> chain(std::move(loaded));
    const bool floatOut = !chain->passes.empty() && format::isFloatFormat(chain->passes.back().format);
    const bool floatIn = image::isFloat(input.type);
    plan::PlanOptions po;
    po.dither = dither;
    po.fuse = fuse;
    po.outputType = floatOut ? image::PixelType::F32 : image::PixelType::U8;
    po.outputSpace = chain->passes.empty() ? (floatIn ? plan::Space::Linear : plan::Space::Srgb)
                                           : plan::workingSpace(chain->passes.back().format);
    run.instance =
        runtime::ChainInstance::create(std::move(*chain), registries(), searchPaths(), time.seed, diags);
    if (!run.instance || !run.instance->prepare(input.width, input.height, input.encoding, po, diags)) {
        ADD_FAILURE() << formatDiagnostics(diags);
        return std::nullopt;
    }
    gpu::TextureHandle tex = gpu::uploadImage(input);
    auto out = run.instance->run(tex.get(), time, channels, po.outputType,
                                 floatOut ? image::Encoding::Linear : image::Encoding::Srgb, diags);
    if (!out) {
        ADD_FAILURE() << formatDiagnostics(diags);
        return std::nullopt;
    }
    run.output = std::move(*out);
    run.ref = reference::fromImage(run.output);
    run.plan = run.instance->plan();
    run.reports = run.instance->reports();
    run.diagnostics = formatDiagnostics(diags);
    return run;
}

bool allFinite(const reference::RefImage& img) {
    for (const reference::Rgba& p : img.pixels) {
        for (double v : p) {
            if (!std::isfinite(v)) {
                return false;
            }
        }
    }
    return true;
}

image::Image makePattern(int w, int h, int channels, image::PixelType type, double lo, double hi,
                         unsigned seed) {
    image::Image img = image::Image::allocate(
        w, h, channels, type, image::isFloat(type) ? image::Encoding::Linear : image::Encoding::Srgb);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                unsigned s = seed * 2654435761u ^ (static_cast<unsigned>(x) * 73856093u) ^
                             (static_cast<unsigned>(y) * 19349663u) ^ (static_cast<unsigned>(c) * 83492791u);
                s ^= s >> 13;
                s *= 0x5bd1e995u;
                s ^= s >> 15;
                const double noise = (s & 0xFFFF) / 65535.0;
                const double ramp = (x + 0.5) / w * 0.5 + (y + 0.5) / h * 0.25;
                const bool edge = ((x / 3) + (y / 2) + c) % 4 == 0;
                double v = (x + y + c) % 3 == 0 ? noise : (edge ? 1.0 - ramp : ramp);
                if (c == 3) {
                    v = 0.25 + 0.75 * noise; // alpha: varied but never 0
                }
                img.store(x, y, c, static_cast<float>(lo + (hi - lo) * v));
            }
        }
    }
    return img;
}

std::string writeChain(const std::string& dir, const std::string& name, const std::string& format,
                       const std::vector<std::string>& materials) {
    std::string text = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" +
                       format + "\"/>\n";
    for (const std::string& m : materials) {
        text += "  <Pass Material=\"" + m + "\"/>\n";
    }
    text += "</PostProcess>\n";
    return writeFile(std::filesystem::path(dir) / name, text).string();
}

} // namespace ppfx::test
