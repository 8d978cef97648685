// TIFF through libtiff: grey and RGB files of 8/16/32-bit unsigned integers or 16/32/64-bit floats, with any
// extra samples (alpha kept as stored), strips or tiles, contiguous or planar, in every compression libtiff
// was built with. Other variants (palette, CMYK, YCbCr, Lab, bilevel, signed integers, ...) are read by the
// fallback (OpenImageIO's module), which handles what libtiff's raw interface leaves to the caller. Writes
// Deflate-compressed files with a predictor; half is stored as 32-bit float, which more readers understand.
#pragma once

#include "image/ImageCodec.h"

namespace ppfx::image::codec {

class TiffCodec final : public Codec {
public:
    explicit TiffCodec(const Codec& fallback) : fallback_(fallback) {}

    std::optional<Image> read(const InputFile& in, Diagnostics& diags,
                              const ReadOptions& options) const override;
    bool write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const override;

    static bool matches(const unsigned char* head, std::size_t size);

private:
    const Codec& fallback_;
};

} // namespace ppfx::image::codec
