#include "ReferenceCheck.h"

#include "GlHarness.h"
#include "TestSupport.h"
#include "effects/DeferredClasses.h"
#include "image/ImageFile.h"
#include "reference/Reference.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace ppfx::test {

namespace {

std::map<std::pair<std::string, std::string>, Tolerance> loadTolerances() {
    std::map<std::pair<std::string, std::string>, Tolerance> out;
    for (const auto& e : std::filesystem::directory_iterator(testDataDir() / "tolerances")) {
        if (e.path().extension() != ".csv") {
            continue;
        }
        std::ifstream in(e.path());
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') {
                continue;
            }
            std::vector<std::string> f;
            std::stringstream ss(line);
            std::string cell;
            while (f.size() < 4 && std::getline(ss, cell, ',')) {
                f.push_back(cell);
            }
            std::string why;
            std::getline(ss, why);
            if (f.size() == 4) {
                out[{f[0], f[1]}] = Tolerance{std::stod(f[2]), std::stod(f[3]), why};
            }
        }
    }
    return out;
}

} // namespace

Tolerance toleranceFor(const std::string& material, const std::string& format) {
    static const auto table = loadTolerances();
    if (auto it = table.find({material, format}); it != table.end()) {
        return it->second;
    }
    if (auto it = table.find({"*", format}); it != table.end()) {
        return it->second;
    }
    ADD_FAILURE() << "no tolerance for " << material << " " << format << " in tests/data/tolerances";
    return {};
}

const std::vector<std::string>& allFormats() {
    static const std::vector<std::string> f = {"R8G8B8", "R8G8B8A8", "R16G16B16A16F", "R32G32B32A32F"};
    return f;
}

void PrintTo(const MaterialFormat& c, std::ostream* os) {
    *os << c.material << " " << c.format;
}

std::vector<MaterialFormat> materialFormatCases(const std::vector<std::string>& materials) {
    std::vector<MaterialFormat> out;
    for (const std::string& f : allFormats()) {
        for (const std::string& m : materials) {
            out.push_back({m, f});
        }
    }
    return out;
}

std::string materialFormatName(const ::testing::TestParamInfo<MaterialFormat>& info) {
    return info.param.material + "_" + info.param.format;
}

ReferenceResult checkAgainstReference(const ReferenceCase& c) {
    ReferenceResult result;
    const bool floatFormat = c.format.find('F') != std::string::npos;
    const bool alpha = c.format != "R8G8B8";
    static int counter = 0;
    const std::string dir =
        scratchDir("ref-" + c.material + "-" + c.format + "-" + std::to_string(counter++)).string();
    std::string pass = "  <Pass " + (c.className.empty() ? std::string() : "Class=\"" + c.className + "\" ") +
                       "Material=\"PostProcess/" + c.material + ".mat\">\n";
    for (const std::string& o : c.overrides) {
        pass += "    " + o + "\n";
    }
    pass += "  </Pass>\n";
    const std::string chain = writeFile(std::filesystem::path(dir) / "c.pp",
                                        "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n"
                                        "  <General TextureFormat=\"" +
                                            c.format + "\"/>\n" + pass + "</PostProcess>\n")
                                  .string();
    const double lo = floatFormat && c.floatRangeDefault ? -0.5 : c.lo;
    const double hi = floatFormat && c.floatRangeDefault ? 2.5 : c.hi;
    image::Image input = floatFormat
                             ? makePattern(c.width, c.height, 4, image::PixelType::F32, lo, hi)
                             : makePattern(c.width, c.height, alpha ? 4 : 3, image::PixelType::U8, lo, hi);
    std::optional<ChainRun> run = runChain({chain}, input, c.time, alpha ? 4 : 3);
    if (!run) {
        ADD_FAILURE() << "the chain did not run";
        result.failures = 1;
        return result;
    }
    const reference::RefImage source = reference::fromImage(input);
    return checkPass(run->instance->chain().passes[0], c.format, source, source, run->ref, c.time.seed);
}

ReferenceResult checkPass(const runtime::LoadedPass& pass, const std::string& format,
                          const reference::RefImage& source, const reference::RefImage& scene,
                          const reference::RefImage& gpu, std::uint64_t seed) {
    ReferenceResult result;
    const std::string material = pass.name();
    const bool floatFormat = format.find('F') != std::string::npos;
    const bool alpha = format != "R8G8B8";
    reference::ReferenceRegistry refs;
    reference::registerBuiltinReferences(refs);
    deferred::registerDeferredReferences(refs);
    const reference::ReferenceFunction* fn = refs.find(material);
    if (fn == nullptr) {
        ADD_FAILURE() << "no reference registered for " << material;
        result.failures = 1;
        return result;
    }
    reference::ReferenceInputs in;
    in.source = &source;
    in.scene = &scene;
    in.params = &pass.params;
    in.width = gpu.width;
    in.height = gpu.height;
    for (const auto& [name, value] : pass.params.all()) {
        if (value.type != format::ParamType::Texture || name == "SourceColor" || name == "SceneColor") {
            continue;
        }
        Diagnostics d;
        std::optional<image::Image> img;
        if (!value.texture.generator.empty()) {
            img = registries()
                      .textures.find(value.texture.generator)
                      ->generate(value.texture.args, seed, {}, d);
        } else {
            img = image::readImage(value.texture.file, d);
        }
        if (!img) {
            ADD_FAILURE() << formatDiagnostics(d);
            result.failures = 1;
            return result;
        }
        in.textures[name] = reference::fromImage(*img);
    }
    const reference::RefImage expected = (*fn)(in);
    if (expected.width != gpu.width || expected.height != gpu.height) {
        ADD_FAILURE() << material << ": reference is " << expected.width << "x" << expected.height << ", GPU "
                      << gpu.width << "x" << gpu.height;
        result.failures = 1;
        return result;
    }
    const Tolerance tol = toleranceFor(material, format);
    for (int y = 0; y < expected.height; ++y) {
        for (int x = 0; x < expected.width; ++x) {
            for (int k = 0; k < (alpha ? 4 : 3); ++k) {
                double e = expected.at(x, y)[k];
                if (!floatFormat) {
                    e = std::isnan(e) ? e : std::clamp(e, 0.0, 1.0); // 8-bit targets store [0,1]
                }
                if (format == "R16G16B16A16F") {
                    e = reference::quantizeHalf(e);
                }
                const double got = gpu.at(x, y)[k];
                const double err = std::isnan(e) && std::isnan(got) ? 0.0 : std::fabs(got - e);
                const double limit = tol.maxAbs + tol.relative * std::max(1.0, std::fabs(e));
                if (std::isfinite(err)) {
                    result.worst = std::max(result.worst, err);
                }
                if (!(err <= limit) && ++result.failures <= 5) {
                    ADD_FAILURE() << material << " " << format << " pixel (" << x << "," << y << ") channel "
                                  << k << ": gpu " << got << ", reference " << e << ", error " << err << " > "
                                  << limit << " (" << tol.why << ")";
                }
            }
        }
    }
    std::printf("[  error   ] %s %s max abs %.3g (limit %.3g)\n", material.c_str(), format.c_str(),
                result.worst, tol.maxAbs + tol.relative);
    return result;
}

} // namespace ppfx::test
