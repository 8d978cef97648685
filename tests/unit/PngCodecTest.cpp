// The PNG codec (image/PngCodec.cpp) through the public API: every layout PNG has, the variants libpng
// expands (palette, tRNS, 1/2/4-bit grey, Adam7), alpha kept as stored, and bad files and failed writes.
// Fixtures that ppfx itself never writes are made with libpng directly.
#include "CodecTestSupport.h"

#include <cmath>
#include <csetjmp>
#include <cstring>
#include <limits>
#include <png.h>

namespace {

using namespace ppfx;
using namespace ppfx::codectest;

struct RawPng {
    int width = 0;
    int height = 0;
    int colorType = PNG_COLOR_TYPE_RGB;
    int bitDepth = 8;
    int interlace = PNG_INTERLACE_NONE;
    std::vector<std::vector<unsigned char>> rows; // as stored in the file (16-bit big-endian)
    std::vector<png_color> palette;
    std::vector<unsigned char> paletteAlpha; // tRNS for palette images
    std::optional<png_color_16> transparent; // tRNS for grey/RGB images
};

// Writes exactly the given layout with libpng (no transforms), for the reader to expand.
bool writeRawPng(const fs::path& path, const RawPng& p) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
        return false;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(f);
        return false;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, p.width, p.height, p.bitDepth, p.colorType, p.interlace,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!p.palette.empty()) {
        png_set_PLTE(png, info, p.palette.data(), static_cast<int>(p.palette.size()));
    }
    if (!p.paletteAlpha.empty()) {
        png_set_tRNS(png, info, p.paletteAlpha.data(), static_cast<int>(p.paletteAlpha.size()), nullptr);
    }
    if (p.transparent) {
        png_color_16 t = *p.transparent;
        png_set_tRNS(png, info, nullptr, 0, &t);
    }
    png_write_info(png, info);
    std::vector<png_bytep> rows;
    for (const auto& r : p.rows) {
        rows.push_back(const_cast<png_bytep>(r.data()));
    }
    png_write_image(png, rows.data());
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return std::fclose(f) == 0;
}

std::optional<Image> readOk(const fs::path& path) {
    Diagnostics diags;
    std::optional<Image> img = image::readImage(path.string(), diags);
    EXPECT_TRUE(img) << describe(diags);
    EXPECT_TRUE(diags.empty()) << describe(diags);
    return img;
}

TEST(PngCodecTest, RoundTripsEveryLayout) {
    const fs::path dir = test::scratchDir("png-layouts");
    for (PixelType type : {PixelType::U8, PixelType::U16}) {
        for (int channels = 1; channels <= 4; ++channels) {
            for (const auto& [w, h] : std::vector<std::pair<int, int>>{{13, 7}, {1, 1}, {2, 31}}) {
                const fs::path path = dir / ("t" + std::to_string(static_cast<int>(type)) + "c" +
                                             std::to_string(channels) + "_" + std::to_string(w) + ".png");
                const Image back = writeAndRead(makePattern(w, h, channels, type), path);
                ASSERT_EQ(back.type, type);
                EXPECT_EQ(back.encoding, Encoding::Srgb);
                expectPattern(back, w, h, channels, type);
            }
        }
    }
}

