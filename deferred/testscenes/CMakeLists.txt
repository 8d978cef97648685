# The project's own glTF test scenes, written with tinygltf (Debian's libtinygltf, which holds the writer):
# a small writer, primitive shapes, generated textures and the named scenes that tests and benchmarks load.
file(GLOB PPFX_TESTSCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ppfx_testscenes STATIC ${PPFX_TESTSCENES_SOURCES})
# Headers include "testscenes/..." through ppfx_deferred's include folder; GltfWriter.h exposes
# tinygltf::Model, so tinygltf is public too.
target_link_libraries(ppfx_testscenes PUBLIC ppfx_deferred TinyGLTF::TinyGLTF)

add_executable(ppfx-make-scenes ${CMAKE_CURRENT_SOURCE_DIR}/tools/MakeScenes.cpp)
target_link_libraries(ppfx-make-scenes PRIVATE ppfx_testscenes)
