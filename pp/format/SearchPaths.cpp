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

namespace {

// The candidates for ref in the order they are tried: ref itself when absolute, else baseDir/ref, then
// root/ref for each root. The one statement of the search order, for the lookup and for its error's notes.
std::vector<fs::path> candidates(const std::string& ref, const std::string& baseDir,
                                 const std::vector<std::string>& roots) {
    const fs::path r(ref);
    if (r.is_absolute()) {
        return {r};
    }
    std::vector<fs::path> out = {fs::path(baseDir) / r};
    for (const std::string& root : roots) {
        out.push_back(fs::path(root) / r);
    }
    return out;
}

} // namespace

std::optional<std::string> resolveFile(const std::string& ref, const std::string& baseDir,
                                       const std::vector<std::string>& roots) {
    if (ref.empty()) {
        return std::nullopt;
    }
    std::error_code ec;
    for (const fs::path& candidate : candidates(ref, baseDir, roots)) {
        if (fs::is_regular_file(candidate, ec)) {
            return candidate.lexically_normal().string();
        }
    }
    return std::nullopt;
}

std::vector<std::string> searchedPlaces(const std::string& ref, const std::string& baseDir,
                                        const std::vector<std::string>& roots) {
    std::vector<std::string> places;
    for (const fs::path& candidate : candidates(ref, baseDir, roots)) {
        std::string s = candidate.lexically_normal().string();
        if (std::find(places.begin(), places.end(), s) == places.end()) {
            places.push_back(std::move(s));
        }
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
