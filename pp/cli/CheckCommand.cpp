// ppfx check FILE...: validates chains and materials and prints every problem at once, gcc-style.
#include "accuracy/PrecisionAdvice.h"
#include "cli/Support.h"
#include "effects/DeferredClasses.h"
#include "format/MaterialParser.h"
#include "runtime/ChainInstance.h"
#include "runtime/ChainLoader.h"
#include "shader/ShaderSource.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace ppfx::cli {

namespace {

struct CheckOptions {
    std::vector<std::string> files;
    bool compile = false;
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

int runCheck(const CheckOptions& o, const CommonOptions& common) {
    const format::SearchPaths paths = searchPaths(common);
    const runtime::Registries registries = builtinRegistries();
    Diagnostics diags;
    reference::ReferenceRegistry references;
    reference::registerBuiltinReferences(references);
    deferred::registerDeferredReferences(references);
    const accuracy::PrecisionAdvisor advisor(references, registries);
    std::unique_ptr<gpu::EglContext> context;
    if (o.compile) {
        context = makeContext(common, diags);
        if (!context) {
            printDiagnostics(diags);
            return kExitNoGpu;
        }
    }
    for (const std::string& file : o.files) {
        const std::string ext = std::filesystem::path(file).extension().string();
        if (ext == ".pp" || ext == ".PP") {
            std::optional<runtime::LoadedChain> chain =
                runtime::loadChains({file}, paths, registries, {}, diags);
            if (!chain) {
                continue;
            }
            if (!o.noPrecision) {
                advisor.advise(*chain, diags);
            }
            if (context) {
                runtime::ChainInstance::create(std::move(*chain), registries, paths, 0, diags);
            } else {
                std::vector<const format::MaterialDef*> seen;
                for (const runtime::LoadedPass& p : chain->passes) {
                    if (std::find(seen.begin(), seen.end(), p.material.get()) == seen.end()) {
                        seen.push_back(p.material.get());
                        preprocessMaterialShaders(*p.material, paths, diags);
                    }
                }
            }
        } else if (ext == ".mat") {
            if (std::optional<format::MaterialDef> m = format::parseMaterialFile(file, paths, diags)) {
                preprocessMaterialShaders(*m, paths, diags);
            }
        } else {
            diags.error("PPR009", SourceLocation{file, 0, 0}, "not a chain (.pp) or material (.mat) file");
        }
    }
    printDiagnostics(diags);
    if (diags.errorCount() > 0 || diags.warningCount() > 0) {
        std::cerr << diags.errorCount() << " error(s), " << diags.warningCount() << " warning(s)\n";
    }
    return diags.hasErrors() ? kExitErrors : kExitOk;
}

} // namespace

Command addCheckCommand(CLI::App& root, CommonOptions& common) {
    auto opts = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        root.add_subcommand("check", "validate .pp chains and .mat materials (exit 0 clean, 1 errors)");
    cmd->add_option("files", opts->files, "chain (.pp) and material (.mat) files")->required();
    cmd->add_flag("--compile", opts->compile, "also compile and link every shader on the GPU");
    cmd->add_flag("--no-precision", opts->noPrecision,
                  "skip the precision advice (PPC030: 8-bit intermediates whose steps later passes amplify)");
    addCommonOptions(*cmd, common);
    return {cmd, [opts, &common] { return runCheck(*opts, common); }};
}

} // namespace ppfx::cli
