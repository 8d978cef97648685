// An immutable CPU scene: what the load stage of the deferred core produces from a glTF file, before anything
// touches GL. The node hierarchy is flattened into mesh instances, cameras and lights with world transforms,
// because the renderer draws instances and never needs the tree again.
#pragma once

#include "image/Image.h"
#include "scene/Aabb.h"
#include "scene/MeshInstance.h"
#include "scene/SceneCamera.h"
#include "scene/SceneLight.h"
#include "scene/SceneMaterial.h"
#include "scene/SceneTexture.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::deferred {

// Unit vector from the scene's centre towards the default camera: 30 degrees above the horizon, turned 30
// degrees from +Z towards +X.
inline const glm::vec3 kDefaultViewDirection{0.4330127f, 0.5f, 0.75f};

class Scene {
public:
    struct Parts {
        std::string source; // the file it came from
        std::vector<MeshInstance> instances;
        std::vector<SceneMaterial> materials;
        std::vector<SceneTexture> textures;
        std::vector<SceneCamera> cameras;
        std::vector<SceneLight> lights;
        std::optional<image::Image> environment; // lat-long, linear (EXR/HDR), for background and reflection
    };

    explicit Scene(Parts parts);

    [[nodiscard]] const std::string& source() const { return parts_.source; }
    [[nodiscard]] const std::vector<MeshInstance>& instances() const { return parts_.instances; }
    [[nodiscard]] const std::vector<SceneMaterial>& materials() const { return parts_.materials; }
    [[nodiscard]] const std::vector<SceneTexture>& textures() const { return parts_.textures; }
    [[nodiscard]] const std::vector<SceneCamera>& cameras() const { return parts_.cameras; }
    [[nodiscard]] const std::vector<SceneLight>& lights() const { return parts_.lights; }
    [[nodiscard]] const std::optional<image::Image>& environment() const { return parts_.environment; }
    // World AABB of all mesh instances; empty when there are none.
    [[nodiscard]] const Aabb& bounds() const { return bounds_; }

    // A perspective camera (45 degree vertical field of view) looking at the bounds' centre from
    // kDefaultViewDirection,
    // far enough that the bounding sphere fits both fields of view at this aspect, with near and far planes
    // around the sphere. A scene without geometry is framed as the unit cube around the origin.
    [[nodiscard]] SceneCamera defaultCamera(float aspect) const;

private:
    Parts parts_;
    Aabb bounds_;
};

} // namespace ppfx::deferred
