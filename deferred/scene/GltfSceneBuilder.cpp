#include "scene/GltfSceneBuilder.h"

#include "image/ImageFile.h"
#include "scene/GeometryFixups.h"
#include "scene/GltfAccessorReader.h"
#include "scene/PbrMapping.h"
#include "scene/RgbaImage.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>

namespace ppfx::deferred {

namespace fs = std::filesystem;

namespace {

std::string indexed(const char* array, int i) {
    return std::string(array) + "[" + std::to_string(i) + "]";
}

template <typename T>
bool inRange(int index, const std::vector<T>& v) {
    return index >= 0 && index < static_cast<int>(v.size());
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

// glTF URIs are percent-encoded ("my%20texture.png"); file names are not.
std::string percentDecode(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

// readImage reports into its own sink; its messages become notes of the scene diagnostic, so one problem
// reads as one error naming the glTF element.
void attachNotes(Diagnostic& d, const Diagnostics& inner) {
    for (const Diagnostic& n : inner.all()) {
        Diagnostic note = n;
        note.severity = Severity::Note;
        d.notes.push_back(std::move(note));
    }
}

glm::mat4 localMatrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) {
            glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]); // both column-major
        }
        return m;
    }
    glm::mat4 m(1.0f);
    if (n.translation.size() == 3) {
        m = glm::translate(m, glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
    }
    if (n.rotation.size() == 4) {
        // glTF stores x, y, z, w; glm's constructor takes w first.
        const glm::quat q(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                          static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
        m *= glm::mat4_cast(q);
    }
    if (n.scale.size() == 3) {
        m = glm::scale(m, glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
    }
    return m;
}

// Checked in double before the float conversion, where a value beyond float's range would be undefined.
bool nodeNumbersFinite(const tinygltf::Node& n) {
    for (const std::vector<double>* v : {&n.matrix, &n.translation, &n.rotation, &n.scale}) {
        for (double d : *v) {
            if (!std::isfinite(d) || std::abs(d) > 3.0e38) {
                return false;
            }
        }
    }
    return true;
}

bool hasExtension(const tinygltf::ExtensionMap& ext, const char* name) {
    return ext.find(name) != ext.end();
}

} // namespace

GltfSceneBuilder::GltfSceneBuilder(const tinygltf::Model& model, std::string baseDir, GltfReport& report,
                                   const SceneLoadOptions& options,
                                   std::map<int, std::string> imageDecodeErrors)
    : model_(model), baseDir_(std::move(baseDir)), report_(report), options_(options),
      imageDecodeErrors_(std::move(imageDecodeErrors)) {}

std::optional<Scene::Parts> GltfSceneBuilder::build() {
    const std::size_t errorsBefore = report_.diagnostics().errorCount();
    parts_.source = report_.file();
    buildTextures();
    buildMaterials();
    walkNodes();
    loadEnvironment();
    if (report_.diagnostics().errorCount() > errorsBefore) {
        return std::nullopt;
    }
    return std::move(parts_);
}

// ---- textures ----

std::optional<image::Image> GltfSceneBuilder::readImageFile(const std::string& path,
                                                            const std::string& jsonPath) {
    if (!fs::exists(path)) {
        report_.error("PPD003", jsonPath, "image file '" + path + "' does not exist");
        return std::nullopt;
    }
    Diagnostics inner;
    std::optional<image::Image> img = image::readImage(path, inner);
    if (!img) {
        Diagnostic& d = report_.diagnostics().error("PPD004", SourceLocation{report_.file()},
                                                    jsonPath + ": cannot decode image file '" + path + "'");
        attachNotes(d, inner);
        return std::nullopt;
    }
    return toRgba(*img);
}

std::optional<image::Image> GltfSceneBuilder::decodeImage(int imageIndex) {
    if (imageTried_[imageIndex]) {
        return images_[imageIndex];
    }
    imageTried_[imageIndex] = 1;
    const tinygltf::Image& src = model_.images[imageIndex];
    const std::string path = indexed("images", imageIndex);
    if (const auto it = imageDecodeErrors_.find(imageIndex); it != imageDecodeErrors_.end()) {
        report_.error("PPD004", path, "cannot decode the embedded image: " + it->second);
        return std::nullopt;
    }
    if (!src.image.empty()) {
        // Decoded by stb inside tinygltf (data: URIs and buffer views): 4 channels, 8 or 16 bits.
        const bool sixteen = src.bits == 16;
        const std::size_t expected =
            static_cast<std::size_t>(src.width) * src.height * src.component * (sixteen ? 2 : 1);
        if (src.component != 4 || src.width <= 0 || src.height <= 0 || src.image.size() != expected) {
            report_.error("PPD004", path, "the decoded image has an unexpected layout");
            return std::nullopt;
        }
        image::Image img = image::Image::allocate(src.width, src.height, 4,
                                                  sixteen ? image::PixelType::U16 : image::PixelType::U8,
                                                  image::Encoding::Srgb);
        std::memcpy(img.pixels.data(), src.image.data(), expected);
        images_[imageIndex] = std::move(img);
    } else if (!src.uri.empty()) {
        // External files go through OpenImageIO, which also reads EXR, HDR and 16-bit TIFF.
        images_[imageIndex] = readImageFile((fs::path(baseDir_) / percentDecode(src.uri)).string(), path);
    } else {
        report_.error("PPD004", path, "the image has no data");
    }
    return images_[imageIndex];
}

void GltfSceneBuilder::buildTextures() {
    images_.assign(model_.images.size(), std::nullopt);
    imageTried_.assign(model_.images.size(), 0);
    for (int i = 0; i < static_cast<int>(model_.textures.size()); ++i) {
        const tinygltf::Texture& t = model_.textures[i];
        const std::string path = indexed("textures", i);
        SceneTexture tex;
        tex.name = t.name.empty() ? path : t.name;
        if (inRange(t.sampler, model_.samplers)) {
            const tinygltf::Sampler& s = model_.samplers[t.sampler];
            tex.sampler.magFilter = s.magFilter > 0 ? s.magFilter : tex.sampler.magFilter;
            tex.sampler.minFilter = s.minFilter > 0 ? s.minFilter : tex.sampler.minFilter;
            tex.sampler.wrapS = s.wrapS;
            tex.sampler.wrapT = s.wrapT;
        } else if (t.sampler != -1) {
            report_.error("PPD013", path, "sampler " + std::to_string(t.sampler) + " does not exist");
        }
        if (!inRange(t.source, model_.images)) {
            // Textures whose image only an extension provides (KHR_texture_basisu, EXT_texture_webp) land
            // here.
            report_.error("PPD013", path, "image " + std::to_string(t.source) + " does not exist");
        } else if (std::optional<image::Image> img = decodeImage(t.source)) {
            if (!model_.images[t.source].name.empty()) {
                tex.name = model_.images[t.source].name;
            } else if (!model_.images[t.source].uri.empty()) {
                tex.name = model_.images[t.source].uri;
            }
            tex.image = std::move(*img);
        }
        parts_.textures.push_back(std::move(tex));
    }
}

TextureSlot GltfSceneBuilder::slot(int textureIndex, int texCoord, bool srgb, float scale,
                                   const tinygltf::ExtensionMap& ext, const std::string& path) {
    TextureSlot s;
    if (textureIndex < 0) {
        return s;
    }
    if (textureIndex >= static_cast<int>(model_.textures.size())) {
        report_.error("PPD013", path, "texture " + std::to_string(textureIndex) + " does not exist");
        return s;
    }
    if (texCoord != 0) {
        // Sampling with the wrong coordinates would look plausible and be wrong; leaving the map out is
        // honest.
        report_.warning("PPD014", path,
                        "TEXCOORD_" + std::to_string(texCoord) + " is not supported; the texture is ignored");
        return s;
    }
    if (hasExtension(ext, "KHR_texture_transform")) {
        report_.warning("PPD014", path, "KHR_texture_transform is ignored");
    }
    s.texture = textureIndex;
    s.srgb = srgb;
    s.scale = scale;
    (srgb ? parts_.textures[textureIndex].usedAsColour : parts_.textures[textureIndex].usedAsData) = true;
    return s;
}

TextureSlot GltfSceneBuilder::extrasTexture(const tinygltf::Value& extras, const char* key, bool srgb,
                                            const std::string& path) {
    if (!extras.IsObject() || !extras.Has(key)) {
        return {};
    }
    const tinygltf::Value& v = extras.Get(key);
    const std::string where = path + ".extras." + key;
    if (v.IsNumber()) {
        static const tinygltf::ExtensionMap none;
        return slot(v.GetNumberAsInt(), 0, srgb, 1.0f, none, where);
    }
    if (!v.IsString()) {
        report_.warning("PPD017", where, "expected a texture index or an image path; ignored");
        return {};
    }
    const std::string file = (fs::path(baseDir_) / v.Get<std::string>()).lexically_normal().string();
    int index = -1;
    if (const auto it = fileTextures_.find(file); it != fileTextures_.end()) {
        index = it->second;
    } else {
        std::optional<image::Image> img = readImageFile(file, where);
        if (!img) {
            fileTextures_[file] = -1;
            return {};
        }
        SceneTexture tex;
        tex.name = v.Get<std::string>();
        tex.image = std::move(*img);
        index = static_cast<int>(parts_.textures.size());
        parts_.textures.push_back(std::move(tex));
        fileTextures_[file] = index;
    }
    if (index < 0) {
        return {};
    }
    TextureSlot s;
    s.texture = index;
    s.srgb = srgb;
    (srgb ? parts_.textures[index].usedAsColour : parts_.textures[index].usedAsData) = true;
    return s;
}

void GltfSceneBuilder::extrasNumber(const tinygltf::Value& extras, const char* key, float& target,
                                    bool positive, const std::string& path) {
    if (!extras.IsObject() || !extras.Has(key)) {
        return;
    }
    const tinygltf::Value& v = extras.Get(key);
    const double d = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
    if (!std::isfinite(d) || (positive && d < 0.0)) {
        report_.warning("PPD017", path + ".extras." + key,
                        positive ? "expected a finite number >= 0; ignored"
                                 : "expected a finite number; ignored");
        return;
    }
    target = static_cast<float>(d);
}

// ---- materials ----

SceneMaterial GltfSceneBuilder::mapMaterial(const tinygltf::Material& m, const std::string& path) {
    SceneMaterial out;
    out.name = m.name.empty() ? path : m.name;
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
        out.baseColour = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                                   pbr.baseColorFactor[3]);
    }
    out.metallic = static_cast<float>(std::clamp(pbr.metallicFactor, 0.0, 1.0));
    out.roughness = static_cast<float>(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
    const glm::vec3 base(out.baseColour);
    out.diffuseColour = diffuseFromPbr(base, out.metallic);
    out.specularColour = specularFromPbr(base, out.metallic);
    out.specularExponent = specularExponentFromRoughness(out.roughness);
    out.opacity = out.baseColour.a;

    float emissiveStrength = 1.0f;
    if (const auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end()) {
        extrasNumber(it->second, "emissiveStrength", emissiveStrength, true,
                     path + ".extensions.KHR_materials_emissive_strength");
    }
    if (m.emissiveFactor.size() == 3) {
        out.emissiveColour =
            glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]) * emissiveStrength;
    }

    out.diffuseMap = slot(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, true, 1.0f,
                          pbr.baseColorTexture.extensions, path + ".pbrMetallicRoughness.baseColorTexture");
    out.metallicRoughnessMap = slot(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                    false, 1.0f, pbr.metallicRoughnessTexture.extensions,
                                    path + ".pbrMetallicRoughness.metallicRoughnessTexture");
    out.normalMap =
        slot(m.normalTexture.index, m.normalTexture.texCoord, false,
             static_cast<float>(m.normalTexture.scale), m.normalTexture.extensions, path + ".normalTexture");
    out.emissiveMap = slot(m.emissiveTexture.index, m.emissiveTexture.texCoord, true, 1.0f,
                           m.emissiveTexture.extensions, path + ".emissiveTexture");
    out.occlusionMap = slot(m.occlusionTexture.index, m.occlusionTexture.texCoord, false,
                            static_cast<float>(m.occlusionTexture.strength), m.occlusionTexture.extensions,
                            path + ".occlusionTexture");

    if (m.alphaMode == "OPAQUE" || m.alphaMode.empty()) {
        out.alphaMode = AlphaMode::Opaque;
    } else if (m.alphaMode == "MASK") {
        out.alphaMode = AlphaMode::Mask;
    } else if (m.alphaMode == "BLEND") {
        out.alphaMode = AlphaMode::Blend;
    } else {
        report_.error("PPD002", path, "alphaMode '" + m.alphaMode + "' is not OPAQUE, MASK or BLEND");
    }
    out.alphaCutoff = static_cast<float>(m.alphaCutoff);
    out.doubleSided = m.doubleSided;

    if (const auto it = m.extensions.find("KHR_materials_ior"); it != m.extensions.end()) {
        out.indexOfRefraction = 1.5f; // the extension's default
        extrasNumber(it->second, "ior", out.indexOfRefraction, true, path + ".extensions.KHR_materials_ior");
    }
    // extras come last so a file written for ppfx can override what an extension says.
    const tinygltf::Value& x = m.extras;
    out.heightMap = extrasTexture(x, "HeightMap", false, path);
    extrasNumber(x, "ParallaxScale", out.parallaxScale, false, path);
    out.lightMap = extrasTexture(x, "LightMap", true, path);
    extrasNumber(x, "Glow", out.glow, true, path);
    out.glowMap = extrasTexture(x, "GlowMap", false, path);
    out.reflectionMap = extrasTexture(x, "ReflectionMap", true, path);
    extrasNumber(x, "IndexOfRefraction", out.indexOfRefraction, true, path);
    extrasNumber(x, "FresnelReflectionPower", out.fresnelReflectionPower, true, path);
    return out;
}

