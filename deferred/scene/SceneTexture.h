// One texture image of a scene, decoded on the CPU. Whether it is sampled as colour (sRGB, converted to
// linear when sampled, as the seed does for DiffuseMap, LightMap, EmissiveMap and ReflectionMap) or as data
// (normal, metallic-roughness, occlusion, height maps) is a property of the material slot that uses it, not
// of the image: glTF lets one image serve both, so both flags are kept and the renderer makes one GL texture
// per use.
#pragma once

#include "image/Image.h"

#include <string>

namespace ppfx::deferred {

// glTF sampler values; they are the OpenGL enums, so the renderer passes them through.
struct TextureSampler {
    int magFilter = 0x2601; // GL_LINEAR
    int minFilter = 0x2703; // GL_LINEAR_MIPMAP_LINEAR (glTF leaves it to the client when absent)
    int wrapS = 0x2901;     // GL_REPEAT
    int wrapT = 0x2901;
};

struct SceneTexture {
    std::string name; // the image's name, its URI, or "images[3]" (for messages and the viewer)
    // Four channels (RGBA), rows top-down. U8 for 8-bit images, U16 for 16-bit PNGs, F16/F32 for EXR/HDR
    // files named by URI or extras.
    image::Image image;
    TextureSampler sampler;
    bool usedAsColour = false;
    bool usedAsData = false;
};

} // namespace ppfx::deferred
