#include "reference/RefImage.h"

#include <algorithm>
#include <cmath>

namespace ppfx::reference {

RefImage RefImage::make(int w, int h, Rgba fill) {
    RefImage r;
    r.width = w;
    r.height = h;
    r.pixels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill);
    return r;
}

namespace {

int address(int i, int n, Address a) {
    switch (a) {
    case Address::Clamp:
        return std::clamp(i, 0, n - 1);
    case Address::Repeat: {
        int m = i % n;
        return m < 0 ? m + n : m;
    }
    case Address::Mirror: {
        int period = 2 * n;
        int m = i % period;
        if (m < 0) {
            m += period;
        }
        return m < n ? m : period - 1 - m;
    }
    }
    return 0;
}

} // namespace

Rgba sampleLinear(const RefImage& img, double u, double v, Address a) {
    const double x = u * img.width - 0.5;
    const double y = v * img.height - 0.5;
    const double fx = std::floor(x);
    const double fy = std::floor(y);
    const double ax = x - fx;
    const double ay = y - fy;
    const int x0 = static_cast<int>(fx);
    const int y0 = static_cast<int>(fy);
    const Rgba& p00 = img.at(address(x0, img.width, a), address(y0, img.height, a));
    const Rgba& p10 = img.at(address(x0 + 1, img.width, a), address(y0, img.height, a));
    const Rgba& p01 = img.at(address(x0, img.width, a), address(y0 + 1, img.height, a));
    const Rgba& p11 = img.at(address(x0 + 1, img.width, a), address(y0 + 1, img.height, a));
    Rgba out{};
    for (int c = 0; c < 4; ++c) {
        const double bottom = p00[c] + (p10[c] - p00[c]) * ax;
        const double top = p01[c] + (p11[c] - p01[c]) * ax;
        out[c] = bottom + (top - bottom) * ay;
    }
    return out;
}

Rgba sampleNearest(const RefImage& img, double u, double v, Address a) {
    const int x = static_cast<int>(std::floor(u * img.width));
    const int y = static_cast<int>(std::floor(v * img.height));
    return img.at(address(x, img.width, a), address(y, img.height, a));
}

RefImage fromImage(const image::Image& img) {
    RefImage r = RefImage::make(img.width, img.height);
    for (int y = 0; y < img.height; ++y) {
        const int gy = img.height - 1 - y;
        for (int x = 0; x < img.width; ++x) {
            Rgba& p = r.at(x, gy);
            switch (img.channels) {
            case 1:
                p = {img.sample(x, y, 0), img.sample(x, y, 0), img.sample(x, y, 0), 1.0};
                break;
            case 2:
                p = {img.sample(x, y, 0), img.sample(x, y, 0), img.sample(x, y, 0), img.sample(x, y, 1)};
                break;
            case 3:
                p = {img.sample(x, y, 0), img.sample(x, y, 1), img.sample(x, y, 2), 1.0};
                break;
            default:
                p = {img.sample(x, y, 0), img.sample(x, y, 1), img.sample(x, y, 2), img.sample(x, y, 3)};
                break;
            }
        }
    }
    return r;
}

double quantizeUnorm8(double v) {
    if (!(v > 0.0)) {
        return 0.0;
    }
    if (v >= 1.0) {
        return 1.0;
    }
    return std::round(v * 255.0) / 255.0;
}

double quantizeHalf(double v) {
    return static_cast<double>(image::halfToFloat(image::floatToHalf(static_cast<float>(v))));
}

} // namespace ppfx::reference
