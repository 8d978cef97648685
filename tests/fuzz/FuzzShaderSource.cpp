// libFuzzer target: the shader preprocessor (includes, #version, the output epilogue) and the text analysis
// of pass fusion (comments, file-scope names, per-pixel reads) on arbitrary bytes (tests/fuzz/README.md). The
// scans are shader/GlslScanner.h's: long inputs must neither overflow the stack nor take quadratic time.
#include "base/Diagnostic.h"
#include "format/SearchPaths.h"
#include "shader/PassFusion.h"
#include "shader/ShaderSource.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ppfx::format::SearchPaths paths =
        ppfx::format::SearchPaths::forDataDir(PPFX_SOURCE_DATA_DIR);
    const std::string text(reinterpret_cast<const char*>(data), size);
    ppfx::Diagnostics diags;
    auto s = ppfx::shader::preprocessShaderText(PPFX_SOURCE_DATA_DIR "/shaders/postprocess/fuzz.frag", text,
                                                ppfx::shader::Stage::Fragment, {{"TAPS", "3"}}, paths, diags,
                                                "common/epilogue.glsl");
    if (s) {
        (void)ppfx::shader::vec4Outputs(s->code);
    }
    const ppfx::shader::FusionTraits t = ppfx::shader::analyseFusion(text);
    std::string plain = ppfx::shader::stripComments(text);
    (void)ppfx::shader::replacePixelReads(plain, "v");
    (void)t;
    return 0;
}
