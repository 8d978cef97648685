// The image module: half conversion, Image sample/store, and reading and writing every supported file format.
// Expected pixel values come from formulas evaluated at given positions, not from a second read, and
// orientation and tiled reading are checked against files written and read with OpenImageIO directly.
#include "image/ImageFile.h"

#include "CodecTestSupport.h"
#include "TestSupport.h"
#include "image/Image.h"

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::image;

// ---------------------------------------------------------------------------------------------------------------
// Half floats

std::uint32_t bitsOf(float f) {
    return std::bit_cast<std::uint32_t>(f);
}

TEST(HalfTest, KnownPatternsToFloat) {
    EXPECT_EQ(halfToFloat(0x0000), 0.0f);
    EXPECT_TRUE(std::signbit(halfToFloat(0x8000)));
    EXPECT_EQ(halfToFloat(0x8000), 0.0f);
    EXPECT_EQ(halfToFloat(0x3C00), 1.0f);
    EXPECT_EQ(halfToFloat(0xBC00), -1.0f);
    EXPECT_EQ(halfToFloat(0xC000), -2.0f);
    EXPECT_EQ(halfToFloat(0x3800), 0.5f);
    EXPECT_EQ(halfToFloat(0x3C01), 1.0f + 0x1p-10f);
    EXPECT_EQ(halfToFloat(0x7BFF), 65504.0f);
    EXPECT_EQ(halfToFloat(0xFBFF), -65504.0f);
    EXPECT_EQ(halfToFloat(0x0400), 0x1p-14f);        // smallest normal
    EXPECT_EQ(halfToFloat(0x0001), 0x1p-24f);        // smallest denormal
    EXPECT_EQ(halfToFloat(0x03FF), 1023 * 0x1p-24f); // largest denormal
    EXPECT_EQ(halfToFloat(0x8001), -0x1p-24f);
    EXPECT_EQ(halfToFloat(0x3555), 0x1.554p-2f); // nearest half to 1/3
    EXPECT_EQ(halfToFloat(0x7C00), std::numeric_limits<float>::infinity());
    EXPECT_EQ(halfToFloat(0xFC00), -std::numeric_limits<float>::infinity());
    EXPECT_TRUE(std::isnan(halfToFloat(0x7E00)));
    EXPECT_TRUE(std::isnan(halfToFloat(0x7C01)));
    EXPECT_TRUE(std::isnan(halfToFloat(0xFE00)));
}

TEST(HalfTest, KnownValuesToHalf) {
    EXPECT_EQ(floatToHalf(0.0f), 0x0000);
    EXPECT_EQ(floatToHalf(-0.0f), 0x8000);
    EXPECT_EQ(floatToHalf(1.0f), 0x3C00);
    EXPECT_EQ(floatToHalf(-2.0f), 0xC000);
    EXPECT_EQ(floatToHalf(65504.0f), 0x7BFF);
    EXPECT_EQ(floatToHalf(0x1p-14f), 0x0400);
    EXPECT_EQ(floatToHalf(0x1p-24f), 0x0001);
    EXPECT_EQ(floatToHalf(1.0f / 3.0f), 0x3555);
    EXPECT_EQ(floatToHalf(std::numeric_limits<float>::infinity()), 0x7C00);
    EXPECT_EQ(floatToHalf(-std::numeric_limits<float>::infinity()), 0xFC00);
}

TEST(HalfTest, OverflowGoesToInfinity) {
    EXPECT_EQ(floatToHalf(65519.0f), 0x7BFF);
    EXPECT_EQ(floatToHalf(std::nextafter(65520.0f, 0.0f)), 0x7BFF);
    EXPECT_EQ(floatToHalf(65520.0f), 0x7C00); // the tie rounds to the even neighbour, 65536 = Inf
    EXPECT_EQ(floatToHalf(-65520.0f), 0xFC00);
    EXPECT_EQ(floatToHalf(1e10f), 0x7C00);
    EXPECT_EQ(floatToHalf(std::numeric_limits<float>::max()), 0x7C00);
}

TEST(HalfTest, RoundsToNearestEven) {
    // 1 + 2^-11 lies halfway between 0x3C00 and 0x3C01: the even mantissa wins.
    EXPECT_EQ(floatToHalf(1.0f + 0x1p-11f), 0x3C00);
    // 1 + 3 * 2^-11 lies halfway between 0x3C01 and 0x3C02.
    EXPECT_EQ(floatToHalf(1.0f + 3 * 0x1p-11f), 0x3C02);
    // Just above and below a tie go to the nearer neighbour.
    EXPECT_EQ(floatToHalf(1.0f + 0x1p-11f + 0x1p-20f), 0x3C01);
    EXPECT_EQ(floatToHalf(1.0f + 3 * 0x1p-11f - 0x1p-20f), 0x3C01);
    // A carry out of the mantissa moves to the next exponent: 2 - 2^-12 rounds up to 2.
    EXPECT_EQ(floatToHalf(2.0f - 0x1p-12f), 0x4000);
    EXPECT_EQ(floatToHalf(-(1.0f + 3 * 0x1p-11f)), 0xBC02);
}

TEST(HalfTest, Denormals) {
    EXPECT_EQ(floatToHalf(0x1p-25f), 0x0000); // tie between 0 and the smallest denormal
    EXPECT_EQ(floatToHalf(std::nextafter(0x1p-25f, 1.0f)), 0x0001);
    EXPECT_EQ(floatToHalf(3 * 0x1p-25f), 0x0002); // tie between 1 and 2 ulps
    EXPECT_EQ(floatToHalf(5 * 0x1p-25f), 0x0002); // tie between 2 and 3 ulps
    EXPECT_EQ(floatToHalf(0x1p-26f), 0x0000);
    EXPECT_EQ(floatToHalf(-0x1p-24f), 0x8001);
    EXPECT_EQ(floatToHalf(-0x1p-26f), 0x8000);
    EXPECT_EQ(floatToHalf(1e-40f), 0x0000); // a float denormal
    EXPECT_EQ(floatToHalf(100 * 0x1p-24f), 100);
    // Halfway between the largest denormal (odd) and the smallest normal: rounds up into the normal range.
    EXPECT_EQ(floatToHalf(1023.5f * 0x1p-24f), 0x0400);
    EXPECT_EQ(floatToHalf(1022.5f * 0x1p-24f), 0x03FE);
}

TEST(HalfTest, NanStaysNan) {
    const auto isHalfNan = [](std::uint16_t h) { return (h & 0x7C00) == 0x7C00 && (h & 0x03FF) != 0; };
    EXPECT_TRUE(isHalfNan(floatToHalf(std::numeric_limits<float>::quiet_NaN())));
    // A signalling NaN whose payload sits only in the bits that are cut off must not become Inf.
    EXPECT_TRUE(isHalfNan(floatToHalf(std::bit_cast<float>(0x7F800001u))));
    EXPECT_TRUE(isHalfNan(floatToHalf(std::bit_cast<float>(0xFF800001u))));
    EXPECT_EQ(floatToHalf(std::bit_cast<float>(0xFFC00000u)) & 0x8000, 0x8000);
}

