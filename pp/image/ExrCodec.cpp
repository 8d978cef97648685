#include "image/ExrCodec.h"

#include "image/ExrHeaderCheck.h"

#include <Iex.h>
#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <ImfThreading.h>
#include <ImfVersion.h>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

namespace ppfx::image::codec {

namespace {

// OpenEXR decodes and encodes line blocks on its global thread pool, which is empty until someone sizes it.
// One thread per core, as OpenImageIO did; sized on first use so processes that never touch EXR start none.
int exrThreads() {
    static std::once_flag once;
    std::call_once(once, [] {
        Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    });
    return Imf::globalThreadCount();
}

// The input file's bytes as an Imf::IStream. Reading past the end throws, which OpenEXR turns into an error
// for the read (a truncated file).
class MemoryIStream final : public Imf::IStream {
public:
    explicit MemoryIStream(const InputFile& in)
        : Imf::IStream(in.path.c_str()), data_(in.bytes.data()), size_(in.bytes.size()) {}

    bool read(char c[], int n) override {
        if (n < 0 || position_ > size_ || static_cast<std::uint64_t>(n) > size_ - position_) {
            throw Iex::InputExc("the file ends early (truncated)");
        }
        std::memcpy(c, data_ + position_, static_cast<std::size_t>(n));
        position_ += static_cast<std::uint64_t>(n);
        return position_ < size_;
    }
    std::uint64_t tellg() override { return position_; }
    void seekg(std::uint64_t pos) override { position_ = pos; }

private:
    const unsigned char* data_;
    std::uint64_t size_;
    std::uint64_t position_ = 0;
};

// The temporary output as an Imf::OStream.
class FileOStream final : public Imf::OStream {
public:
    FileOStream(OutputFile& out, const std::string& name) : Imf::OStream(name.c_str()), out_(out) {}

