// `ppfx apply` batches under faults (issue 8): a thousand files of which fifty are corrupt in different ways,
// resident memory over a long batch, and a batch killed with SIGKILL in the middle, then resumed. What a user
// of a long batch relies on: every good input written as a single run writes it, every bad one named with
// its code, exit code 4 for "partial", memory that does not grow with the list, and never a truncated file
// under an output's name.
#include "CliSupport.h"
#include "base/Diagnostic.h"
#include "image/ImageFile.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <gtest/gtest.h>
#include <map>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace ppfx;
using namespace ppfx::test;
using Clock = std::chrono::steady_clock;

// The killed batch: big enough that it runs a few seconds on two cores.
constexpr int kKillImages = 16;
constexpr int kKillWidth = 1024;
constexpr int kKillHeight = 768;

double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// A picture that differs for every seed, filled byte by byte (writeTestImage's per-pixel callback costs
// seconds for the megapixel images here): a gradient under a little xorshift noise, so that the files
// compress like photographs rather than like flat colour.
image::Image makePicture(int width, int height, int channels, std::uint32_t seed) {
    image::Image img =
        image::Image::allocate(width, height, channels, image::PixelType::U8, image::Encoding::Srgb);
    std::uint32_t state = seed * 2654435761u + 1u;
    std::byte* p = img.pixels.data();
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < channels; ++c) {
                state ^= state << 13;
                state ^= state >> 17;
                state ^= state << 5;
                const unsigned base = (static_cast<unsigned>(x * (c + 1) + y * 2) + seed * 37u) & 0xFFu;
                *p++ = static_cast<std::byte>((base + (state & 7u)) & 0xFFu);
            }
        }
    }
    return img;
}

void writePicture(const fs::path& path, const image::Image& img) {
    Diagnostics diags;
    image::WriteOptions wo;
    wo.jpegQuality = 90;
    wo.pngCompression = 1; // the inputs' size does not matter here, the time to make them does
    ASSERT_TRUE(image::writeImageAtomic(img, path.string(), diags, wo)) << formatDiagnostics(diags);
}

std::string bytesOf(const fs::path& p) {
    std::optional<std::string> b = fileBytes(p);
    EXPECT_TRUE(b.has_value()) << "cannot read " << p;
    return b.value_or(std::string());
}

// CRC-32 of PNG chunks (ISO 3309), to forge a header that libpng accepts.
std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k) {
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
    }
    return ~crc;
}

void putBigEndian(std::string& s, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        s[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xFFu);
    }
}

// A PNG whose IHDR claims width x height (with a valid CRC) and whose data is the original's, far too short.
std::string withClaimedSize(std::string png, std::uint32_t width, std::uint32_t height) {
    // Signature (8), IHDR length (4), "IHDR" (4), then width and height; the CRC covers type and data (17).
    putBigEndian(png, 16, width);
    putBigEndian(png, 20, height);
    putBigEndian(png, 29, crc32(png.substr(12, 17)));
    return png;
}

// The offset of the first IDAT chunk's data in a PNG.
std::size_t idatData(const std::string& png) {
    const std::size_t at = png.find("IDAT");
    EXPECT_NE(at, std::string::npos);
    return at + 4;
}

// The names in an output folder that are not hidden: what a user (or --skip-existing) sees as outputs.
std::vector<std::string> outputsIn(const fs::path& dir) {
    std::vector<std::string> names = listDir(dir);
    names.erase(std::remove_if(names.begin(), names.end(), [](const std::string& n) { return n[0] == '.'; }),
                names.end());
    return names;
}

std::vector<std::string> temporariesIn(const fs::path& dir) {
    std::vector<std::string> names = listDir(dir);
    names.erase(
        std::remove_if(names.begin(), names.end(),
                       [](const std::string& n) { return n.find(".ppfx-tmp-") == std::string::npos; }),
        names.end());
    return names;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) {
        ++n;
    }
    return n;
}

class BatchFaultTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = scratchDir(std::string("batch-fault-") + info->name());
    }
    std::vector<std::string> applyArgs(const std::vector<std::string>& extra) const {
        std::vector<std::string> args = {"apply", effect("Sepia.pp").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    }
    fs::path writeList(const std::string& name, const std::vector<fs::path>& inputs) const {
        std::string text;
        for (const fs::path& p : inputs) {
            text += p.lexically_relative(dir_).string() + "\n";
        }
        return writeFile(dir_ / name, text);
    }
    // kKillImages megapixel PNGs in in/ and the list naming them, for the batches that are killed or stopped.
    fs::path writeBigInputs(std::vector<std::string>& names) const {
        std::vector<fs::path> inputs;
        for (int i = 0; i < kKillImages; ++i) {
            const fs::path p = dir_ / "in" / ("big" + std::to_string(10 + i) + ".png");
            fs::create_directories(p.parent_path());
            writePicture(p, makePicture(kKillWidth, kKillHeight, 3, static_cast<std::uint32_t>(100 + i)));
            inputs.push_back(p);
            names.push_back(p.filename().string());
        }
        return writeList("list.txt", inputs);
    }
    fs::path dir_;
};

struct BadInput {
    fs::path path;
    std::string code; // the diagnostic ppfx must print for it
};