TEST(HalfTest, EveryHalfRoundTrips) {
    for (std::uint32_t h = 0; h <= 0xFFFF; ++h) {
        const float f = halfToFloat(static_cast<std::uint16_t>(h));
        if (std::isnan(f)) {
            EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(f)))) << std::hex << h;
            continue;
        }
        ASSERT_EQ(floatToHalf(f), h) << std::hex << h;
        // Imath's half is the independent reference for the value of every pattern.
        Imath::half ref;
        ref.setBits(static_cast<std::uint16_t>(h));
        ASSERT_EQ(bitsOf(f), bitsOf(static_cast<float>(ref))) << std::hex << h;
    }
}

TEST(HalfTest, MatchesImathOverManyFloats) {
    // A stride through all float patterns (both signs, every exponent) hits normals, denormals, ties and
    // overflow.
    for (std::uint64_t bits = 0; bits <= 0xFFFFFFFFull; bits += 4093) {
        const float f = std::bit_cast<float>(static_cast<std::uint32_t>(bits));
        if (std::isnan(f)) {
            continue;
        }
        const Imath::half ref(f);
        ASSERT_EQ(floatToHalf(f), ref.bits()) << "float bits " << std::hex << bits;
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Image

TEST(ImageTest, TypeProperties) {
    EXPECT_EQ(bytesPerChannel(PixelType::U8), 1u);
    EXPECT_EQ(bytesPerChannel(PixelType::U16), 2u);
    EXPECT_EQ(bytesPerChannel(PixelType::F16), 2u);
    EXPECT_EQ(bytesPerChannel(PixelType::F32), 4u);
    EXPECT_STREQ(pixelTypeName(PixelType::U8), "uint8");
    EXPECT_STREQ(pixelTypeName(PixelType::U16), "uint16");
    EXPECT_STREQ(pixelTypeName(PixelType::F16), "half");
    EXPECT_STREQ(pixelTypeName(PixelType::F32), "float");
    EXPECT_FALSE(isFloat(PixelType::U8));
    EXPECT_FALSE(isFloat(PixelType::U16));
    EXPECT_TRUE(isFloat(PixelType::F16));
    EXPECT_TRUE(isFloat(PixelType::F32));
}

TEST(ImageTest, AllocateSizesAndZeroes) {
    const Image img = Image::allocate(7, 3, 4, PixelType::U16, Encoding::Linear);
    EXPECT_EQ(img.width, 7);
    EXPECT_EQ(img.height, 3);
    EXPECT_EQ(img.channels, 4);
    EXPECT_EQ(img.type, PixelType::U16);
    EXPECT_EQ(img.encoding, Encoding::Linear);
    EXPECT_EQ(img.rowBytes(), 7u * 4 * 2);
    EXPECT_EQ(img.pixels.size(), 7u * 3 * 4 * 2);
    EXPECT_TRUE(
        std::all_of(img.pixels.begin(), img.pixels.end(), [](std::byte b) { return b == std::byte{0}; }));
    EXPECT_FALSE(img.empty());
    EXPECT_TRUE(Image::allocate(0, 5, 3, PixelType::U8, Encoding::Srgb).empty());
    const Image negative = Image::allocate(-4, 5, 3, PixelType::U8, Encoding::Srgb);
    EXPECT_TRUE(negative.empty());
    EXPECT_TRUE(negative.pixels.empty());
}

TEST(ImageTest, StoreAndSampleUnorm) {
    Image img = Image::allocate(2, 2, 3, PixelType::U8, Encoding::Srgb);
    img.store(1, 0, 2, 0.5f); // 127.5 rounds up
    EXPECT_EQ(std::to_integer<int>(img.pixels[(0 * 2 + 1) * 3 + 2]), 128);
    EXPECT_FLOAT_EQ(img.sample(1, 0, 2), 128.0f / 255.0f);
    img.store(0, 1, 0, 1.5f);
    EXPECT_EQ(img.sample(0, 1, 0), 1.0f);
    img.store(0, 1, 1, -0.25f);
    EXPECT_EQ(img.sample(0, 1, 1), 0.0f);
    img.store(1, 1, 0, std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(img.sample(1, 1, 0), 0.0f);
    img.store(1, 1, 1, 100.0f / 255.0f);
    EXPECT_EQ(std::to_integer<int>(img.pixels[(1 * 2 + 1) * 3 + 1]), 100);

    Image wide = Image::allocate(3, 1, 1, PixelType::U16, Encoding::Srgb);
    wide.store(2, 0, 0, 1.0f);
    wide.store(1, 0, 0, 0.25f);
    EXPECT_EQ(wide.sample(2, 0, 0), 1.0f);
    EXPECT_FLOAT_EQ(wide.sample(1, 0, 0), 16384.0f / 65535.0f);
    std::uint16_t raw = 0;
    std::memcpy(&raw, wide.pixels.data() + 2 * 2, 2);
    EXPECT_EQ(raw, 65535);
}

TEST(ImageTest, StoreAndSampleFloat) {
    Image h = Image::allocate(2, 1, 2, PixelType::F16, Encoding::Linear);
    h.store(1, 0, 1, -3.5f);
    h.store(0, 0, 0, 70000.0f);
    EXPECT_EQ(h.sample(1, 0, 1), -3.5f);
    EXPECT_EQ(h.sample(0, 0, 0), std::numeric_limits<float>::infinity());
    std::uint16_t raw = 0;
    std::memcpy(&raw, h.pixels.data() + 3 * 2, 2);
    EXPECT_EQ(raw, floatToHalf(-3.5f));

    Image f = Image::allocate(1, 2, 1, PixelType::F32, Encoding::Linear);
    f.store(0, 1, 0, 1e30f);
    f.store(0, 0, 0, -1e-30f);
    EXPECT_EQ(f.sample(0, 1, 0), 1e30f);
    EXPECT_EQ(f.sample(0, 0, 0), -1e-30f);
}

// ---------------------------------------------------------------------------------------------------------------
// Files

// A pattern that differs per position and channel, so a swapped, flipped or shifted image cannot pass (the
// codec tests' own, CodecTestSupport.h).
using codectest::pattern;

Image makePattern(int w, int h, int channels, PixelType type) {
    Image img = Image::allocate(w, h, channels, type, fileEncoding(type));
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                img.store(x, y, c, pattern(x, y, c, type));
            }
        }
    }
    return img;
}

std::string describe(const Diagnostics& d) {
    return formatDiagnostics(d);
}

std::vector<std::string> folderEntries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Image writeAndRead(const Image& img, const fs::path& path, const WriteOptions& options = {}) {
    Diagnostics diags;
    EXPECT_TRUE(writeImageAtomic(img, path.string(), diags, options)) << describe(diags);
    EXPECT_TRUE(diags.empty()) << describe(diags);
    std::optional<Image> back = readImage(path.string(), diags);
    EXPECT_TRUE(back.has_value()) << describe(diags);
    EXPECT_FALSE(diags.hasErrors()) << describe(diags);
    return back.value_or(Image{});
}

void expectPattern(const Image& back, int w, int h, int channels, PixelType type, float tolerance) {
    ASSERT_EQ(back.type, type);
    codectest::expectPattern(back, w, h, channels, type, tolerance);
}

