#include "accuracy/PendingFile.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace ppfx::accuracy {

PendingFile::~PendingFile() {
    discard();
}

PendingFile::PendingFile(PendingFile&& other) noexcept
    : target_(std::move(other.target_)), temp_(std::move(other.temp_)) {
    other.temp_.clear();
}

PendingFile& PendingFile::operator=(PendingFile&& other) noexcept {
    if (this != &other) {
        discard();
        target_ = std::move(other.target_);
        temp_ = std::move(other.temp_);
        other.temp_.clear();
    }
    return *this;
}

std::string PendingFile::temporaryFor(const std::string& target) {
    static std::atomic<int> counter{0};
    const fs::path t(target);
    const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
    std::string name = ".";
    name += t.stem().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(counter++);
    name += t.extension().string();
    return (dir / name).string();
}

void PendingFile::adopt(const std::string& target, const std::string& temp) {
    discard();
    target_ = target;
    temp_ = temp;
}

bool PendingFile::write(const std::string& target, const std::string& text, Diagnostics& diags) {
    discard();
    const fs::path t(target);
    const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        diags.error("PPI004", SourceLocation{target, 0, 0}, "cannot write: the folder does not exist");
        return false;
    }
    const fs::path temp = temporaryFor(target);
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            out.close();
            fs::remove(temp, ec);
            diags.error("PPI004", SourceLocation{target, 0, 0},
                        "cannot write the file (read-only folder or disk full?)");
            return false;
        }
    }
    target_ = target;
    temp_ = temp.string();
    return true;
}

bool PendingFile::commit(Diagnostics& diags) {
    if (temp_.empty()) {
        return false;
    }
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec) {
        diags.error("PPI004", SourceLocation{target_, 0, 0}, "cannot replace the file: " + ec.message());
        discard();
        return false;
    }
    temp_.clear();
    return true;
}

void PendingFile::discard() {
    if (!temp_.empty()) {
        std::error_code ec;
        fs::remove(temp_, ec);
        temp_.clear();
    }
}

bool readTextFile(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return false;
    }
    std::ostringstream s;
    s << in.rdbuf();
    out = s.str();
    return !in.bad();
}

} // namespace ppfx::accuracy
