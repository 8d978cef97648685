// JPEG through libjpeg-turbo: 8-bit grey and RGB (CMYK and YCCK files are converted to RGB). Writing drops
// alpha, which JPEG cannot store.
#pragma once

#include "image/ImageCodec.h"

namespace ppfx::image::codec {

class JpegCodec final : public Codec {
public:
    std::optional<Image> read(const InputFile& in, Diagnostics& diags,
                              const ReadOptions& options) const override;
    bool write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const override;

    static bool matches(const unsigned char* head, std::size_t size);
};

} // namespace ppfx::image::codec
