// The load stage of the deferred core: a glTF 2.0 file (.gltf with external or data: URI buffers and images,
// or .glb) into an immutable CPU Scene. No GL. Every problem goes to the Diagnostics sink with the file as
// location; tinygltf gives no line numbers, so messages name the JSON path ("meshes[2].primitives[0]").
//
// Diagnostic codes of this stage (listed in docs/formats.md):
//   PPD001 error   the scene file cannot be opened or read, or is neither .gltf nor .glb
//   PPD002 error   the file is not valid glTF: JSON syntax, GLB container, or structure tinygltf rejects
//   PPD003 error   a buffer or image file named by a URI is missing or unreadable
//   PPD004 error   an image cannot be decoded (corrupt, or a format neither stb nor OpenImageIO reads)
//   PPD005 error   extensionsRequired names an extension ppfx does not implement
//   PPD006 warning extensionsUsed names an extension ppfx ignores (the file stays renderable without it)
//   PPD007 error   an accessor or buffer view reaches outside its buffer view or buffer, or has a bad stride
//   PPD008 error   sparse accessors are not supported
//   PPD009 error   an accessor has the wrong type or component type for its use, or a primitive an unknown
//   mode PPD010 warning a points or lines primitive is skipped (the deferred core draws triangles only)
//   PPD011 error   inconsistent geometry: no POSITION, attribute counts differ, index past the vertex count,
//                  index count not a multiple of 3
//   PPD012 error   nothing to draw: no scene, or the scene has no triangle primitives
//   PPD013 error   a reference to a node, mesh, material, texture, image, camera, light or buffer is out of
//                  range, or the node graph has a cycle or a node with two parents
//   PPD014 warning a feature is ignored: skins, morph targets, TEXCOORD_1 textures, texture transforms,
//                  projective textures on directional lights
//   PPD015 error   bad camera parameters (yfov, znear, zfar, xmag, ymag, aspectRatio)
//   PPD016 error   bad light parameters (unknown type, negative intensity or range, spot cone angles out of
//                  0 <= inner < outer <= pi/2)
//   PPD017 warning an extras value of a known name has the wrong type or range and is ignored
//   PPD018 error   the environment image cannot be read (warning when it is not 2:1 lat-long)
//   PPD019 error   non-finite numbers in node transforms or vertex positions
//
// Material and light extras (the seed's parameters that glTF lacks; names as in the seed):
//   material.extras: HeightMap, LightMap, GlowMap, ReflectionMap: a texture, given either as a glTF texture
//   index (number) or an image path relative to the glTF file (string); ParallaxScale, Glow,
//   IndexOfRefraction, FresnelReflectionPower: numbers. KHR_materials_ior also sets IndexOfRefraction.
//   light.extras: ProjectiveTexture, a texture as above (spot and point lights).
//   The glTF file's top-level extras (or the default scene's): EnvironmentMap, an image path (EXR/HDR
//   lat-long).
#pragma once

#include "base/Diagnostic.h"
#include "scene/Scene.h"

#include <optional>
#include <string>

namespace ppfx::deferred {

struct SceneLoadOptions {
    // An environment image that replaces the file's extras.EnvironmentMap (the scene-renderer file names it).
    std::string environmentPath;
};

// Returns the scene, or nullopt when any error was reported (warnings leave the scene usable).
std::optional<Scene> loadScene(const std::string& path, Diagnostics& diags,
                               const SceneLoadOptions& options = {});

// The extensions loadScene implements (what extensionsRequired may name).
bool isSupportedGltfExtension(const std::string& name);

} // namespace ppfx::deferred
