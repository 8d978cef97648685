// ppfx explain CHAIN.pp [--size WxH] [--json]: the resolved chain, step by step: material, shader, defines,
// target size and format, bound inputs, and the parameter values after kernels and TargetDimension are
// filled.
#include "cli/SizeOption.h"
#include "cli/Support.h"
#include "gpu/ImageTransfer.h"
#include "image/ImageFile.h"
#include "image/NonFinite.h"
#include "runtime/ChainInstance.h"
#include "runtime/ChainLoader.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace ppfx::cli {

namespace {

struct ExplainOptions {
    std::vector<std::string> chains;
    std::string size = "1920x1080";
    std::vector<std::string> sets;
    bool json = false;
    bool noGpu = false;
    double time = 0.0;
    std::string inputSpace = "srgb";
    std::string input;        // an image to run on instead of a black one
    bool checkFinite = false; // find the first step that writes NaN or Inf
    bool noFuse = false;      // every pass in its own program
};

// The first non-finite value a step wrote, for --check-finite.
struct FiniteCheck {
    bool ran = false;
    long long step = -1; // -1: every step's output was finite
    int x = -1;          // top-left origin, as in files
    int y = -1;
    std::array<float, 4> value{};
    std::uint64_t inputNonFinite = 0;
};

std::string numbers(const std::vector<double>& v) {
    std::string s;
    for (double d : v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", d);
        s += (s.empty() ? "" : " ") + std::string(buf);
    }
    return s;
}

const char* targetName(const plan::Step& s) {
    switch (s.targetType) {
    case plan::TargetType::U8:
        return "RGBA8 (output)";
    case plan::TargetType::U16:
        return "RGBA16 (output)";
    case plan::TargetType::F16:
        return "RGBA16F (output)";
    case plan::TargetType::F32:
        return "RGBA32F (output)";
    case plan::TargetType::Chain:
        break;
    }
    return format::textureFormatName(s.format);
}

// The target memory of the plan if every step had its own target (what liveness-based reuse saves).
double unpooledMiB(const plan::ChainPlan& p) {
    double bytes = 0.0;
    for (const plan::Step& st : p.steps) {
        plan::ChainPlan one;
        one.slots.push_back(plan::Slot{st.width, st.height, st.format, st.targetType, false});
        bytes += static_cast<double>(one.targetBytes());
    }
    return bytes / 1048576.0;
}

// What the runtime does to the values the step writes (shaders/common/output.glsl).
std::string outputRuleText(const plan::Step& s, bool wrapped) {
    if (!wrapped) {
        return "not applied (the shader has not exactly one vec4 output)";
    }
    if (s.outputLimit > 0.0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "clamp to +-%.9g, NaN kept", s.outputLimit);
        return buf;
    }
    if (s.ditherAmplitude > 0.0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "dither +-%.2f of an 8-bit step", s.ditherAmplitude / 2.0);
        return buf;
    }
    return "none";
}

std::string stepRef(int step) {
    return step < 0 ? "input image" : "step " + std::to_string(step);
}

