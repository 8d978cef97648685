// The formats ppfx has no codec of its own for, through OpenImageIO in the module libppfx_oiio.so
// (image/OiioBridge.h), loaded on first use: Radiance HDR, and the TIFF variants TiffCodec hands over. When
// the module cannot be loaded, reading or writing such a file is PPI005, naming the module and why.
#pragma once

#include "image/ImageCodec.h"

namespace ppfx::image::codec {

class OiioCodec final : public Codec {
public:
    // format: OpenImageIO's plugin name ("hdr", "tiff"); what: the files it is used for, as the subject of
    // "... are read through OpenImageIO" in messages.
    OiioCodec(const char* format, const char* what) : format_(format), what_(what) {}

    std::optional<Image> read(const InputFile& in, Diagnostics& diags,
                              const ReadOptions& options) const override;
    bool write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const override;

    static bool matchesRadiance(const unsigned char* head, std::size_t size);

private:
    std::string format_;
    std::string what_;
};

} // namespace ppfx::image::codec
