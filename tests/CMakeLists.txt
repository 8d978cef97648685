find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# One GoogleTest executable per layer; every TEST becomes a CTest test carrying the layer's labels.
function(ppfx_test_executable name labels)
  add_executable(${name} ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/support/TestSupport.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/TestMain.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE ppfx_core ppfx_effects ppfx_deferred ppfx_testscenes GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    PPFX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PPFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PPFX_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# CPU-only tests (parsing, planning, references, image files): label "cpu". They never create a GL context.
file(GLOB PPFX_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
ppfx_test_executable(ppfx_unit_tests "cpu" ${PPFX_UNIT_TESTS})
# The image file tests write and read some files with OpenImageIO directly, as an independent witness, and the
# codec tests make fixtures ppfx never writes (palette PNGs, CMYK JPEGs, tiled or luminance/chroma EXRs,
# planar TIFFs) with the format libraries themselves.
target_link_libraries(ppfx_unit_tests PRIVATE OpenImageIO::OpenImageIO PNG::PNG JPEG::JPEG TIFF::TIFF
  OpenEXR::OpenEXR)

# Tests that need an OpenGL 4.5 context through EGL (llvmpipe here): label "gl".
file(GLOB PPFX_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
ppfx_test_executable(ppfx_gl_tests "gl" ${PPFX_GL_TESTS})

# More labels for the tests of an executable whose names match a regular expression. gtest_discover_tests
# flattens a list given in PROPERTIES (LABELS "gl;stiff" would become LABELS gl plus a stray property), so the
# labels are set by a script ctest includes after the discovered tests (as cli/CliTests.cmake does).
function(ppfx_label_tests target regex labels)
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  file(WRITE ${label_script}
    "foreach(t IN LISTS ${target}_TESTS)\n"
    "  if(t MATCHES \"${regex}\")\n"
    "    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${labels}\")\n"
    "  endif()\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endfunction()

# The stiff and extreme suite (gl/StiffSuiteGLTest.cpp, docs/stability.md): labels "gl;stiff", so
# `ctest -L stiff` runs just that layer.
ppfx_label_tests(ppfx_gl_tests "/StiffSuite" "gl;stiff")

# End-to-end tests of the ppfx command: each script in cli/ is one CTest test.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/CliTests.cmake OPTIONAL)

# The quick benchmark (bench/bench.py --quick, docs/performance.md): ppfx's times beside those of the peers that
# are installed, printed as a table; label "bench". It fails only when a ppfx command fails, never on a timing.
# RUN_SERIAL: alone, so that the printed numbers are not those of a machine busy with the other tests.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_quick
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/bench.py --quick --ppfx $<TARGET_FILE:ppfx>
      --work ${CMAKE_BINARY_DIR}/bench-quick)
  set_tests_properties(bench_quick PROPERTIES LABELS "bench" TIMEOUT 300 RUN_SERIAL TRUE)
else()
  message(STATUS "python3 not found: the quick benchmark test (label bench) is not added")
endif()
