#include "image/ExrHeaderCheck.h"

#include <ImfVersion.h>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace ppfx::image::codec {

namespace {

// The value sizes of the attribute types OpenEXR reads by their content (0: a type read by its size field).
std::size_t fixedSize(std::string_view type) {
    static constexpr std::pair<std::string_view, std::size_t> sizes[] = {
        {"box2i", 16},   {"box2f", 16},    {"compression", 1}, {"deepImageState", 1},
        {"envmap", 1},   {"lineOrder", 1}, {"float", 4},       {"double", 8},
        {"int", 4},      {"v2i", 8},       {"v2f", 8},         {"v2d", 16},
        {"v3i", 12},     {"v3f", 12},      {"v3d", 24},        {"m33f", 36},
        {"m33d", 72},    {"m44f", 64},     {"m44d", 128},      {"chromaticities", 32},
        {"keycode", 28}, {"rational", 8},  {"timecode", 8},    {"tiledesc", 9}};
    for (const auto& [name, size] : sizes) {
        if (name == type) {
            return size;
        }
    }
    return 0;
}

std::uint32_t u32(const unsigned char* p) {
    std::uint32_t v = 0;
    std::memcpy(&v, p, 4); // little-endian in the file, as on every host ppfx runs
    return v;
}

// A channel list's length up to its terminating empty name, and the bytes a pixel of all its channels takes;
// 0 when it does not end within n bytes.
std::size_t channelListLength(const unsigned char* p, std::size_t n, std::uint64_t& pixelBytes) {
    std::size_t i = 0;
    pixelBytes = 0;
    while (i < n && p[i] != 0) {
        const auto* end = static_cast<const unsigned char*>(std::memchr(p + i, 0, n - i));
        if (end == nullptr || static_cast<std::size_t>(end - p) + 1 + 16 > n) {
            return 0;
        }
        i = static_cast<std::size_t>(end - p) + 1;
        pixelBytes += u32(p + i) == 1 ? 2 : 4; // HALF; UINT and FLOAT (and invalid types) at their widest
        i += 16;                               // pixel type, pLinear and reserved, x and y sampling
    }
    return i < n ? i + 1 : 0;
}

// One part's claims about its pixels, checked when its header ends.
struct Part {
    std::uint64_t width = 0, height = 0; // of the data window, 0 when it is not there or empty
    std::uint64_t tileWidth = 0, tileHeight = 0;
    std::uint64_t pixelBytes = 0;
};

} // namespace

bool checkExrHeaders(const InputFile& in, const ReadOptions& options, Diagnostics& diags) {
    const std::vector<unsigned char>& b = in.bytes;
    const bool multipart = Imf::isMultiPart(static_cast<int>(u32(b.data() + 4)));
    const std::uint64_t limit = maxImageBytes(options);
    std::size_t pos = 8;
    auto cString = [&](std::string& out) {
        const auto* end = static_cast<const unsigned char*>(std::memchr(b.data() + pos, 0, b.size() - pos));
        if (end == nullptr) {
            return false;
        }
        out.assign(reinterpret_cast<const char*>(b.data() + pos),
                   static_cast<std::size_t>(end - b.data()) - pos);
        pos = static_cast<std::size_t>(end - b.data()) + 1;
        return true;
    };
    auto tooLarge = [&](const std::string& what) {
        diags.error("PPI003", at(in.path), "image '" + in.path + "' is too large (" + what + ")");
        return false;
    };
    auto size = [](std::uint64_t w, std::uint64_t h) { return std::to_string(w) + "x" + std::to_string(h); };
    Part part;
    while (true) {
        if (pos >= b.size()) {
            reportCorrupt(diags, in.path, "the header ends early (truncated)");
            return false;
        }
        if (b[pos] == 0) { // an empty name ends a header; in a multi-part file, an empty header the list
            ++pos;
            const std::uint64_t pixel = std::max<std::uint64_t>(part.pixelBytes, 2);
            if (part.width > 0 && part.height > 0 &&
                (part.width > limit / part.height || part.width * part.height > limit / pixel)) {
                return tooLarge(size(part.width, part.height));
            }
            // OpenEXR's line buffers and their compressors hold a whole chunk of lines (up to 256, DWAB's),
            // however few lines the image has: an image one line high and millions wide took 280 MB.
            if (part.width > 0 && part.width > limit / (pixel * 256)) {
                return tooLarge(std::to_string(part.width) + " pixels a line, for buffers of 256 lines");
            }
            if (part.tileWidth > 0 && part.tileHeight > 0 &&
                (part.tileWidth > limit / part.tileHeight ||
                 part.tileWidth * part.tileHeight > limit / pixel)) {
                return tooLarge("tiles of " + size(part.tileWidth, part.tileHeight));
            }
            if (!multipart || (pos < b.size() && b[pos] == 0)) {
                return true;
            }
            part = Part{};
            continue;
        }
        std::string name;
        std::string type;
        if (!cString(name) || !cString(type) || b.size() - pos < 4) {
            reportCorrupt(diags, in.path, "the header ends early (truncated)");
            return false;
        }
        const auto claimed = static_cast<std::int32_t>(u32(b.data() + pos));
        pos += 4;
        const std::size_t left = b.size() - pos;
        if (claimed < 0 || static_cast<std::size_t>(claimed) > left) {
            reportCorrupt(diags, in.path,
                          "the header's attribute '" + name + "' claims " + std::to_string(claimed) +
                              " bytes, and the file has " + std::to_string(left) + " left");
            return false;
        }
        const auto n = static_cast<std::size_t>(claimed);
        const unsigned char* value = b.data() + pos;
        std::size_t content = fixedSize(type);
        if (type == "chlist") {
            content = channelListLength(value, n, part.pixelBytes);
        } else if (type == "preview") {
            // Width and height, then 4 bytes a pixel (a product of two 32-bit numbers does not overflow).
            const std::uint64_t pixels =
                n >= 8 ? std::uint64_t{u32(value)} * u32(value + 4) : ~std::uint64_t{0};
            content = pixels <= (n - std::min<std::size_t>(n, 8)) / 4
                          ? 8 + 4 * static_cast<std::size_t>(pixels)
                          : 0;
        }
        if ((content != 0 || type == "chlist" || type == "preview") && content != n) {
            reportCorrupt(diags, in.path,
                          "the header's attribute '" + name + "' of type " + type + " has " +
                              std::to_string(n) + " bytes, its content " + std::to_string(content));
            return false;
        }
        if (type == "box2i" && name == "dataWindow") {
            const std::int64_t w = std::int64_t{static_cast<std::int32_t>(u32(value + 8))} -
                                   static_cast<std::int32_t>(u32(value)) + 1;
            const std::int64_t h = std::int64_t{static_cast<std::int32_t>(u32(value + 12))} -
                                   static_cast<std::int32_t>(u32(value + 4)) + 1;
            part.width = w > 0 && h > 0 ? static_cast<std::uint64_t>(w) : 0;
            part.height = w > 0 && h > 0 ? static_cast<std::uint64_t>(h) : 0;
        } else if (type == "tiledesc") {
            part.tileWidth = u32(value);
            part.tileHeight = u32(value + 4);
        }
        pos += n;
    }
}

} // namespace ppfx::image::codec
