#include "image/OiioModule.h"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

namespace ppfx::image::oiio {

namespace fs = std::filesystem;

namespace {

struct Loaded {
    const Api* api = nullptr;
    std::string error;
};

std::vector<std::string> candidates() {
    if (const char* forced = std::getenv("PPFX_OIIO_MODULE"); forced != nullptr && *forced != '\0') {
        return {forced};
    }
    std::vector<std::string> paths;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && !exe.empty()) {
        paths.push_back((exe.parent_path() / kModuleFileName).string());
    }
#ifdef PPFX_OIIO_MODULE_BUILD_PATH
    if (paths.empty() || fs::path(paths.front()) != fs::path(PPFX_OIIO_MODULE_BUILD_PATH)) {
        paths.emplace_back(PPFX_OIIO_MODULE_BUILD_PATH);
    }
#endif
    return paths;
}

Loaded load() {
    Loaded result;
    std::string tried;
    for (const std::string& path : candidates()) {
        // RTLD_LOCAL: OpenImageIO's symbols stay out of the global namespace, so nothing else in the process
        // binds to them by accident.
        void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            const char* why = ::dlerror();
            tried +=
                (tried.empty() ? "" : "; ") + std::string(why != nullptr ? why : path + ": not loadable");
            continue;
        }
        using Entry = const Api* (*)();
        auto entry = reinterpret_cast<Entry>(::dlsym(handle, "ppfx_oiio_bridge"));
        const Api* api = entry != nullptr ? entry() : nullptr;
        if (api == nullptr || api->version != kVersion || api->open == nullptr || api->write == nullptr) {
            tried += (tried.empty() ? "" : "; ") + path + ": not a module of this ppfx build (rebuild it)";
            ::dlclose(handle);
            continue;
        }
        result.api = api; // never dlclose'd: OpenImageIO keeps threads and static state
        return result;
    }
    result.error = std::string(kModuleFileName) + " cannot be loaded (" +
                   (tried.empty() ? std::string("no place to look for it") : tried) + ")";
    return result;
}

} // namespace

const Api* module(std::string& error) {
    static std::once_flag once;
    static Loaded loaded;
    std::call_once(once, [] { loaded = load(); });
    if (loaded.api == nullptr) {
        error = loaded.error;
    }
    return loaded.api;
}

} // namespace ppfx::image::oiio
