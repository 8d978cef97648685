// ppfx accuracy: the work-precision report (docs/accuracy.md). Every effect chain in every TextureFormat on
// every input, the GPU against the float64 chain reference, with its run time; written as CSV, as the
// generated block of a Markdown file and as a log-log plot.
#include "accuracy/AccuracyInput.h"
#include "accuracy/AccuracyRunner.h"
#include "accuracy/AccuracySummary.h"
#include "accuracy/PendingFile.h"
#include "accuracy/ReportWriter.h"
#include "accuracy/WorkPrecisionPlot.h"
#include "cli/SizeOption.h"
#include "cli/Support.h"
#include "effects/DeferredClasses.h"
#include "image/ImageFile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

namespace fs = std::filesystem;

namespace ppfx::cli {

namespace {

// GL_MAX_TEXTURE_SIZE is at least this on every OpenGL 4.5 driver.
constexpr int kMaxWorkingSide = 16384;

struct AccuracyOptions {
    std::string effectsDir;
    std::vector<std::string> effects; // names (file stems); empty: every .pp in the folder
    std::vector<std::string> formats; // empty: all four
    std::vector<std::string> inputs;  // files or synthetic names; empty: the default set
    std::string size = "512x384";
    int reps = 5;
    int warmup = 2;
    bool noFuse = false;
    double time = 0.5;
    std::string csv;
    std::string markdown;
    std::string plot;
    std::vector<double> maxErrors;
    bool quiet = false;
};

// The data folder holding effects/ and tests/data/ (the source tree, or --data-dir / PPFX_DATA_DIR).
std::optional<fs::path> dataRootWith(const format::SearchPaths& paths, const fs::path& inside) {
    std::error_code ec;
    for (const std::string& root : paths.materialRoots) {
        if (fs::exists(fs::path(root) / inside, ec)) {
            return fs::path(root);
        }
    }
    return std::nullopt;
}

struct InputSpec {
    std::string path;   // empty for synthetic inputs
    std::string origin; // how the report names it
    std::string synthetic;
    bool optional = false; // a default input that may be absent
};

std::vector<InputSpec> defaultInputs(const format::SearchPaths& paths) {
    std::vector<InputSpec> out;
    if (std::optional<fs::path> root = dataRootWith(paths, "tests/data/sample.png")) {
        for (const char* f : {"tests/data/sample.png", "tests/data/sample-hdr.exr"}) {
            out.push_back({(*root / f).string(), f, "", true});
        }
        // Real photos and HDR images by others, beside the checkout when present (../shared/data/README.md).
        for (const char* f : {"ldr/photos/tahoe-gps.jpg", "hdr/openexr-images/ScanLines/MtTamWest.exr",
                              "hdr/openexr-images/ScanLines/Desk.exr", "hdr/polyhaven/studio.exr"}) {
            out.push_back({(*root / ".." / "shared" / "data" / f).lexically_normal().string(),
                           std::string("../shared/data/") + f, "", true});
        }
    }
    for (const std::string& s : accuracy::syntheticInputNames()) {
        out.push_back({"", s, s, false});
    }
    return out;
}

int runAccuracy(const AccuracyOptions& o, const CommonOptions& common) {
    const auto started = std::chrono::steady_clock::now();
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
    // Every input is scaled to this size on the CPU before there is a context to ask, so the bound is the
    // texture size every OpenGL 4.5 driver must offer.
    if (width > kMaxWorkingSide || height > kMaxWorkingSide) {
        diags.error("PPR006", SourceLocation{"--size", 0, 0},
                    "the working size " + o.size + " is larger than " + std::to_string(kMaxWorkingSide) +
                        ", the texture size every OpenGL 4.5 GPU offers");
        return fail(kExitErrors);
    }
    if (!o.plot.empty() && fs::path(o.plot).extension() != ".png") {
        diags.error("PPI005", SourceLocation{o.plot, 0, 0}, "the plot is written as PNG: name it FILE.png");
        return fail(kExitErrors);
    }
    for (const std::string* out : {&o.csv, &o.markdown, &o.plot}) {
        for (const std::string* other : {&o.csv, &o.markdown, &o.plot}) {
            if (out != other && !out->empty() && *out == *other) {
                diags.error("PPR021", SourceLocation{*out, 0, 0}, "two report outputs name the same file");
                return fail(kExitErrors);
            }
        }
    }
    // The Markdown file's generated block is checked before any work, so a broken file costs no run.
    std::string document;
    if (!o.markdown.empty()) {
        std::error_code ec;
        if (fs::exists(o.markdown, ec)) {
            if (!accuracy::readTextFile(o.markdown, document)) {
                diags.error("PPI001", SourceLocation{o.markdown, 0, 0}, "cannot read the Markdown file");
                return fail(kExitErrors);
            }
            std::string merged;
            std::string problem;
            if (!accuracy::replaceGeneratedBlock(document, "", merged, problem)) {
                diags.error("PPR021", SourceLocation{o.markdown, 0, 0}, problem);
                return fail(kExitErrors);
            }
        }
    }

    const format::SearchPaths paths = searchPaths(common, diags);
    // Effects.
    fs::path effectsDir = o.effectsDir;
    if (effectsDir.empty()) {
        std::optional<fs::path> root = dataRootWith(paths, "effects");
        if (!root) {
            diags.error("PPR021", SourceLocation{"--effects", 0, 0},
                        "no effects folder found in the data folders; name one with --effects DIR");
            return fail(kExitErrors);
        }
        effectsDir = *root / "effects";
    }
    std::vector<std::pair<std::string, std::string>> effects; // name, chain file
    {
        std::error_code ec;
        if (!fs::is_directory(effectsDir, ec)) {
            diags.error("PPR021", SourceLocation{effectsDir.string(), 0, 0}, "not a folder of effect chains");
            return fail(kExitErrors);
        }
        for (const auto& e : fs::directory_iterator(effectsDir, ec)) {
            if (e.path().extension() == ".pp") {
                effects.emplace_back(e.path().stem().string(), e.path().string());
            }
        }
        std::sort(effects.begin(), effects.end());
        if (effects.empty()) {
            diags.error("PPR021", SourceLocation{effectsDir.string(), 0, 0},
                        "the folder holds no .pp chains");
            return fail(kExitErrors);
        }
        if (!o.effects.empty()) {
            std::vector<std::pair<std::string, std::string>> chosen;
            for (const std::string& name : o.effects) {
                auto it = std::find_if(effects.begin(), effects.end(),
                                       [&](const auto& e) { return e.first == name; });
                if (it == effects.end()) {
                    diags.error("PPR021", SourceLocation{"--effect", 0, 0},
                                "no effect '" + name + "' (" + name + ".pp) in " +
                                    effectsDir.filename().string());
                    return fail(kExitErrors);
                }
                if (std::find(chosen.begin(), chosen.end(), *it) == chosen.end()) {
                    chosen.push_back(*it);
                }
            }
            effects = chosen;
        }
    }
    // Formats.
    std::vector<format::TextureFormat> formats;
    for (const std::string& f : o.formats) {
        std::optional<format::TextureFormat> tf = format::textureFormatFromName(f);
        if (!tf) {
            diags.error("PPR021", SourceLocation{"--formats", 0, 0},
                        "unknown TextureFormat '" + f + "' (R8G8B8, R8G8B8A8, R16G16B16A16F, R32G32B32A32F)");
            return fail(kExitErrors);
        }
        if (std::find(formats.begin(), formats.end(), *tf) == formats.end()) {
            formats.push_back(*tf);
        }
    }
    if (formats.empty()) {
        formats = {format::TextureFormat::R8G8B8, format::TextureFormat::R8G8B8A8,
                   format::TextureFormat::R16G16B16A16F, format::TextureFormat::R32G32B32A32F};
    }
    // Inputs.
    std::vector<InputSpec> specs;
    if (o.inputs.empty()) {
        specs = defaultInputs(paths);
    } else {
        const auto& names = accuracy::syntheticInputNames();
        for (const std::string& in : o.inputs) {
            if (std::find(names.begin(), names.end(), in) != names.end()) {
                specs.push_back({"", in, in, false});
            } else {
                specs.push_back({in, in, "", false});
            }
        }
    }
    std::vector<accuracy::AccuracyInput> inputs;
    for (const InputSpec& s : specs) {
        std::optional<accuracy::AccuracyInput> in;
        if (!s.synthetic.empty()) {
            in = accuracy::makeSyntheticInput(s.synthetic, width, height);
        } else {
            std::error_code ec;
            if (s.optional && !fs::exists(s.path, ec)) {
                if (!o.quiet) {
                    std::cerr << "ppfx accuracy: " << s.origin << " is absent; skipped\n";
                }
                continue;
            }
            in = accuracy::loadInput(s.path, s.origin, width, height, diags);
            if (!in) {
                return fail(kExitErrors);
            }
        }
        // Two inputs of one name (same stem in different folders) get numbered labels.
        std::string name = in->name;
        for (int n = 2;
             std::any_of(inputs.begin(), inputs.end(), [&](const auto& i) { return i.name == name; }); ++n) {
            name = in->name + "-" + std::to_string(n);
        }
        in->name = name;
        inputs.push_back(std::move(*in));
    }

    std::unique_ptr<gpu::EglContext> context = makeContext(common, diags);
    if (!context) {
        return fail(kExitNoGpu);
    }
    if (width > context->maxTextureSize() || height > context->maxTextureSize()) {
        diags.error("PPR006", SourceLocation{"--size", 0, 0},
                    "the working size is larger than the GPU's maximum texture size " +
                        std::to_string(context->maxTextureSize()));
        return fail(kExitErrors);
    }
    const runtime::Registries registries = builtinRegistries();
    reference::ReferenceRegistry references;
    reference::registerBuiltinReferences(references);
    deferred::registerDeferredReferences(references);
    accuracy::RunSettings settings;
    settings.reps = o.reps;
    settings.warmup = o.warmup;
    settings.fuse = !o.noFuse;
    settings.time.time = o.time;
    settings.time.dt = 1.0 / 25.0;
    settings.time.frame = static_cast<long long>(std::floor(o.time * 25.0));
    accuracy::AccuracyRunner runner(registries, references, paths, settings);
    runner.setInputs(inputs);

    std::vector<accuracy::RunRecord> records;
    for (const auto& [name, file] : effects) {
        for (format::TextureFormat f : formats) {
            const std::size_t first = records.size();
            if (!runner.runEffect(name, file, f, records, diags)) {
                return fail(kExitErrors);
            }
            if (!o.quiet) {
                double worstRel = 0.0;
                double worstLsb = 0.0;
                double ms = 0.0;
                for (std::size_t i = first; i < records.size(); ++i) {
                    worstRel = std::max(worstRel, records[i].error.maxRel);
                    worstLsb = std::max(worstLsb, records[i].error.lsb8);
                    ms += records[i].wallMs / static_cast<double>(records.size() - first);
                }
                std::cerr << "ppfx accuracy: " << name << " " << format::textureFormatName(f) << ": max rel "
                          << accuracy::formatNumber(worstRel) << ", 8-bit "
                          << accuracy::formatNumber(worstLsb) << " LSB, " << accuracy::formatNumber(ms)
                          << " ms\n";
            }
        }
    }
    const std::vector<accuracy::EffectFormatSummary> summaries = accuracy::summarize(records);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    accuracy::ReportContext ctx;
    ctx.renderer = context->renderer();
    ctx.cpuThreads = std::thread::hardware_concurrency();
    ctx.width = width;
    ctx.height = height;
    ctx.settings = settings;
    ctx.maxErrors = o.maxErrors.empty() ? std::vector<double>{4e-3, 1e-3, 1e-5} : o.maxErrors;
    ctx.inputs = inputs;
    ctx.seconds = seconds;

    // Every output is complete before any replaces its file.
    std::vector<accuracy::PendingFile> pending;
    if (!o.csv.empty()) {
        pending.emplace_back();
        if (!pending.back().write(o.csv, accuracy::csvReport(records), diags)) {
            return fail(kExitErrors);
        }
    }
    if (!o.markdown.empty()) {
        std::string merged;
        std::string problem;
        if (!accuracy::replaceGeneratedBlock(document, accuracy::markdownBlock(summaries, ctx), merged,
                                             problem)) {
            diags.error("PPR021", SourceLocation{o.markdown, 0, 0}, problem);
            return fail(kExitErrors);
        }
        pending.emplace_back();
        if (!pending.back().write(o.markdown, merged, diags)) {
            return fail(kExitErrors);
        }
    }
    if (!o.plot.empty()) {
        accuracy::PlotOptions po;
        po.title = "ppfx work-precision: " + std::to_string(summaries.size()) + " effect x format runs";
        po.subtitle = ctx.renderer + ", " + std::to_string(width) + "x" + std::to_string(height) + ", " +
                      std::to_string(inputs.size()) + " inputs, median of " + std::to_string(o.reps) +
                      " frames";
        const image::Image plot = accuracy::renderWorkPrecisionPlot(summaries, po);
        image::WriteOptions wo;
        wo.type = image::PixelType::U8;
        // Written under a temporary name (itself atomically), renamed with the other outputs.
        const std::string temp = accuracy::PendingFile::temporaryFor(o.plot);
        pending.emplace_back();
        pending.back().adopt(o.plot, temp);
        if (!image::writeImageAtomic(plot, temp, diags, wo)) {
            return fail(kExitErrors);
        }
    }
    for (accuracy::PendingFile& p : pending) {
        if (!p.commit(diags)) {
            return fail(kExitErrors);
        }
    }
    printDiagnostics(diags); // warnings
    if (!o.quiet) {
        int missed = 0;
        for (const accuracy::EffectFormatSummary& s : summaries) {
            missed += s.meetsLimit ? 0 : 1;
        }
        std::cerr << "ppfx accuracy: " << records.size() << " runs (" << effects.size() << " effects x "
                  << formats.size() << " formats x " << inputs.size() << " inputs) in "
                  << accuracy::formatNumber(seconds) << " s; "
                  << summaries.size() - static_cast<std::size_t>(missed) << " of " << summaries.size()
                  << " effect x format within the limits\n";
    }
    return kExitOk;
}

} // namespace

Command addAccuracyCommand(CLI::App& root, CommonOptions& common) {
    auto o = std::make_shared<AccuracyOptions>();
    CLI::App* cmd = root.add_subcommand(
        "accuracy", "the work-precision report: every effect x format x input, error against the float64 "
                    "reference and GPU time (docs/accuracy.md)");
    cmd->add_option("--effects", o->effectsDir,
                    "folder of effect chains (default: the data folder's effects/)");
    cmd->add_option("--effect", o->effects, "only this effect (a .pp file stem in the folder); repeatable");
    cmd->add_option("--formats", o->formats, "TextureFormats to run (default all four); comma-separated")
        ->delimiter(',');
    cmd->add_option(
        "--inputs", o->inputs,
        "input images, or the synthetic inputs 'ramp' and 'noise' (default: the shipped photo and "
        "HDR image, ../shared/data images when present, ramp, noise)");
    cmd->add_option("--size", o->size, "working size WxH every input is fitted to (default 512x384)");
    cmd->add_option("--reps", o->reps, "timed frames per run; the median is reported (default 5)")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--warmup", o->warmup, "untimed frames before them, the first included (default 2)")
        ->check(CLI::Range(0, 1000));
    cmd->add_option("--time", o->time, "clock time in seconds for animated effects (default 0.5)")
        ->check(CLI::Range(0.0, 1e6));
    cmd->add_option("--csv", o->csv, "write every run as CSV");
    cmd->add_option("--markdown", o->markdown,
                    "write the tables into this Markdown file's generated block (other text is kept)");
    cmd->add_option("--plot", o->plot, "write the log-log plot of error against time (PNG)");
    cmd->add_option(
           "--max-error", o->maxErrors,
           "maximum relative errors for the cheapest-format table; repeatable (default 4e-3 1e-3 1e-5)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--no-fuse", o->noFuse,
                  "run every pass in its own program (no fusion of per-pixel passes)");
    cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
    addCommonOptions(*cmd, common);
    return {cmd, [o, &common] { return runAccuracy(*o, common); }};
}

} // namespace ppfx::cli
