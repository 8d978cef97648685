// AsciiGlyphs: the glyph ramp of ColorASCIIUp16.mat, made by the project from a free monospace font.
//
// The 95 printable ASCII characters (32..126) of DejaVu Sans Mono (Debian: fonts-dejavu-core) are rasterized
// with FreeType, anti-aliased, each into a 16x16 cell, and their ink coverage (mean value) is measured. Slice
// j = 0..255 of the ramp is the glyph whose coverage is closest to min + (max - min) * j / 255 (first in code
// order on ties), where min and max are the sparsest and densest coverage of the font. The original compared
// with j / 255 itself: its font's coverage ended at 0.75, so every slice from 191 up showed its densest
// glyph, and a font whose densest glyph covers less (ours: about 0.4) would spend most of the ramp on one
// glyph. Scaling to the coverage range uses the whole ramp: black is a space, white the densest glyph.
//
// Our runtime has 2D textures only: the 256 slices lie side by side in a 4096x16 atlas, slice j at x in
// [16j, 16j + 16), rows upright (the shader's texel (16j + x, y), y from the bottom, is the glyph's pixel).
// Arguments: Font="path" (optional) names another TrueType/OpenType file.
#include "classes/Builtins.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

namespace ppfx::effects {

namespace {

constexpr int kCell = 16;
constexpr int kSlices = 256;
constexpr int kFirst = 32;
constexpr int kLast = 126;

// Where distributions put DejaVu Sans Mono (Debian/Ubuntu, Fedora, Arch, openSUSE, BSD ports, Homebrew).
const std::array<const char*, 7> kFontPaths = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf",
    "/usr/share/fonts/dejavu-sans-mono-fonts/DejaVuSansMono.ttf",
    "/usr/share/fonts/dejavu/DejaVuSansMono.ttf",
    "/usr/share/fonts/TTF/DejaVuSansMono.ttf",
    "/usr/share/fonts/truetype/DejaVuSansMono.ttf",
    "/usr/local/share/fonts/dejavu/DejaVuSansMono.ttf",
    "/opt/homebrew/share/fonts/DejaVuSansMono.ttf",
};

struct Glyph {
    std::array<unsigned char, kCell * kCell> pixels{}; // row 0 = top of the cell
    double coverage = 0.0;
};

class FreeTypeFace {
public:
    ~FreeTypeFace() {
        if (face_ != nullptr) {
            FT_Done_Face(face_);
        }
        if (library_ != nullptr) {
            FT_Done_FreeType(library_);
        }
    }
    std::string open(const std::string& path) {
        if (FT_Init_FreeType(&library_) != 0) {
            library_ = nullptr;
            return "FreeType could not be initialised";
        }
        if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
            face_ = nullptr;
            return "FreeType cannot read the font '" + path + "'";
        }
        return {};
    }
    [[nodiscard]] FT_Face face() const { return face_; }

private:
    FT_Library library_ = nullptr;
    FT_Face face_ = nullptr;
};

// Renders the printable glyphs into 16x16 cells: the em is 14 px high and stretched to 24 px wide, so the
// monospace advance (0.6 em, 14.4 px) fills the square cell; ascender and descender are centred vertically.
std::string rasterize(FT_Face face, std::vector<Glyph>& glyphs) {
    if (FT_Set_Pixel_Sizes(face, 24, 14) != 0) {
        return "the font has no scalable outlines";
    }
    const double ascender = face->size->metrics.ascender / 64.0;
    const double descender = face->size->metrics.descender / 64.0; // negative
    const int baseline = static_cast<int>(std::lround((kCell - (ascender - descender)) / 2.0 + ascender));
    for (int code = kFirst; code <= kLast; ++code) {
        Glyph g;
        if (FT_Load_Char(face, static_cast<FT_ULong>(code), FT_LOAD_RENDER) != 0) {
            return "the font cannot render character " + std::to_string(code);
        }
        const FT_GlyphSlot slot = face->glyph;
        const FT_Bitmap& bm = slot->bitmap;
        const int advance = static_cast<int>(std::lround(slot->advance.x / 64.0));
        const int originX = (kCell - advance) / 2 + slot->bitmap_left;
        const int originY = baseline - slot->bitmap_top;
        long sum = 0;
        for (unsigned r = 0; r < bm.rows; ++r) {
            for (unsigned c = 0; c < bm.width; ++c) {
                const int x = originX + static_cast<int>(c);
                const int y = originY + static_cast<int>(r);
                if (x < 0 || y < 0 || x >= kCell || y >= kCell) {
                    continue; // clipped to the cell
                }
                const unsigned char v = bm.buffer[static_cast<std::ptrdiff_t>(r) * bm.pitch + c];
                g.pixels[static_cast<std::size_t>(y) * kCell + x] = v;
            }
        }
        for (unsigned char v : g.pixels) {
            sum += v;
        }
        g.coverage = static_cast<double>(sum) / (255.0 * kCell * kCell);
        glyphs.push_back(g);
    }
    return {};
}

