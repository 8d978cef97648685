// What a written scene holds, recorded by GltfWriter while the scene is built: the numbers a test compares
// with the loaded Scene, so no test states them a second time.
#pragma once

#include "scene/Aabb.h"
#include "testscenes/CameraDesc.h"
#include "testscenes/LightDesc.h"
#include "testscenes/MaterialDesc.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace ppfx::deferred::testscenes {

struct PlacedLight {
    LightDesc light;
    glm::vec3 position{0.0f};  // world
    glm::vec3 direction{0.0f}; // world, unit: the node's -Z
};

struct PlacedCamera {
    CameraDesc camera;
    glm::vec3 position{0.0f};
    glm::vec3 forward{0.0f}; // the node's -Z, unit
    glm::vec3 up{0.0f};      // the node's +Y, unit
    glm::mat4 world{1.0f};   // camera to world
};

struct TextureInfo {
    std::string name; // as the loader names it
    int width = 0;
    int height = 0;
    std::uint64_t pixelHash = 0; // Rgba8Image::hash() of the pixels written
};

struct MeshInfo {
    std::string name;
    int material = -1;
    std::size_t vertexCount = 0;
    std::size_t triangleCount = 0;
    bool hasTangents = false;
    bool hasUv0 = false;
};

struct SceneContents {
    std::vector<MaterialDesc> materials; // glTF order = Scene::materials() order
    std::vector<TextureInfo> textures;   // glTF order = Scene::textures() order
    std::vector<MeshInfo> meshes;        // glTF order
    std::vector<int> instanceMeshes;     // the mesh of each instance, in Scene::instances() order
    std::vector<PlacedLight> lights;     // in Scene::lights() order
    std::vector<PlacedCamera> cameras;   // in Scene::cameras() order
    Aabb bounds;                         // world bounds of every instance

    [[nodiscard]] std::size_t instanceCount() const { return instanceMeshes.size(); }
};

} // namespace ppfx::deferred::testscenes
