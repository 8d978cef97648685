// PNG through libpng: 8- and 16-bit grey, grey+alpha, RGB and RGBA; palette and low-bit-depth files are
// expanded to 8 bits, tRNS to an alpha channel. Alpha stays as stored (PNG's is unassociated).
#pragma once

#include "image/ImageCodec.h"

namespace ppfx::image::codec {

class PngCodec final : public Codec {
public:
    std::optional<Image> read(const InputFile& in, Diagnostics& diags,
                              const ReadOptions& options) const override;
    bool write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const override;

    static bool matches(const unsigned char* head, std::size_t size);
};

} // namespace ppfx::image::codec
