// The stiff and extreme suite (issue 6, SPEC §0 and §9): every effect of the library (effects/*.pp) in all
// four TextureFormats on degenerate sizes, flat and Nyquist pictures, HDR values from 1e-8 to 1e8, every half
// value, NaN and Inf pixels, negative values and extreme parameter values. Each case states what it expects;
// the rule that runs through all of them is that a finite input never yields a non-finite output.
// docs/stability.md is the table of cases with their documented behaviour; `ctest -L stiff` runs just this
// layer.
//
// One ChainInstance per effect and format is made (its programs compiled once) and every case runs on it:
// prepare() for the case's size, parameters changed on the instance's chain between runs, as the viewer does.
// Two tests: per effect and format the synthetic inputs and the extreme parameters; per effect the HDR test
// files of ../shared/data in every format (skipped when absent). Test processes cost 0.45 s each to start on
// the 2-core CI machine, so cases are batched inside them.
#include "GlHarness.h"
#include "ReferenceCheck.h"
#include "TestSupport.h"
#include "gpu/Gl.h"
#include "gpu/ImageTransfer.h"
#include "image/ImageFile.h"
#include "runtime/ChainLoader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;
using image::Image;
using image::PixelType;

// ---------------------------------------------------------------------------------------------------------------
// What the suite knows of each effect (the same table is in docs/stability.md).
//  - reach: how far, in pixels (Chebyshev distance), a NaN or Inf input pixel may spread into the output of a
//    float chain: 0 for per-pixel effects that fetch their own texel, 1 for those that filter at the pixel
//    centre (a bilinear tap with weight 0 still multiplies the neighbour: 0 * NaN = NaN), the kernel's extent
//    plus 1 for kernels, `perSize` for effects whose displacement grows with the picture, kGlobal for effects
//    that mix distant pixels (scaled blur chains, the log-average luminance, warps about a point).
//  - positional: the effect has a term that depends on the pixel position (vignette, bars, bevels, glyphs, a
//    layer texture), so a constant picture need not stay constant.
constexpr int kGlobal = -1;

struct EffectTraits {
    int reach = 0;
    double perSize = 0.0; // reach grows by ceil(perSize * max(width, height)) pixels
    bool positional = false;
};

const std::map<std::string, EffectTraits>& effectTraits() {
    static const std::map<std::string, EffectTraits> table = {
        {"ASCII", {kGlobal, 0, true}},
        {"BlackAndWhite", {0}},
        {"Bleach", {0}},
        {"Bloom", {kGlobal}},
        {"BloomToneMap", {kGlobal}},
        {"Blur", {kGlobal}},
        {"BrightPass", {1}},
        {"Brighten", {0}},
        {"Cartoon", {4}},
        {"Chalk", {2}},
        {"Clipper", {0}},
        {"ColorFilter", {0}},
        {"CombineMultiplicate", {1}},
        {"CrazyBars", {0, 0, true}},
        {"CrazyColors", {0, 0, true}},
        {"DepthOfField", {kGlobal}},
        {"DiagonalBlur", {9}},
        {"EdgeDetect", {2}},
        {"EdgeGlow", {kGlobal}},
        {"Embossed", {2}},
        {"EndHDR", {kGlobal}},
        {"Glow", {kGlobal}},
        {"Inverse", {1}},
        {"LaplaceSharpen", {2}},
        {"Layer", {1, 0, true}},
        {"Monochrome", {1}},
        {"OldFilm", {2, 1.0 / 500.0, true}}, // the shudder moves by up to 1/500 of the size
        {"Pixel", {4}},
        {"Posterize", {0}},
        {"Pull", {kGlobal}},
        {"RadialBlur", {kGlobal}},
        {"SeedExample", {5, 1.0 / 500.0, true}},
        {"Sepia", {1}},
        {"Sepia2", {0}},
        {"Sharpen", {2}},
        {"Sketch", {3}},
        {"Squisher", {0}},
        {"Thermal", {0}},
        {"Tiles", {2, 1.0 / 65.0, true}}, // a tile (width / 65 pixels) shows its centre
        {"ToneMap", {1}},
        {"Waves", {3}}, // Scale 2 pixels of displacement, plus the bilinear tap
    };
    return table;
}

int reachFor(const EffectTraits& t, int w, int h) {
    if (t.reach == kGlobal) {
        return kGlobal;
    }
    return t.reach + static_cast<int>(std::ceil(t.perSize * std::max(w, h)));
}

