#include "testscenes/GltfWriter.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <unistd.h>

namespace ppfx::deferred::testscenes {

namespace fs = std::filesystem;

namespace {

constexpr const char* kEmissiveStrength = "KHR_materials_emissive_strength";
constexpr const char* kLightsPunctual = "KHR_lights_punctual";

bool allFinite(const std::vector<float>& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

bool unitRange(float v) {
    return v >= 0.0f && v <= 1.0f;
}

// The shortest decimal that reads back as the same float: the JSON says 0.1, not 0.10000000149011612, and
// a reader that converts to float gets exactly the float the scene was built with.
double tidy(float f) {
    std::array<char, 32> text{};
    const auto end = std::to_chars(text.data(), text.data() + text.size(), f).ptr;
    double d = 0.0;
    std::from_chars(text.data(), end, d);
    return d;
}

bool finite3(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string lowerExtension(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string named(const std::string& name) {
    return name.empty() ? std::string() : " '" + name + "'";
}

// A mesh's arrays must agree before they become accessors; the message says which array is wrong.
std::string meshProblem(const MeshData& m) {
    const std::size_t n = m.vertexCount();
    if (m.positions.empty() || m.positions.size() % 3 != 0) {
        return std::to_string(m.positions.size()) + " position floats (need a positive multiple of 3)";
    }
    if (m.normals.size() != m.positions.size()) {
        return std::to_string(m.normals.size()) + " normal floats for " + std::to_string(n) + " vertices";
    }
    if (!m.uv0.empty() && m.uv0.size() != 2 * n) {
        return std::to_string(m.uv0.size()) + " uv0 floats for " + std::to_string(n) + " vertices";
    }
    if (!m.tangents.empty() && m.tangents.size() != 4 * n) {
        return std::to_string(m.tangents.size()) + " tangent floats for " + std::to_string(n) + " vertices";
    }
    if (m.indices.empty() || m.indices.size() % 3 != 0) {
        return std::to_string(m.indices.size()) + " indices (need whole triangles)";
    }
    if (!allFinite(m.positions) || !allFinite(m.normals) || !allFinite(m.uv0) || !allFinite(m.tangents)) {
        return "NaN or infinity in the vertex data";
    }
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
        if (m.indices[i] >= n) {
            return "index " + std::to_string(m.indices[i]) + " at position " + std::to_string(i) +
                   " is past the " + std::to_string(n) + " vertices";
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 nrm(m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]);
        if (std::abs(glm::length(nrm) - 1.0f) > 1e-3f) {
            return "normal " + std::to_string(i) + " is not unit length";
        }
        if (!m.tangents.empty() && std::abs(m.tangents[4 * i + 3]) != 1.0f) {
            return "tangent " + std::to_string(i) + " has w other than +-1";
        }
    }
    return {};
}

std::string cameraProblem(const CameraDesc& c) {
    if (c.type == ProjectionType::Perspective) {
        if (!(c.yfov > 0.0f && c.yfov < std::numbers::pi_v<float>)) {
            return "yfov must be in (0, pi)";
        }
        if (!(c.znear > 0.0f && c.zfar > c.znear) || c.aspect < 0.0f) {
            return "needs 0 < znear < zfar and aspect >= 0";
        }
    } else if (c.xmag == 0.0f || c.ymag == 0.0f || !(c.znear >= 0.0f && c.zfar > c.znear)) {
        return "needs non-zero xmag and ymag and 0 <= znear < zfar";
    }
    return {};
}

std::string lightProblem(const LightDesc& l) {
    if (!(l.intensity >= 0.0f) || !(l.range >= 0.0f) || glm::any(glm::lessThan(l.colour, glm::vec3(0.0f)))) {
        return "intensity, range and colour must be >= 0";
    }
    if (l.type == LightType::Spot && !(l.innerConeAngle >= 0.0f && l.innerConeAngle < l.outerConeAngle &&
                                       l.outerConeAngle <= std::numbers::pi_v<float> / 2)) {
        return "needs 0 <= innerConeAngle < outerConeAngle <= pi/2";
    }
    return {};
}

const char* lightTypeName(LightType t) {
    switch (t) {
    case LightType::Point:
        return "point";
    case LightType::Spot:
        return "spot";
    case LightType::Directional:
        return "directional";
    }
    return "point";
}

const char* alphaModeName(AlphaMode m) {
    switch (m) {
    case AlphaMode::Opaque:
        return "OPAQUE";
    case AlphaMode::Mask:
        return "MASK";
    case AlphaMode::Blend:
        return "BLEND";
    }
    return "OPAQUE";
}

// Writes beside the target, then renames, so a failed or interrupted write never leaves half a scene where
// a renderer would pick it up.
bool writeAtomically(const fs::path& file, const std::string& bytes, std::string& error) {
    const fs::path tmp =
        file.parent_path() / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) {
            error = "cannot write '" + file.string() + "': " + std::strerror(errno);
            return false;
        }
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) {
            error = "cannot write '" + file.string() + "': writing failed";
            std::error_code ec;
            fs::remove(tmp, ec);
            return false;
        }
    }
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) {
        error = "cannot write '" + file.string() + "': " + ec.message();
        fs::remove(tmp, ec);
        return false;
    }
    return true;
}

} // namespace

