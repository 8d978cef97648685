#include "viewer/ChainSession.h"

#include "plan/ChainPlan.h"

namespace ppfx::viewer {

namespace fs = std::filesystem;

namespace {

fs::file_time_type timeOf(const std::string& path) {
    std::error_code ec;
    const fs::file_time_type t = fs::last_write_time(path, ec);
    return ec ? fs::file_time_type::min() : t;
}

} // namespace

ChainSession::ChainSession(std::vector<std::string> chainFiles, Tuning tuning, format::SearchPaths paths,
                           const runtime::Registries& registries, std::uint64_t seed)
    : chainFiles_(std::move(chainFiles)), tuning_(std::move(tuning)), paths_(std::move(paths)),
      registries_(registries), seed_(seed) {}

std::optional<runtime::LoadedChain> ChainSession::loadTuned(Diagnostics& diags) const {
    std::optional<runtime::LoadedChain> chain =
        runtime::loadChains(chainFiles_, paths_, registries_, tuning_.overrides, diags);
    if (chain) {
        Tuning edits = tuning_; // dropping edits that no longer fit is load()'s business
        edits.applyEdits(*chain);
    }
    return chain;
}

bool ChainSession::addOverride(const runtime::ParamOverride& o, Diagnostics& diags) {
    tuning_.overrides.push_back(o);
    if (chainFiles_.empty() || !load(diags)) {
        tuning_.overrides.pop_back();
        return false;
    }
    return true;
}

void ChainSession::edit(int pass, const std::string& name, std::vector<double> values) {
    if (instance_ != nullptr && static_cast<std::size_t>(pass) < instance_->chain().passes.size()) {
        instance_->chain().passes[static_cast<std::size_t>(pass)].params.setFloats(name, values);
    }
    tuning_.edits[{pass, name}] = std::move(values);
}

bool ChainSession::build(int width, int height, image::Encoding encoding) {
    width_ = width;
    height_ = height;
    encoding_ = encoding;
    Diagnostics diags;
    const bool ok = load(diags);
    errors_ = ok ? std::string() : formatDiagnostics(diags);
    return ok;
}

bool ChainSession::load(Diagnostics& diags) {
    if (chainFiles_.empty()) {
        return true; // nothing to run: the viewer shows its input
    }
    // Whatever happens, the chain files themselves stay watched, so fixing a broken one reloads.
    for (const std::string& f : chainFiles_) {
        watched_.try_emplace(f, timeOf(f));
    }
    std::optional<runtime::LoadedChain> chain =
        runtime::loadChains(chainFiles_, paths_, registries_, tuning_.overrides, diags);
    if (!chain) {
        return false;
    }
    tuning_.applyEdits(*chain);
    watch(*chain);
    std::unique_ptr<runtime::ChainInstance> inst =
        runtime::ChainInstance::create(std::move(*chain), registries_, paths_, seed_, diags);
    plan::PlanOptions po; // the viewer shows the working image; files are written by the screenshot path
    po.fuse = false;      // every pass on its own: the per-pass switches and times need it
    if (!inst || !inst->prepare(width_, height_, encoding_, po, diags)) {
        return false;
    }
    instance_ = std::move(inst);
    return true;
}

void ChainSession::watch(const runtime::LoadedChain& chain) {
    auto add = [&](const std::string& path) {
        if (!path.empty()) {
            watched_.try_emplace(path, timeOf(path));
        }
    };
    for (const runtime::LoadedPass& p : chain.passes) {
        add(p.def.materialPath);
        add(p.material->shader.fragment);
        add(p.material->shader.vertex);
        // Includes live beside the shader or in the shader roots: watch those folders' shader files.
        const fs::path shaderFolder = fs::path(p.material->shader.fragment).parent_path();
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(shaderFolder, ec)) {
            const std::string ext = e.path().extension().string();
            if (ext == ".glsl" || ext == ".frag" || ext == ".vert") {
                add(e.path().string());
            }
        }
    }
    for (const std::string& root : paths_.shaderRoots) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(fs::path(root) / "common", ec)) {
            add(e.path().string());
        }
    }
}

bool ChainSession::reloadIfChanged() {
    bool changed = false;
    for (auto& [path, seen] : watched_) {
        const fs::file_time_type now = timeOf(path);
        if (now != seen) {
            seen = now;
            changed = true;
        }
    }
    if (!changed) {
        return false;
    }
    ++reloads_;
    Diagnostics diags;
    if (load(diags)) {
        errors_.clear();
    } else {
        ++failedReloads_;
        errors_ = formatDiagnostics(diags); // the last good instance keeps running
    }
    return true;
}

std::vector<std::string> ChainSession::watchedFiles() const {
    std::vector<std::string> out;
    for (const auto& [path, t] : watched_) {
        out.push_back(path);
    }
    return out;
}

} // namespace ppfx::viewer
