#include "format/SearchPaths.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace ppfx::format {

SearchPaths SearchPaths::forDataDir(const std::string& dataDir) {
    SearchPaths p;
    p.materialRoots = {(fs::path(dataDir) / "materials").string(), dataDir};
    p.shaderRoots = {(fs::path(dataDir) / "shaders").string(), dataDir};
    p.textureRoots = {(fs::path(dataDir) / "materials").string(), dataDir};
    return p;
}

SearchPaths SearchPaths::defaults() {
    SearchPaths p;
    if (const char* env = std::getenv("PPFX_DATA_DIR"); env != nullptr && *env != '\0') {
        p.append(forDataDir(env));
    }
#ifdef PPFX_SOURCE_DATA_DIR
    p.append(forDataDir(PPFX_SOURCE_DATA_DIR));
#endif
    return p;
}

void SearchPaths::append(const SearchPaths& other) {
    materialRoots.insert(materialRoots.end(), other.materialRoots.begin(), other.materialRoots.end());
    shaderRoots.insert(shaderRoots.end(), other.shaderRoots.begin(), other.shaderRoots.end());
    textureRoots.insert(textureRoots.end(), other.textureRoots.begin(), other.textureRoots.end());
}

std::optional<std::string> resolveFile(const std::string& ref, const std::string& baseDir,
                                       const std::vector<std::string>& roots) {
    if (ref.empty()) {
        return std::nullopt;
    }
    std::error_code ec;
    auto accept = [&](const fs::path& candidate) -> std::optional<std::string> {
        if (fs::is_regular_file(candidate, ec)) {
            return candidate.lexically_normal().string();
        }
        return std::nullopt;
    };
    const fs::path r(ref);
    if (r.is_absolute()) {
        return accept(r);
    }
    if (auto hit = accept(fs::path(baseDir) / r)) {
        return hit;
    }
    for (const std::string& root : roots) {
        if (auto hit = accept(fs::path(root) / r)) {
            return hit;
        }
    }
    return std::nullopt;
}

std::vector<std::string> searchedPlaces(const std::string& ref, const std::string& baseDir,
                                        const std::vector<std::string>& roots) {
    std::vector<std::string> places;
    auto add = [&places](const fs::path& p) {
        std::string s = p.lexically_normal().string();
        if (std::find(places.begin(), places.end(), s) == places.end()) {
            places.push_back(std::move(s));
        }
    };
    const fs::path r(ref);
    if (r.is_absolute()) {
        add(r);
        return places;
    }
    add(fs::path(baseDir) / r);
    for (const std::string& root : roots) {
        add(fs::path(root) / r);
    }
    return places;
}

void noteSearchedPlaces(Diagnostic& d, const std::string& ref, const std::string& baseDir,
                        const std::vector<std::string>& roots) {
    for (const std::string& place : searchedPlaces(ref, baseDir, roots)) {
        d.notes.push_back(Diagnostic{Severity::Note, "", {}, "looked for " + place, {}});
    }
}

void checkDataDirs(const std::vector<std::string>& dataDirs, Diagnostics& diags) {
    std::error_code ec;
    for (const std::string& d : dataDirs) {
        if (!fs::is_directory(d, ec)) {
            diags.warning("PPR015", SourceLocation{"--data-dir", 0, 0},
                          "'" + d + "' is not a folder; nothing will be found there");
        }
    }
    if (const char* env = std::getenv("PPFX_DATA_DIR"); env != nullptr && *env != '\0') {
        if (!fs::is_directory(env, ec)) {
            diags.warning("PPR015", SourceLocation{"PPFX_DATA_DIR", 0, 0},
                          std::string("'") + env + "' is not a folder; nothing will be found there");
        }
    }
}

std::string parentDir(const std::string& path) {
    fs::path p = fs::path(path).parent_path();
    return p.empty() ? std::string(".") : p.string();
}

} // namespace ppfx::format
