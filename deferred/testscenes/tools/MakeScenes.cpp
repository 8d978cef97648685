// ppfx-make-scenes OUTDIR [NAME...]: writes the project's test scenes (all, or the named ones) as
// OUTDIR/NAME.gltf and prints each path; --list prints the names with their descriptions.
#include "testscenes/TestScenes.h"

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ppfx::deferred::testscenes::findTestScene;
using ppfx::deferred::testscenes::TestScene;
using ppfx::deferred::testscenes::testScenes;

constexpr const char* kUsage = "usage: ppfx-make-scenes OUTDIR [NAME...] | --list";

int usageError(const std::string& message) {
    std::cerr << "ppfx-make-scenes: " << message << " (" << kUsage << ")\n";
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::cout << kUsage << "\n";
        return 0;
    }
    if (args.size() == 1 && args[0] == "--list") {
        for (const TestScene& s : testScenes()) {
            std::cout << s.name << "\t" << s.description << "\n";
        }
        return 0;
    }
    if (args.empty()) {
        return usageError("missing OUTDIR");
    }
    for (const std::string& a : args) {
        if (a.starts_with("-")) {
            return usageError("unknown option '" + a + "'");
        }
    }
    // Every name is checked before anything is written, so a typo leaves the folder untouched.
    std::vector<TestScene> chosen;
    if (args.size() == 1) {
        chosen = testScenes();
    }
    for (std::size_t i = 1; i < args.size(); ++i) {
        std::optional<TestScene> s = findTestScene(args[i]);
        if (!s) {
            return usageError("no scene named '" + args[i] + "' (--list shows them)");
        }
        chosen.push_back(std::move(*s));
    }
    const fs::path outDir = args[0];
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec || !fs::is_directory(outDir)) {
        std::cerr << "ppfx-make-scenes: cannot create the folder '" << outDir.string() << "'"
                  << (ec ? ": " + ec.message() : std::string()) << "\n";
        return 1;
    }
    for (const TestScene& s : chosen) {
        const fs::path file = outDir / (s.name + ".gltf");
        std::string error;
        if (!s.write(file, error)) {
            std::cerr << "ppfx-make-scenes: " << error << "\n";
            return 1;
        }
        std::cout << file.string() << "\n";
    }
    return 0;
}
