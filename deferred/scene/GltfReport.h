// Where the glTF load stage reports: the file as location (tinygltf keeps no line numbers) and the JSON path
// of the offending element leading the message, so "meshes[2].primitives[0]" finds it in any editor.
#pragma once

#include "base/Diagnostic.h"

#include <string>
#include <string_view>

namespace ppfx::deferred {

class GltfReport {
public:
    GltfReport(Diagnostics& diags, std::string file) : diags_(diags), file_(std::move(file)) {}

    void error(std::string_view code, const std::string& jsonPath, const std::string& message) {
        diags_.error(code, SourceLocation{file_}, prefix(jsonPath) + message);
    }
    void warning(std::string_view code, const std::string& jsonPath, const std::string& message) {
        diags_.warning(code, SourceLocation{file_}, prefix(jsonPath) + message);
    }
    [[nodiscard]] const std::string& file() const { return file_; }
    [[nodiscard]] Diagnostics& diagnostics() { return diags_; }

private:
    static std::string prefix(const std::string& jsonPath) { return jsonPath.empty() ? "" : jsonPath + ": "; }

    Diagnostics& diags_;
    std::string file_;
};

} // namespace ppfx::deferred
