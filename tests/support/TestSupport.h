// Helpers shared by the test executables: paths of the repository's data and scratch folders.
#pragma once

#include <filesystem>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define PPFX_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PPFX_TEST_ASAN 1
#endif
#endif

namespace ppfx::test {

// True in the asan-ubsan build. Tests of resident memory or of address-space limits would measure the
// sanitizer there (its quarantine keeps 256 MB of freed memory, its shadow reserves terabytes), so they skip.
#ifdef PPFX_TEST_ASAN
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif

std::filesystem::path sourceDir();     // the repository root
std::filesystem::path testDataDir();   // tests/data
std::filesystem::path sharedDataDir(); // ../shared/data beside the checkout (may be absent)
// A fresh, empty folder for this test, removed at process exit unless PPFX_KEEP_TEST_FILES is set.
std::filesystem::path scratchDir(const std::string& name);
// Writes text to a file (creating folders) and returns its path.
std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text);

} // namespace ppfx::test
