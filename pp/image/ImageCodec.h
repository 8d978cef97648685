// The codec layer under ImageFile.h: one class per file format (PngCodec, JpegCodec, ExrCodec, TiffCodec,
// OiioCodec), chosen by ImageFile.cpp from a table by extension (and, for reading, by the file's signature),
// and what every codec shares: the input file in memory, the buffered temporary output, the header checks
// and allocation of a read, and pixel type conversion for a write.
#pragma once

#include "base/Diagnostic.h"
#include "image/Image.h"
#include "image/ImageFile.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::image::codec {

// A whole input file in memory. Every library reads from memory through its custom-source hook, so no
// FILE* or descriptor is open while libpng or libjpeg may longjmp, and a truncated file is simply a short
// buffer.
struct InputFile {
    std::string path; // for messages
    std::vector<unsigned char> bytes;
};

// The temporary output file. Writes go through a buffer at an explicit position: TIFF and EXR seek back to
// patch offsets, and PNG and JPEG write many small pieces. The first failure (a full disk, say) is kept;
// later calls do nothing and return false, so codecs may check only at the end.
class OutputFile {
public:
    OutputFile() = default;
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Creates path, which must not exist (O_EXCL). False with error() set when that fails.
    bool create(const std::string& path);
    bool write(const void* data, std::size_t size);
    // Reads back what was written (libtiff may, when it rewrites a directory); returns the bytes read.
    std::size_t read(void* data, std::size_t size);
    void seek(std::uint64_t position) { position_ = position; }
    [[nodiscard]] std::uint64_t tell() const { return position_; }
    [[nodiscard]] std::uint64_t size() const { return size_; }
    // Flushes and closes; the result says whether every byte reached the file.
    bool close();
    [[nodiscard]] bool failed() const { return !error_.empty(); }
    [[nodiscard]] const std::string& error() const { return error_; }
    // Marks the file failed with a reason (a codec's own error), unless it already failed.
    void fail(const std::string& reason);

private:
    bool flush();
    bool writeAt(const unsigned char* data, std::size_t size, std::uint64_t offset);

    int fd_ = -1;
    std::vector<unsigned char> buffer_;
    std::uint64_t bufferStart_ = 0; // file offset of buffer_[0]
    std::uint64_t position_ = 0;
    std::uint64_t size_ = 0;
    std::string error_;
};

struct WriteJob {
    const Image& image;          // any pixel type, 1-4 channels, already validated
    PixelType fileType;          // the type to store (fileSupportsType said yes)
    const std::string& path;     // the target, for messages
    const std::string& tempPath; // the file out is open on
    const WriteOptions& options;
};

class Codec {
public:
    virtual ~Codec() = default;
    // Reports PPI001-PPI006 itself; nullopt after an error.
    virtual std::optional<Image> read(const InputFile& in, Diagnostics& diags,
                                      const ReadOptions& options) const = 0;
    // Writes job.image into out (OiioCodec: into job.tempPath by name). Reports PPI004/PPI005 on failure.
    virtual bool write(const WriteJob& job, OutputFile& out, Diagnostics& diags) const = 0;
};

SourceLocation at(const std::string& path);

// PPI002 "cannot decode image 'path': <detail>".
void reportCorrupt(Diagnostics& diags, const std::string& path, const std::string& detail);
// PPI004 "cannot write 'path': <detail>".
void reportWriteFailure(Diagnostics& diags, const std::string& path, const std::string& detail);

// The layout of a file as its codec found it.
struct ReadLayout {
    std::int64_t width = 0;
    std::int64_t height = 0;
    // Names of all channels of the file, the ones to keep first.
    std::vector<std::string> channelNames;
    // How many of them to keep; -1: the first min(count, 4).
    int keep = -1;
    PixelType type = PixelType::U8;
};

// The default bound on what a read allocates: 16 GiB, a 32768x32768 RGBA float image, the largest texture any
// current GPU takes (GL_MAX_TEXTURE_SIZE is 32768 on current NVIDIA GPUs, 16384 on most others and on
// llvmpipe). A bigger image could be read but never processed, and a corrupt header claiming more costs
// nothing.
inline constexpr std::uint64_t kDefaultMaxImageBytes = std::uint64_t{16} << 30;

// The most bytes of decoded pixels a read may allocate: ReadOptions::maxImageBytes, kDefaultMaxImageBytes
// when that is 0.
std::uint64_t maxImageBytes(const ReadOptions& options);

// Checks a header (PPI003 for a zero or unaddressable size or no channels), warns about dropped channels
// (PPI006), and allocates the image with the encoding rule of ReadOptions (PPI001 when memory runs out). The
// pixels are not zeroed: the codec must write every byte before it returns the image.
std::optional<Image> allocateForRead(const std::string& path, const ReadLayout& layout,
                                     const ReadOptions& options, Diagnostics& diags);

// img as `type`, with Image::sample/store semantics (unorm types map to [0,1], rounding to nearest and
// clamping; NaN to 0); img itself when it already has that type, else the result is built in storage.
const Image& convertedTo(const Image& img, PixelType type, Image& storage);

inline const std::byte* rowOf(const Image& img, int y) {
    return img.pixels.data() + static_cast<std::size_t>(y) * img.rowBytes();
}
inline std::byte* rowOf(Image& img, int y) {
    return img.pixels.data() + static_cast<std::size_t>(y) * img.rowBytes();
}

// Strips the image's pixels of the file cannot store (alpha in JPEG) into dst, one row: keeps the first
// `keep` of img.channels channels of each pixel.
void copyRowChannels(const Image& img, int y, int keep, std::byte* dst);

} // namespace ppfx::image::codec
