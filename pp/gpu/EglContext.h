// A headless OpenGL 4.5 core context through EGL: Mesa's surfaceless platform (llvmpipe on CPU machines) or
// the EGL device platform (NVIDIA servers, no X). The context is current on the creating thread for its
// lifetime.
#pragma once

#include "base/Diagnostic.h"

#include <memory>
#include <string>

namespace ppfx::gpu {

enum class EglPlatform {
    Auto,        // device if an EGL device with a non-software driver exists, else surfaceless
    Surfaceless, // EGL_MESA_platform_surfaceless
    Device,      // EGL_EXT_platform_device (first device, or PPFX_EGL_DEVICE=index)
};

struct ContextOptions {
    EglPlatform platform = EglPlatform::Auto; // PPFX_EGL_PLATFORM=surfaceless|device overrides Auto
    int deviceIndex = -1;                     // -1: first usable device
    bool debug = false;                       // KHR_debug context, messages become diagnostics
};

class EglContext {
public:
    // Reports PPG001 (no EGL / no display), PPG002 (no 4.5 core context) on failure.
    static std::unique_ptr<EglContext> create(const ContextOptions& options, Diagnostics& diags);
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void makeCurrent() const;
    [[nodiscard]] const std::string& platformName() const { return platformName_; }
    [[nodiscard]] std::string renderer() const; // GL_RENDERER
    [[nodiscard]] int maxTextureSize() const { return maxTextureSize_; }
    // Whether the context asked for reset notification (EGL 1.5's LOSE_CONTEXT_ON_RESET) and got it.
    [[nodiscard]] bool resetNotification() const { return resetNotification_; }

    // Empty while the context is usable; else why it is not: the GPU was reset (a driver timeout, a hung
    // shader, a removed GPU) and took the context with it. After a reset every GL call does nothing and reads
    // return anything, so a caller checks this before writing out what it read.
    // PPFX_FAULT_CONTEXT_LOSS_AFTER=N makes the check after N good ones report a loss: the only way to test
    // this path where no GPU resets.
    [[nodiscard]] std::string lossReason();

private:
    EglContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string platformName_;
    int maxTextureSize_ = 0;
    bool resetNotification_ = false;
    long faultAfter_ = -1; // PPFX_FAULT_CONTEXT_LOSS_AFTER; -1: none
    long checks_ = 0;
};

EglPlatform eglPlatformFromName(const std::string& name, bool& ok);

} // namespace ppfx::gpu
