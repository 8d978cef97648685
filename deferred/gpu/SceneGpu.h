// The instantiate stage of a scene: its geometry and textures on the GPU. Geometry shared by several
// instances is uploaded once; each texture image becomes one immutable RGBA texture with mipmaps, plus an
// sRGB view of the same storage when a material samples it as colour, so colour maps are decoded to linear
// by the texture unit before filtering (exactly the IEC curve, not the original's 2.2 power).
#pragma once

#include "gpu/GlObject.h"
#include "scene/Scene.h"

#include <map>
#include <vector>

namespace ppfx::deferred {

struct GeometryGpu {
    gpu::VertexArrayHandle vao;
    gpu::BufferHandle vertices; // positions, normals, uv0, tangents, each a separate range of one buffer
    gpu::BufferHandle indices;
    GLsizei indexCount = 0;
    bool hasUv = false;
    bool hasTangents = false;
};

struct TextureGpu {
    gpu::TextureHandle data;   // sampled as stored
    gpu::TextureHandle colour; // sRGB view, or a linear copy for 16-bit colour maps; empty if never colour
};

class SceneGpu {
public:
    // Needs a current GL context. gammaCorrection false samples colour maps as stored (the GBuffer's
    // NoGammaCorrection flag).
    SceneGpu(const Scene& scene, bool gammaCorrection);

    [[nodiscard]] const GeometryGpu& geometry(const MeshInstance& inst) const;
    // The GL texture of a material slot, 0 when the slot is empty.
    [[nodiscard]] GLuint texture(const TextureSlot& slot) const;
    // The environment as the lat-long 2D texture, for the background, and as a cube map, for reflections
    // (0 when the scene has none).
    [[nodiscard]] GLuint environmentLatLong() const { return environment_.get(); }
    [[nodiscard]] GLuint environmentCube() const { return environmentCube_.get(); }
    // Made by the renderer, which has the shaders for it (gpu/EnvironmentCube.h).
    void setEnvironmentCube(gpu::TextureHandle cube) { environmentCube_ = std::move(cube); }
    [[nodiscard]] const Scene& scene() const { return scene_; }
    [[nodiscard]] std::size_t bytes() const { return bytes_; }

private:
    const Scene& scene_;
    std::map<const MeshGeometry*, GeometryGpu> geometry_;
    std::vector<TextureGpu> textures_;
    gpu::TextureHandle environment_;
    gpu::TextureHandle environmentCube_;
    std::size_t bytes_ = 0;
};

} // namespace ppfx::deferred
