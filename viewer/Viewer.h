// ppfx-view: a GLFW window showing an image through .pp chains, on the same engine path as `ppfx apply`
// (ChainSession), with hot reload, parameter widgets, a before/after split, zoom and pan, a pixel probe, time
// controls, and a scripted mode for tests (Script.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ppfx::viewer {

struct ViewerOptions {
    std::vector<std::string> chains;
    std::string input;
    std::vector<std::string> sets;
    std::vector<std::string> dataDirs;
    std::string screenshot; // write frame (frames - 1) and exit
    int frames = 1;
    double fps = 25.0;
    std::uint64_t seed = 0;
    std::string script;
    int windowWidth = 1280;
    int windowHeight = 800;
    // Scenes (a .gltf or .glb input): the scene-renderer file (empty: built in) and the image size.
    std::string sr;
    int sceneWidth = 1280;
    int sceneHeight = 720;
};

// The process exit code (0 ok, 1 input errors, 3 no window/GL).
int runViewer(const ViewerOptions& options);

} // namespace ppfx::viewer