std::vector<std::string> effectNames() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(sourceDir() / "effects")) {
        if (e.path().extension() == ".pp") {
            out.push_back(e.path().stem().string());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

struct EffectFormat {
    std::string effect;
    std::string format;
};

void PrintTo(const EffectFormat& c, std::ostream* os) {
    *os << c.effect << " " << c.format;
}

std::vector<EffectFormat> effectFormatCases() {
    std::vector<EffectFormat> out;
    for (const std::string& e : effectNames()) {
        for (const std::string& f : allFormats()) {
            out.push_back({e, f});
        }
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Inputs. All are RGBA float (linear) images, so every chain format sees the same numbers: float chains read
// them as they are, 8-bit chains through the plan's ingest step (sRGB-encoded, clamped to [0, 1] by the
// target).

struct Input {
    std::string name;
    Image image;
    std::string expect; // the documented behaviour, for failure messages
    bool constant = false;
};

Image rgba(int w, int h, const std::function<std::array<float, 4>(int, int)>& f) {
    Image img = Image::allocate(w, h, 4, PixelType::F32, image::Encoding::Linear);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::array<float, 4> v = f(x, y);
            for (int c = 0; c < 4; ++c) {
                img.store(x, y, c, v[static_cast<std::size_t>(c)]);
            }
        }
    }
    return img;
}

// One pixel of a file image as RGBA (grey to RGB, missing alpha 1, as the upload does).
std::array<float, 4> rgbaAt(const Image& src, int x, int y) {
    std::array<float, 4> v{0.0f, 0.0f, 0.0f, 1.0f};
    const bool grey = src.channels < 3;
    for (int c = 0; c < 3; ++c) {
        v[static_cast<std::size_t>(c)] = src.sample(x, y, grey ? 0 : c);
    }
    if (src.channels == 2 || src.channels == 4) {
        v[3] = src.sample(x, y, src.channels - 1);
    }
    return v;
}

Image toRgbaF32(const Image& src) {
    return rgba(src.width, src.height, [&](int x, int y) { return rgbaAt(src, x, y); });
}

Image crop(const Image& src, int x0, int y0, int w, int h) {
    return rgba(w, h, [&](int x, int y) { return rgbaAt(src, x0 + x, y0 + y); });
}

bool pixelFinite(const Image& img, int x, int y) {
    for (int c = 0; c < img.channels; ++c) {
        if (!std::isfinite(img.sample(x, y, c))) {
            return false;
        }
    }
    return true;
}

bool imageFinite(const Image& img) {
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            if (!pixelFinite(img, x, y)) {
                return false;
            }
        }
    }
    return true;
}

Image pattern(int w, int h, unsigned seed) {
    return makePattern(w, h, 4, PixelType::F32, -0.5, 2.5, seed);
}

Image constant(int w, int h, std::array<float, 4> v) {
    return rgba(w, h, [&](int, int) { return v; });
}

const char* kFinite = "finite output of the input's size";
const char* kConstant = "finite; a constant picture stays constant unless the effect has a positional term";
const char* kFootprint = "no crash; NaN and Inf may reach only output pixels within the effect's reach of a "
                         "non-finite input pixel";

std::vector<Input> syntheticInputs() {
    std::vector<Input> in;
    // Sizes: a single pixel, strips one pixel wide and high, an odd small size, and one wider than 4096 (the
    // largest texture on some GPUs) but only 3 rows high.
    in.push_back({"size-1x1", pattern(1, 1, 11), kFinite});
    in.push_back({"size-1x17", pattern(1, 17, 12), kFinite});
    in.push_back({"size-17x1", pattern(17, 1, 13), kFinite});
    in.push_back({"size-3x5", pattern(3, 5, 14), kFinite});
    in.push_back({"size-4097x3", pattern(4097, 3, 15), kFinite});
    // Flat pictures.
    in.push_back({"black", constant(16, 12, {0, 0, 0, 1}), kConstant, true});
    in.push_back({"white", constant(16, 12, {1, 1, 1, 1}), kConstant, true});
    in.push_back({"constant", constant(16, 12, {0.37f, 0.52f, 0.11f, 0.5f}), kConstant, true});
    in.push_back({"constant-1e-8", constant(16, 12, {1e-8f, 1e-8f, 1e-8f, 1}), kConstant, true});
    in.push_back({"constant-1e8", constant(16, 12, {1e8f, 1e8f, 1e8f, 1}), kConstant, true});
    in.push_back({"constant-negative", constant(16, 12, {-0.25f, -2.0f, -1e4f, 1}), kConstant, true});
    // A one-pixel checkerboard: the highest frequency the grid holds.
    in.push_back({"nyquist-checkerboard",
                  rgba(17, 13,
                       [](int x, int y) {
                           const float v = (x + y) % 2 == 0 ? 1.0f : 0.0f;
                           return std::array<float, 4>{v, v, v, 1.0f};
                       }),
                  kFinite});
    in.push_back({"nyquist-checkerboard-hdr",
                  rgba(16, 12,
                       [](int x, int y) {
                           const float v = (x + y) % 2 == 0 ? 6e4f : 0.0f;
                           return std::array<float, 4>{v, v, v, 1.0f};
                       }),
                  kFinite});
    // HDR: 10^-8 .. 10^8 along x (beyond the half maximum 65504 and below its smallest subnormal 6e-8), the
    // channels shifted against each other, alpha likewise.
    in.push_back({"hdr-1e-8-to-1e8",
                  rgba(65, 5,
                       [](int x, int y) {
                           auto v = [&](int k) {
                               const int i = (x + 13 * k + 7 * y) % 65;
                               return static_cast<float>(std::pow(10.0, -8.0 + i / 4.0));
                           };
                           return std::array<float, 4>{v(0), v(1), v(2), std::min(1.0f, v(3))};
                       }),
                  kFinite});
    // Negative values, as wide-gamut pictures and subtracting effects have them.
    in.push_back({"negative", makePattern(23, 13, 4, PixelType::F32, -3.0, 0.25, 16), kFinite});
    // Single non-finite pixels in a finite picture: NaN in red only, NaN everywhere, +Inf, -Inf.
    Image special = makePattern(40, 28, 4, PixelType::F32, 0.0, 1.0, 17);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    special.store(3, 3, 0, nan);
    for (int c = 0; c < 4; ++c) {
        special.store(30, 5, c, nan);
    }
    for (int c = 0; c < 3; ++c) {
        special.store(8, 20, c, inf);
        special.store(33, 24, c, -inf);
    }
    in.push_back({"nan-inf-pixels", std::move(special), kFootprint});
    return in;
}

