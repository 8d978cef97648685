// The four chain texture formats of the .pp format. R8G8B8 has no renderable 3-channel counterpart in core
// GL; it becomes an RGBA8 target whose alpha is forced to 1.
#pragma once

#include <optional>
#include <string_view>

namespace ppfx::format {

enum class TextureFormat { R8G8B8, R8G8B8A8, R16G16B16A16F, R32G32B32A32F };

// Exact, case-sensitive names as in the seed: "R8G8B8", ...
std::optional<TextureFormat> textureFormatFromName(std::string_view name);
const char* textureFormatName(TextureFormat f);
bool isFloatFormat(TextureFormat f);
bool hasAlpha(TextureFormat f);
// Bytes per pixel of the GPU target (RGBA8 for both 8-bit formats).
int targetBytesPerPixel(TextureFormat f);

} // namespace ppfx::format
