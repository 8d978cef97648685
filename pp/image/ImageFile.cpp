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
#include <charconv>
#include <csignal>
#include <cstdint>
#include <cstdio>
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

const FileFormat* formatOrError(const std::string& path, Diagnostics& diags) {
    const FileFormat* f = formatOf(path);
    if (f == nullptr) {
        diags.error("PPI005", at(path),
                    "cannot read '" + path + "': unsupported file extension '" +
                        fs::path(path).extension().string() + "' (ppfx reads " + extensionList() + ")");
    }
    return f;
}

std::optional<Image> decode(const FileFormat& byExtension, const codec::InputFile& in, Diagnostics& diags,
                            const ReadOptions& options) {
    const FileFormat& format = detectFormat(byExtension, in.bytes.data(), in.bytes.size());
    try {
        return format.codec().read(in, diags, options);
    } catch (const std::bad_alloc&) {
        diags.error("PPI001", at(in.path), "not enough memory to read image '" + in.path + "'");
    } catch (const std::exception& e) {
        codec::reportCorrupt(diags, in.path, e.what());
    }
    return std::nullopt;
}

} // namespace

std::optional<Image> readImage(const std::string& path, Diagnostics& diags, const ReadOptions& options) {
    const FileFormat* byExtension = formatOrError(path, diags);
    if (byExtension == nullptr || !readableFile(path, diags)) {
        return std::nullopt;
    }
    codec::InputFile in;
    in.path = path;
    if (!readWholeFile(path, in.bytes, diags)) {
        return std::nullopt;
    }
    return decode(*byExtension, in, diags, options);
}

std::optional<Image> decodeImage(const std::string& path, std::vector<unsigned char> bytes,
                                 Diagnostics& diags, const ReadOptions& options) {
    const FileFormat* byExtension = formatOrError(path, diags);
    if (byExtension == nullptr) {
        return std::nullopt;
    }
    codec::InputFile in;
    in.path = path;
    in.bytes = std::move(bytes);
    return decode(*byExtension, in, diags, options);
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

// Where this process's PIDs mean something: the host and, within it, the PID namespace (containers), as 8 hex
// digits of a hash. A folder shared by machines over the network, or by containers with PID namespaces of
// their own, holds temporaries of several scopes, and only those of this scope can be asked whether their
// writer still runs. Computed once: neither changes while the process runs.
const std::string& pidScope() {
    static const std::string scope = [] {
        char host[256] = {};
        ::gethostname(host, sizeof host - 1);
        char ns[64] = {}; // "pid:[4026531836]"; left empty without /proc, the host alone then
        (void)!::readlink("/proc/self/ns/pid", ns, sizeof ns - 1);
        std::uint32_t h = 2166136261u; // FNV-1a
        for (const char* part : {static_cast<const char*>(host), "/", static_cast<const char*>(ns)}) {
            for (const char* c = part; *c != '\0'; ++c) {
                h = (h ^ static_cast<unsigned char>(*c)) * 16777619u;
            }
        }
        char text[9];
        std::snprintf(text, sizeof text, "%08x", h);
        return std::string(text);
    }();
    return scope;
}

constexpr std::string_view kTempMarker = ".ppfx-tmp-";

fs::path temporaryPath(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    return temporaryName(target.string(), ::getpid(), counter.fetch_add(1));
}

// The PID of the writer of a temporary of this scope; nullopt for any other name.
std::optional<pid_t> temporaryOwner(const std::string& name) {
    const std::size_t marker = name.rfind(kTempMarker);
    if (name.empty() || name[0] != '.' || marker == std::string::npos) {
        return std::nullopt;
    }
    const std::string_view rest = std::string_view(name).substr(marker + kTempMarker.size());
    const std::string& scope = pidScope();
    if (rest.substr(0, scope.size()) != scope || rest.size() <= scope.size() || rest[scope.size()] != '-') {
        return std::nullopt;
    }
    const char* p = rest.data() + scope.size() + 1;
    const char* end = rest.data() + rest.size();
    pid_t pid = 0; // a number beyond pid_t's range is out_of_range, not a wrapped PID
    unsigned counter = 0;
    const auto [afterPid, pidError] = std::from_chars(p, end, pid);
    if (pidError != std::errc() || pid <= 0 || afterPid == end || *afterPid != '-') {
        return std::nullopt;
    }
    const auto [afterCounter, counterError] = std::from_chars(afterPid + 1, end, counter);
    if (counterError != std::errc() || (afterCounter != end && *afterCounter != '.')) {
        return std::nullopt;
    }
    return pid;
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

std::string temporaryName(const std::string& target, long pid, unsigned serial) {
    const fs::path t(target);
    // The target's extension stays last so that anything that looks at the name sees the right format.
    const std::string name = "." + t.filename().string() + std::string(kTempMarker) + pidScope() + "-" +
                             std::to_string(pid) + "-" + std::to_string(serial) + t.extension().string();
    return (t.parent_path() / name).string();
}

std::size_t removeStaleTemporaries(const std::string& folder) {
    std::vector<fs::path> stale;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::optional<pid_t> pid = temporaryOwner(it->path().filename().string());
        if (!pid || *pid == ::getpid()) {
            continue;
        }
        // Only ESRCH says the writer is gone; EPERM is a live process of another user. A PID reused since the
        // writer died keeps its temporary, which is harmless: it never counts as an output.
        if (::kill(*pid, 0) == 0 || errno != ESRCH) {
            continue;
        }
        std::error_code sc;
        if (it->symlink_status(sc).type() == fs::file_type::regular) {
            stale.push_back(it->path());
        }
    }
    std::size_t removed = 0;
    for (const fs::path& p : stale) {
        std::error_code rc;
        // Two batches starting together may both find it; the one that loses the race sees it gone.
        if (fs::remove(p, rc)) {
            ++removed;
        }
    }
    return removed;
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
