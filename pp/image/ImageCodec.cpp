#include "image/ImageCodec.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <new>
#include <system_error>
#include <unistd.h>

namespace ppfx::image::codec {

namespace {

// Big enough that a 4K row of any type is one write, small enough to stay in cache.
constexpr std::size_t kBufferCapacity = std::size_t{1} << 18;

std::string errnoMessage(int err) {
    return std::error_code(err, std::generic_category()).message();
}

} // namespace

OutputFile::~OutputFile() {
    if (fd_ >= 0) {
        ::close(fd_);
    }
}

bool OutputFile::create(const std::string& path) {
    // O_EXCL: the temporary's name is ours alone; never write through something already there.
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        error_ = errnoMessage(errno);
        return false;
    }
    buffer_.reserve(kBufferCapacity);
    return true;
}

void OutputFile::fail(const std::string& reason) {
    if (error_.empty()) {
        error_ = reason.empty() ? std::string("unknown error") : reason;
    }
}

bool OutputFile::writeAt(const unsigned char* data, std::size_t size, std::uint64_t offset) {
    while (size > 0) {
        const ssize_t n = ::pwrite(fd_, data, size, static_cast<off_t>(offset));
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            fail(errnoMessage(errno));
            return false;
        }
        if (n == 0) {
            fail("the file system accepted no more bytes");
            return false;
        }
        data += n;
        size -= static_cast<std::size_t>(n);
        offset += static_cast<std::uint64_t>(n);
    }
    return true;
}

bool OutputFile::flush() {
    if (failed() || fd_ < 0) {
        return false;
    }
    const bool ok = buffer_.empty() || writeAt(buffer_.data(), buffer_.size(), bufferStart_);
    buffer_.clear();
    return ok;
}

bool OutputFile::write(const void* data, std::size_t size) {
    if (failed() || fd_ < 0) {
        return false;
    }
    const auto* bytes = static_cast<const unsigned char*>(data);
    // The buffer holds one contiguous run; a seek elsewhere, or a piece that does not fit, flushes it first.
    if (!buffer_.empty() &&
        (position_ != bufferStart_ + buffer_.size() || buffer_.size() + size > kBufferCapacity)) {
        if (!flush()) {
            return false;
        }
    }
    if (size >= kBufferCapacity) {
        if (!writeAt(bytes, size, position_)) {
            return false;
        }
    } else {
        if (buffer_.empty()) {
            bufferStart_ = position_;
        }
        buffer_.insert(buffer_.end(), bytes, bytes + size);
    }
    position_ += size;
    size_ = std::max(size_, position_);
    return true;
}

