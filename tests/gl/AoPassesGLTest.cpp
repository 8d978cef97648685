// The HBAO and HDAO passes on small in-memory scenes: an open plane stays unoccluded, an inner corner (floor
// and two walls) darkens along its creases and not away from them, every RT0.a value is finite and in [0,1]
// (the background 1) for FP16 and FP32 GBuffers, stiff parameters and a GBuffer full of NaN, Inf and
// off-disc normals, the NoBlur/NoNormals variants and orthographic cameras work, NumberOfDirections has an
// effect, and the plan's rules hold (ResolutionScale, one AO per run, target sizes).
#include "GlHarness.h"
#include "gpu/FrameTargets.h"
#include "gpu/SceneGpu.h"
#include "gpu/TextureReadback.h"
#include "renderer/Planner.h"
#include "renderer/SceneRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::test {
namespace {

using deferred::Scene;

constexpr int kWidth = 160;
constexpr int kHeight = 120;

// A quad p0, p0+u, p0+u+v, p0+v facing cross(u, v) (counter-clockwise seen from that side).
std::shared_ptr<deferred::MeshGeometry> quad(glm::vec3 p0, glm::vec3 u, glm::vec3 v) {
    auto g = std::make_shared<deferred::MeshGeometry>();
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    for (const glm::vec3& p : {p0, p0 + u, p0 + u + v, p0 + v}) {
        g->positions.insert(g->positions.end(), {p.x, p.y, p.z});
        g->normals.insert(g->normals.end(), {n.x, n.y, n.z});
        g->bounds.extend(p);
    }
    g->indices = {0, 1, 2, 0, 2, 3};
    return g;
}

deferred::SceneCamera lookingAt(glm::vec3 eye, glm::vec3 target, bool orthographic = false) {
    deferred::SceneCamera c;
    c.name = "test";
    c.yfov = glm::radians(45.0f);
    c.znear = 0.1f;
    c.zfar = 100.0f;
    if (orthographic) {
        c.type = deferred::ProjectionType::Orthographic;
        c.ymag = 2.0f;
        c.xmag = 2.0f * kWidth / kHeight;
    }
    c.world = glm::inverse(glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f)));
    return c;
}

Scene sceneOf(const std::vector<std::shared_ptr<deferred::MeshGeometry>>& quads,
              deferred::SceneCamera camera) {
    Scene::Parts parts;
    parts.source = "in-memory";
    for (std::size_t i = 0; i < quads.size(); ++i) {
        deferred::MeshInstance inst;
        inst.name = "quad" + std::to_string(i);
        inst.geometry = quads[i];
        inst.bounds = quads[i]->bounds;
        parts.instances.push_back(inst);
    }
    deferred::SceneMaterial m;
    m.name = "grey";
    m.metallic = 0.0f;
    m.diffuseColour = glm::vec3(0.8f);
    parts.materials.push_back(m);
    parts.cameras.push_back(std::move(camera));
    return Scene(std::move(parts));
}

// A ground plane from a standing eye, looking ahead and down: nothing occludes it.
Scene openPlane() {
    return sceneOf({quad({-10.0f, 0.0f, -10.0f}, {0.0f, 0.0f, 20.0f}, {20.0f, 0.0f, 0.0f})},
                   lookingAt({0.0f, 1.5f, 4.0f}, {0.0f, 0.0f, -2.0f}));
}

// Floor y = 0 and walls x = 0 and z = 0 over [0,3], seen from inside.
Scene innerCorner(bool orthographic = false) {
    return sceneOf({quad({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 3.0f}, {3.0f, 0.0f, 0.0f}),
                    quad({0.0f, 0.0f, 0.0f}, {0.0f, 3.0f, 0.0f}, {0.0f, 0.0f, 3.0f}),
                    quad({0.0f, 0.0f, 0.0f}, {3.0f, 0.0f, 0.0f}, {0.0f, 3.0f, 0.0f})},
                   lookingAt({3.2f, 2.4f, 3.2f}, {0.6f, 0.4f, 0.6f}, orthographic));
}

