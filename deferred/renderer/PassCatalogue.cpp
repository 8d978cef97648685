#include "renderer/PassCatalogue.h"

#include "renderer/GBufferLayout.h"

namespace ppfx::deferred {

namespace {

using format::ParamType;

// The cross-bilateral blur shared by the two AO passes (the original's SRPDeferredSSAO base).
std::vector<PassParameter> withBlur(std::vector<PassParameter> p) {
    p.push_back({"Contrast", ParamType::Float, {1.25}, "AO contrast"});
    p.push_back({"BlurRadius", ParamType::Float, {2.0}, "blur radius in pixels"});
    p.push_back({"BlurSharpness", ParamType::Float, {16.0}, "depth sensitivity of the blur"});
    p.push_back({"ResolutionScale", ParamType::Float, {0.5}, "AO resolution relative to the image, (0, 1]"});
    p.push_back({"SceneScale", ParamType::Float, {1.0}, "scene units per metre of the AO radii"});
    return p;
}

std::vector<PassType> build() {
    std::vector<std::string> views;
    for (const GBufferView& v : gbufferViews()) {
        views.push_back(v.name);
    }
    return {
        {"GBuffer",
         "fills RT0..RT3 and the stencil from the scene's opaque and masked geometry",
         true,
         {},
         {"NoDiffuseMap", "NoSpecular", "NoSpecularMap", "NoNormalMap", "NoParallax", "NoFresnelReflection",
          "NoReflectionMap", "NoStencil", "NoGammaCorrection"},
         {}},
        {"HBAO",
         "horizon-based ambient occlusion into RT0.a (one of HBAO and HDAO per run)",
         true,
         withBlur({{"NumberOfSteps", ParamType::Integer, {8}, "steps per direction"},
                   {"NumberOfDirections", ParamType::Integer, {8}, "directions per pixel"},
                   {"AORadius", ParamType::Float, {0.25}, "radius in scene units"},
                   {"AngleBias", ParamType::Float, {30.0}, "degrees, in [0, 90)"},
                   {"Attenuation", ParamType::Float, {1.0}, "falloff with distance"},
                   {"RandomUVScale", ParamType::Float2, {20.0, 20.0}, "tiling of the random rotations"}}),
         {"NoNormals", "NoBlur"},
         {}},
        {"HDAO",
         "high-definition ambient occlusion into RT0.a (one of HBAO and HDAO per run)",
         false,
         withBlur(
             {{"AORejectRadius", ParamType::Float, {0.43}, "depth difference beyond which no occlusion"},
              {"AOAcceptRadius", ParamType::Float, {0.00312}, "depth difference below which no occlusion"},
              {"NormalScale", ParamType::Float, {0.3}, "normal offset of the second test"},
              {"AcceptAngle", ParamType::Float, {0.98}, "normal agreement that skips a pixel"},
              {"NumberOfRingGathers", ParamType::Integer, {20}, "1..20"},
              {"NumberOfRings", ParamType::Integer, {4}, "1..4"}}),
         {"NoNormals", "NoBlur"},
         {}},
        {"Ambient",
         "ambient light times albedo and AO, plus self-illumination",
         true,
         {{"AmbientColor", ParamType::Float3, {0.2, 0.2, 0.2}, "linear RGB"}},
         {"NoAlbedo", "NoAmbientOcclusion", "NoSelfIllumination", "NoStencil"},
         {}},
        {"Glow",
         "blurred glow of the emissive parts with a glow factor",
         true,
         {{"GlowFactor", ParamType::Float, {1.0}, "gain"},
          {"GlowBlurPasses", ParamType::Integer, {4}, "Gaussian passes"},
          {"GlowDownscale", ParamType::Float, {8.0}, "at least 1"}},
         {"NoDiscard", "NoBlending"},
         {}},
        {"Lighting",
         "Blinn-Phong with half vector for every point, spot and directional light",
         true,
         {},
         {"NoAlbedo", "NoSpecular", "NoSpecularColor", "NoSpecularExponent", "NoProjectivePointLights",
          "NoProjectiveSpotLights", "NoDiscard", "NoGammaCorrection", "AmbientOcclusion"},
         {{"Attenuation", {"InverseSquare", "Linear"}}}},
        {"GodRays",
         "volumetric light scattering from the emissive parts",
         true,
         {{"NumberOfSamples", ParamType::Integer, {20}, "samples along each ray"},
          {"Density", ParamType::Float, {0.3}, "> 0"},
          {"Weight", ParamType::Float, {0.2}, "per sample"},
          {"Decay", ParamType::Float, {0.9}, "per sample, (0, 1]"},
          {"LightPosition", ParamType::Float2, {0.5, 0.5}, "normalized screen, lower-left origin"},
          {"Color", ParamType::Float3, {0.15, 0.15, 0.15}, "exposure of the rays"}},
         {"NoDiscard", "NoBlending"},
         {}},
        {"DepthFog",
         "fog by linear view depth, normalized by the far plane",
         false,
         {{"FogColor", ParamType::Float4, {0.5, 0.5, 0.5, 1.0}, "linear RGBA"},
          {"FogStart", ParamType::Float, {0.0}, "linear mode, [0, 1] of the far plane"},
          {"FogEnd", ParamType::Float, {1.0}, "linear mode"},
          {"FogDensity", ParamType::Float, {1.0}, "exponential modes"}},
         {"DisableBlending"},
         {{"Mode", {"Exponential", "Linear", "Exponential2"}}}},
        {"EdgeAA",
         "anti-aliasing by depth and normal edge detection",
         true,
         {{"WeightScale", ParamType::Float, {1.0}, "strength"}},
         {"MoreSamples", "ShowEdges", "ShowEdgesOnly"},
         {}},
        {"DOF",
         "depth of field",
         false,
         {{"EffectWeight", ParamType::Float, {1.0}, "0 = off"},
          {"NearPlaneDepth", ParamType::Float, {0.5}, "view depth, fully blurred in front"},
          {"FocalPlaneDepth", ParamType::Float, {5.0}, "view depth in focus"},
          {"FarPlaneDepth", ParamType::Float, {10.0}, "view depth, fully blurred behind"},
          {"BlurrinessCutoff", ParamType::Float, {0.8}, "largest blur, [0, 1]"},
          {"BlurPasses", ParamType::Integer, {2}, "Gaussian passes"},
          {"BlurDownscale", ParamType::Float, {4.0}, "at least 1"}},
         {"DebugDepthBlur", "DebugBlur"},
         {}},
        {"EndHDR",
         "log-average luminance, eye adaptation, Reinhard tone mapping, HDR bloom, gamma",
         true,
         {{"LuminanceConvert", ParamType::Float3, {0.2125, 0.7154, 0.0721}, "luminance weights"},
          {"Key", ParamType::Float, {0.72}, "middle grey of the result"},
          {"WhiteLevel", ParamType::Float, {100.0}, "scene luminance that maps to white"},
          {"AverageLuminance", ParamType::Float, {0.02}, "used with NoAutomaticAverageLuminance"},
          {"Tau", ParamType::Float, {0.5}, "adaptation rate per second"},
          {"BloomBrightThreshold", ParamType::Float, {0.5}, "after tone mapping"},
          {"BloomFactor", ParamType::Float, {1.0}, "gain"},
          {"BloomBlurPasses", ParamType::Integer, {4}, "Gaussian passes"},
          {"BloomDownscale", ParamType::Float, {8.0}, "at least 1"},
          {"Gamma", ParamType::Float, {2.2}, "> 0"}},
         {"NoToneMapping", "NoAutomaticAverageLuminance", "NoLightAdaptation", "NoBloom",
          "NoGammaCorrection"},
         {{"ColourScaling", {"LuminanceRatio", "Original"}}}},
        {"GBufferDebug", "shows one GBuffer channel instead of the image", false, {}, {}, {{"View", views}}},
    };
}

} // namespace

const std::vector<PassType>& passCatalogue() {
    static const std::vector<PassType> catalogue = build();
    return catalogue;
}

const PassType* findPassType(std::string_view name) {
    for (const PassType& t : passCatalogue()) {
        if (t.name == name) {
            return &t;
        }
    }
    return nullptr;
}

} // namespace ppfx::deferred
