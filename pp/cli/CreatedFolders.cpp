#include "cli/CreatedFolders.h"

namespace ppfx::cli {

CreatedFolders::CreatedFolders(const std::filesystem::path& path, std::error_code& ec) {
    std::vector<std::filesystem::path> missing;
    for (std::filesystem::path p = std::filesystem::absolute(path, ec).lexically_normal();
         !ec && !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path()) {
            break;
        }
    }
    if (ec) {
        return;
    }
    std::filesystem::create_directories(path, ec);
    if (!ec) {
        created_ = std::move(missing);
    }
}

CreatedFolders::~CreatedFolders() {
    for (const std::filesystem::path& p : created_) {
        std::error_code ec;
        std::filesystem::remove(p, ec); // only removes an empty folder; anything written stays
    }
}

} // namespace ppfx::cli
