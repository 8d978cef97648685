// Precision advice for `ppfx check`: where a chain stores an intermediate result in 8 bits and the passes
// after it amplify the 8-bit steps (a gain, a sharpening kernel, a bloom's magnified upscale), the output
// bands. The advisor measures it without a GPU, with the accuracy report's float64 chain reference: the rest
// of the chain is run on a smooth ramp and on the same ramp rounded to 8 bits, and the difference of the two
// outputs, in 8-bit output steps, is what that intermediate costs. Above 1.5 steps it warns (PPC030), naming
// the pass whose output first exceeds it and what a half-float intermediate would cost instead.
#pragma once

#include "base/Diagnostic.h"
#include "reference/Reference.h"
#include "runtime/ChainLoader.h"
#include "runtime/Registries.h"

#include <optional>
#include <string>
#include <vector>

namespace ppfx::accuracy {

struct IntermediateCost {
    int pass = -1;        // the pass whose 8-bit output is the intermediate
    int amplifier = -1;   // the first later pass whose output differs by more than the limit (-1: none)
    double eightBit = 0;  // max difference at the chain's 8-bit output, in 8-bit steps, rounding to 8 bits
    double halfFloat = 0; // the same with the intermediate rounded to half float instead
};

class PrecisionAdvisor {
public:
    // The limit of the warning. Rounding the intermediate and the output already costs up to half a step
    // each, so up to one step is what any 8-bit chain has; above 1.5 a later pass has at least tripled the
    // intermediate's half-step rounding, which shows as bands on a gradient.
    static constexpr double kLimitSteps = 1.5;
    // The ramp: this many pixels per 8-bit step, so rounding makes visible plateaus.
    static constexpr int kRampWidth = 2048;
    static constexpr int kRampHeight = 4;

    PrecisionAdvisor(const reference::ReferenceRegistry& references, const runtime::Registries& registries);

    // The cost of every 8-bit intermediate of the chain (each pass with an 8-bit target that a later pass
    // reads). Chains with a pass that has no float64 reference are not measured (nullopt); so are parts of
    // chains the references reject.
    [[nodiscard]] std::optional<std::vector<IntermediateCost>>
    measure(const runtime::LoadedChain& chain) const;

    // measure(), then one PPC030 warning per intermediate above kLimitSteps, at the amplifying pass's
    // element.
    void advise(const runtime::LoadedChain& chain, Diagnostics& diags) const;

private:
    const reference::ReferenceRegistry& references_;
    const runtime::Registries& registries_;
};

} // namespace ppfx::accuracy
