// An 8-bit RGBA picture made in memory for a scene's textures. Rows run top-down because glTF puts texture
// coordinate v = 0 at the first row of the image.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace ppfx::deferred::testscenes {

struct Rgba8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; // width * height * 4 bytes

    static Rgba8Image filled(int width, int height, const glm::u8vec4& rgba) {
        Rgba8Image img;
        img.width = width;
        img.height = height;
        img.pixels.reserve(static_cast<std::size_t>(width) * height * 4);
        for (int i = 0; i < width * height; ++i) {
            img.pixels.insert(img.pixels.end(), {rgba.r, rgba.g, rgba.b, rgba.a});
        }
        return img;
    }

    // Stores values in [0, 1], rounded to the nearest byte; out-of-range values are clamped.
    void set(int x, int y, const glm::vec4& rgba) {
        const glm::vec4 c = glm::round(glm::clamp(rgba, 0.0f, 1.0f) * 255.0f);
        std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
        for (int i = 0; i < 4; ++i) {
            p[i] = static_cast<std::uint8_t>(c[i]);
        }
    }
    // FNV-1a over the size and the bytes: lets a test check a decoded texture against the one written
    // without keeping a copy of every texture.
    [[nodiscard]] std::uint64_t hash() const {
        std::uint64_t h = 14695981039346656037ull;
        const auto mix = [&h](std::uint64_t byte) { h = (h ^ byte) * 1099511628211ull; };
        for (int shift = 0; shift < 32; shift += 8) {
            mix((static_cast<std::uint32_t>(width) >> shift) & 0xff);
            mix((static_cast<std::uint32_t>(height) >> shift) & 0xff);
        }
        for (std::uint8_t b : pixels) {
            mix(b);
        }
        return h;
    }
    [[nodiscard]] glm::u8vec4 at(int x, int y) const {
        const std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
        return {p[0], p[1], p[2], p[3]};
    }
};

} // namespace ppfx::deferred::testscenes
