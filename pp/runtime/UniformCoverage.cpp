#include "runtime/UniformCoverage.h"

#include "base/NearName.h"
#include "format/BuiltinNames.h"
#include "format/ParameterParser.h"
#include "shader/ShaderSource.h"
#include "shader/UniformScan.h"

#include <algorithm>
#include <map>
#include <set>

namespace ppfx::runtime {

namespace {

// What the runtime sets in every pass whatever the material says (docs/formats.md, "Reserved names" and the
// shader contract), and the output rule's uniforms of the epilogue it appends.
bool setByRuntime(const std::string& name) {
    static const std::set<std::string, std::less<>> names = {
        std::string(builtin::SourceColor),        std::string(builtin::SceneColor),
        std::string(builtin::TargetDimension),    std::string(builtin::EffectWeight),
        std::string(builtin::SourceSizeUniform),  std::string(builtin::SceneSizeUniform),
        std::string(builtin::OutputLimitUniform), std::string(builtin::DitherAmplitudeUniform),
        std::string(builtin::DitherSaltUniform),
    };
    return names.count(name) != 0;
}

// Parameters that are read by the runtime, never by a uniform of their own name.
bool annotationOnly(const std::string& base) {
    return base == builtin::ScaleX || base == builtin::ScaleY || base == builtin::fScaleX ||
           base == builtin::fScaleY;
}

// "Name[3]" -> ("Name", 3); "Name" -> ("Name", -1).
std::pair<std::string, int> splitElement(const std::string& name) {
    std::string base;
    int index = -1;
    return format::splitArrayName(name, base, index) ? std::pair{base, index} : std::pair{name, -1};
}

struct StageUniforms {
    const shader::ShaderSource* source = nullptr;
    shader::UniformDecl decl;
};

// The uniforms of a material's shaders (the built-in vertex shader when it names none), by name.
struct ShaderInterface {
    std::vector<shader::ShaderSource> sources;
    std::map<std::string, StageUniforms> uniforms;
    bool complete = false; // every shader was read (else nothing is said: its own errors are reported)
};

ShaderInterface readInterface(const format::MaterialDef& m, const format::SearchPaths& paths) {
    ShaderInterface in;
    // Their errors are the shader's own, reported by the compile or the preprocess of `check`: not again
    // here.
    Diagnostics quiet;
    const std::optional<std::string> builtinVertex =
        format::resolveFile("common/fullscreen.vert", "", paths.shaderRoots);
    const std::string vertex = m.shader.vertex.empty() ? builtinVertex.value_or("") : m.shader.vertex;
    for (const auto& [path, stage] :
         {std::pair{m.shader.fragment, shader::Stage::Fragment}, std::pair{vertex, shader::Stage::Vertex}}) {
        std::optional<shader::ShaderSource> s =
            path.empty() ? std::nullopt
                         : shader::preprocessShader(path, stage, m.shader.defines, paths, quiet);
        if (!s) {
            return in;
        }
        in.sources.push_back(std::move(*s));
    }
    for (const shader::ShaderSource& s : in.sources) {
        for (shader::UniformDecl& d : shader::declaredUniforms(s)) {
            std::string name = d.name; // the value below is built before the key is read
            in.uniforms.try_emplace(std::move(name), StageUniforms{&s, std::move(d)});
        }
    }
    in.complete = true;
    return in;
}

// What a pass's class does beside the uniforms (its PassGpuHook): samplers it binds, parameters it reads.
struct ClassUse {
    std::set<std::string> textures;
    std::set<std::string> reads;
};

class CoverageReport {
public:
    explicit CoverageReport(Diagnostics& diags) : diags_(diags) {}

    void check(const format::MaterialDef& m, const ShaderInterface& shaders, const ParameterBlock& params,
               const ClassUse& byClass = {}) {
        std::vector<std::string> uniformNames;
        for (const auto& [name, u] : shaders.uniforms) {
            uniformNames.push_back(name);
        }
        std::map<std::string, int> elementsGiven; // array base -> elements the parameters give
        std::vector<std::string> paramNames;
        for (const auto& [name, value] : params.all()) {
            const auto [base, index] = splitElement(name);
            paramNames.push_back(base);
            if (index >= 0) {
                elementsGiven[base] = std::max(elementsGiven[base], index + 1);
            }
            if (byClass.reads.count(base) == 0) {
                checkParameter(shaders, name, base, index, value, uniformNames);
            }
        }
        for (const auto& [name, u] : shaders.uniforms) {
            if (byClass.textures.count(name) == 0) {
                checkUniform(m, u, params, elementsGiven, paramNames);
            }
        }
    }

private:
    void checkParameter(const ShaderInterface& shaders, const std::string& name, const std::string& base,
                        int index, const ParamValue& value, const std::vector<std::string>& uniformNames) {
        if (value.origin.file.empty() || value.origin.line == 0 || annotationOnly(base) ||
            setByRuntime(base)) {
            return; // not written in a file (a class added it), or read by the runtime itself
        }
        if (base == builtin::PixelKernel &&
            (shaders.uniforms.count(std::string(builtin::TexelKernel)) != 0 ||
             shaders.uniforms.count(name) != 0 || shaders.uniforms.count(base) != 0)) {
            return; // feeds TexelKernel (or is read as it is by a sampler2DRect shader)
        }
        const auto u = shaders.uniforms.find(base);
        if (u != shaders.uniforms.end() && !u->second.decl.used) {
            report(value.origin, "PPS013",
                   "parameter '" + name + "' sets uniform '" + base + "', which " + shaderNames(shaders) +
                       " declares but never reads: it changes nothing");
            return;
        }
        if (u == shaders.uniforms.end()) {
            report(value.origin, "PPS013",
                   "parameter '" + name + "' is used by no uniform of " + shaderNames(shaders) +
                       ": it changes nothing" + didYouMean(base, uniformNames));
            return;
        }
        const shader::UniformDecl& d = u->second.decl;
        if (index >= 0 && d.arraySize > 0 && index >= d.arraySize) {
            report(value.origin, "PPS013",
                   "parameter '" + name + "' is beyond the shader's array '" + d.type + " " + d.name + "[" +
                       std::to_string(d.arraySize) + "]': it changes nothing");
        }
    }

