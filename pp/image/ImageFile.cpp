#include "image/ImageFile.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <system_error>
#include <unistd.h>

namespace ppfx::image {

namespace fs = std::filesystem;

namespace {

enum class Format { Unknown, Png, Jpeg, Exr, Hdr, Tiff };

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    if (!ext.empty() && ext.front() == '.') {
        ext.erase(0, 1);
    }
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

Format formatOf(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == "png") {
        return Format::Png;
    }
    if (ext == "jpg" || ext == "jpeg") {
        return Format::Jpeg;
    }
    if (ext == "exr") {
        return Format::Exr;
    }
    if (ext == "hdr") {
        return Format::Hdr;
    }
    if (ext == "tif" || ext == "tiff") {
        return Format::Tiff;
    }
    return Format::Unknown;
}

// OpenImageIO's plugin names; creating the writer by name keeps the choice independent of the temporary's
// name.
const char* oiioFormatName(Format f) {
    switch (f) {
    case Format::Png:
        return "png";
    case Format::Jpeg:
        return "jpeg";
    case Format::Exr:
        return "openexr";
    case Format::Hdr:
        return "hdr";
    case Format::Tiff:
        return "tiff";
    case Format::Unknown:
        break;
    }
    return "";
}

const char* formatDisplayName(Format f) {
    switch (f) {
    case Format::Png:
        return "PNG";
    case Format::Jpeg:
        return "JPEG";
    case Format::Exr:
        return "OpenEXR";
    case Format::Hdr:
        return "Radiance HDR";
    case Format::Tiff:
        return "TIFF";
    case Format::Unknown:
        break;
    }
    return "unknown";
}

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

SourceLocation at(const std::string& path) {
    return SourceLocation{path, 0, 0};
}

// The storage type read for a file: the native one where ppfx has it, float for everything else (32-bit and
// signed integers, doubles), so values are never truncated.
PixelType nativeType(const OIIO::ImageSpec& spec, int channels) {
    OIIO::TypeDesc format = spec.format;
    if (!spec.channelformats.empty()) {
        // Mixed per-channel types (an EXR with half colour and float depth, say): one common type is needed.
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

bool readableFile(const std::string& path, Diagnostics& diags) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
        diags.error("PPI001", at(path), "cannot open image '" + path + "': the file does not exist");
        return false;
    }
    if (fs::is_directory(status)) {
        diags.error("PPI001", at(path), "cannot open image '" + path + "': it is a folder, not a file");
        return false;
    }
    // OIIO reports a permission problem as an unrecognised format; testing first gives the real reason.
    std::ifstream probe(path, std::ios::binary);
    if (!probe) {
        diags.error("PPI001", at(path),
                    "cannot open image '" + path +
                        "' for reading: " + std::error_code(errno, std::generic_category()).message());
        return false;
    }
    return true;
}

} // namespace

