// The TIFF codec (image/TiffCodec.cpp) through the public API: 8/16-bit and float in every channel count,
// what the written tags say, files made with libtiff directly in layouts ppfx never writes (big-endian,
// tiled, planar, LZW, uint32, double, many samples), the palette variant that goes to OpenImageIO's module,
// and truncated files and failed writes.
#include "CodecTestSupport.h"
#include "TestSupport.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <tiffio.h>

namespace {

using namespace ppfx;
using namespace ppfx::codectest;

struct TiffFixture {
    int width = 5;
    int height = 4;
    int samples = 3;
    int bits = 8;
    int format = SAMPLEFORMAT_UINT;
    int photometric = PHOTOMETRIC_RGB;
    int planar = PLANARCONFIG_CONTIG;
    int compression = COMPRESSION_NONE;
    bool bigEndian = false;
    int tileSize = 0; // 0: strips of 2 rows
    std::vector<std::uint16_t> extra;
};

// The value stored at (x, y, s): the pattern for U8/U16 and floats, and a wide spread for uint32.
double fixtureValue(int x, int y, int s, const TiffFixture& f) {
    if (f.format == SAMPLEFORMAT_IEEEFP) {
        return pattern(x, y, s, PixelType::F32);
    }
    if (f.bits == 32) {
        return static_cast<double>((x * 7 + y * 3 + s) * 100000000u);
    }
    return std::lround(pattern(x, y, s, f.bits == 8 ? PixelType::U8 : PixelType::U16) *
                       (f.bits == 8 ? 255.0 : 65535.0));
}

void putSample(unsigned char* dst, double v, const TiffFixture& f) {
    if (f.format == SAMPLEFORMAT_IEEEFP && f.bits == 64) {
        std::memcpy(dst, &v, 8);
    } else if (f.format == SAMPLEFORMAT_IEEEFP) {
        const auto x = static_cast<float>(v);
        std::memcpy(dst, &x, 4);
    } else if (f.bits == 32) {
        const auto x = static_cast<std::uint32_t>(v);
        std::memcpy(dst, &x, 4);
    } else if (f.bits == 16) {
        const auto x = static_cast<std::uint16_t>(v);
        std::memcpy(dst, &x, 2);
    } else {
        *dst = static_cast<unsigned char>(v);
    }
}

void writeFixture(const fs::path& path, const TiffFixture& f) {
    TIFF* tif = TIFFOpen(path.c_str(), f.bigEndian ? "wb" : "wl");
    ASSERT_NE(tif, nullptr);
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, f.width);
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, f.height);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, f.samples);
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, f.bits);
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, f.format);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, f.photometric);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, f.planar);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, f.compression);
    if (!f.extra.empty()) {
        TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, static_cast<int>(f.extra.size()), f.extra.data());
    }
    const std::size_t bytes = f.bits / 8;
    const bool planar = f.planar == PLANARCONFIG_SEPARATE;
    const int perChunk = planar ? 1 : f.samples;
    if (f.tileSize > 0) {
        TIFFSetField(tif, TIFFTAG_TILEWIDTH, f.tileSize);
        TIFFSetField(tif, TIFFTAG_TILELENGTH, f.tileSize);
        std::vector<unsigned char> tile(static_cast<std::size_t>(TIFFTileSize(tif)));
        for (int plane = 0; plane < (planar ? f.samples : 1); ++plane) {
            for (int ty = 0; ty < f.height; ty += f.tileSize) {
                for (int tx = 0; tx < f.width; tx += f.tileSize) {
                    std::fill(tile.begin(), tile.end(), 0);
                    for (int y = 0; y < f.tileSize && ty + y < f.height; ++y) {
                        for (int x = 0; x < f.tileSize && tx + x < f.width; ++x) {
                            for (int s = 0; s < perChunk; ++s) {
                                putSample(tile.data() + ((y * f.tileSize + x) * perChunk + s) * bytes,
                                          fixtureValue(tx + x, ty + y, planar ? plane : s, f), f);
                            }
                        }
                    }
                    ASSERT_GE(TIFFWriteTile(tif, tile.data(), tx, ty, 0, static_cast<std::uint16_t>(plane)),
                              0);
                }
            }
        }
    } else {
        TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, 2);
        std::vector<unsigned char> row(static_cast<std::size_t>(f.width) * perChunk * bytes);
        for (int plane = 0; plane < (planar ? f.samples : 1); ++plane) {
            for (int y = 0; y < f.height; ++y) {
                for (int x = 0; x < f.width; ++x) {
                    for (int s = 0; s < perChunk; ++s) {
                        putSample(row.data() + (x * perChunk + s) * bytes,
                                  fixtureValue(x, y, planar ? plane : s, f), f);
                    }
                }
                ASSERT_GE(TIFFWriteScanline(tif, row.data(), y, static_cast<std::uint16_t>(plane)), 0);
            }
        }
    }
    TIFFClose(tif);
}

