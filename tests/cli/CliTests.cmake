# End-to-end tests of the ppfx command: GoogleTest executables that run the built ppfx binary as a child
# process. Included by tests/CMakeLists.txt (so CMAKE_CURRENT_SOURCE_DIR is tests/).
#   ppfx_cli_gl_tests   apply, check --compile, explain, accuracy with a GL context   labels "cli;gl"
#   ppfx_cli_cpu_tests  usage, check, explain --no-gpu, no-GPU exit codes    labels "cli;cpu"
#   ppfx_cli_options_tests  --help against the docs, --size, --time/--frame  labels "cli;cpu"
set(PPFX_CLI_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set(PPFX_CLI_COMMON_SOURCES
  ${PPFX_CLI_TEST_DIR}/RunProcess.cpp
  ${PPFX_CLI_TEST_DIR}/CliSupport.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/TestSupport.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/TestMain.cpp)

function(ppfx_add_cli_test_executable name labels)
  list(TRANSFORM ARGN PREPEND ${PPFX_CLI_TEST_DIR}/)
  add_executable(${name} ${ARGN} ${PPFX_CLI_COMMON_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${PPFX_CLI_TEST_DIR})
  target_link_libraries(${name} PRIVATE ppfx_core nlohmann_json::nlohmann_json GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    PPFX_BINARY="$<TARGET_FILE:ppfx>"
    PPFX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PPFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PPFX_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  add_dependencies(${name} ppfx)
  gtest_discover_tests(${name} TEST_LIST ${name}_TESTS DISCOVERY_TIMEOUT 60)
  # Two labels per test: gtest_discover_tests flattens a list given in PROPERTIES (LABELS "cli;gl" would become
  # LABELS cli plus a stray property), so the labels are set by a script ctest includes after the discovered
  # tests.
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${label_script}
    "foreach(t IN LISTS ${name}_TESTS)\n"
    "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${labels}\")\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endfunction()

ppfx_add_cli_test_executable(ppfx_cli_gl_tests "cli;gl" CliGlTests.cpp EffectLibraryCliTests.cpp RenderCliTests.cpp
  NonFiniteCliTests.cpp AccuracyCliTests.cpp BatchCliTests.cpp BatchFaultCliTests.cpp GlFaultCliTests.cpp)
# The render tests write the project's scenes with ppfx-make-scenes.
target_compile_definitions(ppfx_cli_gl_tests PRIVATE PPFX_MAKE_SCENES="$<TARGET_FILE:ppfx-make-scenes>")
add_dependencies(ppfx_cli_gl_tests ppfx-make-scenes)
ppfx_add_cli_test_executable(ppfx_cli_cpu_tests "cli;cpu" CliCpuTests.cpp)
# What every program takes and what the docs say of it: each --help option in its doc's section, one rule
# for --size, --time against --frame. No GL context; the viewer only reads its options.
ppfx_add_cli_test_executable(ppfx_cli_options_tests "cli;cpu" HelpDocsTests.cpp OptionRulesCliTests.cpp)
target_compile_definitions(ppfx_cli_options_tests PRIVATE PPFX_VIEWER="$<TARGET_FILE:ppfx-view>"
  PPFX_MAKE_SCENES="$<TARGET_FILE:ppfx-make-scenes>")
add_dependencies(ppfx_cli_options_tests ppfx-view ppfx-make-scenes)

# The viewer under xvfb-run, in its scripted mode: labels "viewer;gl".
ppfx_add_cli_test_executable(ppfx_viewer_tests "viewer;gl" ViewerTests.cpp)
target_compile_definitions(ppfx_viewer_tests PRIVATE PPFX_VIEWER="$<TARGET_FILE:ppfx-view>"
  PPFX_MAKE_SCENES="$<TARGET_FILE:ppfx-make-scenes>")
add_dependencies(ppfx_viewer_tests ppfx-view ppfx-make-scenes)

# The bad-input corpus (tests/badinput): one test per case folder. Cases that need a GL context are the
# suite "Gl/" and carry "gl" instead of "cpu"; the second label script, included after the first, relabels them.
ppfx_add_cli_test_executable(ppfx_badinput_tests "cli;cpu;badinput" BadInputCliTests.cpp BadInputCase.cpp)
set(badinput_gl_labels ${CMAKE_CURRENT_BINARY_DIR}/ppfx_badinput_tests_gl_labels.cmake)
file(WRITE ${badinput_gl_labels}
  "foreach(t IN LISTS ppfx_badinput_tests_TESTS)\n"
  "  if(t MATCHES \"^Gl/\")\n"
  "    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"cli;gl;badinput\")\n"
  "  endif()\n"
  "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${badinput_gl_labels})

# docs/authoring.md run as written (its files, its commands, what they print): labels "viewer;gl".
ppfx_add_cli_test_executable(ppfx_authoring_tests "viewer;gl" AuthoringDocTests.cpp)
target_compile_definitions(ppfx_authoring_tests PRIVATE PPFX_VIEWER="$<TARGET_FILE:ppfx-view>")
add_dependencies(ppfx_authoring_tests ppfx-view)
