// The generated pictures of the test scenes: a checker for colour maps, bricks as heights and as a
// tangent-space normal map, and a leaf's shape for alpha masking. Made in code, so the repository holds no
// binary textures and a test knows what every texel is.
#pragma once

#include "testscenes/Rgba8Image.h"

#include <glm/glm.hpp>
#include <vector>

namespace ppfx::deferred::testscenes {

// Heights in [0, 1], rows top-down like the images made from them; reads wrap around, as a repeating
// texture does.
struct HeightField {
    int width = 0;
    int height = 0;
    std::vector<float> values;

    [[nodiscard]] float at(int x, int y) const {
        const int wx = ((x % width) + width) % width;
        const int wy = ((y % height) + height) % height;
        return values[static_cast<std::size_t>(wy) * width + wx];
    }
};

// cells x cells squares alternating between two colours (given as sRGB-encoded values in [0, 1]).
Rgba8Image checkerImage(int size, int cells, const glm::vec3& a, const glm::vec3& b);

// rows of bricks (columns per row), half a brick offset on every other row when staggered: mortar at 0,
// brick faces at 1, joined by bevels `bevel` texels wide. Tiles the plane seamlessly.
HeightField brickHeights(int width, int height, int rows, int columns, int mortar, int bevel, bool staggered);

// The heights as grey (R = G = B = height, A = 1), the form a HeightMap extras texture takes.
Rgba8Image heightImage(const HeightField& heights);

// Tangent-space normals of the surface lifted by strength * height (in texels): +X along the image's
// right (u), +Y up the image (towards smaller v), +Z out of the surface, each as n * 0.5 + 0.5.
Rgba8Image normalMapImage(const HeightField& heights, float strength);

// A leaf pointing up, stem at the bottom: green with a lighter midrib, alpha 1 on the leaf and 0 around it.
Rgba8Image leafImage(int width, int height);

// Whether leafImage's texel at (x, y) of a width x height image is on the leaf (alpha 1).
bool onLeaf(int x, int y, int width, int height);

} // namespace ppfx::deferred::testscenes
