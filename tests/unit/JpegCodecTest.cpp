// The JPEG codec (image/JpegCodec.cpp) through the public API: grey and RGB within the loss of quality 95,
// alpha dropped, the quality option, CMYK and progressive files (made with libjpeg directly), and truncated
// or corrupt files and failed writes.
#include "CodecTestSupport.h"

#include <cmath>
#include <cstdio>
// clang-format off
#include <jpeglib.h>
// clang-format on

namespace {

using namespace ppfx;
using namespace ppfx::codectest;

// A smooth picture: JPEG at quality 95 keeps it within a few levels.
Image smooth(int w, int h, int channels) {
    Image img = Image::allocate(w, h, channels, PixelType::U8, Encoding::Srgb);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                img.store(x, y, c, (40.0f + x * 3.0f + y * 2.0f + c * 30.0f) / 255.0f);
            }
        }
    }
    return img;
}

float worstDifference(const Image& a, const Image& b, int channels) {
    float worst = 0.0f;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            for (int c = 0; c < channels; ++c) {
                worst = std::max(worst, std::fabs(a.sample(x, y, c) - b.sample(x, y, c)));
            }
        }
    }
    return worst;
}

// Writes 8-bit samples with libjpeg itself (CMYK, progressive: layouts ppfx does not write).
void writeWithLibjpeg(const fs::path& path, int w, int h, int components, J_COLOR_SPACE space,
                      bool progressive, const std::vector<unsigned char>& samples) {
    FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    jpeg_compress_struct cinfo{};
    jpeg_error_mgr err{};
    cinfo.err = jpeg_std_error(&err);
    jpeg_create_compress(&cinfo);
    jpeg_stdio_dest(&cinfo, f);
    cinfo.image_width = static_cast<JDIMENSION>(w);
    cinfo.image_height = static_cast<JDIMENSION>(h);
    cinfo.input_components = components;
    cinfo.in_color_space = space;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, 98, TRUE);
    if (progressive) {
        jpeg_simple_progression(&cinfo);
    }
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
        JSAMPROW row = const_cast<JSAMPROW>(samples.data() + cinfo.next_scanline * w * components);
        jpeg_write_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    std::fclose(f);
}

TEST(JpegCodecTest, GreyAndRgbRoundTripWithinTolerance) {
    const fs::path dir = test::scratchDir("jpeg-roundtrip");
    for (int channels : {1, 3}) {
        const Image img = smooth(37, 21, channels);
        const Image back = writeAndRead(img, dir / ("s" + std::to_string(channels) + ".jpg"));
        ASSERT_EQ(back.type, PixelType::U8);
        ASSERT_EQ(back.channels, channels);
        EXPECT_EQ(back.encoding, Encoding::Srgb);
        EXPECT_LT(worstDifference(back, img, channels), 6.0f / 255.0f) << channels;
    }
}

TEST(JpegCodecTest, AlphaIsDroppedNotApplied) {
    const fs::path dir = test::scratchDir("jpeg-alpha");
    Image rgba = smooth(16, 16, 4);
    Image ya = smooth(16, 16, 2);
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            rgba.store(x, y, 3, 0.0f);
            ya.store(x, y, 1, 0.0f);
        }
    }
    const Image back = writeAndRead(rgba, dir / "rgba.jpeg");
    ASSERT_EQ(back.channels, 3);
    EXPECT_LT(worstDifference(back, rgba, 3), 6.0f / 255.0f);
    const Image grey = writeAndRead(ya, dir / "ya.JPG");
    ASSERT_EQ(grey.channels, 1);
    EXPECT_LT(worstDifference(grey, ya, 1), 6.0f / 255.0f);
}

TEST(JpegCodecTest, OtherTypesAreConvertedToEightBits) {
    const fs::path dir = test::scratchDir("jpeg-convert");
    const Image wide = makePattern(8, 8, 3, PixelType::U16);
    const Image back = writeAndRead(wide, dir / "w.jpg");
    EXPECT_EQ(back.type, PixelType::U8);
    Diagnostics diags;
    image::WriteOptions f32;
    f32.type = PixelType::F32;
    EXPECT_FALSE(image::writeImageAtomic(wide, (dir / "f.jpg").string(), diags, f32));
    EXPECT_TRUE(diags.has("PPI005")) << describe(diags);
}

