cmake_minimum_required(VERSION 3.22)
project(ppfx VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PPFX_BUILD_TESTS "Build the test suite" ON)
option(PPFX_WERROR "Treat warnings as errors" OFF)
option(PPFX_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; see tests/fuzz/README.md)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

include(cmake/Dependencies.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
if(PPFX_WERROR)
  add_compile_options(-Werror)
endif()

add_subdirectory(pp)
add_subdirectory(effects)
add_subdirectory(deferred)
add_subdirectory(viewer)

if(PPFX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PPFX_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