TEST(PngCodecTest, AlphaIsKeptAsStored) {
    // Colour under zero and partial alpha survives in 8 and 16 bits: nothing premultiplies or divides.
    const fs::path dir = test::scratchDir("png-alpha");
    for (PixelType type : {PixelType::U8, PixelType::U16}) {
        Image img = Image::allocate(3, 1, 4, type, Encoding::Srgb);
        const float colour[3][4] = {
            {0.8f, 0.6f, 0.4f, 0.0f}, {0.2f, 0.9f, 0.1f, 0.2f}, {1.0f, 1.0f, 1.0f, 1.0f}};
        for (int x = 0; x < 3; ++x) {
            for (int c = 0; c < 4; ++c) {
                img.store(x, 0, c, colour[x][c]);
            }
        }
        const Image back = writeAndRead(img, dir / (type == PixelType::U8 ? "a8.png" : "a16.png"));
        ASSERT_EQ(back.channels, 4);
        for (int x = 0; x < 3; ++x) {
            for (int c = 0; c < 4; ++c) {
                EXPECT_EQ(back.sample(x, 0, c), img.sample(x, 0, c)) << x << "," << c;
            }
        }
        // Grey + alpha too.
        Image ya = Image::allocate(2, 1, 2, type, Encoding::Srgb);
        ya.store(0, 0, 0, 0.75f);
        ya.store(0, 0, 1, 0.0f);
        ya.store(1, 0, 0, 0.25f);
        ya.store(1, 0, 1, 0.5f);
        const Image yaBack = writeAndRead(ya, dir / (type == PixelType::U8 ? "ya8.png" : "ya16.png"));
        ASSERT_EQ(yaBack.channels, 2);
        EXPECT_EQ(yaBack.sample(0, 0, 0), ya.sample(0, 0, 0));
        EXPECT_EQ(yaBack.sample(0, 0, 1), 0.0f);
        EXPECT_EQ(yaBack.sample(1, 0, 1), ya.sample(1, 0, 1));
    }
}

TEST(PngCodecTest, SixteenBitValuesAreExact) {
    const fs::path dir = test::scratchDir("png-16");
    Image img = Image::allocate(4, 1, 1, PixelType::U16, Encoding::Srgb);
    const std::uint16_t values[] = {0, 1, 0x1234, 0xFFFF};
    std::memcpy(img.pixels.data(), values, sizeof values);
    const Image back = writeAndRead(img, dir / "v.png");
    ASSERT_EQ(back.type, PixelType::U16);
    EXPECT_EQ(std::memcmp(back.pixels.data(), values, sizeof values), 0);
    // In the file they are big-endian: the first sample of the second pixel is 00 01.
}

TEST(PngCodecTest, PaletteWithTransparencyBecomesRgba) {
    const fs::path dir = test::scratchDir("png-palette");
    RawPng p;
    p.width = 3;
    p.height = 2;
    p.colorType = PNG_COLOR_TYPE_PALETTE;
    p.palette = {{255, 0, 0}, {0, 128, 0}, {10, 20, 30}};
    p.paletteAlpha = {255, 0, 77};
    p.rows = {{0, 1, 2}, {2, 1, 0}};
    ASSERT_TRUE(writeRawPng(dir / "pal.png", p));
    const std::optional<Image> img = readOk(dir / "pal.png");
    ASSERT_TRUE(img);
    ASSERT_EQ(img->channels, 4);
    ASSERT_EQ(img->type, PixelType::U8);
    EXPECT_EQ(img->sample(0, 0, 0), 1.0f);
    EXPECT_EQ(img->sample(1, 0, 1), 128.0f / 255.0f);
    EXPECT_EQ(img->sample(1, 0, 3), 0.0f); // transparent, colour kept
    EXPECT_EQ(img->sample(2, 0, 2), 30.0f / 255.0f);
    EXPECT_EQ(img->sample(2, 0, 3), 77.0f / 255.0f);
    EXPECT_EQ(img->sample(0, 1, 0), 10.0f / 255.0f);

    // Without tRNS a palette becomes RGB.
    p.paletteAlpha.clear();
    ASSERT_TRUE(writeRawPng(dir / "rgb.png", p));
    const std::optional<Image> rgb = readOk(dir / "rgb.png");
    ASSERT_TRUE(rgb);
    EXPECT_EQ(rgb->channels, 3);
}

