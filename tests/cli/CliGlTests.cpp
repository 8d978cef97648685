// End-to-end tests of `ppfx apply`, `ppfx check --compile` and `ppfx explain` that need a GL context
// (llvmpipe here): the built binary runs as a child process on small images written by the test, and the
// output files are read back and compared pixel by pixel with values computed from the effect's formula.
#include "CliSupport.h"
#include "image/Colour.h"
#include "image/ImageFile.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;
using image::Encoding;
using image::PixelType;

// ---------------------------------------------------------------------------------------------------------------
// Inputs and comparisons

constexpr int kW = 8;
constexpr int kH = 4;

// A pattern of distinct 8-bit codes per pixel and channel (0 and 255 included).
int code8(int x, int y, int c) {
    if (x == 0 && y == 0) {
        return 0;
    }
    if (x == 1 && y == 0) {
        return 255;
    }
    return (x * 37 + y * 59 + c * 101 + 13) % 256;
}
float pattern8(int x, int y, int c) {
    return static_cast<float>(code8(x, y, c)) / 255.0f;
}
// A 16-bit pattern that is not a multiple of 257 (so it is not an 8-bit value in disguise).
float pattern16(int x, int y, int c) {
    return static_cast<float>((x * 4099 + y * 12011 + c * 20021 + 300) % 65536) / 65535.0f;
}
// Linear values, 0.25 and 2.0 among them.
float patternLinear(int x, int y, int c) {
    static const float values[] = {0.25f, 2.0f, 0.0f, 1.0f, 0.5f, 0.125f, 4.0f, 0.75f, 0.0625f, 1.5f};
    return values[(x + y * kW + c * 3) % 10];
}
// A flat colour, for JPEG (lossy): decoded within a code or two of what was stored.
float flatColour(int, int, int c) {
    static const float v[] = {200.0f / 255.0f, 100.0f / 255.0f, 50.0f / 255.0f, 1.0f};
    return v[c];
}

// Compares every pixel of img with expected(x, y, c) within tol(expected value); at most a few mismatches are
// printed.
::testing::AssertionResult pixelsMatch(const image::Image& img,
                                       const std::function<double(int, int, int)>& expected,
                                       const std::function<double(double)>& tol) {
    int bad = 0;
    std::ostringstream msg;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            for (int c = 0; c < img.channels; ++c) {
                const double e = expected(x, y, c);
                const double v = img.sample(x, y, c);
                if (!(std::fabs(v - e) <= tol(e))) {
                    if (++bad <= 6) {
                        msg << "  (" << x << "," << y << ") channel " << c << ": got " << v << ", expected "
                            << e << " (tolerance " << tol(e) << ")\n";
                    }
                }
            }
        }
    }
    if (bad == 0) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << bad << " channel value(s) differ:\n" << msg.str();
}

std::function<double(double)> absTol(double t) {
    return [t](double) { return t; };
}

// 8-bit code of an unorm value.
int toCode8(double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

class ApplyTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = scratchDir(std::string("cli-") + info->test_suite_name() + "-" + info->name());
        floatChain_ = writeChain(dir_ / "FloatInverse.pp", "R16G16B16A16F", {"PostProcess/ColorInverse.mat"});
    }

    // Runs ppfx apply and asserts success; returns the output read back.
    std::optional<image::Image> apply(const std::vector<fs::path>& chains, const fs::path& in,
                                      const fs::path& out, std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"apply"};
        for (const fs::path& c : chains) {
            args.push_back(c.string());
        }
        args.insert(args.end(), {"-i", in.string(), "-o", out.string()});
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult r = runPpfx(args);
        EXPECT_EQ(r.exitCode, 0) << describe(args, r);
        if (r.exitCode != 0) {
            return std::nullopt;
        }
        EXPECT_TRUE(fs::exists(out)) << describe(args, r);
        return readTestImage(out);
    }

    fs::path dir_;
    fs::path floatChain_;
};

void expectShape(const image::Image& img, int w, int h, int channels, PixelType type) {
    EXPECT_EQ(img.width, w);
    EXPECT_EQ(img.height, h);
    EXPECT_EQ(img.channels, channels);
    EXPECT_EQ(img.type, type) << "got " << image::pixelTypeName(img.type) << ", expected "
                              << image::pixelTypeName(type);
}

// ---------------------------------------------------------------------------------------------------------------
// Every file type as input

TEST_F(ApplyTest, InversePng8IsExact) {
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, kW, kH, 3, PixelType::U8, Encoding::Srgb, pattern8));
    const auto out = apply({effect("Inverse.pp")}, in, dir_ / "out.png");
    ASSERT_TRUE(out);
    expectShape(*out, kW, kH, 3, PixelType::U8);
    EXPECT_TRUE(pixelsMatch(
        *out, [](int x, int y, int c) { return (255 - code8(x, y, c)) / 255.0; }, absTol(0.25 / 255)));
}

TEST_F(ApplyTest, InversePng16Input) {
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, kW, kH, 3, PixelType::U16, Encoding::Srgb, pattern16));
    const auto out = apply({effect("Inverse.pp")}, in, dir_ / "out.png");
    ASSERT_TRUE(out);
    // A 16-bit PNG input gives a 16-bit PNG by default; the R8G8B8 chain quantizes to 8 bits.
    expectShape(*out, kW, kH, 3, PixelType::U16);
    EXPECT_TRUE(pixelsMatch(
        *out, [](int x, int y, int c) { return 1.0 - pattern16(x, y, c); }, absTol(1.0 / 255)));
}