// What ppfx reads for a fixture value: unsigned integers as unorm, uint32 as [0, 1] floats.
float expectedValue(int x, int y, int s, const TiffFixture& f) {
    const double v = fixtureValue(x, y, s, f);
    if (f.format == SAMPLEFORMAT_IEEEFP) {
        return static_cast<float>(v);
    }
    return static_cast<float>(v / (f.bits == 8 ? 255.0 : f.bits == 16 ? 65535.0 : 4294967295.0));
}

void expectFixture(const fs::path& path, const TiffFixture& f, PixelType type, int channels) {
    Diagnostics diags;
    const std::optional<Image> img = image::readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->type, type);
    ASSERT_EQ(img->width, f.width);
    ASSERT_EQ(img->height, f.height);
    ASSERT_EQ(img->channels, channels);
    for (int y = 0; y < f.height; ++y) {
        for (int x = 0; x < f.width; ++x) {
            for (int c = 0; c < channels; ++c) {
                ASSERT_NEAR(img->sample(x, y, c), expectedValue(x, y, c, f), 1e-6f)
                    << x << "," << y << "," << c;
            }
        }
    }
}

TEST(TiffCodecTest, RoundTripsEveryTypeAndLayout) {
    const fs::path dir = test::scratchDir("tiff-roundtrip");
    for (PixelType type : {PixelType::U8, PixelType::U16, PixelType::F32}) {
        for (int channels = 1; channels <= 4; ++channels) {
            const fs::path path = dir / ("t" + std::to_string(static_cast<int>(type)) + "c" +
                                         std::to_string(channels) + ".tif");
            image::WriteOptions options;
            options.type = type;
            const Image back = writeAndRead(makePattern(23, 17, channels, type), path, options);
            ASSERT_EQ(back.type, type);
            EXPECT_EQ(back.encoding, image::fileEncoding(type));
            expectPattern(back, 23, 17, channels, type);
        }
    }
    // Half is stored as float, values unchanged.
    image::WriteOptions half;
    half.type = PixelType::F16;
    const Image h = writeAndRead(makePattern(9, 5, 3, PixelType::F16), dir / "half.tiff", half);
    EXPECT_EQ(h.type, PixelType::F32);
    expectPattern(h, 9, 5, 3, PixelType::F16);
}

TEST(TiffCodecTest, WrittenTagsSayWhatTheFileHolds) {
    const fs::path dir = test::scratchDir("tiff-tags");
    Diagnostics diags;
    ASSERT_TRUE(
        image::writeImageAtomic(makePattern(600, 300, 4, PixelType::U16), (dir / "a.tif").string(), diags));
    image::WriteOptions f32;
    f32.type = PixelType::F32;
    ASSERT_TRUE(
        image::writeImageAtomic(makePattern(8, 8, 2, PixelType::F32), (dir / "f.tif").string(), diags, f32));
    TIFF* tif = TIFFOpen((dir / "a.tif").c_str(), "r");
    ASSERT_NE(tif, nullptr);
    std::uint16_t v = 0, count = 0;
    std::uint16_t* extra = nullptr;
    std::uint32_t rows = 0;
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_COMPRESSION, &v) && v == COMPRESSION_ADOBE_DEFLATE);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_PREDICTOR, &v) && v == PREDICTOR_HORIZONTAL);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &v) && v == PHOTOMETRIC_RGB);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &v) && v == 16);
    ASSERT_TRUE(TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &count, &extra));
    ASSERT_EQ(count, 1);
    EXPECT_EQ(extra[0], EXTRASAMPLE_UNASSALPHA);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_ROWSPERSTRIP, &rows));
    EXPECT_GT(rows, 1u);
    EXPECT_LT(rows, 300u);
    TIFFClose(tif);
    tif = TIFFOpen((dir / "f.tif").c_str(), "r");
    ASSERT_NE(tif, nullptr);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_SAMPLEFORMAT, &v) && v == SAMPLEFORMAT_IEEEFP);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_PREDICTOR, &v) && v == PREDICTOR_FLOATINGPOINT);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &v) && v == PHOTOMETRIC_MINISBLACK);
    TIFFClose(tif);
}

