// What moving a picture to and from the GL driver costs, without ppfx around it: the upload of client pixels
// into a texture and the readback of a framebuffer, at one size, in the formats ppfx uses (8-bit RGB data into
// an RGBA8 texture, half-float RGB into RGBA16F, reading RGB back from RGBA targets) and in their 4-channel forms,
// beside a plain memcpy of the same bytes and the first touch of a fresh buffer of that size. bench/bench.py builds and runs it in its breakdown section when g++ is
// there; by hand:
//   g++ -O2 -std=c++17 bench/probes/gl_transfer.cpp -lEGL -lOpenGL -o /tmp/gl_transfer && /tmp/gl_transfer 3840 2160
// Prints one line per case: "name median_ms min_ms" (median of 7 after one untimed run). Headless: EGL's Mesa
// surfaceless platform, or the first EGL device.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <sys/mman.h>

namespace {

bool makeContext() {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay == nullptr) {
        return false;
    }
    EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr)) {
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        EGLDeviceEXT device = nullptr;
        EGLint count = 0;
        if (queryDevices == nullptr || !queryDevices(1, &device, &count) || count < 1) {
            return false;
        }
        dpy = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr)) {
            return false;
        }
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        return false;
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    return ctx != EGL_NO_CONTEXT && eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx);
}

void report(const char* name, const std::function<void()>& body) {
    body(); // untimed: first touch, lazy allocations
    std::vector<double> ms;
    for (int i = 0; i < 7; ++i) {
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        body();
        glFinish();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("%s %.1f %.1f\n", name, ms[ms.size() / 2], ms.front());
}

} // namespace

int main(int argc, char** argv) {
    const int w = argc > 1 ? std::atoi(argv[1]) : 3840;
    const int h = argc > 2 ? std::atoi(argv[2]) : 2160;
    if (w <= 0 || h <= 0 || !makeContext()) {
        std::fprintf(stderr, "gl_transfer: no size or no OpenGL 4.5 context\n");
        return 3;
    }
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    std::vector<unsigned char> rgb8(n * 3, 100), rgba8(n * 4, 100), back8(n * 4);
    std::vector<unsigned short> rgb16(n * 3, 0x3800), rgba16(n * 4, 0x3800), back16(n * 4); // half 0.5
    std::vector<unsigned char> copy(n * 4);

    GLuint tex8 = 0, tex16 = 0, fbo8 = 0, fbo16 = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &tex8);
    glTextureStorage2D(tex8, 1, GL_RGBA8, w, h);
    glCreateTextures(GL_TEXTURE_2D, 1, &tex16);
    glTextureStorage2D(tex16, 1, GL_RGBA16F, w, h);
    glCreateFramebuffers(1, &fbo8);
    glNamedFramebufferTexture(fbo8, GL_COLOR_ATTACHMENT0, tex8, 0);
    glCreateFramebuffers(1, &fbo16);
    glNamedFramebufferTexture(fbo16, GL_COLOR_ATTACHMENT0, tex16, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    report("memcpy_rgba8", [&] { std::memcpy(copy.data(), rgba8.data(), copy.size()); });
    // Fresh memory of the same size (mmap, as glibc gives a first large block), written once: what a new
    // image-sized buffer costs in page faults before anything is computed in it.
    report("mmap_and_first_touch_rgba8", [&] {
        void* fresh = mmap(nullptr, copy.size(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (fresh != MAP_FAILED) {
            std::memset(fresh, 1, copy.size());
            munmap(fresh, copy.size());
        }
    });
    // The same with transparent huge pages asked for (2 MiB pages where the kernel allows: 512 times fewer faults).
    report("mmap_hugepage_and_first_touch_rgba8", [&] {
        void* fresh = mmap(nullptr, copy.size(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (fresh != MAP_FAILED) {
            madvise(fresh, copy.size(), MADV_HUGEPAGE);
            std::memset(fresh, 1, copy.size());
            munmap(fresh, copy.size());
        }
    });
    report("upload_rgb8_to_rgba8",
           [&] { glTextureSubImage2D(tex8, 0, 0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb8.data()); });
    report("upload_rgba8_to_rgba8",
           [&] { glTextureSubImage2D(tex8, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba8.data()); });
    report("upload_rgb16f_to_rgba16f",
           [&] { glTextureSubImage2D(tex16, 0, 0, 0, w, h, GL_RGB, GL_HALF_FLOAT, rgb16.data()); });
    report("upload_rgba16f_to_rgba16f",
           [&] { glTextureSubImage2D(tex16, 0, 0, 0, w, h, GL_RGBA, GL_HALF_FLOAT, rgba16.data()); });
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo8);
    report("readback_rgba8_as_rgb8", [&] { glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, back8.data()); });
    report("readback_rgba8_as_rgba8", [&] { glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, back8.data()); });
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo16);
    report("readback_rgba16f_as_rgb16f", [&] { glReadPixels(0, 0, w, h, GL_RGB, GL_HALF_FLOAT, back16.data()); });
    report("readback_rgba16f_as_rgba16f",
           [&] { glReadPixels(0, 0, w, h, GL_RGBA, GL_HALF_FLOAT, back16.data()); });
    report("allocate_and_first_upload_rgb8", [&] {
        GLuint t = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &t);
        glTextureStorage2D(t, 1, GL_RGBA8, w, h);
        glTextureSubImage2D(t, 0, 0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb8.data());
        glFinish();
        glDeleteTextures(1, &t);
    });
    return glGetError() == GL_NO_ERROR ? 0 : 1;
}
