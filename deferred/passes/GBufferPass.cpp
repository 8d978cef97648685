// GBuffer: every mesh instance into RT0..RT3 and the depth/stencil (reference §4.2), grouped by shader
// variant so each program is bound once. Two-sided materials are drawn twice: front faces as they are, then
// back faces with the normal flipped. Stencil: cleared to 1, geometry writes 0 (the "pixel has content"
// protocol Ambient tests), unless NoStencil.
#include "gpu/Uniforms.h"
#include "passes/PassRegistry.h"

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>
#include <set>

namespace ppfx::deferred {

namespace {

constexpr const char* kVertex = "deferred/GBuffer.vert";
constexpr const char* kFragment = "deferred/GBuffer.frag";

GBufferVariant variantOf(const Scene& scene, const MeshInstance& inst, const RendererPassDef& def) {
    const SceneMaterial& m = scene.materials().at(static_cast<std::size_t>(inst.material));
    const MeshGeometry& g = *inst.geometry;
    const bool uv = g.uv0.size() == g.vertexCount() * 2;
    const bool tangents = g.tangents.size() == g.vertexCount() * 4;
    return gbufferVariant(m, def, scene.environment().has_value(), uv, tangents);
}

void plan(const PlanContext& ctx, PassPlan& p) {
    std::set<GBufferVariant> variants;
    for (const MeshInstance& inst : ctx.scene.instances()) {
        variants.insert(variantOf(ctx.scene, inst, ctx.def));
    }
    for (const GBufferVariant& v : variants) {
        p.variants.push_back(v.name());
    }
}

class GBufferPass final : public DeferredPass {
public:
    struct Draw {
        const MeshInstance* instance;
        const gpu::Program* program;
    };

    GBufferPass(std::vector<Draw> draws, bool stencil) : draws_(std::move(draws)), stencil_(stencil) {}

    void render(FrameState& f) override {
        glBindFramebuffer(GL_FRAMEBUFFER, f.targets.gbufferFbo());
        glViewport(0, 0, f.targets.width(), f.targets.height());
        glDisable(GL_BLEND);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glStencilMask(0xFF);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClearDepth(1.0);
        glClearStencil(1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        if (stencil_) {
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_ALWAYS, 0, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        } else {
            glDisable(GL_STENCIL_TEST);
        }
        glEnable(GL_CULL_FACE);
        glVertexAttrib4f(2, 0.0f, 0.0f, 0.0f, 1.0f); // uv of meshes without TEXCOORD_0
        glVertexAttrib4f(3, 1.0f, 0.0f, 0.0f, 1.0f); // tangent of meshes without tangents
        const gpu::Program* bound = nullptr;
        for (const Draw& d : draws_) {
            if (d.program != bound) {
                glUseProgram(d.program->get());
                bound = d.program;
            }
            draw(f, d);
        }
        glDisable(GL_CULL_FACE);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_STENCIL_TEST);
        glFrontFace(GL_CCW);
    }

private:
    void draw(const FrameState& f, const Draw& d) const {
        const MeshInstance& inst = *d.instance;
        const SceneMaterial& m = f.scene.materials().at(static_cast<std::size_t>(inst.material));
        const gpu::Program& p = *d.program;
        const glm::mat4 worldView = f.camera.view * inst.world;
        setUniform(p, "uWorldView", worldView);
        setUniform(p, "uProjection", f.camera.projection);
        setUniform(p, "uNormalMatrix", glm::inverseTranspose(glm::mat3(worldView)));
        setUniform(p, "uInverseView", f.camera.inverseView);
        setUniform(p, "uBaseColour", m.baseColour);
        setUniform(p, "uMetallic", m.metallic);
        setUniform(p, "uRoughness", m.roughness);
        setUniform(p, "uEmissive", m.emissiveColour);
        setUniform(p, "uAlphaCutoff", m.alphaCutoff);
        setUniform(p, "uGlow", m.glow);
        setUniform(p, "uParallaxScale", m.parallaxScale);
        setUniform(p, "uNormalMapScale", m.normalMap.scale);
        setUniform(p, "uOcclusionStrength", m.occlusionMap.scale);
        setUniform(p, "uIndexOfRefraction", m.indexOfRefraction);
        setUniform(p, "uFresnelPower", m.fresnelReflectionPower);
        int unit = 0;
        auto bind = [&](const char* name, const TextureSlot& slot) {
            if (slot.present()) {
                bindTexture(p, name, unit++, f.gpu.texture(slot));
            }
        };
        bind("uDiffuseMap", m.diffuseMap);
        bind("uMetallicRoughnessMap", m.metallicRoughnessMap);
        bind("uNormalMap", m.normalMap);
        bind("uHeightMap", m.heightMap);
        bind("uOcclusionMap", m.occlusionMap);
        bind("uEmissiveMap", m.emissiveMap);
        bind("uLightMap", m.lightMap);
        bind("uGlowMap", m.glowMap);
        bind("uReflectionMap", m.reflectionMap);
        if (f.gpu.environmentCube() != 0) {
            bindTexture(p, "uEnvironmentCube", unit++, f.gpu.environmentCube());
        }
        const GeometryGpu& g = f.gpu.geometry(inst);
        glBindVertexArray(g.vao.get());
        // A mirroring transform turns the winding around; the faces that face the camera stay the front.
        const bool mirrored = glm::determinant(glm::mat3(inst.world)) < 0.0f;
        glFrontFace(mirrored ? GL_CW : GL_CCW);
        glCullFace(GL_BACK);
        setUniform(p, "uNormalScale", 1.0f);
        glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
        if (m.doubleSided) {
            glCullFace(GL_FRONT);
            setUniform(p, "uNormalScale", -1.0f);
            glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
            glCullFace(GL_BACK);
        }
    }

    std::vector<Draw> draws_;
    bool stencil_;
};

std::unique_ptr<DeferredPass> create(PassSetup& s) {
    std::vector<GBufferPass::Draw> draws;
    std::vector<std::pair<GBufferVariant, const MeshInstance*>> order;
    for (const MeshInstance& inst : s.scene.instances()) {
        order.emplace_back(variantOf(s.scene, inst, s.def), &inst);
    }
    // Grouped by variant, then by material, so programs and textures change as rarely as possible.
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
        if (a.first < b.first || b.first < a.first) {
            return a.first < b.first;
        }
        return a.second->material < b.second->material;
    });
    for (const auto& [variant, inst] : order) {
        const gpu::Program* p = s.shaders.get(kVertex, kFragment, variant.defines, s.diags);
        if (p == nullptr) {
            return nullptr;
        }
        draws.push_back({inst, p});
    }
    return std::make_unique<GBufferPass>(std::move(draws), !s.def.hasFlag("NoStencil"));
}

} // namespace

void registerGBufferPass(PassRegistry& r) {
    r.add({"GBuffer", plan, create});
}

} // namespace ppfx::deferred