// A w x h window of src centred on (cx, cy), kept inside the picture.
Image window(const Image& src, int cx, int cy, int w, int h) {
    const int x0 = std::clamp(cx - w / 2, 0, std::max(0, src.width - w));
    const int y0 = std::clamp(cy - h / 2, 0, std::max(0, src.height - h));
    return crop(src, x0, y0, std::min(w, src.width), std::min(h, src.height));
}

// The window around the most negative channel value (wide-gamut and camera pictures).
Image aroundMostNegative(const Image& src, int size) {
    int bx = 0;
    int by = 0;
    float best = std::numeric_limits<float>::infinity();
    for (int y = 0; y < src.height; ++y) {
        for (int x = 0; x < src.width; ++x) {
            for (int c = 0; c < std::min(3, src.channels); ++c) {
                const float v = src.sample(x, y, c);
                if (std::isfinite(v) && v < best) {
                    best = v;
                    bx = x;
                    by = y;
                }
            }
        }
    }
    return window(src, bx, by, size, size);
}

std::string sharedFile(const std::string& rel) {
    return (sharedDataDir() / "hdr" / "openexr-images" / rel).string();
}

// The HDR test images of ../shared/data: empty (with the missing file in `missing`) when one is absent.
std::vector<Input> fileInputs(std::string& missing) {
    const std::vector<std::string> files = {"TestImages/AllHalfValues.exr",
                                            "TestImages/BrightRingsNanInf.exr",
                                            "TestImages/WideColorGamut.exr", "ScanLines/Desk.exr"};
    std::vector<Image> images;
    for (const std::string& f : files) {
        if (!fs::exists(sharedFile(f))) {
            missing = sharedFile(f);
            return {};
        }
        Diagnostics d;
        std::optional<Image> img = image::readImage(sharedFile(f), d);
        if (!img) {
            ADD_FAILURE() << formatDiagnostics(d);
            missing = sharedFile(f);
            return {};
        }
        images.push_back(std::move(*img)); // native (half): only windows are converted
    }
    std::vector<Input> in;
    // Every one of the 65536 half values, NaNs and infinities included, then the same with those replaced by
    // 0.
    Image all = toRgbaF32(images[0]);
    Image allFinite = all;
    for (int y = 0; y < all.height; ++y) {
        for (int x = 0; x < all.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(allFinite.sample(x, y, c))) {
                    allFinite.store(x, y, c, 0.0f);
                }
            }
        }
    }
    in.push_back({"all-half-values-finite", std::move(allFinite), kFinite});
    in.push_back({"all-half-values", std::move(all), kFootprint});
    // The rings with their few NaN and Inf pixels near the centre: the window holding all of them.
    const Image& rings = images[1];
    int x0 = rings.width;
    int y0 = rings.height;
    int x1 = -1;
    int y1 = -1;
    for (int y = 0; y < rings.height; ++y) {
        for (int x = 0; x < rings.width; ++x) {
            if (!pixelFinite(rings, x, y)) {
                x0 = std::min(x0, x);
                y0 = std::min(y0, y);
                x1 = std::max(x1, x);
                y1 = std::max(y1, y);
            }
        }
    }
    EXPECT_GE(x1, 0) << "BrightRingsNanInf.exr has no NaN or Inf pixel";
    const int side = std::max(x1 - x0, y1 - y0) + 17; // all of them with 8 pixels around
    in.push_back(
        {"bright-rings-nan-inf", window(rings, (x0 + x1) / 2, (y0 + y1) / 2, side, side), kFootprint});
    in.push_back({"wide-color-gamut", aroundMostNegative(images[2], 32), kFinite});
    in.push_back({"desk", aroundMostNegative(images[3], 32), kFinite});
    for (const Input& i : in) {
        if (i.expect == kFinite) {
            EXPECT_TRUE(imageFinite(i.image)) << i.name << " should be a finite input";
        }
    }
    return in;
}

// ---------------------------------------------------------------------------------------------------------------
// The chain of one effect in one format, instantiated once.

// The effect's .pp with its <General TextureFormat> replaced, written to a scratch folder (materials resolve
// through the material roots, as for any chain outside the library).
std::string chainInFormat(const std::string& effect, const std::string& format) {
    std::ifstream in(sourceDir() / "effects" / (effect + ".pp"), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::regex general(R"((<General\s+TextureFormat=")[^"]*("))");
    std::string text = ss.str();
    EXPECT_TRUE(std::regex_search(text, general)) << effect << ".pp has no <General TextureFormat>";
    text = std::regex_replace(text, general, "$1" + format + "$2", std::regex_constants::format_first_only);
    return writeFile(scratchDir("stiff-" + effect + "-" + format) / (effect + ".pp"), text).string();
}