void GltfSceneBuilder::buildMaterials() {
    for (int i = 0; i < static_cast<int>(model_.materials.size()); ++i) {
        parts_.materials.push_back(mapMaterial(model_.materials[i], indexed("materials", i)));
    }
}

int GltfSceneBuilder::defaultMaterial() {
    if (defaultMaterial_ < 0) {
        // glTF's default material: white, fully metallic, fully rough.
        SceneMaterial m = mapMaterial(tinygltf::Material{}, "default material");
        m.name = "default";
        defaultMaterial_ = static_cast<int>(parts_.materials.size());
        parts_.materials.push_back(std::move(m));
    }
    return defaultMaterial_;
}

// ---- geometry ----

std::shared_ptr<const MeshGeometry>
GltfSceneBuilder::readPrimitive(const tinygltf::Primitive& p, const std::string& path, bool needTangents) {
    GltfAccessorReader reader(model_, report_);
    const auto attribute = [&](const char* name) {
        const auto it = p.attributes.find(name);
        return it == p.attributes.end() ? -1 : it->second;
    };
    if (!p.targets.empty()) {
        report_.warning("PPD014", path, "morph targets are ignored; the mesh is drawn in its base shape");
    }
    const int positionAccessor = attribute("POSITION");
    if (positionAccessor < 0) {
        report_.error("PPD011", path, "the primitive has no POSITION attribute");
        return nullptr;
    }
    auto g = std::make_shared<MeshGeometry>();
    std::optional<std::vector<float>> positions =
        reader.floats(positionAccessor, 3, path + ".attributes.POSITION");
    if (!positions) {
        return nullptr;
    }
    g->positions = std::move(*positions);
    const std::size_t vertexCount = g->positions.size() / 3;
    if (!std::all_of(g->positions.begin(), g->positions.end(), [](float v) { return std::isfinite(v); })) {
        report_.error("PPD019", path + ".attributes.POSITION", "positions contain NaN or infinity");
        return nullptr;
    }
    const auto optional = [&](const char* name, int components, std::vector<float>& out) {
        const int a = attribute(name);
        if (a < 0) {
            return true;
        }
        std::optional<std::vector<float>> v = reader.floats(a, components, path + ".attributes." + name);
        if (!v) {
            return false;
        }
        if (v->size() / components != vertexCount) {
            report_.error("PPD011", path + ".attributes." + name,
                          std::to_string(v->size() / components) + " elements, POSITION has " +
                              std::to_string(vertexCount));
            return false;
        }
        out = std::move(*v);
        return true;
    };
    if (!optional("NORMAL", 3, g->normals) || !optional("TANGENT", 4, g->tangents) ||
        !optional("TEXCOORD_0", 2, g->uv0)) {
        return nullptr;
    }

    std::vector<std::uint32_t> indices;
    if (p.indices >= 0) {
        std::optional<std::vector<std::uint32_t>> read = reader.indices(p.indices, path + ".indices");
        if (!read) {
            return nullptr;
        }
        indices = std::move(*read);
        for (std::size_t i = 0; i < indices.size(); ++i) {
            if (indices[i] >= vertexCount) {
                report_.error("PPD011", path + ".indices",
                              "index " + std::to_string(indices[i]) + " at position " + std::to_string(i) +
                                  " is past the " + std::to_string(vertexCount) + " vertices");
                return nullptr;
            }
        }
    } else {
        indices.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) {
            indices[i] = static_cast<std::uint32_t>(i);
        }
    }
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (indices.size() % 3 != 0) {
            report_.error("PPD011", path,
                          std::to_string(indices.size()) + " indices do not make whole triangles");
            return nullptr;
        }
        g->indices = std::move(indices);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 2; i < indices.size(); ++i) {
            // Every other triangle of a strip is wound the other way; swapping keeps them all front-facing.
            const bool odd = (i % 2) == 1;
            g->indices.insert(g->indices.end(), {indices[i - 2], odd ? indices[i] : indices[i - 1],
                                                 odd ? indices[i - 1] : indices[i]});
        }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (std::size_t i = 2; i < indices.size(); ++i) {
            g->indices.insert(g->indices.end(), {indices[0], indices[i - 1], indices[i]});
        }
    } else {
        report_.error("PPD009", path, "unknown primitive mode " + std::to_string(mode));
        return nullptr;
    }

    if (g->normals.empty()) {
        makeFlatNormals(*g);
    } else {
        for (std::size_t i = 0; i < g->normals.size(); i += 3) {
            glm::vec3 n(g->normals[i], g->normals[i + 1], g->normals[i + 2]);
            const float len = glm::length(n);
            // Quantized normals are only nearly unit; zero or broken ones get +Z so lighting stays finite.
            n = (std::isfinite(len) && len > 0.0f) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
            g->normals[i] = n.x;
            g->normals[i + 1] = n.y;
            g->normals[i + 2] = n.z;
        }
    }
    if (g->tangents.empty() && needTangents) {
        computeTangents(*g);
    }
    for (std::size_t i = 0; i < g->positions.size(); i += 3) {
        g->bounds.extend(glm::vec3(g->positions[i], g->positions[i + 1], g->positions[i + 2]));
    }
    return g;
}

