// A helper with a syntax error.
#pragma once
float gain() {
    return 2.0 * ;
}
