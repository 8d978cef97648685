// The scene-renderer file (.sr): which deferred passes run, in which order, with which parameters. Users
// reorder, disable and parametrize passes in it; every problem is reported at once with file:line:col.
//
// <SceneRenderer Version="1">
//   <General GBuffer="FP16" EnvironmentMap="studio.exr" />
//   <Pass Type="GBuffer" />
//   <Pass Type="HBAO" Flags="NoBlur"> <Float Name="AORadius">0.5</Float> </Pass>
//   <Pass Type="DepthFog" Enabled="true" Mode="Linear" />
//   ...
// </SceneRenderer>
//
// Codes: PPD020 the root is not <SceneRenderer>; PPD021 a Pass without Type or of an unknown type; PPD022 a
// parameter the pass type does not have, or of another type; PPD023 an unknown flag; PPD024 a bad Enabled or
// choice value (Mode, View); PPD025 an unknown element; PPD026 (warning) an unknown attribute; PPD027 the
// order and combination rules (GBuffer first and once, each type at most once, not both HBAO and HDAO);
// PPD028 a bad <General> (GBuffer not FP16/FP32, EnvironmentMap not found); PPD029 the file cannot be read.
#pragma once

#include "base/Diagnostic.h"
#include "format/MaterialDef.h"
#include "format/SearchPaths.h"
#include "renderer/GBufferLayout.h"
#include "renderer/PassCatalogue.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ppfx::deferred {

struct RendererPassDef {
    const PassType* type = nullptr;
    bool enabled = true;
    std::set<std::string> flags;
    std::map<std::string, std::string> choices;   // every choice of the type, defaults filled in
    std::vector<format::ParameterDef> parameters; // every parameter of the type, defaults then the file's
    SourceLocation location;

    [[nodiscard]] const format::ParameterDef* parameter(std::string_view name) const;
    [[nodiscard]] bool hasFlag(const std::string& f) const { return flags.count(f) != 0; }
};

struct RendererDef {
    std::string path; // empty for the built-in default
    GBufferPrecision precision = GBufferPrecision::Half;
    std::string environmentMap;          // resolved path, empty when none
    std::vector<RendererPassDef> passes; // in file order, disabled ones included

    [[nodiscard]] const RendererPassDef* find(std::string_view type) const; // enabled or not
};

std::optional<RendererDef> parseRendererFile(const std::string& path, const format::SearchPaths& paths,
                                             Diagnostics& diags);
std::optional<RendererDef> parseRendererText(const std::string& path, const std::string& text,
                                             const format::SearchPaths& paths, Diagnostics& diags);

// Every pass type of the catalogue in the seed's order, enabled as the catalogue says, with its defaults:
// what runs when no file is given (deferred/Deferred.sr spells the same out).
RendererDef defaultRenderer();

} // namespace ppfx::deferred
