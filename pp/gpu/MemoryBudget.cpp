#include "gpu/MemoryBudget.h"

#include "gpu/Gl.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

namespace ppfx::gpu {

namespace {

// Not in glcorearb.h: the extensions' enums, from their specifications.
constexpr GLenum kDedicatedVidmemNvx = 0x9047; // GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX, in KiB
constexpr GLenum kTextureFreeMemoryAti =
    0x87FC; // TEXTURE_FREE_MEMORY_ATI, 4 values in KiB, first: total free

bool hasExtension(std::string_view name) {
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i) {
        const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (e != nullptr && name == e) {
            return true;
        }
    }
    return false;
}

std::size_t availableSystemMemory() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::size_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit) {
        if (key == "MemAvailable:") {
            return kib * 1024;
        }
    }
    return 0;
}

} // namespace

std::size_t memoryBudget() {
    if (hasExtension("GL_NVX_gpu_memory_info")) {
        GLint kib = 0;
        glGetIntegerv(kDedicatedVidmemNvx, &kib);
        if (glGetError() == GL_NO_ERROR && kib > 0) {
            return static_cast<std::size_t>(kib) * 1024;
        }
    }
    if (hasExtension("GL_ATI_meminfo")) {
        GLint info[4] = {};
        glGetIntegerv(kTextureFreeMemoryAti, info);
        if (glGetError() == GL_NO_ERROR && info[0] > 0) {
            return static_cast<std::size_t>(info[0]) * 1024;
        }
    }
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string renderer = r != nullptr ? r : "";
    if (renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos) {
        return availableSystemMemory() / 4 * 3;
    }
    return 0;
}

std::optional<std::size_t> parseByteSize(std::string_view text) {
    const std::string s(text);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || !std::isfinite(v) || v <= 0.0) {
        return std::nullopt;
    }
    std::string_view unit(end);
    double scale = 1.0;
    if (!unit.empty()) {
        const char u = static_cast<char>(unit.front() & ~0x20); // upper case
        const char* const units = "KMGT";
        for (int i = 0; units[i] != '\0'; ++i) {
            if (u == units[i]) {
                scale = std::ldexp(1.0, 10 * (i + 1));
                unit.remove_prefix(1);
                break;
            }
        }
        if (unit == "iB" || unit == "B" || unit == "b") {
            unit = {};
        }
    }
    const double bytes = v * scale;
    if (!unit.empty() || bytes < 1.0 || bytes > 9.0e18) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(bytes);
}

} // namespace ppfx::gpu
