// ppfx apply CHAIN.pp [CHAIN.pp ...] -i INPUT -o OUTPUT: images through one or more chains. One input to one
// file, or many (-i repeated, --input-list) into a folder: one GL context, one compiled chain, decoding of
// the next image and encoding of the last overlapping the GPU work on the current one.
#include "cli/ApplyJobs.h"
#include "cli/CreatedFolders.h"
#include "cli/StopSignals.h"
#include "cli/Support.h"
#include "gpu/ImageTransfer.h"
#include "image/ImageFile.h"
#include "image/NonFinite.h"
#include "runtime/ChainInstance.h"
#include "runtime/ChainLoader.h"
#include "runtime/UniformCoverage.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <future>
#include <iostream>
#include <mutex>
#include <thread>

namespace ppfx::cli {

namespace {

struct ApplyOptions {
    std::vector<std::string> chains;
    std::vector<std::string> inputs;
    std::string inputList;
    std::string output;
    std::string extension;
    std::string shard = "0/1";
    bool skipExisting = false;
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
    bool noFuse = false;            // every pass in its own program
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

// An input read (and its NaN/Inf policy applied) on a worker thread, with its own diagnostics.
struct Decoded {
    std::optional<image::Image> image;
    Diagnostics diags;
};

// Writes finished images on one thread, in order, at most `capacity` waiting, so the GPU does not wait for
// the encoder and memory stays bounded however long the batch is.
class OutputWriter {
public:
    OutputWriter(bool quiet, std::size_t capacity) : quiet_(quiet), capacity_(capacity) {
        thread_ = std::thread([this] { loop(); });
    }
    OutputWriter(const OutputWriter&) = delete;
    OutputWriter& operator=(const OutputWriter&) = delete;
    ~OutputWriter() { finish(); }

    void push(image::Image img, std::string path, image::WriteOptions wo, int channels) {
        std::unique_lock<std::mutex> lock(mutex_);
        space_.wait(lock, [&] { return queue_.size() < capacity_; });
        queue_.push_back({std::move(img), std::move(path), wo, channels});
        ready_.notify_one();
    }

    // Waits for every queued image; returns how many were written.
    std::size_t finish() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            done_ = true;
            ready_.notify_one();
        }
        if (thread_.joinable()) {
            thread_.join();
        }
        return written_;
    }

    [[nodiscard]] std::size_t failed() const { return failed_; }

private:
    struct Item {
        image::Image image;
        std::string path;
        image::WriteOptions options;
        int channels = 0;
    };

    void loop() {
        for (;;) {
            Item item;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                ready_.wait(lock, [&] { return done_ || !queue_.empty(); });
                if (queue_.empty()) {
                    return;
                }
                item = std::move(queue_.front());
                queue_.pop_front();
                space_.notify_one();
            }
            Diagnostics diags;
            const bool ok = image::writeImageAtomic(item.image, item.path, diags, item.options);
            std::lock_guard<std::mutex> print(printMutex());
            printDiagnostics(diags);
            if (ok) {
                ++written_;
                if (!quiet_) {
                    std::cerr << "ppfx: wrote " << item.path << " (" << item.image.width << "x"
                              << item.image.height << ", " << image::pixelTypeName(item.image.type) << ", "
                              << item.channels << " channels)\n";
                }
            } else {
                ++failed_;
            }
        }
    }

    bool quiet_;
    std::size_t capacity_;
    std::thread thread_;
    std::mutex mutex_;
    std::condition_variable ready_;
    std::condition_variable space_;
    std::deque<Item> queue_;
    bool done_ = false;
    std::size_t written_ = 0;
    std::size_t failed_ = 0;

public:
    // Diagnostics of the main thread and the writer go out one block at a time.
    static std::mutex& printMutex() {
        static std::mutex m;
        return m;
    }
};

void printLocked(const Diagnostics& d) {
    std::lock_guard<std::mutex> lock(OutputWriter::printMutex());
    printDiagnostics(d);
}

