#include "testscenes/TestScenes.h"

#include "scene/PbrMapping.h"
#include "testscenes/GltfWriter.h"
#include "testscenes/Shapes.h"
#include "testscenes/TextureImages.h"

#include <cmath>
#include <numbers>

namespace ppfx::deferred::testscenes {

namespace fs = std::filesystem;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

float radians(float degrees) {
    return degrees * kPi / 180.0f;
}

MaterialDesc dielectric(const std::string& name, const glm::vec3& colour, float roughness) {
    MaterialDesc m;
    m.name = name;
    m.baseColour = glm::vec4(colour, 1.0f);
    m.metallic = 0.0f;
    m.roughness = roughness;
    return m;
}

MaterialDesc metal(const std::string& name, const glm::vec3& colour, float roughness) {
    MaterialDesc m = dielectric(name, colour, roughness);
    m.metallic = 1.0f;
    return m;
}

LightDesc pointLight(const std::string& name, const glm::vec3& colour, float intensity, float range) {
    LightDesc l;
    l.name = name;
    l.type = LightType::Point;
    l.colour = colour;
    l.intensity = intensity;
    l.range = range;
    return l;
}

LightDesc spotLight(const std::string& name, const glm::vec3& colour, float intensity, float range,
                    float inner, float outer) {
    LightDesc l = pointLight(name, colour, intensity, range);
    l.type = LightType::Spot;
    l.innerConeAngle = inner;
    l.outerConeAngle = outer;
    return l;
}

LightDesc sun(const std::string& name, float lux) {
    LightDesc l;
    l.name = name;
    l.type = LightType::Directional;
    l.colour = glm::vec3(1.0f, 0.98f, 0.95f);
    l.intensity = lux;
    return l;
}

CameraDesc perspective(const std::string& name, float yfovDegrees, float aspect, float znear, float zfar) {
    CameraDesc c;
    c.name = name;
    c.type = ProjectionType::Perspective;
    c.yfov = radians(yfovDegrees);
    c.aspect = aspect;
    c.znear = znear;
    c.zfar = zfar;
    return c;
}

// The scene's record becomes the result only once the file is written; a failed write gives no numbers.
template <typename T>
std::optional<T> finish(const GltfWriter& w, T scene, const fs::path& file, std::string& error) {
    if (!w.write(file, error)) {
        return std::nullopt;
    }
    scene.contents = w.contents();
    return scene;
}

// A closed room as six inward faces, each its own mesh and node so each can have its own material.
struct RoomFaces {
    int floor = -1;
    int ceiling = -1;
    int back = -1; // -Z
    int left = -1; // -X
    int right = -1;
    int front = -1; // +Z
};

void addRoom(GltfWriter& w, const glm::vec3& min, const glm::vec3& max, const RoomFaces& materials,
             const glm::vec2& floorRepeat, const glm::vec2& wallRepeat) {
    const glm::vec3 size = max - min;
    const Transform at = Transform::at(0.5f * (min + max));
    const struct {
        BoxFace face;
        int material;
        const char* name;
        glm::vec2 repeat;
    } faces[] = {{BoxFace::NegY, materials.floor, "floor", floorRepeat},
                 {BoxFace::PosY, materials.ceiling, "ceiling", floorRepeat},
                 {BoxFace::NegZ, materials.back, "back wall", wallRepeat},
                 {BoxFace::NegX, materials.left, "left wall", wallRepeat},
                 {BoxFace::PosX, materials.right, "right wall", wallRepeat},
                 {BoxFace::PosZ, materials.front, "front wall", wallRepeat}};
    for (const auto& f : faces) {
        const int mesh =
            w.addMesh(makeBoxFace(size, f.face, Facing::Inward, 4, f.repeat), f.material, f.name);
        w.addMeshNode(mesh, at, f.name);
    }
}

} // namespace

