#include "gpu/ShaderCache.h"

#include "shader/ShaderSource.h"

namespace ppfx::deferred {

std::string definesText(const Defines& d) {
    std::string s;
    for (const auto& [name, value] : d) {
        if (!s.empty()) {
            s += ' ';
        }
        s += name;
        if (value != "1") {
            s += '=' + value;
        }
    }
    return s.empty() ? "(plain)" : s;
}

const gpu::Program* ShaderCache::get(const std::string& vertex, const std::string& fragment,
                                     const Defines& defines, Diagnostics& diags) {
    Key key{vertex, fragment, defines};
    auto it = programs_.find(key);
    if (it != programs_.end()) {
        return it->second.get();
    }
    std::unique_ptr<gpu::Program> program;
    const SourceLocation where{fragment, 0, 0};
    const std::optional<std::string> vpath = format::resolveFile(vertex, ".", paths_.shaderRoots);
    const std::optional<std::string> fpath = format::resolveFile(fragment, ".", paths_.shaderRoots);
    if (!vpath || !fpath) {
        diags.error("PPS011", where,
                    "the renderer's shader '" + (vpath ? fragment : vertex) +
                        "' is not in any shader folder (is --data-dir right?)");
    } else {
        auto v = shader::preprocessShader(*vpath, shader::Stage::Vertex, defines, paths_, diags, where);
        auto f = shader::preprocessShader(*fpath, shader::Stage::Fragment, defines, paths_, diags, where);
        if (v && f) {
            if (auto p = gpu::Program::build(*v, *f, diags)) {
                program = std::make_unique<gpu::Program>(std::move(*p));
                compiled_.push_back({vertex, fragment, defines});
            }
        }
    }
    const gpu::Program* result = program.get();
    programs_.emplace(std::move(key), std::move(program));
    return result;
}

} // namespace ppfx::deferred
