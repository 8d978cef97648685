#include "cli/Support.h"

#include "classes/Builtins.h"
#include "effects/DeferredClasses.h"
#include "gpu/MemoryBudget.h"

#include <iostream>

namespace ppfx::cli {

void addCommonOptions(CLI::App& cmd, CommonOptions& o) {
    cmd.add_option("--data-dir", o.dataDirs,
                   "extra data folder holding materials/ and shaders/ (searched before the built-in one)");
    cmd.add_option("--egl", o.egl,
                   "EGL platform: auto (a GPU device if present, else surfaceless), surfaceless, device")
        ->check(CLI::IsMember({"auto", "surfaceless", "device"}));
    cmd.add_option_function<std::string>(
           "--max-gpu-memory",
           [&o](const std::string& v) { o.maxGpuMemory = gpu::parseByteSize(v).value_or(0); },
           "the most memory a chain's render targets may take, e.g. 512M, 4G (default: what the driver "
           "reports, "
           "3/4 of the available memory on a software rasterizer)")
        ->check(CLI::Validator(
            [](std::string& v) {
                return gpu::parseByteSize(v) ? std::string() : "expected a size such as 512M or 4G, got " + v;
            },
            "SIZE"));
}

format::SearchPaths searchPaths(const CommonOptions& o, Diagnostics& diags) {
    format::checkDataDirs(o.dataDirs, diags);
    format::SearchPaths p;
    for (const std::string& d : o.dataDirs) {
        p.append(format::SearchPaths::forDataDir(d));
    }
    p.append(format::SearchPaths::defaults());
    return p;
}

runtime::Registries builtinRegistries() {
    runtime::Registries r;
    effects::registerBuiltins(r);
    deferred::registerDeferredClasses(r);
    return r;
}

void printDiagnostics(const Diagnostics& d) {
    std::cerr << formatDiagnostics(d);
}

std::unique_ptr<gpu::EglContext> makeContext(const CommonOptions& o, Diagnostics& diags) {
    gpu::ContextOptions co;
    bool ok = false;
    co.platform = gpu::eglPlatformFromName(o.egl, ok);
    return gpu::EglContext::create(co, diags);
}

std::vector<runtime::ParamOverride> parseOverrides(const std::vector<std::string>& sets, Diagnostics& diags) {
    std::vector<runtime::ParamOverride> out;
    for (const std::string& s : sets) {
        runtime::ParamOverride po;
        std::string problem;
        if (runtime::parseOverride(s, po, problem)) {
            out.push_back(po);
        } else {
            diags.error("PPR007", SourceLocation{"--set", 0, 0}, problem);
        }
    }
    return out;
}

} // namespace ppfx::cli
