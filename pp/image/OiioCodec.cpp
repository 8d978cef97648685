#include "image/OiioCodec.h"

#include "image/OiioModule.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfx::image::codec {

bool OiioCodec::matchesRadiance(const unsigned char* head, std::size_t size) {
    return size >= 2 && head[0] == '#' && head[1] == '?'; // "#?RADIANCE" or "#?RGBE"
}

std::optional<Image> OiioCodec::read(const InputFile& in, Diagnostics& diags,
                                     const ReadOptions& options) const {
    std::string error;
    const oiio::Api* api = oiio::module(error);
    if (api == nullptr) {
        diags.error("PPI005", at(in.path),
                    "cannot read '" + in.path + "': " + what_ + " read through OpenImageIO, but its module " +
                        error);
        return std::nullopt;
    }
    std::unique_ptr<oiio::Reader> reader = api->open(in.path, error);
    if (!reader) {
        reportCorrupt(diags, in.path, "not a valid image file or corrupt (" + error + ")");
        return std::nullopt;
    }
    const oiio::FileInfo& info = reader->info();
    if (info.depth > 1) {
        diags.error("PPI003", at(in.path),
                    "image '" + in.path + "' has an unsupported size " + std::to_string(info.width) + "x" +
                        std::to_string(info.height) + "x" + std::to_string(info.depth) + " (a volume)");
        return std::nullopt;
    }
    ReadLayout layout;
    layout.width = info.width;
    layout.height = info.height;
    layout.channelNames = info.channelNames;
    layout.type = info.type;
    std::optional<Image> img = allocateForRead(in.path, layout, options, diags);
    if (!img) {
        return std::nullopt;
    }
    if (!reader->read(img->channels, img->type, img->pixels.data(), error)) {
        reportCorrupt(diags, in.path, "the file is corrupt or truncated (" + error + ")");
        return std::nullopt;
    }
    return img;
}

bool OiioCodec::write(const WriteJob& job, OutputFile& /*out*/, Diagnostics& diags) const {
    std::string error;
    const oiio::Api* api = oiio::module(error);
    if (api == nullptr) {
        diags.error("PPI005", at(job.path),
                    "cannot write '" + job.path + "': " + what_ +
                        " written through OpenImageIO, but its module " + error);
        return false;
    }
    const Image& img = job.image;
    oiio::WriteRequest r;
    r.format = format_;
    r.path = job.tempPath; // OpenImageIO replaces the empty temporary ImageFile created
    r.width = img.width;
    r.height = img.height;
    r.fileType = job.fileType;
    r.srgb = !isFloat(job.fileType) && img.encoding == Encoding::Srgb;
    std::vector<float> rgb;
    if (format_ == "hdr") {
        // RGBE has no alpha, no sign, no NaN and no Inf, and OpenImageIO's encoder wraps negative values
        // around
        // (-3 came back as 1): store max(v, 0) of RGB (grey replicated), NaN as 0, and clamp to the largest
        // float so Inf stays the brightest value.
        rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
        float* dst = rgb.data();
        for (int y = 0; y < img.height; ++y) {
            for (int x = 0; x < img.width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    const float v = img.sample(x, y, img.channels >= 3 ? c : 0);
                    *dst++ = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, std::numeric_limits<float>::max());
                }
            }
        }
        r.channels = 3;
        r.dataType = PixelType::F32;
        r.data = rgb.data();
        r.xstride = static_cast<std::ptrdiff_t>(3 * sizeof(float));
    } else {
        r.channels = img.channels;
        r.dataType = img.type;
        r.data = img.pixels.data();
        r.xstride = static_cast<std::ptrdiff_t>(img.channels * bytesPerChannel(img.type));
    }
    if (format_ == "tiff") {
        r.stringAttributes.emplace_back("compression", "zip");
    }
    if (!api->write(r, error)) {
        reportWriteFailure(diags, job.path, error);
        return false;
    }
    return true;
}

} // namespace ppfx::image::codec
