#include "cli/StopSignals.h"

#include <atomic>
#include <cassert>
#include <cstring>

namespace ppfx::cli {

namespace {

struct StopSignal {
    int number;
    const char* name;
};
constexpr StopSignal kSignals[3] = {{SIGINT, "SIGINT"}, {SIGTERM, "SIGTERM"}, {SIGHUP, "SIGHUP"}};

// A signal handler may touch nothing but lock-free atomics: this is the one place where ppfx keeps
// process-wide state, owned by the single live StopSignals. An atomic rather than a volatile sig_atomic_t,
// because the handler runs on whichever thread the signal lands on (the writer's, a decoder's) and the main
// thread reads it.
std::atomic<int> g_received{0};
static_assert(std::atomic<int>::is_always_lock_free);
bool g_installed = false;

extern "C" void onStopSignal(int signal) {
    int none = 0;
    g_received.compare_exchange_strong(none, signal);
}

} // namespace

StopSignals::StopSignals() {
    assert(!g_installed && "one StopSignals at a time");
    g_installed = true;
    g_received = 0;
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESETHAND: the second signal kills. SA_RESTART: reads and writes in progress carry on instead of
    // failing with EINTR, so the image being written is finished, not reported as a write error.
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    for (int i = 0; i < 3; ++i) {
        ::sigaction(kSignals[i].number, nullptr, &previous_[i]);
        // A signal the caller ignores (nohup's SIGHUP) stays ignored.
        if (previous_[i].sa_handler != SIG_IGN) {
            ::sigaction(kSignals[i].number, &action, nullptr);
        }
    }
}

StopSignals::~StopSignals() {
    for (int i = 0; i < 3; ++i) {
        ::sigaction(kSignals[i].number, &previous_[i], nullptr);
    }
    g_installed = false;
}

int StopSignals::received() const {
    return g_received;
}

std::string StopSignals::receivedName() const {
    const int number = g_received;
    for (const StopSignal& s : kSignals) {
        if (s.number == number) {
            return s.name;
        }
    }
    return number == 0 ? "" : "signal " + std::to_string(number);
}

} // namespace ppfx::cli
