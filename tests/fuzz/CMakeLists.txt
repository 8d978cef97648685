# libFuzzer targets (tests/fuzz/README.md): built only with -DPPFX_FUZZ=ON and clang, whose flags must give
# the whole build -fsanitize=fuzzer-no-link,address,undefined (tests/fuzz/run.sh configures that).
foreach(target ChainParser MaterialParser ShaderSource SceneRendererFile ImageFile)
  add_executable(ppfx_fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz${target}.cpp)
  target_link_libraries(ppfx_fuzz_${target} PRIVATE ppfx_core)
  target_compile_definitions(ppfx_fuzz_${target} PRIVATE PPFX_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(ppfx_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The scene-renderer file's parser and the two tables it reads are compiled into their target instead of
# linking ppfx_deferred: the rest of that library (GL passes, glTF scenes) is not needed, and building it with
# the sanitizers would add its 52 files to every fuzz build.
target_sources(ppfx_fuzz_SceneRendererFile PRIVATE
  ${PROJECT_SOURCE_DIR}/deferred/renderer/RendererFile.cpp
  ${PROJECT_SOURCE_DIR}/deferred/renderer/PassCatalogue.cpp
  ${PROJECT_SOURCE_DIR}/deferred/renderer/GBufferLayout.cpp)
target_include_directories(ppfx_fuzz_SceneRendererFile PRIVATE ${PROJECT_SOURCE_DIR}/deferred)
target_link_libraries(ppfx_fuzz_SceneRendererFile PRIVATE pugixml::pugixml)

# The image seeds' writer (MakeImageSeeds.cpp): a plain program, run by hand when the seeds change.
add_executable(ppfx_fuzz_make_image_seeds ${CMAKE_CURRENT_SOURCE_DIR}/MakeImageSeeds.cpp)
target_link_libraries(ppfx_fuzz_make_image_seeds PRIVATE ppfx_core)