std::optional<PlanePointLight> writePlanePointLight(const fs::path& file, std::string& error) {
    GltfWriter w;
    PlanePointLight s;
    s.planeSize = 20.0f;
    s.planeZ = 0.0f;
    s.material = dielectric("plane", {0.8f, 0.6f, 0.4f}, 0.5f);
    s.diffuseColour = diffuseFromPbr(glm::vec3(s.material.baseColour), s.material.metallic);
    s.specularColour = specularFromPbr(glm::vec3(s.material.baseColour), s.material.metallic);
    s.specularExponent = specularExponentFromRoughness(s.material.roughness);
    const int plane = w.addMesh(makeQuad({s.planeSize, s.planeSize}, 8), w.addMaterial(s.material), "plane");
    w.addMeshNode(plane, Transform::at({0.0f, 0.0f, s.planeZ}), "plane");

    s.light = pointLight("bulb", {1.0f, 0.9f, 0.8f}, 10.0f, 15.0f);
    s.lightPosition = {0.5f, -0.3f, 2.0f};
    w.addLight(s.light, Transform::at(s.lightPosition));

    // The view (8 units either way) lies inside the plane (10), so every pixel sees the plane and no
    // test has to care how a renderer rounds the plane's edges.
    s.camera.name = "top";
    s.camera.type = ProjectionType::Orthographic;
    s.camera.xmag = 0.4f * s.planeSize;
    s.camera.ymag = 0.4f * s.planeSize;
    s.camera.znear = 0.1f;
    s.camera.zfar = 20.0f;
    s.cameraPosition = {0.0f, 0.0f, 10.0f};
    w.addCamera(s.camera, Transform::lookAt(s.cameraPosition, {0.0f, 0.0f, s.planeZ}));
    return finish(w, s, file, error);
}

std::optional<AoOpenPlane> writeAoOpenPlane(const fs::path& file, std::string& error) {
    GltfWriter w;
    AoOpenPlane s;
    s.planeSize = 60.0f;
    const int grey = w.addMaterial(dielectric("grey", glm::vec3(0.7f), 1.0f));
    w.addMeshNode(w.addMesh(makeFloor({s.planeSize, s.planeSize}, 8), grey, "plane"), {}, "plane");
    // Looking down 40 degrees with a 50 degree field: the top edge of the view meets the plane about 19
    // units ahead, well inside it even at an aspect of 2.
    s.camera = perspective("oblique", 50.0f, 0.0f, 0.1f, 100.0f);
    s.maxAspect = 2.0f;
    s.cameraPosition = {0.0f, 5.0f, 5.0f};
    s.cameraTarget = {0.0f, 0.0f, -1.0f};
    w.addCamera(s.camera, Transform::lookAt(s.cameraPosition, s.cameraTarget));
    s.light = sun("sun", 3.0f);
    s.lightDirection = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.4f));
    w.addLight(s.light, Transform::aimed(glm::vec3(0.0f, 10.0f, 0.0f), s.lightDirection));
    return finish(w, s, file, error);
}

std::optional<AoInnerCorner> writeAoInnerCorner(const fs::path& file, std::string& error) {
    GltfWriter w;
    AoInnerCorner s;
    s.corner = {-1.0f, 0.0f, -2.0f};
    s.extent = 6.0f;
    s.wallHeight = 4.0f;
    s.floorNormal = {0.0f, 1.0f, 0.0f};
    s.wallXNormal = {1.0f, 0.0f, 0.0f};
    s.wallZNormal = {0.0f, 0.0f, 1.0f};
    const int grey = w.addMaterial(dielectric("grey", glm::vec3(0.7f), 1.0f));
    const float e = s.extent;
    const float h = s.wallHeight;
    const glm::vec3 c = s.corner;
    // Each surface's right and up are chosen so cross(right, up) is its normal.
    w.addMeshNode(
        w.addMesh(makePatch({c.x + e / 2, c.y, c.z + e / 2}, {e, 0, 0}, {0, 0, -e}, 8), grey, "floor"), {},
        "floor");
    w.addMeshNode(
        w.addMesh(makePatch({c.x, c.y + h / 2, c.z + e / 2}, {0, 0, -e}, {0, h, 0}, 8), grey, "wall x"), {},
        "wall x");
    w.addMeshNode(
        w.addMesh(makePatch({c.x + e / 2, c.y + h / 2, c.z}, {e, 0, 0}, {0, h, 0}, 8), grey, "wall z"), {},
        "wall z");
    s.camera = perspective("into the corner", 50.0f, 0.0f, 0.1f, 50.0f);
    s.cameraPosition = c + glm::vec3(4.5f, 2.5f, 4.5f);
    s.cameraTarget = c + glm::vec3(0.0f, 0.3f, 0.0f);
    w.addCamera(s.camera, Transform::lookAt(s.cameraPosition, s.cameraTarget));
    s.light = sun("sun", 3.0f);
    s.lightDirection = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));
    w.addLight(s.light, Transform::aimed(c + glm::vec3(3.0f, 8.0f, 3.0f), s.lightDirection));
    return finish(w, s, file, error);
}

