// A glTF camera as a scene describes it to GltfWriter. tinygltf writes zfar whatever its value, and glTF
// forbids zfar 0, so an infinite perspective projection cannot be written: every camera has a finite zfar.
#pragma once

#include "scene/SceneCamera.h"

#include <string>

namespace ppfx::deferred::testscenes {

struct CameraDesc {
    std::string name;
    ProjectionType type = ProjectionType::Perspective;
    float yfov = 0.785398f; // radians, perspective
    float aspect = 0.0f;    // width / height; 0: not written, the viewport's aspect is used
    float znear = 0.1f;
    float zfar = 100.0f;
    float xmag = 1.0f; // half width, orthographic
    float ymag = 1.0f; // half height, orthographic
};

} // namespace ppfx::deferred::testscenes
