// ppfx-view IMAGE CHAIN.pp [CHAIN.pp ...]: the viewer (docs/viewer.md).
#include "base/LeakCheck.h"
#include "cli/SizeOption.h"
#include "viewer/Viewer.h"

#include <CLI/CLI.hpp>
#include <cstdio>

int main(int argc, char** argv) {
    CLI::App app{"ppfx-view: look at an image through .pp chains, live", "ppfx-view"};
    ppfx::viewer::ViewerOptions o;
    app.add_option("input", o.input, "image (PNG, JPEG, EXR, HDR, TIFF) or glTF scene (.gltf, .glb)")
        ->required();
    app.add_option("chains", o.chains, "chain files, applied one after another");
    app.add_option("--set", o.sets, "override a parameter, as in ppfx apply");
    app.add_option("--data-dir", o.dataDirs,
                   "extra data folder holding materials/ and shaders/, searched before the built-in ones");
    app.add_option("--screenshot", o.screenshot,
                   "write the chain's output (as ppfx apply --frame FRAMES-1) and exit");
    app.add_option("--frames", o.frames, "frames to render before the screenshot (default 1)")
        ->check(CLI::PositiveNumber);
    app.add_option("--fps", o.fps, "frames per second of the clock (default 25)")->check(CLI::PositiveNumber);
    app.add_option("--seed", o.seed, "seed of procedural textures (default 0)");
    app.add_option(
        "--script", o.script,
        "run a script of commands (docs/viewer.md: screenshot, set, edit, save, layout, ...) and exit");
    app.add_option("--window", o.windowWidth,
                   "window width in screen pixels (default 1280; the height is 800)")
        ->check(CLI::PositiveNumber);
    app.add_option("--sr", o.sr, "scene-renderer file for a glTF input (default: the built-in one)");
    std::string size;
    app.add_option("--size", size, "image size of a glTF input, WIDTHxHEIGHT (default 1280x720)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    if (!size.empty()) {
        // The one --size rule of every ppfx program (PPR008, the same words, exit 1).
        ppfx::Diagnostics diags;
        const std::optional<ppfx::cli::ImageSize> s = ppfx::cli::readSizeOption(size, diags);
        if (!s) {
            std::fprintf(stderr, "%s", ppfx::formatDiagnostics(diags).c_str());
            return 1;
        }
        o.sceneWidth = s->width;
        o.sceneHeight = s->height;
    }
    const int rc = ppfx::viewer::runViewer(o);
    ppfx::checkLeaksBeforeExit();
    return rc;
}
