#include "image/PngCodec.h"

#include <algorithm>
#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <png.h>
#include <vector>
#include <zlib.h>

namespace ppfx::image::codec {

namespace {

// libpng reports errors by calling back and expecting no return: the callback longjmps to the setjmp in
// readHeader/readRows/writeAll. Those functions hold only plain data and make only libpng calls, and every
// object with a destructor lives in the caller's frame, so the jump skips no destructor and leaks nothing.
struct PngErrors {
    char message[256] = {};
};

[[noreturn]] void onError(png_structp png, png_const_charp text) {
    auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
    std::snprintf(errors->message, sizeof errors->message, "%s", text != nullptr ? text : "libpng error");
    png_longjmp(png, 1);
}

// Warnings concern ancillary chunks (a bad iCCP profile, a CRC error in a text chunk): the pixels are fine.
void onWarning(png_structp /*png*/, png_const_charp /*text*/) {}

struct MemorySource {
    const unsigned char* data = nullptr;
    std::size_t size = 0;
    std::size_t position = 0;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t count) {
    auto* src = static_cast<MemorySource*>(png_get_io_ptr(png));
    if (count > src->size - src->position) {
        png_error(png, "the file ends early (truncated)");
    }
    std::memcpy(out, src->data + src->position, count);
    src->position += count;
}

void writeToFile(png_structp png, png_bytep data, png_size_t count) {
    auto* out = static_cast<OutputFile*>(png_get_io_ptr(png));
    if (!out->write(data, count)) {
        png_error(png, "writing the file failed");
    }
}

void flushNothing(png_structp /*png*/) {}

struct ReadStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ReadStructs() = default;
    ReadStructs(const ReadStructs&) = delete;
    ReadStructs& operator=(const ReadStructs&) = delete;
    ~ReadStructs() {
        if (png != nullptr) {
            png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
        }
    }
};

struct WriteStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    WriteStructs() = default;
    WriteStructs(const WriteStructs&) = delete;
    WriteStructs& operator=(const WriteStructs&) = delete;
    ~WriteStructs() {
        if (png != nullptr) {
            png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
        }
    }
};

struct Header {
    png_uint_32 width = 0;
    png_uint_32 height = 0;
    int channels = 0;
    int depth = 0;
    std::size_t rowBytes = 0;
};

bool readHeader(ReadStructs& s, MemorySource& src, Header& h) {
    if (setjmp(png_jmpbuf(s.png))) {
        return false;
    }
    png_set_read_fn(s.png, &src, readFromMemory);
    png_read_info(s.png, s.info);
    const int colorType = png_get_color_type(s.png, s.info);
    const int depth = png_get_bit_depth(s.png, s.info);
    // Everything becomes 8 or 16 bits per channel, 1 to 4 channels: palettes to RGB, 1/2/4-bit grey to 8
    // bits (scaled to the full range), a tRNS colour key to an alpha channel.
    if (colorType == PNG_COLOR_TYPE_PALETTE) {
        png_set_palette_to_rgb(s.png);
    }
    if (colorType == PNG_COLOR_TYPE_GRAY && depth < 8) {
        png_set_expand_gray_1_2_4_to_8(s.png);
    }
    if (png_get_valid(s.png, s.info, PNG_INFO_tRNS) != 0) {
        png_set_tRNS_to_alpha(s.png);
    }
    // PNG stores 16-bit samples big-endian; Image holds them in native order.
    if (depth == 16 && std::endian::native == std::endian::little) {
        png_set_swap(s.png);
    }
    (void)png_set_interlace_handling(s.png); // Adam7 files come out as whole rows too
    png_read_update_info(s.png, s.info);
    h.width = png_get_image_width(s.png, s.info);
    h.height = png_get_image_height(s.png, s.info);
    h.channels = png_get_channels(s.png, s.info);
    h.depth = png_get_bit_depth(s.png, s.info);
    h.rowBytes = png_get_rowbytes(s.png, s.info);
    return true;
}

bool readRows(ReadStructs& s, png_bytepp rows) {
    if (setjmp(png_jmpbuf(s.png))) {
        return false;
    }
    png_read_image(s.png, rows);
    // Reads up to IEND: checks the CRC of the last data chunk and that the file is complete.
    png_read_end(s.png, nullptr);
    return true;
}

struct WriteParams {
    png_uint_32 width = 0;
    png_uint_32 height = 0;
    int depth = 8;
    int colorType = PNG_COLOR_TYPE_RGB;
    int level = 6;
    bool srgb = false;
};

// The row filter and zlib strategy. Deflate at level 6 is most of the time of a PNG write, and libpng's
// default (trying all five filters on every row, with Z_FILTERED) buys little over the Up filter alone: on 4K
// pictures Up with the default strategy wrote 1.05-2.2x faster with files 0.3-5.8 % larger, while no filter
// at all, 2-3x faster, made an undithered photo 57 % larger (docs/formats.md, "Image files").
constexpr int kFilter = PNG_FILTER_UP;
constexpr int kStrategy = Z_DEFAULT_STRATEGY;

