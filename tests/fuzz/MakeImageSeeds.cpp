// Writes the seed corpus of ppfx_fuzz_ImageFile (tests/fuzz/corpus/image) with ppfx's own writers: 8x8
// pictures in every format and several pixel types and layouts, and truncated copies of some, each well
// under 4 KB so that the fuzzer mutates headers and first rows rather than bulk.
//   build-fuzz/tests/fuzz/ppfx_fuzz_make_image_seeds tests/fuzz/corpus/image
#include "base/Diagnostic.h"
#include "image/ImageFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::image;

// A smooth ramp with a diagonal edge and a little structure, so that every codec's predictors and
// compressors have something to do.
Image picture(int channels, PixelType type) {
    Image img = Image::allocate(8, 8, channels, type, isFloat(type) ? Encoding::Linear : Encoding::Srgb);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            for (int c = 0; c < channels; ++c) {
                const float ramp = (static_cast<float>(x) + 0.5f * static_cast<float>(c)) / 8.0f;
                const float v =
                    (x > y ? ramp : 1.0f - ramp) + 0.05f * std::sin(static_cast<float>(x * y + c));
                img.store(x, y, c, c == 3 ? static_cast<float>(y) / 7.0f : v);
            }
        }
    }
    return img;
}

struct Seed {
    const char* name;
    int channels;
    PixelType type;
    const char* exrCompression;
    std::size_t truncateTo; // 0: keep the whole file
};

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUTPUT_FOLDER\n", argv[0]);
        return 2;
    }
    const fs::path out = argv[1];
    fs::create_directories(out);
    const Seed seeds[] = {
        {"rgba8.png", 4, PixelType::U8, "", 0},
        {"grey16.png", 1, PixelType::U16, "", 0},
        {"greyalpha8.png", 2, PixelType::U8, "", 0},
        {"rgb8.jpg", 3, PixelType::U8, "", 0},
        {"grey8.jpg", 1, PixelType::U8, "", 0},
        {"rgba-half-zip.exr", 4, PixelType::F16, "zip", 0},
        {"rgb-float-none.exr", 3, PixelType::F32, "none", 0},
        {"y-half-piz.exr", 1, PixelType::F16, "piz", 0},
        {"rgb-half-rle.exr", 3, PixelType::F16, "rle", 0},
        {"rgb8.tif", 3, PixelType::U8, "", 0},
        {"rgba16.tif", 4, PixelType::U16, "", 0},
        {"grey-float.tif", 1, PixelType::F32, "", 0},
        {"truncated-rgba8.png", 4, PixelType::U8, "", 100},
        {"truncated-rgb8.jpg", 3, PixelType::U8, "", 300},
        {"truncated-rgba-half-zip.exr", 4, PixelType::F16, "zip", 350},
        {"truncated-rgb8.tif", 3, PixelType::U8, "", 120},
    };
    int failures = 0;
    for (const Seed& s : seeds) {
        const fs::path path = out / s.name;
        fs::remove(path);
        WriteOptions options;
        options.type = s.type;
        if (*s.exrCompression != '\0') {
            options.exrCompression = s.exrCompression;
        }
        Diagnostics diags;
        if (!writeImageAtomic(picture(s.channels, s.type), path.string(), diags, options)) {
            std::fprintf(stderr, "%s", formatDiagnostics(diags).c_str());
            ++failures;
            continue;
        }
        if (s.truncateTo > 0) {
            std::vector<char> bytes;
            {
                std::ifstream in(path, std::ios::binary);
                bytes.assign(std::istreambuf_iterator<char>(in), {});
            }
            bytes.resize(std::min(bytes.size(), s.truncateTo));
            std::ofstream(path, std::ios::binary | std::ios::trunc)
                .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        }
        std::printf("%s %ju bytes\n", path.string().c_str(),
                    static_cast<std::uintmax_t>(fs::file_size(path)));
    }
    return failures == 0 ? 0 : 1;
}
