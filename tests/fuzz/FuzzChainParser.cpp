// libFuzzer target: the .pp chain parser on arbitrary bytes (tests/fuzz/README.md). Any input must give a
// chain or diagnostics, never a crash, a hang or a sanitizer report.
#include "base/Diagnostic.h"
#include "format/ChainParser.h"
#include "format/SearchPaths.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ppfx::format::SearchPaths paths =
        ppfx::format::SearchPaths::forDataDir(PPFX_SOURCE_DATA_DIR);
    ppfx::format::ClassNames classes;
    classes.known = [](std::string_view n) { return n == "PLPostProcessFunctionHDR"; };
    classes.all = {"PLPostProcessFunctionHDR"};
    classes.checkAttribute = [](std::string_view, std::string_view attr, ppfx::format::ParamType) {
        return attr == "Exposure" ? std::string() : std::string("no such attribute");
    };
    const std::string text(reinterpret_cast<const char*>(data), size);
    ppfx::Diagnostics diags;
    auto chain = ppfx::format::parseChainText("fuzz.pp", text, paths, classes, diags);
    (void)chain;
    (void)ppfx::formatDiagnostics(diags);
    return 0;
}