    void write(const char c[], int n) override {
        if (n < 0 || !out_.write(c, static_cast<std::size_t>(n))) {
            throw Iex::IoExc(out_.failed() ? out_.error() : std::string("writing failed"));
        }
    }
    std::uint64_t tellp() override { return out_.tell(); }
    void seekp(std::uint64_t pos) override { out_.seek(pos); }

private:
    OutputFile& out_;
};

enum class Role { R, G, B, A, Y, Other };

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

Role roleOf(const std::string& base) {
    const std::string b = lower(base);
    if (b == "r" || b == "red") {
        return Role::R;
    }
    if (b == "g" || b == "green") {
        return Role::G;
    }
    if (b == "b" || b == "blue") {
        return Role::B;
    }
    if (b == "a" || b == "alpha") {
        return Role::A;
    }
    if (b == "y") {
        return Role::Y;
    }
    return Role::Other;
}

struct FileChannel {
    std::string name;
    std::string layer; // the part before the last '.', empty for "R"
    std::string base;  // the part after it
    Imf::PixelType type = Imf::HALF;
    int xSampling = 1;
    int ySampling = 1;
    Role role = Role::Other;
};

// Which channels become the image's, in which order. The colour channels of the main layer (the unnamed
// one, else the first that has any) come first: R, G, B and A if present, else Y and A; the rest follow in
// the file's order and are dropped (PPI006). A file with neither RGB nor Y keeps its first four channels, R,
// G, B, A of the main layer first. EXR stores channels sorted by name (A, B, G, R), so the file's order is
// never the image's.
struct Selection {
    std::vector<FileChannel> ordered;
    int keep = 0;
    bool lumaChroma = false; // Y, RY, BY: decoded to RGB by Imf::RgbaInputFile
};

Selection selectChannels(const Imf::ChannelList& list) {
    std::vector<FileChannel> all;
    for (auto it = list.begin(); it != list.end(); ++it) {
        FileChannel ch;
        ch.name = it.name();
        const std::size_t dot = ch.name.rfind('.');
        ch.layer = dot == std::string::npos ? std::string() : ch.name.substr(0, dot);
        ch.base = dot == std::string::npos ? ch.name : ch.name.substr(dot + 1);
        ch.type = it.channel().type;
        ch.xSampling = it.channel().xSampling;
        ch.ySampling = it.channel().ySampling;
        ch.role = roleOf(ch.base);
        all.push_back(std::move(ch));
    }
    std::string main;
    const auto unnamed = std::find_if(all.begin(), all.end(), [](const FileChannel& c) {
        return c.layer.empty() && c.role != Role::Other;
    });
    if (unnamed == all.end()) {
        const auto first =
            std::find_if(all.begin(), all.end(), [](const FileChannel& c) { return c.role != Role::Other; });
        if (first != all.end()) {
            main = first->layer;
        }
    }
    auto find = [&](Role r) -> int {
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (all[i].layer == main && all[i].role == r) {
                return static_cast<int>(i);
            }
        }
        return -1;
    };
    const int r = find(Role::R), g = find(Role::G), b = find(Role::B), a = find(Role::A), y = find(Role::Y);
    Selection s;
    std::vector<int> kept;
    if (r >= 0 && g >= 0 && b >= 0) {
        kept = {r, g, b};
    } else if (y >= 0) {
        kept = {y};
        const bool ry = list.findChannel(main.empty() ? "RY" : main + ".RY") != nullptr;
        const bool by = list.findChannel(main.empty() ? "BY" : main + ".BY") != nullptr;
        s.lumaChroma = main.empty() && ry && by;
    }
    if (!kept.empty() && a >= 0) {
        kept.push_back(a);
    }
    s.keep = static_cast<int>(kept.size());
    if (kept.empty()) {
        for (int i : {r, g, b, a}) {
            if (i >= 0) {
                kept.push_back(i);
            }
        }
        s.keep = std::min<int>(static_cast<int>(all.size()), 4);
    }
    std::vector<bool> used(all.size(), false);
    for (int i : kept) {
        s.ordered.push_back(all[i]);
        used[i] = true;
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (!used[i]) {
            s.ordered.push_back(all[i]);
        }
    }
    return s;
}

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    const std::int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

// A channel stored at 1/xs x 1/ys resolution was read into the pixels at multiples of its sampling; the
// others copy their block's sample (nearest neighbour), so every pixel has a value.
void replicateSubsampled(Image& img, int channel, int xs, int ys, std::int64_t minX, std::int64_t minY) {
    const std::size_t bpc = bytesPerChannel(img.type);
    const std::size_t ps = bpc * img.channels;
    for (int y = 0; y < img.height; ++y) {
        const std::int64_t sy = floorDiv(minY + y, ys) * ys - minY;
        for (int x = 0; x < img.width; ++x) {
            const std::int64_t sx = floorDiv(minX + x, xs) * xs - minX;
            if (sx == x && sy == y) {
                continue;
            }
            const std::byte* src = rowOf(img, static_cast<int>(std::max<std::int64_t>(sy, 0))) +
                                   std::max<std::int64_t>(sx, 0) * ps + channel * bpc;
            std::memcpy(rowOf(img, y) + x * ps + channel * bpc, src, bpc);
        }
    }
}

// 32-bit unsigned channels arrive as integers in the float image; they become [0, 1] like every other
// integer type ppfx reads as float.
void normalizeUint(Image& img, int channel) {
    const std::size_t count = static_cast<std::size_t>(img.width) * img.height;
    std::byte* p = img.pixels.data() + channel * sizeof(float);
    for (std::size_t i = 0; i < count; ++i, p += img.channels * sizeof(float)) {
        std::uint32_t u = 0;
        std::memcpy(&u, p, 4);
        const auto f = static_cast<float>(static_cast<double>(u) / 4294967295.0);
        std::memcpy(p, &f, 4);
    }
}

char* sliceBase(Image& img, std::size_t channelOffset, std::int64_t minX, std::int64_t minY) {
    // OpenEXR addresses pixel (x, y) of the data window as base + x * xStride + y * yStride: the base points
    // before the buffer when the window does not start at 0. Integer arithmetic keeps that pointer out of
    // the language's rules for pointers into arrays.
    const auto ps = static_cast<std::int64_t>(bytesPerChannel(img.type) * img.channels);
    const auto rs = static_cast<std::int64_t>(img.rowBytes());
    const auto origin = reinterpret_cast<std::intptr_t>(img.pixels.data());
    return reinterpret_cast<char*>(origin + static_cast<std::intptr_t>(channelOffset) -
                                   static_cast<std::intptr_t>(minX * ps + minY * rs));
}

// Luminance/chroma files (Y, RY, BY, often with subsampled chroma) need the colour conversion only
// RgbaInputFile knows; they are half by definition.
std::optional<Image> readLumaChroma(MemoryIStream& stream, const InputFile& in, const Imath::Box2i& dw,
                                    bool alpha, const std::vector<std::string>& extra,
                                    const ReadOptions& options, Diagnostics& diags) {
    ReadLayout layout;
    layout.width = static_cast<std::int64_t>(dw.max.x) - dw.min.x + 1;
    layout.height = static_cast<std::int64_t>(dw.max.y) - dw.min.y + 1;
    layout.channelNames =
        alpha ? std::vector<std::string>{"R", "G", "B", "A"} : std::vector<std::string>{"R", "G", "B"};
    layout.keep = static_cast<int>(layout.channelNames.size());
    layout.channelNames.insert(layout.channelNames.end(), extra.begin(), extra.end());
    layout.type = PixelType::F16;
    std::optional<Image> img = allocateForRead(in.path, layout, options, diags);
    if (!img) {
        return std::nullopt;
    }
    stream.seekg(0);
    Imf::RgbaInputFile file(stream, exrThreads());
    std::vector<Imf::Rgba> rgba(static_cast<std::size_t>(img->width) * img->height);
    const auto origin = reinterpret_cast<std::intptr_t>(rgba.data());
    const auto offset = static_cast<std::intptr_t>(
        (static_cast<std::int64_t>(dw.min.x) + static_cast<std::int64_t>(dw.min.y) * img->width) *
        static_cast<std::int64_t>(sizeof(Imf::Rgba)));
    file.setFrameBuffer(reinterpret_cast<Imf::Rgba*>(origin - offset), 1,
                        static_cast<std::size_t>(img->width));
    file.readPixels(dw.min.y, dw.max.y);
    auto* dst = reinterpret_cast<std::uint16_t*>(img->pixels.data());
    for (const Imf::Rgba& p : rgba) {
        *dst++ = p.r.bits();
        *dst++ = p.g.bits();
        *dst++ = p.b.bits();
        if (alpha) {
            *dst++ = p.a.bits();
        }
    }
    return img;
}

struct CompressionChoice {
    Imf::Compression compression = Imf::ZIP_COMPRESSION;
    std::optional<int> zipLevel;
    std::optional<float> dwaLevel;
};

// WriteOptions::exrCompression: OpenImageIO's names ("none", "rle", "zips", "zip", "piz", "pxr24", "b44",
// "b44a", "dwaa", "dwab"), optionally with a level ("zip:9", "dwaa:45"); empty is zip.
std::optional<CompressionChoice> parseCompression(const std::string& text) {
    const std::size_t colon = text.find(':');
    const std::string name = lower(text.substr(0, colon));
    static const std::pair<const char*, Imf::Compression> kNames[] = {
        {"none", Imf::NO_COMPRESSION},     {"rle", Imf::RLE_COMPRESSION},  {"zips", Imf::ZIPS_COMPRESSION},
        {"zip", Imf::ZIP_COMPRESSION},     {"", Imf::ZIP_COMPRESSION},     {"piz", Imf::PIZ_COMPRESSION},
        {"pxr24", Imf::PXR24_COMPRESSION}, {"b44", Imf::B44_COMPRESSION},  {"b44a", Imf::B44A_COMPRESSION},
        {"dwaa", Imf::DWAA_COMPRESSION},   {"dwab", Imf::DWAB_COMPRESSION}};
    CompressionChoice choice;
    bool known = false;
    for (const auto& [n, c] : kNames) {
        if (name == n) {
            choice.compression = c;
            known = true;
        }
    }
    if (!known) {
        return std::nullopt;
    }
    if (colon != std::string::npos) {
        const std::string level = text.substr(colon + 1);
        double value = 0.0;
        const auto [end, ec] = std::from_chars(level.data(), level.data() + level.size(), value);
        if (ec != std::errc() || end != level.data() + level.size()) {
            return std::nullopt;
        }
        if (choice.compression == Imf::ZIP_COMPRESSION || choice.compression == Imf::ZIPS_COMPRESSION) {
            choice.zipLevel = std::clamp(static_cast<int>(value), 0, 9);
        } else if (choice.compression == Imf::DWAA_COMPRESSION ||
                   choice.compression == Imf::DWAB_COMPRESSION) {
            choice.dwaLevel = static_cast<float>(value);
        }
    }
    return choice;
}

} // namespace

