#include "CliSupport.h"

#include "base/Diagnostic.h"
#include "image/ImageFile.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

namespace ppfx::test {

fs::path ppfxBinary() {
    return PPFX_BINARY;
}

ProcessResult runPpfx(const std::vector<std::string>& args, const std::vector<std::string>& extraEnv) {
    ProcessOptions o;
    o.extraEnvironment = extraEnv;
    o.timeoutSeconds = 300.0;
    ProcessResult r = runProcess(ppfxBinary().string(), args, o);
    // Another build may be relinking the binary at this moment (exec then fails with ETXTBSY or ENOENT): wait
    // for it a little instead of failing.
    for (int attempt = 0; r.startFailed && attempt < 30; ++attempt) {
        std::this_thread::sleep_for(std::chrono::seconds(1));
        r = runProcess(ppfxBinary().string(), args, o);
    }
    return r;
}

std::string describe(const std::vector<std::string>& args, const ProcessResult& r) {
    std::ostringstream s;
    s << "command: " << commandLine(ppfxBinary().string(), args) << "\nexit code: " << r.exitCode;
    if (r.signal != 0) {
        s << " (killed by signal " << r.signal << ")";
    }
    if (r.timedOut) {
        s << " (timed out)";
    }
    s << "\n--- stdout ---\n" << r.out << "\n--- stderr ---\n" << r.err << "\n";
    return s.str();
}

fs::path effect(const std::string& name) {
    return sourceDir() / "effects" / name;
}

std::optional<std::string> fileBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> listDir(const fs::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

bool writeTestImage(const fs::path& path, int width, int height, int channels, image::PixelType type,
                    image::Encoding encoding, const std::function<float(int, int, int)>& value) {
    image::Image img = image::Image::allocate(width, height, channels, type, encoding);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < channels; ++c) {
                img.store(x, y, c, value(x, y, c));
            }
        }
    }
    Diagnostics diags;
    image::WriteOptions wo;
    wo.type = type;
    wo.jpegQuality = 100;
    if (!image::writeImageAtomic(img, path.string(), diags, wo)) {
        ADD_FAILURE() << "cannot write test image " << path << ":\n" << formatDiagnostics(diags);
        return false;
    }
    return true;
}

std::optional<image::Image> readTestImage(const fs::path& path) {
    Diagnostics diags;
    std::optional<image::Image> img = image::readImage(path.string(), diags);
    if (!img) {
        ADD_FAILURE() << "cannot read " << path << ":\n" << formatDiagnostics(diags);
    }
    return img;
}

fs::path writeChain(const fs::path& path, const std::string& textureFormat,
                    const std::vector<std::string>& materials) {
    std::string text = "<?xml version=\"1.0\"?>\n<PostProcess Version=\"1\">\n  <General TextureFormat=\"" +
                       textureFormat + "\" />\n";
    for (const std::string& m : materials) {
        text += "  <Pass Material=\"" + m + "\" />\n";
    }
    text += "</PostProcess>\n";
    return writeFile(path, text);
}

void expectRejected(const std::vector<std::string>& args, const std::string& code,
                    const std::vector<std::string>& mustContain, const fs::path& output,
                    const fs::path& input) {
    const std::optional<std::string> before = input.empty() ? std::nullopt : fileBytes(input);
    const std::vector<std::string> dirBefore =
        output.empty() ? std::vector<std::string>{} : listDir(output.parent_path());
    const ProcessResult r = runPpfx(args);
    const std::string what = describe(args, r);
    EXPECT_EQ(r.exitCode, 1) << what;
    EXPECT_NE(r.err.find("error[" + code + "]"), std::string::npos) << "expected error[" << code << "]\n"
                                                                    << what;
    for (const std::string& s : mustContain) {
        EXPECT_NE(r.err.find(s), std::string::npos) << "expected '" << s << "' in stderr\n" << what;
    }
    if (!output.empty()) {
        EXPECT_FALSE(fs::exists(output)) << "an output was written: " << output << "\n" << what;
        // No temporary file left beside it either: the folder holds what it held before.
        EXPECT_EQ(listDir(output.parent_path()), dirBefore) << what;
    }
    if (before) {
        EXPECT_EQ(fileBytes(input), before) << "the input changed: " << input << "\n" << what;
    }
}

std::vector<std::string> textLines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        out.push_back(line);
    }
    return out;
}

} // namespace ppfx::test
