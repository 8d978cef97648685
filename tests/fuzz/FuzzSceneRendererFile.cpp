// libFuzzer target: the scene-renderer file parser (.sr, deferred/renderer/RendererFile.h) on arbitrary
// bytes, then the diagnostics' formatting (tests/fuzz/README.md). No GL: the parser only reads the pass
// catalogue.
#include "base/Diagnostic.h"
#include "format/SearchPaths.h"
#include "renderer/RendererFile.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ppfx::format::SearchPaths paths =
        ppfx::format::SearchPaths::forDataDir(PPFX_SOURCE_DATA_DIR);
    const std::string text(reinterpret_cast<const char*>(data), size);
    ppfx::Diagnostics diags;
    auto def =
        ppfx::deferred::parseRendererText(PPFX_SOURCE_DATA_DIR "/deferred/fuzz.sr", text, paths, diags);
    if (def) {
        for (const ppfx::deferred::RendererPassDef& p : def->passes) {
            (void)p.parameter("Key");
        }
    }
    (void)ppfx::formatDiagnostics(diags);
    return 0;
}
