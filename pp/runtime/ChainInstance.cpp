#include "runtime/ChainInstance.h"

#include "base/SourceText.h"
#include "format/BuiltinNames.h"
#include "gpu/ImageTransfer.h"
#include "gpu/MemoryBudget.h"
#include "image/ImageFile.h"
#include "shader/PassFusion.h"
#include "shader/ShaderSource.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

namespace ppfx::runtime {

namespace {

constexpr GLuint kSourceUnit = 0;
constexpr GLuint kSceneUnit = 1;
constexpr GLuint kFirstTextureUnit = 2;

// PassReport::leftOut of a pass that did not run because of its EffectWeight 0 (alone or in a fused step).
constexpr const char* kLeftOutAtZeroWeight =
    "EffectWeight is 0, and then the pass returns its input (tested on the GPU)";

int glComponents(GLenum t) {
    switch (t) {
    case GL_FLOAT:
    case GL_INT:
    case GL_BOOL:
    case GL_UNSIGNED_INT:
        return 1;
    case GL_FLOAT_VEC2:
    case GL_INT_VEC2:
    case GL_BOOL_VEC2:
        return 2;
    case GL_FLOAT_VEC3:
    case GL_INT_VEC3:
    case GL_BOOL_VEC3:
        return 3;
    case GL_FLOAT_VEC4:
    case GL_INT_VEC4:
    case GL_BOOL_VEC4:
        return 4;
    case GL_FLOAT_MAT3:
        return 9;
    case GL_FLOAT_MAT4:
        return 16;
    default:
        return 0;
    }
}

bool glIsIntegerType(GLenum t) {
    return t == GL_INT || t == GL_INT_VEC2 || t == GL_INT_VEC3 || t == GL_INT_VEC4 || t == GL_BOOL ||
           t == GL_BOOL_VEC2 || t == GL_BOOL_VEC3 || t == GL_BOOL_VEC4 || t == GL_UNSIGNED_INT;
}

void setUniform(GLuint prog, const gpu::UniformInfo& u, const std::vector<double>& v) {
    const GLint l = u.location;
    if (l < 0) {
        return;
    }
    auto f = [&](std::size_t i) { return i < v.size() ? static_cast<float>(v[i]) : 0.0f; };
    auto n = [&](std::size_t i) { return i < v.size() ? static_cast<GLint>(v[i]) : 0; };
    switch (u.type) {
    case GL_FLOAT:
        glProgramUniform1f(prog, l, f(0));
        break;
    case GL_FLOAT_VEC2:
        glProgramUniform2f(prog, l, f(0), f(1));
        break;
    case GL_FLOAT_VEC3:
        glProgramUniform3f(prog, l, f(0), f(1), f(2));
        break;
    case GL_FLOAT_VEC4:
        glProgramUniform4f(prog, l, f(0), f(1), f(2), f(3));
        break;
    case GL_INT:
    case GL_BOOL:
    case GL_UNSIGNED_INT:
        glProgramUniform1i(prog, l, n(0));
        break;
    case GL_INT_VEC2:
    case GL_BOOL_VEC2:
        glProgramUniform2i(prog, l, n(0), n(1));
        break;
    case GL_INT_VEC3:
    case GL_BOOL_VEC3:
        glProgramUniform3i(prog, l, n(0), n(1), n(2));
        break;
    case GL_INT_VEC4:
    case GL_BOOL_VEC4:
        glProgramUniform4i(prog, l, n(0), n(1), n(2), n(3));
        break;
    case GL_FLOAT_MAT3:
    case GL_FLOAT_MAT4: {
        std::vector<float> m(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) {
            m[i] = static_cast<float>(v[i]);
        }
        // Values are written row by row in .mat files; GL expects columns, hence transpose.
        if (u.type == GL_FLOAT_MAT3) {
            glProgramUniformMatrix3fv(prog, l, 1, GL_TRUE, m.data());
        } else {
            glProgramUniformMatrix4fv(prog, l, 1, GL_TRUE, m.data());
        }
        break;
    }
    default:
        break;
    }
}

// The step's output rule (shaders/common/output.glsl). A shader the epilogue could not wrap has none of these
// uniforms, and keeps its raw output.
void setOutputRule(const gpu::Program& p, const plan::Step& st, unsigned salt) {
    if (const gpu::UniformInfo* u = p.uniform(std::string(builtin::OutputLimitUniform))) {
        glProgramUniform1f(p.get(), u->location, static_cast<float>(st.outputLimit));
    }
    if (const gpu::UniformInfo* u = p.uniform(std::string(builtin::DitherAmplitudeUniform))) {
        glProgramUniform1f(p.get(), u->location, static_cast<float>(st.ditherAmplitude));
    }
    if (const gpu::UniformInfo* u = p.uniform(std::string(builtin::DitherSaltUniform))) {
        glProgramUniform1ui(p.get(), u->location, static_cast<GLuint>(salt));
    }
}

GLenum targetInternalFormat(const plan::Slot& s) {
    switch (s.targetType) {
    case plan::TargetType::U8:
        return GL_RGBA8;
    case plan::TargetType::U16:
        return GL_RGBA16;
    case plan::TargetType::F16:
        return GL_RGBA16F;
    case plan::TargetType::F32:
        return GL_RGBA32F;
    case plan::TargetType::Chain:
        break;
    }
    switch (s.format) {
    case format::TextureFormat::R8G8B8:
    case format::TextureFormat::R8G8B8A8:
        return GL_RGBA8;
    case format::TextureFormat::R16G16B16A16F:
        return GL_RGBA16F;
    case format::TextureFormat::R32G32B32A32F:
        return GL_RGBA32F;
    }
    return GL_RGBA8;
}

struct BoundTexture {
    std::string name;
    gpu::TextureHandle texture;
    GLenum target = GL_TEXTURE_2D;
    format::TextureSource source;
    GLint location = -1;
    GLuint unit = 0;
};

struct PassGpu {
    std::shared_ptr<const gpu::Program> program; // shared by passes of the same shader variant
    std::vector<BoundTexture> textures;
    format::TextureSource
        sourceSampler; // sampler state of SourceColor (from a <Texture Name="SourceColor"/>)
    format::TextureSource sceneSampler;
    bool usesSource = false;
    bool usesScene = false;
    bool sourceRect = false;
    bool sceneRect = false;
    std::unique_ptr<PassGpuHook> hook; // the pass's class's GPU work, if any
    shader::FusionTraits fusion;       // what the pass's shader allows (shader/PassFusion.h)
};

// A fused step's program and the texture units of its stages (0 is the first stage's SourceColor).
struct FusedGpu {
    std::shared_ptr<const gpu::Program> program;
    struct Units {
        GLuint scene = 0;
        std::vector<GLuint> textures; // parallel to PassGpu::textures
    };
    std::vector<Units> stages;
};

// A uniform of stage `prefix` in a fused program (its own, renamed), else one its files share; in a
// pass's own program (empty prefix), the name itself.
const gpu::UniformInfo* stageUniform(const gpu::Program& p, const std::string& prefix,
                                     const std::string& name) {
    if (!prefix.empty()) {
        if (const gpu::UniformInfo* u = p.uniform(prefix + name)) {
            return u;
        }
    }
    return p.uniform(name);
}

struct SlotGpu {
    gpu::TextureHandle texture;
    gpu::FramebufferHandle fbo;
    GLenum target = GL_TEXTURE_2D;
    GLenum internalFormat = GL_RGBA8;
};

} // namespace

struct ChainInstance::Impl {
    const Registries* registries = nullptr;
    format::SearchPaths paths;
    std::uint64_t seed = 0;
    // The driver's memory budget, asked once: prepare runs for every image of a batch.
    std::optional<std::size_t> memoryBudget;
    std::vector<PassGpu> passes;
    std::vector<std::unique_ptr<PassController>>
        controllers; // per LoadedChain::controllers entry, may be null
    std::optional<gpu::Program> convert;
    gpu::VertexArrayHandle vao;
    std::vector<SlotGpu> slots;
    std::map<int, gpu::TextureHandle>
        rectTwins; // scene textures (step index, -1 = input) copied to RECTANGLE
    gpu::TextureHandle inputRectTwin;
    std::map<std::tuple<int, int, bool>, gpu::SamplerHandle> samplers;
    std::map<std::string, std::shared_ptr<FusedGpu>> fusedPrograms; // by their stages (fusedKey)
    std::map<std::string, std::string> fusionFailures;              // fusedKey -> why it did not build
    std::vector<std::shared_ptr<FusedGpu>> fusedOfStep;             // per plan step; null when not fused
    std::string vertexPath;                                         // the built-in fullscreen.vert
    std::vector<int> frameSlot; // per step: the target it wrote in the last frame (passes left out move them)
    bool prepared = false;