TEST_F(ApplyTest, InverseJpegInput) {
    const fs::path in = dir_ / "in.jpg";
    ASSERT_TRUE(writeTestImage(in, 16, 16, 3, PixelType::U8, Encoding::Srgb, pattern8));
    const auto decoded = readTestImage(in);
    ASSERT_TRUE(decoded);
    const auto out = apply({effect("Inverse.pp")}, in, dir_ / "out.png");
    ASSERT_TRUE(out);
    expectShape(*out, 16, 16, 3, PixelType::U8);
    // Exact against the decoded input: the chain sees what the decoder gives.
    EXPECT_TRUE(pixelsMatch(
        *out, [&](int x, int y, int c) { return 1.0 - decoded->sample(x, y, c); }, absTol(0.25 / 255)));
}

TEST_F(ApplyTest, InverseTiff8And16Input) {
    for (PixelType t : {PixelType::U8, PixelType::U16}) {
        SCOPED_TRACE(image::pixelTypeName(t));
        const fs::path in = dir_ / (std::string("in-") + image::pixelTypeName(t) + ".tif");
        ASSERT_TRUE(
            writeTestImage(in, kW, kH, 3, t, Encoding::Srgb, t == PixelType::U8 ? pattern8 : pattern16));
        const fs::path outPath = dir_ / (std::string("out-") + image::pixelTypeName(t) + ".tif");
        const auto out = apply({effect("Inverse.pp")}, in, outPath);
        ASSERT_TRUE(out);
        expectShape(*out, kW, kH, 3, t); // TIFF keeps the input's type by default
        if (t == PixelType::U8) {
            EXPECT_TRUE(pixelsMatch(
                *out, [](int x, int y, int c) { return (255 - code8(x, y, c)) / 255.0; },
                absTol(0.25 / 255)));
        } else {
            EXPECT_TRUE(pixelsMatch(
                *out, [](int x, int y, int c) { return 1.0 - pattern16(x, y, c); }, absTol(1.0 / 255)));
        }
    }
}

// Half precision of an RGBA16F target, plus a little for the conversions.
std::function<double(double)> halfTol() {
    return [](double e) { return std::fabs(e) * 1.0 / 1024.0 + 1e-4; };
}

TEST_F(ApplyTest, FloatChainExrHalfAndFloatInputs) {
    for (PixelType t : {PixelType::F16, PixelType::F32}) {
        SCOPED_TRACE(image::pixelTypeName(t));
        const fs::path in = dir_ / (std::string("in-") + image::pixelTypeName(t) + ".exr");
        ASSERT_TRUE(writeTestImage(in, kW, kH, 3, t, Encoding::Linear, patternLinear));
        const fs::path outPath = dir_ / (std::string("out-") + image::pixelTypeName(t) + ".exr");
        const auto out = apply({floatChain_}, in, outPath, {"--depth", "half"});
        ASSERT_TRUE(out);
        expectShape(*out, kW, kH, 3, PixelType::F16);
        // Linear light: 1 - in, so 0.25 -> 0.75 and 2.0 -> -1.0 (negative values survive a float chain).
        EXPECT_TRUE(pixelsMatch(
            *out, [](int x, int y, int c) { return 1.0 - patternLinear(x, y, c); }, halfTol()));
        // Pixel (0,0) channel 0 holds 0.25, (1,0) channel 0 holds 2.0: exact in half.
        EXPECT_EQ(out->sample(0, 0, 0), 0.75f);
        EXPECT_EQ(out->sample(1, 0, 0), -1.0f);
    }
}

TEST_F(ApplyTest, FloatChainHdrAndFloatTiffInputs) {
    for (const char* ext : {".hdr", ".tif"}) {
        SCOPED_TRACE(ext);
        const fs::path in = dir_ / (std::string("in") + ext);
        ASSERT_TRUE(writeTestImage(in, kW, kH, 3, PixelType::F32, Encoding::Linear, patternLinear));
        const auto stored = readTestImage(in); // RGBE rounds; compare against what the file holds
        ASSERT_TRUE(stored);
        EXPECT_EQ(stored->type, PixelType::F32);
        const auto out =
            apply({floatChain_}, in, dir_ / (std::string("out-") + (ext + 1) + ".exr"), {"--depth", "float"});
        ASSERT_TRUE(out);
        expectShape(*out, kW, kH, 3, PixelType::F32);
        EXPECT_TRUE(pixelsMatch(
            *out, [&](int x, int y, int c) { return 1.0 - stored->sample(x, y, c); }, halfTol()));
    }
}

TEST_F(ApplyTest, FloatChainOnSrgbPngGoesThroughLinearLight) {
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, kW, kH, 3, PixelType::U8, Encoding::Srgb, pattern8));
    const auto out = apply({floatChain_}, in, dir_ / "out.png");
    ASSERT_TRUE(out);
    expectShape(*out, kW, kH, 3, PixelType::U8);
    // sRGB -> linear -> 1 - x -> sRGB, within one code.
    EXPECT_TRUE(pixelsMatch(
        *out,
        [](int x, int y, int c) {
            const double lin = image::srgbToLinear(code8(x, y, c) / 255.0);
            return toCode8(image::linearToSrgb(1.0 - lin)) / 255.0;
        },
        absTol(1.0 / 255 + 1e-6)));
}

// ---------------------------------------------------------------------------------------------------------------
// Every file type as output

struct OutputCase {
    std::string name;
    std::string ext;
    std::string depth; // empty: the default
    PixelType type;
    int channels;
};

std::string caseName(const ::testing::TestParamInfo<OutputCase>& i) {
    return i.param.name;
}

// gtest prints parameters with this instead of their bytes.
void PrintTo(const OutputCase& c, std::ostream* os) {
    *os << c.name << " (" << c.ext << (c.depth.empty() ? "" : " --depth " + c.depth) << ")";
}

const std::vector<OutputCase> kOutputs = {
    {"png8", ".png", "", PixelType::U8, 3},           {"png16", ".png", "16", PixelType::U16, 3},
    {"jpeg", ".jpg", "", PixelType::U8, 3},           {"exrhalf", ".exr", "half", PixelType::F16, 3},
    {"exrfloat", ".exr", "float", PixelType::F32, 3}, {"hdr", ".hdr", "", PixelType::F32, 3},
    {"tif8", ".tif", "8", PixelType::U8, 3},          {"tif16", ".tif", "16", PixelType::U16, 3},
    {"tiffloat", ".tif", "float", PixelType::F32, 3},
};

