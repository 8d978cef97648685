find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# CPU-only tests (parsing, planning, references, image files): label "cpu". They never create a GL context.
file(GLOB PPFX_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(ppfx_unit_tests ${PPFX_UNIT_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/support/TestSupport.cpp)
target_include_directories(ppfx_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(ppfx_unit_tests PRIVATE ppfx_core ppfx_effects GTest::gtest_main)
target_compile_definitions(ppfx_unit_tests PRIVATE
  PPFX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PPFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PPFX_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(ppfx_unit_tests PROPERTIES LABELS "cpu" DISCOVERY_TIMEOUT 60)

# Tests that need an OpenGL 4.5 context through EGL (llvmpipe here): label "gl".
file(GLOB PPFX_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
if(PPFX_GL_TESTS)
  add_executable(ppfx_gl_tests ${PPFX_GL_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/support/TestSupport.cpp)
  target_include_directories(ppfx_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(ppfx_gl_tests PRIVATE ppfx_core ppfx_effects GTest::gtest_main)
  target_compile_definitions(ppfx_gl_tests PRIVATE
    PPFX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PPFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PPFX_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(ppfx_gl_tests PROPERTIES LABELS "gl" DISCOVERY_TIMEOUT 60)
endif()

# End-to-end tests of the ppfx command: each script in cli/ is one CTest test.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/CliTests.cmake OPTIONAL)