struct RoundTripCase {
    const char* name;
    const char* extension;
    PixelType type;
    int channels;
    // What reading gives back: ppfx's TIFF writer stores half as 32-bit float (values unchanged).
    std::optional<PixelType> readType = std::nullopt;
};

class ImageFileRoundTrip : public testing::TestWithParam<RoundTripCase> {};

TEST_P(ImageFileRoundTrip, LosslessFormatsKeepEveryValue) {
    const RoundTripCase& p = GetParam();
    const fs::path dir = test::scratchDir(std::string("roundtrip-") + p.name);
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{7, 3}, {1, 1}, {3, 7}}) {
        const fs::path path = dir / ("img" + std::to_string(w) + "x" + std::to_string(h) + p.extension);
        const Image img = makePattern(w, h, p.channels, p.type);
        WriteOptions options;
        options.type = p.type;
        const Image back = writeAndRead(img, path, options);
        const PixelType readType = p.readType.value_or(p.type);
        ASSERT_EQ(back.type, readType);
        ASSERT_EQ(isFloat(readType), isFloat(p.type));
        codectest::expectPattern(back, w, h, p.channels, p.type);
        EXPECT_EQ(back.encoding, fileEncoding(p.type));
    }
    EXPECT_EQ(folderEntries(dir).size(), 3u) << "temporary files left behind";
}

INSTANTIATE_TEST_SUITE_P(ImageFile, ImageFileRoundTrip,
                         testing::Values(RoundTripCase{"png8rgba", ".png", PixelType::U8, 4},
                                         RoundTripCase{"png8rgb", ".png", PixelType::U8, 3},
                                         RoundTripCase{"png8gray", ".png", PixelType::U8, 1},
                                         RoundTripCase{"png8ya", ".png", PixelType::U8, 2},
                                         RoundTripCase{"png16rgb", ".png", PixelType::U16, 3},
                                         RoundTripCase{"png16rgba", ".png", PixelType::U16, 4},
                                         RoundTripCase{"png16gray", ".png", PixelType::U16, 1},
                                         RoundTripCase{"exrhalf", ".exr", PixelType::F16, 4},
                                         RoundTripCase{"exrhalfrgb", ".exr", PixelType::F16, 3},
                                         RoundTripCase{"exrhalfgray", ".exr", PixelType::F16, 1},
                                         RoundTripCase{"exrfloat", ".exr", PixelType::F32, 4},
                                         RoundTripCase{"exrfloatya", ".exr", PixelType::F32, 2},
                                         RoundTripCase{"tiff8", ".tif", PixelType::U8, 4},
                                         RoundTripCase{"tiff8gray", ".tiff", PixelType::U8, 1},
                                         RoundTripCase{"tiff16", ".tif", PixelType::U16, 4},
                                         RoundTripCase{"tiff16rgb", ".tif", PixelType::U16, 3},
                                         RoundTripCase{"tiffhalf", ".tif", PixelType::F16, 4, PixelType::F32},
                                         RoundTripCase{"tifffloat", ".tif", PixelType::F32, 4},
                                         RoundTripCase{"tifffloatgray", ".tif", PixelType::F32, 1}),
                         [](const testing::TestParamInfo<RoundTripCase>& info) {
                             return std::string(info.param.name);
                         });

TEST(ImageFileTest, FloatFormatsKeepExtremeValues) {
    const fs::path dir = test::scratchDir("extremes");
    for (const char* ext : {".exr", ".tif"}) {
        Image img = Image::allocate(3, 2, 3, PixelType::F32, Encoding::Linear);
        img.store(0, 0, 0, 1e20f);
        img.store(1, 0, 1, -3.25f);
        img.store(2, 1, 2, 1e-8f);
        img.store(2, 0, 0, 65504.0f);
        const Image back = writeAndRead(img, dir / (std::string("f32") + ext), WriteOptions{PixelType::F32});
        ASSERT_EQ(back.type, PixelType::F32);
        EXPECT_EQ(back.sample(0, 0, 0), 1e20f) << ext;
        EXPECT_EQ(back.sample(1, 0, 1), -3.25f) << ext;
        EXPECT_EQ(back.sample(2, 1, 2), 1e-8f) << ext;
        EXPECT_EQ(back.sample(2, 0, 0), 65504.0f) << ext;
        EXPECT_EQ(back.sample(1, 1, 1), 0.0f) << ext;
    }
    Image h = Image::allocate(2, 2, 1, PixelType::F16, Encoding::Linear);
    h.store(0, 0, 0, 65504.0f);
    h.store(1, 0, 0, -0x1p-24f);
    h.store(0, 1, 0, std::numeric_limits<float>::infinity());
    h.store(1, 1, 0, std::numeric_limits<float>::quiet_NaN());
    const Image back = writeAndRead(h, dir / "half.exr");
    ASSERT_EQ(back.type, PixelType::F16);
    EXPECT_EQ(back.sample(0, 0, 0), 65504.0f);
    EXPECT_EQ(back.sample(1, 0, 0), -0x1p-24f);
    EXPECT_EQ(back.sample(0, 1, 0), std::numeric_limits<float>::infinity());
    EXPECT_TRUE(std::isnan(back.sample(1, 1, 0)));
}

// JPEG is lossy: a smooth image at quality 95 comes back within a few levels.
Image smoothImage(int w, int h, int channels) {
    Image img = Image::allocate(w, h, channels, PixelType::U8, Encoding::Srgb);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                img.store(x, y, c, (40.0f + x * 6.0f + y * 4.0f + c * 30.0f) / 255.0f);
            }
        }
    }
    return img;
}

TEST(ImageFileTest, JpegRoundTripWithinTolerance) {
    const fs::path dir = test::scratchDir("jpeg");
    for (int channels : {3, 1}) {
        const Image img = smoothImage(17, 9, channels);
        const Image back = writeAndRead(img, dir / ("smooth" + std::to_string(channels) + ".jpg"));
        ASSERT_EQ(back.width, 17);
        ASSERT_EQ(back.height, 9);
        ASSERT_EQ(back.channels, channels);
        ASSERT_EQ(back.type, PixelType::U8);
        EXPECT_EQ(back.encoding, Encoding::Srgb);
        float worst = 0.0f;
        for (int y = 0; y < 9; ++y) {
            for (int x = 0; x < 17; ++x) {
                for (int c = 0; c < channels; ++c) {
                    worst = std::max(worst, std::fabs(back.sample(x, y, c) - img.sample(x, y, c)));
                }
            }
        }
        EXPECT_LT(worst, 6.0f / 255.0f) << channels << " channels";
        EXPECT_NEAR(back.sample(16, 8, 0), img.sample(16, 8, 0), 6.0f / 255.0f);
    }
}

