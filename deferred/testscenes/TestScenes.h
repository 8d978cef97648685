// The project's own test scenes: each a function that writes the scene to a file (.gltf or .glb) and
// returns the numbers a test needs about it, so tests and renderer checks read them from here instead of
// repeating them. Every scene is Y-up except plane-point-light, which lies in the XY plane facing +Z.
// testScenes() lists them for ppfx-make-scenes and for tests that treat all scenes alike.
#pragma once

#include "testscenes/SceneContents.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ppfx::deferred::testscenes {

// One flat plane under one point light, seen straight down by an orthographic camera.
struct PlanePointLight {
    SceneContents contents;
    float planeSize = 0.0f; // side of the square, centred on the origin in the XY plane
    float planeZ = 0.0f;    // the plane's z; its normal is +Z
    MaterialDesc material;  // the plane's glTF inputs (metallic 0)
    // What the loader makes of them (scene/PbrMapping.h).
    glm::vec3 diffuseColour{0.0f};
    glm::vec3 specularColour{0.0f};
    float specularExponent = 0.0f;
    LightDesc light; // point
    glm::vec3 lightPosition{0.0f};
    CameraDesc camera;              // orthographic, xmag = ymag, inside the plane: the plane fills the view
    glm::vec3 cameraPosition{0.0f}; // looks down -Z with +Y up
};

// A large plane seen obliquely, one directional light: nothing occludes anything.
struct AoOpenPlane {
    SceneContents contents;
    float planeSize = 0.0f; // square in the XZ plane at y = 0, facing +Y, centred on the origin
    CameraDesc camera;      // perspective; the plane fills the view for aspects up to maxAspect
    float maxAspect = 0.0f;
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 cameraTarget{0.0f};
    LightDesc light; // directional
    glm::vec3 lightDirection{0.0f};
};

// A floor and two perpendicular walls meeting in an inner corner, the camera looking into it.
struct AoInnerCorner {
    SceneContents contents;
    glm::vec3 corner{0.0f}; // where floor and both walls meet
    float extent = 0.0f;    // floor and walls reach this far from the corner along +X and +Z
    float wallHeight = 0.0f;
    glm::vec3 floorNormal{0.0f}; // +Y
    glm::vec3 wallXNormal{0.0f}; // the wall in the plane x = corner.x, facing +X
    glm::vec3 wallZNormal{0.0f}; // the wall in the plane z = corner.z, facing +Z
    CameraDesc camera;           // perspective
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 cameraTarget{0.0f}; // the corner, a little above the floor
    LightDesc light;              // directional
    glm::vec3 lightDirection{0.0f};
};

enum class Quarter { TopLeft, TopRight, BottomLeft, BottomRight }; // of the image, rows top-down

struct FogQuad {
    float depth = 0.0f; // view depth (distance along the view direction)
    Quarter quarter = Quarter::TopLeft;
    glm::vec3 centre{0.0f}; // world; the quad faces the camera (+Z)
    glm::vec2 size{0.0f};   // along X and Y
};

// Four camera-facing quads at known depths, each covering exactly one quarter of the image: the inner edges
// lie on the image's centre lines for every aspect, the outer edges beyond the image's border for aspects
// up to maxAspect. (On images of odd width or height the centre row or column is shared.)
struct FogDepths {
    SceneContents contents;
    std::array<FogQuad, 4> quads; // nearest first
    CameraDesc camera;            // perspective, aspect 0 (the viewport's), finite zfar
    float maxAspect = 0.0f;
    glm::vec3 cameraPosition{0.0f}; // looks down -Z with +Y up
    float zfar = 0.0f;
    MaterialDesc material; // the quads' (all four)
    LightDesc light;       // directional, straight down -Z: every quad is lit head-on
    glm::vec3 lightDirection{0.0f};
};

// Boxes and spheres on a floor, no lights, nothing emissive, no glow.
struct NoLights {
    SceneContents contents;
    int boxes = 0;
    int spheres = 0;
    CameraDesc camera;
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 cameraTarget{0.0f};
};

// A dark closed room with a glowing emissive panel on its back wall and one dim point light.
struct EmissiveGlow {
    SceneContents contents;
    int panelMaterial = -1;
    glm::vec3 panelCentre{0.0f};
    glm::vec2 panelSize{0.0f}; // along X and Y
    glm::vec3 panelNormal{0.0f};
    glm::vec3 emissiveColour{0.0f}; // emissiveFactor * emissive strength, as the loader reports it
    float glow = 0.0f;
    LightDesc light; // point
    glm::vec3 lightPosition{0.0f};
    CameraDesc camera;
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 cameraTarget{0.0f};
};

struct RoomMaterials {
    int floor = -1; // height map and ParallaxScale
    int ceiling = -1;
    int backWall = -1; // normal-mapped bricks
    int leftWall = -1;
    int rightWall = -1;
    int frontWall = -1;
    int panel = -1; // the emissive ceiling panel, Glow 1
    int matte = -1;
    int glossy = -1;     // glossy dielectric
    int metal = -1;      // polished gold
    int roughMetal = -1; // brushed steel
    int textured = -1;   // checker base colour texture
    int fresnel = -1;    // IndexOfRefraction and FresnelReflectionPower
    int leaf = -1;       // double-sided, alpha MASK
};

// The showcase: a closed room 12 units deep with every material feature the loader knows.
struct Room {
    SceneContents contents;
    glm::vec3 roomMin{0.0f}; // the inside of the room
    glm::vec3 roomMax{0.0f};
    RoomMaterials materials;
    int checkerTexture = -1;
    int normalTexture = -1; // back wall bricks
    int heightTexture = -1; // floor tiles
    int leafTexture = -1;
    std::size_t pointLight = 0; // indices into contents.lights
    std::size_t spotLight = 0;
    CameraDesc camera;
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 cameraTarget{0.0f};
};

// About thirty meshes, a few materials, four lights and one glowing object: the per-pass benchmark.
struct Bench30 {
    SceneContents contents;
    int spheres = 0;
    int boxes = 0;
    int glowMaterial = -1;
    int width = 1920; // the benchmark's resolution, the camera's aspect
    int height = 1080;
    CameraDesc camera;
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 cameraTarget{0.0f};
};

// Each writes the scene to file (.gltf or .glb; the folder must exist). nullopt with error set when the
// scene cannot be written.
std::optional<PlanePointLight> writePlanePointLight(const std::filesystem::path& file, std::string& error);
std::optional<AoOpenPlane> writeAoOpenPlane(const std::filesystem::path& file, std::string& error);
std::optional<AoInnerCorner> writeAoInnerCorner(const std::filesystem::path& file, std::string& error);
std::optional<FogDepths> writeFogDepths(const std::filesystem::path& file, std::string& error);
std::optional<NoLights> writeNoLights(const std::filesystem::path& file, std::string& error);
std::optional<EmissiveGlow> writeEmissiveGlow(const std::filesystem::path& file, std::string& error);
std::optional<Room> writeRoom(const std::filesystem::path& file, std::string& error);
std::optional<Bench30> writeBench30(const std::filesystem::path& file, std::string& error);

struct TestScene {
    std::string name; // the file stem ppfx-make-scenes writes
    std::string description;
    std::function<std::optional<SceneContents>(const std::filesystem::path& file, std::string& error)> write;
};

// Every scene, in a fixed order.
std::vector<TestScene> testScenes();
std::optional<TestScene> findTestScene(std::string_view name);

} // namespace ppfx::deferred::testscenes
