#include "testscenes/TextureImages.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ppfx::deferred::testscenes {

Rgba8Image checkerImage(int size, int cells, const glm::vec3& a, const glm::vec3& b) {
    Rgba8Image img = Rgba8Image::filled(size, size, {0, 0, 0, 255});
    const int cell = std::max(1, size / std::max(1, cells));
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const bool odd = ((x / cell) + (y / cell)) % 2 == 1;
            img.set(x, y, glm::vec4(odd ? b : a, 1.0f));
        }
    }
    return img;
}

HeightField brickHeights(int width, int height, int rows, int columns, int mortar, int bevel,
                         bool staggered) {
    HeightField f;
    f.width = width;
    f.height = height;
    f.values.resize(static_cast<std::size_t>(width) * height);
    const float brickH = static_cast<float>(height) / static_cast<float>(rows);
    const float brickW = static_cast<float>(width) / static_cast<float>(columns);
    const float halfMortar = 0.5f * static_cast<float>(mortar);
    for (int y = 0; y < height; ++y) {
        const float py = static_cast<float>(y) + 0.5f;
        const int row = static_cast<int>(py / brickH);
        const float shift = (staggered && row % 2 == 1) ? 0.5f * brickW : 0.0f;
        for (int x = 0; x < width; ++x) {
            const float px = std::fmod(static_cast<float>(x) + 0.5f + shift, static_cast<float>(width));
            // Distance to the nearest joint; joints sit on the brick borders, so the pattern wraps.
            const float dx = std::min(std::fmod(px, brickW), brickW - std::fmod(px, brickW));
            const float dy = std::min(std::fmod(py, brickH), brickH - std::fmod(py, brickH));
            const float d = std::min(dx, dy) - halfMortar;
            const float h =
                bevel > 0 ? std::clamp(d / static_cast<float>(bevel), 0.0f, 1.0f) : (d > 0.0f ? 1.0f : 0.0f);
            f.values[static_cast<std::size_t>(y) * width + x] = h;
        }
    }
    return f;
}

Rgba8Image heightImage(const HeightField& heights) {
    Rgba8Image img = Rgba8Image::filled(heights.width, heights.height, {0, 0, 0, 255});
    for (int y = 0; y < heights.height; ++y) {
        for (int x = 0; x < heights.width; ++x) {
            const float h = heights.at(x, y);
            img.set(x, y, {h, h, h, 1.0f});
        }
    }
    return img;
}

Rgba8Image normalMapImage(const HeightField& heights, float strength) {
    Rgba8Image img = Rgba8Image::filled(heights.width, heights.height, {128, 128, 255, 255});
    for (int y = 0; y < heights.height; ++y) {
        for (int x = 0; x < heights.width; ++x) {
            const float dhdx = 0.5f * (heights.at(x + 1, y) - heights.at(x - 1, y));
            // Rows run down the image, the tangent frame's +Y runs up it.
            const float dhdup = 0.5f * (heights.at(x, y - 1) - heights.at(x, y + 1));
            const glm::vec3 n = glm::normalize(glm::vec3(-strength * dhdx, -strength * dhdup, 1.0f));
            img.set(x, y, glm::vec4(n * 0.5f + 0.5f, 1.0f));
        }
    }
    return img;
}

bool onLeaf(int x, int y, int width, int height) {
    const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 0.5f;
    const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
    constexpr float tip = 0.04f;
    constexpr float base = 0.82f;
    if (v >= base) {
        return v < 0.98f && std::abs(u) < 0.025f; // the stem
    }
    if (v <= tip) {
        return false;
    }
    // Widest a little below the middle, pointed at the tip, rounded towards the stem.
    const float s = (v - tip) / (base - tip);
    const float halfWidth =
        0.46f * std::pow(std::sin(std::numbers::pi_v<float> * s), 0.8f) * (0.75f + 0.25f * s);
    return std::abs(u) < halfWidth;
}

Rgba8Image leafImage(int width, int height) {
    Rgba8Image img = Rgba8Image::filled(width, height, {0, 0, 0, 0});
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            if (!onLeaf(x, y, width, height)) {
                continue; // transparent black: filtering at the edge blends towards no colour
            }
            const float u = std::abs((static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 0.5f);
            const bool midrib = u < 0.012f;
            img.set(x, y,
                    midrib ? glm::vec4(0.55f, 0.75f, 0.35f, 1.0f) : glm::vec4(0.25f, 0.55f, 0.15f, 1.0f));
        }
    }
    return img;
}

} // namespace ppfx::deferred::testscenes