std::string rendererText(const std::string& pass, const std::string& flags, const std::string& params,
                         const char* precision = "FP16") {
    return std::string("<SceneRenderer Version=\"1\">\n  <General GBuffer=\"") + precision +
           "\"/>\n  <Pass Type=\"GBuffer\"/>\n  <Pass Type=\"" + pass + "\"" +
           (flags.empty() ? "" : " Flags=\"" + flags + "\"") + ">" + params + "</Pass>\n</SceneRenderer>\n";
}

std::optional<deferred::RendererDef> parse(const std::string& text) {
    Diagnostics diags;
    auto def = deferred::parseRendererText("ao-test.sr", text, format::SearchPaths::defaults(), diags);
    EXPECT_TRUE(def && !diags.hasErrors()) << formatDiagnostics(diags);
    return def;
}

struct AoFrame {
    image::Image rt0; // top-down
    image::Image rt1;
    deferred::CameraState camera;
    deferred::RenderPlan plan;
    double aoMilliseconds = 0.0;

    float ao(int x, int y) const { return rt0.sample(x, y, 3); }
    float depth(int x, int y) const { return rt1.sample(x, y, 2); }
    // The world position of a covered pixel, rebuilt from its linear depth as the passes do.
    glm::vec3 world(int x, int y) const {
        const glm::vec2 uv{(x + 0.5f) / rt1.width, (rt1.height - 1 - y + 0.5f) / rt1.height};
        const float z = depth(x, y);
        const glm::vec2 xy = (uv * 2.0f - 1.0f) * (camera.rayScale * z + camera.rayOffset);
        return glm::vec3(camera.inverseView * glm::vec4(xy, -z, 1.0f));
    }
};

std::optional<AoFrame> render(const Scene& scene, const std::string& text, int w = kWidth, int h = kHeight) {
    glContext();
    std::optional<deferred::RendererDef> def = parse(text);
    if (!def) {
        return std::nullopt;
    }
    Diagnostics diags;
    deferred::RenderRequest request;
    request.width = w;
    request.height = h;
    auto renderer = deferred::SceneRenderer::create(scene, *def, request, format::SearchPaths::defaults(),
                                                    deferred::builtinPasses(), false, diags);
    if (!renderer) {
        ADD_FAILURE() << formatDiagnostics(diags);
        return std::nullopt;
    }
    const float aspect = static_cast<float>(w) / static_cast<float>(h);
    AoFrame f;
    f.camera = deferred::CameraState::from(scene.cameras().front(), scene, aspect);
    renderer->renderFrame(f.camera, runtime::FrameTime{});
    f.rt0 = deferred::readTextureRgba(renderer->targets().rt(0), w, h);
    f.rt1 = deferred::readTextureRgba(renderer->targets().rt(1), w, h);
    f.plan = renderer->plan();
    for (const deferred::PassTiming& t : renderer->timings()) {
        if (t.type == "HBAO" || t.type == "HDAO") {
            f.aoMilliseconds = t.milliseconds;
        }
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return f;
}

// Every AO value finite and in [0,1]; the background exactly 1. Returns the number of covered pixels.
int expectValidAo(const AoFrame& f) {
    int covered = 0;
    int bad = 0;
    for (int y = 0; y < f.rt0.height; ++y) {
        for (int x = 0; x < f.rt0.width; ++x) {
            const float a = f.ao(x, y);
            const bool background = !(f.depth(x, y) > 0.0f);
            covered += background ? 0 : 1;
            const bool ok = std::isfinite(a) && a >= 0.0f && a <= 1.0f && (!background || a == 1.0f);
            if (!ok && ++bad <= 3) {
                ADD_FAILURE() << "AO " << a << " at " << x << "," << y << (background ? " (background)" : "");
            }
        }
    }
    EXPECT_EQ(bad, 0);
    return covered;
}

struct CornerStats {
    double nearMean = 0.0; // pixels within 0.08 of a crease (two planes)
    double farMean = 0.0;  // pixels more than 0.7 from every other plane
    int nearCount = 0;
    int farCount = 0;
};

CornerStats cornerStats(const AoFrame& f) {
    CornerStats s;
    double nearSum = 0.0;
    double farSum = 0.0;
    for (int y = 0; y < f.rt0.height; ++y) {
        for (int x = 0; x < f.rt0.width; ++x) {
            if (!(f.depth(x, y) > 0.0f)) {
                continue;
            }
            const glm::vec3 p = f.world(x, y);
            // The plane the pixel lies on is its smallest coordinate; the other two are its distances to
            // the other planes.
            float d[3] = {std::abs(p.x), std::abs(p.y), std::abs(p.z)};
            std::sort(d, d + 3);
            if (d[1] < 0.08f) {
                nearSum += f.ao(x, y);
                ++s.nearCount;
            } else if (d[1] > 0.7f) {
                farSum += f.ao(x, y);
                ++s.farCount;
            }
        }
    }
    s.nearMean = s.nearCount > 0 ? nearSum / s.nearCount : 1.0;
    s.farMean = s.farCount > 0 ? farSum / s.farCount : 0.0;
    return s;
}

double meanCoveredAo(const AoFrame& f) {
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < f.rt0.height; ++y) {
        for (int x = 0; x < f.rt0.width; ++x) {
            if (f.depth(x, y) > 0.0f) {
                sum += f.ao(x, y);
                ++n;
            }
        }
    }
    return n > 0 ? sum / n : 0.0;
}