TEST(TiffCodecTest, AlphaIsKeptAsStored) {
    const fs::path dir = test::scratchDir("tiff-alpha");
    for (PixelType type : {PixelType::U8, PixelType::U16, PixelType::F32}) {
        Image img = Image::allocate(2, 1, 4, type, image::fileEncoding(type));
        for (int c = 0; c < 3; ++c) {
            img.store(0, 0, c, 0.25f * (c + 1));
            img.store(1, 0, c, 0.125f * (c + 1));
        }
        img.store(0, 0, 3, 0.0f);
        img.store(1, 0, 3, 0.5f);
        image::WriteOptions options;
        options.type = type;
        const Image back =
            writeAndRead(img, dir / ("a" + std::to_string(static_cast<int>(type)) + ".tif"), options);
        expectSameValues(back, img);
    }
}

TEST(TiffCodecTest, ReadsLayoutsOtherWritersUse) {
    const fs::path dir = test::scratchDir("tiff-layouts");
    TiffFixture big;
    big.bits = 16;
    big.bigEndian = true;
    writeFixture(dir / "big.tif", big);
    expectFixture(dir / "big.tif", big, PixelType::U16, 3);

    TiffFixture tiled;
    tiled.width = 37;
    tiled.height = 21;
    tiled.samples = 4;
    tiled.extra = {EXTRASAMPLE_ASSOCALPHA};
    tiled.planar = PLANARCONFIG_SEPARATE;
    tiled.tileSize = 16;
    tiled.compression = COMPRESSION_LZW;
    writeFixture(dir / "tiled.tif", tiled);
    expectFixture(dir / "tiled.tif", tiled, PixelType::U8, 4);

    TiffFixture planarStrips = tiled;
    planarStrips.tileSize = 0;
    planarStrips.compression = COMPRESSION_ADOBE_DEFLATE;
    planarStrips.bits = 16;
    writeFixture(dir / "planar.tif", planarStrips);
    expectFixture(dir / "planar.tif", planarStrips, PixelType::U16, 4);

    TiffFixture wide;
    wide.samples = 1;
    wide.photometric = PHOTOMETRIC_MINISBLACK;
    wide.bits = 32;
    writeFixture(dir / "u32.tif", wide);
    expectFixture(dir / "u32.tif", wide, PixelType::F32, 1);

    TiffFixture dbl = wide;
    dbl.format = SAMPLEFORMAT_IEEEFP;
    dbl.bits = 64;
    dbl.bigEndian = true;
    writeFixture(dir / "f64.tif", dbl);
    expectFixture(dir / "f64.tif", dbl, PixelType::F32, 1);

    TiffFixture half = wide;
    half.format = SAMPLEFORMAT_IEEEFP;
    half.bits = 16;
    half.samples = 3;
    half.photometric = PHOTOMETRIC_RGB;
    // 16-bit float samples: the half patterns of the float values.
    {
        TIFF* tif = TIFFOpen((dir / "f16.tif").c_str(), "w");
        ASSERT_NE(tif, nullptr);
        TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, half.width);
        TIFFSetField(tif, TIFFTAG_IMAGELENGTH, half.height);
        TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 3);
        TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 16);
        TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_IEEEFP);
        TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
        TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
        for (int y = 0; y < half.height; ++y) {
            std::vector<std::uint16_t> row;
            for (int x = 0; x < half.width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    row.push_back(image::floatToHalf(pattern(x, y, c, PixelType::F16)));
                }
            }
            ASSERT_GE(TIFFWriteScanline(tif, row.data(), y, 0), 0);
        }
        TIFFClose(tif);
    }
    expectFixture(dir / "f16.tif", half, PixelType::F16, 3);
}

