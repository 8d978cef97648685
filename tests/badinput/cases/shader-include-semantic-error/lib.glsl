// A helper with a name nobody declared.
#pragma once
float gain() {
    return undeclaredGain;
}