std::shared_ptr<const MeshGeometry> GltfSceneBuilder::geometry(int mesh, int primitive) {
    const std::pair key{mesh, primitive};
    if (geometryTried_[key]) {
        return geometries_[key];
    }
    geometryTried_[key] = true;
    const tinygltf::Primitive& p = model_.meshes[mesh].primitives[primitive];
    const std::string path = indexed("meshes", mesh) + indexed(".primitives", primitive);
    if (p.mode == TINYGLTF_MODE_POINTS || p.mode == TINYGLTF_MODE_LINE || p.mode == TINYGLTF_MODE_LINE_LOOP ||
        p.mode == TINYGLTF_MODE_LINE_STRIP) {
        report_.warning("PPD010", path,
                        std::string(p.mode == TINYGLTF_MODE_POINTS ? "points" : "lines") +
                            " are not drawn by the deferred core; the primitive is skipped");
        return nullptr;
    }
    bool needTangents = false;
    if (p.material >= 0) {
        if (!inRange(p.material, parts_.materials)) {
            report_.error("PPD013", path, "material " + std::to_string(p.material) + " does not exist");
            return nullptr;
        }
        // Height maps need the tangent frame too (parallax offsets along it).
        needTangents = parts_.materials[p.material].normalMap.present() ||
                       parts_.materials[p.material].heightMap.present();
    }
    geometries_[key] = readPrimitive(p, path, needTangents);
    return geometries_[key];
}