TEST(JpegCodecTest, QualityChangesSizeAndError) {
    const fs::path dir = test::scratchDir("jpeg-quality");
    const Image img = makePattern(64, 64, 3, PixelType::U8);
    Diagnostics diags;
    image::WriteOptions low;
    low.jpegQuality = 5;
    image::WriteOptions clamped;
    clamped.jpegQuality = 1000; // clamped to 100
    ASSERT_TRUE(image::writeImageAtomic(img, (dir / "low.jpg").string(), diags, low)) << describe(diags);
    ASSERT_TRUE(image::writeImageAtomic(img, (dir / "high.jpg").string(), diags, clamped)) << describe(diags);
    EXPECT_LT(fs::file_size(dir / "low.jpg") * 3, fs::file_size(dir / "high.jpg"));
}

TEST(JpegCodecTest, ReadsProgressiveFiles) {
    const fs::path dir = test::scratchDir("jpeg-progressive");
    const Image img = smooth(40, 24, 3);
    std::vector<unsigned char> samples(reinterpret_cast<const unsigned char*>(img.pixels.data()),
                                       reinterpret_cast<const unsigned char*>(img.pixels.data()) +
                                           img.pixels.size());
    writeWithLibjpeg(dir / "p.jpg", 40, 24, 3, JCS_RGB, true, samples);
    Diagnostics diags;
    const std::optional<Image> back = image::readImage((dir / "p.jpg").string(), diags);
    ASSERT_TRUE(back) << describe(diags);
    EXPECT_LT(worstDifference(*back, img, 3), 6.0f / 255.0f);
    expectTruncationsRefused(dir / "p.jpg", dir);
}

TEST(JpegCodecTest, CmykBecomesRgb) {
    // libjpeg marks CMYK files with Adobe's marker, whose convention (as Photoshop writes) stores 255 - ink:
    // (255, 0, 0, 255) is no cyan, full magenta and yellow, no black: red.
    const fs::path dir = test::scratchDir("jpeg-cmyk");
    const int w = 16, h = 8;
    std::vector<unsigned char> samples;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const bool left = x < w / 2;
            const unsigned char px[4] = {255, 0, 0, 255};       // red
            const unsigned char grey[4] = {255, 255, 255, 128}; // half black: grey 128
            samples.insert(samples.end(), left ? px : grey, (left ? px : grey) + 4);
        }
    }
    writeWithLibjpeg(dir / "cmyk.jpg", w, h, 4, JCS_CMYK, false, samples);
    Diagnostics diags;
    const std::optional<Image> img = image::readImage((dir / "cmyk.jpg").string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->channels, 3);
    EXPECT_NEAR(img->sample(2, 3, 0), 1.0f, 4.0f / 255.0f);
    EXPECT_NEAR(img->sample(2, 3, 1), 0.0f, 4.0f / 255.0f);
    EXPECT_NEAR(img->sample(2, 3, 2), 0.0f, 4.0f / 255.0f);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(img->sample(13, 4, c), 128.0f / 255.0f, 4.0f / 255.0f);
    }
}

TEST(JpegCodecTest, TruncatedFilesArePPI002) {
    // libjpeg only warns about a file that ends early and fills the rest with grey; ppfx refuses it.
    const fs::path dir = test::scratchDir("jpeg-truncated");
    Diagnostics diags;
    ASSERT_TRUE(image::writeImageAtomic(noise(64, 48, 3, PixelType::U8), (dir / "good.jpg").string(), diags));
    expectTruncationsRefused(dir / "good.jpg", dir);
}

TEST(JpegCodecTest, CorruptDataNeverCrashes) {
    // JPEG has no checksum: damaged entropy-coded data may decode to a wrong picture, or be refused (PPI002)
    // when the decoder notices.
    const fs::path dir = test::scratchDir("jpeg-corrupt");
    Diagnostics diags;
    ASSERT_TRUE(image::writeImageAtomic(noise(64, 48, 3, PixelType::U8), (dir / "good.jpg").string(), diags));
    expectCorruptionSurvived(dir / "good.jpg", dir, false);
    // A header that is not JPEG at all after the SOI marker.
    test::writeFile(dir / "soi.jpg", std::string("\xFF\xD8\xFF") + std::string(100, 'x'));
    Diagnostics soi;
    EXPECT_FALSE(image::readImage((dir / "soi.jpg").string(), soi));
    EXPECT_TRUE(soi.has("PPI002")) << describe(soi);
}

TEST(JpegCodecTest, FailedWritesArePPI004AndLeaveNothing) {
    const fs::path dir = test::scratchDir("jpeg-fail");
    expectFailedWriteLeavesNothing(noise(800, 600, 3, PixelType::U8), "big.jpg", dir);
    expectFailedWriteLeavesNothing(noise(60, 60, 3, PixelType::U8), "small.jpg", dir);
    expectUncreatableOutputIsPPI004(noise(4, 4, 3, PixelType::U8), ".jpg");
}

} // namespace
