// PostProcessOldFilm: the controller of ColorOldFilm.mat and the procedural textures it samples.
//
// The original advanced ScratchPos by dt/2 per frame (wrapping at 1) and never set Timer, so its film never
// shuddered or flickered [BUG]. Here both follow the deterministic clock: ScratchPos = frac(t/2), the closed
// form of the original's accumulation, and Timer = t wrapped at 4*pi. Every frequency of the OldFilm shader
// (150, 10, 1.5, 30, 20 and 1 rad/s) completes a whole number of periods in 4*pi seconds, so the wrap changes
// no pixel while keeping float precision bounded on long sequences.
#include "classes/Builtins.h"
#include "classes/GeneratorArgs.h"
#include "format/BuiltinNames.h"

#include <cmath>
#include <random>

namespace ppfx::effects {

namespace {

constexpr double kTimerPeriod = 4.0 * 3.14159265358979323846;

class OldFilmController final : public runtime::PassController {
public:
    void update(const runtime::FrameTime& t, const runtime::ParameterBlock& attributes,
                const runtime::ControllerScope& scope) override {
        scope.setAll("ScratchPos", {0.5 * t.time - std::floor(0.5 * t.time)});
        const bool original = attributes.scalar("OriginalTimer", 0.0) != 0.0;
        scope.setAll(std::string(builtin::Timer), {original ? 0.0 : std::fmod(t.time, kTimerPeriod)});
    }
};

void putGray(image::Image& img, int x, int y, float v) {
    for (int c = 0; c < 3; ++c) {
        img.store(x, y, c, v);
    }
    img.store(x, y, 3, 1.0f);
}

// Dust and hair on the film: white (no effect) with dark specks, and a white border so the clamp addressing
// of the blip coordinates outside [0,1] leaves the picture alone.
std::optional<image::Image> makeBlips(const std::map<std::string, std::string>& args, std::uint64_t seed,
                                      const SourceLocation& where, Diagnostics& diags) {
    int size = 0;
    if (!squareSizeArgument(args, "OldFilmBlips", 128, size, where, diags)) {
        return std::nullopt;
    }
    image::Image img = image::Image::allocate(size, size, 4, image::PixelType::U8, image::Encoding::Linear);
    std::vector<float> v(static_cast<std::size_t>(size) * size, 1.0f);
    std::mt19937_64 rng(seed ^ 0x0B11F5ULL);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int specks = 10 + static_cast<int>(u(rng) * 6);
    for (int s = 0; s < specks; ++s) {
        const double cx = 0.1 + 0.8 * u(rng);
        const double cy = 0.1 + 0.8 * u(rng);
        const double r = (0.004 + 0.02 * u(rng) * u(rng)) * size;
        const double dark = 0.25 + 0.5 * u(rng);
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const double dx = (x + 0.5) / size - cx;
                const double dy = (y + 0.5) / size - cy;
                const double d = std::sqrt(dx * dx + dy * dy) * size;
                const double k = std::exp(-(d * d) / (2.0 * r * r + 1e-9));
                float& p = v[static_cast<std::size_t>(y) * size + x];
                p = static_cast<float>(p * (1.0 - dark * k));
            }
        }
    }
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const bool border = x == 0 || y == 0 || x == size - 1 || y == size - 1;
            putGray(img, x, y, border ? 1.0f : v[static_cast<std::size_t>(y) * size + x]);
        }
    }
    return img;
}

// Vertical scratches: each row is one ScratchPos value; columns darken where a scratch runs. Scratches wander
// slowly across rows, so the advancing ScratchPos makes them drift and appear and vanish.
std::optional<image::Image> makeScratches(const std::map<std::string, std::string>& args, std::uint64_t seed,
                                          const SourceLocation& where, Diagnostics& diags) {
    int size = 0;
    if (!squareSizeArgument(args, "OldFilmScratches", 256, size, where, diags)) {
        return std::nullopt;
    }
    image::Image img = image::Image::allocate(size, size, 4, image::PixelType::U8, image::Encoding::Linear);
    std::mt19937_64 rng(seed ^ 0x5C7A7CULL);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    struct Scratch {
        double x0, drift, start, length, dark, width;
    };
    std::vector<Scratch> scratches;
    for (int i = 0; i < 7; ++i) {
        scratches.push_back({u(rng), (u(rng) - 0.5) * 0.1, u(rng), 0.1 + 0.3 * u(rng), 0.15 + 0.35 * u(rng),
                             0.35 + 0.5 * u(rng)});
    }
    for (int y = 0; y < size; ++y) {
        const double row = (y + 0.5) / size;
        for (int x = 0; x < size; ++x) {
            double value = 1.0;
            for (const Scratch& s : scratches) {
                double age = row - s.start;
                age -= std::floor(age); // wraps: the texture repeats along ScratchPos
                if (age > s.length) {
                    continue;
                }
                const double cx = (s.x0 + s.drift * age) * size;
                const double d = (x + 0.5 - cx) / s.width;
                value *= 1.0 - s.dark * std::exp(-d * d);
            }
            putGray(img, x, y, static_cast<float>(value));
        }
    }
    return img;
}

} // namespace

void registerOldFilm(runtime::Registries& r) {
    r.classes.add({"PostProcessOldFilm",
                   "drives ScratchPos (frac(t/2)) and Timer (t mod 4 pi) of ColorOldFilm.mat from the clock",
                   {{"OriginalTimer",
                     format::ParamType::Integer,
                     {0},
                     "1 keeps Timer at 0 as the original did (no shudder, flicker or moving dust)"}},
                   {},
                   [] { return std::make_unique<OldFilmController>(); },
                   {}}); // no GPU hook
    r.textures.add({"OldFilmBlips", "dust specks on white, Size (default 128)", makeBlips});
    r.textures.add({"OldFilmScratches",
                    "vertical scratches on white, one row per ScratchPos, Size (default 256)",
                    makeScratches});
}

} // namespace ppfx::effects