// ---- cameras and lights ----

std::optional<SceneCamera> GltfSceneBuilder::camera(int index) {
    if (const auto it = cameras_.find(index); it != cameras_.end()) {
        return it->second;
    }
    std::optional<SceneCamera>& out = cameras_[index];
    const tinygltf::Camera& c = model_.cameras[index];
    const std::string path = indexed("cameras", index);
    SceneCamera cam;
    cam.name = c.name.empty() ? path : c.name;
    if (c.type == "perspective") {
        const tinygltf::PerspectiveCamera& p = c.perspective;
        cam.type = ProjectionType::Perspective;
        cam.yfov = static_cast<float>(p.yfov);
        cam.aspect = static_cast<float>(p.aspectRatio);
        cam.znear = static_cast<float>(p.znear);
        cam.zfar = static_cast<float>(p.zfar);
        if (!(p.yfov > 0.0 && p.yfov < std::numbers::pi)) {
            report_.error("PPD015", path, "yfov " + std::to_string(p.yfov) + " is not in (0, pi)");
            return out;
        }
        if (!(p.znear > 0.0) || p.aspectRatio < 0.0 || (p.zfar != 0.0 && !(p.zfar > p.znear))) {
            report_.error(
                "PPD015", path,
                "needs znear > 0, zfar > znear (or absent for infinite) and aspectRatio > 0; got znear " +
                    std::to_string(p.znear) + ", zfar " + std::to_string(p.zfar) + ", aspectRatio " +
                    std::to_string(p.aspectRatio));
            return out;
        }
    } else if (c.type == "orthographic") {
        const tinygltf::OrthographicCamera& o = c.orthographic;
        cam.type = ProjectionType::Orthographic;
        cam.xmag = static_cast<float>(o.xmag);
        cam.ymag = static_cast<float>(o.ymag);
        cam.znear = static_cast<float>(o.znear);
        cam.zfar = static_cast<float>(o.zfar);
        if (o.xmag == 0.0 || o.ymag == 0.0 || o.znear < 0.0 || !(o.zfar > o.znear)) {
            report_.error("PPD015", path,
                          "needs xmag and ymag non-zero, znear >= 0 and zfar > znear; got xmag " +
                              std::to_string(o.xmag) + ", ymag " + std::to_string(o.ymag) + ", znear " +
                              std::to_string(o.znear) + ", zfar " + std::to_string(o.zfar));
            return out;
        }
    } else {
        report_.error("PPD015", path, "camera type '" + c.type + "' is not perspective or orthographic");
        return out;
    }
    out = cam;
    return out;
}

