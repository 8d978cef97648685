// ppfx apply CHAIN.pp [CHAIN.pp ...] -i INPUT -o OUTPUT: one image through one or more chains.
#include "cli/Support.h"
#include "gpu/ImageTransfer.h"
#include "image/ImageFile.h"
#include "image/NonFinite.h"
#include "runtime/ChainInstance.h"
#include "runtime/ChainLoader.h"

#include <filesystem>
#include <iostream>

namespace ppfx::cli {

namespace {

struct ApplyOptions {
    std::vector<std::string> chains;
    std::string input;
    std::string output;
    std::vector<std::string> sets;
    double time = 0.0;
    long long frame = -1;
    double fps = 25.0;
    std::uint64_t seed = 0;
    std::string depth;               // 8, 16, half, float
    std::string inputSpace = "auto"; // auto, srgb, linear
    std::string outputSpace = "auto";
    int jpegQuality = 95;
    int pngCompression = 6;
    bool quiet = false;
    std::string nonFinite = "keep"; // keep, zero, error
    std::string dither = "on";      // on, off
};

std::optional<image::PixelType> depthFromName(const std::string& d) {
    if (d == "8")
        return image::PixelType::U8;
    if (d == "16")
        return image::PixelType::U16;
    if (d == "half")
        return image::PixelType::F16;
    if (d == "float")
        return image::PixelType::F32;
    return std::nullopt;
}

int runApply(const ApplyOptions& o, const CommonOptions& common) {
    Diagnostics diags;
    auto fail = [&](int code) {
        printDiagnostics(diags);
        return code;
    };
    const SourceLocation outLoc{o.output, 0, 0};
    if (!image::isSupportedExtension(o.output)) {
        diags.error("PPI005", outLoc, "unsupported output file type (use .png, .jpg, .exr, .hdr, .tif)");
        return fail(kExitErrors);
    }
    if (image::sameFile(o.input, o.output)) {
        diags.error("PPR003", outLoc,
                    "the output would overwrite the input '" + o.input + "'; choose another name");
        return fail(kExitErrors);
    }
    std::vector<runtime::ParamOverride> overrides = parseOverrides(o.sets, diags);
    if (diags.hasErrors()) {
        return fail(kExitErrors);
    }
    const format::SearchPaths paths = searchPaths(common);
    const runtime::Registries registries = builtinRegistries();
    std::optional<runtime::LoadedChain> chain =
        runtime::loadChains(o.chains, paths, registries, overrides, diags);
    if (!chain) {
        return fail(kExitErrors);
    }
    image::ReadOptions ro;
    std::optional<image::Image> input = image::readImage(o.input, diags, ro);
    if (!input) {
        return fail(kExitErrors);
    }
    // NaN and Inf are found and reported before any GPU work (docs/cli.md, "Non-finite pixels").
    if (!image::applyNonFinitePolicy(*input, *image::nonFinitePolicyFromName(o.nonFinite), o.input, diags)) {
        return fail(kExitErrors);
    }
    image::PixelType outType = image::defaultOutputType(o.output, input->type);
    if (!o.depth.empty()) {
        outType = *depthFromName(o.depth);
        if (!image::fileSupportsType(o.output, outType)) {
            diags.error("PPI005", outLoc,
                        std::string("this file type cannot store ") + image::pixelTypeName(outType) +
                            " pixels");
            return fail(kExitErrors);
        }
    }
    plan::PlanOptions po;
    po.outputType = outType;
    po.dither = o.dither == "on";
    const image::Encoding fileEnc = image::fileEncoding(outType);
    po.outputSpace = o.outputSpace == "auto"
                         ? (fileEnc == image::Encoding::Srgb ? plan::Space::Srgb : plan::Space::Linear)
                     : o.outputSpace == "srgb" ? plan::Space::Srgb
                                               : plan::Space::Linear;
    if (o.inputSpace != "auto") {
        po.inputSpace = o.inputSpace == "srgb" ? plan::Space::Srgb : plan::Space::Linear;
    }
    std::unique_ptr<gpu::EglContext> context = makeContext(common, diags);
    if (!context) {
        return fail(kExitNoGpu);
    }
    if (input->width > context->maxTextureSize() || input->height > context->maxTextureSize()) {
        diags.error("PPR006", SourceLocation{o.input, 0, 0},
                    "the image is " + std::to_string(input->width) + "x" + std::to_string(input->height) +
                        ", larger than the GPU's maximum texture size " +
                        std::to_string(context->maxTextureSize()));
        return fail(kExitErrors);
    }
    std::unique_ptr<runtime::ChainInstance> inst =
        runtime::ChainInstance::create(std::move(*chain), registries, paths, o.seed, diags);
    if (!inst || !inst->prepare(input->width, input->height, input->encoding, po, diags)) {
        return fail(kExitErrors);
    }
    runtime::FrameTime ft;
    ft.dt = 1.0 / o.fps;
    ft.seed = o.seed;
    if (o.frame >= 0) {
        ft.frame = o.frame;
        ft.time = static_cast<double>(o.frame) / o.fps;
    } else {
        ft.time = o.time;
        ft.frame = static_cast<long long>(std::floor(o.time * o.fps));
    }
    gpu::TextureHandle tex = gpu::uploadImage(*input);
    const int channels = runtime::outputChannels(inst->chain(), input->channels, o.output);
    std::optional<image::Image> result = inst->run(tex.get(), ft, channels, outType, fileEnc, diags);
    if (!result) {
        return fail(kExitErrors);
    }
    image::WriteOptions wo;
    wo.type = outType;
    wo.jpegQuality = o.jpegQuality;
    wo.pngCompression = o.pngCompression;
    if (!image::writeImageAtomic(*result, o.output, diags, wo)) {
        return fail(kExitErrors);
    }
    printDiagnostics(diags); // warnings
    if (!o.quiet) {
        std::cerr << "ppfx: wrote " << o.output << " (" << result->width << "x" << result->height << ", "
                  << image::pixelTypeName(outType) << ", " << channels << " channels)\n";
    }
    return kExitOk;
}

} // namespace

Command addApplyCommand(CLI::App& root, CommonOptions& common) {
    auto o = std::make_shared<ApplyOptions>();
    CLI::App* cmd =
        root.add_subcommand("apply", "apply one or more .pp chains (in sequence) to an image file");
    cmd->add_option("chains", o->chains, "chain files, applied one after another as one chain")->required();
    cmd->add_option("-i,--input", o->input, "input image (PNG, JPEG, EXR, HDR, TIFF)")->required();
    cmd->add_option("-o,--output", o->output, "output image; written atomically, never the input")
        ->required();
    cmd->add_option(
        "--set", o->sets,
        "override a parameter: MATERIAL.PARAM=VALUE, PASSINDEX.PARAM=VALUE or CLASS.ATTRIBUTE=VALUE");
    cmd->add_option("--time", o->time, "clock time in seconds for animated effects (default 0)");
    cmd->add_option("--frame", o->frame, "frame number; the time becomes FRAME/FPS")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--fps", o->fps, "frames per second of the clock (default 25)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--seed", o->seed, "seed of procedural textures and random parameters (default 0)");
    cmd->add_option("--depth", o->depth,
                    "output pixel type: 8, 16, half, float (default: by file type and input)")
        ->check(CLI::IsMember({"8", "16", "half", "float"}));
    cmd->add_option("--input-space", o->inputSpace, "how the input's numbers are encoded: auto, srgb, linear")
        ->check(CLI::IsMember({"auto", "srgb", "linear"}));
    cmd->add_option("--output-space", o->outputSpace, "encoding written to the output: auto, srgb, linear")
        ->check(CLI::IsMember({"auto", "srgb", "linear"}));
    cmd->add_option("--jpeg-quality", o->jpegQuality, "JPEG quality 1-100 (default 95)")
        ->check(CLI::Range(1, 100));
    cmd->add_option("--png-compression", o->pngCompression, "PNG zlib level 0-9 (default 6)")
        ->check(CLI::Range(0, 9));
    cmd->add_option("--non-finite", o->nonFinite,
                    "NaN/Inf input pixels (always counted and reported): keep (default), zero, error")
        ->check(CLI::IsMember({"keep", "zero", "error"}));
    cmd->add_option("--dither", o->dither,
                    "dither results quantized to 8 bits (output files, 8-bit targets): on (default), off")
        ->check(CLI::IsMember({"on", "off"}));
    cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
    addCommonOptions(*cmd, common);
    return {cmd, [o, &common] { return runApply(*o, common); }};
}

} // namespace ppfx::cli