TEST(TiffCodecTest, ExtraSamplesBeyondFourAreDroppedWithWarning) {
    const fs::path dir = test::scratchDir("tiff-extra");
    TiffFixture six;
    six.samples = 6;
    six.extra = {EXTRASAMPLE_UNASSALPHA, EXTRASAMPLE_UNSPECIFIED, EXTRASAMPLE_UNSPECIFIED};
    writeFixture(dir / "six.tif", six);
    Diagnostics diags;
    const std::optional<Image> img = image::readImage((dir / "six.tif").string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    EXPECT_FALSE(diags.hasErrors());
    EXPECT_TRUE(diags.has("PPI006")) << describe(diags);
    ASSERT_EQ(img->channels, 4);
    EXPECT_EQ(img->sample(3, 2, 3), expectedValue(3, 2, 3, six));
    EXPECT_EQ(img->sample(4, 3, 0), expectedValue(4, 3, 0, six));
}

TEST(TiffCodecTest, PaletteFilesGoThroughTheOpenImageIOModule) {
    const fs::path dir = test::scratchDir("tiff-palette");
    const fs::path path = dir / "pal.tif";
    {
        TIFF* tif = TIFFOpen(path.c_str(), "w");
        ASSERT_NE(tif, nullptr);
        TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, 2);
        TIFFSetField(tif, TIFFTAG_IMAGELENGTH, 1);
        TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 1);
        TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
        TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_PALETTE);
        std::vector<std::uint16_t> r(256, 0), g(256, 0), b(256, 0);
        r[1] = 65535;
        g[2] = 65535;
        b[2] = 32896; // 128 * 257
        TIFFSetField(tif, TIFFTAG_COLORMAP, r.data(), g.data(), b.data());
        const unsigned char row[2] = {1, 2};
        ASSERT_GE(TIFFWriteScanline(tif, const_cast<unsigned char*>(row), 0, 0), 0);
        TIFFClose(tif);
    }
    Diagnostics diags;
    const std::optional<Image> img = image::readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->channels, 3);
    EXPECT_EQ(img->sample(0, 0, 0), 1.0f);
    EXPECT_EQ(img->sample(0, 0, 1), 0.0f);
    EXPECT_EQ(img->sample(1, 0, 1), 1.0f);
    EXPECT_NEAR(img->sample(1, 0, 2), 128.0f / 255.0f, 1e-6f);
}