// Tolerance of an output file type for an expected value in that file's units.
std::function<double(double)> outputTol(const OutputCase& oc) {
    if (oc.ext == ".jpg") {
        return absTol(4.0 / 255);
    }
    if (oc.ext == ".hdr") {
        // RGBE: 8 mantissa bits with an exponent shared by the three channels, so the step of every channel
        // is set by the pixel's largest one (at most 1.0 in these tests).
        return absTol(1.0 / 128);
    }
    if (oc.type == PixelType::U8) {
        return absTol(0.5 / 255 + 1e-6);
    }
    if (oc.type == PixelType::U16) {
        return absTol(1.0 / 65535 + 1e-6);
    }
    return halfTol();
}

class OutputTypeTest : public ApplyTest, public ::testing::WithParamInterface<OutputCase> {};

// The 8-bit chain on an sRGB PNG: out = 255 - in as stored values; a float file stores them in linear light.
TEST_P(OutputTypeTest, EightBitChain) {
    const OutputCase& oc = GetParam();
    const bool jpeg = oc.ext == ".jpg";
    const auto value = jpeg ? flatColour : pattern8;
    const int w = jpeg ? 16 : kW;
    const int h = jpeg ? 16 : kH;
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, w, h, 3, PixelType::U8, Encoding::Srgb, value));
    std::vector<std::string> extra;
    if (!oc.depth.empty()) {
        extra = {"--depth", oc.depth};
    }
    const auto out = apply({effect("Inverse.pp")}, in, dir_ / ("out" + oc.ext), extra);
    ASSERT_TRUE(out);
    expectShape(*out, w, h, oc.channels, oc.type);
    const bool linearFile = image::isFloat(oc.type);
    EXPECT_TRUE(pixelsMatch(
        *out,
        [&](int x, int y, int c) {
            const double inverted = (255 - toCode8(value(x, y, c))) / 255.0;
            return linearFile ? image::srgbToLinear(inverted) : inverted;
        },
        outputTol(oc)));
}

// The float chain on a linear EXR: out = 1 - in in linear light, encoded for the file (negative values clamp
// where the file cannot hold them).
TEST_P(OutputTypeTest, FloatChain) {
    const OutputCase& oc = GetParam();
    const fs::path in = dir_ / "in.exr";
    ASSERT_TRUE(writeTestImage(in, 16, 16, 3, PixelType::F32, Encoding::Linear, [&](int x, int y, int c) {
        return oc.ext == ".jpg" ? 0.25f + 0.25f * c : patternLinear(x % kW, y % kH, c);
    }));
    std::vector<std::string> extra;
    if (!oc.depth.empty()) {
        extra = {"--depth", oc.depth};
    }
    const auto out = apply({floatChain_}, in, dir_ / ("out" + oc.ext), extra);
    ASSERT_TRUE(out);
    expectShape(*out, 16, 16, oc.channels, oc.type);
    const bool linearFile = image::isFloat(oc.type);
    const bool signedFile = linearFile && oc.ext != ".hdr";
    EXPECT_TRUE(pixelsMatch(
        *out,
        [&](int x, int y, int c) {
            const double inv = 1.0 - (oc.ext == ".jpg" ? 0.25 + 0.25 * c : patternLinear(x % kW, y % kH, c));
            if (signedFile) {
                return inv;
            }
            if (linearFile) {
                return std::max(inv, 0.0);
            }
            return image::linearToSrgb(std::clamp(inv, 0.0, 1.0));
        },
        linearFile                 ? outputTol(oc)
        : oc.ext == ".jpg"         ? absTol(5.0 / 255)
        : oc.type == PixelType::U8 ? absTol(1.0 / 255 + 1e-6)
                                   : absTol(2e-3)));
    if (signedFile) {
        EXPECT_EQ(out->sample(1, 0, 0), -1.0f) << "2.0 inverted in linear light";
        EXPECT_EQ(out->sample(0, 0, 0), 0.75f) << "0.25 inverted in linear light";
    }
}

INSTANTIATE_TEST_SUITE_P(Files, OutputTypeTest, ::testing::ValuesIn(kOutputs), caseName);

TEST_F(ApplyTest, AlphaIsKeptByAnAlphaChainAndDroppedByAnRgbChain) {
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, kW, kH, 4, PixelType::U8, Encoding::Srgb, pattern8));
    const fs::path rgba = writeChain(dir_ / "InverseRGBA.pp", "R8G8B8A8", {"PostProcess/ColorInverse.mat"});
    const auto withAlpha = apply({rgba}, in, dir_ / "rgba.png");
    ASSERT_TRUE(withAlpha);
    expectShape(*withAlpha, kW, kH, 4, PixelType::U8);
    EXPECT_TRUE(pixelsMatch(
        *withAlpha,
        [](int x, int y, int c) { return (c == 3 ? code8(x, y, c) : 255 - code8(x, y, c)) / 255.0; },
        absTol(0.25 / 255)));
    const auto noAlpha = apply({effect("Inverse.pp")}, in, dir_ / "rgb.png");
    ASSERT_TRUE(noAlpha);
    expectShape(*noAlpha, kW, kH, 3, PixelType::U8);
    // JPEG cannot store alpha.
    const auto jpeg = apply({rgba}, in, dir_ / "rgba.jpg");
    ASSERT_TRUE(jpeg);
    EXPECT_EQ(jpeg->channels, 3);
}

// ---------------------------------------------------------------------------------------------------------------
// The seed's example chain, the clock, parameters, several chains