TEST(ImageFileTest, JpegDropsAlpha) {
    const fs::path dir = test::scratchDir("jpeg-alpha");
    Image rgba = smoothImage(8, 8, 4);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            rgba.store(x, y, 3, 0.0f); // alpha must be dropped, not applied
        }
    }
    const Image back = writeAndRead(rgba, dir / "a.jpeg");
    ASSERT_EQ(back.channels, 3);
    EXPECT_NEAR(back.sample(5, 2, 1), rgba.sample(5, 2, 1), 6.0f / 255.0f);
    const Image ya = writeAndRead(smoothImage(8, 8, 2), dir / "ya.jpg");
    ASSERT_EQ(ya.channels, 1);
    EXPECT_NEAR(ya.sample(3, 3, 0), (40.0f + 18 + 12) / 255.0f, 6.0f / 255.0f);
}

TEST(ImageFileTest, JpegQualityChangesTheFile) {
    const fs::path dir = test::scratchDir("jpeg-quality");
    Image img = makePattern(64, 64, 3, PixelType::U8); // noisy, so quality matters for the size
    Diagnostics diags;
    WriteOptions low;
    low.jpegQuality = 10;
    ASSERT_TRUE(writeImageAtomic(img, (dir / "low.jpg").string(), diags, low)) << describe(diags);
    ASSERT_TRUE(writeImageAtomic(img, (dir / "high.jpg").string(), diags)) << describe(diags);
    EXPECT_LT(fs::file_size(dir / "low.jpg") * 2, fs::file_size(dir / "high.jpg"));
}

TEST(ImageFileTest, HdrRoundTripWithinRgbePrecision) {
    const fs::path dir = test::scratchDir("hdr");
    Image img = Image::allocate(7, 3, 3, PixelType::F32, Encoding::Linear);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 7; ++x) {
            for (int c = 0; c < 3; ++c) {
                // Channels of one pixel share an exponent in RGBE; keep them within a factor of 2.
                img.store(x, y, c, std::pow(10.0f, static_cast<float>(x - 3) + 0.5f * y) * (1.0f + 0.3f * c));
            }
        }
    }
    const Image back = writeAndRead(img, dir / "rad.hdr");
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.height, 3);
    ASSERT_EQ(back.channels, 3);
    ASSERT_EQ(back.type, PixelType::F32);
    EXPECT_EQ(back.encoding, Encoding::Linear);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 7; ++x) {
            for (int c = 0; c < 3; ++c) {
                // RGBE keeps 8 mantissa bits under the exponent of the pixel's largest channel (OIIO
                // truncates rather than rounds), so the error bound is relative to that channel.
                const float expected = img.sample(x, y, c);
                const float largest =
                    std::max({img.sample(x, y, 0), img.sample(x, y, 1), img.sample(x, y, 2)});
                EXPECT_NEAR(back.sample(x, y, c), expected, 0.01f * largest) << x << "," << y << "," << c;
            }
        }
    }
    EXPECT_NEAR(back.sample(6, 2, 2), 1e3f * 10.0f * 1.6f, 160.0f); // the brightest pixel, bottom right
}

TEST(ImageFileTest, HdrDropsAlphaAndExpandsGray) {
    const fs::path dir = test::scratchDir("hdr-channels");
    Image rgba = Image::allocate(2, 2, 4, PixelType::F32, Encoding::Linear);
    Image gray = Image::allocate(2, 2, 1, PixelType::F32, Encoding::Linear);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            for (int c = 0; c < 4; ++c) {
                rgba.store(x, y, c, 0.5f + x + 2 * y + 0.1f * c);
            }
            gray.store(x, y, 0, 2.0f + x + 3 * y);
        }
    }
    const Image a = writeAndRead(rgba, dir / "rgba.hdr");
    ASSERT_EQ(a.channels, 3);
    EXPECT_NEAR(a.sample(1, 1, 2), 3.7f, 0.037f);
    const Image g = writeAndRead(gray, dir / "gray.hdr");
    ASSERT_EQ(g.channels, 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(g.sample(1, 1, c), 6.0f, 0.06f);
        EXPECT_NEAR(g.sample(0, 1, c), 5.0f, 0.05f);
    }
}

// Reads a file with OpenImageIO directly as float, the independent witness of what is in the file.
std::vector<float> readWithOiio(const fs::path& path, int& w, int& h, int& channels) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        ADD_FAILURE() << OIIO::geterror();
        return {};
    }
    w = in->spec().width;
    h = in->spec().height;
    channels = in->spec().nchannels;
    std::vector<float> data(static_cast<std::size_t>(w) * h * channels);
    EXPECT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data())) << in->geterror();
    return data;
}

TEST(ImageFileTest, TopRowIsWrittenFirst) {
    const fs::path dir = test::scratchDir("orientation");
    for (const char* ext : {".png", ".jpg", ".exr", ".hdr", ".tif"}) {
        const fs::path path = dir / (std::string("o") + ext);
        const PixelType type = defaultOutputType(path.string(), PixelType::U8);
        Image img = Image::allocate(9, 8, 3, type, fileEncoding(type));
        for (int y = 0; y < 8; ++y) {
            for (int x = 0; x < 9; ++x) {
                for (int c = 0; c < 3; ++c) {
                    img.store(x, y, c, y < 4 ? 0.9f : 0.1f); // bright top half, dark bottom half
                }
            }
        }
        Diagnostics diags;
        ASSERT_TRUE(writeImageAtomic(img, path.string(), diags)) << describe(diags);
        int w = 0, h = 0, ch = 0;
        const std::vector<float> data = readWithOiio(path, w, h, ch);
        ASSERT_EQ(w, 9);
        ASSERT_EQ(h, 8);
        ASSERT_EQ(ch, 3);
        EXPECT_NEAR(data[(0 * 9 + 4) * 3 + 1], 0.9f, 0.03f) << ext;
        EXPECT_NEAR(data[(7 * 9 + 4) * 3 + 1], 0.1f, 0.03f) << ext;
    }
}

