// OpenEXR through the library's C++ API: scanline and tiled files (level 0 of mip and rip maps), the first
// part of multi-part files, half, float and 32-bit unsigned channels, subsampled and luminance/chroma
// images. Writes scanline files of half or float Y, YA, RGB or RGBA with WriteOptions::exrCompression.
#pragma once

#include "image/ImageCodec.h"

namespace ppfx::image::codec {

class ExrCodec final : public Codec {
public:
    std::optional<Image> read(const InputFile& in, Diagnostics& diags,
                              const ReadOptions& options) const override;
    bool write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const override;

    static bool matches(const unsigned char* head, std::size_t size);
};

} // namespace ppfx::image::codec
