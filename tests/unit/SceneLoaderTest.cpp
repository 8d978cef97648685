// The glTF load stage: scenes written here with tinygltf's own writer (so every case is a real glTF file in
// each of its forms), the shared Khronos-style light scenes, and one test per diagnostic code.
#include "scene/SceneLoader.h"

#include "DiagnosticMatchers.h"
#include "TestSupport.h"
#include "image/ImageFile.h"
#include "scene/GeometryFixups.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <iterator>
#include <tiny_gltf.h>

namespace ppfx::deferred {
namespace {

namespace fs = std::filesystem;
using test::countCode;

// Builds small glTF models in memory, one buffer, and writes them with tinygltf.
class TestModel {
public:
    tinygltf::Model model;

    TestModel() {
        model.asset.version = "2.0";
        model.asset.generator = "ppfx tests";
        model.buffers.emplace_back();
        model.scenes.emplace_back();
        model.defaultScene = 0;
    }

    int addView(const void* data, std::size_t bytes, int target = 0) {
        std::vector<unsigned char>& buf = model.buffers[0].data;
        buf.resize((buf.size() + 3) & ~std::size_t{3}); // glTF wants 4-byte aligned accessors
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buf.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buf.insert(buf.end(), p, p + bytes);
        model.bufferViews.push_back(view);
        return static_cast<int>(model.bufferViews.size()) - 1;
    }

    int addFloats(const std::vector<float>& v, int type) {
        const int n = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type));
        tinygltf::Accessor a;
        a.bufferView = addView(v.data(), v.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.type = type;
        a.count = v.size() / n;
        model.accessors.push_back(a);
        return static_cast<int>(model.accessors.size()) - 1;
    }

    int addIndices(const std::vector<std::uint16_t>& v) {
        tinygltf::Accessor a;
        a.bufferView = addView(v.data(), v.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        a.type = TINYGLTF_TYPE_SCALAR;
        a.count = v.size();
        model.accessors.push_back(a);
        return static_cast<int>(model.accessors.size()) - 1;
    }

    // A mesh of one primitive; uv and normals may be empty.
    int addMesh(const std::vector<float>& pos, const std::vector<float>& nrm, const std::vector<float>& uv,
                const std::vector<std::uint16_t>& idx, int material, int mode = TINYGLTF_MODE_TRIANGLES) {
        tinygltf::Primitive p;
        p.attributes["POSITION"] = addFloats(pos, TINYGLTF_TYPE_VEC3);
        if (!nrm.empty()) {
            p.attributes["NORMAL"] = addFloats(nrm, TINYGLTF_TYPE_VEC3);
        }
        if (!uv.empty()) {
            p.attributes["TEXCOORD_0"] = addFloats(uv, TINYGLTF_TYPE_VEC2);
        }
        if (!idx.empty()) {
            p.indices = addIndices(idx);
        }
        p.material = material;
        p.mode = mode;
        tinygltf::Mesh m;
        m.primitives.push_back(p);
        model.meshes.push_back(m);
        return static_cast<int>(model.meshes.size()) - 1;
    }

    int addPlane(int material = -1) {
        return addMesh({-1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1}, {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0},
                       {0, 0, 1, 0, 1, 1, 0, 1}, {0, 2, 1, 0, 3, 2}, material);
    }

    // A unit cube of 24 vertices (own normals per face) and 36 indices.
    int addCube(int material) {
        std::vector<float> pos, nrm, uv;
        std::vector<std::uint16_t> idx;
        for (int axis = 0; axis < 3; ++axis) {
            for (int sign : {-1, 1}) {
                glm::vec3 n(0.0f);
                n[axis] = static_cast<float>(sign);
                const glm::vec3 u = axis == 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
                const glm::vec3 v = glm::cross(n, u);
                const auto base = static_cast<std::uint16_t>(pos.size() / 3);
                for (int k = 0; k < 4; ++k) {
                    const float a = (k == 1 || k == 2) ? 1.0f : -1.0f;
                    const float b = k >= 2 ? 1.0f : -1.0f;
                    const glm::vec3 p = 0.5f * (n + a * u + b * v);
                    pos.insert(pos.end(), {p.x, p.y, p.z});
                    nrm.insert(nrm.end(), {n.x, n.y, n.z});
                    uv.insert(uv.end(), {0.5f * (a + 1), 0.5f * (b + 1)});
                }
                idx.insert(idx.end(), {base, std::uint16_t(base + 1), std::uint16_t(base + 2), base,
                                       std::uint16_t(base + 2), std::uint16_t(base + 3)});
            }
        }
        return addMesh(pos, nrm, uv, idx, material);
    }

    int addNode(tinygltf::Node n, int parent = -1) {
        model.nodes.push_back(std::move(n));
        const int index = static_cast<int>(model.nodes.size()) - 1;
        if (parent < 0) {
            model.scenes[0].nodes.push_back(index);
        } else {
            model.nodes[parent].children.push_back(index);
        }
        return index;
    }
    int addMeshNode(int mesh, int parent = -1) {
        tinygltf::Node n;
        n.mesh = mesh;
        return addNode(n, parent);
    }

    // An RGBA8 texture: written beside the .gltf when uri is given (and images are not embedded), else a data
    // URI or, for .glb, inside the binary chunk.
    int addTexture(int w, int h, const std::vector<unsigned char>& rgba, const std::string& uri = {}) {
        tinygltf::Image img;
        img.width = w;
        img.height = h;
        img.component = 4;
        img.bits = 8;
        img.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        img.image = rgba;
        img.uri = uri;
        img.mimeType = "image/png";
        model.images.push_back(img);
        tinygltf::Texture t;
        t.source = static_cast<int>(model.images.size()) - 1;
        model.textures.push_back(t);
        return static_cast<int>(model.textures.size()) - 1;
    }

    // An image stored in a buffer view (how .glb files usually carry images).
    int addBufferViewTexture(const std::vector<unsigned char>& encoded, const std::string& mime) {
        tinygltf::Image img;
        img.bufferView = addView(encoded.data(), encoded.size());
        img.mimeType = mime;
        model.images.push_back(img);
        tinygltf::Texture t;
        t.source = static_cast<int>(model.images.size()) - 1;
        model.textures.push_back(t);
        return static_cast<int>(model.textures.size()) - 1;
    }

    int addMaterial(tinygltf::Material m) {
        model.materials.push_back(std::move(m));
        return static_cast<int>(model.materials.size()) - 1;
    }

    int addLight(tinygltf::Light l, tinygltf::Node node) {
        model.lights.push_back(std::move(l));
        tinygltf::Value::Object ext;
        ext["light"] = tinygltf::Value(static_cast<int>(model.lights.size()) - 1);
        node.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
        return addNode(node);
    }

    enum class Form { Separate, Embedded, Binary };

    fs::path write(const fs::path& dir, const std::string& stem, Form form = Form::Separate) const {
        const fs::path file = dir / (stem + (form == Form::Binary ? ".glb" : ".gltf"));
        tinygltf::Model out = model;
        if (out.buffers[0].data.empty()) {
            out.buffers.clear(); // tinygltf would write an empty .bin, which its reader refuses
        }
        const bool embed = form != Form::Separate;
        if (!embed) {
            // tinygltf's writer leaves separate images unwritten here, so the project's writer makes the
            // PNGs.
            for (std::size_t i = 0; i < out.images.size(); ++i) {
                tinygltf::Image& img = out.images[i];
                if (img.image.empty()) {
                    continue;
                }
                if (img.uri.empty()) {
                    img.uri = stem + "_image" + std::to_string(i) + ".png";
                }
                image::Image px = image::Image::allocate(img.width, img.height, 4, image::PixelType::U8,
                                                         image::Encoding::Srgb);
                std::memcpy(px.pixels.data(), img.image.data(), px.byteSize());
                Diagnostics diags;
                EXPECT_TRUE(image::writeImageAtomic(px, (dir / img.uri).string(), diags))
                    << formatDiagnostics(diags);
                img.image.clear();
            }
        }
        tinygltf::TinyGLTF writer;
        EXPECT_TRUE(
            writer.WriteGltfSceneToFile(&out, file.string(), embed, embed, true, form == Form::Binary))
            << file;
        return file;
    }
};

std::vector<unsigned char> checker(int w, int h) {
    std::vector<unsigned char> px;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const unsigned char v = ((x + y) % 2) ? 200 : 10;
            px.insert(px.end(),
                      {v, static_cast<unsigned char>(x * 40), static_cast<unsigned char>(y * 40), 255});
        }
    }
    return px;
}