int runApply(const ApplyOptions& o, const CommonOptions& common) {
    // From here Ctrl-C and SIGTERM stop between images (cli/StopSignals.h): a batch ends with complete
    // outputs only, no temporary, and the folder it created removed when it wrote nothing.
    const StopSignals stop;
    Diagnostics diags;
    auto fail = [&](int code) {
        printDiagnostics(diags);
        return code;
    };
    JobListOptions jo;
    jo.inputs = o.inputs;
    jo.inputList = o.inputList;
    jo.output = o.output;
    jo.extension = o.extension;
    jo.skipExisting = o.skipExisting;
    if (std::optional<Shard> sh = parseShard(o.shard)) {
        jo.shard = *sh;
    } else {
        diags.error("PPR013", {}, "bad --shard '" + o.shard + "': write K/N with 0 <= K < N");
        return fail(kExitErrors);
    }
    if (o.inputs.empty() && o.inputList.empty()) {
        diags.error("PPR013", {}, "no input: give -i IMAGE (repeatable) or --input-list FILE");
        return fail(kExitErrors);
    }
    std::optional<JobList> jobs = buildJobList(jo, diags);
    if (!jobs) {
        return fail(kExitErrors);
    }
    std::vector<runtime::ParamOverride> overrides = parseOverrides(o.sets, diags);
    if (diags.hasErrors()) {
        return fail(kExitErrors);
    }
    const format::SearchPaths paths = searchPaths(common, diags);
    const runtime::Registries registries = builtinRegistries();
    std::optional<runtime::LoadedChain> chain =
        runtime::loadChains(o.chains, paths, registries, overrides, diags);
    if (!chain) {
        return fail(kExitErrors);
    }
    // The author's silent mistakes (a misspelt parameter, an unset uniform), once per run, not per image.
    runtime::checkUniformCoverage(*chain, paths, diags);
    std::optional<CreatedFolders> outputFolder;
    if (jobs->batch) {
        std::error_code ec;
        outputFolder.emplace(o.output, ec);
        // A batch killed in a write (kill -9, the OOM killer, a preempted cluster task) leaves its temporary;
        // the next batch into the folder, usually the resume, clears those whose writer is gone, and only
        // those: other shards may be writing into the same folder right now.
        const std::size_t stale = image::removeStaleTemporaries(o.output);
        if (!o.quiet && stale > 0) {
            std::cerr << "ppfx: removed " << stale << " temporary file(s) left in " << o.output
                      << " by a ppfx that no longer runs\n";
        }
        if (!o.quiet && jobs->skipped > 0) {
            std::cerr << "ppfx: skipped " << jobs->skipped << " input(s) whose output exists\n";
        }
        if (jobs->jobs.empty()) {
            printDiagnostics(diags);
            return kExitOk;
        }
    }
    const auto policy = *image::nonFinitePolicyFromName(o.nonFinite);
    auto decode = [policy](const ApplyJob& job) {
        Decoded d;
        image::ReadOptions ro;
        d.image = image::readImage(job.input, d.diags, ro);
        // NaN and Inf are found and reported before any GPU work (docs/cli.md, "Non-finite pixels").
        if (d.image && !image::applyNonFinitePolicy(*d.image, policy, job.input, d.diags)) {
            d.image.reset();
        }
        return d;
    };
    // The first image is read before the context is made, so a bad single input fails as early as before.
    Decoded first = decode(jobs->jobs[0]);
    if (!jobs->batch && !first.image) {
        diags.append(first.diags);
        return fail(kExitErrors);
    }
    std::unique_ptr<gpu::EglContext> context = makeContext(common, diags);
    if (!context) {
        return fail(kExitNoGpu);
    }
    std::unique_ptr<runtime::ChainInstance> inst =
        runtime::ChainInstance::create(std::move(*chain), registries, paths, o.seed, diags);
    if (!inst) {
        return fail(kExitErrors);
    }
    printDiagnostics(diags); // warnings of the chain, once
    diags = Diagnostics();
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
    const auto start = std::chrono::steady_clock::now();
    OutputWriter writer(o.quiet, 2);
    std::size_t failedInputs = 0;
    bool contextLost = false;
    std::size_t stoppedAt = jobs->jobs.size(); // the first job a stop signal left undone
    std::future<Decoded> next;
    for (std::size_t i = 0; i < jobs->jobs.size(); ++i) {
        if (stop.received() != 0) {
            stoppedAt = i;
            break;
        }
        const ApplyJob& job = jobs->jobs[i];
        Decoded cur = i == 0 ? std::move(first) : next.get();
        if (i + 1 < jobs->jobs.size()) {
            next = std::async(std::launch::async, decode, jobs->jobs[i + 1]);
        }
        Diagnostics jd = std::move(cur.diags);
        auto jobFailed = [&] {
            printLocked(jd);
            ++failedInputs;
        };
        if (!cur.image) {
            jobFailed();
            continue;
        }
        const image::Image& input = *cur.image;
        const SourceLocation outLoc{job.output, 0, 0};
        image::PixelType outType = image::defaultOutputType(job.output, input.type);
        if (!o.depth.empty()) {
            outType = *depthFromName(o.depth);
            if (!image::fileSupportsType(job.output, outType)) {
                jd.error("PPI005", outLoc,
                         std::string("this file type cannot store ") + image::pixelTypeName(outType) +
                             " pixels");
                jobFailed();
                continue;
            }
        }
        plan::PlanOptions po;
        po.outputType = outType;
        po.dither = o.dither == "on";
        po.fuse = !o.noFuse;
        po.maxTargetBytes = common.maxGpuMemory;
        const image::Encoding fileEnc = image::fileEncoding(outType);
        po.outputSpace = o.outputSpace == "auto"
                             ? (fileEnc == image::Encoding::Srgb ? plan::Space::Srgb : plan::Space::Linear)
                         : o.outputSpace == "srgb" ? plan::Space::Srgb
                                                   : plan::Space::Linear;
        if (o.inputSpace != "auto") {
            po.inputSpace = o.inputSpace == "srgb" ? plan::Space::Srgb : plan::Space::Linear;
        }
        if (input.width > context->maxTextureSize() || input.height > context->maxTextureSize()) {
            jd.error("PPR006", SourceLocation{job.input, 0, 0},
                     "the image is " + std::to_string(input.width) + "x" + std::to_string(input.height) +
                         ", larger than the GPU's maximum texture size " +
                         std::to_string(context->maxTextureSize()));
            jobFailed();
            continue;
        }
        // Planned for every image: sizes and types may differ, and a class's GPU state (EndHDR's adaptation)
        // starts afresh, so each output is what a single `ppfx apply` would write.
        if (!inst->prepare(input.width, input.height, input.encoding, po, jd)) {
            jobFailed();
            continue;
        }
        gpu::TextureHandle tex = gpu::uploadImage(input);
        const int channels = runtime::outputChannels(inst->chain(), input.channels, job.output);
        std::optional<image::Image> result = inst->run(tex.get(), ft, channels, outType, fileEnc, jd);
        // A lost context reads back anything: nothing of it is written, and nothing after it can run.
        if (std::string lost = context->lossReason(); !lost.empty()) {
            const std::size_t left = jobs->jobs.size() - i;
            jd.error("PPG005", SourceLocation{job.input, 0, 0},
                     lost + (left > 1 ? "; this image and the " + std::to_string(left - 1) +
                                            " after it are not written (--skip-existing resumes)"
                                      : "; this image is not written"));
            printLocked(jd);
            failedInputs += left;
            contextLost = true;
            break;
        }
        if (!result) {
            jobFailed();
            continue;
        }
        printLocked(jd); // warnings
        // Stopped while this image ran: it is not written, so a resume does it again in full.
        if (stop.received() != 0) {
            stoppedAt = i;
            break;
        }
        image::WriteOptions wo;
        wo.type = outType;
        wo.jpegQuality = o.jpegQuality;
        wo.pngCompression = o.pngCompression;
        writer.push(std::move(*result), job.output, wo, channels);
    }
    const std::size_t written = writer.finish();
    const std::size_t failed = failedInputs + writer.failed();
    if (written > 0 && outputFolder) {
        outputFolder->keep();
    }
    if (jobs->batch && !o.quiet) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::lock_guard<std::mutex> lock(OutputWriter::printMutex());
        std::cerr << "ppfx: " << written << " of " << jobs->jobs.size() << " image(s) written";
        if (failed > 0) {
            std::cerr << ", " << failed << " failed";
        }
        std::cerr << " in " << s << " s\n";
    }
    if (contextLost) {
        return kExitNoGpu;
    }
    if (stoppedAt < jobs->jobs.size()) {
        std::lock_guard<std::mutex> lock(OutputWriter::printMutex());
        std::cerr << "ppfx: stopped by " << stop.receivedName() << ": "
                  << (jobs->batch ? std::to_string(jobs->jobs.size() - stoppedAt) + " of " +
                                        std::to_string(jobs->jobs.size()) +
                                        " image(s) not started (the same command with --skip-existing "
                                        "resumes)"
                                  : std::string("nothing written"))
                  << "\n";
        return stop.exitCode();
    }
    if (failed == 0) {
        return kExitOk;
    }
    return written > 0 ? kExitPartial : kExitErrors;
}

} // namespace