TEST_F(ApplyTest, SeedExampleOnThePhoto) {
    const fs::path photo = sharedDataDir() / "ldr" / "photos" / "tahoe-gps.jpg";
    if (!fs::exists(photo)) {
        GTEST_SKIP() << "the shared photo " << photo << " is absent (the synthetic-image test still runs)";
    }
    const auto in = readTestImage(photo);
    ASSERT_TRUE(in);
    const auto out =
        apply({effect("SeedExample.pp")}, photo, dir_ / "out.png", {"--time", "1.5", "--seed", "3"});
    ASSERT_TRUE(out);
    expectShape(*out, in->width, in->height, 3, PixelType::U8);
}

class SeedExampleTest : public ApplyTest {
protected:
    void SetUp() override {
        ApplyTest::SetUp();
        in_ = dir_ / "in.png";
        ASSERT_TRUE(writeTestImage(in_, 96, 64, 3, PixelType::U8, Encoding::Srgb, [](int x, int y, int c) {
            // Soft gradients with a few hard edges for the edge detector.
            const float base = static_cast<float>(x) / 95.0f * 0.6f + static_cast<float>(y) / 63.0f * 0.3f;
            const bool box = x > 30 && x < 60 && y > 20 && y < 44;
            return std::min(1.0f, base + (box ? 0.3f : 0.0f) + 0.05f * c);
        }));
    }
    fs::path render(const std::string& name, const std::vector<std::string>& clock) {
        const fs::path out = dir_ / name;
        EXPECT_TRUE(apply({effect("SeedExample.pp")}, in_, out, clock));
        return out;
    }
    fs::path in_;
};

int differingValues(const image::Image& a, const image::Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        return -1;
    }
    int n = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            for (int c = 0; c < a.channels; ++c) {
                n += a.sample(x, y, c) != b.sample(x, y, c) ? 1 : 0;
            }
        }
    }
    return n;
}

TEST_F(SeedExampleTest, WritesAnImageOfTheInputSize) {
    const auto out = readTestImage(render("out.png", {}));
    ASSERT_TRUE(out);
    expectShape(*out, 96, 64, 3, PixelType::U8);
}

TEST_F(SeedExampleTest, SameCommandGivesIdenticalBytes) {
    const fs::path a = render("a.png", {"--time", "1.5", "--seed", "3"});
    const fs::path b = render("b.png", {"--time", "1.5", "--seed", "3"});
    const auto ba = fileBytes(a);
    const auto bb = fileBytes(b);
    ASSERT_TRUE(ba && bb);
    EXPECT_FALSE(ba->empty());
    EXPECT_TRUE(*ba == *bb) << "two runs of the same command wrote different files";
}

TEST_F(SeedExampleTest, DifferentTimeGivesDifferentPixels) {
    const auto a = readTestImage(render("a.png", {"--time", "1.5", "--seed", "3"}));
    const auto b = readTestImage(render("b.png", {"--time", "2.7", "--seed", "3"}));
    ASSERT_TRUE(a && b);
    EXPECT_GT(differingValues(*a, *b), 0) << "the old-film pass did not change with the time";
}

TEST_F(SeedExampleTest, FrameAndFpsEqualTheTime) {
    const auto byFrame = readTestImage(render("frame.png", {"--frame", "10", "--fps", "20", "--seed", "3"}));
    const auto byTime = readTestImage(render("time.png", {"--time", "0.5", "--seed", "3"}));
    const auto byTimeFps =
        readTestImage(render("timefps.png", {"--time", "0.5", "--fps", "20", "--seed", "3"}));
    const auto other = readTestImage(render("other.png", {"--frame", "11", "--fps", "20", "--seed", "3"}));
    ASSERT_TRUE(byFrame && byTime && byTimeFps && other);
    EXPECT_EQ(differingValues(*byFrame, *byTime), 0);
    EXPECT_EQ(differingValues(*byFrame, *byTimeFps), 0);
    EXPECT_GT(differingValues(*byFrame, *other), 0) << "frame 11 should differ from frame 10";
}

// The output rule's dither on a smooth HDR ramp: a float chain (ToneMap, half) written to an 8-bit PNG. The
// exact values come from the same command writing float EXR. Plain rounding bands the ramp (each column's
// average is off by up to half a step, RMS ~0.29); dithered, each column's average follows the exact value
// while no pixel moves by more than one step.
TEST_F(ApplyTest, DitherRemovesBandingFromASmoothHdrRamp) {
    const int w = 512;
    const int h = 64;
    const fs::path in = dir_ / "ramp.exr";
    ASSERT_TRUE(writeTestImage(in, w, h, 3, PixelType::F32, Encoding::Linear, [&](int x, int, int c) {
        return (0.10f + 0.05f * static_cast<float>(x) / static_cast<float>(w)) * (c == 2 ? 0.5f : 1.0f);
    }));
    const auto exact = apply({effect("ToneMap.pp")}, in, dir_ / "exact.exr", {"--depth", "float"});
    const auto plain = apply({effect("ToneMap.pp")}, in, dir_ / "plain.png", {"--dither", "off"});
    const auto dithered = apply({effect("ToneMap.pp")}, in, dir_ / "dithered.png");
    ASSERT_TRUE(exact && plain && dithered);
    auto columnRms = [&](const image::Image& img, double& worstPixel) {
        double sq = 0;
        worstPixel = 0;
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c) {
                double mean = 0;
                double target = 0;
                for (int y = 0; y < h; ++y) {
                    const double e =
                        255.0 * std::clamp(image::linearToSrgb(exact->sample(x, y, c)), 0.0f, 1.0f);
                    const double v = 255.0 * img.sample(x, y, c);
                    worstPixel = std::max(worstPixel, std::fabs(v - e));
                    mean += v;
                    target += e;
                }
                sq += (mean - target) * (mean - target) / (static_cast<double>(h) * h);
            }
        }
        return std::sqrt(sq / (3.0 * w));
    };
    double plainWorst = 0;
    double ditherWorst = 0;
    const double banded = columnRms(*plain, plainWorst);
    const double smooth = columnRms(*dithered, ditherWorst);
    std::printf(
        "[  error   ] ramp column-mean RMS error: %.3f LSB plain, %.3f dithered (worst pixel %.3f, %.3f)\n",
        banded, smooth, plainWorst, ditherWorst);
    EXPECT_GT(banded, 0.2);
    EXPECT_LT(smooth, 0.4 * banded);
    EXPECT_LE(plainWorst, 0.51);
    EXPECT_LE(ditherWorst, 1.0); // never more than one step from the exact value
    // The switch is checked: a misspelt value is a usage error.
    const std::vector<std::string> bad = {"apply", effect("ToneMap.pp").string(), "-i",       in.string(),
                                          "-o",    (dir_ / "bad.png").string(),   "--dither", "yes"};
    const ProcessResult r = runPpfx(bad);
    EXPECT_EQ(r.exitCode, 2) << describe(bad, r);
    EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