GltfWriter::GltfWriter() {
    model_.asset.version = "2.0";
    model_.asset.generator = "ppfx testscenes";
    model_.buffers.emplace_back();
    model_.scenes.emplace_back();
    model_.scenes[0].name = "scene";
    model_.defaultScene = 0;
}

int GltfWriter::problem(const std::string& message) {
    problems_.push_back(message);
    return -1;
}

void GltfWriter::useExtension(const std::string& name) {
    if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), name) ==
        model_.extensionsUsed.end()) {
        model_.extensionsUsed.push_back(name);
    }
}

int GltfWriter::addView(const void* data, std::size_t bytes, int target) {
    std::vector<unsigned char>& buf = model_.buffers[0].data;
    buf.resize((buf.size() + 3) & ~std::size_t{3}); // accessors must start 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
}

int GltfWriter::addFloatAccessor(const std::vector<float>& values, int type, bool withBounds) {
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type));
    tinygltf::Accessor a;
    a.bufferView = addView(values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = values.size() / static_cast<std::size_t>(components);
    if (withBounds) {
        // glTF requires min and max on POSITION accessors.
        a.minValues.assign(components, std::numeric_limits<double>::max());
        a.maxValues.assign(components, std::numeric_limits<double>::lowest());
        for (std::size_t i = 0; i < values.size(); ++i) {
            const std::size_t c = i % components;
            a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[i]));
            a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[i]));
        }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
}

int GltfWriter::addIndexAccessor(const std::vector<std::uint32_t>& indices, std::size_t vertexCount) {
    tinygltf::Accessor a;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = indices.size();
    // 16-bit where every index fits below 65535 (glTF reserves the largest value for primitive restart).
    if (vertexCount < 65535) {
        std::vector<std::uint16_t> shorts(indices.begin(), indices.end());
        a.bufferView = addView(shorts.data(), shorts.size() * sizeof(std::uint16_t),
                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    } else {
        a.bufferView = addView(indices.data(), indices.size() * sizeof(std::uint32_t),
                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
}

int GltfWriter::addTexture(const Rgba8Image& image, const std::string& name) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
        return problem("texture" + named(name) + ": " + std::to_string(image.pixels.size()) + " bytes for " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) + " RGBA8");
    }
    // Pixels plus a PNG mime type: tinygltf's writer encodes them (stb) into a data: URI.
    tinygltf::Image img;
    img.name = name;
    img.width = image.width;
    img.height = image.height;
    img.component = 4;
    img.bits = 8;
    img.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    img.image = image.pixels;
    img.mimeType = "image/png";
    model_.images.push_back(std::move(img));
    tinygltf::Texture tex;
    tex.name = name;
    tex.source = static_cast<int>(model_.images.size()) - 1;
    model_.textures.push_back(tex);
    const int index = static_cast<int>(model_.textures.size()) - 1;
    contents_.textures.push_back({name.empty() ? "textures[" + std::to_string(index) + "]" : name,
                                  image.width, image.height, image.hash()});
    return index;
}

