// The only header that includes OpenGL. GLVND's libOpenGL exports every core 4.5 entry point, so no loader is
// needed on Mesa or NVIDIA; only the GPU layer (pp/gpu, pp/runtime's GL parts) includes this.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
