// Helpers of the codec tests (PngCodecTest.cpp, JpegCodecTest.cpp, ExrCodecTest.cpp, TiffCodecTest.cpp):
// patterns that differ per position and channel, round trips through the public API (image/ImageFile.h),
// truncated copies of good files, and writes that fail half-way under a file size limit.
#pragma once

#include "TestSupport.h"
#include "image/Image.h"
#include "image/ImageFile.h"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <optional>
#include <string>
#include <sys/resource.h>
#include <vector>

namespace ppfx::codectest {

namespace fs = std::filesystem;
using image::Encoding;
using image::Image;
using image::PixelType;

// Integer values are exact in the type; float values span -2..8 in steps exact in half.
inline float pattern(int x, int y, int c, PixelType type) {
    switch (type) {
    case PixelType::U8:
        return static_cast<float>((x * 37 + y * 91 + c * 53 + 11) % 256) / 255.0f;
    case PixelType::U16:
        return static_cast<float>((x * 4099 + y * 7919 + c * 12345 + 7) % 65536) / 65535.0f;
    case PixelType::F16:
    case PixelType::F32:
        break;
    }
    return -2.0f + 0.25f * static_cast<float>((x * 7 + y * 13 + c * 5) % 41);
}

inline Image makePattern(int w, int h, int channels, PixelType type) {
    Image img = Image::allocate(w, h, channels, type, image::fileEncoding(type));
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                img.store(x, y, c, pattern(x, y, c, type));
            }
        }
    }
    return img;
}

inline std::string describe(const Diagnostics& d) {
    return formatDiagnostics(d);
}

inline std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

inline Image writeAndRead(const Image& img, const fs::path& path, const image::WriteOptions& options = {}) {
    Diagnostics diags;
    EXPECT_TRUE(image::writeImageAtomic(img, path.string(), diags, options)) << describe(diags);
    EXPECT_TRUE(diags.empty()) << describe(diags);
    std::optional<Image> back = image::readImage(path.string(), diags);
    EXPECT_TRUE(back.has_value()) << describe(diags);
    EXPECT_FALSE(diags.hasErrors()) << describe(diags);
    return back.value_or(Image{});
}

// Every value of back against the pattern of `type`.
inline void expectPattern(const Image& back, int w, int h, int channels, PixelType type,
                          float tolerance = 0.0f) {
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    ASSERT_EQ(back.channels, channels);
    ASSERT_EQ(back.pixels.size(), back.byteSize());
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                ASSERT_NEAR(back.sample(x, y, c), pattern(x, y, c, type), tolerance)
                    << "at x=" << x << " y=" << y << " c=" << c;
            }
        }
    }
}

// Same size, channels and values (as floats) within tolerance.
inline void expectSameValues(const Image& back, const Image& ref, float tolerance = 0.0f) {
    ASSERT_EQ(back.width, ref.width);
    ASSERT_EQ(back.height, ref.height);
    ASSERT_EQ(back.channels, ref.channels);
    for (int y = 0; y < ref.height; ++y) {
        for (int x = 0; x < ref.width; ++x) {
            for (int c = 0; c < ref.channels; ++c) {
                ASSERT_NEAR(back.sample(x, y, c), ref.sample(x, y, c), tolerance)
                    << "at x=" << x << " y=" << y << " c=" << c;
            }
        }
    }
}

