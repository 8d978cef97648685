// The OpenEXR codec (image/ExrCodec.cpp) through the public API: half and float in every channel count, the
// compression option, and files made with OpenEXR directly that ppfx never writes: tiled with mip levels,
// a data window away from the origin, luminance/chroma, subsampled and 32-bit unsigned channels, layers and
// extra channels; then truncated files, deep files and failed writes.
#include "CodecTestSupport.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfRgbaFile.h>
#include <ImfTiledOutputFile.h>
#include <OpenImageIO/imageio.h>
#include <cmath>
#include <cstring>
#include <limits>

namespace {

using namespace ppfx;
using namespace ppfx::codectest;

TEST(ExrCodecTest, RoundTripsHalfAndFloat) {
    const fs::path dir = test::scratchDir("exr-roundtrip");
    for (PixelType type : {PixelType::F16, PixelType::F32}) {
        for (int channels = 1; channels <= 4; ++channels) {
            const fs::path path =
                dir / ((type == PixelType::F16 ? "h" : "f") + std::to_string(channels) + ".exr");
            image::WriteOptions options;
            options.type = type;
            const Image back = writeAndRead(makePattern(19, 11, channels, type), path, options);
            ASSERT_EQ(back.type, type);
            EXPECT_EQ(back.encoding, Encoding::Linear);
            expectPattern(back, 19, 11, channels, type);
        }
    }
}

TEST(ExrCodecTest, KeepsExtremeValuesAndAlphaAsStored) {
    const fs::path dir = test::scratchDir("exr-extremes");
    Image f = Image::allocate(4, 1, 4, PixelType::F32, Encoding::Linear);
    f.store(0, 0, 0, 1e30f);
    f.store(1, 0, 1, -1e-30f);
    f.store(2, 0, 2, std::numeric_limits<float>::infinity());
    f.store(3, 0, 0, std::numeric_limits<float>::quiet_NaN());
    f.store(0, 0, 3, 0.0f); // colour under zero alpha stays
    f.store(1, 0, 3, 0.25f);
    image::WriteOptions options;
    options.type = PixelType::F32;
    const Image back = writeAndRead(f, dir / "f.exr", options);
    EXPECT_EQ(back.sample(0, 0, 0), 1e30f);
    EXPECT_EQ(back.sample(1, 0, 1), -1e-30f);
    EXPECT_EQ(back.sample(2, 0, 2), std::numeric_limits<float>::infinity());
    EXPECT_TRUE(std::isnan(back.sample(3, 0, 0)));
    EXPECT_EQ(back.sample(0, 0, 3), 0.0f);
    EXPECT_EQ(back.sample(1, 0, 3), 0.25f);
}

TEST(ExrCodecTest, IntegerImagesBecomeHalf) {
    const fs::path dir = test::scratchDir("exr-convert");
    const Image img = makePattern(6, 5, 3, PixelType::U16);
    const Image back = writeAndRead(img, dir / "u16.exr");
    ASSERT_EQ(back.type, PixelType::F16);
    expectPattern(back, 6, 5, 3, PixelType::U16, 1e-3f);
}

TEST(ExrCodecTest, LargeIntegerImagesConvertLikeImageStore) {
    // Above 65536 samples the conversion goes through a table of every source code; it must give what
    // Image::store gives sample by sample.
    const fs::path dir = test::scratchDir("exr-convert-large");
    for (PixelType source : {PixelType::U8, PixelType::U16}) {
        const Image img = noise(300, 200, 3, source);
        const Image back = writeAndRead(img, dir / (source == PixelType::U8 ? "u8.exr" : "u16.exr"));
        ASSERT_EQ(back.type, PixelType::F16);
        Image expected = Image::allocate(300, 200, 3, PixelType::F16, Encoding::Linear);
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

TEST(ExrCodecTest, CompressionOption) {
    const fs::path dir = test::scratchDir("exr-compression");
    const Image img = makePattern(64, 64, 3, PixelType::F16);
    std::uintmax_t none = 0;
    for (const char* c : {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab",
                          "zip:9", "dwaa:45", "PIZ", ""}) {
        image::WriteOptions options;
        options.exrCompression = c;
        std::string label = *c != '\0' ? c : "default";
        std::replace(label.begin(), label.end(), ':', '_');
        const fs::path path = dir / ("c_" + label + ".exr");
        const Image back = writeAndRead(img, path, options);
        ASSERT_EQ(back.width, 64) << c;
        const std::string name = c;
        if (name == "none") {
            none = fs::file_size(path);
        }
        // Lossless ones keep every value.
        if (name == "none" || name == "rle" || name == "zips" || name == "zip" || name == "piz" ||
            name == "zip:9" || name == "PIZ" || name.empty()) {
            expectPattern(back, 64, 64, 3, PixelType::F16);
        }
    }
    EXPECT_GT(none, 64u * 64u * 3u * 2u);
    EXPECT_LT(fs::file_size(dir / "c_zip.exr") * 4, none);
    // What the file says, read by OpenImageIO as the witness.
    for (const auto& [file, expected] : std::vector<std::pair<const char*, const char*>>{
             {"c_zip.exr", "zip"}, {"c_piz.exr", "piz"}, {"c_none.exr", "none"}, {"c_default.exr", "zip"}}) {
        auto in = OIIO::ImageInput::open((dir / file).string());
        ASSERT_TRUE(in) << file;
        EXPECT_EQ(in->spec().get_string_attribute("compression"), expected) << file;
    }
    Diagnostics diags;
    image::WriteOptions bad;
    bad.exrCompression = "lzma";
    EXPECT_FALSE(image::writeImageAtomic(img, (dir / "bad.exr").string(), diags, bad));
    EXPECT_TRUE(diags.has("PPI005")) << describe(diags);
    EXPECT_FALSE(fs::exists(dir / "bad.exr"));
}

// A tiled, mip-mapped half RGBA file whose level 0 holds the pattern.
TEST(ExrCodecTest, ReadsLevelZeroOfTiledMipMaps) {
    const fs::path dir = test::scratchDir("exr-tiled");
    const int w = 45, h = 29;
    Imf::Header header(w, h);
    header.setTileDescription(Imf::TileDescription(16, 8, Imf::MIPMAP_LEVELS, Imf::ROUND_DOWN));
    for (const char* n : {"R", "G", "B", "A"}) {
        header.channels().insert(n, Imf::Channel(Imf::HALF));
    }
    {
        Imf::TiledOutputFile out((dir / "t.exr").c_str(), header);
        for (int level = 0; level < out.numLevels(); ++level) {
            const int lw = out.levelWidth(level), lh = out.levelHeight(level);
            std::vector<Imath::half> px(static_cast<std::size_t>(lw) * lh * 4);
            for (int y = 0; y < lh; ++y) {
                for (int x = 0; x < lw; ++x) {
                    for (int c = 0; c < 4; ++c) {
                        px[(y * lw + x) * 4 + c] = level == 0 ? pattern(x, y, c, PixelType::F16) : -1.0f;
                    }
                }
            }
            Imf::FrameBuffer fb;
            const char* names[] = {"R", "G", "B", "A"};
            for (int c = 0; c < 4; ++c) {
                fb.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(px.data() + c), 8, 8 * lw));
            }
            out.setFrameBuffer(fb);
            out.writeTiles(0, out.numXTiles(level) - 1, 0, out.numYTiles(level) - 1, level);
        }
    }
    Diagnostics diags;
    const std::optional<Image> img = image::readImage((dir / "t.exr").string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->type, PixelType::F16);
    expectPattern(*img, w, h, 4, PixelType::F16);
}

// Writes float channels with the given names (the pattern in channel order) over a data window.
void writeChannels(const fs::path& path, const std::vector<std::string>& names, Imath::Box2i dataWindow,
                   Imf::PixelType type = Imf::FLOAT) {
    Imf::Header header(Imath::Box2i({0, 0}, {9, 9}), dataWindow);
    const int w = dataWindow.max.x - dataWindow.min.x + 1, h = dataWindow.max.y - dataWindow.min.y + 1;
    const std::size_t n = names.size();
    std::vector<float> fpx(static_cast<std::size_t>(w) * h * n);
    std::vector<std::uint32_t> upx(fpx.size());
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (std::size_t c = 0; c < n; ++c) {
                fpx[(y * w + x) * n + c] = pattern(x, y, static_cast<int>(c), PixelType::F32);
                upx[(y * w + x) * n + c] = static_cast<std::uint32_t>(x * 1000 + y) * 400000u;
            }
        }
    }
    Imf::FrameBuffer fb;
    char* base =
        type == Imf::UINT ? reinterpret_cast<char*>(upx.data()) : reinterpret_cast<char*>(fpx.data());
    base -=
        (static_cast<std::ptrdiff_t>(dataWindow.min.x) + static_cast<std::ptrdiff_t>(dataWindow.min.y) * w) *
        static_cast<std::ptrdiff_t>(n * 4);
    for (std::size_t c = 0; c < n; ++c) {
        header.channels().insert(names[c], Imf::Channel(type));
        fb.insert(names[c], Imf::Slice(type, base + c * 4, n * 4, n * 4 * w));
    }
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(h);
}

