// Finding and loading libppfx_oiio.so (image/OiioBridge.h) on first use.
#pragma once

#include "image/OiioBridge.h"

#include <string>

namespace ppfx::image::oiio {

// The module's entry points, or nullptr with the reason in error ("libppfx_oiio.so cannot be loaded (every
// place tried and why it failed)").
// The module is looked for once per process, in this order:
//   1. the file PPFX_OIIO_MODULE names, when that variable is set (and then nowhere else);
//   2. next to the running executable (/proc/self/exe), where the build puts it beside ppfx;
//   3. where this build wrote it (for the test executables and the viewer, which live in other folders).
// Thread-safe; the module is never unloaded (OpenImageIO keeps threads and static state).
const Api* module(std::string& error);

} // namespace ppfx::image::oiio
