// The sizes past which a chain or material is refused rather than attempted (docs/robustness.md, "Limits").
// Each is far above what a real effect uses and low enough that parsing, planning and uploading stay fast:
// without them a generated file of 100000 kernel taps made `ppfx check` spend minutes in name lookups and
// the driver fail later with a message that named no file.
#pragma once

namespace ppfx::format {

// Passes in one chain (PPC021). The longest shipped chain has 12; 1024 one-pixel passes plan and run in well
// under a second, while each pass costs a program, a draw and often a target.
inline constexpr int kMaxPassesPerChain = 1024;

// Elements of one parameter array, Name[0] .. Name[kMaxArrayElements - 1] (PPM022). A vec4 array of 4096 is
// 64 KiB of uniforms, the whole of what GL 4.5 guarantees to a uniform block; plain uniform arrays get far
// less.
inline constexpr int kMaxArrayElements = 4096;

// Parameters (array elements counted one by one) in one material (PPM022).
inline constexpr int kMaxParametersPerMaterial = 16384;

} // namespace ppfx::format
