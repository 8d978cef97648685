#include "TestSupport.h"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace ppfx::test {

std::filesystem::path sourceDir() { return PPFX_SOURCE_DIR; }
std::filesystem::path testDataDir() { return PPFX_TEST_DATA_DIR; }
std::filesystem::path sharedDataDir() { return PPFX_SHARED_DATA_DIR; }

std::filesystem::path scratchDir(const std::string& name) {
    std::filesystem::path root = std::filesystem::temp_directory_path() /
                                 ("ppfx-test-" + std::to_string(::getpid()));
    std::filesystem::path dir = root / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    static const bool registered = [] {
        std::atexit([] {
            if (std::getenv("PPFX_KEEP_TEST_FILES") == nullptr) {
                std::error_code ec;
                std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                                ("ppfx-test-" + std::to_string(::getpid())),
                                            ec);
            }
        });
        return true;
    }();
    (void)registered;
    return dir;
}

std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
    return path;
}

} // namespace ppfx::test