bool writeAll(WriteStructs& s, OutputFile& out, const WriteParams& p, png_bytepp rows) {
    if (setjmp(png_jmpbuf(s.png))) {
        return false;
    }
    png_set_write_fn(s.png, &out, writeToFile, flushNothing);
    png_set_IHDR(s.png, s.info, p.width, p.height, p.depth, p.colorType, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(s.png, p.level);
    // Level 0 stores the rows as they are: filtering them would only cost time.
    png_set_filter(s.png, PNG_FILTER_TYPE_BASE, p.level == 0 ? PNG_FILTER_NONE : kFilter);
    png_set_compression_strategy(s.png, kStrategy);
    if (p.srgb) {
        // sRGB plus the gAMA and cHRM values that stand for it, for decoders that know only those.
        png_set_sRGB_gAMA_and_cHRM(s.png, s.info, PNG_sRGB_INTENT_PERCEPTUAL);
    }
    png_write_info(s.png, s.info);
    if (p.depth == 16 && std::endian::native == std::endian::little) {
        png_set_swap(s.png);
    }
    png_write_image(s.png, rows);
    png_write_end(s.png, s.info);
    return true;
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

} // namespace

bool PngCodec::matches(const unsigned char* head, std::size_t size) {
    return size >= 8 && png_sig_cmp(head, 0, 8) == 0;
}

std::optional<Image> PngCodec::read(const InputFile& in, Diagnostics& diags,
                                    const ReadOptions& options) const {
    if (!matches(in.bytes.data(), in.bytes.size())) {
        reportCorrupt(diags, in.path, "not a PNG file (the PNG signature is missing)");
        return std::nullopt;
    }
    PngErrors errors;
    ReadStructs s;
    s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
    s.info = s.png != nullptr ? png_create_info_struct(s.png) : nullptr;
    if (s.info == nullptr) {
        diags.error("PPI001", at(in.path), "not enough memory to read image '" + in.path + "'");
        return std::nullopt;
    }
    MemorySource src{in.bytes.data(), in.bytes.size(), 0};
    Header h;
    if (!readHeader(s, src, h)) {
        reportCorrupt(diags, in.path, std::string("not a valid PNG file (") + errors.message + ")");
        return std::nullopt;
    }
    if ((h.depth != 8 && h.depth != 16) || h.channels < 1 || h.channels > 4) {
        reportCorrupt(diags, in.path,
                      "unexpected PNG layout (" + std::to_string(h.channels) + " channels of " +
                          std::to_string(h.depth) + " bits)");
        return std::nullopt;
    }
    ReadLayout layout;
    layout.width = h.width;
    layout.height = h.height;
    layout.channelNames = channelNames(h.channels);
    layout.type = h.depth == 16 ? PixelType::U16 : PixelType::U8;
    std::optional<Image> img = allocateForRead(in.path, layout, options, diags);
    if (!img) {
        return std::nullopt;
    }
    if (img->rowBytes() != h.rowBytes) {
        reportCorrupt(diags, in.path, "unexpected PNG row size");
        return std::nullopt;
    }
    std::vector<png_bytep> rows(h.height);
    for (png_uint_32 y = 0; y < h.height; ++y) {
        rows[y] = reinterpret_cast<png_bytep>(rowOf(*img, static_cast<int>(y)));
    }
    if (!readRows(s, rows.data())) {
        reportCorrupt(diags, in.path,
                      std::string("the file is corrupt or truncated (") + errors.message + ")");
        return std::nullopt;
    }
    return img;
}

bool PngCodec::write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const {
    Image storage;
    const Image& img = convertedTo(job.image, job.fileType, storage);
    WriteParams p;
    p.width = static_cast<png_uint_32>(img.width);
    p.height = static_cast<png_uint_32>(img.height);
    p.depth = img.type == PixelType::U16 ? 16 : 8;
    static constexpr int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                          PNG_COLOR_TYPE_RGB_ALPHA};
    p.colorType = kColorTypes[img.channels - 1];
    p.level = std::clamp(job.options.pngCompression, 0, 9);
    p.srgb = img.encoding == Encoding::Srgb;
    // libpng copies each row before transforming it (the byte swap), so the const rows are never written.
    std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
    for (int y = 0; y < img.height; ++y) {
        rows[y] = reinterpret_cast<png_bytep>(const_cast<std::byte*>(rowOf(img, y)));
    }
    PngErrors errors;
    WriteStructs s;
    s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
    s.info = s.png != nullptr ? png_create_info_struct(s.png) : nullptr;
    if (s.info == nullptr) {
        reportWriteFailure(diags, job.path, "not enough memory for the PNG encoder");
        return false;
    }
    if (!writeAll(s, out, p, rows.data())) {
        reportWriteFailure(diags, job.path,
                           out.failed() ? out.error() : std::string("PNG encoder: ") + errors.message);
        return false;
    }
    return true;
}

} // namespace ppfx::image::codec
