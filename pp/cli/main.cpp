// ppfx: apply post-process chains to image files, check and explain chains.
#include "base/LeakCheck.h"
#include "cli/Commands.h"

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"ppfx: a post-process chain engine (.pp chains of .mat materials on OpenGL)", "ppfx"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "ppfx 0.1.0");
    ppfx::cli::CommonOptions common;
    std::vector<ppfx::cli::Command> commands = {
        ppfx::cli::addCheckCommand(app, common),    ppfx::cli::addApplyCommand(app, common),
        ppfx::cli::addExplainCommand(app, common),  ppfx::cli::addRenderCommand(app, common),
        ppfx::cli::addAccuracyCommand(app, common),
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : ppfx::cli::kExitUsage;
    }
    for (const ppfx::cli::Command& c : commands) {
        if (c.app->parsed()) {
            const int rc = c.run();
            ppfx::checkLeaksBeforeExit();
            return rc;
        }
    }
    return ppfx::cli::kExitUsage;
}