std::size_t OutputFile::read(void* data, std::size_t size) {
    if (!flush()) {
        return 0;
    }
    std::size_t done = 0;
    auto* bytes = static_cast<unsigned char*>(data);
    while (done < size) {
        const ssize_t n = ::pread(fd_, bytes + done, size - done, static_cast<off_t>(position_ + done));
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    position_ += done;
    return done;
}

bool OutputFile::close() {
    if (fd_ < 0) {
        return false;
    }
    flush();
    // close() can report a delayed write error (NFS, quotas); it counts as much as a failed write.
    if (::close(fd_) != 0 && errno != EINTR) {
        fail(errnoMessage(errno));
    }
    fd_ = -1;
    return !failed();
}

SourceLocation at(const std::string& path) {
    return SourceLocation{path, 0, 0};
}

void reportCorrupt(Diagnostics& diags, const std::string& path, const std::string& detail) {
    diags.error("PPI002", at(path), "cannot decode image '" + path + "': " + detail);
}

void reportWriteFailure(Diagnostics& diags, const std::string& path, const std::string& detail) {
    diags.error("PPI004", at(path), "cannot write '" + path + "': " + detail);
}

std::uint64_t maxImageBytes(const ReadOptions& options) {
    return options.maxImageBytes > 0 ? options.maxImageBytes : kDefaultMaxImageBytes;
}

std::optional<Image> allocateForRead(const std::string& path, const ReadLayout& layout,
                                     const ReadOptions& options, Diagnostics& diags) {
    const std::string size = std::to_string(layout.width) + "x" + std::to_string(layout.height);
    if (layout.width <= 0 || layout.height <= 0) {
        diags.error("PPI003", at(path), "image '" + path + "' has an unsupported size " + size);
        return std::nullopt;
    }
    const int total = static_cast<int>(layout.channelNames.size());
    if (total <= 0) {
        diags.error("PPI003", at(path), "image '" + path + "' has no channels");
        return std::nullopt;
    }
    const int keep = std::min(layout.keep >= 0 ? layout.keep : total, 4);
    if (keep < total) {
        std::string kept;
        std::string dropped;
        for (int c = 0; c < total; ++c) {
            std::string& list = c < keep ? kept : dropped;
            list += (list.empty() ? "" : ", ") + layout.channelNames[c];
        }
        diags.warning("PPI006", at(path),
                      "image '" + path + "' has " + std::to_string(total) + " channels; only " +
                          std::to_string(keep) + " are used (" + kept + "; dropped: " + dropped + ")");
    }
    // A corrupt header can claim any size; refuse what cannot be addressed instead of wrapping around.
    const auto w = static_cast<std::uint64_t>(layout.width);
    const auto h = static_cast<std::uint64_t>(layout.height);
    const std::uint64_t limit = maxImageBytes(options);
    if (layout.width > INT_MAX || layout.height > INT_MAX || w > limit / h ||
        w * h > limit / (static_cast<std::uint64_t>(keep) * bytesPerChannel(layout.type))) {
        diags.error("PPI003", at(path), "image '" + path + "' is too large (" + size + ")");
        return std::nullopt;
    }
    const bool floatType = isFloat(layout.type);
    const Encoding encoding = (floatType != options.invertEncodingGuess) ? Encoding::Linear : Encoding::Srgb;
    try {
        // Not zero-filled: the decoder writes every byte or fails, and until it writes a page that page
        // costs no memory, so a header that claims far more pixels than its file holds costs little.
        return Image::allocateForOverwrite(static_cast<int>(layout.width), static_cast<int>(layout.height),
                                           keep, layout.type, encoding);
    } catch (const std::bad_alloc&) {
        diags.error("PPI001", at(path), "not enough memory to read image '" + path + "' (" + size + ")");
        return std::nullopt;
    }
}

namespace {

template <typename T>
T loadAs(const std::byte* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

float loadValue(PixelType t, const std::byte* p) {
    switch (t) {
    case PixelType::U8:
        return static_cast<float>(loadAs<std::uint8_t>(p)) / 255.0f;
    case PixelType::U16:
        return static_cast<float>(loadAs<std::uint16_t>(p)) / 65535.0f;
    case PixelType::F16:
        return halfToFloat(loadAs<std::uint16_t>(p));
    case PixelType::F32:
        return loadAs<float>(p);
    }
    return 0.0f;
}

template <typename T>
T unorm(float v, float scale) {
    if (std::isnan(v)) {
        return 0;
    }
    return static_cast<T>(std::lround(std::clamp(v, 0.0f, 1.0f) * scale));
}

void storeValue(PixelType t, std::byte* p, float v) {
    switch (t) {
    case PixelType::U8: {
        const auto u = unorm<std::uint8_t>(v, 255.0f);
        std::memcpy(p, &u, 1);
        break;
    }
    case PixelType::U16: {
        const auto u = unorm<std::uint16_t>(v, 65535.0f);
        std::memcpy(p, &u, 2);
        break;
    }
    case PixelType::F16: {
        const std::uint16_t h = floatToHalf(v);
        std::memcpy(p, &h, 2);
        break;
    }
    case PixelType::F32:
        std::memcpy(p, &v, 4);
        break;
    }
}

} // namespace

const Image& convertedTo(const Image& img, PixelType type, Image& storage) {
    if (img.type == type) {
        return img;
    }
    storage = Image::allocate(img.width, img.height, img.channels, type, img.encoding);
    const std::size_t count = static_cast<std::size_t>(img.width) * img.height * img.channels;
    const std::size_t inSize = bytesPerChannel(img.type);
    const std::size_t outSize = bytesPerChannel(type);
    const std::byte* src = img.pixels.data();
    std::byte* dst = storage.pixels.data();
    if (img.type == PixelType::F32) {
        for (std::size_t i = 0; i < count; ++i) {
            storeValue(type, dst + i * outSize, loadAs<float>(src + i * 4));
        }
        return storage;
    }
    // 8- and 16-bit sources (U8, U16, half) have at most 65536 codes: converting each code once into a table
    // and looking samples up is several times faster than converting every sample of a large image (a 4K U8
    // image to half took 0.5 s sample by sample).
    const std::size_t codes = std::size_t{1} << (8 * inSize);
    if (count < codes) {
        for (std::size_t i = 0; i < count; ++i) {
            storeValue(type, dst + i * outSize, loadValue(img.type, src + i * inSize));
        }
        return storage;
    }
    std::vector<std::byte> table(codes * outSize);
    for (std::size_t code = 0; code < codes; ++code) {
        std::byte in[2];
        if (inSize == 1) {
            in[0] = static_cast<std::byte>(code);
        } else {
            const auto c16 = static_cast<std::uint16_t>(code);
            std::memcpy(in, &c16, 2);
        }
        storeValue(type, table.data() + code * outSize, loadValue(img.type, in));
    }
    for (std::size_t i = 0; i < count; ++i) {
        std::size_t code = 0;
        if (inSize == 1) {
            code = std::to_integer<std::size_t>(src[i]);
        } else {
            std::uint16_t c16 = 0;
            std::memcpy(&c16, src + i * 2, 2);
            code = c16;
        }
        std::memcpy(dst + i * outSize, table.data() + code * outSize, outSize);
    }
    return storage;
}

void copyRowChannels(const Image& img, int y, int keep, std::byte* dst) {
    const std::size_t bpc = bytesPerChannel(img.type);
    const std::size_t inPixel = bpc * img.channels;
    const std::size_t outPixel = bpc * keep;
    const std::byte* src = rowOf(img, y);
    for (int x = 0; x < img.width; ++x) {
        std::memcpy(dst + x * outPixel, src + x * inPixel, outPixel);
    }
}

} // namespace ppfx::image::codec
