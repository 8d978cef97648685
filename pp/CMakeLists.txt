# The engine library: one folder per stage (base, format, plan, gpu, image, runtime, reference), the accuracy
# report (accuracy) and the CLI.
file(GLOB PPFX_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/base/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/format/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shader/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/*.cpp)

add_library(ppfx_core STATIC ${PPFX_CORE_SOURCES})
target_include_directories(ppfx_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Image files go through their own libraries (image/PngCodec.cpp and beside); OpenImageIO is not linked: its
# Debian build pulls in about 260 shared libraries, which cost every process 0.3 s at start.
target_link_libraries(ppfx_core
  PUBLIC glm::glm fmt::fmt
  PRIVATE pugixml::pugixml PNG::PNG JPEG::JPEG TIFF::TIFF OpenEXR::OpenEXR OpenGL::OpenGL OpenGL::EGL
    nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Where the shipped materials and shaders live when no --data-dir / PPFX_DATA_DIR says otherwise.
target_compile_definitions(ppfx_core PRIVATE PPFX_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")

# The formats without a codec of their own (Radiance HDR, exotic TIFF variants) go through OpenImageIO in this
# module, which ppfx loads with dlopen on first use (image/OiioModule.h): next to the executable, where the
# build puts it beside ppfx, or where this build wrote it (for the test executables and the viewer).
add_library(ppfx_oiio MODULE ${CMAKE_CURRENT_SOURCE_DIR}/image/oiio/OiioBridgeModule.cpp)
target_include_directories(ppfx_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppfx_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(ppfx_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(ppfx_core ppfx_oiio)
target_compile_definitions(ppfx_core PRIVATE PPFX_OIIO_MODULE_BUILD_PATH="$<TARGET_FILE:ppfx_oiio>")

file(GLOB PPFX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(ppfx ${PPFX_CLI_SOURCES})
target_link_libraries(ppfx PRIVATE ppfx_core ppfx_effects ppfx_deferred CLI11::CLI11 nlohmann_json::nlohmann_json)
