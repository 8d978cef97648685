// The main of every test executable: GoogleTest's, with the leak check at its end (base/LeakCheck.h says why).
#include "base/LeakCheck.h"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    const int rc = RUN_ALL_TESTS();
    ppfx::checkLeaksBeforeExit();
    return rc;
}