tinygltf::Value::Object object(std::initializer_list<std::pair<const std::string, tinygltf::Value>> items) {
    return tinygltf::Value::Object(items);
}

tinygltf::Node translated(double x, double y, double z) {
    tinygltf::Node n;
    n.translation = {x, y, z};
    return n;
}

std::optional<Scene> load(const fs::path& file, Diagnostics& diags, const SceneLoadOptions& options = {}) {
    std::optional<Scene> scene = loadScene(file.string(), diags, options);
    return scene;
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

#define EXPECT_VEC3_NEAR(a, b, tol)                                                                          \
    do {                                                                                                     \
        const glm::vec3 va_ = (a), vb_ = (b);                                                                \
        EXPECT_NEAR(va_.x, vb_.x, tol);                                                                      \
        EXPECT_NEAR(va_.y, vb_.y, tol);                                                                      \
        EXPECT_NEAR(va_.z, vb_.z, tol);                                                                      \
    } while (0)

// Loads and expects failure with the code (or, for warnings, success with it), naming the file.
::testing::AssertionResult failsWith(const fs::path& file, const char* code, bool warningOnly = false) {
    Diagnostics diags;
    const auto scene = loadScene(file.string(), diags);
    if (warningOnly ? !scene : scene.has_value()) {
        return ::testing::AssertionFailure() << (scene ? "loaded" : "failed") << "; got:\n"
                                             << formatDiagnostics(diags);
    }
    for (const Diagnostic& d : diags.all()) {
        if (d.code == code && d.location.file == file.string() &&
            d.severity == (warningOnly ? Severity::Warning : Severity::Error)) {
            return ::testing::AssertionSuccess() << formatDiagnostic(d);
        }
    }
    return ::testing::AssertionFailure() << "no " << code << " naming " << file << "; got:\n"
                                         << formatDiagnostics(diags);
}

::testing::AssertionResult messageHas(const fs::path& file, const char* code, const std::string& text) {
    Diagnostics diags;
    (void)loadScene(file.string(), diags);
    for (const Diagnostic& d : diags.all()) {
        if (d.code == code && d.message.find(text) != std::string::npos) {
            return ::testing::AssertionSuccess();
        }
    }
    return ::testing::AssertionFailure() << "no " << code << " mentioning '" << text << "'; got:\n"
                                         << formatDiagnostics(diags);
}

// ---- good scenes ----

TEST(SceneLoader, PlaneHasItsCountsAndBounds) {
    TestModel m;
    m.addMeshNode(m.addPlane());
    Diagnostics diags;
    const auto scene = load(m.write(test::scratchDir("scene-plane"), "plane"), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    ASSERT_EQ(scene->instances().size(), 1u);
    const MeshGeometry& g = *scene->instances()[0].geometry;
    EXPECT_EQ(g.vertexCount(), 4u);
    EXPECT_EQ(g.indices.size(), 6u);
    EXPECT_EQ(g.normals.size(), 12u);
    EXPECT_EQ(g.uv0.size(), 8u);
    EXPECT_TRUE(g.tangents.empty()); // no normal map, no tangents
    EXPECT_EQ(g.indices[1], 2u);
    EXPECT_VEC3_NEAR(scene->bounds().min, glm::vec3(-1, 0, -1), 0.0f);
    EXPECT_VEC3_NEAR(scene->bounds().max, glm::vec3(1, 0, 1), 0.0f);
    // No material: glTF's default (white, metallic 1, roughness 1) is appended.
    ASSERT_EQ(scene->materials().size(), 1u);
    EXPECT_EQ(scene->instances()[0].material, 0);
    EXPECT_FLOAT_EQ(scene->materials()[0].diffuseColour.r, 0.0f);
    EXPECT_FLOAT_EQ(scene->materials()[0].specularColour.r, 1.0f);
    EXPECT_FLOAT_EQ(scene->materials()[0].specularExponent, 1.0f);
}

TEST(SceneLoader, EmbeddedAndBinaryFormsLoadTheSameGeometry) {
    const fs::path dir = test::scratchDir("scene-forms");
    TestModel m;
    const int tex = m.addTexture(2, 2, checker(2, 2));
    tinygltf::Material mat;
    mat.pbrMetallicRoughness.baseColorTexture.index = tex;
    m.addMeshNode(m.addCube(m.addMaterial(mat)));
    for (TestModel::Form form : {TestModel::Form::Embedded, TestModel::Form::Binary}) {
        const fs::path file =
            m.write(dir, form == TestModel::Form::Binary ? "cube-bin" : "cube-embedded", form);
        if (form == TestModel::Form::Embedded) {
            // Nothing beside the file: the buffer and the image are data: URIs.
            std::ifstream in(file);
            const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            EXPECT_NE(text.find("data:application/octet-stream;base64,"), std::string::npos);
            EXPECT_NE(text.find("data:image/png;base64,"), std::string::npos);
        }
        Diagnostics diags;
        const auto scene = load(file, diags);
        ASSERT_TRUE(scene) << file << "\n" << formatDiagnostics(diags);
        ASSERT_EQ(scene->instances().size(), 1u);
        EXPECT_EQ(scene->instances()[0].geometry->vertexCount(), 24u);
        EXPECT_EQ(scene->instances()[0].geometry->indices.size(), 36u);
        ASSERT_EQ(scene->textures().size(), 1u);
        const image::Image& img = scene->textures()[0].image;
        ASSERT_EQ(img.width, 2);
        EXPECT_EQ(img.channels, 4);
        EXPECT_EQ(img.type, image::PixelType::U8);
        EXPECT_NEAR(img.sample(1, 0, 0), 200.0f / 255.0f, 1e-6f);
        EXPECT_NEAR(img.sample(1, 0, 1), 40.0f / 255.0f, 1e-6f);
    }
}

TEST(SceneLoader, ImageInABufferViewOfAGlbIsDecoded) {
    const fs::path dir = test::scratchDir("scene-bufferview-image");
    // Encode a real PNG with the project's writer, then store its bytes in the glb's binary chunk.
    image::Image px = image::Image::allocate(3, 2, 4, image::PixelType::U8, image::Encoding::Srgb);
    for (int i = 0; i < 24; ++i) {
        px.pixels[i] = static_cast<std::byte>(i * 10);
    }
    Diagnostics writeDiags;
    ASSERT_TRUE(image::writeImageAtomic(px, (dir / "tex.png").string(), writeDiags));
    std::ifstream in(dir / "tex.png", std::ios::binary);
    const std::vector<unsigned char> png((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
    TestModel m;
    tinygltf::Material mat;
    mat.emissiveTexture.index = m.addBufferViewTexture(png, "image/png");
    mat.emissiveFactor = {1, 1, 1};
    m.addMeshNode(m.addPlane(m.addMaterial(mat)));
    Diagnostics diags;
    const auto scene = load(m.write(dir, "panel", TestModel::Form::Binary), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    ASSERT_EQ(scene->textures().size(), 1u);
    EXPECT_EQ(scene->textures()[0].image.width, 3);
    EXPECT_EQ(scene->textures()[0].image.height, 2);
    EXPECT_NEAR(scene->textures()[0].image.sample(2, 1, 3), 230.0f / 255.0f, 1e-6f);
    EXPECT_TRUE(scene->materials()[0].emissiveMap.srgb);
    EXPECT_TRUE(scene->textures()[0].usedAsColour);
}

TEST(SceneLoader, ChildUnderRotatedParentGetsTheComposedWorldMatrix) {
    TestModel m;
    const int mesh = m.addPlane();
    tinygltf::Node parent = translated(1, 2, 0); // off the rotation axis, so T*R and R*T differ
    const glm::quat q = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)); // +X turns to -Z
    parent.rotation = {q.x, q.y, q.z, q.w};
    parent.mesh = mesh;
    const int p = m.addNode(parent);
    tinygltf::Node child = translated(3, 0, 0);
    child.scale = {0.5, 0.5, 0.5};
    child.mesh = mesh;
    const int c = m.addNode(child, p);
    tinygltf::Node grandchild;
    grandchild.matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 4, 1}; // column-major: translate z by 4
    grandchild.mesh = mesh;
    m.addNode(grandchild, c);
    Diagnostics diags;
    const auto scene = load(m.write(test::scratchDir("scene-nested"), "nested"), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    ASSERT_EQ(scene->instances().size(), 3u);
    // One geometry shared by three instances.
    EXPECT_EQ(scene->instances()[0].geometry, scene->instances()[2].geometry);
    EXPECT_VEC3_NEAR(apply(scene->instances()[0].world, glm::vec3(1, 0, 0)), glm::vec3(1, 2, -1), 1e-5f);
    EXPECT_VEC3_NEAR(apply(scene->instances()[1].world, glm::vec3(0)), glm::vec3(1, 2, -3), 1e-5f);
    // The child's scale applies before the parent's rotation: its +X corner moves 0.5 along world -Z.
    EXPECT_VEC3_NEAR(apply(scene->instances()[1].world, glm::vec3(1, 0, 0)), glm::vec3(1, 2, -3.5f), 1e-5f);
    // Grandchild: local z 4, scaled by 0.5 -> 2 along the child's z, which the parent turned to +X.
    EXPECT_VEC3_NEAR(apply(scene->instances()[2].world, glm::vec3(0)), glm::vec3(3, 2, -3), 1e-5f);
    // World bounds: the child plane spans x in [0.5, 1.5] and z in [-3.5, -2.5].
    EXPECT_NEAR(scene->instances()[1].bounds.min.z, -3.5f, 1e-5f);
    EXPECT_NEAR(scene->instances()[1].bounds.max.x, 1.5f, 1e-5f);
    EXPECT_NEAR(scene->bounds().min.z, -3.5f, 1e-5f);
}

TEST(SceneLoader, CubeWithNormalMapGetsTangentsAndADataTexture) {
    const fs::path dir = test::scratchDir("scene-normalmap");
    TestModel m;
    const int normal = m.addTexture(2, 2, std::vector<unsigned char>(16, 128), "normal.png");
    tinygltf::Material mat;
    mat.normalTexture.index = normal;
    mat.normalTexture.scale = 0.75;
    m.addMeshNode(m.addCube(m.addMaterial(mat)));
    const fs::path file = m.write(dir, "cube");
    ASSERT_TRUE(fs::exists(dir / "normal.png")); // a separate file, read through OpenImageIO
    Diagnostics diags;
    const auto scene = load(file, diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    const SceneMaterial& mm = scene->materials()[0];
    ASSERT_TRUE(mm.normalMap.present());
    EXPECT_FALSE(mm.normalMap.srgb);
    EXPECT_FLOAT_EQ(mm.normalMap.scale, 0.75f);
    EXPECT_TRUE(scene->textures()[0].usedAsData);
    EXPECT_FALSE(scene->textures()[0].usedAsColour);
    EXPECT_EQ(scene->textures()[0].image.channels, 4);
    EXPECT_NEAR(scene->textures()[0].image.sample(1, 1, 2), 128.0f / 255.0f, 1e-6f);
    const MeshGeometry& g = *scene->instances()[0].geometry;
    ASSERT_EQ(g.tangents.size(), 4 * g.vertexCount());
    for (std::size_t i = 0; i < g.vertexCount(); ++i) {
        const glm::vec3 t(g.tangents[4 * i], g.tangents[4 * i + 1], g.tangents[4 * i + 2]);
        const glm::vec3 n(g.normals[3 * i], g.normals[3 * i + 1], g.normals[3 * i + 2]);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-5f);
        EXPECT_EQ(std::abs(g.tangents[4 * i + 3]), 1.0f);
    }
}

TEST(SceneLoader, GeneratedTangentsPointTheBitangentUpTheImage) {
    // A quad facing +Z with u to the right and v down the image (glTF's image convention): the tangent is +X
    // and cross(n, t) * w must be +Y, the direction a normal map's green channel means.
    MeshGeometry g;
    g.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    g.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    g.uv0 = {0, 1, 1, 1, 1, 0, 0, 0};
    g.indices = {0, 1, 2, 0, 2, 3};
    computeTangents(g);
    ASSERT_EQ(g.tangents.size(), 16u);
    for (std::size_t i = 0; i < 4; ++i) {
        const glm::vec3 t(g.tangents[4 * i], g.tangents[4 * i + 1], g.tangents[4 * i + 2]);
        const glm::vec3 b = glm::cross(glm::vec3(0, 0, 1), t) * g.tangents[4 * i + 3];
        EXPECT_NEAR(t.x, 1.0f, 1e-6f);
        EXPECT_NEAR(b.y, 1.0f, 1e-6f);
    }
    // Mirrored texture (v up the quad): the sign flips, the bitangent still follows the image's up.
    g.uv0 = {0, 0, 1, 0, 1, 1, 0, 1};
    computeTangents(g);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(g.tangents[4 * i + 3], -1.0f);
    }
}

TEST(SceneLoader, TwoSidedLeafWithAlphaMask) {
    TestModel m;
    tinygltf::Material leaf;
    leaf.name = "leaf";
    leaf.alphaMode = "MASK";
    leaf.alphaCutoff = 0.3;
    leaf.doubleSided = true;
    leaf.pbrMetallicRoughness.baseColorFactor = {0.2, 0.6, 0.1, 0.9};
    leaf.pbrMetallicRoughness.metallicFactor = 0.0;
    leaf.pbrMetallicRoughness.roughnessFactor = 0.5;
    leaf.pbrMetallicRoughness.baseColorTexture.index = m.addTexture(2, 2, checker(2, 2));
    tinygltf::Material glass;
    glass.alphaMode = "BLEND";
    m.addMeshNode(m.addPlane(m.addMaterial(leaf)));
    m.addMeshNode(m.addPlane(m.addMaterial(glass)));
    Diagnostics diags;
    const auto scene =
        load(m.write(test::scratchDir("scene-leaf"), "leaf", TestModel::Form::Embedded), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    const SceneMaterial& l = scene->materials()[0];
    EXPECT_EQ(l.name, "leaf");
    EXPECT_EQ(l.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(l.alphaCutoff, 0.3f);
    EXPECT_TRUE(l.doubleSided);
    EXPECT_FLOAT_EQ(l.opacity, 0.9f);
    EXPECT_TRUE(l.diffuseMap.present());
    EXPECT_TRUE(l.diffuseMap.srgb);
    // The PBR mapping for a rough dielectric.
    EXPECT_FLOAT_EQ(l.diffuseColour.g, 0.6f);
    EXPECT_FLOAT_EQ(l.specularColour.g, 0.04f);
    EXPECT_FLOAT_EQ(l.specularExponent, 30.0f);
    EXPECT_EQ(scene->materials()[1].alphaMode, AlphaMode::Blend);
    EXPECT_FALSE(scene->materials()[1].doubleSided);
}

TEST(SceneLoader, MetallicMaterialMapsToColouredSpecular) {
    TestModel m;
    tinygltf::Material gold;
    gold.pbrMetallicRoughness.baseColorFactor = {1.0, 0.8, 0.3, 1.0};
    gold.pbrMetallicRoughness.metallicFactor = 1.0;
    gold.pbrMetallicRoughness.roughnessFactor = 0.25;
    gold.pbrMetallicRoughness.metallicRoughnessTexture.index = m.addTexture(1, 1, {0, 128, 255, 255});
    m.addMeshNode(m.addPlane(m.addMaterial(gold)));
    Diagnostics diags;
    const auto scene =
        load(m.write(test::scratchDir("scene-gold"), "gold", TestModel::Form::Embedded), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    const SceneMaterial& g = scene->materials()[0];
    EXPECT_FLOAT_EQ(g.diffuseColour.r, 0.0f);
    EXPECT_FLOAT_EQ(g.specularColour.g, 0.8f);
    EXPECT_NEAR(g.specularExponent, 510.0f, 1e-3f); // 2 / 0.25^4 - 2
    EXPECT_FLOAT_EQ(g.metallic, 1.0f);
    EXPECT_FLOAT_EQ(g.roughness, 0.25f);
    EXPECT_TRUE(g.metallicRoughnessMap.present());
    EXPECT_FALSE(g.metallicRoughnessMap.srgb);
}

TEST(SceneLoader, EmissivePanelWithSeedExtras) {
    const fs::path dir = test::scratchDir("scene-emissive");
    image::Image height = image::Image::allocate(4, 4, 1, image::PixelType::U8, image::Encoding::Srgb);
    Diagnostics writeDiags;
    ASSERT_TRUE(image::writeImageAtomic(height, (dir / "maps" / "height.png").string(), writeDiags) ||
                (fs::create_directories(dir / "maps") &&
                 image::writeImageAtomic(height, (dir / "maps" / "height.png").string(), writeDiags)))
        << formatDiagnostics(writeDiags);
    TestModel m;
    tinygltf::Material panel;
    panel.emissiveFactor = {1.0, 0.5, 0.25};
    panel.extensions["KHR_materials_emissive_strength"] =
        tinygltf::Value(object({{"emissiveStrength", tinygltf::Value(4.0)}}));
    panel.emissiveTexture.index = m.addTexture(1, 1, {255, 255, 255, 255});
    const int glowTex = m.addTexture(1, 1, {100, 0, 0, 255});
    panel.extras = tinygltf::Value(object({{"Glow", tinygltf::Value(0.7)},
                                           {"GlowMap", tinygltf::Value(glowTex)},
                                           {"HeightMap", tinygltf::Value(std::string("maps/height.png"))},
                                           {"ParallaxScale", tinygltf::Value(0.02)},
                                           {"IndexOfRefraction", tinygltf::Value(1.33)},
                                           {"FresnelReflectionPower", tinygltf::Value(3)},
                                           {"ReflectionMap", tinygltf::Value(glowTex)},
                                           {"LightMap", tinygltf::Value(std::string("maps/height.png"))}}));
    m.model.extensionsUsed.push_back("KHR_materials_emissive_strength");
    m.addMeshNode(m.addPlane(m.addMaterial(panel)));
    Diagnostics diags;
    const auto scene = load(m.write(dir, "panel", TestModel::Form::Embedded), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    const SceneMaterial& p = scene->materials()[0];
    EXPECT_VEC3_NEAR(p.emissiveColour, glm::vec3(4.0f, 2.0f, 1.0f), 1e-6f);
    EXPECT_TRUE(p.emissiveMap.srgb);
    EXPECT_FLOAT_EQ(p.glow, 0.7f);
    EXPECT_EQ(p.glowMap.texture, glowTex);
    EXPECT_FALSE(p.glowMap.srgb);
    EXPECT_TRUE(p.reflectionMap.srgb);
    EXPECT_FLOAT_EQ(p.parallaxScale, 0.02f);
    EXPECT_FLOAT_EQ(p.indexOfRefraction, 1.33f);
    EXPECT_FLOAT_EQ(p.fresnelReflectionPower, 3.0f);
    // The height map file became a third texture, used as data; the light map reuses it as colour.
    ASSERT_EQ(scene->textures().size(), 3u);
    EXPECT_EQ(p.heightMap.texture, 2);
    EXPECT_EQ(p.lightMap.texture, 2);
    EXPECT_TRUE(scene->textures()[2].usedAsData);
    EXPECT_TRUE(scene->textures()[2].usedAsColour);
    EXPECT_EQ(scene->textures()[2].image.channels, 4);
    // A height map asks for tangents.
    EXPECT_FALSE(scene->instances()[0].geometry->tangents.empty());
}

TEST(SceneLoader, LightsOfEachType) {
    TestModel m;
    m.addMeshNode(m.addPlane());
    tinygltf::Light point;
    point.type = "point";
    point.name = "bulb";
    point.color = {1.0, 0.5, 0.25};
    point.intensity = 40.0;
    point.range = 5.0;
    m.addLight(point, translated(1, 2, 3));
    tinygltf::Light spot;
    spot.type = "spot";
    spot.spot.innerConeAngle = 0.2;
    spot.spot.outerConeAngle = 0.6;
    spot.intensity = 100.0;
    const int projector = m.addTexture(1, 1, {255, 0, 0, 255});
    spot.extras = tinygltf::Value(object({{"ProjectiveTexture", tinygltf::Value(projector)}}));
    tinygltf::Node spotNode = translated(0, 5, 0);
    const glm::quat down = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0)); // -Z turns to -Y
    spotNode.rotation = {down.x, down.y, down.z, down.w};
    m.addLight(spot, spotNode);
    tinygltf::Light sun;
    sun.type = "directional";
    sun.intensity = 3.0;
    tinygltf::Node sunNode;
    const glm::quat tilt = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)); // -Z turns to -X
    sunNode.rotation = {tilt.x, tilt.y, tilt.z, tilt.w};
    m.addLight(sun, sunNode);
    Diagnostics diags;
    const auto scene = load(m.write(test::scratchDir("scene-lights"), "lights"), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    ASSERT_EQ(scene->lights().size(), 3u);
    const SceneLight& b = scene->lights()[0];
    EXPECT_EQ(b.type, LightType::Point);
    EXPECT_EQ(b.name, "bulb");
    EXPECT_VEC3_NEAR(b.colour, glm::vec3(1.0f, 0.5f, 0.25f), 0.0f);
    EXPECT_FLOAT_EQ(b.intensity, 40.0f);
    EXPECT_FLOAT_EQ(b.range, 5.0f);
    EXPECT_VEC3_NEAR(b.position, glm::vec3(1, 2, 3), 1e-6f);
    const SceneLight& s = scene->lights()[1];
    EXPECT_EQ(s.type, LightType::Spot);
    EXPECT_FLOAT_EQ(s.innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(s.outerConeAngle, 0.6f);
    EXPECT_FLOAT_EQ(s.range, 0.0f); // unlimited
    EXPECT_VEC3_NEAR(s.direction, glm::vec3(0, -1, 0), 1e-6f);
    EXPECT_VEC3_NEAR(s.position, glm::vec3(0, 5, 0), 1e-6f);
    EXPECT_EQ(s.projectiveTexture.texture, projector);
    EXPECT_TRUE(s.projectiveTexture.srgb);
    const SceneLight& d = scene->lights()[2];
    EXPECT_EQ(d.type, LightType::Directional);
    EXPECT_VEC3_NEAR(d.direction, glm::vec3(-1, 0, 0), 1e-6f);
    EXPECT_VEC3_NEAR(d.colour, glm::vec3(1.0f), 0.0f); // glTF's default white
}

TEST(SceneLoader, CamerasOfEachType) {
    TestModel m;
    m.addMeshNode(m.addPlane());
    tinygltf::Camera persp;
    persp.type = "perspective";
    persp.name = "lens";
    persp.perspective.yfov = 0.9;
    persp.perspective.aspectRatio = 1.5;
    persp.perspective.znear = 0.1;
    persp.perspective.zfar = 100.0;
    tinygltf::Camera ortho;
    ortho.type = "orthographic";
    ortho.orthographic.xmag = 2.0;
    ortho.orthographic.ymag = 1.0;
    ortho.orthographic.znear = 0.01;
    ortho.orthographic.zfar = 50.0;
    m.model.cameras = {persp, ortho};
    tinygltf::Node a = translated(0, 1, 10);
    a.camera = 0;
    m.addNode(a);
    tinygltf::Node rig = translated(5, 0, 0);
    const int r = m.addNode(rig);
    tinygltf::Node b = translated(0, 0, 2);
    b.camera = 1;
    m.addNode(b, r);
    Diagnostics diags;
    const auto scene =
        load(m.write(test::scratchDir("scene-cameras"), "cameras", TestModel::Form::Binary), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    ASSERT_EQ(scene->cameras().size(), 2u);
    const SceneCamera& p = scene->cameras()[0];
    EXPECT_EQ(p.type, ProjectionType::Perspective);
    EXPECT_EQ(p.name, "lens");
    EXPECT_FLOAT_EQ(p.yfov, 0.9f);
    EXPECT_FLOAT_EQ(p.aspect, 1.5f);
    EXPECT_FLOAT_EQ(p.znear, 0.1f);
    EXPECT_FLOAT_EQ(p.zfar, 100.0f);
    EXPECT_VEC3_NEAR(p.position(), glm::vec3(0, 1, 10), 1e-6f);
    const SceneCamera& o = scene->cameras()[1];
    EXPECT_EQ(o.type, ProjectionType::Orthographic);
    EXPECT_FLOAT_EQ(o.xmag, 2.0f);
    EXPECT_FLOAT_EQ(o.ymag, 1.0f);
    EXPECT_FLOAT_EQ(o.zfar, 50.0f);
    EXPECT_VEC3_NEAR(o.position(), glm::vec3(5, 0, 2), 1e-6f);
}

TEST(SceneLoader, StripsFansAndFlatNormals) {
    TestModel m;
    // A strip of two triangles and a fan of two, neither with normals.
    m.addMeshNode(
        m.addMesh({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {}, {}, {}, -1, TINYGLTF_MODE_TRIANGLE_STRIP));
    m.addMeshNode(m.addMesh({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {}, {}, {0, 1, 2, 3}, -1,
                            TINYGLTF_MODE_TRIANGLE_FAN));
    Diagnostics diags;
    const auto scene = load(m.write(test::scratchDir("scene-strips"), "strips"), diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    for (const MeshInstance& inst : scene->instances()) {
        const MeshGeometry& g = *inst.geometry;
        EXPECT_EQ(g.triangleCount(), 2u);
        EXPECT_EQ(g.vertexCount(), 6u); // flat normals give each corner its own vertex
        for (std::size_t i = 0; i < g.vertexCount(); ++i) {
            // Counter-clockwise seen from +Z, strips' odd triangles included.
            EXPECT_FLOAT_EQ(g.normals[3 * i + 2], 1.0f) << inst.name << " vertex " << i;
        }
    }
}

TEST(SceneLoader, EnvironmentImageFromOptionsOrExtras) {
    const fs::path dir = test::scratchDir("scene-env");
    const fs::path exr = test::testDataDir() / "sample-hdr.exr";
    ASSERT_TRUE(fs::exists(exr));
    fs::copy_file(exr, dir / "sky.exr");
    TestModel m;
    m.addMeshNode(m.addPlane());
    m.model.extras = tinygltf::Value(object({{"EnvironmentMap", tinygltf::Value(std::string("sky.exr"))}}));
    const fs::path file = m.write(dir, "env");
    Diagnostics diags;
    const auto scene = load(file, diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    ASSERT_TRUE(scene->environment().has_value());
    EXPECT_TRUE(image::isFloat(scene->environment()->type));
    EXPECT_EQ(scene->environment()->encoding, image::Encoding::Linear);

    SceneLoadOptions options;
    options.environmentPath = exr.string();
    Diagnostics diags2;
    EXPECT_TRUE(load(file, diags2, options));
}

// ---- shared and installed scenes ----

TEST(SceneLoaderShared, PointLightsScene) {
    const fs::path file = test::sharedDataDir() / "gltf/lights/Point/LightsPoint.gltf";
    if (!fs::exists(file)) {
        GTEST_SKIP() << file << " is absent (../shared/data is not beside this checkout)";
    }
    Diagnostics diags;
    const auto scene = load(file, diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
    ASSERT_EQ(scene->instances().size(), 1u);
    EXPECT_EQ(scene->instances()[0].geometry->vertexCount(), 4u);
    EXPECT_EQ(scene->instances()[0].geometry->indices.size(), 6u);
    EXPECT_NEAR(scene->bounds().max.x, 5.0f, 1e-6f);
    ASSERT_EQ(scene->lights().size(), 3u);
    for (const SceneLight& l : scene->lights()) {
        EXPECT_EQ(l.type, LightType::Point);
        EXPECT_FLOAT_EQ(l.intensity, 450.0f);
        EXPECT_FLOAT_EQ(l.range, 10.0f);
        EXPECT_NEAR(glm::length(l.colour), 0.8f, 1e-6f);
    }
    EXPECT_EQ(scene->lights()[0].name, "PointLightRed");
    EXPECT_TRUE(scene->cameras().empty());
}

TEST(SceneLoaderShared, SpotLightsScene) {
    const fs::path file = test::sharedDataDir() / "gltf/lights/Spot/LightsSpot.gltf";
    if (!fs::exists(file)) {
        GTEST_SKIP() << file << " is absent (../shared/data is not beside this checkout)";
    }
    Diagnostics diags;
    const auto scene = load(file, diags);
    ASSERT_TRUE(scene) << formatDiagnostics(diags);
    ASSERT_EQ(scene->lights().size(), 3u);
    const SceneLight& red = scene->lights()[0];
    EXPECT_EQ(red.type, LightType::Spot);
    EXPECT_NEAR(red.innerConeAngle, 0.31415927f, 1e-6f);
    EXPECT_NEAR(red.outerConeAngle, 0.52359879f, 1e-6f);
    EXPECT_VEC3_NEAR(red.position, glm::vec3(2, 5, 0), 1e-5f);
    EXPECT_VEC3_NEAR(red.direction, glm::vec3(0, -1, 0), 1e-5f); // rotated -90 degrees about X
    EXPECT_FLOAT_EQ(scene->lights()[2].range, 40.0f);
    // Every spot points at the plane below it.
    for (const SceneLight& l : scene->lights()) {
        EXPECT_LT(l.direction.y, -0.5f) << l.name;
    }
}

// Debian's assimp-testmodels (installed by the setup script where available) holds Khronos samples.
const fs::path kAssimpGltf2 = "/usr/share/assimp/models/glTF2";

TEST(SceneLoaderShared, BoxTexturedInAllForms) {
    if (!fs::exists(kAssimpGltf2 / "BoxTextured-glTF")) {
        GTEST_SKIP() << kAssimpGltf2 << " is absent (Debian package assimp-testmodels is not installed)";
    }
    for (const char* rel : {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Embedded/BoxTextured.gltf",
                            "BoxTextured-glTF-Binary/BoxTextured.glb"}) {
        const fs::path file = kAssimpGltf2 / rel;
        Diagnostics diags;
        const auto scene = load(file, diags);
        ASSERT_TRUE(scene) << file << "\n" << formatDiagnostics(diags);
        EXPECT_TRUE(diags.empty()) << formatDiagnostics(diags);
        ASSERT_EQ(scene->instances().size(), 1u) << file;
        EXPECT_EQ(scene->instances()[0].geometry->vertexCount(), 24u) << file;
        EXPECT_EQ(scene->instances()[0].geometry->indices.size(), 36u) << file;
        ASSERT_EQ(scene->textures().size(), 1u) << file;
        EXPECT_EQ(scene->textures()[0].image.width, 211) << file; // CesiumLogoFlat.png
        EXPECT_EQ(scene->textures()[0].image.channels, 4) << file;
        EXPECT_TRUE(scene->materials()[0].diffuseMap.srgb);
        // The box is the unit cube, turned by its node: still 1 across in every axis.
        EXPECT_NEAR(scene->bounds().size().x, 1.0f, 1e-5f) << file;
    }
}

TEST(SceneLoaderShared, AssimpBrokenSamplesGetTheirCodes) {
    if (!fs::exists(kAssimpGltf2 / "RecursiveNodes")) {
        GTEST_SKIP() << kAssimpGltf2 << " is absent (Debian package assimp-testmodels is not installed)";
    }
    EXPECT_TRUE(failsWith(kAssimpGltf2 / "RecursiveNodes/RecursiveNodes.gltf", "PPD013"));
    EXPECT_TRUE(failsWith(kAssimpGltf2 / "IndexOutOfRange/IndexOutOfRange.gltf", "PPD011"));
    EXPECT_TRUE(failsWith(kAssimpGltf2 / "MissingBin/BoxTextured.gltf", "PPD003"));
    EXPECT_TRUE(failsWith(kAssimpGltf2 / "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "PPD019"));
    EXPECT_TRUE(failsWith(kAssimpGltf2 / "TestNoRootNode/NoScene.gltf", "PPD012"));
    EXPECT_TRUE(failsWith(kAssimpGltf2 / "BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "PPD005"));
    EXPECT_TRUE(failsWith(kAssimpGltf2 / "IncorrectVertexArrays/Cube.gltf", "PPD011"));
    Diagnostics diags;
    const auto engine = load(kAssimpGltf2 / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", diags);
    ASSERT_TRUE(engine) << formatDiagnostics(diags);
    EXPECT_GT(engine->instances().size(), 29u); // 29 meshes, instanced by many nodes
}

// ---- bad input: one test per code ----

TEST(SceneLoaderErrors, PPD001MissingFileAndWrongExtension) {
    const fs::path dir = test::scratchDir("scene-err-001");
    EXPECT_TRUE(failsWith(dir / "nothing.gltf", "PPD001"));
    EXPECT_TRUE(failsWith(test::writeFile(dir / "scene.obj", "v 0 0 0\n"), "PPD001"));
    fs::create_directories(dir / "folder.gltf");
    EXPECT_TRUE(failsWith(dir / "folder.gltf", "PPD001"));
}

TEST(SceneLoaderErrors, PPD002MalformedJsonEmptyFileAndBadGlb) {
    const fs::path dir = test::scratchDir("scene-err-002");
    EXPECT_TRUE(
        failsWith(test::writeFile(dir / "broken.gltf", "{ \"asset\": { \"version\": \"2.0\" "), "PPD002"));
    EXPECT_TRUE(failsWith(test::writeFile(dir / "empty.gltf", ""), "PPD002"));
    EXPECT_TRUE(failsWith(test::writeFile(dir / "short.glb", std::string("glTF\x02\0\0\0", 8)), "PPD002"));
    TestModel m;
    m.addMeshNode(m.addPlane());
    tinygltf::Material odd;
    odd.alphaMode = "CUTOUT";
    m.model.meshes[0].primitives[0].material = m.addMaterial(odd);
    EXPECT_TRUE(messageHas(m.write(dir, "alpha"), "PPD002", "materials[0]: alphaMode 'CUTOUT'"));
}

TEST(SceneLoaderErrors, PPD003MissingBufferAndImageFiles) {
    const fs::path dir = test::scratchDir("scene-err-003");
    TestModel m;
    m.addMeshNode(m.addPlane());
    const fs::path file = m.write(dir, "nobin");
    ASSERT_TRUE(fs::remove(dir / "nobin.bin"));
    EXPECT_TRUE(failsWith(file, "PPD003"));
    EXPECT_TRUE(messageHas(file, "PPD003", "nobin.bin"));

    TestModel t;
    tinygltf::Material mat;
    mat.pbrMetallicRoughness.baseColorTexture.index = t.addTexture(1, 1, {1, 2, 3, 4}, "gone.png");
    t.addMeshNode(t.addPlane(t.addMaterial(mat)));
    const fs::path withImage = t.write(dir, "noimage");
    ASSERT_TRUE(fs::remove(dir / "gone.png"));
    EXPECT_TRUE(failsWith(withImage, "PPD003"));
    EXPECT_TRUE(messageHas(withImage, "PPD003", "images[0]"));
}

TEST(SceneLoaderErrors, PPD004UndecodableImages) {
    const fs::path dir = test::scratchDir("scene-err-004");
    TestModel m;
    tinygltf::Material mat;
    mat.pbrMetallicRoughness.baseColorTexture.index =
        m.addBufferViewTexture({1, 2, 3, 4, 5, 6, 7, 8}, "image/png");
    m.addMeshNode(m.addPlane(m.addMaterial(mat)));
    EXPECT_TRUE(failsWith(m.write(dir, "garbage", TestModel::Form::Binary), "PPD004"));

    TestModel t;
    mat.pbrMetallicRoughness.baseColorTexture.index = t.addTexture(1, 1, {1, 2, 3, 4}, "bad.png");
    t.addMeshNode(t.addPlane(t.addMaterial(mat)));
    const fs::path file = t.write(dir, "badfile");
    test::writeFile(dir / "bad.png", "this is not a png");
    EXPECT_TRUE(failsWith(file, "PPD004"));
}

TEST(SceneLoaderErrors, PPD005And006Extensions) {
    const fs::path dir = test::scratchDir("scene-err-005");
    TestModel m;
    m.addMeshNode(m.addPlane());
    m.model.extensionsUsed = {"KHR_draco_mesh_compression", "KHR_texture_transform"};
    m.model.extensionsRequired = {"KHR_draco_mesh_compression"};
    const fs::path file = m.write(dir, "draco");
    EXPECT_TRUE(failsWith(file, "PPD005"));
    EXPECT_TRUE(messageHas(file, "PPD005", "KHR_draco_mesh_compression"));
    EXPECT_TRUE(messageHas(file, "PPD006", "KHR_texture_transform"));

    m.model.extensionsRequired = {"KHR_lights_punctual", "KHR_mesh_quantization"};
    m.model.extensionsUsed = {"KHR_lights_punctual", "KHR_mesh_quantization", "EXT_meshopt_compression"};
    EXPECT_TRUE(failsWith(m.write(dir, "optional"), "PPD006", true));
}

TEST(SceneLoaderErrors, PPD007AccessorPastItsBufferView) {
    const fs::path dir = test::scratchDir("scene-err-007");
    TestModel m;
    m.addMeshNode(m.addPlane());
    m.model.accessors[0].count = 5; // 4 positions stored
    const fs::path file = m.write(dir, "overrun");
    EXPECT_TRUE(failsWith(file, "PPD007"));
    EXPECT_TRUE(messageHas(file, "PPD007", "accessors[0]"));

    TestModel v;
    v.addMeshNode(v.addPlane());
    v.model.bufferViews[1].byteOffset = v.model.buffers[0].data.size(); // normals start at the end
    EXPECT_TRUE(failsWith(v.write(dir, "view"), "PPD007"));

    TestModel s;
    s.addMeshNode(s.addPlane());
    s.model.bufferViews[0].byteStride = 8; // positions are 12 bytes: elements would overlap
    EXPECT_TRUE(failsWith(s.write(dir, "stride"), "PPD007"));
}

TEST(SceneLoaderErrors, PPD008SparseAccessor) {
    TestModel m;
    m.addMeshNode(m.addPlane());
    const std::vector<std::uint16_t> which{1};
    const std::vector<float> moved{0, 1, 0};
    tinygltf::Accessor& a = m.model.accessors[0];
    const int idx = m.addView(which.data(), 2);
    const int val = m.addView(moved.data(), 12);
    a = m.model.accessors[0];
    m.model.accessors[0].sparse.isSparse = true;
    m.model.accessors[0].sparse.count = 1;
    m.model.accessors[0].sparse.indices.bufferView = idx;
    m.model.accessors[0].sparse.indices.byteOffset = 0;
    m.model.accessors[0].sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    m.model.accessors[0].sparse.values.bufferView = val;
    m.model.accessors[0].sparse.values.byteOffset = 0;
    const fs::path file = m.write(test::scratchDir("scene-err-008"), "sparse");
    EXPECT_TRUE(failsWith(file, "PPD008"));
    EXPECT_TRUE(messageHas(file, "PPD008", "meshes[0].primitives[0].attributes.POSITION"));
}

TEST(SceneLoaderErrors, PPD009WrongAccessorTypes) {
    const fs::path dir = test::scratchDir("scene-err-009");
    TestModel m;
    m.addMeshNode(m.addPlane());
    m.model.accessors[0].type = TINYGLTF_TYPE_VEC2; // POSITION must be VEC3
    m.model.accessors[0].count = 6;
    EXPECT_TRUE(messageHas(m.write(dir, "vec2"), "PPD009", "attributes.POSITION"));

    TestModel f;
    f.addMeshNode(f.addPlane());
    const int floatIndices = f.addFloats({0, 1, 2}, TINYGLTF_TYPE_SCALAR);
    f.model.meshes[0].primitives[0].indices = floatIndices;
    EXPECT_TRUE(failsWith(f.write(dir, "floatindex"), "PPD009"));

    TestModel u;
    u.addMeshNode(u.addPlane());
    u.model.meshes[0].primitives[0].mode = 9;
    EXPECT_TRUE(messageHas(u.write(dir, "mode"), "PPD009", "unknown primitive mode 9"));
}

TEST(SceneLoaderErrors, PPD010PointsAndLinesAreSkippedWithAWarning) {
    TestModel m;
    m.addMeshNode(m.addPlane());
    m.addMeshNode(m.addMesh({0, 0, 0, 1, 1, 1}, {}, {}, {}, -1, TINYGLTF_MODE_POINTS));
    m.addMeshNode(m.addMesh({0, 0, 0, 1, 1, 1}, {}, {}, {}, -1, TINYGLTF_MODE_LINE));
    const fs::path file = m.write(test::scratchDir("scene-err-010"), "points");
    EXPECT_TRUE(failsWith(file, "PPD010", true));
    Diagnostics diags;
    const auto scene = loadScene(file.string(), diags);
    ASSERT_TRUE(scene);
    EXPECT_EQ(countCode(diags, "PPD010"), 2u);
    EXPECT_EQ(scene->instances().size(), 1u);
    EXPECT_TRUE(messageHas(file, "PPD010", "meshes[2].primitives[0]: lines"));
}

TEST(SceneLoaderErrors, PPD011InconsistentGeometry) {
    const fs::path dir = test::scratchDir("scene-err-011");
    TestModel m;
    m.addMeshNode(m.addMesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {}, {}, {0, 1, 7}, -1));
    const fs::path file = m.write(dir, "index");
    EXPECT_TRUE(failsWith(file, "PPD011"));
    EXPECT_TRUE(messageHas(file, "PPD011", "index 7 at position 2"));

    TestModel c;
    c.addMeshNode(c.addMesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 0, 0, 1}, {}, {}, -1));
    EXPECT_TRUE(messageHas(c.write(dir, "count"), "PPD011", "attributes.NORMAL"));

    TestModel p;
    p.addMeshNode(p.addPlane());
    p.model.meshes[0].primitives[0].attributes.erase("POSITION");
    EXPECT_TRUE(failsWith(p.write(dir, "noposition"), "PPD011"));

    TestModel t;
    t.addMeshNode(t.addMesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {}, {}, {0, 1, 2, 0}, -1));
    EXPECT_TRUE(failsWith(t.write(dir, "partial"), "PPD011"));
}

TEST(SceneLoaderErrors, PPD012EmptyScene) {
    const fs::path dir = test::scratchDir("scene-err-012");
    TestModel m;
    m.addPlane();                       // a mesh no node uses
    m.model.scenes[0].name = "nothing"; // tinygltf writes a scene without members as null
    EXPECT_TRUE(failsWith(m.write(dir, "nonodes"), "PPD012"));
    TestModel lightsOnly;
    tinygltf::Light l;
    l.type = "point";
    lightsOnly.addLight(l, tinygltf::Node{});
    lightsOnly.model.scenes[0].name = "lights only";
    EXPECT_TRUE(failsWith(lightsOnly.write(dir, "lightsonly"), "PPD012"));
    TestModel none;
    none.model.scenes.clear();
    none.model.defaultScene = -1;
    EXPECT_TRUE(failsWith(none.write(dir, "noscenes"), "PPD012"));
}

TEST(SceneLoaderErrors, PPD013BadReferencesAndCycles) {
    const fs::path dir = test::scratchDir("scene-err-013");
    TestModel m;
    m.addMeshNode(m.addPlane());
    m.model.nodes[0].mesh = 4;
    EXPECT_TRUE(messageHas(m.write(dir, "mesh"), "PPD013", "nodes[0]: mesh 4 does not exist"));

    TestModel c;
    const int a = c.addMeshNode(c.addPlane());
    const int b = c.addMeshNode(0, a);
    c.model.nodes[b].children.push_back(a);
    EXPECT_TRUE(messageHas(c.write(dir, "cycle"), "PPD013", "cycle"));

    TestModel t;
    t.addMeshNode(t.addPlane());
    tinygltf::Material mat;
    mat.normalTexture.index = 3;
    t.model.meshes[0].primitives[0].material = t.addMaterial(mat);
    EXPECT_TRUE(messageHas(t.write(dir, "texture"), "PPD013", "materials[0].normalTexture: texture 3"));

    TestModel mm;
    mm.addMeshNode(mm.addPlane(2));
    EXPECT_TRUE(failsWith(mm.write(dir, "material"), "PPD013"));
}

TEST(SceneLoaderErrors, PPD014IgnoredFeaturesWarn) {
    TestModel m;
    tinygltf::Material mat;
    mat.occlusionTexture.index = m.addTexture(1, 1, {255, 255, 255, 255});
    mat.occlusionTexture.texCoord = 1;
    m.addMeshNode(m.addPlane(m.addMaterial(mat)));
    m.model.nodes[0].skin = 0;
    m.model.skins.emplace_back();
    m.model.skins[0].joints = {0};
    const fs::path file = m.write(test::scratchDir("scene-err-014"), "features");
    EXPECT_TRUE(failsWith(file, "PPD014", true));
    EXPECT_TRUE(messageHas(file, "PPD014", "materials[0].occlusionTexture: TEXCOORD_1"));
    EXPECT_TRUE(messageHas(file, "PPD014", "skins"));
}

TEST(SceneLoaderErrors, PPD015BadCameras) {
    const fs::path dir = test::scratchDir("scene-err-015");
    TestModel m;
    m.addMeshNode(m.addPlane());
    tinygltf::Camera persp;
    persp.type = "perspective";
    persp.perspective.yfov = 0.8;
    persp.perspective.znear = 0.0;
    m.model.cameras = {persp};
    tinygltf::Node n;
    n.camera = 0;
    m.addNode(n);
    EXPECT_TRUE(messageHas(m.write(dir, "znear"), "PPD015", "cameras[0]"));

    m.model.cameras[0].type = "orthographic";
    m.model.cameras[0].orthographic.xmag = 1.0;
    m.model.cameras[0].orthographic.ymag = 1.0;
    m.model.cameras[0].orthographic.znear = 10.0;
    m.model.cameras[0].orthographic.zfar = 1.0;
    EXPECT_TRUE(failsWith(m.write(dir, "ortho"), "PPD015"));
}

TEST(SceneLoaderErrors, PPD016BadLights) {
    const fs::path dir = test::scratchDir("scene-err-016");
    TestModel m;
    m.addMeshNode(m.addPlane());
    tinygltf::Light spot;
    spot.type = "spot";
    spot.spot.innerConeAngle = 0.8;
    spot.spot.outerConeAngle = 0.4;
    m.addLight(spot, tinygltf::Node{});
    EXPECT_TRUE(messageHas(m.write(dir, "cone"), "PPD016", "lights[0].spot"));

    m.model.lights[0] = tinygltf::Light{};
    m.model.lights[0].type = "area";
    EXPECT_TRUE(messageHas(m.write(dir, "area"), "PPD016", "'area'"));

    m.model.lights[0].type = "point";
    m.model.lights[0].intensity = -1.0;
    EXPECT_TRUE(failsWith(m.write(dir, "negative"), "PPD016"));
}

TEST(SceneLoaderErrors, PPD017BadExtrasAreIgnoredWithAWarning) {
    TestModel m;
    tinygltf::Material mat;
    mat.extras = tinygltf::Value(object({{"Glow", tinygltf::Value(std::string("bright"))},
                                         {"HeightMap", tinygltf::Value(true)},
                                         {"IndexOfRefraction", tinygltf::Value(-2.0)}}));
    m.addMeshNode(m.addPlane(m.addMaterial(mat)));
    const fs::path file = m.write(test::scratchDir("scene-err-017"), "extras");
    EXPECT_TRUE(failsWith(file, "PPD017", true));
    Diagnostics diags;
    const auto scene = loadScene(file.string(), diags);
    ASSERT_TRUE(scene);
    EXPECT_EQ(countCode(diags, "PPD017"), 3u) << formatDiagnostics(diags);
    EXPECT_FLOAT_EQ(scene->materials()[0].glow, 0.0f);
    EXPECT_TRUE(messageHas(file, "PPD017", "materials[0].extras.Glow"));
}

TEST(SceneLoaderErrors, PPD018EnvironmentImage) {
    const fs::path dir = test::scratchDir("scene-err-018");
    TestModel m;
    m.addMeshNode(m.addPlane());
    m.model.extras =
        tinygltf::Value(object({{"EnvironmentMap", tinygltf::Value(std::string("missing.exr"))}}));
    EXPECT_TRUE(failsWith(m.write(dir, "missing"), "PPD018"));

    // Not 2:1: loads, with a warning.
    image::Image square = image::Image::allocate(4, 4, 3, image::PixelType::F32, image::Encoding::Linear);
    Diagnostics writeDiags;
    ASSERT_TRUE(image::writeImageAtomic(square, (dir / "square.exr").string(), writeDiags));
    m.model.extras =
        tinygltf::Value(object({{"EnvironmentMap", tinygltf::Value(std::string("square.exr"))}}));
    EXPECT_TRUE(failsWith(m.write(dir, "square"), "PPD018", true));
}

TEST(SceneLoaderErrors, PPD019NonFiniteNumbers) {
    const fs::path dir = test::scratchDir("scene-err-019");
    TestModel m;
    m.addMeshNode(m.addMesh({0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0}, {}, {}, {}, -1));
    EXPECT_TRUE(messageHas(m.write(dir, "nan"), "PPD019", "attributes.POSITION"));

    TestModel t;
    t.addMeshNode(t.addPlane());
    t.model.nodes[0].translation = {1e39, 0, 0}; // finite in JSON, infinite as float
    EXPECT_TRUE(messageHas(t.write(dir, "huge"), "PPD019", "nodes[0]"));
}

} // namespace
} // namespace ppfx::deferred