TEST_F(ApplyTest, EffectWeightZeroGivesTheInputBack) {
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, kW, kH, 3, PixelType::U8, Encoding::Srgb, pattern8));
    for (const char* set : {"ColorInverse.EffectWeight=0", "0.EffectWeight=0"}) {
        SCOPED_TRACE(set);
        const auto out = apply({effect("Inverse.pp")}, in, dir_ / "out.png", {"--set", set});
        ASSERT_TRUE(out);
        EXPECT_TRUE(pixelsMatch(
            *out, [](int x, int y, int c) { return code8(x, y, c) / 255.0; }, absTol(0.25 / 255)));
        fs::remove(dir_ / "out.png");
    }
    // Half weight: the midpoint between input and inverse, 0.5 for every value.
    const auto half =
        apply({effect("Inverse.pp")}, in, dir_ / "half.png", {"--set", "ColorInverse.EffectWeight=0.5"});
    ASSERT_TRUE(half);
    EXPECT_TRUE(pixelsMatch(
        *half, [](int, int, int) { return 0.5; }, absTol(1.0 / 255)));
}

TEST_F(ApplyTest, BadSetIsRejected) {
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, kW, kH, 3, PixelType::U8, Encoding::Srgb, pattern8));
    const fs::path out = dir_ / "out.png";
    for (const char* set : {"ColorInverse.EffectWeight=abc", "ColorInverse.NoSuchParameter=1",
                            "NoSuchMaterial.EffectWeight=1", "EffectWeight=1", "7.EffectWeight=0"}) {
        SCOPED_TRACE(set);
        expectRejected(
            {"apply", effect("Inverse.pp").string(), "-i", in.string(), "-o", out.string(), "--set", set},
            "PPR007", {}, out, in);
    }
}

TEST_F(ApplyTest, TwoChainsInSequence) {
    const fs::path in = dir_ / "in.png";
    ASSERT_TRUE(writeTestImage(in, kW, kH, 3, PixelType::U8, Encoding::Srgb, pattern8));
    const auto out = apply({effect("Inverse.pp"), effect("Inverse.pp")}, in, dir_ / "out.png");
    ASSERT_TRUE(out);
    expectShape(*out, kW, kH, 3, PixelType::U8);
    EXPECT_TRUE(pixelsMatch(
        *out, [](int x, int y, int c) { return code8(x, y, c) / 255.0; }, absTol(0.25 / 255)));
    // Three times is one inverse.
    const auto three =
        apply({effect("Inverse.pp"), effect("Inverse.pp"), effect("Inverse.pp")}, in, dir_ / "3.png");
    ASSERT_TRUE(three);
    EXPECT_TRUE(pixelsMatch(
        *three, [](int x, int y, int c) { return (255 - code8(x, y, c)) / 255.0; }, absTol(0.25 / 255)));
}

// ---------------------------------------------------------------------------------------------------------------
// Bad inputs: exit 1, one clear diagnostic with its place, no output, the input untouched

