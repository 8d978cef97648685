// Real glTF models made by others through the whole default renderer: the Khronos samples of Debian's
// assimp-testmodels (installed by cmake/setup-deps.sh) and the light scenes of ../shared/data. A model loads
// and renders with every pixel of the HDR and final images finite, or it is refused with an error diagnostic
// (some samples are broken on purpose); nothing crashes.
#include "DeferredHarness.h"
#include "GlHarness.h"
#include "TestSupport.h"
#include "gpu/TextureReadback.h"
#include "scene/SceneLoader.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace ppfx::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> modelsUnder(const fs::path& root) {
    std::vector<fs::path> out;
    if (!fs::exists(root)) {
        return out;
    }
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb")) {
            out.push_back(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

struct Outcome {
    int rendered = 0;
    int refused = 0;
};

Outcome renderAll(const std::vector<fs::path>& models) {
    Outcome o;
    for (const fs::path& m : models) {
        SCOPED_TRACE(m.string());
        Diagnostics diags;
        std::optional<deferred::Scene> scene = deferred::loadScene(m.string(), diags);
        if (!scene) {
            EXPECT_TRUE(diags.hasErrors()) << "refused without an error";
            ++o.refused;
            continue;
        }
        deferred::RenderRequest request;
        request.width = 96;
        request.height = 54;
        Diagnostics rd;
        std::unique_ptr<deferred::SceneRenderer> r = deferred::SceneRenderer::create(
            *scene, deferred::defaultRenderer(), request, searchPaths(), deferred::builtinPasses(), true, rd);
        std::optional<deferred::SceneCamera> cam = deferred::chooseCamera(*scene, -1, 96.0f / 54.0f, rd);
        if (!r || !cam) {
            ADD_FAILURE() << "valid scene not rendered: " << formatDiagnostics(rd);
            continue;
        }
        r->renderFrame(deferred::CameraState::from(*cam, *scene, 96.0f / 54.0f), runtime::FrameTime{});
        const reference::RefImage hdr =
            reference::fromImage(deferred::readTextureRgba(r->hdrImage()->texture.get(), 96, 54));
        const reference::RefImage out =
            reference::fromImage(deferred::readTextureRgba(r->image().texture.get(), 96, 54));
        EXPECT_TRUE(allFinite(hdr));
        EXPECT_TRUE(allFinite(out));
        ++o.rendered;
    }
    return o;
}

TEST(DeferredModels, KhronosSamplesRenderOrAreRefusedCleanly) {
    const fs::path root = "/usr/share/assimp/models/glTF2";
    const std::vector<fs::path> models = modelsUnder(root);
    if (models.empty()) {
        GTEST_SKIP() << root
                     << " is absent (Debian package assimp-testmodels; cmake/setup-deps.sh installs it)";
    }
    glContext();
    const Outcome o = renderAll(models);
    std::printf("[  error   ] Khronos samples: %d rendered, %d refused with diagnostics, of %zu\n",
                o.rendered, o.refused, models.size());
    EXPECT_GE(o.rendered, 10) << "most samples are valid glTF";
}

TEST(DeferredModels, TheSharedLightScenesRender) {
    const std::vector<fs::path> models = modelsUnder(sharedDataDir() / "gltf/lights");
    if (models.empty()) {
        GTEST_SKIP() << sharedDataDir() / "gltf/lights"
                     << " is absent";
    }
    glContext();
    const Outcome o = renderAll(models);
    EXPECT_EQ(o.rendered, static_cast<int>(models.size()));
}

} // namespace
} // namespace ppfx::test
