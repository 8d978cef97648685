// Turns a parsed tinygltf model into Scene parts: validates every index the file gives, reads the accessors,
// decodes the images, maps the materials, and flattens the default scene's node tree. Internal to the loader.
#pragma once

#include "scene/GltfReport.h"
#include "scene/Scene.h"
#include "scene/SceneLoader.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tiny_gltf.h>
#include <utility>
#include <vector>

namespace ppfx::deferred {

class GltfSceneBuilder {
public:
    // imageDecodeErrors: per glTF image index, the stb message of an embedded image that failed to decode.
    GltfSceneBuilder(const tinygltf::Model& model, std::string baseDir, GltfReport& report,
                     const SceneLoadOptions& options, std::map<int, std::string> imageDecodeErrors);

    std::optional<Scene::Parts> build();

private:
    void buildTextures();
    std::optional<image::Image> decodeImage(int imageIndex);
    std::optional<image::Image> readImageFile(const std::string& path, const std::string& jsonPath);
    void buildMaterials();
    SceneMaterial mapMaterial(const tinygltf::Material& m, const std::string& path);
    TextureSlot slot(int textureIndex, int texCoord, bool srgb, float scale,
                     const tinygltf::ExtensionMap& ext, const std::string& path);
    TextureSlot extrasTexture(const tinygltf::Value& extras, const char* key, bool srgb,
                              const std::string& path);
    void extrasNumber(const tinygltf::Value& extras, const char* key, float& target, bool positive,
                      const std::string& path);
    void walkNodes();
    void visitNode(int node, const glm::mat4& parentWorld, std::vector<char>& onPath);
    std::shared_ptr<const MeshGeometry> geometry(int mesh, int primitive);
    std::shared_ptr<const MeshGeometry> readPrimitive(const tinygltf::Primitive& p, const std::string& path,
                                                      bool needTangents);
    std::optional<SceneCamera> camera(int index);
    std::optional<SceneLight> light(int index);
    void loadEnvironment();
    int defaultMaterial();

    const tinygltf::Model& model_;
    std::string baseDir_;
    GltfReport& report_;
    SceneLoadOptions options_;
    std::map<int, std::string> imageDecodeErrors_;

    Scene::Parts parts_;
    std::vector<std::optional<image::Image>> images_; // decoded glTF images, by index (nullopt: failed)
    std::vector<char> imageTried_;
    std::map<std::string, int> fileTextures_; // extras image paths -> texture index
    std::map<std::pair<int, int>, std::shared_ptr<const MeshGeometry>> geometries_;
    std::map<std::pair<int, int>, bool> geometryTried_;
    std::map<int, std::optional<SceneCamera>> cameras_;
    std::map<int, std::optional<SceneLight>> lights_;
    std::vector<char> nodeSeen_;
    int defaultMaterial_ = -1;
};

} // namespace ppfx::deferred
