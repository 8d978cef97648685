// Plan stage: sizes, formats, colour spaces, conversions and render-target slots of a loaded chain for one
// input size, decided without a GPU. The instance only carries the plan out; tests check plans directly.
#pragma once

#include "format/TextureFormat.h"
#include "image/Image.h"
#include "runtime/ChainLoader.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::plan {

// What the numbers in a texture mean: display-encoded (sRGB) values or linear light.
enum class Space { Srgb, Linear };
const char* spaceName(Space s);

// The working space of a chain format (SPEC §4): 8-bit formats process the stored (sRGB) values, as the
// original and ImageMagick do; float formats work in linear light.
Space workingSpace(format::TextureFormat f);

enum class StepKind {
    Ingest,  // the input image converted into a working space, to serve as SceneColor there
    Convert, // a pass output converted into the next pass's working space
    Pass,    // a material pass
    Egress,  // the final image converted into the output file's encoding and type
};
const char* stepKindName(StepKind k);

// A pass run inside a fused step's program after the step's first pass (shader/PassFusion.h): its value
// never reaches a target, and the program stores it as the step it would have been would have stored it.
struct FusedStage {
    int pass = -1;
    format::TextureFormat format = format::TextureFormat::R8G8B8;
    double outputLimit = 0.0; // the output rule of the value before this stage reads it, as Step's
    double ditherAmplitude = 0.0;
    unsigned ditherSalt = 0;
};

// The render target format of an Egress step, by output pixel type.
enum class TargetType { Chain, U8, U16, F16, F32 };

struct Step {
    StepKind kind = StepKind::Pass;
    int pass = -1; // index into LoadedChain::passes for Pass steps
    int width = 0;
    int height = 0;
    format::TextureFormat format = format::TextureFormat::R8G8B8; // chain format of the target
    TargetType targetType = TargetType::Chain; // Egress steps write the output type directly
    Space space = Space::Srgb;                 // space of the values this step writes
    Space fromSpace = Space::Srgb;             // Ingest/Convert/Egress: space of what it reads
    int source = -1;                           // step whose output is SourceColor; -1 = the uploaded input
    int scene = -1;                            // step whose output is SceneColor;  -1 = the uploaded input
    int slot = -1;                             // render target slot written
    int lastUse = -1;                          // last step reading this output (the final step: the readback)
    double scaleX = 1.0;                       // this pass's own ScaleX/ScaleY
    double scaleY = 1.0;
    bool rectOutput = false; // the next step samples this output through a sampler2DRect
    // The output rule (shaders/common/output.glsl): the largest finite magnitude the target stores, to which
    // float targets clamp (0: no clamp), and the peak-to-peak dither of 8-bit targets in 8-bit steps (0:
    // none).
    double outputLimit = 0.0;
    double ditherAmplitude = 0.0;
    // The dither pattern's salt: the index this step has in the plan without fusion, so fusing leaves every
    // pattern, and so every stored value, as it was.
    unsigned ditherSalt = 0;
    // Pass steps that run several passes in one program: the rules of the values between them, in order;
    // fused[k] is the rule of the value pass k of the step writes, and fused[k].pass is the pass k + 1 that
    // reads it (pass = the first). The step's own fields describe its last pass's output.
    std::vector<FusedStage> fused;
    [[nodiscard]] int lastPass() const { return fused.empty() ? pass : fused.back().pass; }
};

// The dither added before an 8-bit target rounds: at most +-0.48 of a step, so the stored value stays within
// one step of the exact one.
inline constexpr double kDitherAmplitude = 0.96;

struct Slot {
    int width = 0;
    int height = 0;
    format::TextureFormat format = format::TextureFormat::R8G8B8;
    TargetType targetType = TargetType::Chain;
    bool rect = false;
};

// How a pass's shader samples its inputs, known once its program is compiled (sampler2DRect or sampler2D).
struct PassSampling {
    bool sourceRect = false;
    bool sceneRect = false;
    bool usesSource = true; // false: the pass never reads SourceColor, so what comes before it is not needed
    bool usesScene = true;
    // Fusion (shader/PassFusion.h): the pass may be part of a fused program, and may run on the value of the
    // pass before it (it reads SourceColor only at its own pixel); the texture units it needs there.
    bool fusable = false;
    bool perPixelSource = false;
    int textureUnits = 0;
    std::string fusionNote; // why not, for explain
};

// A pass the plan leaves out, and why.
struct SkippedPass {
    int pass = -1;
    std::string reason;
};

struct PlanOptions {
    std::optional<Space> inputSpace; // default: sRGB for integer inputs, linear for float ones
    Space outputSpace = Space::Srgb; // the output file's encoding
    image::PixelType outputType = image::PixelType::U8;
    int maxTargetSize = 16384;          // the GPU's limit (the instance passes the real one)
    std::vector<PassSampling> sampling; // per pass; missing entries mean sampler2D
    bool dither = true;                 // dither every step that writes an 8-bit target
    // Run consecutive per-pixel passes in one program (off for the viewer, whose per-pass switches and times
    // need every pass on its own).
    bool fuse = true;
    int maxFusedTextureUnits =
        16; // units a fused program may use (the driver's limit, 2 kept for the engine)
    int maxFusedPasses = 32;
    // The most memory the chain's render targets may take together (PPR014); 0: no limit. The instance sets
    // the context's budget when this is 0 (gpu::memoryBudget), --max-gpu-memory sets it explicitly.
    std::size_t maxTargetBytes = 0;
};

// The GPU memory of one pooled target.
std::size_t slotBytes(const Slot& s);

// What a step's target stores: the limit of its float type (65504, FLT_MAX) or 0 for integer targets, and
// whether it holds 8 bits per channel.
double targetFiniteLimit(const Step& st);
bool targetIsEightBit(const Step& st);

struct ChainPlan {
    int inputWidth = 0;
    int inputHeight = 0;
    Space inputSpace = Space::Srgb;
    std::vector<Step> steps;
    std::vector<Slot> slots;
    int outputStep = -1; // -1: the output is the input itself (no step)
    int outputWidth = 0;
    int outputHeight = 0;
    std::vector<SkippedPass> skipped; // passes whose output nothing reads
    int unfusedSteps = 0;             // the step count without fusion (explain's comparison)
    int slotsWithoutReuse = 0;        // targets the steps would need without liveness (one per step)
    [[nodiscard]] std::size_t targetBytes() const; // GPU memory of all slots (slotBytes summed)
};

// Reports PPR006 (a target larger than maxTargetSize) and returns nothing on error.
std::optional<ChainPlan> planChain(const runtime::LoadedChain& chain, int width, int height,
                                   image::Encoding inputEncoding, const PlanOptions& options,
                                   Diagnostics& diags);

// The scale annotations of a pass (ScaleX/ScaleY, or fScaleX/fScaleY), 1 when absent.
double passScale(const runtime::ParameterBlock& params, bool y);

// Size of a scaled target: ceil(base * scale) (so a down-scaled target still covers its whole source),
// at least 1; values within 1e-6 of an integer snap to it so 1/3 * 3 returns to the original size.
int scaledSize(int base, double cumulativeScale);

} // namespace ppfx::plan
