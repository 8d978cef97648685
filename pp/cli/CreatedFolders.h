// The output folder of a batch, created before the first image is decoded so that an uncreatable folder is
// reported at once, and removed again (with any parents created for it) when the run writes nothing: a batch
// that fails leaves the disk as it found it.
#pragma once

#include <filesystem>
#include <system_error>
#include <vector>

namespace ppfx::cli {

class CreatedFolders {
public:
    // Creates path and the parents it lacks; ec tells a failure.
    CreatedFolders(const std::filesystem::path& path, std::error_code& ec);
    // Removes the folders it created that are still empty, deepest first, unless keep() was called.
    ~CreatedFolders();
    CreatedFolders(const CreatedFolders&) = delete;
    CreatedFolders& operator=(const CreatedFolders&) = delete;

    void keep() { created_.clear(); }

private:
    std::vector<std::filesystem::path> created_; // deepest first
};

} // namespace ppfx::cli
