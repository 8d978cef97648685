// The scene's lat-long environment as a mipmapped cube map, made once on the GPU, for the GBuffer's cubic
// environment reflections (the seed's FS_CUBEREFLECTIONMAP).
#pragma once

#include "gpu/GlObject.h"
#include "gpu/ShaderCache.h"

namespace ppfx::deferred {

// Face size: a quarter of the lat-long's width (the same angular resolution at the equator), a power of two
// between 16 and 1024. Returns an empty handle after reporting shader errors.
gpu::TextureHandle makeEnvironmentCube(GLuint latLong, int latLongWidth, ShaderCache& shaders,
                                       Diagnostics& diags);

int environmentCubeSize(int latLongWidth);

} // namespace ppfx::deferred