TEST(ImageFileTest, TopRowIsReadFirst) {
    const fs::path dir = test::scratchDir("orientation-read");
    const fs::path path = dir / "oiio.png";
    std::vector<std::uint8_t> rgb(5 * 4 * 3, 0);
    for (int x = 0; x < 5; ++x) {
        rgb[(0 * 5 + x) * 3 + 0] = 250; // red top row
        rgb[(3 * 5 + x) * 3 + 2] = 200; // blue bottom row
    }
    rgb[(1 * 5 + 4) * 3 + 1] = 77; // one green pixel at x=4, y=1
    {
        auto out = OIIO::ImageOutput::create(path.string());
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(5, 4, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
        ASSERT_TRUE(out->close());
    }
    Diagnostics diags;
    const std::optional<Image> img = readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    EXPECT_EQ(img->sample(2, 0, 0), 250.0f / 255.0f);
    EXPECT_EQ(img->sample(2, 3, 2), 200.0f / 255.0f);
    EXPECT_EQ(img->sample(2, 3, 0), 0.0f);
    EXPECT_EQ(img->sample(4, 1, 1), 77.0f / 255.0f);
    EXPECT_EQ(img->sample(3, 1, 1), 0.0f);
}

TEST(ImageFileTest, PngAndTiffKeepUnassociatedAlpha) {
    // Colour under zero or partial alpha survives unchanged: nothing premultiplies or divides on the way.
    const fs::path dir = test::scratchDir("alpha");
    for (const char* ext : {".png", ".tif"}) {
        Image img = Image::allocate(2, 1, 4, PixelType::U8, Encoding::Srgb);
        for (int c = 0; c < 3; ++c) {
            img.store(0, 0, c, (200.0f + c) / 255.0f);
            img.store(1, 0, c, (100.0f + c) / 255.0f);
        }
        img.store(0, 0, 3, 0.0f);
        img.store(1, 0, 3, 51.0f / 255.0f);
        const Image back = writeAndRead(img, dir / (std::string("a") + ext));
        ASSERT_EQ(back.channels, 4);
        EXPECT_EQ(back.sample(0, 0, 1), 201.0f / 255.0f) << ext;
        EXPECT_EQ(back.sample(0, 0, 3), 0.0f) << ext;
        EXPECT_EQ(back.sample(1, 0, 2), 102.0f / 255.0f) << ext;
        EXPECT_EQ(back.sample(1, 0, 3), 51.0f / 255.0f) << ext;
    }
}

TEST(ImageFileTest, ReadsTiledExr) {
    const fs::path dir = test::scratchDir("tiled");
    const fs::path path = dir / "tiled.exr";
    constexpr int kW = 37, kH = 19;
    std::vector<Imath::half> data(kW * kH * 3);
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            for (int c = 0; c < 3; ++c) {
                data[(y * kW + x) * 3 + c] = pattern(x, y, c, PixelType::F16);
            }
        }
    }
    {
        OIIO::ImageSpec spec(kW, kH, 3, OIIO::TypeDesc::HALF);
        spec.tile_width = 16;
        spec.tile_height = 16;
        auto out = OIIO::ImageOutput::create(path.string());
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::HALF, data.data())) << out->geterror();
        ASSERT_TRUE(out->close());
    }
    {
        auto in = OIIO::ImageInput::open(path.string());
        ASSERT_TRUE(in);
        ASSERT_EQ(in->spec().tile_width, 16) << "the test file is meant to be tiled";
    }
    Diagnostics diags;
    const std::optional<Image> img = readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    expectPattern(*img, kW, kH, 3, PixelType::F16, 0.0f);
    EXPECT_EQ(img->encoding, Encoding::Linear);
}

TEST(ImageFileTest, ExtraChannelsDroppedWithWarning) {
    const fs::path dir = test::scratchDir("extra");
    const fs::path path = dir / "six.exr";
    std::vector<float> data(3 * 2 * 6);
    for (std::size_t i = 0; i < data.size(); ++i) {
        data[i] = static_cast<float>(i);
    }
    {
        OIIO::ImageSpec spec(3, 2, 6, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"R", "G", "B", "A", "Z", "mask"};
        spec.alpha_channel = 3;
        spec.z_channel = 4;
        auto out = OIIO::ImageOutput::create(path.string());
        ASSERT_TRUE(out && out->open(path.string(), spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, data.data()));
        ASSERT_TRUE(out->close());
    }
    Diagnostics diags;
    const std::optional<Image> img = readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    EXPECT_FALSE(diags.hasErrors());
    EXPECT_TRUE(diags.has("PPI006")) << describe(diags);
    ASSERT_EQ(img->channels, 4);
    EXPECT_EQ(img->type, PixelType::F32);
    // OIIO orders RGBA first; pixel (1,1) starts at element (1*3+1)*6 = 24.
    EXPECT_EQ(img->sample(1, 1, 0), 24.0f);
    EXPECT_EQ(img->sample(1, 1, 3), 27.0f);
}

TEST(ImageFileTest, WideIntegerTiffReadsAsFloat) {
    const fs::path dir = test::scratchDir("uint32");
    const fs::path path = dir / "u32.tif";
    std::vector<std::uint32_t> data = {0u, 0xFFFFFFFFu, 0x80000000u, 12345u};
    {
        auto out = OIIO::ImageOutput::create(path.string());
        ASSERT_TRUE(out && out->open(path.string(), OIIO::ImageSpec(2, 2, 1, OIIO::TypeDesc::UINT32)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT32, data.data()));
        ASSERT_TRUE(out->close());
    }
    Diagnostics diags;
    const std::optional<Image> img = readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    EXPECT_EQ(img->type, PixelType::F32);
    EXPECT_EQ(img->channels, 1);
    EXPECT_EQ(img->sample(0, 0, 0), 0.0f);
    EXPECT_EQ(img->sample(1, 0, 0), 1.0f);
    EXPECT_NEAR(img->sample(0, 1, 0), 0.5f, 1e-6f);
}

TEST(ImageFileTest, EncodingGuessAndOverride) {
    const fs::path dir = test::scratchDir("encoding");
    Diagnostics diags;
    ASSERT_TRUE(writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (dir / "a.png").string(), diags));
    ASSERT_TRUE(writeImageAtomic(makePattern(2, 2, 3, PixelType::F16), (dir / "a.exr").string(), diags));
    EXPECT_EQ(readImage((dir / "a.png").string(), diags)->encoding, Encoding::Srgb);
    EXPECT_EQ(readImage((dir / "a.exr").string(), diags)->encoding, Encoding::Linear);
    const ReadOptions invert{true};
    EXPECT_EQ(readImage((dir / "a.png").string(), diags, invert)->encoding, Encoding::Linear);
    EXPECT_EQ(readImage((dir / "a.exr").string(), diags, invert)->encoding, Encoding::Srgb);
    EXPECT_TRUE(diags.empty()) << describe(diags);
}

TEST(ImageFileTest, DefaultTypeConvertsOnWrite) {
    const fs::path dir = test::scratchDir("convert");
    // A U8 image written to EXR becomes half (the default there) with the unorm value.
    const Image img = makePattern(4, 2, 3, PixelType::U8);
    const Image back = writeAndRead(img, dir / "u8.exr");
    ASSERT_EQ(back.type, PixelType::F16);
    EXPECT_NEAR(back.sample(3, 1, 2), pattern(3, 1, 2, PixelType::U8), 1e-3f);
    // A U16 image written to PNG stays 16-bit; to JPEG it becomes 8-bit.
    const Image wide = makePattern(4, 2, 3, PixelType::U16);
    EXPECT_EQ(writeAndRead(wide, dir / "u16.png").type, PixelType::U16);
    EXPECT_EQ(writeAndRead(wide, dir / "u16.jpg").type, PixelType::U8);
}

TEST(ImageFileTest, OptionsReachTheEncoder) {
    const fs::path dir = test::scratchDir("options");
    Image flat = Image::allocate(128, 128, 3, PixelType::U8, Encoding::Srgb); // all zero: very compressible
    Diagnostics diags;
    WriteOptions none;
    none.pngCompression = 0;
    WriteOptions best;
    best.pngCompression = 9;
    ASSERT_TRUE(writeImageAtomic(flat, (dir / "none.png").string(), diags, none)) << describe(diags);
    ASSERT_TRUE(writeImageAtomic(flat, (dir / "best.png").string(), diags, best)) << describe(diags);
    EXPECT_GT(fs::file_size(dir / "none.png"), 128u * 128u * 3u);
    EXPECT_LT(fs::file_size(dir / "best.png"), 2000u);

    Image half = Image::allocate(64, 64, 3, PixelType::F16, Encoding::Linear);
    WriteOptions raw;
    raw.exrCompression = "none";
    ASSERT_TRUE(writeImageAtomic(half, (dir / "none.exr").string(), diags, raw)) << describe(diags);
    ASSERT_TRUE(writeImageAtomic(half, (dir / "zip.exr").string(), diags)) << describe(diags);
    EXPECT_GT(fs::file_size(dir / "none.exr"), 64u * 64u * 3u * 2u);
    EXPECT_LT(fs::file_size(dir / "zip.exr") * 4, fs::file_size(dir / "none.exr"));
    auto in = OIIO::ImageInput::open((dir / "zip.exr").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("compression"), "zip");
}

