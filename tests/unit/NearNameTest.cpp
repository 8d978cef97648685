// "Did you mean" (base/NearName.h): the suggestions an author gets for a misspelt name. The distances are
// counted by hand: Softnes -> Softness one insertion, Tnit -> Tint one swap.
#include "base/NearName.h"

#include <gtest/gtest.h>

namespace {

using ppfx::didYouMean;
using ppfx::nearestName;

TEST(NearNameTest, OneLetterMissingDoubledWrongOrSwapped) {
    const std::vector<std::string> names = {"EffectWeight", "Softness", "Tint", "Timer"};
    EXPECT_EQ(nearestName("Softnes", names), "Softness");
    EXPECT_EQ(nearestName("Softtness", names), "Softness");
    EXPECT_EQ(nearestName("Softnass", names), "Softness");
    EXPECT_EQ(nearestName("Tnit", names), "Tint");
    EXPECT_EQ(nearestName("EffectWieght", names), "EffectWeight");
}

TEST(NearNameTest, CaseAloneWinsOverAnyOtherCandidate) {
    EXPECT_EQ(nearestName("r8g8b8", {"R8G8B8A8", "R8G8B8"}), "R8G8B8");
    EXPECT_EQ(nearestName("float3", {"Float2", "Float3"}), "Float3");
}

TEST(NearNameTest, FarNamesAndTheNameItselfAreNotSuggested) {
    const std::vector<std::string> names = {"EffectWeight", "Softness"};
    EXPECT_FALSE(
        nearestName("Brightness", names).has_value()); // 4 edits from Softness: too far for 10 letters
    EXPECT_FALSE(nearestName("Soft", names).has_value());
    EXPECT_FALSE(nearestName("Softness", names).has_value());
    EXPECT_FALSE(nearestName("", names).has_value());
    EXPECT_FALSE(nearestName("Ab", {"Xy"}).has_value()); // 2 edits: a short name allows one
    EXPECT_EQ(nearestName("Ab", {"Xb"}), "Xb");
}

TEST(NearNameTest, TiesGoToTheEarlierCandidate) {
    EXPECT_EQ(nearestName("Pas", {"Pass", "Past"}), "Pass");
    EXPECT_EQ(nearestName("Pas", {"Past", "Pass"}), "Past");
}

TEST(NearNameTest, TheSuggestionText) {
    EXPECT_EQ(didYouMean("Softnes", {"Softness"}), " (did you mean 'Softness'?)");
    EXPECT_EQ(didYouMean("Zzz", {"Softness"}), "");
}

TEST(NearNameTest, VeryLongNamesAreNotCompared) {
    const std::string longName(300, 'a');
    EXPECT_FALSE(nearestName(longName, {longName + "b"}).has_value());
}

} // namespace