struct NonFinite {
    int x = 0; // from the left
    int y = 0; // from the top
    int channel = 0;
    float value = 0.0f;
};

std::optional<NonFinite> firstNonFinite(const Image& img) {
    if (!image::isFloat(img.type)) {
        return std::nullopt;
    }
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            for (int c = 0; c < img.channels; ++c) {
                const float v = img.sample(x, y, c);
                if (!std::isfinite(v)) {
                    return NonFinite{x, y, c, v};
                }
            }
        }
    }
    return std::nullopt;
}

NonFinite nonFiniteAt(const Image& img, int x, int y) {
    for (int c = 0; c < img.channels; ++c) {
        if (!std::isfinite(img.sample(x, y, c))) {
            return NonFinite{x, y, c, img.sample(x, y, c)};
        }
    }
    return NonFinite{x, y, 0, img.sample(x, y, 0)};
}

// The first channel at +-FLT_MAX: where the output rule clamped an Inf of a float32 target.
std::optional<NonFinite> firstAtFloatMax(const Image& img) {
    if (img.type != PixelType::F32) {
        return std::nullopt;
    }
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            for (int c = 0; c < img.channels; ++c) {
                const float v = img.sample(x, y, c);
                if (std::fabs(v) >= std::numeric_limits<float>::max()) {
                    return NonFinite{x, y, c, v};
                }
            }
        }
    }
    return std::nullopt;
}

std::string describe(const NonFinite& n) {
    std::ostringstream os;
    os << "pixel (" << n.x << ", " << n.y << ") from the top-left, channel "
       << "RGBA"[n.channel] << " = " << n.value;
    return os.str();
}

class StiffChain {
public:
    StiffChain(std::string effect, std::string format)
        : effect_(std::move(effect)), format_(std::move(format)) {}

    // Loads and instantiates the chain, with optional --set style overrides. False (and the diagnostics) when
    // loading or compiling fails.
    bool create(const std::vector<runtime::ParamOverride>& overrides, Diagnostics& d) {
        glContext();
        chainFile_ = chainInFormat(effect_, format_);
        auto chain = runtime::loadChains({chainFile_}, searchPaths(), registries(), overrides, d);
        if (!chain) {
            return false;
        }
        floatOut_ = format::isFloatFormat(chain->passes.back().format);
        pristine_ = *chain;
        instance_ = runtime::ChainInstance::create(std::move(*chain), registries(), searchPaths(), 0, d);
        return instance_ != nullptr;
    }

    // Back to the values the chain was loaded with.
    void reset() {
        runtime::LoadedChain& c = instance_->chain();
        for (std::size_t i = 0; i < c.passes.size(); ++i) {
            c.passes[i].params = pristine_.passes[i].params;
        }
        for (std::size_t i = 0; i < c.controllers.size(); ++i) {
            c.controllers[i].attributes = pristine_.controllers[i].attributes;
        }
    }

    runtime::LoadedChain& chain() { return instance_->chain(); }

    // Runs `frames` frames (time advancing by t.dt) and returns the last one's output, read back as the chain
    // stored it (F32 for float chains, U8 for 8-bit ones, 4 channels).
    std::optional<Image> run(const Image& input, runtime::FrameTime t, int frames, Diagnostics& d) {
        plan::PlanOptions po;
        po.outputType = floatOut_ ? PixelType::F32 : PixelType::U8;
        po.outputSpace = plan::workingSpace(instance_->chain().passes.back().format);
        if (!instance_->prepare(input.width, input.height, input.encoding, po, d)) {
            return std::nullopt;
        }
        gpu::TextureHandle tex = gpu::uploadImage(input);
        std::optional<Image> out;
        for (int f = 0; f < frames; ++f) {
            out = instance_->run(tex.get(), t, 4, po.outputType,
                                 floatOut_ ? image::Encoding::Linear : image::Encoding::Srgb, d);
            if (!out) {
                return std::nullopt;
            }
            t.time += t.dt;
            t.frame += 1;
        }
        return out;
    }

    // Runs again with a step observer and names the first step that wrote a NaN or Inf, with its counts: the
    // step where a finite picture turned non-finite.
    std::string firstBadStep(const Image& input, const runtime::FrameTime& t, int frames) {
        std::string found;
        instance_->setStepObserver([&](std::size_t step, GLuint texture, int w, int h) {
            if (!found.empty()) {
                return;
            }
            const plan::Step& st = instance_->plan().steps[step];
            if (st.targetType == plan::TargetType::U8 || st.targetType == plan::TargetType::U16 ||
                (st.targetType == plan::TargetType::Chain && !format::isFloatFormat(st.format))) {
                return;
            }
            std::vector<float> px(static_cast<std::size_t>(w) * h * 4);
            glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)),
                              px.data());
            long nans = 0;
            long infs = 0;
            for (float v : px) {
                nans += std::isnan(v) ? 1 : 0;
                infs += std::isinf(v) ? 1 : 0;
            }
            if (nans + infs == 0) {
                return;
            }
            std::ostringstream os;
            os << "first step writing non-finite values: step " << step << " ("
               << plan::stepKindName(st.kind);
            if (st.kind == plan::StepKind::Pass) {
                os << " " << st.pass << ", "
                   << instance_->chain().passes[static_cast<std::size_t>(st.pass)].name();
            }
            os << ", " << format::textureFormatName(st.format) << " target " << w << "x" << h << "): " << nans
               << " NaN, " << infs << " Inf channels";
            if (nans == 0) {
                os << " (Inf only: an overflow the output rule did not clamp)";
            }
            found = os.str();
        });
        Diagnostics d;
        run(input, t, frames, d);
        instance_->setStepObserver({});
        return found.empty() ? "no step wrote a non-finite value on the second run" : found;
    }

