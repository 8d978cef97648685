#include "image/TiffCodec.h"

#include <algorithm>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <tiffio.h>
#include <vector>

namespace ppfx::image::codec {

namespace {

// libtiff reports through handlers; the per-file ones of TIFFOpenOptions (libtiff 4.5) keep the message with
// the file, so threads reading different files do not mix them, and nothing is printed to stderr.
struct TiffMessages {
    std::string error;
};

int onError(TIFF* /*tif*/, void* user, const char* module, const char* format, va_list args) {
    auto* messages = static_cast<TiffMessages*>(user);
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    if (messages->error.empty()) { // the first error is the cause; later ones are consequences
        messages->error = (module != nullptr && *module != '\0') ? std::string(module) + ": " + text : text;
    }
    return 1; // handled: the global handler (stderr) is not called
}

// Unknown tags, odd but readable values: not the user's problem.
int onWarning(TIFF* /*tif*/, void* /*user*/, const char* /*module*/, const char* /*format*/,
              va_list /*args*/) {
    return 1;
}

class Options {
public:
    // maxAlloc: the largest single allocation libtiff may make (its own buffers and tables, which a header
    // sizes as it likes), the read's maxImageBytes; 0 (writes, whose sizes are ours) leaves libtiff's
    // default.
    explicit Options(TiffMessages& messages, std::uint64_t maxAlloc = 0) : options_(TIFFOpenOptionsAlloc()) {
        TIFFOpenOptionsSetErrorHandlerExtR(options_, onError, &messages);
        TIFFOpenOptionsSetWarningHandlerExtR(options_, onWarning, &messages);
        if (maxAlloc > 0) {
            TIFFOpenOptionsSetMaxSingleMemAlloc(
                options_, static_cast<tmsize_t>(std::min<std::uint64_t>(maxAlloc, INT64_MAX)));
        }
    }
    ~Options() { TIFFOpenOptionsFree(options_); }
    Options(const Options&) = delete;
    Options& operator=(const Options&) = delete;
    TIFFOpenOptions* get() const { return options_; }

private:
    TIFFOpenOptions* options_;
};

struct TiffCloser {
    void operator()(TIFF* tif) const { TIFFClose(tif); }
};
using TiffHandle = std::unique_ptr<TIFF, TiffCloser>;

// --- reading from memory ---

struct MemoryHandle {
    const unsigned char* data = nullptr;
    std::uint64_t size = 0;
    std::uint64_t position = 0;
};

tmsize_t memoryRead(thandle_t h, void* buffer, tmsize_t count) {
    auto* m = static_cast<MemoryHandle*>(h);
    if (count <= 0 || m->position >= m->size) {
        return 0;
    }
    const std::uint64_t n = std::min<std::uint64_t>(static_cast<std::uint64_t>(count), m->size - m->position);
    std::memcpy(buffer, m->data + m->position, n);
    m->position += n;
    return static_cast<tmsize_t>(n);
}

tmsize_t refuseWrite(thandle_t /*h*/, void* /*buffer*/, tmsize_t /*count*/) {
    return -1;
}

// Seek arithmetic shared by both sides: toff_t is unsigned, SEEK_CUR and SEEK_END offsets may be negative.
toff_t seekTo(std::uint64_t& position, std::uint64_t size, toff_t offset, int whence) {
    const auto delta = static_cast<std::int64_t>(offset);
    switch (whence) {
    case SEEK_SET:
        position = offset;
        break;
    case SEEK_CUR:
        position = static_cast<std::uint64_t>(static_cast<std::int64_t>(position) + delta);
        break;
    case SEEK_END:
        position = static_cast<std::uint64_t>(static_cast<std::int64_t>(size) + delta);
        break;
    default:
        return static_cast<toff_t>(-1);
    }
    return position;
}

toff_t memorySeek(thandle_t h, toff_t offset, int whence) {
    auto* m = static_cast<MemoryHandle*>(h);
    return seekTo(m->position, m->size, offset, whence);
}

int closeNothing(thandle_t /*h*/) {
    return 0;
}

toff_t memorySize(thandle_t h) {
    return static_cast<MemoryHandle*>(h)->size;
}

// libtiff reads a "mapped" file in place instead of copying every strip.
int memoryMap(thandle_t h, void** base, toff_t* size) {
    auto* m = static_cast<MemoryHandle*>(h);
    *base = const_cast<unsigned char*>(m->data); // libtiff only reads a file opened with "r"
    *size = m->size;
    return 1;
}

void memoryUnmap(thandle_t /*h*/, void* /*base*/, toff_t /*size*/) {}

// --- writing to the OutputFile ---

tmsize_t fileRead(thandle_t h, void* buffer, tmsize_t count) {
    return count <= 0 ? 0
                      : static_cast<tmsize_t>(
                            static_cast<OutputFile*>(h)->read(buffer, static_cast<std::size_t>(count)));
}

tmsize_t fileWrite(thandle_t h, void* buffer, tmsize_t count) {
    if (count < 0) {
        return -1;
    }
    return static_cast<OutputFile*>(h)->write(buffer, static_cast<std::size_t>(count)) ? count : -1;
}

toff_t fileSeek(thandle_t h, toff_t offset, int whence) {
    auto* out = static_cast<OutputFile*>(h);
    std::uint64_t position = out->tell();
    const toff_t result = seekTo(position, out->size(), offset, whence);
    out->seek(position);
    return result;
}

toff_t fileSize(thandle_t h) {
    return static_cast<OutputFile*>(h)->size();
}

int mapNothing(thandle_t /*h*/, void** /*base*/, toff_t* /*size*/) {
    return 0;
}

// --- the native reader ---

struct Layout {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint16_t samples = 1;
    std::uint16_t bits = 1;
    std::uint16_t format = SAMPLEFORMAT_UINT;
    std::uint16_t photometric = PHOTOMETRIC_MINISBLACK;
    std::uint16_t planar = PLANARCONFIG_CONTIG;
    std::uint16_t compression = COMPRESSION_NONE;
    std::vector<std::uint16_t> extra; // EXTRASAMPLE_* per extra sample
};

Layout layoutOf(TIFF* tif) {
    Layout l;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &l.width);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &l.height);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &l.samples);
    TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &l.bits);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &l.format);
    if (TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &l.photometric) == 0) {
        l.photometric = l.samples >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK;
    }
    TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &l.planar);
    TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &l.compression);
    std::uint16_t count = 0;
    std::uint16_t* types = nullptr;
    if (TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &count, &types) != 0 && types != nullptr) {
        l.extra.assign(types, types + count);
    }
    return l;
}

