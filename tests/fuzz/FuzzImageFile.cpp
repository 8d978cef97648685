// libFuzzer target: the image reading of ppfx apply on arbitrary bytes (image::decodeImage, readImage once
// the file is in memory): the format detection and the PNG, JPEG, OpenEXR and TIFF codecs
// (tests/fuzz/README.md). The OpenImageIO module (Radiance HDR, exotic TIFF variants) is left out: those
// inputs end in PPI005.
#include "base/Diagnostic.h"
#include "image/ImageFile.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

// The extension the input is read under: the format its signature names, so that a seed is a plain image
// file (and a crash reproduces with ppfx apply -i); else one chosen by the first byte, so that mutations
// without a signature still reach every codec (which each decode what the extension names).
const char* extensionOf(const std::uint8_t* d, std::size_t n) {
    auto starts = [&](const char* magic, std::size_t len) {
        return n >= len && std::memcmp(d, magic, len) == 0;
    };
    if (starts("\x89PNG", 4)) {
        return "png";
    }
    if (starts("\xff\xd8\xff", 3)) {
        return "jpg";
    }
    if (starts("\x76\x2f\x31\x01", 4)) {
        return "exr";
    }
    if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4)) {
        return "tif";
    }
    static const char* const any[] = {"png", "jpg", "exr", "tif"};
    return any[n == 0 ? 0 : d[0] % 4];
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // A module path that cannot exist (PPFX_OIIO_MODULE is then the only place looked at).
    setenv("PPFX_OIIO_MODULE", "/dev/null/libppfx_oiio.so", 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A header may claim any size, and the pixels are allocated (and zeroed) before they are decoded: a small
    // bound keeps such inputs from spending the run's time and memory (the files ppfx reads keep 16 GiB).
    ppfx::image::ReadOptions options;
    options.maxImageBytes = std::uint64_t{16} << 20;
    ppfx::Diagnostics diags;
    std::vector<unsigned char> bytes(data, data + size);
    auto img = ppfx::image::decodeImage(std::string("fuzz.") + extensionOf(data, size), std::move(bytes),
                                        diags, options);
    if (img && img->pixels.size() != img->byteSize()) {
        std::abort(); // a decoded image holds exactly its pixels
    }
    const std::string text = ppfx::formatDiagnostics(diags);
    static const bool print = std::getenv("PPFX_FUZZ_PRINT") != nullptr; // when reproducing one input
    if (print) {
        const std::string result =
            img ? "decoded " + std::to_string(img->width) + "x" + std::to_string(img->height) : "not decoded";
        std::fprintf(stderr, "%s%s\n", text.c_str(), result.c_str());
    }
    return 0;
}
