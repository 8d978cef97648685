#include "gpu/SceneGpu.h"

#include "gpu/ImageTransfer.h"
#include "image/Colour.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ppfx::deferred {

namespace {

GeometryGpu uploadGeometry(const MeshGeometry& g) {
    GeometryGpu out;
    const std::size_t n = g.vertexCount();
    out.hasUv = g.uv0.size() == n * 2;
    out.hasTangents = g.tangents.size() == n * 4;
    const std::size_t posBytes = g.positions.size() * sizeof(float);
    const std::size_t nrmBytes = g.normals.size() * sizeof(float);
    const std::size_t uvBytes = out.hasUv ? g.uv0.size() * sizeof(float) : 0;
    const std::size_t tanBytes = out.hasTangents ? g.tangents.size() * sizeof(float) : 0;
    std::vector<std::byte> data(posBytes + nrmBytes + uvBytes + tanBytes);
    std::memcpy(data.data(), g.positions.data(), posBytes);
    std::memcpy(data.data() + posBytes, g.normals.data(), nrmBytes);
    if (uvBytes != 0) {
        std::memcpy(data.data() + posBytes + nrmBytes, g.uv0.data(), uvBytes);
    }
    if (tanBytes != 0) {
        std::memcpy(data.data() + posBytes + nrmBytes + uvBytes, g.tangents.data(), tanBytes);
    }
    GLuint name = 0;
    glCreateBuffers(1, &name);
    out.vertices = gpu::BufferHandle(name);
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(data.size()), data.data(), 0);
    glCreateBuffers(1, &name);
    out.indices = gpu::BufferHandle(name);
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(g.indices.size() * sizeof(std::uint32_t)),
                         g.indices.data(), 0);
    out.indexCount = static_cast<GLsizei>(g.indices.size());
    out.vao = gpu::createVertexArray();
    const GLuint vao = out.vao.get();
    auto attribute = [&](GLuint index, GLint components, std::size_t offset) {
        glVertexArrayVertexBuffer(vao, index, out.vertices.get(), static_cast<GLintptr>(offset),
                                  static_cast<GLsizei>(components * sizeof(float)));
        glVertexArrayAttribFormat(vao, index, components, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(vao, index, index);
        glEnableVertexArrayAttrib(vao, index);
    };
    attribute(0, 3, 0);
    attribute(1, 3, posBytes);
    // Missing uv and tangents read the context's generic attribute values, which the GBuffer pass sets.
    if (out.hasUv) {
        attribute(2, 2, posBytes + nrmBytes);
    }
    if (out.hasTangents) {
        attribute(3, 4, posBytes + nrmBytes + uvBytes);
    }
    glVertexArrayElementBuffer(vao, out.indices.get());
    return out;
}

int mipLevels(int w, int h) {
    int levels = 1;
    while ((w | h) >> levels) {
        ++levels;
    }
    return levels;
}

void applySampler(GLuint tex, const TextureSampler& s) {
    glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, s.minFilter);
    glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, s.magFilter);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_S, s.wrapS);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_T, s.wrapT);
    // The original's Anisotropic x8, for filtered mipmapped textures only: a sampler asking for nearest
    // texels must get them (llvmpipe filters linearly under anisotropy whatever the minification filter
    // says).
    if (s.minFilter == GL_LINEAR_MIPMAP_LINEAR || s.minFilter == GL_LINEAR_MIPMAP_NEAREST) {
        glTextureParameterf(tex, GL_TEXTURE_MAX_ANISOTROPY, 8.0f);
    }
}

// Rows top-down in the image, texture rows bottom-up: glTF's uv (0,0) is the image's top-left, so the
// upload keeps the file's row order and the shaders sample at (u, v) directly. (A flipped upload would
// need 1 - v everywhere.)
gpu::TextureHandle uploadMipmapped(const image::Image& img, GLenum internalFormat, GLenum type,
                                   const void* pixels, const TextureSampler& sampler, std::size_t& bytes) {
    gpu::TextureHandle tex = gpu::createTexture(GL_TEXTURE_2D);
    const int levels = mipLevels(img.width, img.height);
    glTextureStorage2D(tex.get(), levels, internalFormat, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(tex.get(), 0, 0, 0, img.width, img.height, GL_RGBA, type, pixels);
    glGenerateTextureMipmap(tex.get());
    applySampler(tex.get(), sampler);
    bytes += img.byteSize() * 4 / 3;
    return tex;
}

} // namespace

SceneGpu::SceneGpu(const Scene& scene, bool gammaCorrection) : scene_(scene) {
    for (const MeshInstance& inst : scene.instances()) {
        const MeshGeometry* g = inst.geometry.get();
        if (g != nullptr && geometry_.find(g) == geometry_.end()) {
            bytes_ += g->positions.size() * sizeof(float) * 4;
            geometry_.emplace(g, uploadGeometry(*g));
        }
    }
    textures_.resize(scene.textures().size());
    for (std::size_t i = 0; i < scene.textures().size(); ++i) {
        const SceneTexture& t = scene.textures()[i];
        const image::Image& img = t.image;
        TextureGpu& out = textures_[i];
        const GLenum type = gpu::glTypeFor(img.type);
        out.data = uploadMipmapped(img, gpu::internalFormatFor(img.type), type, img.pixels.data(), t.sampler,
                                   bytes_);
        if (!t.usedAsColour) {
            continue;
        }
        if (!gammaCorrection || img.encoding == image::Encoding::Linear) {
            continue; // colour() falls back to the data texture
        }
        if (img.type == image::PixelType::U8) {
            // A view reinterprets the same storage as sRGB: no second copy.
            GLuint view = 0;
            glGenTextures(1, &view);
            glTextureView(view, GL_TEXTURE_2D, out.data.get(), GL_SRGB8_ALPHA8, 0,
                          static_cast<GLuint>(mipLevels(img.width, img.height)), 0, 1);
            out.colour = gpu::TextureHandle(view);
            applySampler(view, t.sampler);
        } else {
            // 16-bit colour maps have no sRGB texture format: decode on the CPU into float.
            std::vector<float> lin(static_cast<std::size_t>(img.width) * img.height * 4);
            for (int y = 0; y < img.height; ++y) {
                for (int x = 0; x < img.width; ++x) {
                    for (int c = 0; c < 4; ++c) {
                        const float v = img.sample(x, y, c);
                        lin[(static_cast<std::size_t>(y) * img.width + x) * 4 + c] =
                            c < 3 ? image::srgbToLinear(v) : v;
                    }
                }
            }
            out.colour = uploadMipmapped(img, GL_RGBA32F, GL_FLOAT, lin.data(), t.sampler, bytes_);
        }
    }
    if (scene.environment()) {
        const image::Image& env = *scene.environment();
        TextureSampler s;
        s.minFilter = GL_LINEAR_MIPMAP_LINEAR;
        s.wrapT = GL_CLAMP_TO_EDGE;
        environment_ = gpu::uploadImage(env);
        glGenerateTextureMipmap(environment_.get());
        applySampler(environment_.get(), s);
        bytes_ += env.byteSize();
    }
}

const GeometryGpu& SceneGpu::geometry(const MeshInstance& inst) const {
    return geometry_.at(inst.geometry.get());
}

GLuint SceneGpu::texture(const TextureSlot& slot) const {
    if (!slot.present() || slot.texture >= static_cast<int>(textures_.size())) {
        return 0;
    }
    const TextureGpu& t = textures_[static_cast<std::size_t>(slot.texture)];
    if (slot.srgb && t.colour) {
        return t.colour.get();
    }
    return t.data.get();
}

} // namespace ppfx::deferred