TEST(TiffCodecTest, TruncatedFilesArePPI002) {
    const fs::path dir = test::scratchDir("tiff-truncated");
    Diagnostics diags;
    ASSERT_TRUE(image::writeImageAtomic(noise(64, 40, 3, PixelType::U8), (dir / "good.tif").string(), diags));
    expectTruncationsRefused(dir / "good.tif", dir);
    // libtiff (and so ppfx) writes the directory last, so a cut loses it; other writers put it first, and
    // then a cut leaves a valid directory whose strip is short. A 64x40 grey file made by hand that way:
    const std::uint32_t w = 64, h = 40;
    std::string bytes("II*\0", 4);
    auto u16 = [&](std::uint16_t v) { bytes.append(reinterpret_cast<const char*>(&v), 2); };
    auto u32 = [&](std::uint32_t v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
    u32(8); // the directory follows the header
    const std::uint16_t entries = 9;
    const std::uint32_t dataOffset = 8 + 2 + entries * 12 + 4;
    u16(entries);
    const std::uint32_t tags[9][3] = {{256, 4, w}, {257, 4, h}, {258, 3, 8},
                                      {259, 3, 1}, {262, 3, 1}, {273, 4, dataOffset},
                                      {277, 3, 1}, {278, 4, h}, {279, 4, w * h}};
    for (const auto& t : tags) {
        u16(static_cast<std::uint16_t>(t[0]));
        u16(static_cast<std::uint16_t>(t[1]));
        u32(1);
        if (t[1] == 3) {
            u16(static_cast<std::uint16_t>(t[2]));
            u16(0);
        } else {
            u32(t[2]);
        }
    }
    u32(0); // no next directory
    for (std::uint32_t i = 0; i < w * h; ++i) {
        bytes.push_back(static_cast<char>(i * 7));
    }
    test::writeFile(dir / "first.tif", bytes);
    Diagnostics whole;
    const std::optional<Image> img = image::readImage((dir / "first.tif").string(), whole);
    ASSERT_TRUE(img) << describe(whole);
    EXPECT_EQ(img->sample(5, 1, 0), static_cast<float>(static_cast<unsigned char>((64 + 5) * 7)) / 255.0f);
    test::writeFile(dir / "first-cut.tif", bytes.substr(0, bytes.size() - 100));
    Diagnostics cut;
    EXPECT_FALSE(image::readImage((dir / "first-cut.tif").string(), cut));
    EXPECT_TRUE(cut.has("PPI002")) << describe(cut);
}

TEST(TiffCodecTest, CorruptDataNeverCrashes) {
    const fs::path dir = test::scratchDir("tiff-corrupt");
    Diagnostics diags;
    ASSERT_TRUE(
        image::writeImageAtomic(noise(64, 40, 3, PixelType::U16), (dir / "good.tif").string(), diags));
    expectCorruptionSurvived(dir / "good.tif", dir, false);
    for (const std::string& text :
         {std::string("II*\0garbage follows", 19), std::string("MM\0*\xff\xff\xff\xff", 8), std::string()}) {
        test::writeFile(dir / "bad.tif", text);
        Diagnostics bad;
        EXPECT_FALSE(image::readImage((dir / "bad.tif").string(), bad));
        EXPECT_TRUE(bad.has("PPI002")) << describe(bad);
    }
}

// The image fuzzer's input (tests/fuzz/corpus/image/regression-65025-samples.tif): an 8x28778 grey image
// with 65024 extra samples, whose one strip would take 60 GB. Within a bound it is refused before anything is
// allocated, and so it is with the default bound (16 GiB); under a bound above 60 GB the strip is allocated
// unzeroed and the short data refused (or the allocation refused), neither crashing nor touching 60 GB.
TEST(TiffCodecTest, AStripBeyondTheBoundIsRefusedBeforeItIsAllocated) {
    const fs::path file = test::sourceDir() / "tests/fuzz/corpus/image/regression-65025-samples.tif";
    image::ReadOptions bounded;
    bounded.maxImageBytes = std::uint64_t{16} << 20;
    Diagnostics small;
    EXPECT_FALSE(image::readImage(file.string(), small, bounded));
    EXPECT_TRUE(small.has("PPI003")) << describe(small);
    EXPECT_NE(describe(small).find("bytes in one strip or tile"), std::string::npos) << describe(small);
    Diagnostics byDefault;
    EXPECT_FALSE(image::readImage(file.string(), byDefault));
    EXPECT_TRUE(byDefault.has("PPI003")) << describe(byDefault);
    if (test::kAddressSanitizer) {
        // AddressSanitizer's operator new cannot fail with bad_alloc: it aborts on 60 GB whatever its
        // options.
        return;
    }
    image::ReadOptions huge;
    huge.maxImageBytes = std::uint64_t{1} << 40;
    Diagnostics unbounded;
    EXPECT_FALSE(image::readImage(file.string(), unbounded, huge));
    EXPECT_TRUE(unbounded.has("PPI002") || unbounded.has("PPI001")) << describe(unbounded);
}

TEST(TiffCodecTest, FailedWritesArePPI004AndLeaveNothing) {
    const fs::path dir = test::scratchDir("tiff-fail");
    expectFailedWriteLeavesNothing(noise(600, 400, 3, PixelType::U8), "big.tif", dir);
    expectFailedWriteLeavesNothing(noise(50, 50, 3, PixelType::U16), "small.tif", dir);
    expectUncreatableOutputIsPPI004(noise(4, 4, 3, PixelType::U8), ".tif");
}

} // namespace