bool GltfWriter::checkTexture(int texture, const std::string& what) {
    if (texture >= static_cast<int>(model_.textures.size()) || texture < -1) {
        problem(what + ": texture " + std::to_string(texture) + " does not exist");
        return false;
    }
    return true;
}

int GltfWriter::addMaterial(const MaterialDesc& d) {
    const std::string what = "material" + named(d.name);
    const std::pair<int, const char*> slots[] = {{d.baseColourTexture, "baseColourTexture"},
                                                 {d.metallicRoughnessTexture, "metallicRoughnessTexture"},
                                                 {d.normalTexture, "normalTexture"},
                                                 {d.emissiveTexture, "emissiveTexture"},
                                                 {d.occlusionTexture, "occlusionTexture"},
                                                 {d.heightMap, "heightMap"},
                                                 {d.glowMap, "glowMap"},
                                                 {d.lightMap, "lightMap"},
                                                 {d.reflectionMap, "reflectionMap"}};
    bool ok = true;
    for (const auto& [texture, slot] : slots) {
        ok = checkTexture(texture, what + "." + slot) && ok;
    }
    const bool inRange = unitRange(d.baseColour.r) && unitRange(d.baseColour.g) &&
                         unitRange(d.baseColour.b) && unitRange(d.baseColour.a) && unitRange(d.metallic) &&
                         unitRange(d.roughness) && unitRange(d.emissive.r) && unitRange(d.emissive.g) &&
                         unitRange(d.emissive.b) && d.emissiveStrength >= 0.0f && d.alphaCutoff >= 0.0f;
    if (!inRange) {
        problem(what + ": baseColour, metallic, roughness and emissive must be in [0, 1], emissive strength "
                       "and alpha cutoff >= 0");
    }
    if (!ok || !inRange) {
        return -1;
    }
    tinygltf::Material m;
    m.name = d.name;
    tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    pbr.baseColorFactor = {tidy(d.baseColour.r), tidy(d.baseColour.g), tidy(d.baseColour.b),
                           tidy(d.baseColour.a)};
    pbr.metallicFactor = tidy(d.metallic);
    pbr.roughnessFactor = tidy(d.roughness);
    pbr.baseColorTexture.index = d.baseColourTexture;
    pbr.metallicRoughnessTexture.index = d.metallicRoughnessTexture;
    m.normalTexture.index = d.normalTexture;
    m.normalTexture.scale = tidy(d.normalScale);
    m.emissiveTexture.index = d.emissiveTexture;
    m.occlusionTexture.index = d.occlusionTexture;
    m.emissiveFactor = {tidy(d.emissive.r), tidy(d.emissive.g), tidy(d.emissive.b)};
    if (d.emissiveStrength != 1.0f) {
        m.extensions[kEmissiveStrength] = tinygltf::Value(
            tinygltf::Value::Object{{"emissiveStrength", tinygltf::Value(tidy(d.emissiveStrength))}});
        useExtension(kEmissiveStrength);
    }
    m.alphaMode = alphaModeName(d.alphaMode);
    m.alphaCutoff = tidy(d.alphaCutoff);
    m.doubleSided = d.doubleSided;

    tinygltf::Value::Object extras;
    const std::pair<int, const char*> maps[] = {{d.heightMap, "HeightMap"},
                                                {d.glowMap, "GlowMap"},
                                                {d.lightMap, "LightMap"},
                                                {d.reflectionMap, "ReflectionMap"}};
    for (const auto& [texture, key] : maps) {
        if (texture >= 0) {
            extras[key] = tinygltf::Value(texture);
        }
    }
    const std::pair<std::optional<float>, const char*> numbers[] = {
        {d.glow, "Glow"},
        {d.parallaxScale, "ParallaxScale"},
        {d.indexOfRefraction, "IndexOfRefraction"},
        {d.fresnelReflectionPower, "FresnelReflectionPower"}};
    for (const auto& [number, key] : numbers) {
        if (number) {
            extras[key] = tinygltf::Value(tidy(*number));
        }
    }
    if (!extras.empty()) {
        m.extras = tinygltf::Value(std::move(extras));
    }
    model_.materials.push_back(std::move(m));
    contents_.materials.push_back(d);
    return static_cast<int>(model_.materials.size()) - 1;
}