// The variants read here: grey or RGB, unsigned 8/16/32 or float 16/32/64, a codec libtiff has.
bool nativeLayout(const Layout& l) {
    const bool photometric =
        l.photometric == PHOTOMETRIC_MINISBLACK || (l.photometric == PHOTOMETRIC_RGB && l.samples >= 3);
    const bool uintBits = l.format == SAMPLEFORMAT_UINT && (l.bits == 8 || l.bits == 16 || l.bits == 32);
    const bool floatBits = l.format == SAMPLEFORMAT_IEEEFP && (l.bits == 16 || l.bits == 32 || l.bits == 64);
    return photometric && (uintBits || floatBits) && l.samples >= 1 &&
           (l.planar == PLANARCONFIG_CONTIG || l.planar == PLANARCONFIG_SEPARATE) &&
           TIFFIsCODECConfigured(l.compression) != 0;
}

PixelType imageType(const Layout& l) {
    if (l.format == SAMPLEFORMAT_UINT) {
        return l.bits == 8 ? PixelType::U8 : l.bits == 16 ? PixelType::U16 : PixelType::F32;
    }
    return l.bits == 16 ? PixelType::F16 : PixelType::F32;
}

std::vector<std::string> channelNames(const Layout& l) {
    std::vector<std::string> names;
    const int colour = l.photometric == PHOTOMETRIC_RGB ? 3 : 1;
    if (colour == 3) {
        names = {"R", "G", "B"};
    } else {
        names = {"Y"};
    }
    for (int s = colour; s < l.samples; ++s) {
        const std::size_t e = static_cast<std::size_t>(s - colour);
        const bool alpha = e < l.extra.size() &&
                           (l.extra[e] == EXTRASAMPLE_ASSOCALPHA || l.extra[e] == EXTRASAMPLE_UNASSALPHA);
        names.push_back(alpha && s == colour ? "A" : "channel " + std::to_string(s));
    }
    return names;
}

