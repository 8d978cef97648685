#include "DeferredHarness.h"

#include "GlHarness.h"
#include "gpu/TextureReadback.h"
#include "scene/PbrMapping.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace ppfx::test {

namespace {

void pushVertex(deferred::MeshGeometry& g, const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv,
                const glm::vec4& t) {
    g.positions.insert(g.positions.end(), {p.x, p.y, p.z});
    g.normals.insert(g.normals.end(), {n.x, n.y, n.z});
    g.uv0.insert(g.uv0.end(), {uv.x, uv.y});
    g.tangents.insert(g.tangents.end(), {t.x, t.y, t.z, t.w});
    g.bounds.extend(p);
}

reference::RefImage toRef(const image::Image& rgba) {
    return reference::fromImage(rgba);
}

} // namespace

std::shared_ptr<deferred::MeshGeometry> quadGeometry(const glm::vec3& centre, const glm::vec3& u,
                                                     const glm::vec3& v) {
    auto g = std::make_shared<deferred::MeshGeometry>();
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    const glm::vec4 t(glm::normalize(u), 1.0f);
    pushVertex(*g, centre - u - v, n, {0, 1}, t);
    pushVertex(*g, centre + u - v, n, {1, 1}, t);
    pushVertex(*g, centre + u + v, n, {1, 0}, t);
    pushVertex(*g, centre - u + v, n, {0, 0}, t);
    g->indices = {0, 1, 2, 0, 2, 3};
    return g;
}

std::shared_ptr<deferred::MeshGeometry> sphereGeometry(float r, int rings, int segments) {
    auto g = std::make_shared<deferred::MeshGeometry>();
    const float pi = 3.14159265358979f;
    for (int i = 0; i <= rings; ++i) {
        const float theta = pi * static_cast<float>(i) / static_cast<float>(rings);
        for (int j = 0; j <= segments; ++j) {
            const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                              -std::sin(theta) * std::sin(phi));
            const glm::vec4 t(-std::sin(phi), 0.0f, -std::cos(phi), 1.0f);
            pushVertex(*g, n * r, n,
                       {static_cast<float>(j) / static_cast<float>(segments),
                        static_cast<float>(i) / static_cast<float>(rings)},
                       t);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
            const std::uint32_t b = a + row;
            g->indices.insert(g->indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    return g;
}

deferred::MeshInstance instanceOf(std::shared_ptr<deferred::MeshGeometry> g, int material,
                                  const glm::mat4& world) {
    deferred::MeshInstance inst;
    inst.name = "test";
    inst.bounds = g->bounds.transformed(world);
    inst.geometry = std::move(g);
    inst.material = material;
    inst.world = world;
    return inst;
}

deferred::SceneMaterial pbrMaterial(const glm::vec3& base, float metallic, float roughness) {
    deferred::SceneMaterial m;
    m.name = "test";
    m.baseColour = glm::vec4(base, 1.0f);
    m.metallic = metallic;
    m.roughness = roughness;
    m.diffuseColour = deferred::diffuseFromPbr(base, metallic);
    m.specularColour = deferred::specularFromPbr(base, metallic);
    m.specularExponent = deferred::specularExponentFromRoughness(roughness);
    return m;
}

deferred::SceneCamera orthoCameraDown(const glm::vec3& position, float mag, float znear, float zfar) {
    deferred::SceneCamera c;
    c.name = "ortho";
    c.type = deferred::ProjectionType::Orthographic;
    c.xmag = mag;
    c.ymag = mag;
    c.znear = znear;
    c.zfar = zfar;
    c.world = glm::translate(glm::mat4(1.0f), position);
    return c;
}

std::string srText(const std::string& passes, const std::string& precision) {
    return "<SceneRenderer Version=\"1\"><General GBuffer=\"" + precision + "\"/>" + passes +
           "</SceneRenderer>";
}

std::optional<DeferredRun> renderScene(const deferred::Scene& scene, const std::string& text, int w, int h,
                                       const deferred::SceneCamera& camera, int frames, double fps,
                                       const std::vector<std::string>& aovs) {
    glContext();
    Diagnostics diags;
    std::optional<deferred::RendererDef> def =
        deferred::parseRendererText("test.sr", text, searchPaths(), diags);
    if (!def) {
        ADD_FAILURE() << formatDiagnostics(diags);
        return std::nullopt;
    }
    deferred::RenderRequest request;
    request.width = w;
    request.height = h;
    request.aovs = aovs;
    DeferredRun run;
    run.renderer = deferred::SceneRenderer::create(scene, std::move(*def), request, searchPaths(),
                                                   deferred::builtinPasses(), false, diags);
    run.diagnostics = formatDiagnostics(diags);
    if (!run.renderer) {
        ADD_FAILURE() << run.diagnostics;
        return std::nullopt;
    }
    run.camera = deferred::CameraState::from(camera, scene, static_cast<float>(w) / static_cast<float>(h));
    for (int f = 0; f < frames; ++f) {
        runtime::FrameTime t;
        t.frame = f;
        t.dt = 1.0 / fps;
        t.time = f / fps;
        run.renderer->renderFrame(run.camera, t);
    }
    image::Image img = deferred::readTextureRgba(run.renderer->image().texture.get(), w, h);
    run.image = toRef(img);
    return run;
}

reference::RefImage readGBuffer(const deferred::SceneRenderer& r, int target) {
    const deferred::FrameTargets& t = r.targets();
    return toRef(deferred::readTextureRgba(t.rt(target), t.width(), t.height()));
}

} // namespace ppfx::test
