// A whole chain in float64: the plan's steps carried out on the CPU in order, each pass by its material's
// registered reference with the values the GPU run used (the passes' parameter blocks after their classes'
// pushes and this frame's updates), ingest, convert and egress by the exact sRGB curves. Every pass reads the
// reference's own earlier results, never the GPU's, so errors accumulate across passes as they would for a
// user; only the chain's input may be given as the GPU ingested it. Targets keep their format's range (8-bit:
// [0, 1], R8G8B8 alpha 1; half: +-65504) but not its precision: the rounding of each target is what the
// report measures.
#pragma once

#include "base/Diagnostic.h"
#include "plan/ChainPlan.h"
#include "reference/Reference.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::accuracy {

struct ChainReferenceResult {
    reference::RefImage
        working; // the last pass's output, in its working space (what the chain's target holds)
    reference::RefImage
        output;           // the image in the output encoding after egress (equal to working without one)
    int workingStep = -1; // the plan step whose output `working` is
};

class ChainReference {
public:
    ChainReference(const reference::ReferenceRegistry& references, const runtime::Registries& registries,
                   std::uint64_t seed);

    // The materials of the chain without a registered reference (empty: the chain can be run).
    [[nodiscard]] std::vector<std::string> missingReferences(const runtime::LoadedChain& chain) const;

    // Runs the plan on input (the uploaded image as RGBA, bottom-up, values as stored). `ingested` may give
    // the outputs of Ingest steps by step index (what the GPU's passes really got as their input in the
    // working space), which are then taken instead of converting input; every other step is computed.
    // Reports PPR020 (a pass without reference, a reference of the wrong size) and texture errors; returns
    // nothing then.
    std::optional<ChainReferenceResult> run(const runtime::LoadedChain& chain, const plan::ChainPlan& plan,
                                            const reference::RefImage& input, Diagnostics& diags,
                                            const std::map<int, reference::RefImage>& ingested = {});

    // The range of a step's target applied to an image in place (exposed for tests).
    static void applyTargetRange(reference::RefImage& img, const plan::Step& step);

private:
    const reference::RefImage* texture(const format::TextureSource& source, const SourceLocation& where,
                                       Diagnostics& diags);

    const reference::ReferenceRegistry& references_;
    const runtime::Registries& registries_;
    std::uint64_t seed_ = 0;
    std::map<std::string, reference::RefImage> textures_; // material textures, by file or generator + args
};

} // namespace ppfx::accuracy