TEST(ExrCodecTest, TheDataWindowIsTheImage) {
    const fs::path dir = test::scratchDir("exr-window");
    writeChannels(dir / "w.exr", {"R", "G", "B"}, Imath::Box2i({-3, 2}, {6, 8}));
    Diagnostics diags;
    const std::optional<Image> img = image::readImage((dir / "w.exr").string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->type, PixelType::F32);
    expectPattern(*img, 10, 7, 3, PixelType::F32);
}

TEST(ExrCodecTest, ChannelsAreChosenByName) {
    const fs::path dir = test::scratchDir("exr-names");
    const Imath::Box2i window({0, 0}, {3, 2});
    // The file stores them sorted (A, B, G, R, Z); the image gets R, G, B, A.
    writeChannels(dir / "rgbaz.exr", {"R", "G", "B", "A", "Z"}, window);
    Diagnostics d1;
    const std::optional<Image> rgba = image::readImage((dir / "rgbaz.exr").string(), d1);
    ASSERT_TRUE(rgba) << describe(d1);
    EXPECT_TRUE(d1.has("PPI006")) << describe(d1);
    expectPattern(*rgba, 4, 3, 4, PixelType::F32);

    // Depth is not alpha: R, G, B plus Z is RGB with Z dropped.
    writeChannels(dir / "rgbz.exr", {"R", "G", "B", "Z"}, window);
    Diagnostics d2;
    const std::optional<Image> rgb = image::readImage((dir / "rgbz.exr").string(), d2);
    ASSERT_TRUE(rgb) << describe(d2);
    EXPECT_TRUE(d2.has("PPI006")) << describe(d2);
    EXPECT_NE(d2.all().front().message.find("Z"), std::string::npos);
    expectPattern(*rgb, 4, 3, 3, PixelType::F32);

    // Y and A: grey + alpha.
    writeChannels(dir / "ya.exr", {"Y", "A"}, window);
    Diagnostics d3;
    const std::optional<Image> ya = image::readImage((dir / "ya.exr").string(), d3);
    ASSERT_TRUE(ya) << describe(d3);
    EXPECT_TRUE(d3.empty()) << describe(d3);
    expectPattern(*ya, 4, 3, 2, PixelType::F32);

    // Only layered channels: the first layer's colour.
    writeChannels(dir / "layers.exr", {"diffuse.R", "diffuse.G", "diffuse.B", "specular.R"}, window);
    Diagnostics d4;
    const std::optional<Image> layered = image::readImage((dir / "layers.exr").string(), d4);
    ASSERT_TRUE(layered) << describe(d4);
    EXPECT_TRUE(d4.has("PPI006"));
    expectPattern(*layered, 4, 3, 3, PixelType::F32);

    // No colour names at all: the first channels in the file's order.
    writeChannels(dir / "depth.exr", {"depth"}, window);
    Diagnostics d5;
    const std::optional<Image> depth = image::readImage((dir / "depth.exr").string(), d5);
    ASSERT_TRUE(depth) << describe(d5);
    expectPattern(*depth, 4, 3, 1, PixelType::F32);
}