std::optional<SceneLight> GltfSceneBuilder::light(int index) {
    if (const auto it = lights_.find(index); it != lights_.end()) {
        return it->second;
    }
    std::optional<SceneLight>& out = lights_[index];
    const tinygltf::Light& l = model_.lights[index];
    const std::string path = "extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
    SceneLight light;
    light.name = l.name.empty() ? path : l.name;
    if (l.type == "point") {
        light.type = LightType::Point;
    } else if (l.type == "spot") {
        light.type = LightType::Spot;
    } else if (l.type == "directional") {
        light.type = LightType::Directional;
    } else {
        report_.error("PPD016", path, "light type '" + l.type + "' is not point, spot or directional");
        return out;
    }
    if (l.color.size() == 3) {
        light.colour = glm::vec3(l.color[0], l.color[1], l.color[2]);
    }
    if (!std::isfinite(l.intensity) || l.intensity < 0.0 || !std::isfinite(l.range) || l.range < 0.0 ||
        glm::any(glm::lessThan(light.colour, glm::vec3(0.0f)))) {
        report_.error("PPD016", path,
                      "intensity, range and colour must be finite and >= 0; got intensity " +
                          std::to_string(l.intensity) + ", range " + std::to_string(l.range));
        return out;
    }
    light.intensity = static_cast<float>(l.intensity);
    light.range = static_cast<float>(l.range);
    if (light.type == LightType::Spot) {
        const double inner = l.spot.innerConeAngle;
        const double outer = l.spot.outerConeAngle;
        if (!(inner >= 0.0 && inner < outer && outer <= std::numbers::pi / 2 + 1e-6)) {
            report_.error("PPD016", path + ".spot",
                          "needs 0 <= innerConeAngle < outerConeAngle <= pi/2; got " + std::to_string(inner) +
                              " and " + std::to_string(outer));
            return out;
        }
        light.innerConeAngle = static_cast<float>(inner);
        light.outerConeAngle = static_cast<float>(outer);
    }
    light.projectiveTexture = extrasTexture(l.extras, "ProjectiveTexture", true, path);
    if (light.projectiveTexture.present() && light.type == LightType::Directional) {
        report_.warning("PPD014", path + ".extras.ProjectiveTexture",
                        "directional lights have no projective texture; ignored");
        light.projectiveTexture = {};
    }
    out = light;
    return out;
}