TEST_F(BatchFaultTest, AThousandFilesWithFiftyCorruptWriteEveryGoodOneAndNameEveryBadOne) {
    const auto started = Clock::now();
    const fs::path in = dir_ / "in";
    fs::create_directories(in);
    std::vector<fs::path> inputs;
    std::vector<fs::path> good;
    std::vector<BadInput> bad;
    std::map<fs::path, std::string> before; // every input file's bytes
    const image::Image model = makePicture(48, 32, 3, 7);
    // One of each kind for the corrupt inputs to start from.
    const fs::path modelPng = in / ".model.png";
    const fs::path modelJpg = in / ".model.jpg";
    writePicture(modelPng, model);
    writePicture(modelJpg, model);
    const std::string png = bytesOf(modelPng);
    const std::string jpg = bytesOf(modelJpg);
    fs::remove(modelPng);
    fs::remove(modelJpg);
    ASSERT_GT(png.size(), 200u);
    ASSERT_GT(jpg.size(), 400u);
    for (int i = 0; i < 1000; ++i) {
        char name[16];
        if (i % 20 == 13) { // 50 of 1000
            const int kind = static_cast<int>(bad.size()) % 10;
            std::snprintf(name, sizeof name, "b%04d", i);
            const std::string stem = name;
            BadInput b{in / (stem + (kind == 3 || kind == 5 || kind == 8 ? ".jpg" : ".png")), "PPI002"};
            std::string garbage(700, '\0');
            for (std::size_t k = 0; k < garbage.size(); ++k) {
                garbage[k] = static_cast<char>((k * 131 + static_cast<std::size_t>(i) * 7) & 0xFF);
            }
            std::string damaged;
            switch (kind) {
            case 0: // zero-length
                writeFile(b.path, "");
                break;
            case 1: // a PNG cut in the middle of its data
                writeFile(b.path, png.substr(0, png.size() / 2));
                break;
            case 2: // bytes that are no image at all
                writeFile(b.path, garbage);
                break;
            case 3: // a JPEG cut in the middle of its scan
                writeFile(b.path, jpg.substr(0, jpg.size() * 3 / 5));
                break;
            case 4: // a valid PNG header, then compressed data with bytes overwritten (the CRC no longer
                    // fits)
                damaged = png;
                for (std::size_t k = idatData(png) + 20; k < idatData(png) + 60; ++k) {
                    damaged[k] = static_cast<char>(damaged[k] ^ 0x5A);
                }
                writeFile(b.path, damaged);
                break;
            case 5: { // a valid JPEG header, then a scan with a run of 0xFF, which entropy-coded data never
                      // holds (JPEG has no checksum: other changed bytes may decode silently to other pixels)
                damaged = jpg;
                const std::size_t sos = jpg.find("\xFF\xDA");
                ASSERT_NE(sos, std::string::npos);
                const std::size_t scan = sos + 2 + (static_cast<unsigned char>(jpg[sos + 2]) << 8) +
                                         static_cast<unsigned char>(jpg[sos + 3]);
                const std::size_t middle = (scan + jpg.size() - 2) / 2;
                ASSERT_LT(middle + 16, jpg.size() - 2);
                damaged.replace(middle, 16, 16, '\xFF');
                writeFile(b.path, damaged);
                break;
            }
            case 6: // a folder named like an image
                fs::create_directories(b.path);
                b.code = "PPI001";
                break;
            case 7: // listed but gone: a missing file, or a link to nothing
                if (bad.size() % 20 == 7) {
                    fs::create_symlink(in / "nowhere.png", b.path);
                }
                b.code = "PPI001";
                break;
            case 8: // the wrong extension for the content: text saved as .jpg
                writeFile(b.path, "P3\n# a PPM text image, which is not a JPEG\n1 1\n255\n0 0 0\n");
                break;
            case 9: // a valid header claiming 20000x20000 pixels (1.2 GB) over a few bytes of data
                writeFile(b.path, withClaimedSize(png, 20000, 20000));
                break;
            }
            bad.push_back(b);
            inputs.push_back(b.path);
            continue;
        }
        std::snprintf(name, sizeof name, "g%04d", i);
        // Mostly PNG, every sixth a JPEG, a few with RGBA; two whose content is the other format than their
        // extension says (ppfx reads what the bytes are, so those are good inputs).
        const bool jpeg = i % 6 == 5;
        const int channels = !jpeg && i % 7 == 3 ? 4 : 3;
        const fs::path p = in / (std::string(name) + (jpeg ? ".jpg" : ".png"));
        const image::Image picture = makePicture(48, 32, channels, static_cast<std::uint32_t>(i));
        if (i == 100 || i == 101) {
            const fs::path other = in / (std::string(name) + (jpeg ? ".png" : ".jpg"));
            writePicture(other, picture);
            fs::rename(other, p);
        } else {
            writePicture(p, picture);
        }
        good.push_back(p);
        inputs.push_back(p);
    }
    ASSERT_EQ(good.size(), 950u);
    ASSERT_EQ(bad.size(), 50u);
    for (const fs::path& p : inputs) {
        if (fs::is_regular_file(p)) {
            before[p] = bytesOf(p);
        }
    }
    const std::vector<std::string> inputFolder = listDir(in);
    const fs::path list = writeList("list.txt", inputs);
    const double made = secondsSince(started);

    const fs::path out = dir_ / "out";
    const std::vector<std::string> args = applyArgs({"--input-list", list.string(), "-o", out.string()});
    const auto batchStart = Clock::now();
    const ProcessResult r = runPpfx(args);
    const double batch = secondsSince(batchStart);
    const std::string what = describe(args, r).substr(0, 4000);
    ASSERT_EQ(r.exitCode, 4) << what; // partial
    EXPECT_NE(r.err.find("ppfx: 950 of 1000 image(s) written, 50 failed"), std::string::npos) << what;
    for (const BadInput& b : bad) {
        EXPECT_NE(r.err.find(b.path.string() + ": error[" + b.code + "]"), std::string::npos)
            << b.path.filename() << " not reported with " << b.code << "\n"
            << what;
    }
    // Exactly one error per bad input: none for a good one, none twice.
    EXPECT_EQ(count(r.err, ": error["), 50u) << what;
    // The headers that claim 20000x20000 pixels cost the rows their few bytes decode to, not 1.2 GB each.
    // AddressSanitizer's shadow and quarantine add some 300 MB of their own: half the claim is still far
    // below what one zero-filled claim would take.
    constexpr long long kClaimedKiB = 20000LL * 20000 * 3 / 1024;
    EXPECT_GT(r.maxResidentKiB, 0);
    EXPECT_LT(r.maxResidentKiB, kAddressSanitizer ? kClaimedKiB / 2 : kClaimedKiB / 4)
        << "peak resident memory in kB";

    std::vector<std::string> expected;
    for (const fs::path& p : good) {
        expected.push_back(p.filename().string());
    }
    std::sort(expected.begin(), expected.end());
    // No temporary, no partial file, nothing for a bad input.
    EXPECT_EQ(listDir(out), expected);
    for (const fs::path& p : good) {
        Diagnostics diags;
        const std::optional<image::Image> img = image::readImage((out / p.filename()).string(), diags);
        ASSERT_TRUE(img) << p.filename() << ": " << formatDiagnostics(diags);
        EXPECT_EQ(img->width, 48) << p.filename();
        EXPECT_EQ(img->height, 32) << p.filename();
    }
    // A few, of each kind, are exactly what a single run writes.
    for (const fs::path& p : {good[0], good[3], good[5], good[95], good[949]}) {
        const fs::path single = dir_ / ("single-" + p.filename().string());
        const std::vector<std::string> sargs = applyArgs({"-i", p.string(), "-o", single.string()});
        const ProcessResult s = runPpfx(sargs);
        ASSERT_EQ(s.exitCode, 0) << describe(sargs, s);
        EXPECT_EQ(bytesOf(single), bytesOf(out / p.filename())) << p.filename();
    }
    // The inputs are as they were, and nothing was written beside them.
    for (const auto& [p, bytes] : before) {
        EXPECT_EQ(fileBytes(p), std::optional<std::string>(bytes)) << p << " changed";
    }
    EXPECT_EQ(listDir(in), inputFolder);
    std::printf("[ measured ] 1000 inputs (50 corrupt) made in %.2f s, batch %.2f s (peak RSS %lld kB), test "
                "%.2f s\n",
                made, batch, r.maxResidentKiB, secondsSince(started));
}