// Copies `count` samples of one chunk row into the image, converting 32-bit integers and doubles to float;
// every other type is stored as it is.
void copySamples(const unsigned char* src, int srcStep, const Layout& l, std::byte* dst, int dstStep,
                 int count) {
    const std::size_t fileBytes = l.bits / 8;
    if (l.format == SAMPLEFORMAT_UINT && l.bits == 32) {
        for (int i = 0; i < count; ++i) {
            std::uint32_t u = 0;
            std::memcpy(&u, src + static_cast<std::size_t>(i) * srcStep * fileBytes, 4);
            const auto f = static_cast<float>(static_cast<double>(u) / 4294967295.0);
            std::memcpy(dst + static_cast<std::size_t>(i) * dstStep * 4, &f, 4);
        }
    } else if (l.bits == 64) {
        for (int i = 0; i < count; ++i) {
            double d = 0.0;
            std::memcpy(&d, src + static_cast<std::size_t>(i) * srcStep * fileBytes, 8);
            const auto f = static_cast<float>(d);
            std::memcpy(dst + static_cast<std::size_t>(i) * dstStep * 4, &f, 4);
        }
    } else {
        for (int i = 0; i < count; ++i) {
            std::memcpy(dst + static_cast<std::size_t>(i) * dstStep * fileBytes,
                        src + static_cast<std::size_t>(i) * srcStep * fileBytes, fileBytes);
        }
    }
}

// Reads every strip or tile into img (which has min(samples, 4) channels). False with messages.error set
// (or a reason) on a decoding failure.
bool readPixels(TIFF* tif, const Layout& l, Image& img, std::string& reason) {
    const bool planar = l.planar == PLANARCONFIG_SEPARATE;
    const int planes = planar ? img.channels : 1; // planes beyond the kept channels are never decoded
    const int chunkSamples = planar ? 1 : l.samples;
    const std::size_t fileBytes = l.bits / 8;
    const std::size_t bpc = bytesPerChannel(img.type);
    const int keepInChunk = planar ? 1 : img.channels;
    // Whether the image holds the file's samples unchanged (everything but 32-bit integers and doubles).
    const bool stored = !(l.format == SAMPLEFORMAT_UINT && l.bits == 32) && l.bits != 64;
    const bool tiled = TIFFIsTiled(tif) != 0;
    const tmsize_t chunkSize = tiled ? TIFFTileSize(tif) : TIFFStripSize(tif);
    if (chunkSize <= 0) {
        reason = "invalid strip or tile size";
        return false;
    }
    // Not zeroed: only what libtiff decoded is read (got is checked below), and a corrupt header's strip can
    // be far larger than its data, which then costs no memory it does not fill.
    const auto chunk = std::make_unique_for_overwrite<unsigned char[]>(static_cast<std::size_t>(chunkSize));
    std::uint32_t chunkWidth = l.width;
    std::uint32_t chunkHeight = 0;
    if (tiled) {
        TIFFGetField(tif, TIFFTAG_TILEWIDTH, &chunkWidth);
        TIFFGetField(tif, TIFFTAG_TILELENGTH, &chunkHeight);
    } else {
        TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &chunkHeight);
        chunkHeight = std::min(chunkHeight, l.height);
    }
    if (chunkWidth == 0 || chunkHeight == 0) {
        reason = "invalid strip or tile dimensions";
        return false;
    }
    const std::size_t chunkRowBytes = static_cast<std::size_t>(chunkWidth) * chunkSamples * fileBytes;
    for (int plane = 0; plane < planes; ++plane) {
        for (std::uint32_t y0 = 0; y0 < l.height; y0 += chunkHeight) {
            for (std::uint32_t x0 = 0; x0 < l.width; x0 += chunkWidth) {
                const auto sample = static_cast<std::uint16_t>(plane);
                const std::uint32_t rows = std::min(chunkHeight, l.height - y0);
                const std::uint32_t cols = std::min(chunkWidth, l.width - x0);
                tmsize_t got = 0;
                if (tiled) {
                    got = TIFFReadEncodedTile(tif, TIFFComputeTile(tif, x0, y0, 0, sample), chunk.get(),
                                              chunkSize);
                } else {
                    got =
                        TIFFReadEncodedStrip(tif, TIFFComputeStrip(tif, y0, sample), chunk.get(), chunkSize);
                }
                // A short strip is a truncated one: libtiff returns what it could decode.
                const std::size_t needed = tiled
                                               ? static_cast<std::size_t>(chunkSize)
                                               : (rows - 1) * chunkRowBytes + cols * chunkSamples * fileBytes;
                if (got < 0 || static_cast<std::size_t>(got) < needed) {
                    reason = "the pixel data is corrupt or truncated";
                    return false;
                }
                for (std::uint32_t r = 0; r < rows; ++r) {
                    const unsigned char* src = chunk.get() + r * chunkRowBytes;
                    std::byte* dst = rowOf(img, static_cast<int>(y0 + r)) +
                                     (static_cast<std::size_t>(x0) * img.channels + plane) * bpc;
                    if (!planar && chunkSamples == img.channels && stored) {
                        std::memcpy(dst, src, static_cast<std::size_t>(cols) * img.channels * bpc);
                        continue;
                    }
                    for (int s = 0; s < keepInChunk; ++s) {
                        copySamples(src + s * fileBytes, chunkSamples, l, dst + s * bpc, img.channels,
                                    static_cast<int>(cols));
                    }
                }
            }
        }
    }
    return true;
}

} // namespace