// Reads copies of a good file cut at many lengths (nothing, the signature, inside the header, inside the
// pixel data, one byte short): each must be refused with PPI002 naming the file, and never crash.
inline void expectTruncationsRefused(const fs::path& good, const fs::path& dir) {
    const std::string bytes = bytesOf(good);
    ASSERT_GT(bytes.size(), 64u);
    std::vector<std::size_t> cuts = {0,
                                     1,
                                     3,
                                     4,
                                     8,
                                     16,
                                     33,
                                     64,
                                     bytes.size() / 4,
                                     bytes.size() / 2,
                                     bytes.size() * 3 / 4,
                                     bytes.size() - 16,
                                     bytes.size() - 1};
    for (std::size_t cut : cuts) {
        const fs::path path = dir / ("cut" + std::to_string(cut) + good.extension().string());
        test::writeFile(path, bytes.substr(0, cut));
        Diagnostics diags;
        const std::optional<Image> img = image::readImage(path.string(), diags);
        EXPECT_FALSE(img) << "cut at " << cut << " of " << bytes.size();
        EXPECT_TRUE(diags.has("PPI002")) << "cut at " << cut << ": " << describe(diags);
        ASSERT_FALSE(diags.all().empty());
        EXPECT_NE(diags.all().front().message.find(path.string()), std::string::npos) << describe(diags);
    }
}

// Flips bytes in the middle of a good file: refused with PPI002, or (where the format has no checksum over
// those bytes) read as some image of the same size; never a crash.
inline void expectCorruptionSurvived(const fs::path& good, const fs::path& dir, bool mustFail) {
    std::string bytes = bytesOf(good);
    for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 24 && i < bytes.size(); ++i) {
        bytes[i] = static_cast<char>(~bytes[i]);
    }
    const fs::path path = dir / ("corrupt" + good.extension().string());
    test::writeFile(path, bytes);
    Diagnostics diags;
    const std::optional<Image> img = image::readImage(path.string(), diags);
    if (mustFail || !img) {
        EXPECT_FALSE(img);
        EXPECT_TRUE(diags.has("PPI002")) << describe(diags);
    }
}

// Runs a write with the process's file size limit at `limit` bytes, so that the encoder's writes fail
// half-way (EFBIG) even for root; SIGXFSZ is ignored meanwhile.
inline bool writeUnderSizeLimit(const Image& img, const fs::path& path, Diagnostics& diags, rlim_t limit,
                                const image::WriteOptions& options = {}) {
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit low = old;
    low.rlim_cur = limit;
    setrlimit(RLIMIT_FSIZE, &low);
    const bool ok = image::writeImageAtomic(img, path.string(), diags, options);
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    return ok;
}

// A write that fails half-way: PPI004, the old file untouched, no temporary left.
inline void expectFailedWriteLeavesNothing(const Image& img, const std::string& name, const fs::path& dir,
                                           const image::WriteOptions& options = {}) {
    const fs::path target = dir / name;
    test::writeFile(target, "OLD CONTENT");
    Diagnostics diags;
    EXPECT_FALSE(writeUnderSizeLimit(img, target, diags, 300, options)) << name;
    EXPECT_TRUE(diags.has("PPI004")) << name << ": " << describe(diags);
    EXPECT_EQ(bytesOf(target), "OLD CONTENT") << name;
    EXPECT_EQ(entries(dir), std::vector<std::string>{name}) << name << ": temporary file left behind";
    fs::remove(target);
}

// An output that cannot even be created: PPI004 and nothing written (/proc refuses new files even for root).
inline void expectUncreatableOutputIsPPI004(const Image& img, const std::string& extension) {
    Diagnostics diags;
    const std::string path = "/proc/self/out" + extension;
    EXPECT_FALSE(image::writeImageAtomic(img, path, diags));
    EXPECT_TRUE(diags.has("PPI004")) << describe(diags);
    EXPECT_FALSE(fs::exists(path));
}

// Noise: incompressible, so its files are large enough to fail under a small size limit.
inline Image noise(int w, int h, int channels, PixelType type) {
    Image img = Image::allocate(w, h, channels, type, image::fileEncoding(type));
    std::uint32_t state = 12345;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                state = state * 1664525u + 1013904223u;
                img.store(x, y, c, static_cast<float>(state >> 8) / static_cast<float>(1u << 24));
            }
        }
    }
    return img;
}

} // namespace ppfx::codectest
