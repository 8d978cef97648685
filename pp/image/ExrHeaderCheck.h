// The headers of an OpenEXR file, walked before OpenEXR reads them (image/ExrCodec.cpp). OpenEXR allocates
// what a header claims before it reads a byte of it: an attribute's value, a preview image, and the line or
// tile buffers of a part's data window; corrupt headers of a few hundred bytes made it allocate gigabytes
// (the image fuzzer, tests/fuzz/README.md). The walk reads the attributes as OpenEXR does, so that both see
// the same ones: OpenEXR reads an attribute of a fixed-size type (box2i, float, compression, ...), a channel
// list or a preview by its content, whatever its size field says, so those must have the size their content
// takes.
#pragma once

#include "image/ImageCodec.h"

namespace ppfx::image::codec {

// PPI002 when an attribute does not fit in the file or does not have the size its content takes, PPI003 when
// a part's pixels, every channel at its stored size, 256 of its lines (OpenEXR's largest chunk) or one of its
// tiles would exceed ReadOptions::maxImageBytes. False after reporting. in starts with the OpenEXR magic
// number and a version.
bool checkExrHeaders(const InputFile& in, const ReadOptions& options, Diagnostics& diags);

} // namespace ppfx::image::codec
