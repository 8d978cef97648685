// A 5x8 bitmap font (printable ASCII, the classic 5x7 glyphs with descenders in the eighth row) for the
// report's plot, so drawing text needs no font library.
#pragma once

#include <array>
#include <cstdint>

namespace ppfx::accuracy {

// The glyph of c as 5 columns, bit r of a column set when row r (0 = top) is ink. Characters outside
// 0x20..0x7e give '?'.
const std::array<std::uint8_t, 5>& glyph(char c);

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 8;
inline constexpr int kGlyphAdvance = 6; // one column of space between characters

} // namespace ppfx::accuracy
