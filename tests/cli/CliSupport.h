// Helpers of the ppfx end-to-end tests: running the built binary, writing small input images, reading outputs
// back, and asserting how a rejected command behaved.
#pragma once

#include "RunProcess.h"
#include "TestSupport.h"
#include "image/Image.h"

#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::test {

namespace fs = std::filesystem;

// The ppfx binary under test.
fs::path ppfxBinary();
// Runs ppfx with args; extraEnv entries are "NAME=VALUE".
ProcessResult runPpfx(const std::vector<std::string>& args, const std::vector<std::string>& extraEnv = {});
// The command line and both output streams, for failure messages.
std::string describe(const std::vector<std::string>& args, const ProcessResult& r);

// A shipped effect chain, effects/NAME.
fs::path effect(const std::string& name);

// The whole file as bytes; empty optional when it cannot be read.
std::optional<std::string> fileBytes(const fs::path& p);

// Every name in dir (not recursive), sorted.
std::vector<std::string> listDir(const fs::path& dir);

// The lines of a text, without their line breaks.
std::vector<std::string> textLines(const std::string& text);

// Builds an image from a function of (x, y, channel) and writes it with ppfx's own writer. Fails the test
// (ADD_FAILURE) and returns false when writing fails.
bool writeTestImage(const fs::path& path, int width, int height, int channels, image::PixelType type,
                    image::Encoding encoding, const std::function<float(int, int, int)>& value);

// Reads an image with ppfx's reader; nullopt (and a test failure) when that fails.
std::optional<image::Image> readTestImage(const fs::path& path);

// Writes a chain file with one pass per material reference.
fs::path writeChain(const fs::path& path, const std::string& textureFormat,
                    const std::vector<std::string>& materials);

// Asserts the outcome of a command ppfx must reject: exit code 1, "error[CODE]" in stderr, every string of
// mustContain in stderr (use it for "file:line:col"), no output file (nor a leftover temporary beside it),
// and the input file's bytes unchanged.
void expectRejected(const std::vector<std::string>& args, const std::string& code,
                    const std::vector<std::string>& mustContain, const fs::path& output,
                    const fs::path& input);

} // namespace ppfx::test