struct AoCase {
    const char* pass;
    const char* precision;
};

class AoPassesTest : public ::testing::TestWithParam<AoCase> {};

TEST_P(AoPassesTest, OpenPlaneIsNearlyUnoccluded) {
    const AoCase c = GetParam();
    const Scene scene = openPlane();
    auto f = render(scene, rendererText(c.pass, "", "", c.precision));
    ASSERT_TRUE(f);
    const int covered = expectValidAo(*f);
    ASSERT_GT(covered, kWidth * kHeight / 4);
    ASSERT_LT(covered, kWidth * kHeight); // the background shows above the plane
    const double mean = meanCoveredAo(*f);
    std::printf("[ %s %s ] open plane: mean AO %.4f over %d pixels, AO pass %.3f ms\n", c.pass, c.precision,
                mean, covered, f->aoMilliseconds);
    EXPECT_GT(mean, 0.9);
}

TEST_P(AoPassesTest, InnerCornerDarkensAlongItsCreases) {
    const AoCase c = GetParam();
    const Scene scene = innerCorner();
    auto f = render(scene, rendererText(c.pass, "", "", c.precision));
    ASSERT_TRUE(f);
    expectValidAo(*f);
    const CornerStats s = cornerStats(*f);
    std::printf("[ %s %s ] corner: near creases %.4f (%d px), far from them %.4f (%d px)\n", c.pass,
                c.precision, s.nearMean, s.nearCount, s.farMean, s.farCount);
    ASSERT_GT(s.nearCount, 50);
    ASSERT_GT(s.farCount, 500);
    EXPECT_LT(s.nearMean, 0.8);
    EXPECT_GT(s.farMean, 0.9);
    EXPECT_LT(s.nearMean, s.farMean - 0.15);
}

INSTANTIATE_TEST_SUITE_P(AoPasses, AoPassesTest,
                         ::testing::Values(AoCase{"HBAO", "FP16"}, AoCase{"HBAO", "FP32"},
                                           AoCase{"HDAO", "FP16"}, AoCase{"HDAO", "FP32"}),
                         [](const auto& info) {
                             return std::string(info.param.pass) + "_" + info.param.precision;
                         });

struct VariantCase {
    const char* pass;
    const char* flags;
};

class AoPassesVariantTest : public ::testing::TestWithParam<VariantCase> {};

TEST_P(AoPassesVariantTest, RunsAndStillFindsTheCorner) {
    const VariantCase c = GetParam();
    const Scene scene = innerCorner();
    auto f = render(scene, rendererText(c.pass, c.flags, ""));
    ASSERT_TRUE(f);
    const deferred::PassPlan* p = f->plan.find(c.pass);
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(p->runs);
    const bool blur = std::string(c.flags).find("NoBlur") == std::string::npos;
    EXPECT_EQ(p->targets.size() - (std::string(c.pass) == "HBAO" ? 1u : 0u), blur ? 2u : 0u);
    expectValidAo(*f);
    const CornerStats s = cornerStats(*f);
    std::printf("[ %s %s ] corner: near %.4f far %.4f\n", c.pass, c.flags, s.nearMean, s.farMean);
    EXPECT_LT(s.nearMean, s.farMean - 0.1);
    EXPECT_GT(s.farMean, 0.85);
}