int GltfWriter::addMesh(const MeshData& mesh, int material, const std::string& name) {
    const std::string what = "mesh" + named(name);
    if (const std::string p = meshProblem(mesh); !p.empty()) {
        return problem(what + ": " + p);
    }
    if (material < -1 || material >= static_cast<int>(model_.materials.size())) {
        return problem(what + ": material " + std::to_string(material) + " does not exist");
    }
    tinygltf::Primitive p;
    p.attributes["POSITION"] = addFloatAccessor(mesh.positions, TINYGLTF_TYPE_VEC3, true);
    p.attributes["NORMAL"] = addFloatAccessor(mesh.normals, TINYGLTF_TYPE_VEC3, false);
    if (!mesh.uv0.empty()) {
        p.attributes["TEXCOORD_0"] = addFloatAccessor(mesh.uv0, TINYGLTF_TYPE_VEC2, false);
    }
    if (!mesh.tangents.empty()) {
        p.attributes["TANGENT"] = addFloatAccessor(mesh.tangents, TINYGLTF_TYPE_VEC4, false);
    }
    p.indices = addIndexAccessor(mesh.indices, mesh.vertexCount());
    p.material = material;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(std::move(p));
    model_.meshes.push_back(std::move(m));

    Aabb bounds;
    for (std::size_t i = 0; i < mesh.positions.size(); i += 3) {
        bounds.extend(glm::vec3(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]));
    }
    meshBounds_.push_back(bounds);
    contents_.meshes.push_back({name, material, mesh.vertexCount(), mesh.triangleCount(),
                                !mesh.tangents.empty(), !mesh.uv0.empty()});
    return static_cast<int>(model_.meshes.size()) - 1;
}

int GltfWriter::addMeshSharing(int mesh, int material, const std::string& name) {
    const std::string what = "mesh" + named(name);
    if (mesh < 0 || mesh >= static_cast<int>(model_.meshes.size())) {
        return problem(what + ": mesh " + std::to_string(mesh) + " does not exist");
    }
    if (material < -1 || material >= static_cast<int>(model_.materials.size())) {
        return problem(what + ": material " + std::to_string(material) + " does not exist");
    }
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(model_.meshes[mesh].primitives[0]);
    m.primitives[0].material = material;
    model_.meshes.push_back(std::move(m));
    meshBounds_.push_back(meshBounds_[mesh]);
    MeshInfo info = contents_.meshes[mesh];
    info.name = name;
    info.material = material;
    contents_.meshes.push_back(info);
    return static_cast<int>(model_.meshes.size()) - 1;
}

int GltfWriter::addNode(tinygltf::Node node, const Transform& t) {
    const glm::quat q = t.rotation;
    if (!finite3(t.translation) || !finite3(t.scale) || !std::isfinite(q.w + q.x + q.y + q.z) ||
        std::abs(glm::length(q) - 1.0f) > 1e-4f) {
        return problem("node" + named(node.name) + ": needs a finite transform and a unit rotation");
    }
    if (t.translation != glm::vec3(0.0f)) {
        node.translation = {tidy(t.translation.x), tidy(t.translation.y), tidy(t.translation.z)};
    }
    if (q != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
        node.rotation = {tidy(q.x), tidy(q.y), tidy(q.z), tidy(q.w)};
    }
    if (t.scale != glm::vec3(1.0f)) {
        node.scale = {tidy(t.scale.x), tidy(t.scale.y), tidy(t.scale.z)};
    }
    model_.nodes.push_back(std::move(node));
    const int index = static_cast<int>(model_.nodes.size()) - 1;
    model_.scenes[0].nodes.push_back(index);
    return index;
}