// ---- node tree ----

void GltfSceneBuilder::visitNode(int index, const glm::mat4& parentWorld, std::vector<char>& onPath) {
    const std::string path = indexed("nodes", index);
    if (!inRange(index, model_.nodes)) {
        report_.error("PPD013", path,
                      "node does not exist (the file has " + std::to_string(model_.nodes.size()) + ")");
        return;
    }
    if (onPath[index]) {
        report_.error("PPD013", path, "the node is its own ancestor (a cycle in the node graph)");
        return;
    }
    if (nodeSeen_[index]) {
        report_.error("PPD013", path, "the node has two parents, or is listed twice among the scene's roots");
        return;
    }
    nodeSeen_[index] = 1;
    const tinygltf::Node& n = model_.nodes[index];
    if (!nodeNumbersFinite(n)) {
        report_.error("PPD019", path,
                      "the node's matrix, translation, rotation or scale is not a finite float");
        return;
    }
    const glm::mat4 world = parentWorld * localMatrix(n);
    if (!finite(world)) {
        report_.error("PPD019", path, "the world transform contains NaN or infinity");
        return;
    }
    if (n.skin >= 0) {
        report_.warning("PPD014", path, "skins are ignored; the mesh is drawn in its bind pose");
    }
    if (n.mesh >= 0) {
        if (!inRange(n.mesh, model_.meshes)) {
            report_.error("PPD013", path, "mesh " + std::to_string(n.mesh) + " does not exist");
        } else {
            const tinygltf::Mesh& mesh = model_.meshes[n.mesh];
            for (int p = 0; p < static_cast<int>(mesh.primitives.size()); ++p) {
                std::shared_ptr<const MeshGeometry> g = geometry(n.mesh, p);
                if (!g || g->indices.empty()) {
                    continue;
                }
                MeshInstance inst;
                inst.name = (n.name.empty() ? path : n.name) + "/" +
                            (mesh.name.empty() ? indexed("meshes", n.mesh) : mesh.name) +
                            (mesh.primitives.size() > 1 ? "#" + std::to_string(p) : "");
                inst.geometry = g;
                const int material = mesh.primitives[p].material;
                inst.material = material >= 0 ? material : defaultMaterial();
                inst.world = world;
                inst.bounds = g->bounds.transformed(world);
                inst.mesh = n.mesh;
                inst.primitive = p;
                inst.node = index;
                parts_.instances.push_back(std::move(inst));
            }
        }
    }
    if (n.camera >= 0) {
        if (!inRange(n.camera, model_.cameras)) {
            report_.error("PPD013", path, "camera " + std::to_string(n.camera) + " does not exist");
        } else if (std::optional<SceneCamera> cam = camera(n.camera)) {
            cam->world = world;
            if (!n.name.empty() && model_.cameras[n.camera].name.empty()) {
                cam->name = n.name;
            }
            parts_.cameras.push_back(*cam);
        }
    }
    if (const auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end()) {
        const tinygltf::Value& v = it->second;
        const int l = v.IsObject() && v.Has("light") && v.Get("light").IsNumber()
                          ? v.Get("light").GetNumberAsInt()
                          : -1;
        if (!inRange(l, model_.lights)) {
            report_.error("PPD013", path + ".extensions.KHR_lights_punctual",
                          "light " + std::to_string(l) + " does not exist");
        } else if (std::optional<SceneLight> light = this->light(l)) {
            light->world = world;
            light->position = glm::vec3(world[3]);
            const glm::vec3 d = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
            const float len = glm::length(d);
            light->direction = len > 0.0f ? d / len : glm::vec3(0.0f, 0.0f, -1.0f);
            parts_.lights.push_back(*light);
        }
    }
    onPath[index] = 1;
    for (int child : n.children) {
        visitNode(child, world, onPath);
    }
    onPath[index] = 0;
}