private:
    std::string effect_;
    std::string format_;
    std::string chainFile_;
    bool floatOut_ = false;
    runtime::LoadedChain pristine_;
    std::unique_ptr<runtime::ChainInstance> instance_;
};

// Squared-window counts of non-finite input pixels, to test "within reach" in O(1) per pixel.
class BadPixelField {
public:
    explicit BadPixelField(const Image& in) : w_(in.width), h_(in.height), sum_((w_ + 1) * (h_ + 1), 0) {
        for (int y = 0; y < h_; ++y) {
            for (int x = 0; x < w_; ++x) {
                const int bad = pixelFinite(in, x, y) ? 0 : 1;
                at(x + 1, y + 1) = bad + at(x, y + 1) + at(x + 1, y) - at(x, y);
            }
        }
    }
    [[nodiscard]] bool any() const { return sum_.back() > 0; }
    // A non-finite input pixel within Chebyshev distance r of (x, y)?
    [[nodiscard]] bool near(int x, int y, int r) const {
        const int x0 = std::max(0, x - r);
        const int y0 = std::max(0, y - r);
        const int x1 = std::min(w_, x + r + 1);
        const int y1 = std::min(h_, y + r + 1);
        return get(x1, y1) - get(x0, y1) - get(x1, y0) + get(x0, y0) > 0;
    }

private:
    long& at(int x, int y) { return sum_[static_cast<std::size_t>(y) * (w_ + 1) + x]; }
    [[nodiscard]] long get(int x, int y) const { return sum_[static_cast<std::size_t>(y) * (w_ + 1) + x]; }
    int w_;
    int h_;
    std::vector<long> sum_;
};

// The checks of one effect in one format, on one instance of its chain.
class StiffCheck {
public:
    StiffCheck(std::string effect, std::string format)
        : effect_(std::move(effect)), format_(std::move(format)) {
        const auto it = effectTraits().find(effect_);
        if (it == effectTraits().end()) {
            ADD_FAILURE() << "effects/" << effect_
                          << ".pp is not in the stiff suite's table (tests/gl/StiffSuiteGLTest.cpp, "
                             "docs/stability.md): give its reach and whether it has a positional term";
            return;
        }
        traits_ = it->second;
        Diagnostics d;
        chain_ = std::make_unique<StiffChain>(effect_, format_);
        if (!chain_->create({}, d)) {
            ADD_FAILURE() << effect_ << " " << format_ << ": the chain does not load\n"
                          << formatDiagnostics(d);
            chain_.reset();
        }
    }

    [[nodiscard]] bool ready() const { return chain_ != nullptr; }

    [[nodiscard]] std::string where(const std::string& caseName) const {
        return effect_ + " " + format_ + ", case '" + caseName + "'";
    }

    // Runs one input and checks its documented behaviour.
    void checkInput(const Input& in) {
        runtime::FrameTime t{1.7, 1.0 / 25.0, 42, 3};
        Diagnostics d;
        std::optional<Image> out = chain_->run(in.image, t, 1, d);
        ++cases_;
        if (!out) {
            ADD_FAILURE() << where(in.name) << ": the run failed (expected: " << in.expect << ")\n"
                          << formatDiagnostics(d);
            return;
        }
        if (out->width != in.image.width || out->height != in.image.height) {
            ADD_FAILURE() << where(in.name) << ": output " << out->width << "x" << out->height << " for a "
                          << in.image.width << "x" << in.image.height << " input";
            return;
        }
        const BadPixelField bad(in.image);
        if (!bad.any()) {
            if (std::optional<NonFinite> n = firstNonFinite(*out)) {
                ADD_FAILURE() << where(in.name) << ": finite input, non-finite output: first at "
                              << describe(*n) << "\n  " << chain_->firstBadStep(in.image, t, 1);
                return;
            }
            checkNoOverflow(in.name, *out);
        } else {
            const int reach = reachFor(traits_, in.image.width, in.image.height);
            if (reach != kGlobal && image::isFloat(out->type)) {
                for (int y = 0; y < out->height; ++y) {
                    for (int x = 0; x < out->width; ++x) {
                        if (!pixelFinite(*out, x, y) && !bad.near(x, y, reach)) {
                            ADD_FAILURE()
                                << where(in.name) << ": non-finite output beyond the effect's reach ("
                                << reach << " pixels) of every non-finite input pixel: "
                                << describe(nonFiniteAt(*out, x, y));
                            return;
                        }
                    }
                }
            }
        }
        // 8-bit chains dither every 8-bit step (the output rule), so a flat picture is flat only to the
        // dither times the effect's gain there: the constancy rule is held in float chains.
        if (in.constant && !traits_.positional && image::isFloat(out->type)) {
            checkConstant(in, *out);
        }
    }