    // Whether pass `pass` returns its SourceColor unchanged with its current parameters and EffectWeight 0:
    // the pass on an RGBA32F target, run on hashed values with a different SceneColor, compared within 1e-5.
    // Cached per pass until a parameter other than EffectWeight changes.
    bool identityAtZeroWeight(const LoadedChain& chain, std::size_t pass, Diagnostics& diags);
    std::map<std::size_t, std::pair<std::string, bool>> identityCache;
    bool isProbe = false; // the probe's own instance, which must run its weight-0 pass

    // The fused program of a step's passes, built on first use; null (and `why`) when it does not build.
    std::shared_ptr<FusedGpu> fusedProgram(const LoadedChain& chain, const plan::Step& st, std::string& why);

    GLuint sampler(const format::TextureSource& s, bool rect) {
        // Rectangle textures accept only clamp addressing.
        const format::Wrap wrap = rect ? format::Wrap::Clamp : s.wrap;
        auto key = std::make_tuple(static_cast<int>(s.filter), static_cast<int>(wrap), rect);
        auto it = samplers.find(key);
        if (it == samplers.end()) {
            gpu::SamplerHandle h = gpu::createSampler();
            const GLint f = s.filter == format::Filter::Nearest ? GL_NEAREST : GL_LINEAR;
            const GLint w = wrap == format::Wrap::Repeat   ? GL_REPEAT
                            : wrap == format::Wrap::Mirror ? GL_MIRRORED_REPEAT
                                                           : GL_CLAMP_TO_EDGE;
            glSamplerParameteri(h.get(), GL_TEXTURE_MIN_FILTER, f);
            glSamplerParameteri(h.get(), GL_TEXTURE_MAG_FILTER, f);
            glSamplerParameteri(h.get(), GL_TEXTURE_WRAP_S, w);
            glSamplerParameteri(h.get(), GL_TEXTURE_WRAP_T, w);
            it = samplers.emplace(key, std::move(h)).first;
        }
        return it->second.get();
    }
};

std::shared_ptr<FusedGpu> ChainInstance::Impl::fusedProgram(const LoadedChain& chain, const plan::Step& st,
                                                            std::string& why) {
    std::vector<int> order{st.pass};
    for (const plan::FusedStage& f : st.fused) {
        order.push_back(f.pass);
    }
    std::vector<shader::FusionStage> stages;
    std::string key;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const format::ShaderRef& sr = chain.passes[static_cast<std::size_t>(order[k])].material->shader;
        shader::FusionStage fs;
        fs.fragmentPath = sr.fragment;
        fs.defines = sr.defines;
        if (k + 1 < order.size()) {
            switch (st.fused[k].format) {
            case format::TextureFormat::R32G32B32A32F:
                fs.store = shader::StageStore::Float32;
                break;
            case format::TextureFormat::R16G16B16A16F:
                fs.store = shader::StageStore::Half;
                break;
            case format::TextureFormat::R8G8B8A8:
                fs.store = shader::StageStore::Unorm8;
                break;
            case format::TextureFormat::R8G8B8:
                fs.store = shader::StageStore::Unorm8Rgb;
                break;
            }
        }
        key += sr.fragment + '|' + std::to_string(static_cast<int>(fs.store));
        for (const auto& [n, v] : sr.defines) {
            key += '|' + n + '=' + v;
        }
        key += '\n';
        stages.push_back(std::move(fs));
    }
    if (auto it = fusedPrograms.find(key); it != fusedPrograms.end()) {
        return it->second;
    }
    if (auto it = fusionFailures.find(key); it != fusionFailures.end()) {
        why = it->second;
        return nullptr;
    }
    // Its messages are not the user's errors: the passes then run one by one, as they compiled before.
    Diagnostics quiet;
    std::optional<shader::ShaderSource> f = shader::buildFusedShader(stages, paths, quiet);
    std::optional<shader::ShaderSource> v =
        shader::preprocessShader(vertexPath, shader::Stage::Vertex, {}, paths, quiet);
    std::optional<gpu::Program> prog;
    if (f && v) {
        prog = gpu::Program::build(*v, *f, quiet);
    }
    if (!prog || quiet.errorCount() > 0) {
        why = quiet.all().empty() ? "unknown" : quiet.all().front().message;
        fusionFailures[key] = why;
        return nullptr;
    }
    auto g = std::make_shared<FusedGpu>();
    g->program = std::make_shared<const gpu::Program>(std::move(*prog));
    const gpu::Program& p = *g->program;
    GLuint unit = kSourceUnit + 1;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const PassGpu& pg = passes[static_cast<std::size_t>(order[k])];
        const std::string prefix = shader::fusedPrefix(k);
        FusedGpu::Units u;
        if (k == 0) {
            if (const gpu::UniformInfo* s = stageUniform(p, prefix, std::string(builtin::SourceColor))) {
                glProgramUniform1i(p.get(), s->location, static_cast<GLint>(kSourceUnit));
            }
        }
        if (pg.usesScene) {
            u.scene = unit++;
            if (const gpu::UniformInfo* s = stageUniform(p, prefix, std::string(builtin::SceneColor))) {
                glProgramUniform1i(p.get(), s->location, static_cast<GLint>(u.scene));
            }
        }
        for (const BoundTexture& bt : pg.textures) {
            u.textures.push_back(unit++);
            if (const gpu::UniformInfo* s = stageUniform(p, prefix, bt.name)) {
                glProgramUniform1i(p.get(), s->location, static_cast<GLint>(u.textures.back()));
            }
        }
        g->stages.push_back(std::move(u));
    }
    fusedPrograms[key] = g;
    return g;
}