int runExplain(const ExplainOptions& o, const CommonOptions& common) {
    Diagnostics diags;
    const std::optional<ImageSize> size = readSizeOption(o.size, diags);
    if (!size) {
        printDiagnostics(diags);
        return kExitErrors;
    }
    int w = size->width;
    int h = size->height;
    std::vector<runtime::ParamOverride> overrides = parseOverrides(o.sets, diags);
    const format::SearchPaths paths = searchPaths(common, diags);
    const runtime::Registries registries = builtinRegistries();
    std::optional<runtime::LoadedChain> chain =
        runtime::loadChains(o.chains, paths, registries, overrides, diags);
    if (!chain || diags.hasErrors()) {
        printDiagnostics(diags);
        return kExitErrors;
    }
    std::optional<image::Image> inputImage;
    if (!o.input.empty()) {
        inputImage = image::readImage(o.input, diags);
        if (!inputImage) {
            printDiagnostics(diags);
            return kExitErrors;
        }
        w = inputImage->width;
        h = inputImage->height;
    }
    FiniteCheck check;
    const image::Encoding enc = inputImage                 ? inputImage->encoding
                                : o.inputSpace == "linear" ? image::Encoding::Linear
                                                           : image::Encoding::Srgb;
    plan::PlanOptions po;
    po.outputSpace = enc == image::Encoding::Srgb ? plan::Space::Srgb : plan::Space::Linear;
    po.outputType = enc == image::Encoding::Srgb ? image::PixelType::U8 : image::PixelType::F16;
    // --check-finite names the pass that first writes a non-finite value: every pass needs its own target.
    po.fuse = !o.noFuse && !o.checkFinite;
    po.maxTargetBytes = common.maxGpuMemory;

    std::unique_ptr<gpu::EglContext> context;
    std::unique_ptr<runtime::ChainInstance> inst;
    plan::ChainPlan thePlan;
    std::vector<runtime::PassReport> reports;
    bool gpuUsed = false;
    if (!o.noGpu) {
        context = makeContext(common, diags);
        if (!context) {
            printDiagnostics(diags);
            return kExitNoGpu;
        }
        inst = runtime::ChainInstance::create(*chain, registries, paths, 0, diags);
        if (!inst || !inst->prepare(w, h, enc, po, diags)) {
            printDiagnostics(diags);
            return kExitErrors;
        }
        image::Image source =
            inputImage
                ? *inputImage
                : image::Image::allocate(
                      w, h, 4, enc == image::Encoding::Srgb ? image::PixelType::U8 : image::PixelType::F16,
                      enc);
        gpu::TextureHandle tex = gpu::uploadImage(source);
        runtime::FrameTime ft;
        ft.time = o.time;
        if (o.checkFinite) {
            check.ran = true;
            check.inputNonFinite = image::scanNonFinite(source).pixels;
            inst->setStepObserver([&](std::size_t step, GLuint texture, int tw, int th) {
                if (check.step >= 0) {
                    return;
                }
                std::vector<float> px(static_cast<std::size_t>(tw) * th * 4);
                glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT,
                                  static_cast<GLsizei>(px.size() * sizeof(float)), px.data());
                for (int yy = 0; yy < th && check.step < 0; ++yy) {
                    for (int xx = 0; xx < tw; ++xx) {
                        const float* v = &px[(static_cast<std::size_t>(yy) * tw + xx) * 4];
                        if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
                            !std::isfinite(v[3])) {
                            check.step = static_cast<long long>(step);
                            check.x = xx;
                            check.y = th - 1 - yy;
                            check.value = {v[0], v[1], v[2], v[3]};
                            break;
                        }
                    }
                }
            });
        }
        inst->render(tex.get(), ft, diags);
        thePlan = inst->plan();
        reports = inst->reports();
        gpuUsed = true;
    } else {
        std::optional<plan::ChainPlan> p = plan::planChain(*chain, w, h, enc, po, diags);
        if (!p) {
            printDiagnostics(diags);
            return kExitErrors;
        }
        thePlan = *p;
    }
    const runtime::LoadedChain& lc = inst ? inst->chain() : *chain;

    nlohmann::json j;
    j["chains"] = o.chains;
    j["input"] = {{"width", w}, {"height", h}, {"space", plan::spaceName(thePlan.inputSpace)}};
    j["output"] = {
        {"width", thePlan.outputWidth}, {"height", thePlan.outputHeight}, {"step", thePlan.outputStep}};
    j["gpu"] = gpuUsed ? nlohmann::json(context->renderer()) : nlohmann::json(nullptr);
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t i = 0; i < thePlan.steps.size(); ++i) {
        const plan::Step& s = thePlan.steps[i];
        nlohmann::json js;
        js["index"] = i;
        js["kind"] = plan::stepKindName(s.kind);
        js["target"] = {{"width", s.width},
                        {"height", s.height},
                        {"format", targetName(s)},
                        {"slot", s.slot},
                        {"texture", s.rectOutput ? "rectangle" : "2d"}};
        js["space"] = plan::spaceName(s.space);
        const bool wrapped = s.kind != plan::StepKind::Pass || !gpuUsed ||
                             reports[static_cast<std::size_t>(s.pass)].outputRule;
        js["output_rule"] = outputRuleText(s, wrapped);
        if (s.kind != plan::StepKind::Pass) {
            js["from"] = stepRef(s.source);
            js["conversion"] = std::string(plan::spaceName(s.fromSpace)) + " -> " + plan::spaceName(s.space);
        } else {
            // One entry per pass the step runs: the first in the step itself, the ones fused after it under
            // "fused" (the same program, their values never stored in a target).
            auto passJson = [&](int passIndex, int from) {
                nlohmann::json pj;
                const runtime::LoadedPass& p = lc.passes[static_cast<std::size_t>(passIndex)];
                pj["pass"] = passIndex;
                pj["name"] = p.name();
                pj["chain"] = p.chainPath;
                pj["material"] = p.def.materialPath;
                pj["class"] = p.def.className;
                pj["fragment_shader"] = p.material->shader.fragment;
                pj["vertex_shader"] =
                    p.material->shader.vertex.empty() ? "built-in" : p.material->shader.vertex;
                nlohmann::json defs = nlohmann::json::object();
                for (const auto& [k, v] : p.material->shader.defines) {
                    defs[k] = v;
                }
                pj["defines"] = defs;
                const bool first = passIndex == s.pass;
                pj["scale"] = first ? std::vector<double>{s.scaleX, s.scaleY} : std::vector<double>{1.0, 1.0};
                nlohmann::json inputs = nlohmann::json::object();
                nlohmann::json params = nlohmann::json::object();
                if (gpuUsed) {
                    const runtime::PassReport& r = reports[static_cast<std::size_t>(passIndex)];
                    for (const auto& [k, v] : r.textures) {
                        inputs[k] = v;
                    }
                    for (const auto& [k, v] : r.uniforms) {
                        params[k] = v;
                    }
                    // Declared values the shader has no uniform for (PixelKernel feeds TexelKernel, for one).
                    nlohmann::json unused = nlohmann::json::object();
                    for (const auto& [k, v] : p.params.all()) {
                        if (v.type != format::ParamType::Texture && !params.contains(k)) {
                            unused[k] = v.values;
                        }
                    }
                    pj["unused_parameters"] = unused;
                    if (!r.leftOut.empty()) {
                        pj["left_out"] = r.leftOut;
                    }
                    pj["sampler"] = {{"SourceColor", r.sourceRect ? "sampler2DRect" : "sampler2D"},
                                     {"SceneColor", r.sceneRect ? "sampler2DRect" : "sampler2D"}};
                } else {
                    inputs["SourceColor"] =
                        first ? stepRef(s.source) : "pass " + std::to_string(from) + " in the same program";
                    inputs["SceneColor"] = stepRef(s.scene);
                    for (const auto& [k, v] : p.params.all()) {
                        if (v.type != format::ParamType::Texture) {
                            params[k] = v.values;
                        }
                    }
                }
                pj["inputs"] = inputs;
                pj["parameters"] = params;
                return pj;
            };
            js.update(passJson(s.pass, -1));
            nlohmann::json fusedJson = nlohmann::json::array();
            int from = s.pass;
            for (const plan::FusedStage& f : s.fused) {
                nlohmann::json fj = passJson(f.pass, from);
                plan::Step stored;
                stored.format = f.format;
                stored.outputLimit = f.outputLimit;
                stored.ditherAmplitude = f.ditherAmplitude;
                fj["reads"] = "the value of pass " + std::to_string(from) + " as a " +
                              format::textureFormatName(f.format) + " target would store it (" +
                              outputRuleText(stored, true) + ")";
                fusedJson.push_back(fj);
                from = f.pass;
            }
            js["fused"] = fusedJson;
        }
        steps.push_back(js);
    }
    j["steps"] = steps;
    nlohmann::json classes = nlohmann::json::array();
    for (const runtime::LoadedController& c : lc.controllers) {
        nlohmann::json attrs = nlohmann::json::object();
        for (const auto& [k, v] : c.attributes.all()) {
            attrs[k] = v.values;
        }
        classes.push_back({{"class", c.className},
                           {"first_pass", c.firstPass},
                           {"pass_count", c.passCount},
                           {"attributes", attrs}});
    }
    j["classes"] = classes;
    j["targets"] = {{"count", thePlan.slots.size()},
                    {"bytes", thePlan.targetBytes()},
                    {"bytes_one_per_step", static_cast<std::size_t>(unpooledMiB(thePlan) * 1048576.0 + 0.5)}};
    j["unfused_steps"] = thePlan.unfusedSteps;
    nlohmann::json skippedJson = nlohmann::json::array();
    for (const plan::SkippedPass& sp : thePlan.skipped) {
        skippedJson.push_back({{"pass", sp.pass}, {"reason", sp.reason}});
    }
    j["skipped"] = skippedJson;
    // Why a per-pixel neighbour did not join the program before it (the passes that could have).
    std::vector<std::string> fusionNotes;
    if (inst) {
        const std::vector<std::string>& notes = inst->fusionNotes();
        for (std::size_t i = 1; i < notes.size() && i < lc.passes.size(); ++i) {
            if (!notes[i].empty() && po.fuse) {
                fusionNotes.push_back("pass " + std::to_string(i) + " " + lc.passes[i].name() + ": " +
                                      notes[i]);
            }
        }
    }
    j["not_fused"] = fusionNotes;
    // --check-finite: which step first wrote NaN or Inf, where, and what (the step's own output, read before
    // a later step could reuse its target).
    std::string finiteLine;
    if (check.ran) {
        nlohmann::json c{{"inputNonFinitePixels", check.inputNonFinite}};
        if (check.step < 0) {
            finiteLine = "check-finite: every step's output is finite";
            c["firstStep"] = nullptr;
        } else {
            const plan::Step& s = thePlan.steps[static_cast<std::size_t>(check.step)];
            const std::string what = s.kind == plan::StepKind::Pass
                                         ? "pass " + std::to_string(s.pass) + " (" +
                                               lc.passes[static_cast<std::size_t>(s.pass)].name() + ")"
                                         : std::string(plan::stepKindName(s.kind));
            char value[96];
            std::snprintf(value, sizeof value, "%g %g %g %g", check.value[0], check.value[1], check.value[2],
                          check.value[3]);
            finiteLine = "check-finite: step " + std::to_string(check.step) + ", " + what +
                         ", wrote the first non-finite value at " + std::to_string(check.x) + "," +
                         std::to_string(check.y) + " (from the top-left): " + value;
            c["firstStep"] = check.step;
            c["pass"] = s.kind == plan::StepKind::Pass ? nlohmann::json(s.pass) : nlohmann::json(nullptr);
            c["x"] = check.x;
            c["y"] = check.y;
        }
        if (check.inputNonFinite > 0) {
            finiteLine +=
                "\n  (the input itself has " + std::to_string(check.inputNonFinite) + " non-finite pixel(s))";
        }
        j["checkFinite"] = c;
    }
    if (o.json) {
        std::cout << j.dump(2) << "\n";
        printDiagnostics(diags);
        return kExitOk;
    }
    if (!finiteLine.empty()) {
        std::cout << finiteLine << "\n";
    }
    std::cout << "input " << w << "x" << h << " (" << plan::spaceName(thePlan.inputSpace) << ") -> output "
              << thePlan.outputWidth << "x" << thePlan.outputHeight << "\n";
    if (gpuUsed) {
        std::cout << "gpu: " << context->renderer() << " (EGL " << context->platformName() << ")\n";
    }
    for (const nlohmann::json& js : steps) {
        const auto& t = js["target"];
        std::cout << "\nstep " << js["index"].get<int>() << ": " << js["kind"].get<std::string>();
        if (js.contains("name")) {
            std::cout << " " << js["name"].get<std::string>();
            if (!js["class"].get<std::string>().empty()) {
                std::cout << " (class " << js["class"].get<std::string>() << ")";
            }
        }
        std::cout << "\n  target: " << t["width"].get<int>() << "x" << t["height"].get<int>() << " "
                  << t["format"].get<std::string>() << ", " << js["space"].get<std::string>() << ", slot "
                  << t["slot"].get<int>() << " (" << t["texture"].get<std::string>() << ")\n";
        std::cout << "  output rule: " << js["output_rule"].get<std::string>() << "\n";
        if (!js.contains("name")) {
            std::cout << "  reads: " << js["from"].get<std::string>() << ", converts "
                      << js["conversion"].get<std::string>() << "\n";
            continue;
        }
        auto printPass = [](const nlohmann::json& pj, const std::string& in) {
            if (pj.contains("left_out")) {
                std::cout << in << "left out this frame: " << pj["left_out"].get<std::string>() << "\n";
            }
            std::cout << in << "material: " << pj["material"].get<std::string>() << "\n";
            std::cout << in << "fragment shader: " << pj["fragment_shader"].get<std::string>() << "\n";
            std::cout << in << "vertex shader: " << pj["vertex_shader"].get<std::string>() << "\n";
            if (!pj["defines"].empty()) {
                std::cout << in << "defines:";
                for (const auto& [k, v] : pj["defines"].items()) {
                    std::cout << " " << k << "=" << v.get<std::string>();
                }
                std::cout << "\n";
            }
            for (const auto& [k, v] : pj["inputs"].items()) {
                std::cout << in << "input " << k << " <- " << v.get<std::string>() << "\n";
            }
            for (const auto& [k, v] : pj["parameters"].items()) {
                std::cout << in << k << " = " << numbers(v.get<std::vector<double>>()) << "\n";
            }
            if (pj.contains("unused_parameters")) {
                for (const auto& [k, v] : pj["unused_parameters"].items()) {
                    std::cout << in << k << " = " << numbers(v.get<std::vector<double>>())
                              << "  (no uniform in the shader)\n";
                }
            }
        };
        printPass(js, "  ");
        for (const nlohmann::json& fj : js["fused"]) {
            std::cout << "  + fused pass " << fj["pass"].get<int>() << " " << fj["name"].get<std::string>()
                      << ", in the same program: reads " << fj["reads"].get<std::string>() << "\n";
            printPass(fj, "      ");
        }
    }
    for (const plan::SkippedPass& sp : thePlan.skipped) {
        std::cout << "\npass " << sp.pass << " " << lc.passes[static_cast<std::size_t>(sp.pass)].name()
                  << ": left out, " << sp.reason << "\n";
    }
    for (const nlohmann::json& c : classes) {
        const int first = c["first_pass"].get<int>();
        std::cout << "\nclass " << c["class"].get<std::string>() << " on passes " << first << "-"
                  << first + c["pass_count"].get<int>() - 1 << ":";
        for (const auto& [k, v] : c["attributes"].items()) {
            std::cout << " " << k << " = " << numbers(v.get<std::vector<double>>()) << ";";
        }
        std::cout << "\n";
    }
    std::cout << "\n"
              << thePlan.slots.size() << " render target(s), "
              << static_cast<double>(thePlan.targetBytes()) / (1024.0 * 1024.0) << " MiB, for "
              << thePlan.steps.size() << " step(s)";
    if (thePlan.unfusedSteps != static_cast<int>(thePlan.steps.size())) {
        std::cout << " (" << thePlan.unfusedSteps << " without fusion)";
    }
    std::cout << "; targets are reused once their last reader ran (" << unpooledMiB(thePlan)
              << " MiB with one per step)\n";
    if (!fusionNotes.empty()) {
        std::cout << "not fused:";
        for (const std::string& n : fusionNotes) {
            std::cout << "\n  " << n;
        }
        std::cout << "\n";
    }
    printDiagnostics(diags);
    return kExitOk;
}

} // namespace

