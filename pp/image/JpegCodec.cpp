#include "image/JpegCodec.h"

#include <algorithm>
#include <csetjmp>
#include <cstdio> // jpeglib.h needs FILE and size_t declared first
#include <cstring>
#include <memory>
#include <new>
#include <vector>

// In this order: jerror.h's message list depends on the configuration jpeglib.h includes.
// clang-format off
#include <jpeglib.h>
#include <jerror.h>
// clang-format on

namespace ppfx::image::codec {

namespace {

// libjpeg's error_exit must not return: it longjmps to the setjmp in readHeader/readRows/writeAll. Those
// functions hold only plain data and make only libjpeg calls; objects with destructors live in the caller's
// frame, so the jump skips no destructor and the caller's guards free the library's memory.
struct JpegErrors {
    jpeg_error_mgr mgr{}; // first: libjpeg hands back &mgr as cinfo->err
    std::jmp_buf jump{};
    char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] void onFatal(j_common_ptr cinfo) {
    auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, errors->message);
    std::longjmp(errors->jump, 1);
}

// libjpeg only warns about damaged entropy-coded data and carries on with made-up pixels (a truncated file
// comes out grey at the bottom). Those warnings are errors here: a half-grey picture must not pass as the
// input. Warnings about metadata (an unknown JFIF revision, extraneous bytes between markers) are harmless.
void onMessage(j_common_ptr cinfo, int level) {
    if (level >= 0) {
        return; // trace messages
    }
    switch (cinfo->err->msg_code) {
    case JWRN_JPEG_EOF:
    case JWRN_HIT_MARKER:
    case JWRN_HUFF_BAD_CODE:
#if JPEG_LIB_VERSION >= 70 || defined(C_ARITH_CODING_SUPPORTED) || defined(D_ARITH_CODING_SUPPORTED)
    case JWRN_ARITH_BAD_CODE:
#endif
    case JWRN_MUST_RESYNC:
        onFatal(cinfo);
    default:
        ++cinfo->err->num_warnings;
        break;
    }
}

void installErrors(JpegErrors& errors) {
    jpeg_std_error(&errors.mgr);
    errors.mgr.error_exit = onFatal;
    errors.mgr.emit_message = onMessage;
}

struct Decompressor {
    jpeg_decompress_struct cinfo{};
    bool created = false;
    Decompressor() = default;
    Decompressor(const Decompressor&) = delete;
    Decompressor& operator=(const Decompressor&) = delete;
    ~Decompressor() {
        if (created) {
            jpeg_destroy_decompress(&cinfo); // safe after a failure at any point, even inside create
        }
    }
};

struct Compressor {
    jpeg_compress_struct cinfo{};
    bool created = false;
    Compressor() = default;
    Compressor(const Compressor&) = delete;
    Compressor& operator=(const Compressor&) = delete;
    ~Compressor() {
        if (created) {
            jpeg_destroy_compress(&cinfo);
        }
    }
};

struct Header {
    unsigned width = 0;
    unsigned height = 0;
    int components = 0;
    bool cmyk = false;
    bool inverted = false; // Adobe's CMYK files store 255 - ink
};

bool readHeader(Decompressor& d, JpegErrors& errors, const unsigned char* data, std::size_t size, Header& h) {
    if (setjmp(errors.jump)) {
        return false;
    }
    d.cinfo.err = &errors.mgr;
    d.created = true;
    jpeg_create_decompress(&d.cinfo);
    jpeg_mem_src(&d.cinfo, data, static_cast<unsigned long>(size));
    jpeg_read_header(&d.cinfo, TRUE);
    switch (d.cinfo.jpeg_color_space) {
    case JCS_GRAYSCALE:
        d.cinfo.out_color_space = JCS_GRAYSCALE;
        break;
    case JCS_CMYK:
    case JCS_YCCK:
        d.cinfo.out_color_space = JCS_CMYK; // libjpeg turns YCCK into CMYK; RGB is done below
        break;
    default:
        d.cinfo.out_color_space = JCS_RGB;
        break;
    }
    jpeg_start_decompress(&d.cinfo);
    h.width = d.cinfo.output_width;
    h.height = d.cinfo.output_height;
    h.components = d.cinfo.output_components;
    h.cmyk = d.cinfo.out_color_space == JCS_CMYK;
    h.inverted = d.cinfo.saw_Adobe_marker != 0;
    return true;
}

bool readRows(Decompressor& d, JpegErrors& errors, JSAMPARRAY rows, unsigned height) {
    if (setjmp(errors.jump)) {
        return false;
    }
    while (d.cinfo.output_scanline < height) {
        const unsigned at = d.cinfo.output_scanline;
        if (jpeg_read_scanlines(&d.cinfo, rows + at, height - at) == 0) {
            ERREXIT(&d.cinfo, JERR_INPUT_EMPTY); // no progress: cannot happen with a memory source
        }
    }
    jpeg_finish_decompress(&d.cinfo);
    return true;
}

// Sends libjpeg's output to the OutputFile through a fixed buffer.
struct Destination {
    jpeg_destination_mgr mgr{}; // first: libjpeg hands back &mgr as cinfo->dest
    OutputFile* out = nullptr;
    JOCTET buffer[1 << 16];
};

void initDestination(j_compress_ptr cinfo) {
    auto* dest = reinterpret_cast<Destination*>(cinfo->dest);
    dest->mgr.next_output_byte = dest->buffer;
    dest->mgr.free_in_buffer = sizeof dest->buffer;
}

boolean emptyBuffer(j_compress_ptr cinfo) {
    auto* dest = reinterpret_cast<Destination*>(cinfo->dest);
    // libjpeg calls this with the whole buffer full, whatever free_in_buffer says.
    if (!dest->out->write(dest->buffer, sizeof dest->buffer)) {
        ERREXIT(cinfo, JERR_FILE_WRITE);
    }
    dest->mgr.next_output_byte = dest->buffer;
    dest->mgr.free_in_buffer = sizeof dest->buffer;
    return TRUE;
}

void termDestination(j_compress_ptr cinfo) {
    auto* dest = reinterpret_cast<Destination*>(cinfo->dest);
    const std::size_t used = sizeof dest->buffer - dest->mgr.free_in_buffer;
    if (used > 0 && !dest->out->write(dest->buffer, used)) {
        ERREXIT(cinfo, JERR_FILE_WRITE);
    }
}

struct WriteParams {
    unsigned width = 0;
    unsigned height = 0;
    int components = 3;
    int quality = 95;
};

// rows: one pointer per scanline, each `components` samples per pixel.
bool writeAll(Compressor& c, JpegErrors& errors, Destination& dest, const WriteParams& p, JSAMPARRAY rows) {
    if (setjmp(errors.jump)) {
        return false;
    }
    c.cinfo.err = &errors.mgr;
    c.created = true;
    jpeg_create_compress(&c.cinfo);
    dest.mgr.init_destination = initDestination;
    dest.mgr.empty_output_buffer = emptyBuffer;
    dest.mgr.term_destination = termDestination;
    c.cinfo.dest = &dest.mgr;
    c.cinfo.image_width = p.width;
    c.cinfo.image_height = p.height;
    c.cinfo.input_components = p.components;
    c.cinfo.in_color_space = p.components == 1 ? JCS_GRAYSCALE : JCS_RGB;
    // libjpeg's defaults otherwise: 4:2:0 chroma subsampling, Huffman tables of the standard, the accurate
    // integer DCT; the same as the files OpenImageIO wrote for ppfx before.
    jpeg_set_defaults(&c.cinfo);
    jpeg_set_quality(&c.cinfo, p.quality, TRUE);
    jpeg_start_compress(&c.cinfo, TRUE);
    while (c.cinfo.next_scanline < p.height) {
        const unsigned at = c.cinfo.next_scanline;
        jpeg_write_scanlines(&c.cinfo, rows + at, p.height - at);
    }
    jpeg_finish_compress(&c.cinfo);
    return true;
}

// CMYK (as libjpeg delivers it) to RGB, the usual naive way: no ICC profile is applied, as none is for RGB.
void cmykToRgb(const Image& cmyk, bool inverted, Image& rgb) {
    const std::size_t pixels = static_cast<std::size_t>(cmyk.width) * cmyk.height;
    const auto* src = reinterpret_cast<const unsigned char*>(cmyk.pixels.data());
    auto* dst = reinterpret_cast<unsigned char*>(rgb.pixels.data());
    for (std::size_t i = 0; i < pixels; ++i) {
        const unsigned char* p = src + i * 4;
        // With Adobe's inversion a stored value is the amount of paper left white, which is already what
        // multiplies into the light.
        const unsigned k = inverted ? p[3] : 255u - p[3];
        for (int c = 0; c < 3; ++c) {
            const unsigned ink = inverted ? p[c] : 255u - p[c];
            dst[i * 3 + c] = static_cast<unsigned char>((ink * k + 127u) / 255u);
        }
    }
}

} // namespace

