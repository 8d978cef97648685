// How much memory the current GL context can give a chain's render targets, when the driver says so: what a
// plan must stay under (PPR014) unless --max-gpu-memory sets the limit explicitly.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace ppfx::gpu {

// Needs a current context. NVIDIA (GL_NVX_gpu_memory_info): the dedicated video memory. AMD
// (GL_ATI_meminfo): the free texture memory. A software rasterizer (llvmpipe, softpipe): three quarters of
// the system's available memory, where its textures live; past that the kernel would kill the process instead
// of the driver reporting GL_OUT_OF_MEMORY. 0 when the driver tells nothing (no limit but the driver's own).
std::size_t memoryBudget();

// "512M", "4G", "1.5G", "65536" (bytes; K, M, G, T in powers of 1024, an optional trailing B or iB). Nothing
// for anything else, zero and negative sizes included.
std::optional<std::size_t> parseByteSize(std::string_view text);

} // namespace ppfx::gpu