Command addApplyCommand(CLI::App& root, CommonOptions& common) {
    auto o = std::make_shared<ApplyOptions>();
    CLI::App* cmd =
        root.add_subcommand("apply", "apply one or more .pp chains (in sequence) to an image file");
    cmd->add_option("chains", o->chains, "chain files, applied one after another as one chain")->required();
    cmd->add_option("-i,--input", o->inputs,
                    "input image (PNG, JPEG, EXR, HDR, TIFF); repeat it for a batch into the -o folder");
    cmd->add_option("--input-list", o->inputList,
                    "a file naming one input image per line (a batch into the -o folder)");
    cmd->add_option("-o,--output", o->output,
                    "output image, or the folder of a batch; written atomically, never over an input")
        ->required();
    cmd->add_option("--ext", o->extension,
                    "a batch's output type by extension, e.g. .png (default: the input's)");
    cmd->add_option("--shard", o->shard,
                    "K/N: only every N-th input from the K-th (0-based), to split a list over N processes");
    cmd->add_flag("--skip-existing", o->skipExisting, "skip inputs whose output already exists (resume)");
    cmd->add_option(
        "--set", o->sets,
        "override a parameter: MATERIAL.PARAM=VALUE, PASSINDEX.PARAM=VALUE or CLASS.ATTRIBUTE=VALUE");
    CLI::Option* time =
        cmd->add_option("--time", o->time, "clock time in seconds for animated effects (default 0)");
    // Both name the clock: rather than let one win unseen, giving both is a usage error (exit 2).
    cmd->add_option("--frame", o->frame, "frame number; the time becomes FRAME/FPS (not with --time)")
        ->check(CLI::NonNegativeNumber)
        ->excludes(time);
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
    cmd->add_flag("--no-fuse", o->noFuse,
                  "run every pass in its own program (default: consecutive per-pixel passes share one)");
    cmd->add_option("--dither", o->dither,
                    "dither results quantized to 8 bits (output files, 8-bit targets): on (default), off")
        ->check(CLI::IsMember({"on", "off"}));
    cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
    addCommonOptions(*cmd, common);
    return {cmd, [o, &common] { return runApply(*o, common); }};
}

} // namespace ppfx::cli