    // In float32 chains no formula may overflow: an Inf a pass computes is stored as +-FLT_MAX by the output
    // rule, so a channel at FLT_MAX means an Inf (a power, a division) that the input did not call for.
    // Inputs reach 1e8 and parameters 1e6 at most here, far from 3.4e38.
    void checkNoOverflow(const std::string& caseName, const Image& out) {
        if (format_ != "R32G32B32A32F") {
            return;
        }
        if (std::optional<NonFinite> n = firstAtFloatMax(out)) {
            ADD_FAILURE() << where(caseName) << ": a formula overflowed (an Inf stored as FLT_MAX): first at "
                          << describe(*n);
        }
    }

    void checkConstant(const Input& in, const Image& out) {
        const bool half = format_ == "R16G16B16A16F";
        for (int c = 0; c < 4; ++c) {
            const double v0 = out.sample(0, 0, c);
            const double tol = (half ? 2e-3 : 1e-5) * std::max(1.0, std::fabs(v0));
            for (int y = 0; y < out.height; ++y) {
                for (int x = 0; x < out.width; ++x) {
                    const double v = out.sample(x, y, c);
                    if (!(std::fabs(v - v0) <= tol)) {
                        ADD_FAILURE()
                            << where(in.name) << ": a constant input gave a picture that is not constant: "
                            << "channel "
                            << "RGBA"[c] << " is " << v0 << " at (0, 0) but " << v << " at (" << x << ", "
                            << y << ") (tolerance " << tol << ")";
                        return;
                    }
                }
            }
        }
    }

    // Every extreme parameter case of the chain (see extremeParameterCases below).
    void checkParameters();

    [[nodiscard]] long cases() const { return cases_; }

private:
    std::string effect_;
    std::string format_;
    EffectTraits traits_;
    std::unique_ptr<StiffChain> chain_;
    long cases_ = 0;
};

// The count of cases run, for docs/stability.md's totals.
void reportCases(const std::string& what, long cases) {
    ::testing::Test::RecordProperty("cases", static_cast<int>(cases));
    std::printf("[ stiff    ] %s: %ld cases\n", what.c_str(), cases);
}

// ---------------------------------------------------------------------------------------------------------------
// Extreme parameters. Cases come from the parameters the chain's passes really have, by name; each has an
// expected outcome: the run succeeds with a finite picture, or the value is refused with a diagnostic code.

struct Setting {
    std::string target; // material stem (every pass of that material) or, for class attributes, the class
    std::string param;
    std::string value;
};

struct ParamCase {
    std::string name;
    std::vector<Setting> settings;
    bool classAttribute = false; // set at load (as --set on a class), which needs its own instance
    std::string refusedWith;     // expected diagnostic code; empty: expected to run with a finite output
    runtime::FrameTime time{1.7, 1.0 / 25.0, 42, 3};
    int frames = 1;
};

std::string repeat(const std::string& v, std::size_t n) {
    std::string s = v;
    for (std::size_t i = 1; i < n; ++i) {
        s += " " + v;
    }
    return s;
}

bool isInteger(format::ParamType t) {
    using P = format::ParamType;
    return t == P::Integer || t == P::Integer2 || t == P::Integer3 || t == P::Integer4;
}

// The extreme values of a parameter, by its (base) name: the issue's list first, then 0 and +-1e6 for every
// other number. Values are strings of one component, repeated for vectors.
std::vector<std::string> extremeValues(const std::string& base, format::ParamType type) {
    if (isInteger(type)) {
        return {"0", "-1", "64"};
    }
    std::vector<std::string> v;
    if (base == "EffectWeight") {
        v = {"-1", "0", "2", "1e6"};
    } else if (base.find("Gamma") != std::string::npos) {
        v = {"0", "-1", "-2.2", "1e6"};
    } else if (base == "WhiteLevel" || base == "WhiteCutoff") {
        v = {"0", "-1", "1e6"};
    } else if (base == "DeFogLevel" || base == "FogColor") {
        v = {"0", "1e30", "-1e30"};
    } else if (base == "Tau") {
        v = {"0", "-1", "1e30"};
    } else if (base == "Luminance") {
        v = {"-0.001", "0", "1e6"}; // -0.001: the divisor Luminance + 0.001 is 0
    } else if (base.find("Scale") != std::string::npos) {
        v = {"1e-6", "1e6", "0", "-1e6"};
    } else {
        v = {"0", "-1e6", "1e6"};
    }
    return v;
}

const std::set<std::string>& runtimeFilled() {
    // Filled by the runtime or a class every frame: an override would not reach the shader.
    static const std::set<std::string> s = {"TexelKernel", "TargetDimension", "Timer", "ScratchPos"};
    return s;
}

std::string baseName(const std::string& name) {
    const std::size_t b = name.find('[');
    return b == std::string::npos ? name : name.substr(0, b);
}