// Resident memory sampled from /proc while a batch of 240 camera-sized JPEGs runs (640x480 and 480x640 in
// turn, so that every image is planned anew). After the first tenth of the batch the decode, GPU and writer
// buffers are all in use; from there to the end the resident size must stay within a bound much smaller than
// what keeping one decoded image per file would add.
TEST_F(BatchFaultTest, ResidentMemoryStaysFlatOverALongBatch) {
    if (kAddressSanitizer) {
        GTEST_SKIP()
            << "under AddressSanitizer the quarantine of freed memory grows the resident set by design";
    }
    const auto started = Clock::now();
    constexpr int kImages = 240;
    std::vector<fs::path> distinct;
    for (int k = 0; k < 8; ++k) {
        const bool wide = k % 2 == 0;
        const fs::path p = dir_ / ("distinct" + std::to_string(k) + ".jpg");
        writePicture(p, makePicture(wide ? 640 : 480, wide ? 480 : 640, 3, static_cast<std::uint32_t>(k)));
        distinct.push_back(p);
    }
    std::vector<fs::path> inputs;
    for (int i = 0; i < kImages; ++i) {
        const fs::path p = dir_ / "in" / ("photo" + std::to_string(1000 + i) + ".jpg");
        fs::create_directories(p.parent_path());
        fs::copy_file(distinct[static_cast<std::size_t>(i % 8)], p);
        inputs.push_back(p);
    }
    const fs::path list = writeList("list.txt", inputs);
    const fs::path out = dir_ / "out";
    const std::vector<std::string> args = applyArgs({"--input-list", list.string(), "-o", out.string()});

    const auto batchStart = Clock::now();
    ProcessOptions po;
    po.timeoutSeconds = 300.0;
    ChildProcess child(ppfxBinary().string(), args, po);
    ASSERT_GT(child.pid(), 0);
    long long first = -1;    // kB, the peak while the first tenth is written
    long long baseline = -1; // kB, that peak once a tenth of the outputs exist
    long long peakAfter = -1;
    long long last = -1;
    std::size_t samples = 0;
    for (;;) {
        const std::optional<long long> rss = procStatusKiB(child.pid(), "VmRSS");
        if (!rss) {
            break; // exited
        }
        const std::size_t done = outputsIn(out).size();
        if (done < kImages / 10) {
            // The most it held while the first tenth was written: samples fall anywhere between an image's
            // buffers being freed and the next one's being filled, so a single one would be a noisy start.
            first = std::max(first, *rss);
        } else if (baseline < 0) {
            baseline = std::max(first, *rss);
        }
        if (baseline >= 0 && done < kImages) { // the end is the last image, not the exit's teardown
            peakAfter = std::max(peakAfter, *rss);
            last = *rss;
            ++samples;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const ProcessResult r = child.wait();
    const double batch = secondsSince(batchStart);
    ASSERT_EQ(r.exitCode, 0) << describe(args, r).substr(0, 4000);
    ASSERT_EQ(outputsIn(out).size(), static_cast<std::size_t>(kImages));
    ASSERT_GT(baseline, 0) << "the batch ended before a tenth of it was sampled";
    ASSERT_GT(samples, 20u);

    // One decoded 640x480 RGB image is 900 kB; a leak of that per file would add 190 MB from the baseline
    // to the end. The bound allows 24 such images (21 MB): the buffers in flight at any moment are the
    // decoded input and the next one, the upload, the GPU targets (llvmpipe keeps them in this process's
    // memory), the read-back result and two queued for the writer, about a dozen images in all, and a
    // second dozen for malloc keeping freed blocks of different sizes as the orientation changes.
    constexpr long long kImageKiB = 640 * 480 * 3 / 1024;
    constexpr long long kBoundKiB = 24 * kImageKiB;
    constexpr long long kLeakKiB = kImageKiB * (kImages - kImages / 10);
    static_assert(kBoundKiB * 4 < kLeakKiB, "the bound must catch a leak of one image per file");
    std::printf(
        "[ measured ] RSS over %d 640x480 JPEGs: %lld kB peak in the first tenth, %lld kB peak after it, "
        "%lld kB at the end (%+lld kB), %lld kB peak overall; bound %lld kB; batch %.2f s, test %.2f s\n",
        kImages, baseline, peakAfter, last, last - baseline, r.maxResidentKiB, kBoundKiB, batch,
        secondsSince(started));
    EXPECT_LT(peakAfter - baseline, kBoundKiB);
    EXPECT_LT(std::llabs(last - baseline), kBoundKiB);
}

// SIGKILL in the middle of a batch, then the same command with --skip-existing. Files under an output's name
// are renamed into place only when complete, so each one the killed batch left is whole; the resume writes
// exactly the missing ones and removes the temporaries of the killed process, but not those of a process
// still running (another shard writing into the folder) nor those of another host sharing it.
TEST_F(BatchFaultTest, AKilledBatchLeavesOnlyCompleteOutputsAndSkipExistingResumesIt) {
    const auto started = Clock::now();
    constexpr int kImages = kKillImages;
    std::vector<std::string> names;
    const fs::path list = writeBigInputs(names);
    const std::vector<std::string> common = {"--input-list", list.string()};
    auto withOut = [&](const fs::path& out, std::vector<std::string> extra) {
        std::vector<std::string> a = common;
        a.push_back("-o");
        a.push_back(out.string());
        a.insert(a.end(), extra.begin(), extra.end());
        return applyArgs(a);
    };

    // The reference: the same batch, not interrupted (batch outputs are byte for byte single runs',
    // BatchCliTests.cpp and the test above).
    const fs::path ref = dir_ / "ref";
    const auto refStart = Clock::now();
    const ProcessResult full = runPpfx(withOut(ref, {"-q"}));
    const double fullSeconds = secondsSince(refStart);
    ASSERT_EQ(full.exitCode, 0) << describe(withOut(ref, {"-q"}), full);
    ASSERT_EQ(outputsIn(ref), names);

    const fs::path out = dir_ / "out";
    const std::vector<std::string> args = withOut(out, {});
    ProcessOptions po;
    po.timeoutSeconds = 120.0;
    const auto childStart = Clock::now();
    ChildProcess child(ppfxBinary().string(), args, po);
    ASSERT_GT(child.pid(), 0);
    // Killed once a quarter is written and while an image is being written, if the timing allows.
    const auto killBy = Clock::now() + std::chrono::seconds(60);
    bool killed = false;
    while (Clock::now() < killBy && procStatusKiB(child.pid(), "VmRSS")) {
        if (outputsIn(out).size() >= kImages / 4 && !temporariesIn(out).empty()) {
            child.kill(SIGKILL);
            killed = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const ProcessResult r = child.wait();
    const double killedAfter = secondsSince(childStart);
    ASSERT_TRUE(killed) << "the batch ended before it could be killed\n" << describe(args, r);
    ASSERT_EQ(r.signal, SIGKILL) << describe(args, r);
    const std::vector<std::string> present = outputsIn(out);
    const std::vector<std::string> leftover = temporariesIn(out);
    ASSERT_GE(present.size(), static_cast<std::size_t>(kImages / 4));
    ASSERT_LT(present.size(), static_cast<std::size_t>(kImages)) << "nothing left to resume";
    std::map<std::string, fs::file_time_type> stamps;
    for (const std::string& n : present) {
        // Whole: the very bytes of the finished run, so it decodes to the end.
        EXPECT_EQ(bytesOf(out / n), bytesOf(ref / n)) << n << " is not what the finished run wrote";
        stamps[n] = fs::last_write_time(out / n);
    }
    // What the kill leaves besides outputs is hidden temporaries of the killed process, nothing else.
    const std::string deadPid = std::to_string(child.pid());
    for (const std::string& t : leftover) {
        EXPECT_NE(t.find("-" + deadPid + "-"), std::string::npos) << t;
    }
    EXPECT_EQ(present.size() + leftover.size(), listDir(out).size());

    // Temporaries the resume must leave alone: one of a live process of this host (this test, standing for
    // a shard still writing), one whose writer ran on another host (its PID means nothing here).
    const fs::path live = image::temporaryName((out / names[0]).string(), ::getpid(), 0);
    writeFile(live, "being written by a live process");
    const std::string ours = fs::path(live).filename().string();
    const std::size_t scopeAt = ours.find(".ppfx-tmp-") + 10;
    std::string foreign =
        fs::path(image::temporaryName((out / names[1]).string(), child.pid(), 0)).filename();
    foreign.replace(scopeAt, 8, ours.compare(scopeAt, 8, "00000000") == 0 ? "ffffffff" : "00000000");
    writeFile(out / foreign, "being written on another host");
    // And one more of the killed process, in case the kill fell between two writes.
    writeFile(image::temporaryName((out / names[2]).string(), child.pid(), 999), "killed in a write");

    const auto resumeStart = Clock::now();
    const std::vector<std::string> again = withOut(out, {"--skip-existing"});
    const ProcessResult resumed = runPpfx(again);
    const double resumeSeconds = secondsSince(resumeStart);
    const std::string what = describe(again, resumed);
    ASSERT_EQ(resumed.exitCode, 0) << what;
    const std::size_t missing = kImages - present.size();
    EXPECT_NE(resumed.err.find("removed " + std::to_string(leftover.size() + 1) + " temporary file(s)"),
              std::string::npos)
        << what;
    EXPECT_NE(resumed.err.find("skipped " + std::to_string(present.size()) + " input(s) whose output exists"),
              std::string::npos)
        << what;
    EXPECT_NE(
        resumed.err.find(std::to_string(missing) + " of " + std::to_string(missing) + " image(s) written"),
        std::string::npos)
        << what;
    EXPECT_EQ(count(resumed.err, "ppfx: wrote "), missing) << what;
    for (const auto& [n, t] : stamps) {
        EXPECT_EQ(fs::last_write_time(out / n), t) << n << " was written again";
    }
    EXPECT_EQ(outputsIn(out), names);
    for (const std::string& n : names) {
        EXPECT_EQ(bytesOf(out / n), bytesOf(ref / n)) << n;
    }
    EXPECT_EQ(temporariesIn(out),
              (std::vector<std::string>{std::min(ours, foreign), std::max(ours, foreign)}));
    std::printf(
        "[ measured ] %d %dx%d PNGs: uninterrupted batch %.2f s; killed after %.2f s with %zu written "
        "and %zu temporary file(s) left; resume %.2f s for %zu; test %.2f s\n",
        kImages, kKillWidth, kKillHeight, fullSeconds, killedAfter, present.size(), leftover.size(),
        resumeSeconds, missing, secondsSince(started));
}

// Starts the big batch into out and sends signal once `written` outputs exist; the child is left running.
// False (with the reason in `why`) when the batch ended first.
bool signalWhenWritten(ChildProcess& child, const fs::path& out, std::size_t written, int signal,
                       std::string& why) {
    const auto giveUpAt = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < giveUpAt && procStatusKiB(child.pid(), "VmRSS")) {
        if (outputsIn(out).size() >= written) {
            // One signal to ppfx alone: ChildProcess::kill also signals the process group, which would
            // make it two, and the second kills.
            ::kill(child.pid(), signal);
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    why = "the batch ended before it could be stopped";
    return false;
}

// SIGTERM (as Ctrl-C, a cluster's preemption or systemd's stop) in the middle of a batch: the image being
// worked on is finished, nothing more is started, exit 128 + 15, and the folder holds complete outputs only,
// not even a temporary. --skip-existing then does the rest.
TEST_F(BatchFaultTest, SigtermStopsABatchBetweenImagesLeavingOnlyCompleteOutputs) {
    std::vector<std::string> names;
    const fs::path list = writeBigInputs(names);
    const fs::path out = dir_ / "out";
    const std::vector<std::string> args = applyArgs({"--input-list", list.string(), "-o", out.string()});
    const auto childStart = Clock::now();
    ChildProcess child(ppfxBinary().string(), args, ProcessOptions{});
    ASSERT_GT(child.pid(), 0);
    std::string why;
    const bool sent = signalWhenWritten(child, out, kKillImages / 4, SIGTERM, why);
    const auto sentAt = Clock::now();
    const ProcessResult r = child.wait();
    const double stopSeconds = secondsSince(sentAt);
    const std::string what = describe(args, r);
    ASSERT_TRUE(sent) << why << "\n" << what;
    ASSERT_EQ(r.signal, 0) << "killed instead of stopped\n" << what;
    EXPECT_EQ(r.exitCode, 128 + SIGTERM) << what;
    const std::vector<std::string> present = outputsIn(out);
    ASSERT_GE(present.size(), static_cast<std::size_t>(kKillImages / 4)) << what;
    ASSERT_LT(present.size(), names.size()) << "nothing left to resume\n" << what;
    EXPECT_NE(r.err.find("stopped by SIGTERM: " + std::to_string(names.size() - present.size()) + " of " +
                         std::to_string(names.size()) + " image(s) not started"),
              std::string::npos)
        << what;
    EXPECT_EQ(count(r.err, "ppfx: wrote "), present.size()) << what;
    EXPECT_EQ(temporariesIn(out), std::vector<std::string>{}) << what;
    EXPECT_EQ(listDir(out).size(), present.size()) << what;
    for (const std::string& n : present) {
        Diagnostics diags;
        const std::optional<image::Image> img = image::readImage((out / n).string(), diags);
        ASSERT_TRUE(img.has_value()) << n << ": " << formatDiagnostics(diags);
        EXPECT_FALSE(diags.hasErrors()) << n << ": " << formatDiagnostics(diags);
        EXPECT_EQ(img->width, kKillWidth) << n;
        EXPECT_EQ(img->height, kKillHeight) << n;
    }

    const std::vector<std::string> again =
        applyArgs({"--input-list", list.string(), "-o", out.string(), "--skip-existing", "-q"});
    const ProcessResult resumed = runPpfx(again);
    ASSERT_EQ(resumed.exitCode, 0) << describe(again, resumed);
    EXPECT_EQ(outputsIn(out), names);
    EXPECT_EQ(temporariesIn(out), std::vector<std::string>{});
    std::printf("[ measured ] SIGTERM after %zu of %d outputs (%.2f s in): exit %d %.3f s after the signal\n",
                present.size(), kKillImages, std::chrono::duration<double>(sentAt - childStart).count(),
                r.exitCode, stopSeconds);
}

// The stop handlers reset themselves: a second signal while the batch finishes its image kills at once, as a
// user pressing Ctrl-C twice expects.
TEST_F(BatchFaultTest, ASecondSignalKillsAtOnce) {
    std::vector<std::string> names;
    const fs::path list = writeBigInputs(names);
    const fs::path out = dir_ / "out";
    const std::vector<std::string> args = applyArgs({"--input-list", list.string(), "-o", out.string()});
    ChildProcess child(ppfxBinary().string(), args, ProcessOptions{});
    ASSERT_GT(child.pid(), 0);
    std::string why;
    const bool sent = signalWhenWritten(child, out, 1, SIGINT, why);
    // Apart, so that the two are not merged into one pending signal.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const bool aliveForSecond = sent && procStatusKiB(child.pid(), "VmRSS").has_value();
    if (aliveForSecond) {
        ::kill(child.pid(), SIGINT);
    }
    const ProcessResult r = child.wait();
    const std::string what = describe(args, r);
    ASSERT_TRUE(sent) << why << "\n" << what;
    if (!aliveForSecond) {
        GTEST_SKIP() << "the batch had stopped within 20 ms of the first signal (exit " << r.exitCode << ")";
    }
    EXPECT_EQ(r.signal, SIGINT) << what;
    EXPECT_EQ(r.err.find("stopped by"), std::string::npos) << what;
    // Killed or not, what carries an output's name is complete.
    for (const std::string& n : outputsIn(out)) {
        Diagnostics diags;
        EXPECT_TRUE(image::readImage((out / n).string(), diags).has_value()) << n << formatDiagnostics(diags);
    }
}

} // namespace