// --- errors ---

TEST(ImageFileTest, MissingFileIsPPI001) {
    Diagnostics diags;
    const std::string path = (test::scratchDir("missing") / "nope.png").string();
    EXPECT_FALSE(readImage(path, diags));
    EXPECT_TRUE(diags.has("PPI001")) << describe(diags);
    ASSERT_EQ(diags.errorCount(), 1u);
    const Diagnostic& d = diags.all().front();
    EXPECT_EQ(d.location.file, path);
    EXPECT_EQ(d.location.line, 0);
    EXPECT_NE(d.message.find("does not exist"), std::string::npos) << d.message;
}

TEST(ImageFileTest, FolderIsNotAnImage) {
    Diagnostics diags;
    const fs::path dir = test::scratchDir("folder.png");
    EXPECT_FALSE(readImage(dir.string(), diags));
    EXPECT_TRUE(diags.has("PPI001")) << describe(diags);
}

TEST(ImageFileTest, TruncatedPngIsAnErrorNotACrash) {
    const fs::path dir = test::scratchDir("truncated");
    const fs::path full = dir / "full.png";
    Diagnostics diags;
    ASSERT_TRUE(
        writeImageAtomic(makePattern(64, 48, 3, PixelType::U8), full.string(), diags, WriteOptions{}));
    const std::string bytes = readBytes(full);
    ASSERT_GT(bytes.size(), 200u);
    const fs::path cut = test::writeFile(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
    const std::optional<Image> img = readImage(cut.string(), diags);
    EXPECT_FALSE(img);
    EXPECT_TRUE(diags.has("PPI002") || diags.has("PPI001")) << describe(diags);
    EXPECT_TRUE(diags.hasErrors());
    // Only the header: the decoder cannot even start.
    const fs::path header = test::writeFile(dir / "header.png", bytes.substr(0, 20));
    EXPECT_FALSE(readImage(header.string(), diags));
    EXPECT_GE(diags.errorCount(), 2u) << describe(diags);
}

TEST(ImageFileTest, TruncatedExrIsAnError) {
    const fs::path dir = test::scratchDir("truncated-exr");
    const fs::path full = dir / "full.exr";
    Diagnostics diags;
    ASSERT_TRUE(writeImageAtomic(makePattern(64, 48, 3, PixelType::F16), full.string(), diags));
    const std::string bytes = readBytes(full);
    const fs::path cut = test::writeFile(dir / "cut.exr", bytes.substr(0, bytes.size() / 2));
    EXPECT_FALSE(readImage(cut.string(), diags));
    EXPECT_TRUE(diags.has("PPI002") || diags.has("PPI001")) << describe(diags);
}

TEST(ImageFileTest, TextFileNamedPngIsAnError) {
    const fs::path dir = test::scratchDir("text");
    for (const char* name : {"notes.png", "notes.exr", "notes.jpg", "empty.tif"}) {
        const fs::path path =
            test::writeFile(dir / name, std::string(name) == "empty.tif" ? "" : "this is not an image\n");
        Diagnostics diags;
        EXPECT_FALSE(readImage(path.string(), diags)) << name;
        EXPECT_TRUE(diags.has("PPI002")) << name << ": " << describe(diags);
        ASSERT_FALSE(diags.all().empty());
        EXPECT_NE(diags.all().front().message.find(path.string()), std::string::npos);
    }
}

TEST(ImageFileTest, UnknownExtensionIsPPI005) {
    const fs::path dir = test::scratchDir("ext");
    Diagnostics diags;
    EXPECT_FALSE(writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (dir / "out.bmpx").string(), diags));
    EXPECT_TRUE(diags.has("PPI005")) << describe(diags);
    Diagnostics noExt;
    EXPECT_FALSE(writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (dir / "out").string(), noExt));
    EXPECT_TRUE(noExt.has("PPI005")) << describe(noExt);
    Diagnostics read;
    EXPECT_FALSE(readImage(test::writeFile(dir / "x.gif", "GIF89a").string(), read));
    EXPECT_TRUE(read.has("PPI005")) << describe(read);
    EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"x.gif"});
}

// decodeImage is readImage after the file is read: the same detection, codecs and errors, from memory.
TEST(ImageFileTest, DecodeImageReadsFromMemoryAsReadImageReadsFiles) {
    const fs::path dir = test::scratchDir("decode");
    Diagnostics diags;
    const fs::path png = dir / "a.png";
    const fs::path jpg = dir / "b.jpg";
    ASSERT_TRUE(writeImageAtomic(makePattern(9, 7, 4, PixelType::U16), png.string(), diags));
    ASSERT_TRUE(writeImageAtomic(makePattern(9, 7, 3, PixelType::U8), jpg.string(), diags));
    const std::string pngBytes = readBytes(png);
    const std::optional<Image> fromFile = readImage(png.string(), diags);
    const std::optional<Image> fromMemory =
        decodeImage("memory.png", {pngBytes.begin(), pngBytes.end()}, diags);
    ASSERT_TRUE(fromFile && fromMemory) << describe(diags);
    EXPECT_EQ(fromMemory->pixels, fromFile->pixels);
    EXPECT_EQ(fromMemory->type, PixelType::U16);
    // A JPEG under a PNG name is read as JPEG, as readImage reads such a file.
    const std::string jpgBytes = readBytes(jpg);
    const std::optional<Image> renamed = decodeImage("memory.png", {jpgBytes.begin(), jpgBytes.end()}, diags);
    ASSERT_TRUE(renamed) << describe(diags);
    EXPECT_EQ(renamed->channels, 3);
    EXPECT_TRUE(diags.empty()) << describe(diags);

    Diagnostics cut;
    EXPECT_FALSE(decodeImage("cut.png", {pngBytes.begin(), pngBytes.begin() + 40}, cut));
    EXPECT_TRUE(cut.has("PPI002") || cut.has("PPI001")) << describe(cut);
    EXPECT_NE(describe(cut).find("cut.png"), std::string::npos) << describe(cut);
    Diagnostics gif;
    EXPECT_FALSE(decodeImage("x.gif", {'G', 'I', 'F'}, gif));
    EXPECT_TRUE(gif.has("PPI005")) << describe(gif);
}

