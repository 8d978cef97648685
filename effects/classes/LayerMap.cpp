// LayerSpot: the layer map of ColorLayer.mat, made by the project (the original shipped a 256x256 spotlight
// image). A soft round light: a warm white core fading through an amber rim into a cool blue edge, its alpha
// falling smoothly from 0.85 at the centre to 0 at the inscribed circle, so the corners leave the picture
// alone. Radially symmetric and without randomness: the seed does not change it. Argument: Size (default
// 256).
#include "classes/Builtins.h"
#include "classes/GeneratorArgs.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ppfx::effects {

namespace {

double smooth(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double mixd(double a, double b, double t) {
    return a + (b - a) * t;
}

std::optional<image::Image> makeLayerSpot(const std::map<std::string, std::string>& args, std::uint64_t,
                                          const SourceLocation& where, Diagnostics& diags) {
    int size = 0;
    if (!squareSizeArgument(args, "LayerSpot", 256, size, where, diags)) {
        return std::nullopt;
    }
    image::Image img = image::Image::allocate(size, size, 4, image::PixelType::U8, image::Encoding::Linear);
    const double core[3] = {1.0, 0.97, 0.88};
    const double rim[3] = {1.0, 0.62, 0.22};
    const double edge[3] = {0.25, 0.45, 1.0};
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const double dx = (x + 0.5) / size * 2.0 - 1.0;
            const double dy = (y + 0.5) / size * 2.0 - 1.0;
            const double r = std::sqrt(dx * dx + dy * dy); // 1 at the inscribed circle
            const double toRim = smooth(0.2, 0.65, r);
            const double toEdge = smooth(0.65, 0.95, r);
            const double alpha = 0.85 * (1.0 - smooth(0.3, 1.0, r));
            for (int c = 0; c < 3; ++c) {
                img.store(x, y, c, static_cast<float>(mixd(mixd(core[c], rim[c], toRim), edge[c], toEdge)));
            }
            img.store(x, y, 3, static_cast<float>(alpha));
        }
    }
    return img;
}

} // namespace

void registerLayerMap(runtime::Registries& r) {
    r.textures.add({"LayerSpot",
                    "a soft round light (white core, amber rim, blue edge) with alpha falling to 0 at the "
                    "circle's edge, Size (default 256)",
                    makeLayerSpot});
}

} // namespace ppfx::effects
