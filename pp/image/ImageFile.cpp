#include "image/ImageFile.h"

#include "image/ExrCodec.h"
#include "image/ImageCodec.h"
#include "image/JpegCodec.h"
#include "image/OiioCodec.h"
#include "image/PngCodec.h"
#include "image/TiffCodec.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <fcntl.h>
#include <filesystem>
#include <new>
#include <string_view>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace ppfx::image {

namespace fs = std::filesystem;

namespace {

using codec::at;
using codec::Codec;

// The codecs, created on first use. TIFF variants that libtiff's raw interface does not cover go to
// OpenImageIO's TIFF reader in the module.
const Codec& pngCodec() {
    static const codec::PngCodec c;
    return c;
}
const Codec& jpegCodec() {
    static const codec::JpegCodec c;
    return c;
}
const Codec& exrCodec() {
    static const codec::ExrCodec c;
    return c;
}
const Codec& hdrCodec() {
    static const codec::OiioCodec c("hdr", "Radiance HDR files are");
    return c;
}
const Codec& tiffCodec() {
    static const codec::OiioCodec fallback(
        "tiff", "TIFF files of this kind (palette, CMYK, YCbCr, Lab, bilevel or signed samples) are");
    static const codec::TiffCodec c(fallback);
    return c;
}

constexpr unsigned bit(PixelType t) {
    return 1u << static_cast<unsigned>(t);
}
constexpr unsigned kAllTypes =
    bit(PixelType::U8) | bit(PixelType::U16) | bit(PixelType::F16) | bit(PixelType::F32);

struct FileFormat {
    const char* displayName;
    std::string_view extensions[2]; // lower case, without the dot; "" for none
    bool alpha;
    unsigned types; // bit(PixelType) of the types the format stores
    PixelType (*defaultType)(PixelType input);
    const Codec& (*codec)();
    bool (*matches)(const unsigned char* head, std::size_t size); // the file's signature
};

// The formats, by extension. defaultType is the type written when the user asks for none (see ImageFile.h).
const FileFormat kFormats[] = {
    {"PNG",
     {"png", ""},
     true,
     bit(PixelType::U8) | bit(PixelType::U16),
     [](PixelType in) { return in == PixelType::U16 ? PixelType::U16 : PixelType::U8; },
     pngCodec,
     codec::PngCodec::matches},
    {"JPEG",
     {"jpg", "jpeg"},
     false,
     bit(PixelType::U8),
     [](PixelType) { return PixelType::U8; },
     jpegCodec,
     codec::JpegCodec::matches},
    {"OpenEXR",
     {"exr", ""},
     true,
     bit(PixelType::F16) | bit(PixelType::F32),
     [](PixelType in) { return in == PixelType::F32 ? PixelType::F32 : PixelType::F16; },
     exrCodec,
     codec::ExrCodec::matches},
    {"Radiance HDR",
     {"hdr", ""},
     false,
     bit(PixelType::F32),
     [](PixelType) { return PixelType::F32; },
     hdrCodec,
     codec::OiioCodec::matchesRadiance},
    {"TIFF",
     {"tif", "tiff"},
     true,
     kAllTypes,
     [](PixelType in) { return in; },
     tiffCodec,
     codec::TiffCodec::matches},
};

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    if (!ext.empty() && ext.front() == '.') {
        ext.erase(0, 1);
    }
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

const FileFormat* formatOf(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext.empty()) {
        return nullptr;
    }
    for (const FileFormat& f : kFormats) {
        if (ext == f.extensions[0] || ext == f.extensions[1]) {
            return &f;
        }
    }
    return nullptr;
}

std::string extensionList() {
    std::string list;
    for (const FileFormat& f : kFormats) {
        for (std::string_view e : f.extensions) {
            if (!e.empty()) {
                list += (list.empty() ? "." : ", .") + std::string(e);
            }
        }
    }
    return list;
}

// The format a file's first bytes say it is: the extension's when they agree (or say nothing), else the
// one they name, so that a JPEG saved as .png is still read, as OpenImageIO read it before.
const FileFormat& detectFormat(const FileFormat& byExtension, const unsigned char* head, std::size_t size) {
    if (byExtension.matches(head, size)) {
        return byExtension;
    }
    for (const FileFormat& f : kFormats) {
        if (f.matches(head, size)) {
            return f;
        }
    }
    return byExtension;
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
    return true;
}

std::string errnoText(int err) {
    return std::error_code(err, std::generic_category()).message();
}