void GltfSceneBuilder::walkNodes() {
    if (model_.scenes.empty()) {
        report_.error("PPD012", "scenes", "the file has no scene to draw");
        return;
    }
    const int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (!inRange(sceneIndex, model_.scenes)) {
        report_.error("PPD013", "scene", "scene " + std::to_string(sceneIndex) + " does not exist");
        return;
    }
    const std::size_t errorsBefore = report_.diagnostics().errorCount();
    nodeSeen_.assign(model_.nodes.size(), 0);
    std::vector<char> onPath(model_.nodes.size(), 0);
    for (int root : model_.scenes[sceneIndex].nodes) {
        visitNode(root, glm::mat4(1.0f), onPath);
    }
    if (parts_.instances.empty() && report_.diagnostics().errorCount() == errorsBefore) {
        report_.error("PPD012", indexed("scenes", sceneIndex),
                      "the scene has no triangle primitives to draw");
    }
}

// ---- environment ----

void GltfSceneBuilder::loadEnvironment() {
    std::string file = options_.environmentPath;
    std::string where = "environment";
    if (file.empty()) {
        const int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
        const tinygltf::Value* extras = &model_.extras;
        where = "extras.EnvironmentMap";
        if (!(extras->IsObject() && extras->Has("EnvironmentMap")) && inRange(sceneIndex, model_.scenes)) {
            extras = &model_.scenes[sceneIndex].extras;
            where = indexed("scenes", sceneIndex) + ".extras.EnvironmentMap";
        }
        if (!(extras->IsObject() && extras->Has("EnvironmentMap"))) {
            return;
        }
        const tinygltf::Value& v = extras->Get("EnvironmentMap");
        if (!v.IsString()) {
            report_.warning("PPD017", where, "expected an image path; ignored");
            return;
        }
        file = (fs::path(baseDir_) / v.Get<std::string>()).lexically_normal().string();
    }
    Diagnostics inner;
    std::optional<image::Image> img = fs::exists(file) ? image::readImage(file, inner) : std::nullopt;
    if (!img) {
        Diagnostic& d =
            report_.diagnostics().error("PPD018", SourceLocation{report_.file()},
                                        where + ": cannot read the environment image '" + file + "'");
        attachNotes(d, inner);
        return;
    }
    if (img->width != 2 * img->height) {
        report_.warning("PPD018", where,
                        "the environment image is " + std::to_string(img->width) + "x" +
                            std::to_string(img->height) + ", not a 2:1 lat-long map");
    }
    parts_.environment = std::move(*img);
}

} // namespace ppfx::deferred
