// GL faults (docs/robustness.md): the driver running out of memory on an allocation and the context being
// lost in the middle of a batch end with a clear error and a documented exit code, never a hang, and nothing
// read from a broken context is written. (Context creation failures are cases of the bad-input corpus.)
#include "CliSupport.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;

std::vector<std::string> applyWithLimit(const fs::path& chain, const fs::path& in, const fs::path& out,
                                        const std::string& limit) {
    return {"apply", chain.string(), "-i", in.string(), "-o", out.string(), "--max-gpu-memory", limit};
}

class GlFaultTest : public ::testing::Test {
protected:
    fs::path input(int size) {
        const fs::path in = dir_ / "in.png";
        EXPECT_TRUE(writeTestImage(in, size, size, 3, image::PixelType::U8, image::Encoding::Srgb,
                                   [](int x, int y, int c) { return ((x + y + c) % 4) / 3.0f; }));
        return in;
    }
    void SetUp() override {
        dir_ = scratchDir(std::string("glfault-") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    fs::path dir_;
};

// A 16x16 input scaled by 1000 into RGBA32F: one 16000x16000 target of 3.8 GiB, which a process limited to
// 3 GB of address space cannot get. The driver's GL_OUT_OF_MEMORY must become PPG004 naming the size, not
// "framebuffer incomplete", not a crash, and nothing may be written.
TEST_F(GlFaultTest, OutOfMemoryOnAllocationIsAClearError) {
    if (kAddressSanitizer) {
        GTEST_SKIP()
            << "AddressSanitizer reserves terabytes of address space: an RLIMIT_AS would stop it first";
    }
    writeFile(dir_ / "big.mat",
              "<Material Version=\"1\">\n  <Shader Fragment=\"postprocess/ColorInverse.frag\" />\n"
              "  <Float Name=\"EffectWeight\">1</Float>\n  <Float Name=\"ScaleX\">1000</Float>\n"
              "  <Float Name=\"ScaleY\">1000</Float>\n</Material>\n");
    writeFile(dir_ / "big.pp", "<PostProcess Version=\"1\">\n  <General TextureFormat=\"R32G32B32A32F\" />\n"
                               "  <Pass Material=\"big.mat\" />\n</PostProcess>\n");
    const fs::path in = input(16);
    // --max-gpu-memory lifts the budget (PPR014) that would otherwise refuse the plan before any allocation.
    const std::vector<std::string> args = applyWithLimit(dir_ / "big.pp", in, dir_ / "out.png", "1T");
    ProcessOptions o;
    o.addressSpaceBytes = 3000ul << 20;
    o.timeoutSeconds = 120;
    const ProcessResult r = runProcess(ppfxBinary().string(), args, o);
    const std::string what = describe(args, r);
    EXPECT_FALSE(r.timedOut) << what;
    EXPECT_EQ(r.exitCode, 1) << what;
    EXPECT_NE(r.err.find("big.pp: error[PPG004]: out of GPU memory allocating a 16000x16000 render target"),
              std::string::npos)
        << what;
    EXPECT_EQ(listDir(dir_), (std::vector<std::string>{"big.mat", "big.pp", "in.png"}));
}

// An RGBA32F chain on a 1024x1024 input told a budget of 8 MiB: refused while planning (PPR014), before
// the driver is asked for anything.
TEST_F(GlFaultTest, TheMemoryBudgetRefusesBeforeAllocating) {
    const fs::path in = input(1024);
    writeChain(dir_ / "f.pp", "R32G32B32A32F", {"PostProcess/ColorInverse.mat"});
    const std::vector<std::string> args = applyWithLimit(dir_ / "f.pp", in, dir_ / "out.exr", "8M");
    const ProcessResult r = runPpfx(args);
    EXPECT_EQ(r.exitCode, 1) << describe(args, r);
    EXPECT_NE(r.err.find("error[PPR014]"), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find("above the limit of 8 MiB"), std::string::npos) << describe(args, r);
    EXPECT_FALSE(fs::exists(dir_ / "out.exr"));
    // With room, the same command works: the limit, not the chain, refused it.
    const std::vector<std::string> roomy = applyWithLimit(dir_ / "f.pp", in, dir_ / "out.exr", "1G");
    const ProcessResult ok = runPpfx(roomy);
    EXPECT_EQ(ok.exitCode, 0) << describe(roomy, ok);
    EXPECT_TRUE(fs::exists(dir_ / "out.exr"));
}

// The context is lost after the second of five images (PPFX_FAULT_CONTEXT_LOSS_AFTER=2): the two outputs
// before it are complete and equal to a normal run's, the third and the rest are not written, the exit code
// is 3, and --skip-existing then finishes the batch.
TEST_F(GlFaultTest, ALostContextStopsABatchAndSkipExistingResumes) {
    std::vector<std::string> inputs;
    for (int i = 0; i < 5; ++i) {
        const fs::path p = dir_ / ("in" + std::to_string(i) + ".png");
        ASSERT_TRUE(writeTestImage(p, 20 + i, 12, 3, image::PixelType::U8, image::Encoding::Srgb,
                                   [i](int x, int y, int c) { return ((x * 3 + y + c + i) % 8) / 7.0f; }));
        inputs.push_back(p.string());
    }
    const auto batch = [&](const fs::path& out, std::vector<std::string> extra) {
        std::vector<std::string> args = {"apply", effect("Sepia.pp").string()};
        for (const std::string& in : inputs) {
            args.insert(args.end(), {"-i", in});
        }
        args.insert(args.end(), {"-o", out.string()});
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    };
    const fs::path ref = dir_ / "ref";
    const ProcessResult normal = runPpfx(batch(ref, {"-q"}));
    ASSERT_EQ(normal.exitCode, 0) << describe(batch(ref, {}), normal);

    const fs::path out = dir_ / "out";
    const std::vector<std::string> args = batch(out, {});
    const ProcessResult r = runPpfx(args, {"PPFX_FAULT_CONTEXT_LOSS_AFTER=2"});
    const std::string what = describe(args, r);
    EXPECT_FALSE(r.timedOut) << what;
    EXPECT_EQ(r.exitCode, 3) << what;
    EXPECT_NE(r.err.find("in2.png: error[PPG005]"), std::string::npos) << what;
    EXPECT_NE(r.err.find("this image and the 2 after it are not written"), std::string::npos) << what;
    EXPECT_NE(r.err.find("2 of 5 image(s) written, 3 failed"), std::string::npos) << what;
    EXPECT_EQ(listDir(out), (std::vector<std::string>{"in0.png", "in1.png"})) << what;
    for (const char* name : {"in0.png", "in1.png"}) {
        EXPECT_EQ(fileBytes(out / name), fileBytes(ref / name)) << name;
    }

    const std::vector<std::string> resume = batch(out, {"--skip-existing"});
    const ProcessResult again = runPpfx(resume);
    EXPECT_EQ(again.exitCode, 0) << describe(resume, again);
    EXPECT_NE(again.err.find("skipped 2 input(s)"), std::string::npos) << describe(resume, again);
    EXPECT_EQ(listDir(out), listDir(ref));
    for (const std::string& name : listDir(ref)) {
        EXPECT_EQ(fileBytes(out / name), fileBytes(ref / name)) << name;
    }
}

} // namespace