std::optional<FogDepths> writeFogDepths(const fs::path& file, std::string& error) {
    GltfWriter w;
    FogDepths s;
    s.camera = perspective("fog", 50.0f, 0.0f, 0.1f, 40.0f);
    s.zfar = s.camera.zfar;
    s.maxAspect = 3.0f;
    s.cameraPosition = {0.0f, 1.0f, 4.0f};
    s.material = dielectric("grey", glm::vec3(0.5f), 1.0f);
    const int grey = w.addMaterial(s.material);
    const float tanHalf = std::tan(0.5f * s.camera.yfov);
    constexpr float margin = 1.1f;
    const std::array<float, 4> depths{2.0f, 5.0f, 10.0f, 20.0f};
    const std::array<Quarter, 4> quarters{Quarter::TopLeft, Quarter::TopRight, Quarter::BottomLeft,
                                          Quarter::BottomRight};
    for (std::size_t i = 0; i < 4; ++i) {
        FogQuad& q = s.quads[i];
        q.depth = depths[i];
        q.quarter = quarters[i];
        // One edge on each of the view's centre lines, the other two beyond the frustum's sides.
        q.size = {q.depth * tanHalf * s.maxAspect * margin, q.depth * tanHalf * margin};
        const bool left = q.quarter == Quarter::TopLeft || q.quarter == Quarter::BottomLeft;
        const bool top = q.quarter == Quarter::TopLeft || q.quarter == Quarter::TopRight;
        q.centre = s.cameraPosition +
                   glm::vec3((left ? -0.5f : 0.5f) * q.size.x, (top ? 0.5f : -0.5f) * q.size.y, -q.depth);
        const std::string name = "quad at " + std::to_string(static_cast<int>(q.depth));
        w.addMeshNode(w.addMesh(makeQuad(q.size), grey, name), Transform::at(q.centre), name);
    }
    w.addCamera(s.camera, Transform::at(s.cameraPosition));
    s.light = sun("head-on", 2.0f);
    s.lightDirection = {0.0f, 0.0f, -1.0f};
    w.addLight(s.light, Transform::aimed(s.cameraPosition, s.lightDirection));
    return finish(w, s, file, error);
}