Command addExplainCommand(CLI::App& root, CommonOptions& common) {
    auto o = std::make_shared<ExplainOptions>();
    CLI::App* cmd =
        root.add_subcommand("explain", "show how a chain resolves: passes, shaders, targets, parameters");
    cmd->add_option("chains", o->chains, "chain files, one after another")->required();
    cmd->add_option("--size", o->size, "input size WIDTHxHEIGHT (default 1920x1080)");
    cmd->add_option(
        "--set", o->sets,
        "override a parameter: MATERIAL.PARAM=VALUE, PASSINDEX.PARAM=VALUE or CLASS.ATTRIBUTE=VALUE");
    cmd->add_option("--time", o->time, "clock time in seconds (for animated parameters)");
    cmd->add_option("--input-space", o->inputSpace,
                    "encoding of the input: srgb (8-bit files) or linear (EXR/HDR)")
        ->check(CLI::IsMember({"srgb", "linear"}));
    cmd->add_option("-i,--input", o->input,
                    "run on this image (its size and encoding) instead of a black one");
    cmd->add_flag("--check-finite", o->checkFinite,
                  "name the first step that writes NaN or Inf, the pixel and the value");
    cmd->add_flag("--json", o->json, "print JSON");
    cmd->add_flag("--no-fuse", o->noFuse,
                  "run every pass in its own program (no fusion of per-pixel passes)");
    cmd->add_flag("--no-gpu", o->noGpu,
                  "plan only, without a GL context (TexelKernel and samplers unresolved)");
    addCommonOptions(*cmd, common);
    return {cmd, [o, &common] { return runExplain(*o, common); }};
}

} // namespace ppfx::cli