bool ExrCodec::matches(const unsigned char* head, std::size_t size) {
    return size >= 4 && Imf::isImfMagic(reinterpret_cast<const char*>(head));
}

std::optional<Image> ExrCodec::read(const InputFile& in, Diagnostics& diags,
                                    const ReadOptions& options) const {
    if (!matches(in.bytes.data(), in.bytes.size())) {
        reportCorrupt(diags, in.path, "not an OpenEXR file (the OpenEXR signature is missing)");
        return std::nullopt;
    }
    if (in.bytes.size() >= 8) {
        int version = 0;
        std::memcpy(&version, in.bytes.data() + 4,
                    4); // little-endian in the file, as on every host ppfx runs
        if (Imf::isNonImage(version)) {
            diags.error("PPI003", at(in.path),
                        "image '" + in.path + "' holds deep OpenEXR data, which ppfx cannot use");
            return std::nullopt;
        }
    }
    if (in.bytes.size() < 8) {
        reportCorrupt(diags, in.path, "the file ends early (truncated)");
        return std::nullopt;
    }
    if (!checkExrHeaders(in, options, diags)) {
        return std::nullopt;
    }
    try {
        MemoryIStream stream(in);
        const int threads = exrThreads();
        std::unique_ptr<Imf::InputFile> file = std::make_unique<Imf::InputFile>(stream, threads);
        const Imf::Header& header = file->header();
        const Selection sel = selectChannels(header.channels());
        const Imath::Box2i dw = header.dataWindow();
        if (sel.lumaChroma) {
            std::vector<std::string> extra;
            for (std::size_t i = sel.keep; i < sel.ordered.size(); ++i) {
                if (sel.ordered[i].name != "RY" && sel.ordered[i].name != "BY") {
                    extra.push_back(sel.ordered[i].name);
                }
            }
            const bool alpha = sel.keep == 2;
            file.reset(); // RgbaInputFile reads the same stream from the start
            return readLumaChroma(stream, in, dw, alpha, extra, options, diags);
        }
        ReadLayout layout;
        layout.width = static_cast<std::int64_t>(dw.max.x) - dw.min.x + 1;
        layout.height = static_cast<std::int64_t>(dw.max.y) - dw.min.y + 1;
        for (const FileChannel& ch : sel.ordered) {
            layout.channelNames.push_back(ch.name);
        }
        layout.keep = sel.keep;
        const bool allHalf = std::all_of(
            sel.ordered.begin(), sel.ordered.begin() + std::min<std::size_t>(sel.ordered.size(), sel.keep),
            [](const FileChannel& c) { return c.type == Imf::HALF; });
        layout.type = allHalf ? PixelType::F16 : PixelType::F32;
        std::optional<Image> img = allocateForRead(in.path, layout, options, diags);
        if (!img) {
            return std::nullopt;
        }
        // With a subsampled channel whose window starts off its sampling grid, replicateSubsampled copies the
        // first row or column from itself, which nothing wrote: zeros there, not whatever the memory held.
        if (std::any_of(sel.ordered.begin(), sel.ordered.begin() + img->channels,
                        [](const FileChannel& c) { return c.xSampling != 1 || c.ySampling != 1; })) {
            std::fill(img->pixels.begin(), img->pixels.end(), std::byte{0});
        }
        const std::size_t bpc = bytesPerChannel(img->type);
        const std::size_t ps = bpc * img->channels;
        Imf::FrameBuffer frame;
        for (int c = 0; c < img->channels; ++c) {
            const FileChannel& ch = sel.ordered[c];
            const Imf::PixelType sliceType =
                img->type == PixelType::F16 ? Imf::HALF : (ch.type == Imf::UINT ? Imf::UINT : Imf::FLOAT);
            frame.insert(ch.name, Imf::Slice(sliceType, sliceBase(*img, c * bpc, dw.min.x, dw.min.y),
                                             ps * ch.xSampling, img->rowBytes() * ch.ySampling, ch.xSampling,
                                             ch.ySampling, 0.0));
        }
        file->setFrameBuffer(frame);
        file->readPixels(dw.min.y, dw.max.y);
        for (int c = 0; c < img->channels; ++c) {
            const FileChannel& ch = sel.ordered[c];
            if (ch.xSampling != 1 || ch.ySampling != 1) {
                replicateSubsampled(*img, c, ch.xSampling, ch.ySampling, dw.min.x, dw.min.y);
            }
            if (img->type == PixelType::F32 && ch.type == Imf::UINT) {
                normalizeUint(*img, c);
            }
        }
        return img;
    } catch (const std::bad_alloc&) {
        diags.error("PPI001", at(in.path), "not enough memory to read image '" + in.path + "'");
    } catch (const std::exception& e) {
        reportCorrupt(diags, in.path, std::string("the file is corrupt or truncated (") + e.what() + ")");
    }
    return std::nullopt;
}