std::optional<Image> readImage(const std::string& path, Diagnostics& diags, const ReadOptions& options) {
    const Format format = formatOf(path);
    if (format == Format::Unknown) {
        diags.error("PPI005", at(path),
                    "cannot read '" + path + "': unsupported file extension '" +
                        fs::path(path).extension().string() +
                        "' (ppfx reads .png, .jpg, .jpeg, .exr, .hdr, .tif, .tiff)");
        return std::nullopt;
    }
    if (!readableFile(path, diags)) {
        return std::nullopt;
    }

    // Keep colour and alpha exactly as stored: by default OIIO premultiplies unassociated alpha (PNG, TIFF)
    // on read, which loses precision and the colour of transparent pixels.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        diags.error("PPI002", at(path),
                    "cannot decode image '" + path + "': not a valid image file or corrupt (" +
                        cleanError(OIIO::geterror()) + ")");
        return std::nullopt;
    }

    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1) {
        diags.error("PPI003", at(path),
                    "image '" + path + "' has an unsupported size " + std::to_string(spec.width) + "x" +
                        std::to_string(spec.height) +
                        (spec.depth > 1 ? "x" + std::to_string(spec.depth) + " (a volume)" : std::string()));
        return std::nullopt;
    }
    if (spec.nchannels <= 0) {
        diags.error("PPI003", at(path), "image '" + path + "' has no channels");
        return std::nullopt;
    }
    const int channels = std::min(spec.nchannels, 4);
    if (spec.nchannels > 4) {
        std::string dropped;
        for (int c = 4; c < spec.nchannels; ++c) {
            const std::string name = c < static_cast<int>(spec.channelnames.size())
                                         ? spec.channelnames[c]
                                         : "channel " + std::to_string(c);
            dropped += (dropped.empty() ? "" : ", ") + name;
        }
        diags.warning("PPI006", at(path),
                      "image '" + path + "' has " + std::to_string(spec.nchannels) +
                          " channels; only the first 4 are used (dropped: " + dropped + ")");
    }

    const PixelType type = nativeType(spec, channels);
    // A corrupt header can claim any size; refuse what cannot be addressed instead of wrapping around.
    const auto w = static_cast<std::uint64_t>(spec.width);
    const auto h = static_cast<std::uint64_t>(spec.height);
    const std::uint64_t limit = std::uint64_t{1} << 40;
    if (w > limit / h || w * h > limit / (static_cast<std::uint64_t>(channels) * bytesPerChannel(type))) {
        diags.error("PPI003", at(path),
                    "image '" + path + "' is too large (" + std::to_string(spec.width) + "x" +
                        std::to_string(spec.height) + ")");
        return std::nullopt;
    }

    const bool floatType = isFloat(type);
    const Encoding encoding = (floatType != options.invertEncodingGuess) ? Encoding::Linear : Encoding::Srgb;
    Image img;
    try {
        img = Image::allocate(spec.width, spec.height, channels, type, encoding);
    } catch (const std::bad_alloc&) {
        diags.error("PPI001", at(path),
                    "not enough memory to read image '" + path + "' (" + std::to_string(spec.width) + "x" +
                        std::to_string(spec.height) + ")");
        return std::nullopt;
    }

    // read_image handles scanline and tiled files alike; it reads the current subimage, which open() set to
    // the first one at mip level 0. Only the return value decides: OIIO also leaves harmless messages pending
    // on reads that succeed.
    const bool ok = in->read_image(0, 0, 0, channels, toTypeDesc(type), img.pixels.data());
    if (!ok) {
        diags.error("PPI002", at(path),
                    "cannot read the pixels of image '" + path + "': the file is corrupt or truncated (" +
                        cleanError(in->geterror()) + ")");
        in->close();
        return std::nullopt;
    }
    in->close();
    (void)in->geterror(); // drop any pending message so OIIO does not print it at exit
    return img;
}

bool isSupportedExtension(const std::string& path) {
    return formatOf(path) != Format::Unknown;
}

PixelType defaultOutputType(const std::string& path, PixelType inputType) {
    switch (formatOf(path)) {
    case Format::Png:
        return inputType == PixelType::U16 ? PixelType::U16 : PixelType::U8;
    case Format::Jpeg:
        return PixelType::U8;
    case Format::Exr:
        return inputType == PixelType::F32 ? PixelType::F32 : PixelType::F16;
    case Format::Hdr:
        return PixelType::F32;
    case Format::Tiff:
    case Format::Unknown:
        break;
    }
    return inputType;
}

bool fileSupportsType(const std::string& path, PixelType type) {
    switch (formatOf(path)) {
    case Format::Png:
        return type == PixelType::U8 || type == PixelType::U16;
    case Format::Jpeg:
        return type == PixelType::U8;
    case Format::Exr:
        return type == PixelType::F16 || type == PixelType::F32;
    case Format::Hdr:
        return type == PixelType::F32;
    case Format::Tiff:
        return true;
    case Format::Unknown:
        break;
    }
    return false;
}

