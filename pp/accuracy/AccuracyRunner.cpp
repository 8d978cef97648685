#include "accuracy/AccuracyRunner.h"

#include "accuracy/AccuracySummary.h"
#include "accuracy/ChainReference.h"
#include "accuracy/ErrorMetrics.h"
#include "gpu/ImageTransfer.h"
#include "runtime/ChainInstance.h"
#include "runtime/ChainLoader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace ppfx::accuracy {

namespace {

std::string inputTypeName(const image::Image& img) {
    return std::string(image::pixelTypeName(img.type)) +
           (img.encoding == image::Encoding::Srgb ? " srgb" : " linear");
}

// The RGBA contents of a texture, bottom-up. Floats hold half and float targets exactly; an 8-bit target's
// k/255 is restored exactly from its nearest float.
reference::RefImage readTexture(GLuint texture, int width, int height, bool eightBit) {
    std::vector<float> buf(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(buf.size() * sizeof(float)),
                      buf.data());
    reference::RefImage r = reference::RefImage::make(width, height);
    for (std::size_t i = 0; i < r.pixels.size(); ++i) {
        for (int k = 0; k < 4; ++k) {
            const double v = buf[i * 4 + static_cast<std::size_t>(k)];
            r.pixels[i][k] = eightBit ? std::round(v * 255.0) / 255.0 : v;
        }
    }
    return r;
}

} // namespace

AccuracyRunner::AccuracyRunner(const runtime::Registries& registries,
                               const reference::ReferenceRegistry& references, format::SearchPaths paths,
                               RunSettings settings)
    : registries_(registries), references_(references), paths_(std::move(paths)), settings_(settings),
      query_(gpu::createQuery(GL_TIME_ELAPSED)) {}

AccuracyRunner::~AccuracyRunner() = default;

void AccuracyRunner::setInputs(const std::vector<AccuracyInput>& inputs) {
    inputs_.clear();
    for (const AccuracyInput& in : inputs) {
        Uploaded u;
        u.input = &in;
        u.texture = gpu::uploadImage(in.image);
        u.ref = reference::fromImage(in.image);
        // Integer files hold k / 255 (k / 65535) exactly; their float samples are only the nearest floats.
        if (!image::isFloat(in.image.type)) {
            const double scale = in.image.type == image::PixelType::U8 ? 255.0 : 65535.0;
            for (reference::Rgba& p : u.ref.pixels) {
                for (double& v : p) {
                    v = std::round(v * scale) / scale;
                }
            }
        }
        inputs_.push_back(std::move(u));
    }
}

bool AccuracyRunner::runEffect(const std::string& effect, const std::string& chainFile,
                               format::TextureFormat format, std::vector<RunRecord>& out,
                               Diagnostics& diags) {
    std::optional<runtime::LoadedChain> chain =
        runtime::loadChains({chainFile}, paths_, registries_, {}, diags);
    if (!chain) {
        return false;
    }
    for (runtime::LoadedPass& p : chain->passes) {
        p.format = format;
    }
    ChainReference reference(references_, registries_, settings_.time.seed);
    if (const std::vector<std::string> missing = reference.missingReferences(*chain); !missing.empty()) {
        std::string list;
        for (const std::string& m : missing) {
            list += (list.empty() ? "" : ", ") + m;
        }
        diags.error("PPR020", SourceLocation{chainFile, 0, 0},
                    "no float64 reference for " + list + ": the accuracy report cannot measure " + effect);
        return false;
    }
    const int passCount = static_cast<int>(chain->passes.size());
    std::unique_ptr<runtime::ChainInstance> inst =
        runtime::ChainInstance::create(std::move(*chain), registries_, paths_, settings_.time.seed, diags);
    if (!inst) {
        return false;
    }
    const int channels = format::hasAlpha(format) ? 4 : 3;
    for (Uploaded& u : inputs_) {
        const image::Image& img = u.input->image;
        plan::PlanOptions po;
        po.outputType = image::PixelType::U8; // the 8-bit sRGB file a PNG gets
        po.outputSpace = plan::Space::Srgb;
        po.fuse = settings_.fuse;
        if (!inst->prepare(img.width, img.height, img.encoding, po, diags)) {
            return false;
        }
        const plan::ChainPlan& plan = inst->plan();
        int workingStep = plan.outputStep;
        if (workingStep >= 0 &&
            plan.steps[static_cast<std::size_t>(workingStep)].kind == plan::StepKind::Egress) {
            workingStep = plan.steps[static_cast<std::size_t>(workingStep)].source;
        }
        // The first frame gives the pixels: the last pass's target as it is written, and the 8-bit output.
        const bool eightBit =
            workingStep >= 0 &&
            !format::isFloatFormat(plan.steps[static_cast<std::size_t>(workingStep)].format);
        reference::RefImage gpuWorking;
        std::map<int, reference::RefImage> ingested; // the input as the passes got it in the working space
        inst->setStepObserver([&](std::size_t step, GLuint texture, int w, int h) {
            const plan::Step& st = plan.steps[step];
            if (st.kind == plan::StepKind::Ingest) {
                ingested[static_cast<int>(step)] =
                    readTexture(texture, w, h, !format::isFloatFormat(st.format));
            }
            if (static_cast<int>(step) == workingStep) {
                gpuWorking = readTexture(texture, w, h, eightBit);
            }
        });
        std::optional<image::Image> gpu8 =
            inst->run(u.texture.get(), settings_.time, 4, image::PixelType::U8, image::Encoding::Srgb, diags);
        inst->setStepObserver(nullptr);
        if (!gpu8) {
            return false;
        }
        if (workingStep < 0) {
            gpuWorking = u.ref;
        }
        // The passes' values now hold this frame's class updates: the reference runs with exactly those.
        std::optional<ChainReferenceResult> ref = reference.run(inst->chain(), plan, u.ref, diags, ingested);
        if (!ref) {
            return false;
        }
        RunRecord rec;
        rec.effect = effect;
        rec.format = format;
        rec.input = u.input->name;
        rec.inputType = inputTypeName(img);
        rec.width = img.width;
        rec.height = img.height;
        rec.passes = passCount;
        rec.steps = static_cast<int>(plan.steps.size());
        rec.error = workingError(gpuWorking, ref->working, channels, relativeThreshold(format));
        rec.error.lsb8 = lsbError8(reference::fromImage(*gpu8), ref->output, channels);

        for (int i = 1; i < settings_.warmup; ++i) {
            inst->render(u.texture.get(), settings_.time, diags);
        }
        std::vector<double> wall;
        std::vector<double> gpuTimes;
        for (int i = 0; i < settings_.reps; ++i) {
            glFinish();
            const auto start = std::chrono::steady_clock::now();
            glBeginQuery(GL_TIME_ELAPSED, query_.get());
            const GLuint result = inst->render(u.texture.get(), settings_.time, diags);
            glEndQuery(GL_TIME_ELAPSED);
            glFinish();
            const auto end = std::chrono::steady_clock::now();
            if (result == 0) {
                return false;
            }
            GLuint64 ns = 0;
            glGetQueryObjectui64v(query_.get(), GL_QUERY_RESULT, &ns);
            wall.push_back(std::chrono::duration<double, std::milli>(end - start).count());
            gpuTimes.push_back(static_cast<double>(ns) * 1e-6);
        }
        rec.wallMs = median(wall);
        rec.gpuMs = median(gpuTimes);
        rec.reps = settings_.reps;
        out.push_back(std::move(rec));
    }
    return true;
}

} // namespace ppfx::accuracy