bool ExrCodec::write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const {
    const std::optional<CompressionChoice> compression = parseCompression(job.options.exrCompression);
    if (!compression) {
        diags.error(
            "PPI005", at(job.path),
            "cannot write '" + job.path + "': unknown OpenEXR compression '" + job.options.exrCompression +
                "' (none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab, optionally with :level)");
        return false;
    }
    Image storage;
    const Image& img = convertedTo(job.image, job.fileType, storage);
    static const char* const kNames[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    const char* const* names = kNames[img.channels - 1];
    const Imf::PixelType type = img.type == PixelType::F16 ? Imf::HALF : Imf::FLOAT;
    const std::size_t bpc = bytesPerChannel(img.type);
    const std::size_t ps = bpc * img.channels;
    try {
        Imf::Header header(img.width, img.height);
        header.compression() = compression->compression;
        if (compression->zipLevel) {
            header.zipCompressionLevel() = *compression->zipLevel;
        }
        if (compression->dwaLevel) {
            header.dwaCompressionLevel() = *compression->dwaLevel;
        }
        Imf::FrameBuffer frame;
        // OpenEXR only reads the slices of an output file.
        char* base = reinterpret_cast<char*>(const_cast<std::byte*>(img.pixels.data()));
        for (int c = 0; c < img.channels; ++c) {
            header.channels().insert(names[c], Imf::Channel(type));
            frame.insert(names[c], Imf::Slice(type, base + c * bpc, ps, img.rowBytes()));
        }
        FileOStream stream(out, job.tempPath);
        {
            // The destructor writes the line offset table; a failure there shows in out.failed() below.
            Imf::OutputFile file(stream, header, exrThreads());
            file.setFrameBuffer(frame);
            file.writePixels(img.height);
        }
    } catch (const std::bad_alloc&) {
        reportWriteFailure(diags, job.path, "not enough memory for the OpenEXR encoder");
        return false;
    } catch (const std::exception& e) {
        reportWriteFailure(diags, job.path,
                           out.failed() ? out.error() : std::string("OpenEXR encoder: ") + e.what());
        return false;
    }
    if (out.failed()) {
        reportWriteFailure(diags, job.path, out.error());
        return false;
    }
    return true;
}

} // namespace ppfx::image::codec