INSTANTIATE_TEST_SUITE_P(AoPasses, AoPassesVariantTest,
                         ::testing::Values(VariantCase{"HBAO", "NoBlur"}, VariantCase{"HBAO", "NoNormals"},
                                           VariantCase{"HBAO", "NoBlur|NoNormals"},
                                           VariantCase{"HDAO", "NoBlur"}, VariantCase{"HDAO", "NoNormals"},
                                           VariantCase{"HDAO", "NoBlur|NoNormals"}),
                         [](const auto& info) {
                             std::string n = std::string(info.param.pass) + "_" + info.param.flags;
                             std::replace(n.begin(), n.end(), '|', '_');
                             return n;
                         });

TEST(AoPasses, OrthographicCameraFindsTheCorner) {
    for (const char* pass : {"HBAO", "HDAO"}) {
        const Scene scene = innerCorner(true);
        auto f = render(scene, rendererText(pass, "", ""));
        ASSERT_TRUE(f);
        expectValidAo(*f);
        const CornerStats s = cornerStats(*f);
        std::printf("[ %s orthographic ] corner: near %.4f far %.4f\n", pass, s.nearMean, s.farMean);
        EXPECT_LT(s.nearMean, s.farMean - 0.1) << pass;
    }
}

TEST(AoPasses, NumberOfDirectionsHasAnEffect) {
    // The original's attribute did nothing; here one direction and eight give different images.
    const Scene scene = innerCorner();
    auto one =
        render(scene, rendererText("HBAO", "NoBlur", "<Integer Name=\"NumberOfDirections\">1</Integer>"));
    auto eight =
        render(scene, rendererText("HBAO", "NoBlur", "<Integer Name=\"NumberOfDirections\">8</Integer>"));
    ASSERT_TRUE(one && eight);
    expectValidAo(*one);
    double difference = 0.0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            difference += std::abs(one->ao(x, y) - eight->ao(x, y));
        }
    }
    EXPECT_GT(difference, 10.0);
}

TEST(AoPasses, StiffParametersStayFiniteAndInRange) {
    const Scene scene = innerCorner();
    const char* hbao[] = {
        "<Float Name=\"AngleBias\">90</Float><Float Name=\"SceneScale\">0</Float>",
        "<Float Name=\"Attenuation\">10</Float><Float Name=\"BlurRadius\">0</Float>"
        "<Float Name=\"BlurSharpness\">0</Float>",
        "<Integer Name=\"NumberOfSteps\">0</Integer><Float Name=\"Contrast\">-3</Float>",
        "<Float Name=\"AORadius\">100</Float><Float Name=\"Contrast\">50</Float>"
        "<Float Name=\"ResolutionScale\">3</Float><Float Name=\"BlurRadius\">-4</Float>",
        "<Float Name=\"ResolutionScale\">0.001</Float><Float2 Name=\"RandomUVScale\">0 0</Float2>"};
    for (const char* params : hbao) {
        auto f = render(scene, rendererText("HBAO", "", params));
        ASSERT_TRUE(f) << params;
        expectValidAo(*f);
    }
    const char* hdao[] = {
        "<Integer Name=\"NumberOfRingGathers\">50</Integer><Integer Name=\"NumberOfRings\">0</Integer>",
        ("<Float Name=\"AORejectRadius\">1e20</Float><Float Name=\"AOAcceptRadius\">-1e20</Float>"
         "<Float Name=\"AcceptAngle\">-2</Float><Float Name=\"Contrast\">100</Float>"),
        "<Float Name=\"NormalScale\">1e30</Float><Float Name=\"SceneScale\">0</Float>"};
    for (const char* params : hdao) {
        auto f = render(scene, rendererText("HDAO", "", params));
        ASSERT_TRUE(f) << params;
        expectValidAo(*f);
    }
}