bool JpegCodec::matches(const unsigned char* head, std::size_t size) {
    return size >= 3 && head[0] == 0xFF && head[1] == 0xD8 && head[2] == 0xFF;
}

std::optional<Image> JpegCodec::read(const InputFile& in, Diagnostics& diags,
                                     const ReadOptions& options) const {
    JpegErrors errors;
    installErrors(errors);
    Decompressor d;
    Header h;
    if (!readHeader(d, errors, in.bytes.data(), in.bytes.size(), h)) {
        reportCorrupt(diags, in.path, std::string("not a valid JPEG file (") + errors.message + ")");
        return std::nullopt;
    }
    if (!(h.components == 1 || h.components == 3 || (h.cmyk && h.components == 4))) {
        reportCorrupt(diags, in.path,
                      "unexpected JPEG layout (" + std::to_string(h.components) + " components)");
        return std::nullopt;
    }
    ReadLayout layout;
    layout.width = h.width;
    layout.height = h.height;
    layout.channelNames =
        h.components == 1 ? std::vector<std::string>{"Y"} : std::vector<std::string>{"R", "G", "B"};
    layout.type = PixelType::U8;
    std::optional<Image> img = allocateForRead(in.path, layout, options, diags);
    if (!img) {
        return std::nullopt;
    }
    // CMYK is decoded into its own buffer and converted after.
    Image cmyk;
    if (h.cmyk) {
        try {
            cmyk = Image::allocate(img->width, img->height, 4, PixelType::U8, img->encoding);
        } catch (const std::bad_alloc&) {
            diags.error("PPI001", at(in.path), "not enough memory to read image '" + in.path + "'");
            return std::nullopt;
        }
    }
    Image& target = h.cmyk ? cmyk : *img;
    std::vector<JSAMPROW> rows(h.height);
    for (unsigned y = 0; y < h.height; ++y) {
        rows[y] = reinterpret_cast<JSAMPROW>(rowOf(target, static_cast<int>(y)));
    }
    if (!readRows(d, errors, rows.data(), h.height)) {
        reportCorrupt(diags, in.path,
                      std::string("the file is corrupt or truncated (") + errors.message + ")");
        return std::nullopt;
    }
    if (h.cmyk) {
        cmykToRgb(cmyk, h.inverted, *img);
    }
    return img;
}