int GltfWriter::addMeshNode(int mesh, const Transform& transform, const std::string& name) {
    if (mesh < 0 || mesh >= static_cast<int>(model_.meshes.size())) {
        return problem("node" + named(name) + ": mesh " + std::to_string(mesh) + " does not exist");
    }
    tinygltf::Node n;
    n.name = name;
    n.mesh = mesh;
    const int index = addNode(std::move(n), transform);
    if (index >= 0) {
        contents_.instanceMeshes.push_back(mesh);
        contents_.bounds.extend(meshBounds_[mesh].transformed(transform.matrix()));
    }
    return index;
}

int GltfWriter::addCamera(const CameraDesc& c, const Transform& transform) {
    if (const std::string p = cameraProblem(c); !p.empty()) {
        return problem("camera" + named(c.name) + ": " + p);
    }
    tinygltf::Camera cam;
    cam.name = c.name;
    if (c.type == ProjectionType::Perspective) {
        cam.type = "perspective";
        cam.perspective.yfov = tidy(c.yfov);
        cam.perspective.aspectRatio = tidy(c.aspect);
        cam.perspective.znear = tidy(c.znear);
        cam.perspective.zfar = tidy(c.zfar);
    } else {
        cam.type = "orthographic";
        cam.orthographic.xmag = tidy(c.xmag);
        cam.orthographic.ymag = tidy(c.ymag);
        cam.orthographic.znear = tidy(c.znear);
        cam.orthographic.zfar = tidy(c.zfar);
    }
    model_.cameras.push_back(std::move(cam));
    tinygltf::Node n;
    n.name = c.name;
    n.camera = static_cast<int>(model_.cameras.size()) - 1;
    const int index = addNode(std::move(n), transform);
    if (index >= 0) {
        contents_.cameras.push_back(
            {c, transform.translation, transform.forward(), transform.up(), transform.matrix()});
    }
    return index;
}

int GltfWriter::addLight(const LightDesc& l, const Transform& transform) {
    if (const std::string p = lightProblem(l); !p.empty()) {
        return problem("light" + named(l.name) + ": " + p);
    }
    tinygltf::Light light;
    light.name = l.name;
    light.type = lightTypeName(l.type);
    light.color = {tidy(l.colour.r), tidy(l.colour.g), tidy(l.colour.b)};
    light.intensity = tidy(l.intensity);
    light.range = tidy(l.range);
    light.spot.innerConeAngle = tidy(l.innerConeAngle);
    light.spot.outerConeAngle = tidy(l.outerConeAngle);
    model_.lights.push_back(std::move(light));
    useExtension(kLightsPunctual);
    tinygltf::Node n;
    n.name = l.name;
    n.extensions[kLightsPunctual] = tinygltf::Value(
        tinygltf::Value::Object{{"light", tinygltf::Value(static_cast<int>(model_.lights.size()) - 1)}});
    const int index = addNode(std::move(n), transform);
    if (index >= 0) {
        contents_.lights.push_back({l, transform.translation, transform.forward()});
    }
    return index;
}

bool GltfWriter::write(const fs::path& file, std::string& error) const {
    if (!problems_.empty()) {
        error = "the scene for '" + file.string() + "' has " + std::to_string(problems_.size()) +
                " problem(s), nothing written:";
        for (const std::string& p : problems_) {
            error += "\n  " + p;
        }
        return false;
    }
    const std::string ext = lowerExtension(file);
    if (ext != ".gltf" && ext != ".glb") {
        error = "cannot write '" + file.string() + "': the name must end in .gltf or .glb";
        return false;
    }
    const bool binary = ext == ".glb";
    tinygltf::Model out = model_;
    if (out.buffers[0].data.empty()) {
        out.buffers.clear(); // tinygltf would write an empty buffer, which its own reader refuses
    }
    tinygltf::TinyGLTF gltf;
    std::ostringstream stream;
    if (!gltf.WriteGltfSceneToStream(&out, stream, !binary, binary)) {
        error = "cannot write '" + file.string() + "': tinygltf could not serialise the model";
        return false;
    }
    return writeAtomically(file, stream.str(), error);
}

} // namespace ppfx::deferred::testscenes