bool ChainInstance::Impl::identityAtZeroWeight(const LoadedChain& chain, std::size_t pass,
                                               Diagnostics& diags) {
    const LoadedPass& lp = chain.passes[pass];
    std::string key;
    for (const auto& [name, value] : lp.params.all()) {
        if (name == builtin::EffectWeight) {
            continue;
        }
        key += name + '=';
        for (double v : value.values) {
            key += std::to_string(v) + ',';
        }
        key += value.texture.file + value.texture.generator + ';';
    }
    if (auto it = identityCache.find(pass); it != identityCache.end() && it->second.first == key) {
        return it->second.second;
    }
    // The probe: the pass in float (no dither, no rounding) after a pass that makes its SourceColor unlike
    // its SceneColor (shaders/common/probe.frag: 1 - c.gbar).
    std::optional<std::string> probeShader = format::resolveFile("common/probe.frag", "", paths.shaderRoots);
    if (!probeShader) {
        return false;
    }
    auto probeMaterial = std::make_shared<format::MaterialDef>();
    probeMaterial->path = "<identity probe>";
    probeMaterial->shader.fragment = *probeShader;
    LoadedChain probe;
    LoadedPass first;
    first.material = probeMaterial;
    first.format = format::TextureFormat::R32G32B32A32F;
    first.def.materialRef = "IdentityProbe.mat";
    probe.passes.push_back(std::move(first));
    LoadedPass copy = lp;
    copy.format = format::TextureFormat::R32G32B32A32F;
    copy.params.setFloats(std::string(builtin::EffectWeight), {0.0});
    probe.passes.push_back(std::move(copy));
    constexpr int w = 13;
    constexpr int h = 7;
    image::Image in = image::Image::allocate(w, h, 4, image::PixelType::F32, image::Encoding::Linear);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 4; ++c) {
                const unsigned v =
                    (static_cast<unsigned>(x * 4 + c) * 2654435761u) ^ (static_cast<unsigned>(y) * 40503u);
                in.store(x, y, c, static_cast<float>((v >> 8) % 251u) / 250.0f);
            }
        }
    }
    bool identity = false;
    Diagnostics quiet;
    if (auto inst = ChainInstance::create(std::move(probe), *registries, paths, seed, quiet)) {
        inst->impl_->isProbe = true;
        plan::PlanOptions po;
        po.outputType = image::PixelType::F32;
        po.outputSpace = plan::Space::Linear;
        po.fuse = false;
        if (inst->prepare(w, h, image::Encoding::Linear, po, quiet)) {
            gpu::TextureHandle tex = gpu::uploadImage(in);
            FrameTime t;
            t.seed = seed;
            if (auto out =
                    inst->run(tex.get(), t, 4, image::PixelType::F32, image::Encoding::Linear, quiet)) {
                identity = out->width == w && out->height == h;
                static constexpr int swizzle[4] = {1, 2, 3, 0}; // probe.frag's gbar
                for (int y = 0; y < h && identity; ++y) {
                    for (int x = 0; x < w && identity; ++x) {
                        for (int c = 0; c < 4; ++c) {
                            // Within 1e-5: a pass that samples through texture() at the interpolated pixel
                            // centre mixes in ~1e-6 of its neighbours; any real effect on these values, which
                            // are 1/250 apart, moves them by far more.
                            identity = identity && std::fabs(out->sample(x, y, c) -
                                                             (1.0f - in.sample(x, y, swizzle[c]))) <= 1e-5f;
                        }
                    }
                }
            }
        }
    }
    (void)diags; // the probe's own messages are not the user's: a probe that fails means "not the identity"
    identityCache[pass] = {key, identity};
    return identity;
}