std::optional<NoLights> writeNoLights(const fs::path& file, std::string& error) {
    GltfWriter w;
    NoLights s;
    const int floor = w.addMaterial(dielectric("floor", glm::vec3(0.6f), 0.9f));
    const int red = w.addMaterial(dielectric("red", {0.7f, 0.15f, 0.1f}, 0.6f));
    const int blue = w.addMaterial(dielectric("blue", {0.1f, 0.25f, 0.7f}, 0.3f));
    const int gold = w.addMaterial(metal("gold", {1.0f, 0.78f, 0.34f}, 0.3f));
    w.addMeshNode(w.addMesh(makeFloor({10.0f, 10.0f}, 4), floor, "floor"), {}, "floor");
    const int box = w.addMesh(makeBox(glm::vec3(1.0f)), red, "box");
    const int tall = w.addMesh(makeBox({0.8f, 2.0f, 0.8f}), blue, "tall box");
    const int sphere = w.addMesh(makeUvSphere(0.6f, 24, 48), gold, "sphere");
    const int matteSphere = w.addMesh(makeUvSphere(0.4f, 16, 32), red, "small sphere");
    w.addMeshNode(box, Transform::at({-2.0f, 0.5f, 0.0f}), "box");
    w.addMeshNode(box, Transform::at({2.2f, 0.5f, -1.5f}), "box 2");
    w.addMeshNode(tall, Transform::at({0.5f, 1.0f, -2.5f}), "tall box");
    w.addMeshNode(sphere, Transform::at({0.0f, 0.6f, 0.5f}), "sphere");
    w.addMeshNode(matteSphere, Transform::at({-1.0f, 0.4f, 2.0f}), "small sphere");
    s.boxes = 3;
    s.spheres = 2;
    s.camera = perspective("view", 50.0f, 0.0f, 0.1f, 50.0f);
    s.cameraPosition = {0.0f, 3.0f, 7.0f};
    s.cameraTarget = {0.0f, 0.5f, 0.0f};
    w.addCamera(s.camera, Transform::lookAt(s.cameraPosition, s.cameraTarget));
    return finish(w, s, file, error);
}

std::optional<EmissiveGlow> writeEmissiveGlow(const fs::path& file, std::string& error) {
    GltfWriter w;
    EmissiveGlow s;
    const glm::vec3 min(-3.0f, 0.0f, -6.0f);
    const glm::vec3 max(3.0f, 3.0f, 0.0f);
    const int dark = w.addMaterial(dielectric("dark", glm::vec3(0.05f), 0.9f));
    addRoom(w, min, max, {dark, dark, dark, dark, dark, dark}, {1, 1}, {1, 1});

    MaterialDesc panel = dielectric("panel", glm::vec3(1.0f), 1.0f);
    panel.emissive = {1.0f, 0.6f, 0.2f};
    panel.emissiveStrength = 8.0f;
    panel.glow = 1.0f;
    s.panelMaterial = w.addMaterial(panel);
    s.emissiveColour = panel.emissiveColour();
    s.glow = *panel.glow;
    s.panelSize = {2.0f, 1.0f};
    s.panelNormal = {0.0f, 0.0f, 1.0f};
    s.panelCentre = {0.0f, 1.5f, min.z + 0.02f}; // just off the wall, so depth testing never mixes the two
    w.addMeshNode(w.addMesh(makeQuad(s.panelSize), s.panelMaterial, "panel"), Transform::at(s.panelCentre),
                  "panel");
    const int grey = w.addMaterial(dielectric("grey", glm::vec3(0.4f), 0.5f));
    w.addMeshNode(w.addMesh(makeUvSphere(0.5f, 24, 48), grey, "sphere"), Transform::at({1.2f, 0.5f, -4.0f}),
                  "sphere");

    s.light = pointLight("dim", {1.0f, 0.85f, 0.7f}, 2.0f, 8.0f);
    s.lightPosition = {-1.5f, 2.5f, -3.0f};
    w.addLight(s.light, Transform::at(s.lightPosition));
    s.camera = perspective("view", 60.0f, 0.0f, 0.05f, 20.0f);
    s.cameraPosition = {0.0f, 1.5f, -0.5f};
    s.cameraTarget = {0.0f, 1.4f, -6.0f};
    w.addCamera(s.camera, Transform::lookAt(s.cameraPosition, s.cameraTarget));
    return finish(w, s, file, error);
}