// ReadOptions::maxImageBytes bounds what a header may make a read allocate (the fuzzer's small bound).
TEST(ImageFileTest, MaxImageBytesRefusesLargerHeadersAsPPI003) {
    const fs::path path = test::scratchDir("max-bytes") / "a.png";
    Diagnostics diags;
    ASSERT_TRUE(writeImageAtomic(makePattern(8, 8, 4, PixelType::U8), path.string(), diags));
    ReadOptions exact;
    exact.maxImageBytes = 8 * 8 * 4;
    EXPECT_TRUE(readImage(path.string(), diags, exact)) << describe(diags);
    ReadOptions less;
    less.maxImageBytes = 8 * 8 * 4 - 1;
    EXPECT_FALSE(readImage(path.string(), diags, less));
    EXPECT_TRUE(diags.has("PPI003")) << describe(diags);
    EXPECT_NE(describe(diags).find("too large (8x8)"), std::string::npos) << describe(diags);
}

TEST(ImageFileTest, TypeTheFormatCannotStoreIsRefused) {
    const fs::path dir = test::scratchDir("badtype");
    Diagnostics diags;
    WriteOptions f32;
    f32.type = PixelType::F32;
    EXPECT_FALSE(
        writeImageAtomic(makePattern(2, 2, 3, PixelType::F32), (dir / "a.jpg").string(), diags, f32));
    EXPECT_FALSE(
        writeImageAtomic(makePattern(2, 2, 3, PixelType::F32), (dir / "a.png").string(), diags, f32));
    WriteOptions u8;
    u8.type = PixelType::U8;
    EXPECT_FALSE(writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (dir / "a.exr").string(), diags, u8));
    EXPECT_FALSE(writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (dir / "a.hdr").string(), diags, u8));
    EXPECT_EQ(diags.errorCount(), 4u) << describe(diags);
    EXPECT_TRUE(diags.has("PPI005"));
    EXPECT_TRUE(folderEntries(dir).empty());
}

TEST(ImageFileTest, InvalidImageIsRefused) {
    const fs::path dir = test::scratchDir("invalid");
    Diagnostics diags;
    EXPECT_FALSE(writeImageAtomic(Image{}, (dir / "empty.png").string(), diags));
    Image shortPixels = Image::allocate(4, 4, 3, PixelType::U8, Encoding::Srgb);
    shortPixels.pixels.resize(10);
    EXPECT_FALSE(writeImageAtomic(shortPixels, (dir / "short.png").string(), diags));
    Image five = Image::allocate(2, 2, 5, PixelType::U8, Encoding::Srgb);
    EXPECT_FALSE(writeImageAtomic(five, (dir / "five.tif").string(), diags));
    EXPECT_EQ(diags.errorCount(), 3u) << describe(diags);
    EXPECT_TRUE(diags.has("PPI004"));
    EXPECT_TRUE(folderEntries(dir).empty());
}

TEST(ImageFileTest, MissingOutputFolderIsPPI004) {
    const fs::path dir = test::scratchDir("nofolder");
    Diagnostics diags;
    EXPECT_FALSE(
        writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (dir / "sub" / "out.png").string(), diags));
    EXPECT_TRUE(diags.has("PPI004")) << describe(diags);
    EXPECT_TRUE(folderEntries(dir).empty());
    // A regular file where the folder should be.
    const fs::path file = test::writeFile(dir / "file", "x");
    Diagnostics diags2;
    EXPECT_FALSE(writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (file / "out.png").string(), diags2));
    EXPECT_TRUE(diags2.has("PPI004")) << describe(diags2);
    EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"file"});
}

TEST(ImageFileTest, UnwritableFolderIsPPI004AndLeavesNothing) {
    if (::geteuid() == 0) {
        GTEST_SKIP() << "running as root: folder permissions do not stop writes";
    }
    const fs::path dir = test::scratchDir("readonly");
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    Diagnostics diags;
    const bool ok = writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), (dir / "out.png").string(), diags);
    fs::permissions(dir, fs::perms::owner_all);
    EXPECT_FALSE(ok);
    EXPECT_TRUE(diags.has("PPI004")) << describe(diags);
    EXPECT_TRUE(folderEntries(dir).empty());
}

TEST(ImageFileTest, UnwritableSystemFolderIsPPI004) {
    // /proc refuses new files even for root, which makes the open-failure path testable everywhere.
    if (!fs::is_directory("/proc/self")) {
        GTEST_SKIP() << "no /proc";
    }
    Diagnostics diags;
    EXPECT_FALSE(writeImageAtomic(makePattern(2, 2, 3, PixelType::U8), "/proc/self/out.png", diags));
    EXPECT_TRUE(diags.has("PPI004")) << describe(diags);
    EXPECT_FALSE(fs::exists("/proc/self/out.png"));
}

TEST(ImageFileTest, AtomicWriteReplacesOnlyOnSuccess) {
    const fs::path dir = test::scratchDir("atomic");
    const fs::path target = dir / "out.png";
    test::writeFile(target, "OLD CONTENT");

    // A failed write (a type PNG cannot store) leaves the old file as it was.
    Diagnostics diags;
    EXPECT_FALSE(writeImageAtomic(makePattern(3, 3, 3, PixelType::F32), target.string(), diags,
                                  WriteOptions{PixelType::F32}));
    EXPECT_EQ(readBytes(target), "OLD CONTENT");
    EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"out.png"});

    // A successful one replaces it, and only the target remains.
    Diagnostics ok;
    ASSERT_TRUE(writeImageAtomic(makePattern(3, 3, 3, PixelType::U8), target.string(), ok)) << describe(ok);
    EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"out.png"});
    const std::optional<Image> back = readImage(target.string(), ok);
    ASSERT_TRUE(back) << describe(ok);
    EXPECT_EQ(back->sample(2, 1, 0), pattern(2, 1, 0, PixelType::U8));
}

TEST(ImageFileTest, FailedRenameRemovesTheTemporary) {
    // The encode succeeds but the rename cannot replace a non-empty folder: the failure comes after the
    // temporary exists, so this checks its cleanup and that the target is untouched.
    const fs::path dir = test::scratchDir("rename");
    const fs::path target = dir / "out.exr";
    test::writeFile(target / "keep.txt", "keep");
    Diagnostics diags;
    EXPECT_FALSE(writeImageAtomic(makePattern(3, 3, 3, PixelType::F16), target.string(), diags));
    EXPECT_TRUE(diags.has("PPI004")) << describe(diags);
    EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"out.exr"});
    EXPECT_EQ(readBytes(target / "keep.txt"), "keep");
}

TEST(ImageFileTest, UppercaseExtensionsWork) {
    const fs::path dir = test::scratchDir("upper");
    const Image back = writeAndRead(makePattern(3, 2, 3, PixelType::U8), dir / "SHOUT.PNG");
    expectPattern(back, 3, 2, 3, PixelType::U8, 0.0f);
    const Image t = writeAndRead(makePattern(3, 2, 3, PixelType::U16), dir / "x.TIFF");
    expectPattern(t, 3, 2, 3, PixelType::U16, 0.0f);
}

// --- queries ---

