// libppfx_oiio.so: the OpenImageIO side of image/OiioBridge.h. Built as a module and never linked into an
// executable; ppfx loads it on first use (image/OiioModule.cpp). It must not call into ppfx_core (the module
// links no part of it), so it uses only the header-only types of the bridge.
#include "image/OiioBridge.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>
#include <memory>
#include <string>

namespace {

using ppfx::image::PixelType;
namespace bridge = ppfx::image::oiio;

OIIO::TypeDesc toTypeDesc(PixelType t) {
    switch (t) {
    case PixelType::U8:
        return OIIO::TypeDesc::UINT8;
    case PixelType::U16:
        return OIIO::TypeDesc::UINT16;
    case PixelType::F16:
        return OIIO::TypeDesc::HALF;
    case PixelType::F32:
        return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UINT8;
}

// OIIO's messages often end in a newline or are empty; a diagnostic wants one clean clause.
std::string cleanError(std::string text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
        text.pop_back();
    }
    for (char& c : text) {
        if (c == '\n') {
            c = ' ';
        }
    }
    return text.empty() ? std::string("no details from OpenImageIO") : text;
}

// The storage type read for a file: the native one where ppfx has it, float for everything else (32-bit and
// signed integers, doubles), so values are never truncated.
PixelType nativeType(const OIIO::ImageSpec& spec, int channels) {
    OIIO::TypeDesc format = spec.format;
    if (!spec.channelformats.empty()) {
        // Mixed per-channel types: one common type is needed.
        format = spec.channelformats.front();
        for (int c = 1; c < channels && c < static_cast<int>(spec.channelformats.size()); ++c) {
            if (spec.channelformats[c] != format) {
                return PixelType::F32;
            }
        }
    }
    switch (format.basetype) {
    case OIIO::TypeDesc::UINT8:
        return PixelType::U8;
    case OIIO::TypeDesc::UINT16:
        return PixelType::U16;
    case OIIO::TypeDesc::HALF:
        return PixelType::F16;
    default:
        return PixelType::F32;
    }
}

class OiioReader final : public bridge::Reader {
public:
    explicit OiioReader(std::unique_ptr<OIIO::ImageInput> in) : in_(std::move(in)) {
        const OIIO::ImageSpec& spec = in_->spec();
        info_.width = spec.width;
        info_.height = spec.height;
        info_.depth = spec.depth;
        info_.channels = spec.nchannels;
        info_.type = nativeType(spec, std::min(spec.nchannels, 4));
        for (int c = 0; c < spec.nchannels; ++c) {
            info_.channelNames.push_back(c < static_cast<int>(spec.channelnames.size())
                                             ? spec.channelnames[c]
                                             : "channel " + std::to_string(c));
        }
    }
    ~OiioReader() override {
        in_->close();
        (void)in_->geterror(); // drop any pending message so OIIO does not print it at exit
    }
    OiioReader(const OiioReader&) = delete;
    OiioReader& operator=(const OiioReader&) = delete;

    [[nodiscard]] const bridge::FileInfo& info() const override { return info_; }

    bool read(int channels, PixelType type, void* dst, std::string& error) override {
        // read_image handles scanline and tiled files alike and reads the subimage open() chose (the first,
        // mip level 0). Only the return value decides: OIIO leaves harmless messages pending on good reads.
        if (!in_->read_image(0, 0, 0, channels, toTypeDesc(type), dst)) {
            error = cleanError(in_->geterror());
            return false;
        }
        (void)in_->geterror();
        return true;
    }

private:
    std::unique_ptr<OIIO::ImageInput> in_;
    bridge::FileInfo info_;
};

std::unique_ptr<bridge::Reader> openFile(const std::string& path, std::string& error) {
    // Keep colour and alpha exactly as stored: by default OIIO premultiplies unassociated alpha (TIFF) on
    // read, which loses precision and the colour of transparent pixels.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        error = cleanError(OIIO::geterror());
        return nullptr;
    }
    return std::make_unique<OiioReader>(std::move(in));
}

std::vector<std::string> channelNames(int channels) {
    switch (channels) {
    case 1:
        return {"Y"};
    case 2:
        return {"Y", "A"};
    case 3:
        return {"R", "G", "B"};
    default:
        return {"R", "G", "B", "A"};
    }
}

bool writeFile(const bridge::WriteRequest& r, std::string& error) {
    OIIO::ImageSpec spec(r.width, r.height, r.channels, toTypeDesc(r.fileType));
    spec.channelnames = channelNames(r.channels);
    spec.alpha_channel = (r.channels == 2 || r.channels == 4) ? r.channels - 1 : -1;
    // Write colour and alpha as given; without this OIIO divides colour by alpha for TIFF.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (r.srgb) {
        spec.attribute("oiio:ColorSpace", "sRGB");
    }
    for (const auto& [name, value] : r.stringAttributes) {
        spec.attribute(name, value);
    }
    for (const auto& [name, value] : r.intAttributes) {
        spec.attribute(name, value);
    }
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(r.format);
    if (!out) {
        error = "OpenImageIO has no '" + r.format + "' writer (" + cleanError(OIIO::geterror()) + ")";
        return false;
    }
    if (!out->open(r.path, spec)) {
        error = "cannot create the file (" + cleanError(out->geterror()) + ")";
        return false;
    }
    const bool written = out->write_image(toTypeDesc(r.dataType), r.data, r.xstride);
    // close() flushes the encoder: a full disk often shows only here.
    const bool closed = out->close();
    // Only the return values decide: OIIO's TIFF writer leaves "failed TIFFWriteCustomDirectory() of the Exif
    // data" pending on every successful write that carries no Exif tags.
    const std::string pending = out->geterror();
    if (!written || !closed) {
        error = cleanError(pending);
        return false;
    }
    return true;
}

} // namespace

extern "C" __attribute__((visibility("default"))) const bridge::Api* ppfx_oiio_bridge() {
    static const bridge::Api api{bridge::kVersion, &openFile, &writeFile};
    return &api;
}