std::optional<Room> writeRoom(const fs::path& file, std::string& error) {
    GltfWriter w;
    Room s;
    s.roomMin = {-4.0f, 0.0f, -12.0f};
    s.roomMax = {4.0f, 4.0f, 0.0f};
    RoomMaterials& m = s.materials;

    s.checkerTexture =
        w.addTexture(checkerImage(256, 8, {0.9f, 0.9f, 0.85f}, {0.15f, 0.2f, 0.45f}), "checker");
    s.normalTexture =
        w.addTexture(normalMapImage(brickHeights(256, 256, 8, 4, 6, 4, true), 6.0f), "bricks normal");
    s.heightTexture = w.addTexture(heightImage(brickHeights(256, 256, 4, 4, 8, 10, false)), "tiles height");
    s.leafTexture = w.addTexture(leafImage(128, 256), "leaf");

    MaterialDesc floor = dielectric("floor tiles", {0.55f, 0.42f, 0.3f}, 0.6f);
    floor.heightMap = s.heightTexture;
    floor.parallaxScale = 0.04f;
    m.floor = w.addMaterial(floor);
    m.ceiling = w.addMaterial(dielectric("ceiling", {0.9f, 0.9f, 0.88f}, 0.9f));
    MaterialDesc bricks = dielectric("bricks", {0.6f, 0.3f, 0.22f}, 0.8f);
    bricks.normalTexture = s.normalTexture;
    m.backWall = w.addMaterial(bricks);
    m.leftWall = w.addMaterial(dielectric("left wall", {0.7f, 0.2f, 0.15f}, 0.9f));
    m.rightWall = w.addMaterial(dielectric("right wall", {0.2f, 0.35f, 0.65f}, 0.9f));
    m.frontWall = w.addMaterial(dielectric("front wall", glm::vec3(0.6f), 0.9f));
    // Room faces: 2x2-unit floor tiles and bricks about 0.5 units high.
    addRoom(w, s.roomMin, s.roomMax, {m.floor, m.ceiling, m.backWall, m.leftWall, m.rightWall, m.frontWall},
            {4.0f, 6.0f}, {2.0f, 1.0f});

    MaterialDesc panel = dielectric("ceiling panel", glm::vec3(1.0f), 1.0f);
    panel.emissive = {1.0f, 0.95f, 0.85f};
    panel.emissiveStrength = 6.0f;
    panel.glow = 1.0f;
    m.panel = w.addMaterial(panel);
    // Facing down (cross(+X, +Z) = -Y), a hair below the ceiling.
    const int panelMesh = w.addMesh(makePatch(glm::vec3(0.0f), {2.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.2f}),
                                    m.panel, "ceiling panel");
    w.addMeshNode(panelMesh, Transform::at({0.0f, s.roomMax.y - 0.01f, -6.0f}), "ceiling panel");

    m.matte = w.addMaterial(dielectric("matte", {0.8f, 0.15f, 0.1f}, 1.0f));
    m.glossy = w.addMaterial(dielectric("glossy", {0.1f, 0.3f, 0.8f}, 0.2f));
    m.metal = w.addMaterial(metal("gold", {1.0f, 0.78f, 0.34f}, 0.15f));
    m.roughMetal = w.addMaterial(metal("brushed steel", {0.6f, 0.6f, 0.62f}, 0.65f));
    MaterialDesc textured = dielectric("checker", glm::vec3(1.0f), 0.5f);
    textured.baseColourTexture = s.checkerTexture;
    m.textured = w.addMaterial(textured);
    MaterialDesc fresnel = dielectric("fresnel", glm::vec3(0.9f), 0.1f);
    fresnel.indexOfRefraction = 1.5f;
    fresnel.fresnelReflectionPower = 5.0f;
    m.fresnel = w.addMaterial(fresnel);
    constexpr float radius = 0.6f;
    const struct {
        int material;
        const char* name;
        glm::vec3 position;
    } spheres[] = {{m.matte, "matte sphere", {-2.5f, radius, -4.0f}},
                   {m.glossy, "glossy sphere", {-0.8f, radius, -5.0f}},
                   {m.metal, "gold sphere", {0.9f, radius, -6.0f}},
                   {m.roughMetal, "steel sphere", {2.6f, radius, -7.0f}},
                   {m.textured, "checker sphere", {-2.2f, radius, -8.5f}},
                   {m.fresnel, "fresnel sphere", {0.5f, radius, -10.0f}}};
    const int sphereMesh = w.addMesh(makeUvSphere(radius, 32, 64), spheres[0].material, spheres[0].name);
    for (const auto& sp : spheres) {
        const int mesh = sp.material == spheres[0].material
                             ? sphereMesh
                             : w.addMeshSharing(sphereMesh, sp.material, sp.name);
        w.addMeshNode(mesh, Transform::at(sp.position), sp.name);
    }

    MaterialDesc leaf = dielectric("leaf", glm::vec3(1.0f), 0.6f);
    leaf.baseColourTexture = s.leafTexture;
    leaf.alphaMode = AlphaMode::Mask;
    leaf.alphaCutoff = 0.5f;
    leaf.doubleSided = true;
    m.leaf = w.addMaterial(leaf);
    // Turned away from the camera by 50 degrees so both faces show from some view of the room.
    Transform leafAt = Transform::at({1.6f, 1.3f, -3.5f});
    leafAt.rotation = glm::angleAxis(radians(50.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    w.addMeshNode(w.addMesh(makeQuad({0.8f, 1.6f}), m.leaf, "leaf"), leafAt, "leaf");

    s.pointLight = w.contents().lights.size();
    w.addLight(pointLight("room light", {1.0f, 0.92f, 0.8f}, 25.0f, 14.0f),
               Transform::at({0.0f, 3.0f, -5.0f}));
    s.spotLight = w.contents().lights.size();
    w.addLight(spotLight("spot", {0.8f, 0.9f, 1.0f}, 80.0f, 12.0f, 0.25f, 0.45f),
               Transform::lookAt({1.5f, 3.8f, -9.0f}, {2.6f, radius, -7.0f}));

    s.camera = perspective("room", 60.0f, 16.0f / 9.0f, 0.05f, 20.0f);
    s.cameraPosition = {0.0f, 1.7f, -0.6f};
    s.cameraTarget = {0.0f, 1.2f, -8.0f};
    w.addCamera(s.camera, Transform::lookAt(s.cameraPosition, s.cameraTarget));
    return finish(w, s, file, error);
}

std::optional<Bench30> writeBench30(const fs::path& file, std::string& error) {
    GltfWriter w;
    Bench30 s;
    const int floor = w.addMaterial(dielectric("floor", glm::vec3(0.5f), 0.8f));
    const std::array<int, 4> materials{w.addMaterial(dielectric("red", {0.7f, 0.12f, 0.1f}, 0.7f)),
                                       w.addMaterial(dielectric("blue", {0.1f, 0.25f, 0.75f}, 0.25f)),
                                       w.addMaterial(metal("gold", {1.0f, 0.78f, 0.34f}, 0.2f)),
                                       w.addMaterial(metal("steel", {0.6f, 0.6f, 0.62f}, 0.6f))};
    MaterialDesc glow = dielectric("glow", glm::vec3(1.0f), 1.0f);
    glow.emissive = {0.3f, 0.8f, 1.0f};
    glow.emissiveStrength = 5.0f;
    glow.glow = 1.0f;
    s.glowMaterial = w.addMaterial(glow);

    w.addMeshNode(w.addMesh(makeFloor({30.0f, 20.0f}, 8, {6.0f, 4.0f}), floor, "floor"),
                  Transform::at({0.0f, 0.0f, -4.5f}), "floor");
    std::array<int, 4> sphereMeshes{};
    std::array<int, 4> boxMeshes{};
    sphereMeshes[0] = w.addMesh(makeUvSphere(0.8f, 32, 64), materials[0], "sphere 0");
    boxMeshes[0] = w.addMesh(makeBox(glm::vec3(1.4f)), materials[0], "box 0");
    for (std::size_t i = 1; i < materials.size(); ++i) {
        sphereMeshes[i] = w.addMeshSharing(sphereMeshes[0], materials[i], "sphere " + std::to_string(i));
        boxMeshes[i] = w.addMeshSharing(boxMeshes[0], materials[i], "box " + std::to_string(i));
    }
    // 7 x 4 objects, spheres and boxes alternating like a chessboard, the materials cycling.
    for (int row = 0; row < 4; ++row) {
        for (int col = 0; col < 7; ++col) {
            const int k = row * 7 + col;
            const bool sphere = (row + col) % 2 == 0;
            const std::size_t material = static_cast<std::size_t>(k) % materials.size();
            const glm::vec3 at(-9.0f + 3.0f * static_cast<float>(col), sphere ? 0.8f : 0.7f,
                               -9.0f + 3.0f * static_cast<float>(row));
            const std::string name = (sphere ? "sphere " : "box ") + std::to_string(k);
            w.addMeshNode(sphere ? sphereMeshes[material] : boxMeshes[material], Transform::at(at), name);
            (sphere ? s.spheres : s.boxes) += 1;
        }
    }
    w.addMeshNode(w.addMesh(makeUvSphere(0.7f, 32, 64), s.glowMaterial, "glowing sphere"),
                  Transform::at({0.0f, 2.6f, -4.5f}), "glowing sphere");
    s.spheres += 1;

    w.addLight(pointLight("warm", {1.0f, 0.85f, 0.7f}, 40.0f, 18.0f), Transform::at({-6.0f, 4.0f, -3.0f}));
    w.addLight(pointLight("cool", {0.7f, 0.8f, 1.0f}, 40.0f, 18.0f), Transform::at({6.0f, 4.0f, -6.0f}));
    w.addLight(spotLight("spot left", glm::vec3(1.0f), 150.0f, 20.0f, 0.3f, 0.5f),
               Transform::lookAt({-4.0f, 7.0f, 2.0f}, {-3.0f, 0.0f, -3.0f}));
    w.addLight(spotLight("spot right", {1.0f, 0.95f, 0.8f}, 150.0f, 20.0f, 0.2f, 0.4f),
               Transform::lookAt({5.0f, 7.0f, 1.0f}, {3.0f, 0.0f, -6.0f}));

    s.camera =
        perspective("bench", 50.0f, static_cast<float>(s.width) / static_cast<float>(s.height), 0.1f, 100.0f);
    s.cameraPosition = {0.0f, 6.0f, 9.0f};
    s.cameraTarget = {0.0f, 0.0f, -4.0f};
    w.addCamera(s.camera, Transform::lookAt(s.cameraPosition, s.cameraTarget));
    return finish(w, s, file, error);
}

namespace {

template <typename T>
TestScene entry(std::string name, std::string description,
                std::optional<T> (*write)(const fs::path&, std::string&)) {
    return {std::move(name), std::move(description),
            [write](const fs::path& file, std::string& error) -> std::optional<SceneContents> {
                std::optional<T> s = write(file, error);
                if (!s) {
                    return std::nullopt;
                }
                return s->contents;
            }};
}

} // namespace

std::vector<TestScene> testScenes() {
    return {
        entry("plane-point-light",
              "a 20x20 plane (diffuse 0.8 0.6 0.4, roughness 0.5) under one point light, orthographic view "
              "from above",
              &writePlanePointLight),
        entry("ao-open-plane", "an open plane seen obliquely, one directional light: nothing to occlude",
              &writeAoOpenPlane),
        entry("ao-inner-corner",
              "a floor and two walls meeting in an inner corner, the camera looking into it",
              &writeAoInnerCorner),
        entry("fog-depths",
              "four camera-facing quads at view depths 2, 5, 10 and 20, one per image quarter, zfar 40",
              &writeFogDepths),
        entry("no-lights", "boxes and spheres on a floor with no lights, nothing emissive, no glow",
              &writeNoLights),
        entry("emissive-glow", "a dark room with a glowing emissive panel (Glow 1) and one dim point light",
              &writeEmissiveGlow),
        entry("room",
              "the showcase: a closed 12-unit-deep room with a glowing ceiling panel, six spheres of varied "
              "materials, a normal-mapped brick wall, a parallax floor, a two-sided masked leaf, a point and "
              "a spot light",
              &writeRoom),
        entry("bench-30",
              "30 meshes on a floor, six materials, four lights, one glowing sphere: the 1080p "
              "per-pass benchmark",
              &writeBench30),
    };
}

std::optional<TestScene> findTestScene(std::string_view name) {
    for (TestScene& s : testScenes()) {
        if (s.name == name) {
            return std::move(s);
        }
    }
    return std::nullopt;
}

} // namespace ppfx::deferred::testscenes