// Runs one AO pass alone on targets whose RT1 holds every kind of bad value next to plausible surfaces:
// depths 0, negative, NaN, +-Inf, denormal-small, the far plane, the FP16 maximum, 1e30; normal encodings
// off the disc, NaN, Inf, the cleared (0,0). RT0 starts at (0.25, 0.25, 0.25, -7) so a pixel the pass did not
// write, or a colour channel it touched, shows.
std::optional<image::Image> aoOnGarbage(const char* pass, const char* flags, const char* precision) {
    glContext();
    std::optional<deferred::RendererDef> def = parse(rendererText(pass, flags, "", precision));
    if (!def) {
        return std::nullopt;
    }
    const Scene scene = openPlane();
    const deferred::PassRegistry passes = deferred::builtinPasses();
    deferred::RenderRequest request;
    request.width = kWidth;
    request.height = kHeight;
    const deferred::RenderPlan plan = deferred::planRender(scene, *def, request, passes);
    const deferred::PassPlan* pp = plan.find(pass);
    if (pp == nullptr || !pp->runs) {
        ADD_FAILURE() << pass << " does not run";
        return std::nullopt;
    }
    deferred::ShaderCache shaders(format::SearchPaths::defaults());
    Diagnostics diags;
    deferred::PassSetup setup{scene, plan, *pp, *pp->def, shaders, diags};
    std::unique_ptr<deferred::DeferredPass> ao = passes.find(pass)->create(setup);
    if (!ao) {
        ADD_FAILURE() << formatDiagnostics(diags);
        return std::nullopt;
    }
    deferred::FrameTargets targets(kWidth, kHeight, plan.precision, plan.gbufferTargets);
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float depths[] = {0.0f, -1.0f, nan, inf, -inf, 1e-30f, 1e-4f, 99.99f, 100.0f, 65504.0f, 1e30f};
    const glm::vec2 encodings[] = {{0.0f, 0.0f},  {1.0f, 1.0f},     {nan, 0.5f}, {inf, -inf},
                                   {-3.0f, 7.0f}, {0.5f, 0.99999f}, {0.5f, 0.5f}};
    std::vector<float> rt1(static_cast<std::size_t>(kWidth * kHeight * 4));
    std::uint32_t h = 12345u;
    auto next = [&h] {
        h = h * 1664525u + 1013904223u;
        return h >> 8;
    };
    for (std::size_t i = 0; i < rt1.size(); i += 4) {
        const bool plausible = next() % 2 == 0;
        const glm::vec2 enc = plausible
                                  ? glm::vec2(0.3f + (next() % 1000) * 4e-4f, 0.3f + (next() % 1000) * 4e-4f)
                                  : encodings[next() % std::size(encodings)];
        const float z = plausible ? 1.0f + (next() % 1000) * 4e-3f : depths[next() % std::size(depths)];
        rt1[i + 0] = enc.x;
        rt1[i + 1] = enc.y;
        rt1[i + 2] = z;
        rt1[i + 3] = 1.0f;
    }
    glTextureSubImage2D(targets.rt(1), 0, 0, 0, kWidth, kHeight, GL_RGBA, GL_FLOAT, rt1.data());
    const float marker[4] = {0.25f, 0.25f, 0.25f, -7.0f}; // exact in FP16
    glClearTexImage(targets.rt(0), 0, GL_RGBA, GL_FLOAT, marker);
    const deferred::SceneGpu gpu(scene, true);
    const deferred::CameraState camera =
        deferred::CameraState::from(scene.cameras().front(), scene, static_cast<float>(kWidth) / kHeight);
    const runtime::FrameTime time;
    gpu::VertexArrayHandle vao = gpu::createVertexArray();
    deferred::FrameState frame{scene, gpu, camera, targets, time, vao.get(), true};
    ao->render(frame);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    image::Image rt0 = deferred::readTextureRgba(targets.rt(0), kWidth, kHeight);
    // The background (depth exactly 0) must read 1.
    const image::Image depth = deferred::readTextureRgba(targets.rt(1), kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            if (depth.sample(x, y, 2) == 0.0f && rt0.sample(x, y, 3) != 1.0f) {
                ADD_FAILURE() << "background AO " << rt0.sample(x, y, 3) << " at " << x << "," << y;
                return rt0;
            }
        }
    }
    return rt0;
}

