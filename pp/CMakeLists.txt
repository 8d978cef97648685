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
target_link_libraries(ppfx_core
  PUBLIC glm::glm fmt::fmt
  PRIVATE pugixml::pugixml OpenImageIO::OpenImageIO OpenGL::OpenGL OpenGL::EGL nlohmann_json::nlohmann_json)
# Where the shipped materials and shaders live when no --data-dir / PPFX_DATA_DIR says otherwise.
target_compile_definitions(ppfx_core PRIVATE PPFX_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB PPFX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(ppfx ${PPFX_CLI_SOURCES})
target_link_libraries(ppfx PRIVATE ppfx_core ppfx_effects ppfx_deferred CLI11::CLI11 nlohmann_json::nlohmann_json)
