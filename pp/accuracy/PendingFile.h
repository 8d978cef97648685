// An output written in full to a temporary file beside its target and renamed over it only by commit(), so
// that a report either replaces its files or leaves them as they were. A PendingFile not committed removes
// its temporary.
#pragma once

#include "base/Diagnostic.h"

#include <string>

namespace ppfx::accuracy {

class PendingFile {
public:
    PendingFile() = default;
    ~PendingFile();
    PendingFile(const PendingFile&) = delete;
    PendingFile& operator=(const PendingFile&) = delete;
    PendingFile(PendingFile&& other) noexcept;
    PendingFile& operator=(PendingFile&& other) noexcept;

    // Writes text to a temporary beside target. Reports PPI004 and returns false when that fails.
    bool write(const std::string& target, const std::string& text, Diagnostics& diags);
    // Takes over a temporary someone else wrote completely (an image writer's output): commit() renames it.
    void adopt(const std::string& target, const std::string& temp);
    // A name for such a temporary: hidden, beside target, with target's extension (writers pick the file type
    // by it).
    static std::string temporaryFor(const std::string& target);
    // Renames the temporary over the target. Reports PPI004 and returns false when that fails.
    bool commit(Diagnostics& diags);
    void discard();

private:
    std::string target_;
    std::string temp_;
};

// Reads a whole text file; false when it cannot be read (absent included).
bool readTextFile(const std::string& path, std::string& out);

} // namespace ppfx::accuracy
