// Where file references in .pp and .mat files are looked up: first beside the referencing file, then in the
// configured roots in order (the repository's materials/ and shaders/ by default; --data-dir and
// PPFX_DATA_DIR add more). One explicit object, passed to the parsers: no global search state.
#pragma once

#include "base/Diagnostic.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::format {

struct SearchPaths {
    std::vector<std::string> materialRoots; // for Pass/@Material
    std::vector<std::string> shaderRoots;   // for shader files and #include
    std::vector<std::string> textureRoots;  // for Texture parameter files

    // The roots of one data folder (holding materials/, shaders/): dataDir/materials, dataDir/shaders,
    // dataDir.
    static SearchPaths forDataDir(const std::string& dataDir);
    // The roots of the built-in data (PPFX_DATA_DIR environment variable if set, else the source tree).
    static SearchPaths defaults();
    void append(const SearchPaths& other);
};

// Resolves ref against baseDir (the folder of the referencing file), then each root. Absolute refs are taken
// as they are. Returns the normalized path of the first existing regular file.
std::optional<std::string> resolveFile(const std::string& ref, const std::string& baseDir,
                                       const std::vector<std::string>& roots);

// The places resolveFile tried for ref, in order: ref itself when absolute, else baseDir/ref and root/ref for
// each root (each folder once).
std::vector<std::string> searchedPlaces(const std::string& ref, const std::string& baseDir,
                                        const std::vector<std::string>& roots);

// Adds to a "not found" diagnostic one note per place tried, in order, so the author sees which folders
// were searched (and which --data-dir was missing from them).
void noteSearchedPlaces(Diagnostic& d, const std::string& ref, const std::string& baseDir,
                        const std::vector<std::string>& roots);

// Warning PPR015 for every data folder that is not a folder: a --data-dir (reported as option) or
// PPFX_DATA_DIR. Their roots stay in the search (a folder made later is found), but a typo no longer
// passes in silence.
void checkDataDirs(const std::vector<std::string>& dataDirs, Diagnostics& diags);

// The folder holding a file path ("." when none).
std::string parentDir(const std::string& path);

} // namespace ppfx::format
