// One chain on one input image, as the viewer keeps it: loaded, instantiated and prepared through the same
// engine path as `ppfx apply`, watching every file it was built from (chains, materials, shaders and the
// folders of their includes). A change on disk reloads; a reload that fails keeps the last good chain running
// and holds the diagnostics for the overlay until the files are fixed. What is tuned in the window (Tuning.h)
// is applied at every load.
#pragma once

#include "base/Diagnostic.h"
#include "format/SearchPaths.h"
#include "image/Image.h"
#include "runtime/ChainInstance.h"
#include "runtime/Registries.h"
#include "viewer/Tuning.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::viewer {

class ChainSession {
public:
    ChainSession(std::vector<std::string> chainFiles, Tuning tuning, format::SearchPaths paths,
                 const runtime::Registries& registries, std::uint64_t seed);

    // Builds for an input of this size and encoding. Returns false when even the first build failed.
    bool build(int width, int height, image::Encoding encoding);
    // Polls the watched files; reloads when one changed. Returns true when a reload was attempted.
    bool reloadIfChanged();

    [[nodiscard]] runtime::ChainInstance* instance() const { return instance_.get(); }
    // The chain as the files, the overrides and the edits give it, without an instance: what a screenshot
    // plans for its file (the window's instance is planned for the screen).
    [[nodiscard]] std::optional<runtime::LoadedChain> loadTuned(Diagnostics& diags) const;
    // A `set`: kept after the others and the chain reloaded with it, as `ppfx apply --set` loads it (a class
    // attribute reaches the passes through the class's pushes). False, changing nothing, when it does not
    // load.
    bool addOverride(const runtime::ParamOverride& o, Diagnostics& diags);
    // A widget edit of one pass parameter, shown at once and kept through reloads until it is saved.
    void edit(int pass, const std::string& name, std::vector<double> values);
    void forgetEdit(const EditKey& key) { tuning_.edits.erase(key); }
    [[nodiscard]] const Tuning& tuning() const { return tuning_; }
    // The problems of the last failed (re)load; empty once a load succeeds.
    [[nodiscard]] const std::string& errors() const { return errors_; }
    [[nodiscard]] int reloads() const { return reloads_; }
    [[nodiscard]] int failedReloads() const { return failedReloads_; }
    [[nodiscard]] const std::vector<std::string>& chainFiles() const { return chainFiles_; }
    [[nodiscard]] std::vector<std::string> watchedFiles() const;

private:
    bool load(Diagnostics& diags);
    void watch(const runtime::LoadedChain& chain);

    std::vector<std::string> chainFiles_;
    Tuning tuning_;
    format::SearchPaths paths_;
    const runtime::Registries& registries_;
    std::uint64_t seed_;
    int width_ = 0;
    int height_ = 0;
    image::Encoding encoding_ = image::Encoding::Srgb;
    std::unique_ptr<runtime::ChainInstance> instance_;
    std::map<std::string, std::filesystem::file_time_type> watched_; // path -> last seen time (min = absent)
    std::string errors_;
    int reloads_ = 0;
    int failedReloads_ = 0;
};

} // namespace ppfx::viewer