std::vector<ParamCase> extremeParameterCases(const runtime::LoadedChain& chain) {
    std::vector<ParamCase> out;
    std::set<std::pair<std::string, std::string>> seen; // (material, base name)
    for (const runtime::LoadedPass& p : chain.passes) {
        const std::string material = p.name();
        // Every element name of each array, per base name.
        std::map<std::string, std::vector<std::pair<std::string, format::ParamType>>> groups;
        for (const auto& [name, value] : p.params.all()) {
            if (value.type == format::ParamType::Texture || runtimeFilled().count(baseName(name)) != 0) {
                continue;
            }
            groups[baseName(name)].emplace_back(name, value.type);
        }
        // Scales: both axes at once. 1e-6 is accepted (targets of one pixel), 1e6 is beyond (0, 10000].
        if (groups.count("ScaleX") != 0 && groups.count("ScaleY") != 0) {
            if (seen.insert({material, "Scale"}).second) {
                for (const char* v : {"1e-6", "1e6"}) {
                    ParamCase c;
                    c.name = material + ".ScaleX,ScaleY=" + v;
                    c.settings = {{material, "ScaleX", v}, {material, "ScaleY", v}};
                    c.refusedWith = std::string(v) == "1e6" ? "PPM016" : "";
                    out.push_back(c);
                }
            }
            groups.erase("ScaleX");
            groups.erase("ScaleY");
        }
        for (const auto& [base, elements] : groups) {
            if (!seen.insert({material, base}).second) {
                continue;
            }
            const format::ParamType type = elements.front().second;
            const auto n = static_cast<std::size_t>(format::componentCount(type));
            std::vector<std::string> values;
            for (const std::string& v : extremeValues(base, type)) {
                values.push_back(repeat(v, n));
            }
            if (base == "PixelKernel") { // kernel offsets 0 and larger than any picture of the suite
                values = {"0 0", "1e4 1e4", "-1e4 1e4"};
            }
            for (const std::string& v : values) {
                ParamCase c;
                c.name = material + "." + base + (elements.size() > 1 ? "[*]" : "") + "=" + v;
                for (const auto& [name, t] : elements) {
                    c.settings.push_back({material, name, v});
                }
                out.push_back(c);
            }
        }
        // EndHDR with a fixed average luminance of 0 (the original's 0/0 everywhere), negative and huge.
        if (groups.count("AutomaticAverageLuminance") != 0 && groups.count("AverageLuminance") != 0 &&
            seen.insert({material, "FixedAverage"}).second) {
            for (const char* v : {"0", "-1", "1e30"}) {
                ParamCase c;
                c.name = material + ".AutomaticAverageLuminance=0,AverageLuminance=" + v;
                c.settings = {{material, "AutomaticAverageLuminance", "0"},
                              {material, "AverageLuminance", v}};
                out.push_back(c);
            }
        }
        // An empty and an inverted colour range (Clipper, Squisher).
        if (groups.count("MinColor") != 0 && groups.count("MaxColor") != 0 &&
            seen.insert({material, "MinMax"}).second) {
            ParamCase empty;
            empty.name = material + ".MinColor=MaxColor";
            empty.settings = {{material, "MinColor", "0.5 0.5 0.5 0.5"},
                              {material, "MaxColor", "0.5 0.5 0.5 0.5"}};
            out.push_back(empty);
            ParamCase inverted;
            inverted.name = material + ".MinColor>MaxColor";
            inverted.settings = {{material, "MinColor", "0.9 0.9 0.9 1"},
                                 {material, "MaxColor", "0.1 0.1 0.1 0"}};
            out.push_back(inverted);
        }
    }
    // The size attributes of the classes (pushed as 1/value and value into the down- and up-scaling passes):
    // set at load like --set PostProcessBloom.Strength=..., where a scale outside (0, 10000] is refused.
    for (const runtime::LoadedController& c : chain.controllers) {
        for (const char* attr : {"Strength", "LetterSize", "PixelSize"}) {
            if (!c.attributes.has(attr)) {
                continue;
            }
            for (const char* v : {"1e-6", "1e6", "0", "-4", "1e4"}) {
                ParamCase pc;
                pc.name = c.className + "." + attr + "=" + v;
                pc.settings = {{c.className, attr, std::string(v) + "," + v}};
                pc.classAttribute = true;
                pc.refusedWith = std::string(v) == "1e4" ? "" : "PPM016";
                out.push_back(pc);
            }
        }
    }
    // The clock: a time far from 0 (timers), and adaptation steps of 0, huge and negative seconds over three
    // frames (EndHDR adapts; the others must not care).
    ParamCase late;
    late.name = "time=1e7";
    late.time.time = 1e7;
    out.push_back(late);
    ParamCase huge;
    huge.name = "time=1e30";
    huge.time.time = 1e30;
    out.push_back(huge);
    for (double dt : {0.0, 1e30, -1e30, -1.0}) {
        ParamCase a;
        std::ostringstream os;
        os << "dt=" << dt << " x3 frames";
        a.name = os.str();
        a.time.dt = dt;
        a.frames = 3;
        out.push_back(a);
    }
    return out;
}

// Parameter values up to 1e6 in magnitude (not the fog's 1e30).
bool moderate(const ParamCase& pc) {
    for (const Setting& s : pc.settings) {
        std::istringstream in(s.value);
        std::string number;
        while (std::getline(in, number, ' ')) {
            if (!number.empty() && std::fabs(std::stod(number)) > 1e6) {
                return false;
            }
        }
    }
    return true;
}

