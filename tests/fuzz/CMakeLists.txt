# libFuzzer targets (tests/fuzz/README.md): built only with -DPPFX_FUZZ=ON and clang, whose flags must give
# the whole build -fsanitize=fuzzer-no-link,address,undefined (tests/fuzz/run.sh configures that).
foreach(target ChainParser MaterialParser ShaderSource)
  add_executable(ppfx_fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz${target}.cpp)
  target_link_libraries(ppfx_fuzz_${target} PRIVATE ppfx_core)
  target_compile_definitions(ppfx_fuzz_${target} PRIVATE PPFX_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(ppfx_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
