// The ppfx subcommands. Each registers its options on a CLI11 subcommand and returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace ppfx::cli {

// Exit codes (docs/cli.md): 0 success, 1 errors in the inputs (diagnostics printed), 2 command-line usage,
// 3 no usable GPU context, 4 a batch that wrote some outputs and not others.
inline constexpr int kExitOk = 0;
inline constexpr int kExitErrors = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitNoGpu = 3;
inline constexpr int kExitPartial = 4; // a batch wrote some outputs, and some inputs failed

struct CommonOptions {
    std::vector<std::string> dataDirs; // --data-dir (repeatable): extra roots with materials/ and shaders/
    std::string egl = "auto";          // --egl auto|surfaceless|device
    std::size_t maxGpuMemory = 0; // --max-gpu-memory in bytes; 0: the context's budget (gpu::memoryBudget)
};

void addCommonOptions(CLI::App& cmd, CommonOptions& o);

struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

Command addCheckCommand(CLI::App& root, CommonOptions& common);
Command addApplyCommand(CLI::App& root, CommonOptions& common);
Command addExplainCommand(CLI::App& root, CommonOptions& common);
Command addRenderCommand(CLI::App& root, CommonOptions& common);
Command addAccuracyCommand(CLI::App& root, CommonOptions& common);

} // namespace ppfx::cli
