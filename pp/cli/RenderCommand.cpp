// ppfx render SCENE.gltf -o OUT: a glTF scene through the deferred passes of a scene-renderer file, then
// optionally through .pp chains, into an image file; optionally the HDR image and GBuffer views too.
#include "cli/FramePattern.h"
#include "cli/SizeOption.h"
#include "cli/StopSignals.h"
#include "cli/Support.h"
#include "gpu/TextureReadback.h"
#include "image/ImageFile.h"
#include "math/NormalEncoding.h"
#include "renderer/PlanReport.h"
#include "renderer/SceneRenderer.h"
#include "runtime/ChainInstance.h"
#include "scene/SceneLoader.h"

#include <cmath>
#include <iostream>

namespace ppfx::cli {

namespace {

struct RenderOptions {
    std::string scene;
    std::string sr;
    std::vector<std::string> chains;
    std::string output;
    std::string hdr;
    std::vector<std::string> aovs;
    std::string size = "1280x720";
    int camera = -1;
    int frames = 1;
    double fps = 25.0;
    std::vector<std::string> sets;
    std::uint64_t seed = 0;
    bool explain = false;
    bool planOnly = false;
    bool json = false;
    bool quiet = false;
    std::string dither = "on"; // on, off
    bool noFuse = false;       // every pass in its own program
};

struct Aov {
    const deferred::GBufferView* view;
    std::string path;
};

bool checkOutput(const std::string& path, const std::string& scene, const char* what, Diagnostics& diags) {
    const SourceLocation loc{path, 0, 0};
    // The scene first: overwriting it would lose the user's data, whatever the extension says.
    if (image::sameFile(scene, path)) {
        diags.error("PPR003", loc,
                    std::string("the ") + what + " would overwrite the scene file '" + scene + "'");
        return false;
    }
    if (!image::isSupportedExtension(path)) {
        diags.error("PPI005", loc,
                    std::string("unsupported ") + what + " file type (use .png, .jpg, .exr, .hdr, .tif)");
        return false;
    }
    return true;
}

// Reads a GBuffer view as the user sees it: raw values for float files, the GBufferDebug mapping for 8/16-bit
// ones (normals n * 0.5 + 0.5, depth / far, exponent / 2048).
image::Image aovImage(const deferred::SceneRenderer& r, const deferred::GBufferView& v, float zFar,
                      image::PixelType type) {
    const deferred::FrameTargets& t = r.targets();
    image::Image rgba = deferred::readTextureRgba(t.rt(v.target), t.width(), t.height());
    const bool display = type == image::PixelType::U8 || type == image::PixelType::U16;
    if (v.name == "Normals") {
        for (int y = 0; y < rgba.height; ++y) {
            for (int x = 0; x < rgba.width; ++x) {
                const bool background = !(rgba.sample(x, y, 2) > 0.0f);
                const glm::vec3 n =
                    background
                        ? glm::vec3(0.0f)
                        : deferred::decodeNormalF(glm::vec2(rgba.sample(x, y, 0), rgba.sample(x, y, 1)));
                for (int c = 0; c < 3; ++c) {
                    rgba.store(x, y, c, display && !background ? n[c] * 0.5f + 0.5f : n[c]);
                }
            }
        }
        return deferred::selectChannels(rgba, 0, 3);
    }
    image::Image sel = deferred::selectChannels(rgba, v.firstComponent, v.componentCount);
    if (display && (v.name == "Depth" || v.name == "SpecularExponent")) {
        const float scale = v.name == "Depth" ? 1.0f / std::max(zFar, 1e-30f) : 1.0f / 2048.0f;
        for (int y = 0; y < sel.height; ++y) {
            for (int x = 0; x < sel.width; ++x) {
                sel.store(x, y, 0, sel.sample(x, y, 0) * scale);
            }
        }
    }
    return sel;
}

int runRender(const RenderOptions& o, const CommonOptions& common) {
    // Ctrl-C and SIGTERM stop between frames and files (cli/StopSignals.h): what is written is complete.
    const StopSignals stop;
    Diagnostics diags;
    auto fail = [&](int code) {
        printDiagnostics(diags);
        return code;
    };
    const std::optional<ImageSize> size = readSizeOption(o.size, diags);
    if (!size) {
        return fail(kExitErrors);
    }
    const int width = size->width;
    const int height = size->height;
    FramePattern outputFiles; // -o: one file, or a file per frame
    if (!o.planOnly) {
        if (o.output.empty()) {
            diags.error("PPR008", SourceLocation{"-o", 0, 0},
                        "an output file is required (-o OUT), unless --plan-only");
            return fail(kExitErrors); // a diagnostic, so exit 1 as every one (docs/cli.md)
        }
        checkOutput(o.output, o.scene, "output", diags);
        std::string why;
        if (std::optional<FramePattern> p = FramePattern::parse(o.output, why)) {
            outputFiles = *p;
        } else {
            diags.error("PPR008", SourceLocation{o.output, 0, 0},
                        "bad output name '" + o.output + "': " + why);
        }
        if (!o.hdr.empty()) {
            checkOutput(o.hdr, o.scene, "--hdr", diags);
            if (!image::fileSupportsType(o.hdr, image::PixelType::F32)) {
                diags.error("PPI005", SourceLocation{o.hdr, 0, 0},
                            "--hdr needs a float file type (.exr, .hdr or .tif)");
            }
        }
    }
    std::vector<Aov> aovs;
    deferred::RenderRequest request;
    for (const std::string& a : o.aovs) {
        const auto eq = a.find('=');
        const deferred::GBufferView* v =
            eq == std::string::npos ? nullptr : deferred::findGBufferView(a.substr(0, eq));
        if (v == nullptr) {
            std::string names;
            for (const deferred::GBufferView& gv : deferred::gbufferViews()) {
                names += (names.empty() ? "" : ", ") + gv.name;
            }
            diags.error("PPD031", SourceLocation{"--aov", 0, 0},
                        "'" + a + "' is not NAME=FILE with NAME one of " + names);
            continue;
        }
        aovs.push_back({v, a.substr(eq + 1)});
        if (!o.planOnly) {
            checkOutput(aovs.back().path, o.scene, "--aov", diags);
        }
        request.aovs.push_back(v->name);
    }
    std::vector<runtime::ParamOverride> overrides = parseOverrides(o.sets, diags);
    if (diags.hasErrors()) {
        return fail(kExitErrors);
    }
    const format::SearchPaths paths = searchPaths(common, diags);
    std::optional<deferred::RendererDef> renderer =
        o.sr.empty() ? std::optional<deferred::RendererDef>(deferred::defaultRenderer())
                     : deferred::parseRendererFile(o.sr, paths, diags);
    if (!renderer) {
        return fail(kExitErrors);
    }
    deferred::SceneLoadOptions lo;
    lo.environmentPath = renderer->environmentMap;
    std::optional<deferred::Scene> scene = deferred::loadScene(o.scene, diags, lo);
    if (!scene) {
        return fail(kExitErrors);
    }
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    std::optional<deferred::SceneCamera> camera = deferred::chooseCamera(*scene, o.camera, aspect, diags);
    if (!camera) {
        return fail(kExitErrors);
    }
    request.width = width;
    request.height = height;
    const deferred::PassRegistry passes = deferred::builtinPasses();
    if (o.planOnly) {
        const deferred::RenderPlan plan = deferred::planRender(*scene, *renderer, request, passes);
        std::cout << (o.json ? deferred::planReportJson(plan, nullptr)
                             : deferred::planReportText(plan, nullptr));
        printDiagnostics(diags);
        return kExitOk;
    }
    const runtime::Registries registries = builtinRegistries();
    std::optional<runtime::LoadedChain> chain;
    if (!o.chains.empty()) {
        chain = runtime::loadChains(o.chains, paths, registries, overrides, diags);
        if (!chain) {
            return fail(kExitErrors);
        }
    } else if (!overrides.empty()) {
        diags.error("PPR007", SourceLocation{"--set", 0, 0}, "--set needs a chain (--pp) to act on");
        return fail(kExitErrors);
    }
    std::unique_ptr<gpu::EglContext> context = makeContext(common, diags);
    if (!context) {
        return fail(kExitNoGpu);
    }
    if (width > context->maxTextureSize() || height > context->maxTextureSize()) {
        diags.error("PPR006", SourceLocation{"--size", 0, 0},
                    "the image would be " + std::to_string(width) + "x" + std::to_string(height) +
                        ", larger than the GPU's maximum texture size " +
                        std::to_string(context->maxTextureSize()));
        return fail(kExitErrors);
    }
    std::unique_ptr<deferred::SceneRenderer> sr =
        deferred::SceneRenderer::create(*scene, *renderer, request, paths, passes, !o.hdr.empty(), diags);
    if (!sr) {
        return fail(kExitErrors);
    }
    sr->setProfiling(o.explain); // per-pass times that belong to their pass
    const image::Encoding imageEncoding =
        sr->displayEncoded() ? image::Encoding::Srgb : image::Encoding::Linear;
    std::unique_ptr<runtime::ChainInstance> inst;
    const image::PixelType outType = image::defaultOutputType(o.output, image::PixelType::F16);
    const image::Encoding fileEnc = image::fileEncoding(outType);
    if (chain) {
        inst = runtime::ChainInstance::create(std::move(*chain), registries, paths, o.seed, diags);
        plan::PlanOptions po;
        po.outputType = outType;
        po.dither = o.dither == "on";
        po.fuse = !o.noFuse;
        po.maxTargetBytes = common.maxGpuMemory;
        po.outputSpace = fileEnc == image::Encoding::Srgb ? plan::Space::Srgb : plan::Space::Linear;
        if (!inst || !inst->prepare(width, height, imageEncoding, po, diags)) {
            return fail(kExitErrors);
        }
    }
    const deferred::CameraState cam = deferred::CameraState::from(*camera, *scene, aspect);
    // A lost context reads back anything: nothing read after the loss is written.
    const auto contextLost = [&] {
        const std::string lost = context->lossReason();
        if (!lost.empty()) {
            diags.error("PPG005", SourceLocation{o.scene, 0, 0}, lost + "; nothing more is written");
        }
        return !lost.empty();
    };
    int written = 0;
    const auto stopped = [&] {
        if (stop.received() == 0) {
            return false;
        }
        printDiagnostics(diags);
        std::cerr << "ppfx: stopped by " << stop.receivedName() << " after " << written
                  << " file(s) written\n";
        return true;
    };
    for (int f = 0; f < o.frames; ++f) {
        if (stopped()) {
            return stop.exitCode();
        }
        runtime::FrameTime ft;
        ft.frame = f;
        ft.dt = 1.0 / o.fps;
        ft.time = static_cast<double>(f) / o.fps;
        ft.seed = o.seed;
        sr->renderFrame(cam, ft);
        if (!outputFiles.perFrame() && f + 1 < o.frames) {
            continue; // only the last frame is written; the earlier ones run the eye adaptation
        }
        std::optional<image::Image> result;
        if (inst) {
            result = inst->run(sr->image().texture.get(), ft, 3, outType, fileEnc, diags);
        } else {
            result = deferred::readRgbForFile(sr->image().texture.get(), width, height, imageEncoding,
                                              outType, o.dither == "on" ? plan::kDitherAmplitude : 0.0);
        }
        if (contextLost()) {
            return fail(kExitNoGpu);
        }
        if (!result) {
            return fail(kExitErrors);
        }
        const std::string path = outputFiles.path(f);
        image::WriteOptions wo;
        wo.type = outType;
        if (!image::writeImageAtomic(*result, path, diags, wo)) {
            return fail(kExitErrors);
        }
        ++written;
        if (!o.quiet) {
            std::cerr << "ppfx: wrote " << path << " (" << width << "x" << height << ")\n";
        }
    }
    if ((sr->hdrImage() != nullptr || !aovs.empty()) && contextLost()) {
        return fail(kExitNoGpu);
    }
    if (stopped()) {
        return stop.exitCode();
    }
    if (const deferred::RenderTarget* hdr = sr->hdrImage()) {
        image::Image rgba = deferred::readTextureRgba(hdr->texture.get(), width, height);
        image::WriteOptions wo;
        wo.type = image::PixelType::F32;
        if (!image::writeImageAtomic(deferred::selectChannels(rgba, 0, 3), o.hdr, diags, wo)) {
            return fail(kExitErrors);
        }
        ++written;
        if (!o.quiet) {
            std::cerr << "ppfx: wrote " << o.hdr << " (HDR, before EndHDR)\n";
        }
    }
    for (const Aov& a : aovs) {
        if (stopped()) {
            return stop.exitCode();
        }
        const image::PixelType t = image::defaultOutputType(a.path, image::PixelType::F32);
        image::Image img = aovImage(*sr, *a.view, cam.zFar, t);
        image::WriteOptions wo;
        wo.type = t;
        // GBuffer values are data: written as numbers, without a transfer curve.
        if (!image::writeImageAtomic(deferred::convertForFile(img, t, false), a.path, diags, wo)) {
            return fail(kExitErrors);
        }
        ++written;
        if (!o.quiet) {
            std::cerr << "ppfx: wrote " << a.path << " (" << a.view->name << ")\n";
        }
    }
    if (o.explain) {
        std::cout << (o.json ? deferred::planReportJson(sr->plan(), sr.get())
                             : deferred::planReportText(sr->plan(), sr.get()));
    }
    printDiagnostics(diags); // warnings
    return kExitOk;
}

} // namespace

Command addRenderCommand(CLI::App& root, CommonOptions& common) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* cmd =
        root.add_subcommand("render", "render a glTF scene through the deferred passes (and .pp chains)");
    cmd->add_option("scene", o->scene, "glTF scene (.gltf or .glb)")->required();
    cmd->add_option("--sr", o->sr, "scene-renderer file (default: the built-in deferred/Deferred.sr)");
    cmd->add_option("--pp", o->chains,
                    "post-process chain applied after the deferred passes (repeatable, in order)");
    cmd->add_option("-o,--output", o->output,
                    "output image; a printf pattern such as frame-%04d.png writes every frame");
    cmd->add_option("--hdr", o->hdr, "also write the HDR image as it enters EndHDR (.exr, .hdr, .tif)");
    cmd->add_option("--aov", o->aovs,
                    "also write a GBuffer view: NAME=FILE (Albedo, AO, Normals, Depth, SpecularColor, "
                    "SpecularExponent, SelfIllumination, Glow)");
    cmd->add_option("--size", o->size, "image size WIDTHxHEIGHT (default 1280x720)");
    cmd->add_option("--camera", o->camera, "the scene's camera number (default: the first, or a framing one)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--frames", o->frames, "frames to render (eye adaptation runs over them; default 1)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--fps", o->fps, "frames per second of the clock (default 25)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--set", o->sets, "override a chain parameter, as in ppfx apply");
    cmd->add_option("--seed", o->seed, "seed of procedural textures (default 0)");
    cmd->add_flag("--explain", o->explain,
                  "print the plan after rendering: passes, variants, targets, GPU times");
    cmd->add_flag("--plan-only", o->planOnly, "print the plan without rendering (no GPU needed)");
    cmd->add_flag("--json", o->json, "print the plan as JSON");
    cmd->add_flag("--no-fuse", o->noFuse,
                  "run every pass in its own program (default: consecutive per-pixel passes share one)");
    cmd->add_option("--dither", o->dither,
                    "dither results quantized to 8 bits (output files, 8-bit targets): on (default), off")
        ->check(CLI::IsMember({"on", "off"}));
    cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
    addCommonOptions(*cmd, common);
    return {cmd, [o, &common] { return runRender(*o, common); }};
}

} // namespace ppfx::cli
