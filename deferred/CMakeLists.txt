# The compact deferred core: glTF scenes (scene/), the image-space math shared by passes and their references
# (math/), the scene-renderer file, plan and renderer (renderer/), the GPU resources (gpu/), the passes
# (passes/) and the HDR stage shared by EndHDR (hdr/).
find_package(TinyGLTF CONFIG REQUIRED)
file(GLOB PPFX_DEFERRED_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/renderer/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hdr/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/passes/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp)
add_library(ppfx_deferred STATIC ${PPFX_DEFERRED_SOURCES})
target_include_directories(ppfx_deferred PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppfx_deferred PUBLIC ppfx_core glm::glm PRIVATE TinyGLTF::TinyGLTF pugixml::pugixml OpenGL::OpenGL nlohmann_json::nlohmann_json)
add_subdirectory(testscenes)