TEST(AoPasses, GarbageInTheGBufferGivesFiniteAoInRange) {
    for (const char* pass : {"HBAO", "HDAO"}) {
        for (const char* flags : {"", "NoBlur", "NoNormals", "NoBlur|NoNormals"}) {
            for (const char* precision : {"FP16", "FP32"}) {
                SCOPED_TRACE(std::string(pass) + " " + flags + " " + precision);
                std::optional<image::Image> rt0 = aoOnGarbage(pass, flags, precision);
                ASSERT_TRUE(rt0);
                int bad = 0;
                for (int y = 0; y < kHeight; ++y) {
                    for (int x = 0; x < kWidth; ++x) {
                        const float a = rt0->sample(x, y, 3);
                        const bool ok = std::isfinite(a) && a >= 0.0f && a <= 1.0f &&
                                        rt0->sample(x, y, 0) == 0.25f && rt0->sample(x, y, 1) == 0.25f &&
                                        rt0->sample(x, y, 2) == 0.25f;
                        if (!ok && ++bad <= 3) {
                            ADD_FAILURE()
                                << "RT0 (" << rt0->sample(x, y, 0) << ", " << rt0->sample(x, y, 1) << ", "
                                << rt0->sample(x, y, 2) << ", " << a << ") at " << x << "," << y;
                        }
                    }
                }
                EXPECT_EQ(bad, 0);
            }
        }
    }
}

TEST(AoPasses, PlanSkipsWithoutResolutionAndSizesTheTargets) {
    const Scene scene = openPlane();
    const deferred::PassRegistry passes = deferred::builtinPasses();
    deferred::RenderRequest request;
    request.width = kWidth;
    request.height = kHeight;
    for (const char* pass : {"HBAO", "HDAO"}) {
        auto def = parse(rendererText(pass, "", "<Float Name=\"ResolutionScale\">0</Float>"));
        ASSERT_TRUE(def);
        const deferred::RenderPlan plan = deferred::planRender(scene, *def, request, passes);
        const deferred::PassPlan* p = plan.find(pass);
        ASSERT_NE(p, nullptr);
        EXPECT_FALSE(p->runs) << pass;
        EXPECT_EQ(p->reason, "ResolutionScale <= 0");
    }
    {
        auto def = parse(rendererText("HBAO", "", ""));
        ASSERT_TRUE(def);
        const deferred::RenderPlan plan = deferred::planRender(scene, *def, request, passes);
        const deferred::PassPlan* p = plan.find("HBAO");
        ASSERT_TRUE(p != nullptr && p->runs);
        EXPECT_EQ(p->gbufferReads, unsigned{deferred::kReadRT0 | deferred::kReadRT1});
        ASSERT_EQ(p->targets.size(), 3u);
        EXPECT_EQ(p->targets[0].width, kWidth / 2);
        EXPECT_EQ(p->targets[0].height, kHeight / 2);
        EXPECT_EQ(p->targets[0].format, "R8");
        EXPECT_EQ(p->targets[1].width, kWidth);
        EXPECT_EQ(p->targets[1].height, kHeight);
        EXPECT_EQ(p->variants.front(), "HBAO.frag: NORMALS BLUR");
    }
    {
        auto def = parse(rendererText("HDAO", "NoNormals", "<Float Name=\"ResolutionScale\">0.3</Float>"));
        ASSERT_TRUE(def);
        const deferred::RenderPlan plan = deferred::planRender(scene, *def, request, passes);
        const deferred::PassPlan* p = plan.find("HDAO");
        ASSERT_TRUE(p != nullptr && p->runs);
        ASSERT_EQ(p->targets.size(), 2u);
        EXPECT_EQ(p->targets[0].width, 48); // floor(160 * 0.3)
        EXPECT_EQ(p->targets[0].height, 36);
        EXPECT_EQ(p->variants.front(), "HDAO.frag: BLUR");
    }
    {
        // Both enabled cannot come from a file (PPD027); made by hand, HDAO gives way to HBAO.
        deferred::RendererDef def = deferred::defaultRenderer();
        for (deferred::RendererPassDef& p : def.passes) {
            if (p.type->name == "HDAO") {
                p.enabled = true;
            }
        }
        const deferred::RenderPlan plan = deferred::planRender(scene, def, request, passes);
        EXPECT_TRUE(plan.runs("HBAO"));
        EXPECT_FALSE(plan.runs("HDAO"));
        EXPECT_EQ(plan.find("HDAO")->reason, "HBAO runs: one ambient occlusion per run");
    }
}

} // namespace
} // namespace ppfx::test
