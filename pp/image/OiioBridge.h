// The interface between ppfx and libppfx_oiio.so, the module that reads and writes the formats ppfx has no
// codec of its own for (Radiance HDR, and TIFF variants such as palette, CMYK or signed integers) through
// OpenImageIO. Debian's OpenImageIO pulls in about 260 shared libraries, which cost every process that links
// it about 340 ms at start; as a module loaded with dlopen on first use, only the runs that need it pay.
//
// Both sides are built by the same project with the same compiler and standard library, so the interface uses
// C++ types; kVersion guards against a stale module from an older build. Only header-only types cross.
#pragma once

#include "image/Image.h"

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ppfx::image::oiio {

inline constexpr int kVersion = 1;

// The module's file name; it is looked for next to the executable (see OiioModule.h).
inline constexpr const char* kModuleFileName = "libppfx_oiio.so";

// What the header of an opened file says, in ppfx's terms.
struct FileInfo {
    int width = 0;
    int height = 0;
    int depth = 1;
    int channels = 0;
    // The native type ppfx reads it as: 8-bit U8, 16-bit U16, half F16, everything else F32.
    PixelType type = PixelType::F32;
    std::vector<std::string> channelNames; // in the order the channels are read
};

class Reader {
public:
    virtual ~Reader() = default;
    [[nodiscard]] virtual const FileInfo& info() const = 0;
    // Reads the first `channels` channels of the first subimage at mip level 0 as `type` into dst (tightly
    // packed, top row first). False with a message in error when the pixels cannot be decoded.
    virtual bool read(int channels, PixelType type, void* dst, std::string& error) = 0;
};

struct WriteRequest {
    std::string format; // OpenImageIO's plugin name ("hdr", "tiff", ...)
    std::string path;   // the file to create
    int width = 0;
    int height = 0;
    int channels = 0;
    PixelType fileType = PixelType::U8; // stored in the file
    PixelType dataType = PixelType::U8; // of data
    const void* data = nullptr;
    std::ptrdiff_t xstride = 0; // bytes from one pixel to the next in data
    bool srgb = false;          // integer data that is sRGB-encoded
    std::vector<std::pair<std::string, std::string>> stringAttributes;
    std::vector<std::pair<std::string, int>> intAttributes;
};

struct Api {
    int version = kVersion;
    // Opens a file for reading; nullptr and a message in error when it is not a readable image.
    std::unique_ptr<Reader> (*open)(const std::string& path, std::string& error) = nullptr;
    // Writes a whole image; false and a message in error on failure.
    bool (*write)(const WriteRequest& request, std::string& error) = nullptr;
};

} // namespace ppfx::image::oiio

// The module's one exported symbol.
extern "C" const ppfx::image::oiio::Api* ppfx_oiio_bridge();
