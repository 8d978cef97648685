// Builds a glTF 2.0 model in memory and writes it with tinygltf: meshes from plain arrays, materials with the
// extensions and `extras` ppfx reads, embedded PNG textures, cameras and KHR_lights_punctual lights, every
// node a root of the one scene. Everything added is also recorded as SceneContents, the expectations a test
// holds the loaded Scene to.
//
// Inputs are checked when added; a bad one (arrays of mismatched length, an index past the vertices, a
// texture that does not exist, a camera glTF forbids) is remembered, and write() then refuses with the list,
// so a scene with a mistake never reaches a file.
#pragma once

#include "testscenes/CameraDesc.h"
#include "testscenes/LightDesc.h"
#include "testscenes/MaterialDesc.h"
#include "testscenes/MeshData.h"
#include "testscenes/Rgba8Image.h"
#include "testscenes/SceneContents.h"
#include "testscenes/Transform.h"

#include <filesystem>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace ppfx::deferred::testscenes {

class GltfWriter {
public:
    GltfWriter();

    // Each returns the new glTF index (texture, material, mesh, node), or -1 after recording a problem.
    int addTexture(const Rgba8Image& image, const std::string& name = {});
    int addMaterial(const MaterialDesc& material);
    // One primitive; material -1 leaves it to glTF's default material.
    int addMesh(const MeshData& mesh, int material, const std::string& name = {});
    // Another mesh on mesh's vertex and index data with a different material. glTF binds materials per
    // primitive, so six spheres of six materials would otherwise store the sphere six times.
    int addMeshSharing(int mesh, int material, const std::string& name = {});
    int addMeshNode(int mesh, const Transform& transform = {}, const std::string& name = {});
    int addCamera(const CameraDesc& camera, const Transform& transform);
    int addLight(const LightDesc& light, const Transform& transform);

    // .gltf: JSON with the buffer and images as data: URIs; .glb: the buffer in the binary chunk. The file
    // appears whole or not at all (written beside it, then renamed). False with a message on any problem.
    [[nodiscard]] bool write(const std::filesystem::path& file, std::string& error) const;

    [[nodiscard]] const SceneContents& contents() const { return contents_; }
    [[nodiscard]] const std::vector<std::string>& problems() const { return problems_; }
    // For tests that need what the writer has no word for.
    [[nodiscard]] const tinygltf::Model& model() const { return model_; }

private:
    int addView(const void* data, std::size_t bytes, int target);
    int addFloatAccessor(const std::vector<float>& values, int type, bool withBounds);
    int addIndexAccessor(const std::vector<std::uint32_t>& indices, std::size_t vertexCount);
    bool checkTexture(int texture, const std::string& what);
    void useExtension(const std::string& name);
    int addNode(tinygltf::Node node, const Transform& transform);
    int problem(const std::string& message);

    tinygltf::Model model_;
    SceneContents contents_;
    std::vector<Aabb> meshBounds_; // object space, by mesh
    std::vector<std::string> problems_;
};

} // namespace ppfx::deferred::testscenes