ChainInstance::ChainInstance(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ChainInstance::~ChainInstance() = default;

std::unique_ptr<ChainInstance> ChainInstance::create(LoadedChain chain, const Registries& registries,
                                                     const format::SearchPaths& paths, std::uint64_t seed,
                                                     Diagnostics& diags) {
    auto impl = std::make_unique<Impl>();
    impl->registries = &registries;
    impl->paths = paths;
    impl->seed = seed;
    const std::size_t before = diags.errorCount();

    std::optional<std::string> vertPath =
        format::resolveFile("common/fullscreen.vert", "", paths.shaderRoots);
    std::optional<std::string> convPath = format::resolveFile("common/convert.frag", "", paths.shaderRoots);
    if (!vertPath || !convPath) {
        diags.error("PPS011", {},
                    "the built-in shaders (shaders/common/fullscreen.vert, convert.frag) are not in "
                    "any shader root; set PPFX_DATA_DIR or --data-dir to the ppfx data folder");
        return nullptr;
    }
    // One compiled program per distinct (vertex, fragment, defines): passes sharing a material share it.
    // Every pass sets all its uniforms before each draw, so sharing a program between passes is safe.
    std::map<std::string, std::shared_ptr<const gpu::Program>> programs;
    for (std::size_t i = 0; i < chain.passes.size(); ++i) {
        LoadedPass& lp = chain.passes[i];
        const format::ShaderRef& sr = lp.material->shader;
        const std::string vs = sr.vertex.empty() ? *vertPath : sr.vertex;
        std::string key = vs + '\n' + sr.fragment;
        for (const auto& [name, value] : sr.defines) {
            key += '\n' + name + '=' + value;
        }
        PassGpu pg;
        auto cached = programs.find(key);
        if (cached != programs.end()) {
            pg.program = cached->second;
        } else {
            auto v =
                shader::preprocessShader(vs, shader::Stage::Vertex, sr.defines, paths, diags, sr.location);
            // Every pass gets the runtime's output rule appended (shaders/common/epilogue.glsl).
            auto f = shader::preprocessShader(sr.fragment, shader::Stage::Fragment, sr.defines, paths, diags,
                                              sr.location, "common/epilogue.glsl");
            if (v && f) {
                if (auto p = gpu::Program::build(*v, *f, diags)) {
                    pg.program = std::make_shared<const gpu::Program>(std::move(*p));
                }
            }
            programs[key] = pg.program; // a failed build is remembered too: its errors are reported once
        }
        if (!lp.def.className.empty()) {
            if (const PassClassInfo* info = registries.classes.find(lp.def.className);
                info != nullptr && info->gpu) {
                pg.hook = info->gpu();
            }
        }
        if (!pg.program) {
            impl->passes.push_back(std::move(pg));
            continue;
        }
        const gpu::Program& prog = *pg.program;
        if (const gpu::UniformInfo* u = prog.uniform(std::string(builtin::SourceColor))) {
            pg.usesSource = true;
            pg.sourceRect = gpu::isRectSampler(u->type);
            glProgramUniform1i(prog.get(), u->location, static_cast<GLint>(kSourceUnit));
        }
        if (const gpu::UniformInfo* u = prog.uniform(std::string(builtin::SceneColor))) {
            pg.usesScene = true;
            pg.sceneRect = gpu::isRectSampler(u->type);
            glProgramUniform1i(prog.get(), u->location, static_cast<GLint>(kSceneUnit));
        }
        // Parameters against the program's interface: types must agree; textures get units.
        GLuint unit = kFirstTextureUnit;
        for (const auto& [name, value] : lp.params.all()) {
            const gpu::UniformInfo* u = prog.uniform(name);
            if (value.type == format::ParamType::Texture) {
                if (name == builtin::SourceColor) {
                    pg.sourceSampler = value.texture;
                    continue;
                }
                if (name == builtin::SceneColor) {
                    pg.sceneSampler = value.texture;
                    continue;
                }
                if (u == nullptr) {
                    continue; // declared but unused by this shader variant
                }
                if (!gpu::isSamplerType(u->type)) {
                    diags.error("PPS008", value.origin,
                                "texture parameter '" + name + "' meets a non-sampler uniform (" +
                                    gpu::glslTypeName(u->type) + ") in the shader");
                    continue;
                }
                BoundTexture bt;
                bt.name = name;
                bt.source = value.texture;
                bt.location = u->location;
                bt.unit = unit++;
                bt.target = gpu::isRectSampler(u->type) ? GL_TEXTURE_RECTANGLE : GL_TEXTURE_2D;
                if (u->type != GL_SAMPLER_2D && u->type != GL_SAMPLER_2D_RECT) {
                    diags.error("PPS008", value.origin,
                                "texture parameter '" + name +
                                    "' must be a sampler2D or sampler2DRect in the shader, found " +
                                    gpu::glslTypeName(u->type));
                    continue;
                }
                std::optional<image::Image> img;
                if (!value.texture.generator.empty()) {
                    const TextureGeneratorInfo* g = registries.textures.find(value.texture.generator);
                    if (g == nullptr) {
                        diags.error("PPM013", value.origin,
                                    "unknown texture generator '" + value.texture.generator + "'");
                        continue;
                    }
                    img = g->generate(value.texture.args, seed, value.origin, diags);
                } else {
                    img = image::readImage(value.texture.file, diags);
                }
                if (!img) {
                    continue;
                }
                GLint maxSize = 0;
                glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
                if (maxSize > 0 && (img->width > maxSize || img->height > maxSize)) {
                    diags.error("PPR006", value.origin,
                                "texture '" + name + "'" +
                                    (value.texture.file.empty() ? "" : " ('" + value.texture.file + "')") +
                                    " is " + std::to_string(img->width) + "x" + std::to_string(img->height) +
                                    ", larger than the GPU's maximum texture size " +
                                    std::to_string(maxSize));
                    continue;
                }
                bt.texture = gpu::uploadImage(*img, bt.target);
                if (glGetError() == GL_OUT_OF_MEMORY) {
                    diags.error("PPG004", value.origin,
                                "out of GPU memory uploading texture '" + name + "' (" +
                                    std::to_string(img->width) + "x" + std::to_string(img->height) + ")");
                    continue;
                }
                glProgramUniform1i(prog.get(), bt.location, static_cast<GLint>(bt.unit));
                pg.textures.push_back(std::move(bt));
                continue;
            }
            if (u == nullptr) {
                continue;
            }
            const bool intParam = format::isIntegerType(value.type);
            if (gpu::isSamplerType(u->type) || glComponents(u->type) != format::componentCount(value.type) ||
                glIsIntegerType(u->type) != intParam) {
                diags.error("PPS008", value.origin,
                            "parameter '" + name + "' is a " + format::paramTypeName(value.type) +
                                " but the shader declares it as " + gpu::glslTypeName(u->type));
            }
        }
        for (const auto& [uname, info] : prog.uniforms()) {
            if (!gpu::isSamplerType(info.type) || uname == builtin::SourceColor ||
                uname == builtin::SceneColor) {
                continue;
            }
            const ParamValue* pv = lp.params.find(uname);
            if (pg.hook) {
                const std::vector<std::string> provided = pg.hook->providedTextures();
                if (std::find(provided.begin(), provided.end(), uname) != provided.end()) {
                    continue;
                }
            }
            if ((pv == nullptr || pv->type != format::ParamType::Texture) &&
                uname.find('[') == std::string::npos) {
                diags.error("PPS009", sr.location,
                            "the shader samples '" + uname +
                                "' but the material declares no <Texture Name=\"" + uname + "\"> for it");
            }
        }
        if (pg.hook) {
            pg.fusion.reason = "its class " + lp.def.className + " does GPU work of its own";
        } else if (!sr.vertex.empty()) {
            pg.fusion.reason = "it has its own vertex shader";
        } else {
            Diagnostics quiet;
            if (std::optional<SourceText> text = SourceText::load(sr.fragment, quiet, "PPS011")) {
                pg.fusion = shader::analyseFusion(text->text());
            }
        }
        impl->passes.push_back(std::move(pg));
    }
    {
        auto v = shader::preprocessShader(*vertPath, shader::Stage::Vertex, {}, paths, diags);
        auto f = shader::preprocessShader(*convPath, shader::Stage::Fragment, {}, paths, diags);
        if (v && f) {
            impl->convert = gpu::Program::build(*v, *f, diags);
        }
    }
    if (diags.errorCount() > before || !impl->convert) {
        return nullptr;
    }
    for (const LoadedController& c : chain.controllers) {
        impl->controllers.push_back(c.info != nullptr && c.info->create ? c.info->create() : nullptr);
    }
    impl->vao = gpu::createVertexArray();
    impl->vertexPath = *vertPath;
    std::unique_ptr<ChainInstance> inst(new ChainInstance(std::move(impl)));
    inst->chain_ = std::move(chain);
    return inst;
}

std::vector<plan::PassSampling> ChainInstance::sampling() const {
    std::vector<plan::PassSampling> out;
    for (std::size_t i = 0; i < impl_->passes.size(); ++i) {
        const PassGpu& p = impl_->passes[i];
        plan::PassSampling ps;
        ps.sourceRect = p.sourceRect;
        ps.sceneRect = p.sceneRect;
        ps.usesSource = p.usesSource;
        ps.usesScene = p.usesScene;
        ps.fusable = p.fusion.fusable && p.program != nullptr;
        ps.perPixelSource = p.fusion.perPixelSource;
        ps.textureUnits = static_cast<int>(p.textures.size()) + (p.usesScene ? 1 : 0);
        ps.fusionNote = p.fusion.reason;
        out.push_back(std::move(ps));
    }
    return out;
}

bool ChainInstance::prepare(int width, int height, image::Encoding inputEncoding,
                            const plan::PlanOptions& options, Diagnostics& diags) {
    plan::PlanOptions o = options;
    o.sampling = sampling();
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (maxSize > 0) {
        o.maxTargetSize = std::min(o.maxTargetSize, static_cast<int>(maxSize));
    }
    if (o.maxTargetBytes == 0) {
        if (!impl_->memoryBudget) {
            impl_->memoryBudget = gpu::memoryBudget();
        }
        o.maxTargetBytes = *impl_->memoryBudget;
    }
    GLint maxUnits = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &maxUnits);
    if (maxUnits > 0) {
        o.maxFusedTextureUnits = std::min(o.maxFusedTextureUnits, static_cast<int>(maxUnits));
    }
    std::optional<plan::ChainPlan> p;
    std::vector<std::shared_ptr<FusedGpu>> fused;
    for (;;) {
        p = plan::planChain(chain_, width, height, inputEncoding, o, diags);
        if (!p) {
            return false;
        }
        // A group whose fused program does not build runs pass by pass: its passes are planned again as not
        // fusable (the note says why), which ends the loop.
        bool again = false;
        fused.assign(p->steps.size(), nullptr);
        for (std::size_t si = 0; si < p->steps.size(); ++si) {
            const plan::Step& st = p->steps[si];
            if (st.fused.empty()) {
                continue;
            }
            std::string why;
            fused[si] = impl_->fusedProgram(chain_, st, why);
            if (!fused[si]) {
                for (int pass = st.pass, k = 0;; pass = st.fused[static_cast<std::size_t>(k++)].pass) {
                    o.sampling[static_cast<std::size_t>(pass)].fusable = false;
                    o.sampling[static_cast<std::size_t>(pass)].fusionNote =
                        "its fused program did not build: " + why;
                    if (static_cast<std::size_t>(k) == st.fused.size()) {
                        break;
                    }
                }
                again = true;
            }
        }
        if (!again) {
            break;
        }
    }
    plan_ = std::move(*p);
    impl_->fusedOfStep = std::move(fused);
    fusionNotes_.clear();
    for (const plan::PassSampling& ps : o.sampling) {
        fusionNotes_.push_back(ps.fusable && ps.perPixelSource ? std::string() : ps.fusionNote);
    }
    impl_->slots.clear();
    impl_->rectTwins.clear();
    for (const plan::Slot& s : plan_.slots) {
        SlotGpu g;
        g.target = s.rect ? GL_TEXTURE_RECTANGLE : GL_TEXTURE_2D;
        g.internalFormat = targetInternalFormat(s);
        g.texture = gpu::createTexture(g.target);
        glTextureStorage2D(g.texture.get(), 1, g.internalFormat, s.width, s.height);
        // Checked at once: after a failed allocation the framebuffer would only say "incomplete".
        if (glGetError() == GL_OUT_OF_MEMORY) {
            diags.error("PPG004", chain_.location(),
                        "out of GPU memory allocating a " + std::to_string(s.width) + "x" +
                            std::to_string(s.height) + " render target (" +
                            std::to_string((plan::slotBytes(s) + (1u << 20) - 1) >> 20) +
                            " MiB; the chain's " + std::to_string(plan_.slots.size()) + " targets need " +
                            std::to_string((plan_.targetBytes() + (1u << 20) - 1) >> 20) + " MiB)");
            return false;
        }
        g.fbo = gpu::createFramebuffer();
        glNamedFramebufferTexture(g.fbo.get(), GL_COLOR_ATTACHMENT0, g.texture.get(), 0);
        if (glCheckNamedFramebufferStatus(g.fbo.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            diags.error("PPG003", chain_.location(),
                        "cannot render into a " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                            " target (framebuffer incomplete; out of GPU memory?)");
            return false;
        }
        // R8G8B8 targets keep alpha 1: cleared once here, alpha writes masked in every pass.
        const float clear[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        glClearNamedFramebufferfv(g.fbo.get(), GL_COLOR, 0, clear);
        impl_->slots.push_back(std::move(g));
    }
    if (glGetError() == GL_OUT_OF_MEMORY) {
        diags.error("PPG004", chain_.location(),
                    "out of GPU memory allocating " + std::to_string(plan_.targetBytes() >> 20) +
                        " MiB of render targets");
        return false;
    }
    for (const plan::Step& st : plan_.steps) {
        if (st.kind != plan::StepKind::Pass) {
            continue;
        }
        PassGpu& pg = impl_->passes[static_cast<std::size_t>(st.pass)];
        if (!pg.hook) {
            continue;
        }
        const int w =
            st.source < 0 ? plan_.inputWidth : plan_.steps[static_cast<std::size_t>(st.source)].width;
        const int h =
            st.source < 0 ? plan_.inputHeight : plan_.steps[static_cast<std::size_t>(st.source)].height;
        if (!pg.hook->prepare(w, h, chain_.passes[static_cast<std::size_t>(st.pass)].params, impl_->paths,
                              diags)) {
            return false;
        }
    }
    impl_->prepared = true;
    return true;
}

GLuint ChainInstance::render(GLuint input, const FrameTime& time, Diagnostics& diags) {
    Impl& im = *impl_;
    if (!im.prepared) {
        diags.error("PPR010", {}, "internal: render() before prepare()");
        return 0;
    }
    reports_.assign(chain_.passes.size(), PassReport{});
    for (std::size_t i = 0; i < chain_.controllers.size(); ++i) {
        if (im.controllers[i]) {
            im.controllers[i]->update(time, chain_.controllers[i].attributes,
                                      chain_.scopeOf(chain_.controllers[i]));
        }
    }
    // Which scene textures (input = -1, ingest steps) are needed as rectangles.
    std::map<int, bool> needRect;
    for (const plan::Step& st : plan_.steps) {
        if (st.kind != plan::StepKind::Pass) {
            continue;
        }
        const PassGpu& pg = im.passes[static_cast<std::size_t>(st.pass)];
        if (pg.usesScene && pg.sceneRect) {
            needRect[st.scene] = true;
        }
        const bool sourceIsScene =
            st.source < 0 || plan_.steps[static_cast<std::size_t>(st.source)].kind == plan::StepKind::Ingest;
        if (pg.usesSource && pg.sourceRect && sourceIsScene) {
            needRect[st.source] = true;
        }
    }
    auto makeTwin = [&](int step, GLuint tex2d, int w, int h, GLenum internalFormat) {
        gpu::TextureHandle& twin = im.rectTwins[step];
        if (!twin) {
            twin = gpu::createTexture(GL_TEXTURE_RECTANGLE);
            glTextureStorage2D(twin.get(), 1, internalFormat, w, h);
        }
        glCopyImageSubData(tex2d, GL_TEXTURE_2D, 0, 0, 0, 0, twin.get(), GL_TEXTURE_RECTANGLE, 0, 0, 0, 0, w,
                           h, 1);
    };
    if (needRect.count(-1) != 0) {
        GLint ifmt = 0;
        glGetTextureLevelParameteriv(input, 0, GL_TEXTURE_INTERNAL_FORMAT, &ifmt);
        makeTwin(-1, input, plan_.inputWidth, plan_.inputHeight, static_cast<GLenum>(ifmt));
    }
    // Passes left out this frame: EffectWeight 0 on a pass that then returns its input (tested on the GPU by
    // identityAtZeroWeight, before any of this frame's GL state is set: the probe renders too). A step left
    // out is aliased to its source, whose output its readers read instead; the targets are then assigned for
    // this frame from the plan's pool, so that no reader writes the target it reads.
    std::vector<char> identityNow(chain_.passes.size(), 0);
    for (const plan::Step& st : plan_.steps) {
        if (st.kind != plan::StepKind::Pass) {
            continue;
        }
        std::vector<int> order{st.pass};
        for (const plan::FusedStage& f : st.fused) {
            order.push_back(f.pass);
        }
        for (int pass : order) {
            const LoadedPass& lp = chain_.passes[static_cast<std::size_t>(pass)];
            const PassGpu& pg = im.passes[static_cast<std::size_t>(pass)];
            const ParamValue* w = lp.params.find(std::string(builtin::EffectWeight));
            if (!im.isProbe && w != nullptr && !w->values.empty() && w->values[0] == 0.0 && !pg.hook &&
                pg.usesSource && !pg.sourceRect && !bypassed(static_cast<std::size_t>(pass)) &&
                im.identityAtZeroWeight(chain_, static_cast<std::size_t>(pass), diags)) {
                identityNow[static_cast<std::size_t>(pass)] = 1;
            }
        }
    }
    std::vector<int> alias(plan_.steps.size());
    for (std::size_t si = 0; si < alias.size(); ++si) {
        alias[si] = static_cast<int>(si);
    }
    std::vector<int> frameSlot(plan_.steps.size());
    for (std::size_t si = 0; si < plan_.steps.size(); ++si) {
        frameSlot[si] = plan_.steps[si].slot;
    }
    auto resolveIn = [](const std::vector<int>& a, int step) {
        return step < 0 ? step : a[static_cast<std::size_t>(step)];
    };
    // The plan's greedy assignment again, on the steps that run: false when the pool is too small for it.
    auto assignSlots = [&](const std::vector<int>& a, std::vector<int>& out) {
        const std::size_t n = plan_.steps.size();
        std::vector<int> lastUse(n, -1);
        for (std::size_t i = 0; i < n; ++i) {
            if (a[i] != static_cast<int>(i)) {
                continue;
            }
            for (int r : {plan_.steps[i].source, plan_.steps[i].scene}) {
                const int e = resolveIn(a, r);
                if (e >= 0) {
                    lastUse[static_cast<std::size_t>(e)] =
                        std::max(lastUse[static_cast<std::size_t>(e)], static_cast<int>(i));
                }
            }
        }
        const int output = resolveIn(a, plan_.outputStep);
        if (output >= 0) {
            lastUse[static_cast<std::size_t>(output)] = static_cast<int>(n);
        }
        std::vector<int> holder(plan_.slots.size(), -1);
        for (std::size_t i = 0; i < n; ++i) {
            if (a[i] != static_cast<int>(i)) {
                continue;
            }
            const plan::Step& st = plan_.steps[i];
            int chosen = -1;
            for (std::size_t sl = 0; sl < plan_.slots.size() && chosen < 0; ++sl) {
                const plan::Slot& k = plan_.slots[sl];
                const bool free =
                    holder[sl] < 0 || lastUse[static_cast<std::size_t>(holder[sl])] < static_cast<int>(i);
                if (free && k.width == st.width && k.height == st.height && k.format == st.format &&
                    k.targetType == st.targetType && k.rect == st.rectOutput) {
                    chosen = static_cast<int>(sl);
                }
            }
            if (chosen < 0) {
                return false;
            }
            holder[static_cast<std::size_t>(chosen)] = static_cast<int>(i);
            out[i] = chosen;
        }
        return true;
    };
    for (std::size_t si = 0; si < plan_.steps.size(); ++si) {
        const plan::Step& st = plan_.steps[si];
        if (st.kind != plan::StepKind::Pass || !st.fused.empty() ||
            static_cast<int>(si) == plan_.outputStep || st.rectOutput || st.scaleX != 1.0 ||
            st.scaleY != 1.0 || !identityNow[static_cast<std::size_t>(st.pass)]) {
            continue;
        }
        const int from = resolveIn(alias, st.source);
        const auto [fw, fh] = from < 0
                                  ? std::pair<int, int>{plan_.inputWidth, plan_.inputHeight}
                                  : std::pair<int, int>{plan_.steps[static_cast<std::size_t>(from)].width,
                                                        plan_.steps[static_cast<std::size_t>(from)].height};
        if (fw != st.width || fh != st.height) {
            continue;
        }
        std::vector<int> tryAlias = alias;
        tryAlias[si] = from;
        std::vector<int> trySlots = frameSlot;
        if (!assignSlots(tryAlias, trySlots)) {
            continue; // the pool has no target free for this frame's order: the pass runs
        }
        alias = std::move(tryAlias);
        frameSlot = std::move(trySlots);
        const LoadedPass& lp = chain_.passes[static_cast<std::size_t>(st.pass)];
        PassReport& rep = reports_[static_cast<std::size_t>(st.pass)];
        rep.name = lp.name();
        rep.step = static_cast<int>(si);
        rep.leftOut = kLeftOutAtZeroWeight;
    }
    auto resolve = [&](int step) { return step < 0 ? step : alias[static_cast<std::size_t>(step)]; };
    auto textureOf = [&](int requested, bool rect) -> GLuint {
        const int step = resolve(requested);
        if (rect && im.rectTwins.count(step) != 0) {
            return im.rectTwins[step].get();
        }
        if (step < 0) {
            return input;
        }
        return im.slots[static_cast<std::size_t>(frameSlot[static_cast<std::size_t>(step)])].texture.get();
    };
    auto sizeOf = [&](int requested) -> std::pair<int, int> {
        const int step = resolve(requested);
        if (step < 0) {
            return {plan_.inputWidth, plan_.inputHeight};
        }
        const plan::Step& s = plan_.steps[static_cast<std::size_t>(step)];
        return {s.width, s.height};
    };

    glBindVertexArray(im.vao.get());
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    stepMs_.assign(plan_.steps.size(), 0.0);
    for (std::size_t si = 0; si < plan_.steps.size(); ++si) {
        const plan::Step& st = plan_.steps[si];
        SlotGpu& slot = im.slots[static_cast<std::size_t>(frameSlot[si])];
        if (alias[si] != static_cast<int>(si)) {
            if (observer_) {
                const auto [w, h] = sizeOf(static_cast<int>(si));
                observer_(si, textureOf(static_cast<int>(si), false), w, h);
            }
            continue;
        }
        // Records this step's time when the loop body ends, whichever way it ends.
        struct StepTimer {
            bool on;
            double& out;
            std::chrono::steady_clock::time_point start;
            StepTimer(bool o, double& d) : on(o), out(d) {
                if (on) {
                    glFinish();
                    start = std::chrono::steady_clock::now();
                }
            }
            StepTimer(const StepTimer&) = delete;
            StepTimer& operator=(const StepTimer&) = delete;
            ~StepTimer() {
                if (on) {
                    glFinish();
                    out = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                              .count();
                }
            }
        } timer(profiling_, stepMs_[si]);
        // A class's GPU work runs first, on its own state; then this loop's state is set again.
        ParameterBlock hookedParams;
        std::vector<std::pair<std::string, unsigned>> hookTextures;
        // A bypassed pass copies its SourceColor into its target (resampled when the sizes differ): the
        // viewer's per-pass switch, which keeps the plan and every other pass as they are.
        const bool bypassed = st.kind == plan::StepKind::Pass && st.pass >= 0 &&
                              static_cast<std::size_t>(st.pass) < bypassed_.size() &&
                              bypassed_[static_cast<std::size_t>(st.pass)];
        const bool hooked =
            !bypassed && st.kind == plan::StepKind::Pass && im.passes[static_cast<std::size_t>(st.pass)].hook;
        if (hooked) {
            hookedParams = chain_.passes[static_cast<std::size_t>(st.pass)].params;
            im.passes[static_cast<std::size_t>(st.pass)].hook->beforeDraw(textureOf(st.source, false), time,
                                                                          hookedParams, hookTextures);
            glBindVertexArray(im.vao.get());
            glDisable(GL_BLEND);
            glDisable(GL_DEPTH_TEST);
            glDisable(GL_STENCIL_TEST);
            glDisable(GL_CULL_FACE);
            glDisable(GL_SCISSOR_TEST);
            glDisable(GL_FRAMEBUFFER_SRGB);
        }
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, slot.fbo.get());
        glViewport(0, 0, st.width, st.height);
        const bool opaque =
            st.targetType == plan::TargetType::Chain && st.format == format::TextureFormat::R8G8B8;
        glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, opaque ? GL_FALSE : GL_TRUE);
        const auto [srcW, srcH] = sizeOf(st.source);
        const auto [scnW, scnH] = sizeOf(st.scene);
        if (st.kind != plan::StepKind::Pass || bypassed) {
            const gpu::Program& cp = *im.convert;
            glUseProgram(cp.get());
            glBindTextureUnit(kSourceUnit, textureOf(st.source, false));
            glBindSampler(kSourceUnit, 0);
            if (const gpu::UniformInfo* u = cp.uniform("ppfx_Input")) {
                glProgramUniform1i(cp.get(), u->location, static_cast<GLint>(kSourceUnit));
            }
            const int mode = bypassed                   ? (st.width == srcW && st.height == srcH ? 0 : 3)
                             : st.fromSpace == st.space ? 0
                                                        : (st.space == plan::Space::Linear ? 1 : 2);
            if (const gpu::UniformInfo* u = cp.uniform("ppfx_Mode")) {
                glProgramUniform1i(cp.get(), u->location, mode);
            }
            setOutputRule(cp, st, st.ditherSalt);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            if (st.kind == plan::StepKind::Ingest && needRect.count(static_cast<int>(si)) != 0) {
                makeTwin(static_cast<int>(si), slot.texture.get(), st.width, st.height, slot.internalFormat);
            }
            if (observer_) {
                observer_(si, slot.texture.get(), st.width, st.height);
            }
            continue;
        }
        // One program runs the step: the pass's own, or the fused program of its passes (st.fused), whose
        // stages find their uniforms under their prefix.
        const FusedGpu* fg = si < im.fusedOfStep.size() ? im.fusedOfStep[si].get() : nullptr;
        // A fused stage with EffectWeight 0 that then returns its input is left out of this frame's program:
        // rs is the step without it (its value was stored as the one before it was, so nothing changes).
        plan::Step reduced;
        const plan::Step* active = &st;
        std::shared_ptr<FusedGpu> reducedProgram;
        if (fg != nullptr) {
            std::vector<int> order{st.pass};
            std::vector<const plan::FusedStage*> ruleOf; // the rule of each stage's value (null: the step's)
            for (const plan::FusedStage& f : st.fused) {
                order.push_back(f.pass);
                ruleOf.push_back(&f);
            }
            ruleOf.push_back(nullptr);
            std::vector<std::size_t> kept;
            for (std::size_t k = 0; k < order.size(); ++k) {
                const LoadedPass& lp = chain_.passes[static_cast<std::size_t>(order[k])];
                if (identityNow[static_cast<std::size_t>(order[k])] != 0) {
                    PassReport& rep = reports_[static_cast<std::size_t>(order[k])];
                    rep.name = lp.name();
                    rep.step = static_cast<int>(si);
                    rep.leftOut = kLeftOutAtZeroWeight;
                } else {
                    kept.push_back(k);
                }
            }
            if (kept.empty()) {
                kept.push_back(order.size() - 1); // every stage the identity: one runs, as the step's output
            }
            if (kept.size() != order.size()) {
                reduced = st;
                reduced.pass = order[kept[0]];
                reduced.fused.clear();
                for (std::size_t a = 1; a < kept.size(); ++a) {
                    // The value the stage reads: that of the kept stage before it, with that stage's rule.
                    const plan::FusedStage* r = ruleOf[kept[a - 1]];
                    reduced.fused.push_back(r != nullptr ? *r : plan::FusedStage{});
                    reduced.fused.back().pass = order[kept[a]];
                }
                active = &reduced;
                fg = nullptr;
                if (!reduced.fused.empty()) {
                    std::string why;
                    reducedProgram = im.fusedProgram(chain_, reduced, why);
                    if (!reducedProgram) {
                        diags.error("PPS012", {},
                                    "internal: a fused program without its weight-0 passes did not build: " +
                                        why);
                        return 0;
                    }
                    fg = reducedProgram.get();
                }
            }
        }
        const plan::Step& rs = *active;
        const gpu::Program& program =
            fg != nullptr ? *fg->program : *im.passes[static_cast<std::size_t>(rs.pass)].program;
        const GLuint prog = program.get();
        glUseProgram(prog);
        const std::size_t stageCount = fg != nullptr ? rs.fused.size() + 1 : 1;
        for (std::size_t k = 0; k < stageCount; ++k) {
            const int passIndex = k == 0 ? rs.pass : rs.fused[k - 1].pass;
            const std::string prefix = fg != nullptr ? shader::fusedPrefix(k) : std::string();
            const LoadedPass& lp = chain_.passes[static_cast<std::size_t>(passIndex)];
            PassGpu& pg = im.passes[static_cast<std::size_t>(passIndex)];
            const ParameterBlock& params = k == 0 && hooked ? hookedParams : lp.params;
            PassReport& rep = reports_[static_cast<std::size_t>(passIndex)];
            rep.name = lp.name();
            rep.material = lp.def.materialPath;
            rep.fragmentShader = lp.material->shader.fragment;
            rep.vertexShader = lp.material->shader.vertex.empty() ? "(built-in fullscreen.vert)"
                                                                  : lp.material->shader.vertex;
            rep.defines = lp.material->shader.defines;
            rep.className = lp.def.className;
            rep.sourceRect = pg.sourceRect;
            rep.outputRule = program.uniform(std::string(builtin::OutputLimitUniform)) != nullptr;
            rep.sceneRect = pg.sceneRect;
            rep.step = static_cast<int>(si);
            rep.fusedStage = fg != nullptr ? static_cast<int>(k) : -1;
            auto put = [&](const std::string& name, const std::vector<double>& values) {
                if (const gpu::UniformInfo* u = stageUniform(program, prefix, name)) {
                    setUniform(prog, *u, values);
                    auto it = std::find_if(rep.uniforms.begin(), rep.uniforms.end(),
                                           [&](const auto& e) { return e.first == name; });
                    if (it != rep.uniforms.end()) {
                        it->second = values; // a runtime-filled value replaces the material's placeholder
                    } else {
                        rep.uniforms.emplace_back(name, values);
                    }
                }
            };
            for (const auto& [name, value] : params.all()) {
                if (value.type != format::ParamType::Texture) {
                    put(name, value.values);
                }
            }
            // Runtime-filled names override whatever the material holds. A later stage reads the value of
            // the one before it, which has the target's size.
            const auto [inW, inH] = k == 0 ? sizeOf(st.source) : std::pair<int, int>{st.width, st.height};
            if (!params.has(std::string(builtin::EffectWeight))) {
                put(std::string(builtin::EffectWeight), {1.0});
            }
            put(std::string(builtin::TargetDimension),
                {static_cast<double>(st.width), static_cast<double>(st.height)});
            if (k == 0) { // the vertex shader's, which all stages share
                put(std::string(builtin::SourceSizeUniform),
                    {static_cast<double>(inW), static_cast<double>(inH)});
                put(std::string(builtin::SceneSizeUniform),
                    {static_cast<double>(scnW), static_cast<double>(scnH)});
            }
            // Kernels are in pixels of the texture the pass samples: SourceColor, or SceneColor for passes
            // without it.
            const bool kernelRect = pg.usesSource ? pg.sourceRect : pg.sceneRect;
            const auto [kw, kh] = pg.usesSource || !pg.usesScene ? std::pair<int, int>{inW, inH}
                                                                 : std::pair<int, int>{scnW, scnH};
            for (int n = 0;; ++n) {
                const ParamValue* pk =
                    params.find(std::string(builtin::PixelKernel) + "[" + std::to_string(n) + "]");
                if (pk == nullptr) {
                    break;
                }
                std::vector<double> tk = pk->values;
                if (!kernelRect) {
                    tk[0] /= kw;
                    tk[1] /= kh;
                }
                put(std::string(builtin::TexelKernel) + "[" + std::to_string(n) + "]", tk);
            }
            if (pg.usesSource) {
                if (k == 0) {
                    glBindTextureUnit(kSourceUnit, textureOf(st.source, pg.sourceRect));
                    glBindSampler(kSourceUnit, im.sampler(pg.sourceSampler, pg.sourceRect));
                }
                rep.textures.emplace_back(
                    std::string(builtin::SourceColor),
                    k > 0 ? "pass " + std::to_string(k == 1 ? rs.pass : rs.fused[k - 2].pass) +
                                " in the same program"
                    : st.source < 0 ? "input image"
                                    : "output of step " + std::to_string(st.source));
            }
            if (pg.usesScene) {
                const GLuint unit = fg != nullptr ? fg->stages[k].scene : kSceneUnit;
                glBindTextureUnit(unit, textureOf(st.scene, pg.sceneRect));
                glBindSampler(unit, im.sampler(pg.sceneSampler, pg.sceneRect));
                rep.textures.emplace_back(
                    std::string(builtin::SceneColor),
                    st.scene < 0 ? "input image" : "ingested input (step " + std::to_string(st.scene) + ")");
            }
            for (std::size_t t = 0; t < pg.textures.size(); ++t) {
                BoundTexture& bt = pg.textures[t];
                const GLuint unit = fg != nullptr ? fg->stages[k].textures[t] : bt.unit;
                glBindTextureUnit(unit, bt.texture.get());
                glBindSampler(unit, im.sampler(bt.source, bt.target == GL_TEXTURE_RECTANGLE));
                rep.textures.emplace_back(bt.name, bt.source.generator.empty()
                                                       ? bt.source.file
                                                       : "generated: " + bt.source.generator);
            }
            if (k == 0 && fg == nullptr) {
                GLuint extraUnit = kFirstTextureUnit + static_cast<GLuint>(pg.textures.size());
                for (const auto& [name, texture] : hookTextures) {
                    if (const gpu::UniformInfo* u = program.uniform(name)) {
                        glBindTextureUnit(extraUnit, texture);
                        glBindSampler(extraUnit, 0);
                        glProgramUniform1i(prog, u->location, static_cast<GLint>(extraUnit));
                        ++extraUnit;
                        rep.textures.emplace_back(name, "rendered by class " + lp.def.className);
                    }
                }
            }
            if (fg != nullptr && k + 1 < stageCount) {
                // The output rule of this stage's value, as the step it would have been would have applied.
                const plan::FusedStage& fs = rs.fused[k];
                if (const gpu::UniformInfo* u = program.uniform(shader::stageLimitUniform(k))) {
                    glProgramUniform1f(prog, u->location, static_cast<float>(fs.outputLimit));
                }
                if (const gpu::UniformInfo* u = program.uniform(shader::stageDitherUniform(k))) {
                    glProgramUniform1f(prog, u->location, static_cast<float>(fs.ditherAmplitude));
                }
                if (const gpu::UniformInfo* u = program.uniform(shader::stageSaltUniform(k))) {
                    glProgramUniform1ui(prog, u->location, fs.ditherSalt);
                }
            }
        }
        setOutputRule(program, st, st.ditherSalt);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        if (observer_) {
            observer_(si, slot.texture.get(), st.width, st.height);
        }
    }
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    if (glGetError() == GL_OUT_OF_MEMORY) {
        diags.error("PPG004", chain_.location(), "out of GPU memory while rendering");
        return 0;
    }
    im.frameSlot = frameSlot;
    return plan_.outputStep < 0
               ? input
               : im.slots[static_cast<std::size_t>(frameSlot[static_cast<std::size_t>(plan_.outputStep)])]
                     .texture.get();
}

std::optional<image::Image> ChainInstance::run(GLuint input, const FrameTime& time, int outChannels,
                                               image::PixelType outType, image::Encoding outEncoding,
                                               Diagnostics& diags) {
    const GLuint result = render(input, time, diags);
    if (result == 0) {
        return std::nullopt;
    }
    gpu::FramebufferHandle temp;
    GLuint fbo = 0;
    if (plan_.outputStep < 0) {
        temp = gpu::createFramebuffer();
        glNamedFramebufferTexture(temp.get(), GL_COLOR_ATTACHMENT0, input, 0);
        fbo = temp.get();
    } else {
        fbo = impl_
                  ->slots[static_cast<std::size_t>(
                      impl_->frameSlot[static_cast<std::size_t>(plan_.outputStep)])]
                  .fbo.get();
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    image::Image out =
        gpu::readFramebuffer(plan_.outputWidth, plan_.outputHeight, outChannels, outType, outEncoding);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return out;
}

} // namespace ppfx::runtime
