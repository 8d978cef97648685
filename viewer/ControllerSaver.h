// Saving tuned values that a special class pushes (ParamValue::pushedBy). Every load pushes them again from
// the class's attributes, so writing them into the .mat or the pass would be undone without a word: they are
// saved as the attribute that gives them, into the child of that name of the .pp's <Controller> element
// (added when missing). A value no attribute gives exactly is refused with PPR012 saying why: one derived
// from an attribute (Bloom's ScaleX = 1/Strength), a fixed one (the EffectWeight rule's 1 on every pass but
// the last), one of a class named by <Pass Class=...> (no element for attributes), an attribute given by
// --set (which wins over the file), or an attribute that reaches other passes not tuned alike.
#pragma once

#include "base/Diagnostic.h"
#include "runtime/ChainLoader.h"
#include "viewer/Tuning.h"

#include <vector>

namespace ppfx::viewer {

class ControllerSaver {
public:
    // The chain as tuned: the live instance's, with the edits in its parameters.
    explicit ControllerSaver(const runtime::LoadedChain& tuned) : tuned_(tuned) {}

    // Saves the edits whose values controller k pushes. Returns the edits now held by the files (saved, or
    // already what the class pushes); the others are reported.
    std::vector<EditKey> save(int controller, const std::vector<EditKey>& edits, Diagnostics& diags) const;

private:
    struct Choice {
        EditKey edit;
        std::string attribute;
    };
    // The chain as a load with these attributes for controller k would push it.
    [[nodiscard]] runtime::LoadedChain pushed(int k, const runtime::ParameterBlock& attributes) const;
    [[nodiscard]] const std::vector<double>& tunedValue(const EditKey& e) const;
    // The attribute whose value, set to the edit's, makes the class push exactly that value; empty if none.
    [[nodiscard]] std::string copyingAttribute(int k, const EditKey& e) const;
    // Why no attribute gives the edit's value: derived from which attributes, or fixed.
    [[nodiscard]] std::string whyNot(int k, const EditKey& e) const;
    // The pushed values (other than the edits) that these attributes would change: "Desat of pass 1, ...".
    [[nodiscard]] std::string sideEffects(int k, const runtime::ParameterBlock& attributes,
                                          const std::vector<EditKey>& edits) const;
    bool write(int k, const std::vector<Choice>& choices, const runtime::ParameterBlock& attributes,
               Diagnostics& diags) const;
    [[nodiscard]] std::string describe(const EditKey& e) const; // "'ScaleX' of pass 0 (ColorDownFilter8)"

    const runtime::LoadedChain& tuned_;
};

} // namespace ppfx::viewer
