// ppfx check FILE...: validates chains and materials and prints every problem at once, gcc-style. Shaders are
// compiled and linked on the GPU when a context can be had (compile errors, the driver's warnings, the
// parameter and uniform types); without one the command says so and checks what it can without.
#include "accuracy/PrecisionAdvice.h"
#include "cli/Support.h"
#include "effects/DeferredClasses.h"
#include "format/MaterialParser.h"
#include "runtime/ChainInstance.h"
#include "runtime/ChainLoader.h"
#include "runtime/UniformCoverage.h"
#include "shader/ShaderSource.h"
#include "shader/UniformScan.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace ppfx::cli {

namespace {

struct CheckOptions {
    std::vector<std::string> files;
    bool compile = false;   // a GPU is required
    bool noCompile = false; // never compile
    bool noPrecision = false;
};

void preprocessMaterialShaders(const format::MaterialDef& m, const format::SearchPaths& paths,
                               Diagnostics& diags) {
    shader::preprocessShader(m.shader.fragment, shader::Stage::Fragment, m.shader.defines, paths, diags,
                             m.shader.location);
    if (!m.shader.vertex.empty()) {
        shader::preprocessShader(m.shader.vertex, shader::Stage::Vertex, m.shader.defines, paths, diags,
                                 m.shader.location);
    }
}

// The special class a material checked alone is meant for: the one whose GPU hook binds a sampler that the
// shader declares and the material does not give (EndHDR's Bloom). Without it the material cannot run; with
// it, it is checked as that class's pass.
const runtime::PassClassInfo* classBindingMissingSamplers(const format::MaterialDef& m,
                                                          const runtime::Registries& registries,
                                                          const format::SearchPaths& paths) {
    Diagnostics quiet;
    const auto fragment =
        shader::preprocessShader(m.shader.fragment, shader::Stage::Fragment, m.shader.defines, paths, quiet);
    if (!fragment) {
        return nullptr;
    }
    for (const shader::UniformDecl& u : shader::declaredUniforms(*fragment)) {
        if (u.type.rfind("sampler", 0) != 0 || m.find(u.name) != nullptr) {
            continue;
        }
        for (const std::string& name : registries.classes.names()) {
            const runtime::PassClassInfo* info = registries.classes.find(name);
            const std::unique_ptr<runtime::PassGpuHook> hook = info->gpu ? info->gpu() : nullptr;
            const std::vector<std::string> provided =
                hook ? hook->providedTextures() : std::vector<std::string>{};
            if (std::find(provided.begin(), provided.end(), u.name) != provided.end()) {
                return info;
            }
        }
    }
    return nullptr;
}

// A material checked alone runs as a one-pass chain (of the class it is meant for, if any), so it is
// compiled and its textures are made exactly as in a chain.
runtime::LoadedChain materialAsChain(std::shared_ptr<const format::MaterialDef> m,
                                     const runtime::PassClassInfo* cls) {
    runtime::LoadedChain c;
    if (cls != nullptr) {
        runtime::LoadedController lc;
        lc.className = cls->name;
        lc.info = cls;
        lc.passCount = 1;
        lc.pass = 0;
        c.controllers.push_back(std::move(lc));
    }
    runtime::LoadedPass p;
    p.def.className = cls != nullptr ? cls->name : std::string();
    p.def.materialRef = m->path;
    p.def.materialPath = m->path;
    p.def.location = SourceLocation{m->path, 0, 0};
    p.chainPath = m->path;
    p.params = runtime::ParameterBlock::fromMaterial(*m);
    p.material = std::move(m);
    c.passes.push_back(std::move(p));
    return c;
}

// The context for compiling: required with --compile (its failure is the command's), else asked for quietly
// and its absence reported as one warning that says what went unchecked.
std::unique_ptr<gpu::EglContext> compileContext(const CheckOptions& o, const CommonOptions& common,
                                                Diagnostics& diags) {
    if (o.noCompile) {
        return nullptr;
    }
    if (o.compile) {
        return makeContext(common, diags);
    }
    Diagnostics why;
    std::unique_ptr<gpu::EglContext> context = makeContext(common, why);
    if (!context) {
        Diagnostic& d = diags.warning(
            "PPR016", SourceLocation{"check", 0, 0},
            "no OpenGL 4.5 context, so the shaders were preprocessed but not compiled: their compile errors, "
            "the driver's warnings and the types of parameters against uniforms were not checked (--compile "
            "makes this an error, --no-compile skips compiling)");
        for (const Diagnostic& w : why.all()) {
            d.notes.push_back(Diagnostic{Severity::Note, "", {}, w.code + ": " + w.message, {}});
        }
    }
    return context;
}

void checkChain(const std::string& file, const CheckOptions& o, const format::SearchPaths& paths,
                const runtime::Registries& registries, const accuracy::PrecisionAdvisor& advisor,
                gpu::EglContext* context, Diagnostics& diags) {
    std::optional<runtime::LoadedChain> chain = runtime::loadChains({file}, paths, registries, {}, diags);
    if (!chain) {
        return;
    }
    if (!o.noPrecision) {
        advisor.advise(*chain, diags);
    }
    runtime::checkUniformCoverage(*chain, paths, diags);
    if (context != nullptr) {
        runtime::ChainInstance::create(std::move(*chain), registries, paths, 0, diags);
        return;
    }
    std::vector<const format::MaterialDef*> seen;
    for (const runtime::LoadedPass& p : chain->passes) {
        if (std::find(seen.begin(), seen.end(), p.material.get()) == seen.end()) {
            seen.push_back(p.material.get());
            preprocessMaterialShaders(*p.material, paths, diags);
        }
    }
}

void checkMaterial(const std::string& file, const format::SearchPaths& paths,
                   const runtime::Registries& registries, gpu::EglContext* context, Diagnostics& diags) {
    std::optional<format::MaterialDef> m = format::parseMaterialFile(file, paths, diags);
    if (!m) {
        return;
    }
    runtime::LoadedChain chain = materialAsChain(std::make_shared<const format::MaterialDef>(*m),
                                                 classBindingMissingSamplers(*m, registries, paths));
    runtime::checkUniformCoverage(chain, paths, diags);
    if (context != nullptr) {
        runtime::ChainInstance::create(std::move(chain), registries, paths, 0, diags);
    } else {
        preprocessMaterialShaders(*m, paths, diags);
    }
}

int runCheck(const CheckOptions& o, const CommonOptions& common) {
    Diagnostics diags;
    const format::SearchPaths paths = searchPaths(common, diags);
    const runtime::Registries registries = builtinRegistries();
    reference::ReferenceRegistry references;
    reference::registerBuiltinReferences(references);
    deferred::registerDeferredReferences(references);
    const accuracy::PrecisionAdvisor advisor(references, registries);
    std::unique_ptr<gpu::EglContext> context = compileContext(o, common, diags);
    if (o.compile && !context) {
        printDiagnostics(diags);
        return kExitNoGpu;
    }
    for (const std::string& file : o.files) {
        const std::string ext = std::filesystem::path(file).extension().string();
        if (ext == ".pp" || ext == ".PP") {
            checkChain(file, o, paths, registries, advisor, context.get(), diags);
        } else if (ext == ".mat") {
            checkMaterial(file, paths, registries, context.get(), diags);
        } else {
            diags.error("PPR009", SourceLocation{file, 0, 0}, "not a chain (.pp) or material (.mat) file");
        }
    }
    printDiagnostics(diags);
    std::cerr << diags.errorCount() << " error(s), " << diags.warningCount() << " warning(s)\n";
    return diags.hasErrors() ? kExitErrors : kExitOk;
}

} // namespace

Command addCheckCommand(CLI::App& root, CommonOptions& common) {
    auto opts = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        root.add_subcommand("check", "validate .pp chains and .mat materials (exit 0 clean, 1 errors)");
    cmd->add_option("files", opts->files, "chain (.pp) and material (.mat) files")->required();
    CLI::Option* noCompile = cmd->add_flag(
        "--no-compile", opts->noCompile,
        "do not compile the shaders (by default they are compiled and linked when a GL context can be had)");
    cmd->add_flag("--compile", opts->compile,
                  "require compiling: no GL context is an error (exit 3) instead of a warning")
        ->excludes(noCompile);
    cmd->add_flag("--no-precision", opts->noPrecision,
                  "skip the precision advice (PPC030: 8-bit intermediates whose steps later passes amplify)");
    addCommonOptions(*cmd, common);
    return {cmd, [opts, &common] { return runCheck(*opts, common); }};
}

} // namespace ppfx::cli
