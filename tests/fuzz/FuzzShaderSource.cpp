// libFuzzer target: the shader preprocessor (includes, #version, the output epilogue), the uniform scan of
// `ppfx check` (conditionals, #if expressions, declarations: shader/UniformScan.h) and the text analysis of
// pass fusion (comments, file-scope names, per-pixel reads) on arbitrary bytes (tests/fuzz/README.md). The
// scans are shader/GlslScanner.h's: long inputs must neither overflow the stack nor take quadratic time.
#include "base/Diagnostic.h"
#include "format/SearchPaths.h"
#include "shader/PassFusion.h"
#include "shader/ShaderSource.h"
#include "shader/UniformScan.h"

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
        (void)ppfx::shader::declaredUniforms(*s);
    }
    // The whole input as one #if expression too (the scan evaluates each directive's rest this way).
    (void)ppfx::shader::evaluateCondition(text, {{"TAPS", "3"}, {"SELF", "SELF + 1"}});
    const ppfx::shader::FusionTraits t = ppfx::shader::analyseFusion(text);
    std::string plain = ppfx::shader::stripComments(text);
    (void)ppfx::shader::replacePixelReads(plain, "v");
    (void)t;
    return 0;
}
