#include "gpu/EglContext.h"

#include "gpu/Gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace ppfx::gpu {

namespace {

bool hasExtension(const char* list, const char* ext) {
    if (list == nullptr) {
        return false;
    }
    const std::size_t n = std::strlen(ext);
    for (const char* p = list; (p = std::strstr(p, ext)) != nullptr; p += n) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) {
            return true;
        }
    }
    return false;
}

std::string eglErrorText(EGLint e) {
    switch (e) {
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    default:
        return "EGL error " + std::to_string(e);
    }
}

// Lists EGL devices through EGL_EXT_device_enumeration; software devices (llvmpipe's) are marked.
struct DeviceInfo {
    EGLDeviceEXT device;
    bool software;
};

std::vector<DeviceInfo> listDevices() {
    std::vector<DeviceInfo> out;
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryString =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (queryDevices == nullptr) {
        return out;
    }
    EGLint count = 0;
    if (!queryDevices(0, nullptr, &count) || count <= 0) {
        return out;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    queryDevices(count, devices.data(), &count);
    for (EGLint i = 0; i < count; ++i) {
        const char* ext = queryString != nullptr ? queryString(devices[i], EGL_EXTENSIONS) : nullptr;
        out.push_back({devices[i], hasExtension(ext, "EGL_MESA_device_software")});
    }
    return out;
}

} // namespace

EglPlatform eglPlatformFromName(const std::string& name, bool& ok) {
    ok = true;
    if (name == "auto") {
        return EglPlatform::Auto;
    }
    if (name == "surfaceless") {
        return EglPlatform::Surfaceless;
    }
    if (name == "device") {
        return EglPlatform::Device;
    }
    ok = false;
    return EglPlatform::Auto;
}