class BadInputTest : public ApplyTest {
protected:
    void SetUp() override {
        ApplyTest::SetUp();
        in_ = dir_ / "in.png";
        ASSERT_TRUE(writeTestImage(in_, kW, kH, 3, PixelType::U8, Encoding::Srgb, pattern8));
        out_ = dir_ / "out" / "result.png";
        fs::create_directories(out_.parent_path());
    }
    void rejectChain(const fs::path& chain, const std::string& code, const std::vector<std::string>& where) {
        expectRejected({"apply", chain.string(), "-i", in_.string(), "-o", out_.string()}, code, where, out_,
                       in_);
    }
    // A chain with one pass on the material file at matPath.
    fs::path chainFor(const std::string& matName) {
        return writeChain(dir_ / (fs::path(matName).stem().string() + ".pp"), "R8G8B8", {matName});
    }
    static std::string at(const fs::path& file, int line, int col) {
        return file.string() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error[";
    }
    static std::string atLine(const fs::path& file, int line) {
        return file.string() + ":" + std::to_string(line) + ":";
    }
    fs::path in_;
    fs::path out_;
};

const std::string kHead = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n";

TEST_F(BadInputTest, MalformedXml) {
    const fs::path chain =
        writeFile(dir_ / "bad.pp", kHead + "  <General TextureFormat=\"R8G8B8\" />\n"
                                           "  <Pass Material=\"PostProcess/ColorInverse.mat\"></Pas>\n"
                                           "</PostProcess>\n");
    rejectChain(chain, "PPX001", {atLine(chain, 4)});
}

TEST_F(BadInputTest, UnknownElement) {
    const fs::path chain =
        writeFile(dir_ / "bad.pp", kHead + "  <General TextureFormat=\"R8G8B8\" />\n"
                                           "  <Pas Material=\"PostProcess/ColorInverse.mat\" />\n"
                                           "</PostProcess>\n");
    rejectChain(chain, "PPC009", {at(chain, 4, 3)});
}

TEST_F(BadInputTest, MissingMaterial) {
    const fs::path chain = writeFile(dir_ / "bad.pp", kHead + "  <General TextureFormat=\"R8G8B8\" />\n"
                                                              "  <Pass />\n"
                                                              "</PostProcess>\n");
    rejectChain(chain, "PPC008", {at(chain, 4, 3)});
}

TEST_F(BadInputTest, UnknownTextureFormat) {
    const fs::path chain =
        writeFile(dir_ / "bad.pp", kHead + "  <General TextureFormat=\"R5G6B5\" />\n"
                                           "  <Pass Material=\"PostProcess/ColorInverse.mat\" />\n"
                                           "</PostProcess>\n");
    rejectChain(chain, "PPC006", {at(chain, 3, 12)});
}

TEST_F(BadInputTest, UnknownClass) {
    const fs::path chain =
        writeFile(dir_ / "bad.pp",
                  kHead + "  <General TextureFormat=\"R8G8B8\" />\n"
                          "  <Pass Class=\"PostProcessNoSuch\" Material=\"PostProcess/ColorInverse.mat\" />\n"
                          "</PostProcess>\n");
    rejectChain(chain, "PPC011", {at(chain, 4, 9)});
}

TEST_F(BadInputTest, UnsupportedVersion) {
    const fs::path chain = writeFile(dir_ / "bad.pp", "<?xml version=\"1.0\"?>\n<PostProcess Version=\"2\">\n"
                                                      "  <Pass Material=\"PostProcess/ColorInverse.mat\" />\n"
                                                      "</PostProcess>\n");
    rejectChain(chain, "PPV003", {at(chain, 2, 14)});
}

TEST_F(BadInputTest, MaterialNotFound) {
    const fs::path chain =
        writeFile(dir_ / "bad.pp", kHead + "  <General TextureFormat=\"R8G8B8\" />\n"
                                           "  <Pass Material=\"PostProcess/NoSuch.mat\" />\n"
                                           "</PostProcess>\n");
    rejectChain(chain, "PPC013", {at(chain, 4, 9)});
}

TEST_F(BadInputTest, MaterialWithMissingShader) {
    const fs::path mat = writeFile(dir_ / "Missing.mat", "<?xml version=\"1.0\"?>\n<Material Version=\"1\">\n"
                                                         "  <Shader Fragment=\"no-such-shader.frag\" />\n"
                                                         "</Material>\n");
    rejectChain(chainFor("Missing.mat"), "PPM012", {at(mat, 3, 11)});
}

TEST_F(BadInputTest, MaterialWithBadParameterValue) {
    const fs::path mat =
        writeFile(dir_ / "BadValue.mat", "<?xml version=\"1.0\"?>\n<Material Version=\"1\">\n"
                                         "  <Shader Fragment=\"postprocess/ColorInverse.frag\" />\n"
                                         "  <Float Name=\"EffectWeight\">abc</Float>\n"
                                         "</Material>\n");
    rejectChain(chainFor("BadValue.mat"), "PPM006", {at(mat, 4, 30)});
}

constexpr const char* kMat =
    "<?xml version=\"1.0\"?>\n<Material Version=\"1\">\n  <Shader Fragment=\"%s\" />\n</Material>\n";

fs::path writeMaterial(const fs::path& path, const std::string& fragment) {
    std::string text = kMat;
    text.replace(text.find("%s"), 2, fragment);
    return writeFile(path, text);
}

TEST_F(BadInputTest, ShaderThatFailsToCompile) {
    const fs::path frag = writeFile(dir_ / "Broken.frag", "#include \"common/postprocess.glsl\"\n"
                                                          "uniform sampler2D SourceColor;\n"
                                                          "void main() {\n"
                                                          "    vec4 c = texture(SourceColor, vTexCoord);\n"
                                                          "    fragColor = c +* 2.0;\n"
                                                          "}\n");
    writeMaterial(dir_ / "Broken.mat", "Broken.frag");
    rejectChain(chainFor("Broken.mat"), "PPS004", {atLine(frag, 5)});
}

TEST_F(BadInputTest, ErrorInAnIncludedShaderFile) {
    const fs::path inc = writeFile(dir_ / "lib" / "helper.glsl", "// a helper\n"
                                                                 "\n"
                                                                 "vec4 helper(vec4 c) {\n"
                                                                 "    return c +* 2.0;\n"
                                                                 "}\n");
    writeFile(dir_ / "Uses.frag", "#include \"common/postprocess.glsl\"\n"
                                  "#include \"lib/helper.glsl\"\n"
                                  "uniform sampler2D SourceColor;\n"
                                  "void main() {\n"
                                  "    fragColor = helper(texture(SourceColor, vTexCoord));\n"
                                  "}\n");
    writeMaterial(dir_ / "Uses.mat", "Uses.frag");
    rejectChain(chainFor("Uses.mat"), "PPS004", {atLine(inc, 4)});
}

TEST_F(BadInputTest, MissingInputImage) {
    const fs::path missing = dir_ / "no-such-image.png";
    expectRejected({"apply", effect("Inverse.pp").string(), "-i", missing.string(), "-o", out_.string()},
                   "PPI001", {missing.string()}, out_, {});
}

TEST_F(BadInputTest, CorruptInputImage) {
    // A text file named .png, and a JPEG cut short after its first 100 bytes.
    const fs::path text = writeFile(dir_ / "corrupt.png", "this is a text file, not a PNG\n");
    expectRejected({"apply", effect("Inverse.pp").string(), "-i", text.string(), "-o", out_.string()},
                   "PPI002", {text.string()}, out_, text);
    const fs::path full = dir_ / "full.jpg";
    ASSERT_TRUE(writeTestImage(full, 64, 64, 3, PixelType::U8, Encoding::Srgb, pattern8));
    const auto bytes = fileBytes(full);
    ASSERT_TRUE(bytes && bytes->size() > 100);
    const fs::path cut = writeFile(dir_ / "cut.jpg", bytes->substr(0, 100));
    expectRejected({"apply", effect("Inverse.pp").string(), "-i", cut.string(), "-o", out_.string()},
                   "PPI002", {cut.string()}, out_, cut);
}

TEST_F(BadInputTest, OutputEqualToInput) {
    expectRejected({"apply", effect("Inverse.pp").string(), "-i", in_.string(), "-o", in_.string()}, "PPR003",
                   {}, {}, in_);
    // The same file under another spelling.
    const fs::path other = dir_ / "." / "in.png";
    expectRejected({"apply", effect("Inverse.pp").string(), "-i", in_.string(), "-o", other.string()},
                   "PPR003", {}, {}, in_);
}

TEST_F(BadInputTest, UnsupportedOutputExtension) {
    const fs::path out = dir_ / "out" / "result.bmp";
    expectRejected({"apply", effect("Inverse.pp").string(), "-i", in_.string(), "-o", out.string()}, "PPI005",
                   {}, out, in_);
    // A depth the file type cannot store.
    const fs::path jpg = dir_ / "out" / "result.jpg";
    expectRejected(
        {"apply", effect("Inverse.pp").string(), "-i", in_.string(), "-o", jpg.string(), "--depth", "16"},
        "PPI005", {}, jpg, in_);
}

TEST_F(BadInputTest, OutputIntoAMissingFolder) {
    const fs::path out = dir_ / "no-such-folder" / "result.png";
    expectRejected({"apply", effect("Inverse.pp").string(), "-i", in_.string(), "-o", out.string()}, "PPI004",
                   {}, out, in_);
    EXPECT_FALSE(fs::exists(out.parent_path()));
}

// ---------------------------------------------------------------------------------------------------------------
// ppfx check --compile

std::vector<std::string> shippedEffects() {
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(sourceDir() / "effects")) {
        if (e.path().extension() == ".pp") {
            files.push_back(e.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(CheckCompileTest, EveryShippedEffectCompiles) {
    std::vector<std::string> args = {"check", "--compile"};
    const std::vector<std::string> files = shippedEffects();
    ASSERT_GE(files.size(), 7u);
    args.insert(args.end(), files.begin(), files.end());
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 0) << describe(args, r);
    EXPECT_EQ(r.err.find("error["), std::string::npos) << describe(args, r);
}

TEST(CheckCompileTest, CompileFindsShaderErrorsThatPlainCheckCannot) {
    const fs::path dir = scratchDir("cli-check-compile");
    const fs::path frag =
        writeFile(dir / "Broken.frag", "#include \"common/postprocess.glsl\"\n"
                                       "uniform sampler2D SourceColor;\n"
                                       "void main() {\n"
                                       "    fragColor = texture(SourceColor, vTexCoord) +* 2.0;\n"
                                       "}\n");
    writeMaterial(dir / "Broken.mat", "Broken.frag");
    const fs::path chain = writeChain(dir / "Broken.pp", "R8G8B8", {"Broken.mat"});
    // Compiling is the default; --no-compile preprocesses only and cannot see the fault.
    const ProcessResult plain = runPpfx({"check", "--no-compile", chain.string()});
    EXPECT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_NE(plain.err.find("0 error(s), 0 warning(s)"), std::string::npos) << plain.err;
    for (const std::vector<std::string>& args : {std::vector<std::string>{"check", chain.string()},
                                                 {"check", "--compile", chain.string()},
                                                 {"check", (dir / "Broken.mat").string()}}) {
        const ProcessResult compiled = runPpfx(args);
        EXPECT_EQ(compiled.exitCode, 1) << compiled.err;
        EXPECT_NE(compiled.err.find("error[PPS004]"), std::string::npos) << compiled.err;
        EXPECT_NE(compiled.err.find(frag.string() + ":4:"), std::string::npos) << compiled.err;
        EXPECT_NE(compiled.err.find("1 error(s), 0 warning(s)"), std::string::npos) << compiled.err;
    }
}

// Without a context check says what it could not check and still checks the rest; --compile makes that an
// error of its own (exit 3).
TEST(CheckCompileTest, WithoutAContextCheckSaysWhatItLeftUnchecked) {
    const fs::path dir = scratchDir("cli-check-no-context");
    writeFile(dir / "Ok.frag", "#include \"common/postprocess.glsl\"\n"
                               "uniform sampler2D SourceColor;\n"
                               "void main() { fragColor = texture(SourceColor, vTexCoord); }\n");
    writeMaterial(dir / "Ok.mat", "Ok.frag");
    const fs::path chain = writeChain(dir / "Ok.pp", "R8G8B8", {"Ok.mat"});
    ProcessOptions o;
    o.extraEnvironment = {"PPFX_EGL_PLATFORM=wayland"};
    const ProcessResult quiet = runProcess(ppfxBinary().string(), {"check", chain.string()}, o);
    EXPECT_EQ(quiet.exitCode, 0) << quiet.err;
    EXPECT_NE(quiet.err.find("warning[PPR016]"), std::string::npos) << quiet.err;
    EXPECT_NE(quiet.err.find("not compiled"), std::string::npos) << quiet.err;
    EXPECT_NE(quiet.err.find("PPG001"), std::string::npos) << quiet.err; // why, as a note
    const ProcessResult strict = runProcess(ppfxBinary().string(), {"check", "--compile", chain.string()}, o);
    EXPECT_EQ(strict.exitCode, 3) << strict.err;
    EXPECT_NE(strict.err.find("error[PPG001]"), std::string::npos) << strict.err;
    const ProcessResult skipped =
        runProcess(ppfxBinary().string(), {"check", "--no-compile", chain.string()}, o);
    EXPECT_EQ(skipped.exitCode, 0) << skipped.err;
    EXPECT_EQ(skipped.err, "0 error(s), 0 warning(s)\n");
}

// ---------------------------------------------------------------------------------------------------------------
// ppfx explain

std::optional<nlohmann::json> explainJson(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"explain"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back("--json");
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 0) << describe(args, r);
    if (r.exitCode != 0) {
        return std::nullopt;
    }
    try {
        return nlohmann::json::parse(r.out);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "stdout is not JSON: " << e.what() << "\n" << describe(args, r);
        return std::nullopt;
    }
}

std::vector<double> numbersAt(const nlohmann::json& j, const std::string& name) {
    if (!j.contains("parameters") || !j["parameters"].contains(name)) {
        ADD_FAILURE() << "no parameter " << name << " in " << j.dump(2);
        return {};
    }
    return j["parameters"][name].get<std::vector<double>>();
}

TEST(ExplainTest, EdgeDetectJson) {
    const auto j = explainJson({effect("EdgeDetect.pp").string(), "--size", "64x32"});
    ASSERT_TRUE(j);
    ASSERT_EQ((*j)["steps"].size(), 1u) << j->dump(2);
    const nlohmann::json& s = (*j)["steps"][0];
    EXPECT_EQ(s["kind"], "pass");
    EXPECT_EQ(fs::path(s["material"].get<std::string>()),
              (sourceDir() / "materials" / "PostProcess" / "ColorEdgeDetect.mat").lexically_normal());
    EXPECT_EQ(s["target"]["format"], "R8G8B8");
    EXPECT_EQ(s["target"]["width"], 64);
    EXPECT_EQ(s["target"]["height"], 32);
    EXPECT_EQ((*j)["output"]["width"], 64);
    EXPECT_EQ((*j)["output"]["height"], 32);
    EXPECT_EQ(numbersAt(s, "TexelKernel[1]"), (std::vector<double>{1.0 / 64, 0.0}));
    EXPECT_EQ(numbersAt(s, "TexelKernel[0]"), (std::vector<double>{0.0, 1.0 / 32}));
    EXPECT_EQ(numbersAt(s, "TexelKernel[3]"), (std::vector<double>{-1.0 / 64, 0.0}));
    EXPECT_TRUE((*j)["gpu"].is_string());
}

TEST(ExplainTest, TargetDimensionOfAFullSizePass) {
    // ColorOldFilm declares TargetDimension.
    const auto j = explainJson({effect("OldFilm.pp").string(), "--size", "64x32"});
    ASSERT_TRUE(j);
    ASSERT_EQ((*j)["steps"].size(), 1u) << j->dump(2);
    EXPECT_EQ(numbersAt((*j)["steps"][0], "TargetDimension"), (std::vector<double>{64, 32}));
}

TEST(ExplainTest, ScaledChainHalvesTheTarget) {
    const fs::path dir = scratchDir("cli-explain-scaled");
    writeFile(dir / "Half.frag", "#include \"common/postprocess.glsl\"\n"
                                 "uniform sampler2D SourceColor;\n"
                                 "uniform vec2 TargetDimension;\n"
                                 "void main() {\n"
                                 "    vec4 c = texture(SourceColor, vTexCoord);\n"
                                 "    fragColor = vec4(c.rgb * min(1.0, TargetDimension.x), c.a);\n"
                                 "}\n");
    writeFile(dir / "Half.mat", "<?xml version=\"1.0\"?>\n<Material Version=\"1\">\n"
                                "  <Shader Fragment=\"Half.frag\" />\n"
                                "  <Float Name=\"ScaleX\">0.5</Float>\n"
                                "  <Float Name=\"ScaleY\">0.5</Float>\n"
                                "  <Float2 Name=\"TargetDimension\">0 0</Float2>\n"
                                "</Material>\n");
    const fs::path chain = writeChain(dir / "Half.pp", "R8G8B8", {"Half.mat"});
    const auto j = explainJson({chain.string(), "--size", "64x32"});
    ASSERT_TRUE(j);
    ASSERT_EQ((*j)["steps"].size(), 1u) << j->dump(2);
    const nlohmann::json& s = (*j)["steps"][0];
    EXPECT_EQ(s["target"]["width"], 32);
    EXPECT_EQ(s["target"]["height"], 16);
    EXPECT_EQ(numbersAt(s, "TargetDimension"), (std::vector<double>{32, 16}));
    EXPECT_EQ((*j)["output"]["width"], 32);
    EXPECT_EQ((*j)["output"]["height"], 16);

    // And apply writes an image of the final, halved size.
    const fs::path in = dir / "in.png";
    ASSERT_TRUE(writeTestImage(in, 64, 32, 3, PixelType::U8, Encoding::Srgb, pattern8));
    const fs::path out = dir / "out.png";
    const ProcessResult r = runPpfx({"apply", chain.string(), "-i", in.string(), "-o", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto img = readTestImage(out);
    ASSERT_TRUE(img);
    EXPECT_EQ(img->width, 32);
    EXPECT_EQ(img->height, 16);
}

TEST(ExplainTest, TextOutput) {
    const std::vector<std::string> args = {"explain", effect("EdgeDetect.pp").string(), "--size", "64x32"};
    const ProcessResult r = runPpfx(args);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    EXPECT_NE(r.out.find("64x32"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ColorEdgeDetect.mat"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("TexelKernel[1] = 0.015625 0"), std::string::npos) << r.out;
    // EdgeDetect is an 8-bit chain: its pass dithers.
    EXPECT_NE(r.out.find("output rule: dither +-0.48 of an 8-bit step"), std::string::npos) << r.out;
}

TEST(ExplainTest, FloatTargetsShowTheirClamp) {
    const std::vector<std::string> args = {"explain", effect("ToneMap.pp").string(), "--size", "16x8",
                                           "--json"};
    const ProcessResult r = runPpfx(args);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    bool sawPass = false;
    for (const nlohmann::json& s : j["steps"]) {
        if (s["kind"] == "pass") {
            sawPass = true;
            EXPECT_EQ(s["output_rule"], "clamp to +-65504, NaN kept") << s.dump();
        }
    }
    EXPECT_TRUE(sawPass) << r.out;
}

} // namespace
