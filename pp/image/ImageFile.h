// Image files: reading in the file's native pixel type (no float conversion on the CPU, which costs 300-450
// ms per 4K image), and writing atomically (a temporary file in the same folder, then a rename), so a crash
// or a failed encode never leaves a truncated output and never touches an existing file until success. PNG,
// JPEG, OpenEXR and TIFF go through their own libraries (image/ImageCodec.h); Radiance HDR and exotic TIFF
// variants through OpenImageIO in the module libppfx_oiio.so, loaded on first use (image/OiioModule.h).
#pragma once

#include "base/Diagnostic.h"
#include "image/Image.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ppfx::image {

// Diagnostic codes of this stage (listed in docs/formats.md):
//   PPI001 cannot open or read the file     PPI002 the file is corrupt or truncated
//   PPI003 unsupported content (channel count, zero size, more than 4 channels are reduced to RGBA: warning
//   PPI006) PPI004 cannot write the output           PPI005 unknown or unsupported file extension PPI006
//   (warning) extra channels dropped

struct ReadOptions {
    // When true, an 8/16-bit file is taken as linear instead of sRGB (and a float file as sRGB): the override
    // of the automatic rule "integer files are sRGB, float files are linear".
    bool invertEncodingGuess = false;
    // The largest image, in bytes of the decoded pixels, that a read allocates; a file whose header claims
    // more is PPI003. 0: 16 GiB (codec::kDefaultMaxImageBytes), a 32768x32768 RGBA float image, the largest
    // texture a GPU takes. A corrupt header can claim any size and the pixels are allocated before they are
    // decoded: the fuzzer (tests/fuzz) sets a small bound so that such a header costs it no memory.
    std::uint64_t maxImageBytes = 0;
};

// Reads the first subimage at its top mip level. 8-bit files give U8, 16-bit U16, half EXR F16, everything
// else (float EXR, Radiance HDR, float TIFF, 32-bit integer) F32. Channels beyond 4 are dropped with warning
// PPI006. The encoding is Srgb for integer types and Linear for float types (see ReadOptions).
std::optional<Image> readImage(const std::string& path, Diagnostics& diags, const ReadOptions& options = {});

// What readImage does once the file is in memory: the bytes decoded as path's extension says (or as their
// signature says, when it names another format), path used in messages. For bytes that come from elsewhere
// than a file, and for the fuzzer of tests/fuzz, which feeds the same decoding as ppfx apply reads.
std::optional<Image> decodeImage(const std::string& path, std::vector<unsigned char> bytes,
                                 Diagnostics& diags, const ReadOptions& options = {});

struct WriteOptions {
    std::optional<PixelType> type; // unset: defaultOutputType()
    int jpegQuality = 95;
    // EXR: none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa or dwab (OpenImageIO's names), optionally with
    // a level ("zip:9", "dwaa:45"); an unknown name is PPI005.
    std::string exrCompression = "zip";
    int pngCompression = 6; // zlib level 0-9 (1 is much faster on 4K images)
};

// True for the extensions ppfx reads and writes: png, jpg/jpeg, exr, hdr, tif/tiff (case-insensitive).
bool isSupportedExtension(const std::string& path);

// The pixel type written when the user asks for none: PNG U16 if the input was 16-bit else U8; JPEG U8 (and
// U8 for any request, JPEG has no other); EXR F16 unless the input was F32; HDR F32 (RGBE); TIFF the input's
// type.
PixelType defaultOutputType(const std::string& path, PixelType inputType);

// Whether a pixel type can be stored in that file type (JPEG: U8 only; HDR: F32 only; PNG: U8/U16; EXR:
// F16/F32; TIFF: all four).
bool fileSupportsType(const std::string& path, PixelType type);

// The encoding a file of that type and pixel type stores by convention: float types linear, integer types
// sRGB.
Encoding fileEncoding(PixelType type);

// Whether the file format can store an alpha channel (JPEG and HDR cannot).
bool fileSupportsAlpha(const std::string& path);

// Writes img (whose type must satisfy fileSupportsType) to path atomically. On any failure: reports PPI004 or
// PPI005, removes the temporary file, leaves path as it was, returns false.
bool writeImageAtomic(const Image& img, const std::string& path, Diagnostics& diags,
                      const WriteOptions& options = {});

// The temporary writeImageAtomic writes target as, in target's folder, when process pid writes it:
// .NAME.ppfx-tmp-SCOPE-PID-SERIAL.EXT. Hidden, never an output's name (so --skip-existing never takes one
// for a finished file), and naming its writer, so that a later batch can tell a killed writer's leftover
// from a file another process is still writing. SCOPE, 8 hex digits, stands for the host and its PID
// namespace: a PID says something only where it was issued. SERIAL counts the process's writes.
std::string temporaryName(const std::string& target, long pid, unsigned serial);

// Removes from folder the temporaries writeImageAtomic left when its process was killed in a write (kill -9,
// the OOM killer): those whose name says they were written on this host, in this PID namespace, by a process
// that no longer runs. Temporaries of live processes (another shard writing into the same folder) and of
// other hosts sharing the folder are left alone. Returns how many were removed; failures to remove are
// ignored, since a temporary never counts as an output.
std::size_t removeStaleTemporaries(const std::string& folder);

// True when both name the same existing file (hard links and symlinks included), or the same path when output
// does not exist yet.
bool sameFile(const std::string& a, const std::string& b);

} // namespace ppfx::image