bool TiffCodec::matches(const unsigned char* head, std::size_t size) {
    if (size < 4) {
        return false;
    }
    const bool little = head[0] == 'I' && head[1] == 'I' && (head[2] == 42 || head[2] == 43) && head[3] == 0;
    const bool big = head[0] == 'M' && head[1] == 'M' && head[2] == 0 && (head[3] == 42 || head[3] == 43);
    return little || big;
}

std::optional<Image> TiffCodec::read(const InputFile& in, Diagnostics& diags,
                                     const ReadOptions& options) const {
    TiffMessages messages;
    const Options opts(messages, maxImageBytes(options));
    MemoryHandle memory{in.bytes.data(), in.bytes.size(), 0};
    // Read-only files are "mapped" through memoryMap: libtiff decodes straight from the buffer.
    TiffHandle tif(TIFFClientOpenExt(in.path.c_str(), "r", &memory, memoryRead, refuseWrite, memorySeek,
                                     closeNothing, memorySize, memoryMap, memoryUnmap, opts.get()));
    if (!tif) {
        reportCorrupt(diags, in.path,
                      "not a valid TIFF file (" + (messages.error.empty() ? "no details" : messages.error) +
                          ")");
        return std::nullopt;
    }
    const Layout l = layoutOf(tif.get());
    if (!nativeLayout(l)) {
        tif.reset();
        return fallback_.read(in, diags, options);
    }
    ReadLayout layout;
    layout.width = l.width;
    layout.height = l.height;
    layout.channelNames = channelNames(l);
    layout.type = imageType(l);
    // A strip or tile holds every sample of the file, those the image drops too (65025 of them in an input of
    // the image fuzzer, which made one strip of an 8x28778 image 60 GB): it must fit the same bound.
    const tmsize_t chunkSize =
        TIFFIsTiled(tif.get()) != 0 ? TIFFTileSize(tif.get()) : TIFFStripSize(tif.get());
    if (chunkSize > 0 && static_cast<std::uint64_t>(chunkSize) > maxImageBytes(options)) {
        diags.error("PPI003", at(in.path),
                    "image '" + in.path + "' is too large (" + std::to_string(chunkSize) +
                        " bytes in one strip or tile)");
        return std::nullopt;
    }
    std::optional<Image> img = allocateForRead(in.path, layout, options, diags);
    if (!img) {
        return std::nullopt;
    }
    std::string reason;
    if (!readPixels(tif.get(), l, *img, reason)) {
        reportCorrupt(diags, in.path, messages.error.empty() ? reason : reason + " (" + messages.error + ")");
        return std::nullopt;
    }
    return img;
}

