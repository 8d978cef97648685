#include "format/TextureFormat.h"

#include <array>
#include <utility>

namespace ppfx::format {

namespace {
constexpr std::array<std::pair<std::string_view, TextureFormat>, 4> kFormats{{
    {"R8G8B8", TextureFormat::R8G8B8},
    {"R8G8B8A8", TextureFormat::R8G8B8A8},
    {"R16G16B16A16F", TextureFormat::R16G16B16A16F},
    {"R32G32B32A32F", TextureFormat::R32G32B32A32F},
}};
} // namespace

std::optional<TextureFormat> textureFormatFromName(std::string_view name) {
    for (const auto& [n, f] : kFormats) {
        if (n == name) {
            return f;
        }
    }
    return std::nullopt;
}

const char* textureFormatName(TextureFormat f) {
    for (const auto& [n, fmt] : kFormats) {
        if (fmt == f) {
            return n.data();
        }
    }
    return "R8G8B8";
}

bool isFloatFormat(TextureFormat f) {
    return f == TextureFormat::R16G16B16A16F || f == TextureFormat::R32G32B32A32F;
}

bool hasAlpha(TextureFormat f) {
    return f != TextureFormat::R8G8B8;
}

int targetBytesPerPixel(TextureFormat f) {
    switch (f) {
    case TextureFormat::R8G8B8:
    case TextureFormat::R8G8B8A8:
        return 4;
    case TextureFormat::R16G16B16A16F:
        return 8;
    case TextureFormat::R32G32B32A32F:
        return 16;
    }
    return 4;
}

} // namespace ppfx::format