Encoding fileEncoding(PixelType type) {
    return isFloat(type) ? Encoding::Linear : Encoding::Srgb;
}

bool fileSupportsAlpha(const std::string& path) {
    const Format f = formatOf(path);
    return f == Format::Png || f == Format::Exr || f == Format::Tiff;
}

namespace {

// The bytes handed to OIIO and how they map onto the written channels.
struct OutputPixels {
    int channels = 0;
    PixelType type = PixelType::U8; // of data
    const std::byte* data = nullptr;
    OIIO::stride_t xstride = 0;
    std::vector<std::byte> owned; // only when channels had to be rearranged
};

// JPEG stores 1 or 3 channels, Radiance HDR only non-negative RGB: alpha is dropped (through the pixel stride,
// no copy); HDR gets its own float RGB copy with grey replicated and values made representable.
OutputPixels arrangeChannels(const Image& img, Format format) {
    OutputPixels out;
    const std::size_t bpc = bytesPerChannel(img.type);
    out.type = img.type;
    if (format == Format::Hdr) {
        // RGBE has no sign, no NaN and no Inf: OpenImageIO's encoder wraps negative values around (-3 came back
        // as 1). Store max(v, 0), NaN as 0, and clamp to the largest float so Inf stays the brightest value.
        const std::size_t pixels = static_cast<std::size_t>(img.width) * img.height;
        out.owned.resize(pixels * 3 * sizeof(float));
        auto* dst = reinterpret_cast<float*>(out.owned.data());
        for (int y = 0; y < img.height; ++y) {
            for (int x = 0; x < img.width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    const float v = img.sample(x, y, img.channels >= 3 ? c : 0);
                    *dst++ = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, std::numeric_limits<float>::max());
                }
            }
        }
        out.channels = 3;
        out.type = PixelType::F32;
        out.data = out.owned.data();
        out.xstride = static_cast<OIIO::stride_t>(3 * sizeof(float));
        return out;
    }
    out.data = img.pixels.data();
    out.xstride = static_cast<OIIO::stride_t>(img.channels * bpc);
    out.channels = img.channels;
    const bool noAlpha = format == Format::Jpeg || format == Format::Hdr;
    if (noAlpha && (img.channels == 2 || img.channels == 4)) {
        out.channels = img.channels - 1;
    }
    return out;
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

fs::path temporaryPath(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    // The target's extension stays last so that anything that looks at the name sees the right format.
    const std::string name = "." + target.filename().string() + ".ppfx-tmp-" + std::to_string(::getpid()) +
                             "-" + std::to_string(counter.fetch_add(1)) + target.extension().string();
    return target.parent_path() / name;
}

// Removes the temporary on every path out of the write, exceptions included, unless the rename consumed it.
class TemporaryFile {
public:
    explicit TemporaryFile(fs::path path) : path_(std::move(path)) {}
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile() {
        if (!released_) {
            std::error_code ec;
            fs::remove(path_, ec);
        }
    }
    [[nodiscard]] const fs::path& path() const { return path_; }
    void release() { released_ = true; }

private:
    fs::path path_;
    bool released_ = false;
};

} // namespace

