// The inputs every post-process fragment shader may use (docs/formats.md, "Shader contract"). Include it, or
// declare the same names yourself: the runtime binds by name.
#pragma once

in vec2 vTexCoord;    // normalized position in the target, (0,0) = lower-left
in vec2 vSourcePixel; // the same position in SourceColor pixels
in vec2 vScenePixel;  // the same position in SceneColor pixels

out vec4 fragColor;