TEST(ExrCodecTest, UnsignedChannelsBecomeUnitFloats) {
    const fs::path dir = test::scratchDir("exr-uint");
    writeChannels(dir / "u.exr", {"Y"}, Imath::Box2i({0, 0}, {2, 1}), Imf::UINT);
    Diagnostics diags;
    const std::optional<Image> img = image::readImage((dir / "u.exr").string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->type, PixelType::F32);
    EXPECT_FLOAT_EQ(img->sample(2, 1, 0), static_cast<float>((2000.0 + 1.0) * 400000.0 / 4294967295.0));
    EXPECT_EQ(img->sample(0, 0, 0), 0.0f);
}

TEST(ExrCodecTest, LuminanceChromaFilesBecomeRgb) {
    const fs::path dir = test::scratchDir("exr-yc");
    const int w = 16, h = 10;
    std::vector<Imf::Rgba> px(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            // Smooth colour: chroma is stored at half resolution.
            px[y * w + x] = Imf::Rgba(0.2f + 0.02f * x, 0.5f, 0.8f - 0.03f * y, 1.0f);
        }
    }
    {
        Imf::RgbaOutputFile out((dir / "yc.exr").c_str(), w, h, Imf::WRITE_YC);
        out.setFrameBuffer(px.data(), 1, w);
        out.writePixels(h);
    }
    Diagnostics diags;
    const std::optional<Image> img = image::readImage((dir / "yc.exr").string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->channels, 3);
    ASSERT_EQ(img->type, PixelType::F16);
    for (int y = 0; y < h; y += 3) {
        for (int x = 0; x < w; x += 5) {
            EXPECT_NEAR(img->sample(x, y, 0), 0.2f + 0.02f * x, 0.03f) << x << "," << y;
            EXPECT_NEAR(img->sample(x, y, 1), 0.5f, 0.03f);
            EXPECT_NEAR(img->sample(x, y, 2), 0.8f - 0.03f * y, 0.03f);
        }
    }
}