// The input of the parameter cases: ramps, edges and noise in [-0.5, 2.5], with exact 0 and 1 pixels.
Image parameterInput() {
    Image img = pattern(23, 13, 21);
    for (int c = 0; c < 3; ++c) {
        img.store(0, 0, c, 0.0f);
        img.store(1, 0, c, 1.0f);
        img.store(11, 6, c, 0.0f);
    }
    return img;
}

void StiffCheck::checkParameters() {
    // Two inputs: the picture below and a single pixel (where kernels, warps and tiles all fall off the
    // edge).
    const std::vector<std::pair<std::string, Image>> inputs = {{"", parameterInput()},
                                                               {" (1x1)", pattern(1, 1, 22)}};
    const std::vector<ParamCase> cases = extremeParameterCases(chain_->chain());
    for (const ParamCase& pc : cases) {
        SCOPED_TRACE(pc.name);
        Diagnostics d;
        StiffChain* chain = chain_.get();
        std::unique_ptr<StiffChain> own;
        bool applied = true;
        if (pc.classAttribute) {
            std::vector<runtime::ParamOverride> overrides;
            for (const Setting& s : pc.settings) {
                overrides.push_back({s.target, s.param, s.value});
            }
            own = std::make_unique<StiffChain>(effect_, format_);
            applied = own->create(overrides, d);
            chain = own.get();
        } else {
            chain_->reset();
            for (const Setting& s : pc.settings) {
                applied = applied && runtime::applyOverride(chain_->chain(), {s.target, s.param, s.value}, d);
            }
        }
        if (!pc.refusedWith.empty()) {
            ++cases_;
            std::optional<Image> out;
            if (applied) {
                out = chain->run(inputs.front().second, pc.time, pc.frames, d);
            }
            bool coded = false;
            for (const Diagnostic& g : d.all()) {
                coded = coded || (g.code == pc.refusedWith && g.severity == Severity::Error);
            }
            EXPECT_TRUE(!out && coded) << where(pc.name) << ": expected to be refused with " << pc.refusedWith
                                       << ", got " << (out ? "a picture" : "no picture") << "\n"
                                       << formatDiagnostics(d);
            continue;
        }
        if (!applied) {
            ++cases_;
            ADD_FAILURE() << where(pc.name) << ": the value was refused (expected a finite picture)\n"
                          << formatDiagnostics(d);
            continue;
        }
        for (const auto& [suffix, input] : inputs) {
            ++cases_;
            std::optional<Image> out = chain->run(input, pc.time, pc.frames, d);
            if (!out) {
                ADD_FAILURE() << where(pc.name + suffix) << ": the run failed (expected a finite picture)\n"
                              << formatDiagnostics(d);
                continue;
            }
            if (std::optional<NonFinite> n = firstNonFinite(*out)) {
                ADD_FAILURE() << where(pc.name + suffix) << ": finite input, non-finite output: first at "
                              << describe(*n) << "\n  " << chain->firstBadStep(input, pc.time, pc.frames);
                continue;
            }
            if (moderate(pc)) {
                checkNoOverflow(pc.name + suffix, *out);
            }
        }
    }
    chain_->reset();
}

// ---------------------------------------------------------------------------------------------------------------
// The tests: per effect and format the synthetic inputs and the extreme parameters; per effect the HDR test
// files in every format (read once for the four).

class StiffSuite : public ::testing::TestWithParam<EffectFormat> {};

TEST_P(StiffSuite, SyntheticInputsAndExtremeParameters) {
    StiffCheck check(GetParam().effect, GetParam().format);
    ASSERT_TRUE(check.ready());
    for (const Input& in : syntheticInputs()) {
        SCOPED_TRACE(in.name);
        check.checkInput(in);
    }
    check.checkParameters();
    reportCases(GetParam().effect + " " + GetParam().format, check.cases());
}

INSTANTIATE_TEST_SUITE_P(Library, StiffSuite, ::testing::ValuesIn(effectFormatCases()),
                         [](const ::testing::TestParamInfo<EffectFormat>& i) {
                             return i.param.effect + "_" + i.param.format;
                         });

class StiffSuiteHdrFiles : public ::testing::TestWithParam<std::string> {};

TEST_P(StiffSuiteHdrFiles, EveryFormat) {
    std::string missing;
    const std::vector<Input> inputs = fileInputs(missing);
    if (inputs.empty()) {
        GTEST_SKIP() << "the OpenEXR test images are not there (" << missing
                     << "): ../shared/data/hdr/openexr-images is needed for this part of the stiff suite";
    }
    long cases = 0;
    for (const std::string& format : allFormats()) {
        StiffCheck check(GetParam(), format);
        ASSERT_TRUE(check.ready());
        for (const Input& in : inputs) {
            SCOPED_TRACE(format + " " + in.name);
            check.checkInput(in);
        }
        cases += check.cases();
    }
    reportCases(GetParam() + " (HDR files, every format)", cases);
}

INSTANTIATE_TEST_SUITE_P(Library, StiffSuiteHdrFiles, ::testing::ValuesIn(effectNames()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

} // namespace
} // namespace ppfx::test