bool TiffCodec::write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const {
    // Half goes out as float: the values are the same and many TIFF readers have no 16-bit float.
    const PixelType stored = job.fileType == PixelType::F16 ? PixelType::F32 : job.fileType;
    Image storage;
    const Image& img = convertedTo(job.image, stored, storage);
    const bool floating = isFloat(img.type);
    const auto bits = static_cast<std::uint16_t>(bytesPerChannel(img.type) * 8);
    TiffMessages messages;
    const Options opts(messages);
    // Classic TIFF addresses 4 GiB; BigTIFF ("w8") beyond, with room for poorly compressible data.
    const char* mode = img.byteSize() > (std::uint64_t{3} << 30) ? "w8" : "w";
    TiffHandle tif(TIFFClientOpenExt(job.tempPath.c_str(), mode, &out, fileRead, fileWrite, fileSeek,
                                     closeNothing, fileSize, mapNothing, memoryUnmap, opts.get()));
    auto fail = [&](const std::string& what) {
        reportWriteFailure(diags, job.path,
                           out.failed() ? out.error()
                                        : what + (messages.error.empty() ? "" : " (" + messages.error + ")"));
        return false;
    };
    if (!tif) {
        return fail("the TIFF encoder cannot start");
    }
    const std::size_t rowBytes = img.rowBytes();
    // Strips of about 256 KiB: large enough for Deflate, small enough for readers that load a strip at once.
    const auto rowsPerStrip = static_cast<std::uint32_t>(
        std::clamp<std::size_t>((std::size_t{1} << 18) / std::max<std::size_t>(rowBytes, 1), 1,
                                static_cast<std::size_t>(img.height)));
    TIFF* t = tif.get();
    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(img.width));
    TIFFSetField(t, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(img.height));
    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, static_cast<std::uint16_t>(img.channels));
    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits);
    TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, floating ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT);
    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, img.channels >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(t, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, rowsPerStrip);
    // Deflate with the predictor that suits the data, as OpenImageIO wrote ppfx's TIFFs before.
    TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
    TIFFSetField(t, TIFFTAG_PREDICTOR, floating ? PREDICTOR_FLOATINGPOINT : PREDICTOR_HORIZONTAL);
    if (img.channels == 2 || img.channels == 4) {
        // ppfx's alpha is unassociated (colour not multiplied by it); say so.
        const std::uint16_t extra[] = {EXTRASAMPLE_UNASSALPHA};
        TIFFSetField(t, TIFFTAG_EXTRASAMPLES, 1, extra);
    }
    // libtiff's predictor works in place on the buffer it is given, so each strip goes through a copy.
    std::vector<unsigned char> strip(rowBytes * rowsPerStrip);
    for (std::uint32_t y0 = 0, s = 0; y0 < static_cast<std::uint32_t>(img.height); y0 += rowsPerStrip, ++s) {
        const std::uint32_t rows = std::min(rowsPerStrip, static_cast<std::uint32_t>(img.height) - y0);
        const std::size_t bytes = rows * rowBytes;
        std::memcpy(strip.data(), rowOf(img, static_cast<int>(y0)), bytes);
        if (TIFFWriteEncodedStrip(t, s, strip.data(), static_cast<tmsize_t>(bytes)) < 0) {
            return fail("the TIFF encoder failed");
        }
    }
    // Writes the directory; TIFFClose would too, but reports nothing.
    if (TIFFFlush(t) != 1 || out.failed() || !messages.error.empty()) {
        return fail("the TIFF encoder failed");
    }
    return true;
}

} // namespace ppfx::image::codec
