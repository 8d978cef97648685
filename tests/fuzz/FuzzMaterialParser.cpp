// libFuzzer target: the .mat material parser on arbitrary bytes (tests/fuzz/README.md).
#include "base/Diagnostic.h"
#include "format/MaterialParser.h"
#include "format/SearchPaths.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ppfx::format::SearchPaths paths =
        ppfx::format::SearchPaths::forDataDir(PPFX_SOURCE_DATA_DIR);
    const std::string text(reinterpret_cast<const char*>(data), size);
    ppfx::Diagnostics diags;
    auto material = ppfx::format::parseMaterialText(PPFX_SOURCE_DATA_DIR "/materials/PostProcess/fuzz.mat",
                                                    text, paths, diags);
    (void)material;
    (void)ppfx::formatDiagnostics(diags);
    return 0;
}