TEST(ExrCodecTest, SubsampledChannelsAreReplicated) {
    const fs::path dir = test::scratchDir("exr-subsampled");
    const int w = 6, h = 4;
    Imf::Header header(w, h);
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    header.channels().insert("A", Imf::Channel(Imf::FLOAT, 2, 2));
    std::vector<float> y(w * h), a((w / 2) * (h / 2));
    for (int i = 0; i < w * h; ++i) {
        y[i] = static_cast<float>(i);
    }
    for (int i = 0; i < (w / 2) * (h / 2); ++i) {
        a[i] = 100.0f + static_cast<float>(i);
    }
    Imf::FrameBuffer fb;
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(y.data()), 4, 4 * w));
    fb.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(a.data()), 4, 4 * (w / 2), 2, 2));
    {
        Imf::OutputFile out((dir / "s.exr").c_str(), header);
        out.setFrameBuffer(fb);
        out.writePixels(h);
    }
    Diagnostics diags;
    const std::optional<Image> img = image::readImage((dir / "s.exr").string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    ASSERT_EQ(img->channels, 2);
    EXPECT_EQ(img->sample(5, 3, 0), 23.0f);
    EXPECT_EQ(img->sample(0, 0, 1), 100.0f);
    EXPECT_EQ(img->sample(1, 1, 1), 100.0f);
    EXPECT_EQ(img->sample(3, 0, 1), 101.0f);
    EXPECT_EQ(img->sample(5, 3, 1), 105.0f);
}

TEST(ExrCodecTest, TruncatedFilesArePPI002) {
    const fs::path dir = test::scratchDir("exr-truncated");
    for (const char* c : {"zip", "none", "piz"}) {
        image::WriteOptions options;
        options.exrCompression = c;
        Diagnostics diags;
        const fs::path good = dir / (std::string("good-") + c + ".exr");
        ASSERT_TRUE(image::writeImageAtomic(noise(40, 64, 3, PixelType::F16), good.string(), diags, options));
        expectTruncationsRefused(good, dir);
    }
}

TEST(ExrCodecTest, CorruptDataNeverCrashes) {
    const fs::path dir = test::scratchDir("exr-corrupt");
    Diagnostics diags;
    ASSERT_TRUE(
        image::writeImageAtomic(noise(40, 64, 4, PixelType::F16), (dir / "good.exr").string(), diags));
    expectCorruptionSurvived(dir / "good.exr", dir, false);
    test::writeFile(dir / "text.exr", "this is not an image");
    Diagnostics text;
    EXPECT_FALSE(image::readImage((dir / "text.exr").string(), text));
    EXPECT_TRUE(text.has("PPI002")) << describe(text);
}

