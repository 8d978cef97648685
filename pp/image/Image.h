// CPU-side images: what is read from and written to files, and what crosses to and from the GPU.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ppfx::image {

// Storage type of one channel. Half floats are kept as their 16-bit pattern (uint16_t).
enum class PixelType { U8, U16, F16, F32 };

// How the stored numbers relate to light: sRGB-encoded (8/16-bit files, by default) or linear (EXR, HDR).
enum class Encoding { Srgb, Linear };

std::size_t bytesPerChannel(PixelType t);
const char* pixelTypeName(PixelType t); // "uint8", "uint16", "half", "float"
bool isFloat(PixelType t);

// std::allocator, except that a vector growing by resize() leaves the new bytes as they are instead of
// writing zeros. Large blocks come straight from the kernel, and a page stays out of resident memory until
// something writes it: a decoder then costs the memory of the rows it has decoded, so a corrupt header
// claiming 20000x20000 pixels over a few bytes of data fails without first zero-filling 1.2 GB.
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = UninitialisedAllocator<U>;
    };
    UninitialisedAllocator() = default;
    template <class U>
    UninitialisedAllocator(const UninitialisedAllocator<U>& /*other*/) noexcept {}
    template <class U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U; // default-initialised: nothing written for std::byte
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

// A tightly packed, interleaved image. Rows are stored top-down (row 0 is the top of the picture), as in
// files.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0; // 1 (Y), 2 (YA), 3 (RGB) or 4 (RGBA)
    PixelType type = PixelType::U8;
    Encoding encoding = Encoding::Srgb;
    std::vector<std::byte, UninitialisedAllocator<std::byte>> pixels;

    [[nodiscard]] std::size_t rowBytes() const {
        return static_cast<std::size_t>(width) * channels * bytesPerChannel(type);
    }
    [[nodiscard]] std::size_t byteSize() const { return rowBytes() * static_cast<std::size_t>(height); }
    [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }

    // Channel value converted to float: unorm types map to [0,1], halfs and floats as stored.
    [[nodiscard]] float sample(int x, int y, int c) const;
    // Stores a float into a channel: unorm types are rounded to nearest and clamped, floats stored as is.
    void store(int x, int y, int c, float v);

    // Pixels all zero.
    static Image allocate(int width, int height, int channels, PixelType type, Encoding encoding);
    // Pixels left unwritten, for a caller that writes every byte or discards the image (a decoder).
    static Image allocateForOverwrite(int width, int height, int channels, PixelType type, Encoding encoding);
};

// IEEE half <-> float, round to nearest even; overflow goes to +-Inf (callers clamp before, where they must).
float halfToFloat(std::uint16_t h);
std::uint16_t floatToHalf(float f);

} // namespace ppfx::image
