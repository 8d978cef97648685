// SIGINT, SIGTERM and SIGHUP as a request to stop a batch between images instead of killing it in a write.
// While a StopSignals lives, the first of these signals only sets a flag: `ppfx apply` finishes the image it
// is on, writes what it has finished, and exits with 128 + the signal's number, leaving only complete outputs
// and no temporary. The handlers reset themselves, so a second signal takes the default action and kills at
// once (its temporary is then removed by the next batch into the folder, image/ImageFile.h).
#pragma once

#include <csignal>
#include <string>

namespace ppfx::cli {

class StopSignals {
public:
    // Installs the handlers, remembering the ones they replace. One StopSignals at a time per process: the
    // flag a handler can set has to be a static, and two owners would share it.
    StopSignals();
    // Restores the replaced handlers.
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    // The first stop signal received since construction; 0 when none.
    [[nodiscard]] int received() const;
    // "SIGTERM" for the received signal ("" when none).
    [[nodiscard]] std::string receivedName() const;
    // The conventional exit code of a process stopped by the received signal: 128 + its number.
    [[nodiscard]] int exitCode() const { return 128 + received(); }

private:
    struct sigaction previous_[3];
};

} // namespace ppfx::cli
