// Helpers shared by the test executables: paths of the repository's data and scratch folders.
#pragma once

#include <filesystem>
#include <string>

namespace ppfx::test {

std::filesystem::path sourceDir();     // the repository root
std::filesystem::path testDataDir();   // tests/data
std::filesystem::path sharedDataDir(); // ../shared/data beside the checkout (may be absent)
// A fresh, empty folder for this test, removed at process exit unless PPFX_KEEP_TEST_FILES is set.
std::filesystem::path scratchDir(const std::string& name);
// Writes text to a file (creating folders) and returns its path.
std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text);

} // namespace ppfx::test
