#include "accuracy/AccuracyInput.h"

#include "image/Dither.h"
#include "image/ImageFile.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

namespace ppfx::accuracy {

namespace {

// Weights of the source samples contributing to each destination sample along one axis: the destination
// covers [offset + i / scale, offset + (i + 1) / scale) in source pixels.
struct Tap {
    int index;
    double weight;
};

std::vector<std::vector<Tap>> axisWeights(int srcSize, int dstSize, double scale, double offset) {
    std::vector<std::vector<Tap>> out(static_cast<std::size_t>(dstSize));
    for (int i = 0; i < dstSize; ++i) {
        std::vector<Tap>& taps = out[static_cast<std::size_t>(i)];
        if (scale <= 1.0) {
            // Shrinking: the area each source pixel shares with the destination pixel's footprint.
            const double a = offset + i / scale;
            const double b = offset + (i + 1) / scale;
            for (int s = std::max(0, static_cast<int>(std::floor(a)));
                 s < std::min(srcSize, static_cast<int>(std::ceil(b))); ++s) {
                const double w = std::min(b, s + 1.0) - std::max(a, static_cast<double>(s));
                if (w > 0.0) {
                    taps.push_back({s, w});
                }
            }
        } else {
            // Enlarging: bilinear between the two nearest source centres, clamped at the edges.
            const double c = offset + (i + 0.5) / scale - 0.5;
            const double f = std::floor(c);
            const double t = c - f;
            const int s0 = std::clamp(static_cast<int>(f), 0, srcSize - 1);
            const int s1 = std::clamp(static_cast<int>(f) + 1, 0, srcSize - 1);
            taps.push_back({s0, 1.0 - t});
            taps.push_back({s1, t});
        }
        double total = 0.0;
        for (const Tap& t : taps) {
            total += t.weight;
        }
        if (taps.empty() || !(total > 0.0)) {
            taps = {{std::clamp(static_cast<int>(offset + i / scale), 0, srcSize - 1), 1.0}};
            total = 1.0;
        }
        for (Tap& t : taps) {
            t.weight /= total;
        }
    }
    return out;
}

} // namespace

image::Image fitToSize(const image::Image& img, int width, int height) {
    if (img.width == width && img.height == height) {
        return img;
    }
    const double scale =
        std::max(static_cast<double>(width) / img.width, static_cast<double>(height) / img.height);
    const double offX = (img.width - width / scale) / 2.0;
    const double offY = (img.height - height / scale) / 2.0;
    const auto wx = axisWeights(img.width, width, scale, offX);
    const auto wy = axisWeights(img.height, height, scale, offY);
    const int n = img.channels;
    // Horizontal pass into doubles, then vertical into the result.
    std::vector<double> rows(static_cast<std::size_t>(img.height) * width * n, 0.0);
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < n; ++c) {
                double sum = 0.0;
                for (const Tap& t : wx[static_cast<std::size_t>(x)]) {
                    sum += t.weight * img.sample(t.index, y, c);
                }
                rows[(static_cast<std::size_t>(y) * width + x) * n + c] = sum;
            }
        }
    }
    image::Image out = image::Image::allocate(width, height, n, img.type, img.encoding);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < n; ++c) {
                double sum = 0.0;
                for (const Tap& t : wy[static_cast<std::size_t>(y)]) {
                    sum += t.weight * rows[(static_cast<std::size_t>(t.index) * width + x) * n + c];
                }
                out.store(x, y, c, static_cast<float>(sum));
            }
        }
    }
    return out;
}

const std::vector<std::string>& syntheticInputNames() {
    static const std::vector<std::string> names = {"ramp", "noise"};
    return names;
}

std::optional<AccuracyInput> makeSyntheticInput(const std::string& name, int width, int height) {
    AccuracyInput in;
    in.name = name;
    in.origin = "synthetic " + name;
    if (name == "ramp") {
        in.image = image::Image::allocate(width, height, 4, image::PixelType::F32, image::Encoding::Linear);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const double u = (x + 0.5) / width;
                const double v = 1.0 - (y + 0.5) / height; // rising towards the top of the picture
                in.image.store(x, y, 0, static_cast<float>(2.0 * u));
                in.image.store(x, y, 1, static_cast<float>(v));
                in.image.store(x, y, 2,
                               static_cast<float>(0.5 + 0.45 * std::sin(6.283185307179586 * (u + v))));
                in.image.store(x, y, 3, 1.0f);
            }
        }
        return in;
    }
    if (name == "noise") {
        in.image = image::Image::allocate(width, height, 4, image::PixelType::U8, image::Encoding::Srgb);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                for (int c = 0; c < 4; ++c) {
                    const std::uint32_t h = image::ditherHash(static_cast<std::uint32_t>(x) * 73856093U ^
                                                              static_cast<std::uint32_t>(y) * 19349663U ^
                                                              static_cast<std::uint32_t>(c + 1) * 83492791U);
                    in.image.store(x, y, c, static_cast<float>(h & 0xffU) / 255.0f);
                }
            }
        }
        return in;
    }
    return std::nullopt;
}

std::optional<AccuracyInput> loadInput(const std::string& path, const std::string& origin, int width,
                                       int height, Diagnostics& diags) {
    std::optional<image::Image> img = image::readImage(path, diags);
    if (!img) {
        return std::nullopt;
    }
    AccuracyInput in;
    in.name = std::filesystem::path(path).stem().string();
    in.origin = origin;
    in.image = fitToSize(*img, width, height);
    return in;
}

} // namespace ppfx::accuracy