// A header's claims are checked against the file before OpenEXR allocates for them (the image fuzzer's
// slowest inputs: a few hundred bytes that made it allocate gigabytes).
TEST(ExrCodecTest, HeaderClaimsBeyondTheFileAreRefusedFirst) {
    const fs::path dir = test::scratchDir("exr-header-claims");
    Diagnostics diags;
    const fs::path good = dir / "good.exr";
    ASSERT_TRUE(image::writeImageAtomic(noise(8, 8, 3, PixelType::F16), good.string(), diags));
    const std::string bytes = bytesOf(good);
    auto patched = [&](const std::string& name, std::size_t offset, std::int32_t value) {
        std::string b = bytes;
        const std::size_t at = b.find(name);
        EXPECT_NE(at, std::string::npos) << name;
        std::memcpy(&b[at + offset], &value, 4);
        return test::writeFile(dir / ("patched-" + std::to_string(value) + ".exr"), b);
    };
    // "compression\0compression\0" then the size of its one-byte value.
    Diagnostics attribute;
    EXPECT_FALSE(image::readImage(patched("compression", 24, 0x7fffffff).string(), attribute));
    EXPECT_TRUE(attribute.has("PPI002")) << describe(attribute);
    EXPECT_NE(describe(attribute).find("attribute 'compression' claims 2147483647 bytes"), std::string::npos)
        << describe(attribute);
    // OpenEXR reads a compression as one byte whatever its size says: another size is refused.
    Diagnostics fixed;
    EXPECT_FALSE(image::readImage(patched("compression", 24, 2).string(), fixed));
    EXPECT_TRUE(fixed.has("PPI002")) << describe(fixed);
    EXPECT_NE(describe(fixed).find("of type compression has 2 bytes, its content 1"), std::string::npos)
        << describe(fixed);
    // "dataWindow\0box2i\0", the size (16), then xMin, yMin, xMax, yMax.
    const fs::path wide = patched("dataWindow", 17 + 4 + 8, 1 << 30);
    image::ReadOptions small;
    small.maxImageBytes = std::uint64_t{16} << 20;
    Diagnostics large;
    EXPECT_FALSE(image::readImage(wide.string(), large, small));
    EXPECT_TRUE(large.has("PPI003")) << describe(large);
    EXPECT_NE(describe(large).find("too large (1073741825x8)"), std::string::npos) << describe(large);
    // The header cut in the middle of an attribute.
    Diagnostics cut;
    EXPECT_FALSE(image::readImage(test::writeFile(dir / "cut.exr", bytes.substr(0, 60)).string(), cut));
    EXPECT_TRUE(cut.has("PPI002")) << describe(cut);
    // The untouched file still reads.
    EXPECT_TRUE(image::readImage(good.string(), diags)) << describe(diags);
}

// A multi-part file: every header is walked (image/ExrHeaderCheck.h), the first part is the image.
TEST(ExrCodecTest, MultiPartFilesGiveTheirFirstPart) {
    const fs::path path = test::scratchDir("exr-multipart") / "two.exr";
    std::vector<Imf::Header> headers(2, Imf::Header(4, 3));
    for (int p = 0; p < 2; ++p) {
        headers[p].setName(p == 0 ? "first" : "second");
        headers[p].setType(Imf::SCANLINEIMAGE);
        headers[p].channels().insert(p == 0 ? "R" : "Y", Imf::Channel(Imf::FLOAT));
    }
    std::vector<float> px(12);
    {
        Imf::MultiPartOutputFile file(path.c_str(), headers.data(), 2);
        for (int p = 0; p < 2; ++p) {
            for (std::size_t i = 0; i < px.size(); ++i) {
                px[i] = static_cast<float>(p * 100 + static_cast<int>(i));
            }
            Imf::OutputPart part(file, p);
            Imf::FrameBuffer fb;
            fb.insert(p == 0 ? "R" : "Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(px.data()), 4, 16));
            part.setFrameBuffer(fb);
            part.writePixels(3);
        }
    }
    Diagnostics diags;
    const std::optional<Image> img = image::readImage(path.string(), diags);
    ASSERT_TRUE(img) << describe(diags);
    EXPECT_EQ(img->width, 4);
    EXPECT_EQ(img->height, 3);
    EXPECT_FLOAT_EQ(img->sample(3, 2, 0), 11.0f);
}

TEST(ExrCodecTest, DeepFilesAreUnsupportedContent) {
    // The version field's non-image bit marks deep data.
    const fs::path dir = test::scratchDir("exr-deep");
    std::string bytes = "\x76\x2f\x31\x01";
    bytes += std::string("\x02\x08\x00\x00", 4); // version 2, flag 0x800
    bytes += std::string(64, '\0');
    test::writeFile(dir / "deep.exr", bytes);
    Diagnostics diags;
    EXPECT_FALSE(image::readImage((dir / "deep.exr").string(), diags));
    EXPECT_TRUE(diags.has("PPI003")) << describe(diags);
}

TEST(ExrCodecTest, FailedWritesArePPI004AndLeaveNothing) {
    const fs::path dir = test::scratchDir("exr-fail");
    expectFailedWriteLeavesNothing(noise(600, 400, 3, PixelType::F16), "big.exr", dir);
    expectFailedWriteLeavesNothing(noise(50, 50, 3, PixelType::F16), "small.exr", dir);
    image::WriteOptions raw;
    raw.exrCompression = "none";
    expectFailedWriteLeavesNothing(noise(300, 300, 4, PixelType::F32), "raw.exr", dir, raw);
    expectUncreatableOutputIsPPI004(noise(4, 4, 3, PixelType::F16), ".exr");
}

} // namespace