// The whole file, read once: the codecs decode from memory.
bool readWholeFile(const std::string& path, std::vector<unsigned char>& bytes, Diagnostics& diags) {
    // O_NONBLOCK: opening a named pipe without a writer would otherwise wait forever; it is refused below.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        diags.error("PPI001", at(path), "cannot open image '" + path + "' for reading: " + errnoText(errno));
        return false;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        diags.error("PPI001", at(path),
                    S_ISDIR(st.st_mode) ? "'" + path + "' is a folder, not an image file"
                                        : "'" + path + "' is not a regular file (a pipe, socket or device)");
        ::close(fd);
        return false;
    }
    const std::size_t expected = st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
    bool ok = true;
    try {
        // The size is a hint: a file that grows or shrinks meanwhile is read to its actual end. One byte more
        // than expected lets the read that finds the end fit without growing the buffer.
        bytes.resize(expected > 0 ? expected + 1 : std::size_t{1} << 16);
        std::size_t used = 0;
        while (true) {
            if (used == bytes.size()) {
                bytes.resize(bytes.size() * 2);
            }
            const ssize_t n = ::read(fd, bytes.data() + used, bytes.size() - used);
            if (n < 0 && errno == EINTR) {
                continue;
            }
            if (n < 0) {
                diags.error("PPI001", at(path), "cannot read image '" + path + "': " + errnoText(errno));
                ok = false;
                break;
            }
            if (n == 0) {
                break;
            }
            used += static_cast<std::size_t>(n);
        }
        bytes.resize(used);
    } catch (const std::bad_alloc&) {
        diags.error("PPI001", at(path), "not enough memory to read image '" + path + "'");
        ok = false;
    }
    ::close(fd);
    return ok;
}

} // namespace

std::optional<Image> readImage(const std::string& path, Diagnostics& diags, const ReadOptions& options) {
    const FileFormat* byExtension = formatOf(path);
    if (byExtension == nullptr) {
        diags.error("PPI005", at(path),
                    "cannot read '" + path + "': unsupported file extension '" +
                        fs::path(path).extension().string() + "' (ppfx reads " + extensionList() + ")");
        return std::nullopt;
    }
    if (!readableFile(path, diags)) {
        return std::nullopt;
    }
    codec::InputFile in;
    in.path = path;
    if (!readWholeFile(path, in.bytes, diags)) {
        return std::nullopt;
    }
    const FileFormat& format = detectFormat(*byExtension, in.bytes.data(), in.bytes.size());
    try {
        return format.codec().read(in, diags, options);
    } catch (const std::bad_alloc&) {
        diags.error("PPI001", at(path), "not enough memory to read image '" + path + "'");
    } catch (const std::exception& e) {
        codec::reportCorrupt(diags, path, e.what());
    }
    return std::nullopt;
}

bool isSupportedExtension(const std::string& path) {
    return formatOf(path) != nullptr;
}

PixelType defaultOutputType(const std::string& path, PixelType inputType) {
    const FileFormat* f = formatOf(path);
    return f != nullptr ? f->defaultType(inputType) : inputType;
}

bool fileSupportsType(const std::string& path, PixelType type) {
    const FileFormat* f = formatOf(path);
    return f != nullptr && (f->types & bit(type)) != 0;
}

Encoding fileEncoding(PixelType type) {
    return isFloat(type) ? Encoding::Linear : Encoding::Srgb;
}

bool fileSupportsAlpha(const std::string& path) {
    const FileFormat* f = formatOf(path);
    return f != nullptr && f->alpha;
}

namespace {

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
    const FileFormat* format = formatOf(path);
    if (format == nullptr) {
        diags.error("PPI005", at(path),
                    "cannot write '" + path + "': unsupported file extension '" +
                        fs::path(path).extension().string() + "' (ppfx writes " + extensionList() + ")");
        return false;
    }
    const PixelType fileType = options.type.value_or(format->defaultType(img.type));
    if ((format->types & bit(fileType)) == 0) {
        diags.error("PPI005", at(path),
                    std::string("cannot write '") + path + "': " + format->displayName +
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

    // Declared before the file so that the descriptor is closed before the temporary is removed.
    TemporaryFile temp(temporaryPath(target));
    codec::OutputFile out;
    if (!out.create(temp.path().string())) {
        diags.error("PPI004", at(path),
                    "cannot write '" + path + "': cannot create a file in '" + folder.string() + "' (" +
                        out.error() + ")");
        return false;
    }
    const std::string tempName = temp.path().string();
    const codec::WriteJob job{img, fileType, path, tempName, options};
    bool written = false;
    try {
        written = format->codec().write(job, out, diags);
    } catch (const std::bad_alloc&) {
        codec::reportWriteFailure(diags, path, "not enough memory to encode the image");
    } catch (const std::exception& e) {
        codec::reportWriteFailure(diags, path, e.what());
    }
    if (!written) {
        return false;
    }
    // A full disk may show only when the last buffer is flushed or the file closed.
    if (!out.close()) {
        codec::reportWriteFailure(diags, path, out.error());
        return false;
    }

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