bool writeImageAtomic(const Image& img, const std::string& path, Diagnostics& diags,
                      const WriteOptions& options) {
    const Format format = formatOf(path);
    if (format == Format::Unknown) {
        diags.error("PPI005", at(path),
                    "cannot write '" + path + "': unsupported file extension '" +
                        fs::path(path).extension().string() +
                        "' (ppfx writes .png, .jpg, .jpeg, .exr, .hdr, .tif, .tiff)");
        return false;
    }
    const PixelType fileType = options.type.value_or(defaultOutputType(path, img.type));
    if (!fileSupportsType(path, fileType)) {
        diags.error("PPI005", at(path),
                    std::string("cannot write '") + path + "': " + formatDisplayName(format) +
                        " files cannot store " + pixelTypeName(fileType) + " pixels");
        return false;
    }
    if (img.empty() || img.channels < 1 || img.channels > 4 || img.pixels.size() != img.byteSize()) {
        diags.error("PPI004", at(path),
                    "cannot write '" + path + "': the image is invalid (" + std::to_string(img.width) + "x" +
                        std::to_string(img.height) + ", " + std::to_string(img.channels) + " channels, " +
                        std::to_string(img.pixels.size()) + " bytes of pixels)");
        return false;
    }

    const fs::path target(path);
    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        diags.error("PPI004", at(path),
                    "cannot write '" + path + "': the output folder '" + folder.string() +
                        (fs::exists(folder, ec) ? "' is not a folder" : "' does not exist"));
        return false;
    }

    const OutputPixels pixels = arrangeChannels(img, format);
    OIIO::ImageSpec spec(img.width, img.height, pixels.channels, toTypeDesc(fileType));
    spec.channelnames = channelNames(pixels.channels);
    spec.alpha_channel = (pixels.channels == 2 || pixels.channels == 4) ? pixels.channels - 1 : -1;
    // Write colour and alpha as given; without this OIIO divides colour by alpha for PNG and TIFF.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!isFloat(fileType) && img.encoding == Encoding::Srgb) {
        spec.attribute("oiio:ColorSpace", "sRGB");
    }
    switch (format) {
    case Format::Png: {
        const int level = std::clamp(options.pngCompression, 0, 9);
        spec.attribute("png:compressionLevel", level);
        spec.attribute("compression", "zip:" + std::to_string(level));
        break;
    }
    case Format::Jpeg: {
        const int quality = std::clamp(options.jpegQuality, 1, 100);
        spec.attribute("Compression", "jpeg:" + std::to_string(quality));
        spec.attribute("CompressionQuality", quality);
        break;
    }
    case Format::Exr:
        spec.attribute("compression", options.exrCompression);
        break;
    case Format::Tiff:
        spec.attribute("compression", "zip");
        break;
    case Format::Hdr:
    case Format::Unknown:
        break;
    }

    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(oiioFormatName(format));
    if (!out) {
        diags.error("PPI005", at(path),
                    std::string("cannot write '") + path + "': OpenImageIO has no " +
                        formatDisplayName(format) + " writer (" + cleanError(OIIO::geterror()) + ")");
        return false;
    }

    TemporaryFile temp(temporaryPath(target));
    if (!out->open(temp.path().string(), spec)) {
        diags.error("PPI004", at(path),
                    "cannot write '" + path + "': cannot create a file in '" + folder.string() + "' (" +
                        cleanError(out->geterror()) + ")");
        return false;
    }
    const bool written = out->write_image(toTypeDesc(pixels.type), pixels.data, pixels.xstride);
    // close() flushes the encoder: a full disk often shows only here, so its result counts as much as the
    // write's.
    const bool closed = out->close();
    // Only the return values decide: OIIO's TIFF writer leaves "failed TIFFWriteCustomDirectory() of the Exif
    // data" pending on every successful write that carries no Exif tags, so has_error() would reject good
    // files.
    const std::string pending = out->geterror();
    if (!written || !closed) {
        diags.error("PPI004", at(path), "cannot write '" + path + "': " + cleanError(pending));
        return false;
    }
    out.reset();

    fs::rename(temp.path(), target, ec);
    if (ec) {
        diags.error("PPI004", at(path),
                    "cannot write '" + path + "': replacing the file failed: " + ec.message());
        return false;
    }
    temp.release();
    return true;
}

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) {
        const bool same = fs::equivalent(a, b, ec);
        if (!ec) {
            return same;
        }
    }
    const fs::path ca = fs::weakly_canonical(a, ec);
    if (ec) {
        return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
    }
    const fs::path cb = fs::weakly_canonical(b, ec);
    if (ec) {
        return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
    }
    return ca == cb;
}

} // namespace ppfx::image
