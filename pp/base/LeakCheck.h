// Under LeakSanitizer (the asan-ubsan preset), checks for leaks at the end of main instead of in the exit
// handlers, where Mesa's driver threads are being joined and torn down while LeakSanitizer stops the world to
// scan their stacks (docs/robustness.md, "Sanitizers"). The scan is the same: a leak found still fails the
// process. Outside the sanitizer build this does nothing.
#pragma once

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(leak_sanitizer)
#define PPFX_LEAK_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define PPFX_LEAK_SANITIZER 1
#endif

#ifdef PPFX_LEAK_SANITIZER
#include <sanitizer/lsan_interface.h>
#endif

namespace ppfx {

inline void checkLeaksBeforeExit() {
#ifdef PPFX_LEAK_SANITIZER
    __lsan_do_leak_check(); // the exit handlers' check then does not run again
#endif
}

} // namespace ppfx
