# ppfx-view: the viewer (GLFW window, Dear ImGui panels) on the engine's own chain path.
find_package(glfw3 CONFIG REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_executable(ppfx-view
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Viewer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ChainSession.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Script.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/SceneSource.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ParameterSaver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ControllerSaver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/TextFile.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Tuning.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/PanelLayout.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/PanelMeter.cpp
  ${PROJECT_SOURCE_DIR}/pp/cli/SizeOption.cpp)
target_include_directories(ppfx-view PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ppfx-view PRIVATE ppfx_core ppfx_effects ppfx_deferred glfw PkgConfig::IMGUI OpenGL::OpenGL
  CLI11::CLI11 nlohmann_json::nlohmann_json)
