#include "format/MaterialResolver.h"

#include <array>
#include <filesystem>
#include <utility>

namespace ppfx::format {

std::string materialNameForEffect(const std::string& effectName) {
    static constexpr std::array<std::pair<const char*, const char*>, 3> kRenamed{{
        {"CombineAdd4", "ColorCombine4"},
        {"CombineAdd8", "ColorCombine8"},
        {"CombineMultiplicate", "ColorCombineMul"},
    }};
    for (const auto& [from, to] : kRenamed) {
        if (effectName == from) {
            return to;
        }
    }
    return effectName.rfind("Color", 0) == 0 ? effectName : "Color" + effectName;
}

std::optional<ResolvedMaterial> resolveMaterial(const std::string& ref, const std::string& baseDir,
                                                const SearchPaths& paths, std::string& lookedFor) {
    const std::filesystem::path p(ref);
    std::string wanted = ref;
    if (p.extension() == ".plfx" || p.extension() == ".PLFX") {
        wanted = "PostProcess/" + materialNameForEffect(p.stem().string()) + ".mat";
    }
    lookedFor = wanted;
    if (auto r = resolveFile(wanted, baseDir, paths.materialRoots)) {
        return ResolvedMaterial{*r, wanted};
    }
    return std::nullopt;
}

} // namespace ppfx::format