std::optional<image::Image> makeAsciiGlyphs(const std::map<std::string, std::string>& args, std::uint64_t,
                                            const SourceLocation& where, Diagnostics& diags) {
    std::string font;
    for (const auto& [k, v] : args) {
        if (k != "Font") {
            diags.error("PPM013", where, "unknown argument '" + k + "' of AsciiGlyphs (only Font is known)");
            return std::nullopt;
        }
        font = v;
    }
    if (!font.empty()) {
        if (!std::filesystem::is_regular_file(font)) {
            diags.error("PPM013", where, "AsciiGlyphs: the font file '" + font + "' does not exist");
            return std::nullopt;
        }
    } else {
        for (const char* p : kFontPaths) {
            if (std::filesystem::is_regular_file(p)) {
                font = p;
                break;
            }
        }
        if (font.empty()) {
            diags.error("PPM013", where,
                        "AsciiGlyphs needs the font DejaVuSansMono.ttf, which is not installed (looked in "
                        "/usr/share/fonts/... as Debian, Fedora and Arch put it): install fonts-dejavu-core "
                        "(Debian, Ubuntu) or dejavu-sans-mono-fonts, or name a monospace font with "
                        "Font=\"path\"");
            return std::nullopt;
        }
    }
    FreeTypeFace ft;
    if (std::string problem = ft.open(font); !problem.empty()) {
        diags.error("PPM013", where, "AsciiGlyphs: " + problem);
        return std::nullopt;
    }
    std::vector<Glyph> glyphs;
    if (std::string problem = rasterize(ft.face(), glyphs); !problem.empty()) {
        diags.error("PPM013", where, "AsciiGlyphs: '" + font + "': " + problem);
        return std::nullopt;
    }
    double lo = glyphs.front().coverage;
    double hi = lo;
    for (const Glyph& g : glyphs) {
        lo = std::min(lo, g.coverage);
        hi = std::max(hi, g.coverage);
    }
    image::Image img =
        image::Image::allocate(kCell * kSlices, kCell, 4, image::PixelType::U8, image::Encoding::Linear);
    for (int j = 0; j < kSlices; ++j) {
        const double target = lo + (hi - lo) * j / (kSlices - 1.0);
        std::size_t best = 0;
        for (std::size_t k = 1; k < glyphs.size(); ++k) {
            if (std::fabs(glyphs[k].coverage - target) < std::fabs(glyphs[best].coverage - target)) {
                best = k; // strictly closer: the first glyph wins ties
            }
        }
        for (int y = 0; y < kCell; ++y) {
            for (int x = 0; x < kCell; ++x) {
                const float v = glyphs[best].pixels[static_cast<std::size_t>(y) * kCell + x] / 255.0f;
                for (int c = 0; c < 3; ++c) {
                    img.store(kCell * j + x, y, c, v); // image rows are top-down, as the cell's
                }
                img.store(kCell * j + x, y, 3, 1.0f);
            }
        }
    }
    return img;
}

} // namespace

void registerAsciiGlyphs(runtime::Registries& r) {
    r.textures.add({"AsciiGlyphs",
                    "256 glyph slices of DejaVu Sans Mono from sparse to dense, a 4096x16 atlas (Font=path "
                    "optional)",
                    makeAsciiGlyphs});
}

} // namespace ppfx::effects