TEST(ImageFileTest, ExtensionAndTypeRules) {
    for (const char* p :
         {"a.png", "b.PNG", "c.jpg", "d.JPEG", "e.exr", "f.hdr", "g.tif", "h.TIFF", "dir.x/i.Exr"}) {
        EXPECT_TRUE(isSupportedExtension(p)) << p;
    }
    for (const char* p : {"a.bmp", "png", "a.png.txt", "a", "a.gif", "a.jp"}) {
        EXPECT_FALSE(isSupportedExtension(p)) << p;
    }
    EXPECT_EQ(defaultOutputType("o.png", PixelType::U16), PixelType::U16);
    EXPECT_EQ(defaultOutputType("o.png", PixelType::U8), PixelType::U8);
    EXPECT_EQ(defaultOutputType("o.png", PixelType::F32), PixelType::U8);
    EXPECT_EQ(defaultOutputType("o.jpg", PixelType::U16), PixelType::U8);
    EXPECT_EQ(defaultOutputType("o.exr", PixelType::U8), PixelType::F16);
    EXPECT_EQ(defaultOutputType("o.exr", PixelType::F16), PixelType::F16);
    EXPECT_EQ(defaultOutputType("o.exr", PixelType::F32), PixelType::F32);
    EXPECT_EQ(defaultOutputType("o.hdr", PixelType::U8), PixelType::F32);
    EXPECT_EQ(defaultOutputType("o.tif", PixelType::F16), PixelType::F16);
    EXPECT_EQ(defaultOutputType("o.tif", PixelType::U16), PixelType::U16);

    EXPECT_TRUE(fileSupportsType("a.jpg", PixelType::U8));
    EXPECT_FALSE(fileSupportsType("a.jpg", PixelType::U16));
    EXPECT_TRUE(fileSupportsType("a.hdr", PixelType::F32));
    EXPECT_FALSE(fileSupportsType("a.hdr", PixelType::F16));
    EXPECT_TRUE(fileSupportsType("a.png", PixelType::U16));
    EXPECT_FALSE(fileSupportsType("a.png", PixelType::F16));
    EXPECT_TRUE(fileSupportsType("a.exr", PixelType::F16));
    EXPECT_FALSE(fileSupportsType("a.exr", PixelType::U8));
    for (PixelType t : {PixelType::U8, PixelType::U16, PixelType::F16, PixelType::F32}) {
        EXPECT_TRUE(fileSupportsType("a.tif", t));
        EXPECT_FALSE(fileSupportsType("a.bmp", t));
    }
    EXPECT_EQ(fileEncoding(PixelType::U8), Encoding::Srgb);
    EXPECT_EQ(fileEncoding(PixelType::U16), Encoding::Srgb);
    EXPECT_EQ(fileEncoding(PixelType::F16), Encoding::Linear);
    EXPECT_EQ(fileEncoding(PixelType::F32), Encoding::Linear);
    EXPECT_TRUE(fileSupportsAlpha("a.png"));
    EXPECT_TRUE(fileSupportsAlpha("a.exr"));
    EXPECT_TRUE(fileSupportsAlpha("a.tiff"));
    EXPECT_FALSE(fileSupportsAlpha("a.jpg"));
    EXPECT_FALSE(fileSupportsAlpha("a.hdr"));
}

TEST(ImageFileTest, SameFile) {
    const fs::path dir = test::scratchDir("same");
    const fs::path a = test::writeFile(dir / "a.png", "a");
    const fs::path b = test::writeFile(dir / "b.png", "b");
    EXPECT_TRUE(sameFile(a.string(), a.string()));
    EXPECT_TRUE(sameFile(a.string(), (dir / "." / "a.png").string()));
    EXPECT_FALSE(sameFile(a.string(), b.string()));
    fs::create_symlink(a, dir / "link.png");
    EXPECT_TRUE(sameFile(a.string(), (dir / "link.png").string()));
    fs::create_hard_link(a, dir / "hard.png");
    EXPECT_TRUE(sameFile((dir / "hard.png").string(), a.string()));
    // Outputs that do not exist yet compare by path.
    EXPECT_TRUE(sameFile((dir / "new.png").string(), (dir / "sub" / ".." / "new.png").string()));
    EXPECT_FALSE(sameFile((dir / "new.png").string(), (dir / "other.png").string()));
    EXPECT_FALSE(sameFile(a.string(), (dir / "new.png").string()));
}

// --- real files from ../shared/data, skipped when absent ---

fs::path sharedFile(const std::string& relative) {
    return test::sharedDataDir() / relative;
}

TEST(ImageFileTest, SharedTiledAndMipmappedExr) {
    const fs::path tiled = sharedFile("hdr/openexr-images/Tiles/GoldenGate.exr");
    const fs::path mip = sharedFile("hdr/openexr-images/MultiResolution/StageEnvLatLong.exr");
    if (!fs::exists(tiled) || !fs::exists(mip)) {
        GTEST_SKIP() << "../shared/data is absent";
    }
    Diagnostics diags;
    const std::optional<Image> g = readImage(tiled.string(), diags);
    ASSERT_TRUE(g) << describe(diags);
    EXPECT_EQ(g->width, 1262);
    EXPECT_EQ(g->height, 860);
    EXPECT_EQ(g->type, PixelType::F16);
    const std::optional<Image> s = readImage(mip.string(), diags);
    ASSERT_TRUE(s) << describe(diags);
    EXPECT_EQ(s->width, 1000); // mip level 0
    EXPECT_EQ(s->height, 500);
    EXPECT_FALSE(diags.hasErrors()) << describe(diags);
}

TEST(ImageFileTest, SharedAllHalfValues) {
    const fs::path path = sharedFile("hdr/openexr-images/TestImages/AllHalfValues.exr");
    if (!fs::exists(path)) {
        GTEST_SKIP() << "../shared/data is absent";
    }
    Diagnostics diags;
    const std::optional<Image> img = readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->type, PixelType::F16);
    // Native read: the half bit patterns arrive untouched, so every one of the 65536 is present.
    std::set<std::uint16_t> seen;
    for (std::size_t i = 0; i + 1 < img->pixels.size(); i += 2) {
        std::uint16_t h = 0;
        std::memcpy(&h, img->pixels.data() + i, 2);
        seen.insert(h);
    }
    EXPECT_EQ(seen.size(), 65536u);
}

TEST(ImageFileTest, SharedRadianceAndSingleChannelExr) {
    const fs::path hdr = sharedFile("hdr/radiance/MtTamWest.hdr");
    const fs::path wide = sharedFile("hdr/openexr-images/TestImages/WideFloatRange.exr");
    if (!fs::exists(hdr) || !fs::exists(wide)) {
        GTEST_SKIP() << "../shared/data is absent";
    }
    Diagnostics diags;
    const std::optional<Image> h = readImage(hdr.string(), diags);
    ASSERT_TRUE(h) << describe(diags);
    EXPECT_EQ(h->type, PixelType::F32);
    EXPECT_EQ(h->channels, 3);
    EXPECT_EQ(h->width, 1214);
    const std::optional<Image> w = readImage(wide.string(), diags);
    ASSERT_TRUE(w) << describe(diags);
    EXPECT_EQ(w->channels, 1);
    EXPECT_EQ(w->type, PixelType::F32);
}

} // namespace