TEST(PngCodecTest, LowBitDepthGreyIsScaledToEightBits) {
    const fs::path dir = test::scratchDir("png-lowbit");
    RawPng p;
    p.width = 8;
    p.height = 1;
    p.colorType = PNG_COLOR_TYPE_GRAY;
    p.bitDepth = 1;
    p.rows = {{0b10100000}}; // pixels 0 and 2 white
    ASSERT_TRUE(writeRawPng(dir / "bit.png", p));
    const std::optional<Image> img = readOk(dir / "bit.png");
    ASSERT_TRUE(img);
    ASSERT_EQ(img->channels, 1);
    EXPECT_EQ(img->sample(0, 0, 0), 1.0f);
    EXPECT_EQ(img->sample(1, 0, 0), 0.0f);
    EXPECT_EQ(img->sample(2, 0, 0), 1.0f);

    p.bitDepth = 4;
    p.width = 2;
    p.rows = {{0x5F}}; // 5/15 and 15/15
    ASSERT_TRUE(writeRawPng(dir / "nibble.png", p));
    const std::optional<Image> n = readOk(dir / "nibble.png");
    ASSERT_TRUE(n);
    EXPECT_EQ(n->sample(0, 0, 0), 85.0f / 255.0f);
    EXPECT_EQ(n->sample(1, 0, 0), 1.0f);
}

TEST(PngCodecTest, GreyColourKeyBecomesAlpha) {
    const fs::path dir = test::scratchDir("png-key");
    RawPng p;
    p.width = 2;
    p.height = 1;
    p.colorType = PNG_COLOR_TYPE_GRAY;
    p.rows = {{40, 200}};
    png_color_16 key{};
    key.gray = 40;
    p.transparent = key;
    ASSERT_TRUE(writeRawPng(dir / "key.png", p));
    const std::optional<Image> img = readOk(dir / "key.png");
    ASSERT_TRUE(img);
    ASSERT_EQ(img->channels, 2);
    EXPECT_EQ(img->sample(0, 0, 1), 0.0f);
    EXPECT_EQ(img->sample(1, 0, 1), 1.0f);
    EXPECT_EQ(img->sample(1, 0, 0), 200.0f / 255.0f);
}

TEST(PngCodecTest, InterlacedFilesReadWhole) {
    const fs::path dir = test::scratchDir("png-adam7");
    RawPng p;
    p.width = 11;
    p.height = 9;
    p.colorType = PNG_COLOR_TYPE_RGB;
    p.bitDepth = 16;
    p.interlace = PNG_INTERLACE_ADAM7;
    for (int y = 0; y < p.height; ++y) {
        std::vector<unsigned char> row;
        for (int x = 0; x < p.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const auto v =
                    static_cast<std::uint16_t>(std::lround(pattern(x, y, c, PixelType::U16) * 65535.0f));
                row.push_back(static_cast<unsigned char>(v >> 8));
                row.push_back(static_cast<unsigned char>(v & 0xFF));
            }
        }
        p.rows.push_back(row);
    }
    ASSERT_TRUE(writeRawPng(dir / "adam7.png", p));
    const std::optional<Image> img = readOk(dir / "adam7.png");
    ASSERT_TRUE(img);
    ASSERT_EQ(img->type, PixelType::U16);
    expectPattern(*img, 11, 9, 3, PixelType::U16);
}

TEST(PngCodecTest, CompressionLevelAndSrgbChunk) {
    const fs::path dir = test::scratchDir("png-level");
    const Image img = noise(64, 64, 3, PixelType::U8);
    Diagnostics diags;
    image::WriteOptions stored;
    stored.pngCompression = 0;
    ASSERT_TRUE(image::writeImageAtomic(img, (dir / "l0.png").string(), diags, stored)) << describe(diags);
    EXPECT_GT(fs::file_size(dir / "l0.png"), 64u * 64u * 3u);
    image::WriteOptions odd;
    odd.pngCompression = 42; // clamped to 9
    ASSERT_TRUE(image::writeImageAtomic(img, (dir / "l9.png").string(), diags, odd)) << describe(diags);
    expectSameValues(writeAndRead(img, dir / "again.png"), img);
    // An sRGB image carries the sRGB chunk (with gAMA and cHRM for older decoders); a linear one does not.
    EXPECT_NE(bytesOf(dir / "l0.png").find("sRGB"), std::string::npos);
    Image linear = img;
    linear.encoding = Encoding::Linear;
    ASSERT_TRUE(image::writeImageAtomic(linear, (dir / "lin.png").string(), diags)) << describe(diags);
    EXPECT_EQ(bytesOf(dir / "lin.png").find("sRGB"), std::string::npos);
}

