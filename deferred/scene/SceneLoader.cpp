#include "scene/SceneLoader.h"

#include "scene/GltfReport.h"
#include "scene/GltfSceneBuilder.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <tiny_gltf.h>

namespace ppfx::deferred {

namespace fs = std::filesystem;

namespace {

// KHR_mesh_quantization only allows integer attribute types, which the accessor reader converts anyway.
constexpr std::array kSupportedExtensions{"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                          "KHR_materials_ior", "KHR_mesh_quantization"};

struct ImageDecodeLog {
    std::map<int, std::string> failures;
};

// tinygltf's image callback. External files are left to OpenImageIO later (it reads EXR, HDR and 16-bit
// TIFF, and its errors name the file); only embedded images are decoded here, by tinygltf's own stb.
// Always returning true keeps one bad image from hiding every other problem of the file.
bool decodeEmbeddedImage(tinygltf::Image* image, const int index, std::string* /*err*/, std::string* /*warn*/,
                         int /*reqWidth*/, int /*reqHeight*/, const unsigned char* bytes, int size,
                         void* user) {
    if (!image->uri.empty()) {
        return true;
    }
    std::string err;
    std::string warn;
    if (!tinygltf::LoadImageData(image, index, &err, &warn, 0, 0, bytes, size, nullptr)) {
        static_cast<ImageDecodeLog*>(user)->failures[index] = err.empty() ? "unknown image format" : err;
        image->image.clear();
    }
    return true;
}

// Missing buffer files make tinygltf fail with a generic message; remembering which lookups failed lets the
// loader say which file is missing.
struct FileLookups {
    std::set<std::string> missing;
};

bool fileExistsRecorded(const std::string& path, void* user) {
    const bool exists = tinygltf::FileExists(path, nullptr);
    if (!exists) {
        static_cast<FileLookups*>(user)->missing.insert(path);
    }
    return exists;
}

std::string trimmed(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
        s.pop_back();
    }
    return s;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

void checkExtensions(const tinygltf::Model& model, GltfReport& report) {
    for (const std::string& name : model.extensionsRequired) {
        if (!isSupportedGltfExtension(name)) {
            report.error("PPD005", "extensionsRequired",
                         "extension '" + name + "' is required by the file but not supported by ppfx");
        }
    }
    for (const std::string& name : model.extensionsUsed) {
        const bool required = std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(),
                                        name) != model.extensionsRequired.end();
        if (!required && !isSupportedGltfExtension(name)) {
            report.warning("PPD006", "extensionsUsed",
                           "extension '" + name + "' is not supported and is ignored");
        }
    }
}

} // namespace

bool isSupportedGltfExtension(const std::string& name) {
    return std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), name) !=
           kSupportedExtensions.end();
}

std::optional<Scene> loadScene(const std::string& path, Diagnostics& diags, const SceneLoadOptions& options) {
    GltfReport report(diags, path);
    const std::string ext = lowerExtension(path);
    if (ext != ".gltf" && ext != ".glb") {
        report.error("PPD001", "", "not a glTF scene: expected a .gltf or .glb file");
        return std::nullopt;
    }
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        report.error("PPD001", "", fs::exists(path, ec) ? "not a regular file" : "no such file");
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
        report.error("PPD001", "", "cannot read the file");
        return std::nullopt;
    }

    tinygltf::TinyGLTF gltf;
    ImageDecodeLog imageLog;
    gltf.SetImageLoader(&decodeEmbeddedImage, &imageLog);
    FileLookups lookups;
    gltf.SetFsCallbacks(tinygltf::FsCallbacks{&fileExistsRecorded, &tinygltf::ExpandFilePath,
                                              &tinygltf::ReadWholeFile, &tinygltf::WriteWholeFile, &lookups});

    std::string baseDir = fs::path(path).parent_path().string();
    if (baseDir.empty()) {
        baseDir = ".";
    }
    tinygltf::Model model;
    std::string err;
    std::string warn; // tinygltf's warnings repeat what the checks below report with more context
    // Decide by content, not name: a .gltf that is really binary (or the reverse) still loads.
    const bool binary = bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF");
    bool ok = false;
    if (bytes.empty()) {
        err = "the file is empty";
    } else if (binary) {
        ok = gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                       static_cast<unsigned int>(bytes.size()), baseDir);
    } else {
        ok = gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                      static_cast<unsigned int>(bytes.size()), baseDir);
    }
    if (!ok) {
        // Only lookups that tinygltf's message names caused the failure; a missing image merely warns there.
        std::string names;
        for (const std::string& m : lookups.missing) {
            if (err.find(fs::path(m).filename().string()) != std::string::npos) {
                names += (names.empty() ? "'" : ", '") + m + "'";
            }
        }
        if (!names.empty()) {
            Diagnostic& d = report.diagnostics().error("PPD003", SourceLocation{path},
                                                       "missing buffer or image file " + names);
            d.notes.push_back(Diagnostic{Severity::Note, "PPD003", SourceLocation{path}, trimmed(err), {}});
        } else {
            report.error("PPD002", "",
                         "not valid glTF: " + (err.empty() ? std::string("unknown error") : trimmed(err)));
        }
        return std::nullopt;
    }

    const std::size_t errorsBefore = diags.errorCount();
    checkExtensions(model, report);
    GltfSceneBuilder builder(model, baseDir, report, options, std::move(imageLog.failures));
    std::optional<Scene::Parts> parts = builder.build();
    if (!parts || diags.errorCount() > errorsBefore) {
        return std::nullopt;
    }
    return Scene(std::move(*parts));
}

} // namespace ppfx::deferred
