#include "gpu/EnvironmentCube.h"

#include "gpu/Uniforms.h"

#include <algorithm>

namespace ppfx::deferred {

int environmentCubeSize(int latLongWidth) {
    int size = 16;
    while (size < 1024 && size * 2 <= latLongWidth / 4) {
        size *= 2;
    }
    return size;
}

gpu::TextureHandle makeEnvironmentCube(GLuint latLong, int latLongWidth, ShaderCache& shaders,
                                       Diagnostics& diags) {
    const gpu::Program* p = shaders.get("deferred/screen.vert", "deferred/LatLongToCube.frag", {}, diags);
    if (p == nullptr) {
        return {};
    }
    const int size = environmentCubeSize(latLongWidth);
    int levels = 1;
    while ((size >> levels) > 0) {
        ++levels;
    }
    gpu::TextureHandle cube = gpu::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(cube.get(), levels, GL_RGBA16F, size, size);
    glTextureParameteri(cube.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(cube.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gpu::FramebufferHandle fbo = gpu::createFramebuffer();
    gpu::VertexArrayHandle vao = gpu::createVertexArray();
    glUseProgram(p->get());
    bindTexture(*p, "uLatLong", 0, latLong);
    glBindSampler(0, 0);
    setUniform(*p, "uSize", static_cast<float>(size));
    glBindVertexArray(vao.get());
    glDisable(GL_BLEND);
    glViewport(0, 0, size, size);
    for (int face = 0; face < 6; ++face) {
        glNamedFramebufferTextureLayer(fbo.get(), GL_COLOR_ATTACHMENT0, cube.get(), 0, face);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
        setUniform(*p, "uFace", face);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGenerateTextureMipmap(cube.get());
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    return cube;
}

} // namespace ppfx::deferred