TEST(PngCodecTest, FloatImagesAreConvertedOnWrite) {
    const fs::path dir = test::scratchDir("png-convert");
    Image f = Image::allocate(3, 1, 1, PixelType::F32, Encoding::Srgb);
    f.store(0, 0, 0, -1.0f);
    f.store(1, 0, 0, 0.5f);
    f.store(2, 0, 0, 7.0f);
    const Image back = writeAndRead(f, dir / "f.png");
    ASSERT_EQ(back.type, PixelType::U8);
    EXPECT_EQ(back.sample(0, 0, 0), 0.0f);
    EXPECT_EQ(back.sample(1, 0, 0), 128.0f / 255.0f);
    EXPECT_EQ(back.sample(2, 0, 0), 1.0f);
    image::WriteOptions wide;
    wide.type = PixelType::U16;
    EXPECT_EQ(writeAndRead(f, dir / "f16.png", wide).type, PixelType::U16);
}

TEST(PngCodecTest, LargeConversionsMatchImageStore) {
    // Half and 16-bit sources above 65536 samples are converted through a table of every code.
    const fs::path dir = test::scratchDir("png-convert-large");
    for (PixelType source : {PixelType::U16, PixelType::F16}) {
        Image img = noise(300, 200, 3, source);
        if (source == PixelType::F16) {
            img.store(0, 0, 0, -1.0f); // out of range and NaN too
            img.store(1, 0, 0, 3.0f);
            img.store(2, 0, 0, std::numeric_limits<float>::quiet_NaN());
        }
        image::WriteOptions u8;
        u8.type = PixelType::U8;
        const Image back = writeAndRead(img, dir / (source == PixelType::U16 ? "u16.png" : "f16.png"), u8);
        Image expected = Image::allocate(300, 200, 3, PixelType::U8, Encoding::Srgb);
        for (int y = 0; y < 200; ++y) {
            for (int x = 0; x < 300; ++x) {
                for (int c = 0; c < 3; ++c) {
                    expected.store(x, y, c, img.sample(x, y, c));
                }
            }
        }
        ASSERT_EQ(back.pixels, expected.pixels);
    }
}

TEST(PngCodecTest, TruncatedFilesArePPI002) {
    const fs::path dir = test::scratchDir("png-truncated");
    Diagnostics diags;
    ASSERT_TRUE(image::writeImageAtomic(noise(40, 30, 3, PixelType::U8), (dir / "good.png").string(), diags));
    expectTruncationsRefused(dir / "good.png", dir);
}

TEST(PngCodecTest, CorruptDataIsPPI002) {
    // Every PNG chunk carries a CRC: flipped bytes are always found.
    const fs::path dir = test::scratchDir("png-corrupt");
    Diagnostics diags;
    ASSERT_TRUE(
        image::writeImageAtomic(noise(40, 30, 4, PixelType::U16), (dir / "good.png").string(), diags));
    expectCorruptionSurvived(dir / "good.png", dir, true);
}

TEST(PngCodecTest, FailedWritesArePPI004AndLeaveNothing) {
    const fs::path dir = test::scratchDir("png-fail");
    expectFailedWriteLeavesNothing(noise(600, 400, 3, PixelType::U8), "big.png", dir);   // fails mid-encode
    expectFailedWriteLeavesNothing(noise(100, 100, 3, PixelType::U8), "small.png", dir); // fails on close
    expectUncreatableOutputIsPPI004(noise(4, 4, 3, PixelType::U8), ".png");
}

TEST(PngCodecTest, ContentDecidesOverExtension) {
    // A PNG saved under another image extension is still read as what it is.
    const fs::path dir = test::scratchDir("png-misnamed");
    Diagnostics diags;
    ASSERT_TRUE(
        image::writeImageAtomic(makePattern(5, 4, 3, PixelType::U8), (dir / "a.png").string(), diags));
    fs::copy_file(dir / "a.png", dir / "a.jpg");
    const std::optional<Image> img = readOk(dir / "a.jpg");
    ASSERT_TRUE(img);
    expectPattern(*img, 5, 4, 3, PixelType::U8);
}

} // namespace
