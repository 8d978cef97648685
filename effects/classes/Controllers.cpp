// The original's controller table (pixellight-behaviour §1.2.2) as data: one entry per special class, with
// its attributes and defaults, how they reach the chain's passes, and whether a timer runs. OldFilm has its
// own file.
//
// Reach: "all" sets every pass holding a parameter of that name (the original's rule); "first" only pass 0.
// Scale pushes set P[down].Scale = 1/value and P[up].Scale = value (Strength, LetterSize, PixelSize), so the
// down- and up-sampling passes of Bloom, Blur, Glow, ... follow one attribute.
#include "classes/Builtins.h"

#include <cmath>

namespace ppfx::effects {

namespace {

using format::ParamType;

struct Attr {
    const char* name;
    ParamType type;
    std::vector<double> defaults;
    const char* param = nullptr; // the pass parameter it sets, when not the same name; "" = not pushed
};

struct ScalePush {
    const char* attribute;
    int downPass; // gets 1/value; -1 for none
    int upPass;   // gets value
};

enum class Reach { All, First };
enum class Timer { None, Plain, Wrap2Pi };

struct Spec {
    const char* name;
    const char* description;
    std::vector<Attr> attributes;
    Reach reach = Reach::All;
    std::vector<ScalePush> scales = {};
    Timer timer = Timer::None;
};

const std::vector<double> kL709 = {0.2125, 0.7154, 0.0721};
const std::vector<double> kL601Typo = {0.299, 0.587,
                                       0.184}; // the original's (0.184 for 0.114), kept as its look

std::vector<Spec> specs() {
    using P = ParamType;
    return {
        {"PostProcessASCII",
         "letters of LetterSize pixels",
         {{"LetterSize", P::Float2, {16, 16}, ""}},
         Reach::All,
         {{"LetterSize", 0, 1}}},
        {"PostProcessBlackAndWhite",
         "hard black and white",
         {{"LuminanceConvert", P::Float3, kL601Typo}, {"MiddleIntensity", P::Float, {0.5}}}},
        {"PostProcessBleach", "bleach bypass", {{"Opacity", P::Float, {1.0}}}},
        {"PostProcessBloom",
         "bright things glow",
         {{"Luminance", P::Float, {0.08}},
          {"MiddleGray", P::Float, {0.18}},
          {"WhiteCutoff", P::Float, {0.99}},
          {"BloomScale", P::Float, {1.2}},
          {"Strength", P::Float2, {8, 8}, ""}},
         Reach::All,
         {{"Strength", 0, 6}}},
        {"PostProcessBloomToneMap",
         "bloom and tone mapping of HDR images",
         {{"BloomScale", P::Float, {0.8}},
          {"Strength", P::Float2, {4, 4}, ""},
          {"ExposureLevel", P::Float, {0.05}},
          {"GammaLevel", P::Float, {1.8}},
          {"DeFogLevel", P::Float, {0.0}},
          {"FogColor", P::Float3, {1, 1, 1}}},
         Reach::All,
         {{"Strength", 0, 3}}},
        {"PostProcessBlur",
         "blur",
         {{"BloomScale", P::Float, {1.0}}, {"Strength", P::Float2, {4, 4}, ""}},
         Reach::All,
         {{"Strength", 0, 3}}},
        {"PostProcessBrightPass",
         "keeps the bright parts",
         {{"Luminance", P::Float, {0.08}},
          {"MiddleGray", P::Float, {0.18}},
          {"WhiteCutoff", P::Float, {0.8}}},
         Reach::First},
        {"PostProcessBrighten",
         "blends towards a colour",
         {{"BlendColor", P::Float3, {1, 1, 1}}, {"Opacity", P::Float, {0.5}}}},
        {"PostProcessChalk",
         "chalk drawing",
         {{"ColorScale", P::Float2, {10, 10}},
          {"PixelKernel0", P::Float2, {1, 1}, "PixelKernel[0]"},
          {"PixelKernel1", P::Float2, {-1, -1}, "PixelKernel[1]"}}},
        {"PostProcessClipper",
         "clamps colours",
         {{"MinColor", P::Float4, {0.2, 0.5, 0.3, 1}}, {"MaxColor", P::Float4, {0.8, 0.9, 1, 1}}}},
        {"PostProcessColorFilter", "multiplies by a colour", {{"Filter", P::Float4, {1, 0.4, 0.4, 1}}}},
        {"PostProcessCombineMultiplicate",
         "multiplies with the scene",
         {{"Scale", P::Float2, {1, 1}, ""}},
         Reach::All,
         {{"Scale", -1, 0}}},
        {"PostProcessCrazyBars",
         "colour bars, animated",
         {{"ColorScaleY", P::Float, {1.0}}},
         Reach::All,
         {},
         Timer::Wrap2Pi},
        {"PostProcessCrazyColors",
         "colour waves, animated",
         {{"ColorScaleX", P::Float3, {2, 2, 2}},
          {"ColorSpeedX", P::Float3, {1, 1, 1}},
          {"ColorOffsetX", P::Float3, {10, 20, 30}},
          {"ColorScaleY", P::Float3, {2, 2, 2}},
          {"ColorSpeedY", P::Float3, {2, 2.5, 3}},
          // [BUG] fixed: the original pushed this attribute into ColorOffsetX, so it never reached the
          // shader.
          {"ColorOffsetY", P::Float3, {10, 20, 30}}},
         Reach::All,
         {},
         Timer::Plain},
        {"PostProcessDiagonalBlur",
         "diagonal blur",
         // [QUIRK] changed: the original divided its 5 taps by 4 (25 % brighter); 5 keeps brightness.
         {{"ColorScale", P::Float, {5}},
          {"PixelKernel0", P::Float2, {2, 2}, "PixelKernel[0]"},
          {"PixelKernel1", P::Float2, {4, 4}, "PixelKernel[1]"},
          {"PixelKernel2", P::Float2, {-6, 6}, "PixelKernel[2]"},
          {"PixelKernel3", P::Float2, {8, 8}, "PixelKernel[3]"}}},
        {"PostProcessEdgeDetect",
         "edges",
         {{"LuminanceConvert", P::Float3, kL709},
          {"PixelKernel0", P::Float2, {0, 1}, "PixelKernel[0]"},
          {"PixelKernel1", P::Float2, {1, 0}, "PixelKernel[1]"},
          {"PixelKernel2", P::Float2, {0, -1}, "PixelKernel[2]"},
          {"PixelKernel3", P::Float2, {-1, 0}, "PixelKernel[3]"}}},
        {"PostProcessEmbossed",
         "embossed relief",
         {{"StartColor", P::Float3, {0.5, 0.5, 0.5}},
          {"ColorScale", P::Float2, {2, 2}},
          {"PixelKernel0", P::Float2, {-1, -1}, "PixelKernel[0]"},
          {"PixelKernel1", P::Float2, {1, 1}, "PixelKernel[1]"}}},
        {"PostProcessInverse", "negative", {}},
        {"PostProcessLaplaceSharpen", "Laplace sharpening", {}},
        {"PostProcessSharpen", "3x3 sharpening", {}},
        {"PostProcessLayer",
         "blends a layer texture (LayerMap: set it as a texture override of the pass)",
         {{"Blend", P::Float4, {1, 1, 1, 1}}}},
        {"PostProcessMonochrome", "grey", {{"LuminanceConvert", P::Float3, kL709}}},
        {"PostProcessPixel",
         "big pixels of PixelSize",
         {{"PixelSize", P::Float2, {4, 4}, ""}},
         Reach::All,
         {{"PixelSize", 0, 1}}},
        {"PostProcessPosterize", "fewer colours", {{"Gamma", P::Float, {1.0}}, {"Colors", P::Float, {8}}}},
        {"PostProcessPull",
         "pulls the image towards a point",
         {{"WarpPoint", P::Float2, {300, 300}},
          {"WarpScale", P::Float, {-5}},
          {"WarpDimension", P::Float, {500}}}},
        {"PostProcessRadialBlur",
         "zoom blur around a point",
         {{"WarpPoint", P::Float2, {300, 300}},
          {"BlurStart", P::Float, {1.0}},
          {"BlurWidth", P::Float, {-0.2}}}},
        {"PostProcessSepia",
         "sepia toning",
         {{"Desat", P::Float, {0.5}},
          {"Toned", P::Float, {1.0}},
          {"LightColor", P::Float3, {1, 0.9, 0.5}},
          {"DarkColor", P::Float3, {0.2, 0.05, 0}}}},
        {"PostProcessSepia2",
         "sepia by a colour matrix",
         {{"TintColor0", P::Float4, {0.299, 0.587, 0.184, 0.31}, "TintColor[0]"},
          {"TintColor1", P::Float4, {0.299, 0.587, 0.184, 0.17}, "TintColor[1]"},
          {"TintColor2", P::Float4, {0.299, 0.587, 0.184, -0.09}, "TintColor[2]"}}},
        {"PostProcessSquisher",
         "maps a colour range to [0,1]",
         {{"MinColor", P::Float4, {0.2, 0.5, 0.3, 1}}, {"MaxColor", P::Float4, {0.8, 0.9, 1, 1}}}},
        {"PostProcessThermal", "thermal camera", {{"LuminanceConvert", P::Float3, kL601Typo}}},
        {"PostProcessTiles",
         "glass tiles",
         {{"Tiles", P::Float, {65}},
          {"EdgeWidth", P::Float, {0.15}},
          {"EdgeColor", P::Float3, {0.7, 0.7, 0.7}}}},
        {"PostProcessToneMap",
         "exposure and gamma of HDR images",
         {{"ExposureLevel", P::Float, {1}},
          {"GammaLevel", P::Float, {1}},
          {"DeFogLevel", P::Float, {0}},
          {"FogColor", P::Float3, {1, 1, 1}}}},
        {"PostProcessWaves",
         "waves, animated",
         {{"Offset", P::Float2, {1, 1}}, {"Speed", P::Float2, {10, 10}}, {"Scale", P::Float2, {2, 2}}},
         Reach::All,
         {},
         Timer::Plain},
        {"PostProcessGlow",
         "glow of the bright parts",
         {{"Strength", P::Float2, {8, 8}, ""},
          {"Luminance", P::Float, {0.08}},
          {"MiddleGray", P::Float, {0.18}},
          {"WhiteCutoff", P::Float, {0.99}},
          {"BloomScale", P::Float, {1.5}}},
         Reach::All,
         {{"Strength", 0, 6}}},
        {"PostProcessDepthOfField",
         "depth of field from the scene's alpha",
         {{"NearBlurDepth", P::Float, {0.15}},
          {"FocalPlaneDepth", P::Float, {0.25}},
          {"FarBlurDepth", P::Float, {25}},
          {"BlurrinessCutoff", P::Float, {0.8}},
          {"BloomScale", P::Float, {1.0}},
          {"Strength", P::Float2, {4, 4}, ""}},
         Reach::All,
         {{"Strength", 0, 3}}},
    };
}

class TimerController final : public runtime::PassController {
public:
    explicit TimerController(bool wrap) : wrap_(wrap) {}
    void update(const runtime::FrameTime& t, const runtime::ParameterBlock&,
                const runtime::ControllerScope& scope) override {
        // The original summed dt per frame; the closed form is the clock's time. CrazyBars uses Timer only as
        // "+ T" inside sin/cos, so a 2 pi wrap changes no pixel and keeps float precision on long sequences.
        const double twoPi = 2.0 * 3.14159265358979323846;
        scope.setAll("Timer", {wrap_ ? std::fmod(t.time, twoPi) : t.time});
    }

private:
    bool wrap_;
};

void configure(const Spec& spec, const runtime::ParameterBlock& attrs,
               const runtime::ControllerScope& scope) {
    for (const Attr& a : spec.attributes) {
        const std::string param = a.param == nullptr ? a.name : a.param;
        const runtime::ParamValue* v = attrs.find(a.name);
        if (param.empty() || v == nullptr) {
            continue;
        }
        if (spec.reach == Reach::First) {
            scope.setPass(0, param, v->values);
        } else {
            scope.setAll(param, v->values);
        }
    }
    for (const ScalePush& s : spec.scales) {
        const runtime::ParamValue* v = attrs.find(s.attribute);
        if (v == nullptr || v->values.size() < 2) { // non-positive values are refused by the loader (PPM016)
            continue;
        }
        if (s.downPass >= 0) {
            scope.setScale(static_cast<std::size_t>(s.downPass), 1.0 / v->values[0], 1.0 / v->values[1]);
        }
        scope.setScale(static_cast<std::size_t>(s.upPass), v->values[0], v->values[1]);
    }
}

} // namespace

void registerControllers(runtime::Registries& r) {
    for (const Spec& spec : specs()) {
        runtime::PassClassInfo info;
        info.name = spec.name;
        info.description = spec.description;
        for (const Attr& a : spec.attributes) {
            info.attributes.push_back({a.name, a.type, a.defaults, ""});
        }
        info.configure = [spec](const runtime::ParameterBlock& attrs, const runtime::ControllerScope& scope) {
            configure(spec, attrs, scope);
        };
        if (spec.timer != Timer::None) {
            const bool wrap = spec.timer == Timer::Wrap2Pi;
            info.create = [wrap] { return std::make_unique<TimerController>(wrap); };
        }
        r.classes.add(std::move(info));
    }
}

} // namespace ppfx::effects