std::unique_ptr<EglContext> EglContext::create(const ContextOptions& options, Diagnostics& diags) {
    const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (clientExt == nullptr) {
        diags.error("PPG001", {},
                    "EGL is not available (no client extensions); install libegl-mesa0 or a GPU driver");
        return nullptr;
    }
    EglPlatform platform = options.platform;
    if (const char* env = std::getenv("PPFX_EGL_PLATFORM"); env != nullptr && platform == EglPlatform::Auto) {
        bool ok = false;
        platform = eglPlatformFromName(env, ok);
        if (!ok) {
            diags.error("PPG001", {},
                        std::string("PPFX_EGL_PLATFORM must be auto, surfaceless or device, got '") + env +
                            "'");
            return nullptr;
        }
    }
    int deviceIndex = options.deviceIndex;
    if (const char* env = std::getenv("PPFX_EGL_DEVICE"); env != nullptr && deviceIndex < 0) {
        deviceIndex = std::atoi(env);
    }

    EGLDisplay display = EGL_NO_DISPLAY;
    std::string name;
    const bool haveDevicePlatform = hasExtension(clientExt, "EGL_EXT_platform_device");
    if (platform != EglPlatform::Surfaceless && haveDevicePlatform) {
        std::vector<DeviceInfo> devices = listDevices();
        const DeviceInfo* chosen = nullptr;
        if (deviceIndex >= 0) {
            if (deviceIndex < static_cast<int>(devices.size())) {
                chosen = &devices[static_cast<std::size_t>(deviceIndex)];
            }
        } else {
            for (const DeviceInfo& d : devices) {
                if (!d.software || platform == EglPlatform::Device) {
                    chosen = &d;
                    break;
                }
            }
        }
        if (chosen != nullptr) {
            display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, chosen->device, nullptr);
            name = chosen->software ? "device (software)" : "device";
        } else if (platform == EglPlatform::Device) {
            diags.error(
                "PPG001", {},
                "no EGL device" +
                    (deviceIndex >= 0 ? " with index " + std::to_string(deviceIndex) : std::string()) +
                    " (EGL_EXT_device_enumeration found " + std::to_string(devices.size()) + ")");
            return nullptr;
        }
    } else if (platform == EglPlatform::Device) {
        diags.error("PPG001", {}, "the EGL device platform (EGL_EXT_platform_device) is not available");
        return nullptr;
    }
    if (display == EGL_NO_DISPLAY) {
        if (!hasExtension(clientExt, "EGL_MESA_platform_surfaceless")) {
            diags.error("PPG001", {},
                        "neither a GPU EGL device nor Mesa's surfaceless platform is available");
            return nullptr;
        }
        display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        name = "surfaceless";
    }
    EGLint major = 0;
    EGLint minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
        diags.error("PPG001", {},
                    "cannot initialize the EGL " + name + " display: " + eglErrorText(eglGetError()));
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        diags.error("PPG002", {}, "EGL cannot bind the desktop OpenGL API: " + eglErrorText(eglGetError()));
        return nullptr;
    }
    const char* displayExt = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(displayExt, "EGL_KHR_no_config_context") &&
        !hasExtension(displayExt, "EGL_KHR_surfaceless_context")) {
        diags.error("PPG002", {}, "the EGL display supports neither config-less nor surface-less contexts");
        return nullptr;
    }
    // Reset notification first: with it a GPU reset is reported (lossReason) instead of leaving a context
    // whose reads return garbage. EGL 1.5 has the attribute in core; a driver that refuses it gets the plain
    // context.
    EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                        4,
                        EGL_CONTEXT_MINOR_VERSION,
                        5,
                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                        EGL_CONTEXT_OPENGL_DEBUG,
                        options.debug ? EGL_TRUE : EGL_FALSE,
                        EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY,
                        EGL_LOSE_CONTEXT_ON_RESET,
                        EGL_NONE};
    const bool egl15 = major > 1 || (major == 1 && minor >= 5);
    EGLContext ctx = EGL_NO_CONTEXT;
    bool resetNotification = false;
    if (egl15) {
        ctx = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        resetNotification = ctx != EGL_NO_CONTEXT;
    }
    if (ctx == EGL_NO_CONTEXT) {
        attribs[8] = EGL_NONE;
        ctx = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    }
    if (ctx == EGL_NO_CONTEXT) {
        diags.error("PPG002", {},
                    "cannot create an OpenGL 4.5 core context on the EGL " + name +
                        " display: " + eglErrorText(eglGetError()));
        return nullptr;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        diags.error("PPG002", {}, "cannot make the OpenGL context current: " + eglErrorText(eglGetError()));
        eglDestroyContext(display, ctx);
        return nullptr;
    }
    std::unique_ptr<EglContext> c(new EglContext());
    c->display_ = display;
    c->context_ = ctx;
    c->platformName_ = name;
    c->resetNotification_ = resetNotification;
    if (const char* fault = std::getenv("PPFX_FAULT_CONTEXT_LOSS_AFTER"); fault != nullptr) {
        c->faultAfter_ = std::max(0L, std::atol(fault));
    }
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &c->maxTextureSize_);
    return c;
}

EglContext::~EglContext() {
    // The display is not terminated: EGL displays are shared by every context of the process on that
    // platform, and terminating one would destroy the others' contexts.
    if (context_ != nullptr) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }
}

void EglContext::makeCurrent() const {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
}

std::string EglContext::lossReason() {
    if (faultAfter_ >= 0 && checks_++ >= faultAfter_) {
        return "the OpenGL context was lost (simulated by PPFX_FAULT_CONTEXT_LOSS_AFTER)";
    }
    if (!resetNotification_) {
        return {}; // without notification the status is always GL_NO_ERROR
    }
    switch (glGetGraphicsResetStatus()) {
    case GL_NO_ERROR:
        return {};
    case GL_GUILTY_CONTEXT_RESET:
        return "the GPU was reset by ppfx's own work (a pass that ran too long?) and the OpenGL context was "
               "lost";
    case GL_INNOCENT_CONTEXT_RESET:
        return "the GPU was reset by another program and the OpenGL context was lost";
    default:
        return "the GPU was reset and the OpenGL context was lost";
    }
}

std::string EglContext::renderer() const {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return r != nullptr ? r : "unknown";
}

} // namespace ppfx::gpu