bool JpegCodec::write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const {
    Image storage;
    const Image& img = convertedTo(job.image, PixelType::U8, storage);
    WriteParams p;
    p.width = static_cast<unsigned>(img.width);
    p.height = static_cast<unsigned>(img.height);
    // Grey and grey+alpha become grey, RGB and RGBA become RGB: alpha is dropped, never applied.
    p.components = img.channels <= 2 ? 1 : 3;
    p.quality = std::clamp(job.options.jpegQuality, 1, 100);
    std::vector<std::byte> stripped;
    std::vector<JSAMPROW> rows(static_cast<std::size_t>(img.height));
    if (p.components == img.channels) {
        // libjpeg only reads the rows it is given.
        for (int y = 0; y < img.height; ++y) {
            rows[y] = reinterpret_cast<JSAMPROW>(const_cast<std::byte*>(rowOf(img, y)));
        }
    } else {
        const std::size_t rowBytes = static_cast<std::size_t>(img.width) * p.components;
        stripped.resize(rowBytes * img.height);
        for (int y = 0; y < img.height; ++y) {
            copyRowChannels(img, y, p.components, stripped.data() + y * rowBytes);
            rows[y] = reinterpret_cast<JSAMPROW>(stripped.data() + y * rowBytes);
        }
    }
    JpegErrors errors;
    installErrors(errors);
    Compressor c;
    auto dest = std::make_unique<Destination>();
    dest->out = &out;
    if (!writeAll(c, errors, *dest, p, rows.data())) {
        reportWriteFailure(diags, job.path,
                           out.failed() ? out.error() : std::string("JPEG encoder: ") + errors.message);
        return false;
    }
    return true;
}

} // namespace ppfx::image::codec