    void checkUniform(const format::MaterialDef& m, const StageUniforms& u, const ParameterBlock& params,
                      const std::map<std::string, int>& elementsGiven,
                      const std::vector<std::string>& paramNames) {
        const shader::UniformDecl& d = u.decl;
        if (!d.certain || !d.used || setByRuntime(d.name)) {
            return;
        }
        const bool texelKernel = d.name == builtin::TexelKernel;
        const std::string given = texelKernel ? std::string(builtin::PixelKernel) : d.name;
        const auto e = elementsGiven.find(given);
        const bool set = params.has(given) || e != elementsGiven.end();
        const SourceLocation where = u.source->locate(d.line, d.column);
        const std::string& material = m.path;
        if (!set) {
            report(where, "PPS014",
                   "uniform '" + d.name + "' is set by no parameter of " + material +
                       (texelKernel ? " (TexelKernel[n] is filled from PixelKernel[n], and it declares none)"
                                    : ", no class and not the runtime: it stays 0") +
                       (texelKernel ? std::string() : didYouMean(d.name, paramNames)));
            return;
        }
        if (d.arraySize > 0 && e != elementsGiven.end() && e->second < d.arraySize) {
            report(where, "PPS014",
                   "uniform '" + d.type + " " + d.name + "[" + std::to_string(d.arraySize) + "]' gets " +
                       std::to_string(e->second) + " element(s) from " + material + " (" + given +
                       "[0] to [" + std::to_string(e->second - 1) + "]): the rest stay 0");
        }
    }

    static std::string shaderNames(const ShaderInterface& shaders) {
        std::string s;
        for (const shader::ShaderSource& src : shaders.sources) {
            if (!src.files.empty() && src.stage == shader::Stage::Fragment) {
                s += "'" + src.files.front() + "'";
            }
        }
        return s.empty() ? "its shaders" : s;
    }

    void report(const SourceLocation& where, const char* code, const std::string& message) {
        const std::string key = where.file + ":" + std::to_string(where.line) + ":" +
                                std::to_string(where.column) + code + message;
        if (reported_.insert(key).second) {
            diags_.warning(code, where, message);
        }
    }

    Diagnostics& diags_;
    std::set<std::string> reported_;
};

// A copy of the chain after one frame of every class's per-frame update: what a class sets then (Timer,
// ScratchPos) is set, even where the material does not declare it.
LoadedChain afterFirstFrame(const LoadedChain& chain) {
    LoadedChain c = chain;
    for (const LoadedController& lc : c.controllers) {
        if (lc.info != nullptr && lc.info->create) {
            if (std::unique_ptr<PassController> pc = lc.info->create()) {
                pc->update(FrameTime{}, lc.attributes, c.scopeOf(lc));
            }
        }
    }
    return c;
}

} // namespace

void checkUniformCoverage(const LoadedChain& chain, const format::SearchPaths& paths, Diagnostics& diags) {
    const LoadedChain frame = afterFirstFrame(chain);
    std::map<std::size_t, ClassUse> byClass; // pass index -> what its class's GPU hook does
    for (const LoadedController& lc : frame.controllers) {
        if (lc.info != nullptr && lc.info->gpu && lc.pass >= 0) {
            if (std::unique_ptr<PassGpuHook> hook = lc.info->gpu()) {
                ClassUse& use = byClass[static_cast<std::size_t>(lc.firstPass + lc.pass)];
                for (const std::string& t : hook->providedTextures()) {
                    use.textures.insert(t);
                }
                for (const std::string& r : hook->readParameters()) {
                    use.reads.insert(r);
                }
            }
        }
    }
    std::map<const format::MaterialDef*, ShaderInterface> interfaces;
    CoverageReport report(diags);
    for (std::size_t i = 0; i < frame.passes.size(); ++i) {
        const LoadedPass& p = frame.passes[i];
        auto it = interfaces.find(p.material.get());
        if (it == interfaces.end()) {
            it = interfaces.emplace(p.material.get(), readInterface(*p.material, paths)).first;
        }
        if (it->second.complete) {
            report.check(*p.material, it->second, p.params, byClass[i]);
        }
    }
}

} // namespace ppfx::runtime
