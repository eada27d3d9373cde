# Test helpers shared by tests/ and the plugins' own tests/ folders.
# Labels: `fast` runs in CI (ctest -L fast); `validation` are long cases run on demand.
include(GoogleTest)

add_library(talus_test_support INTERFACE)
target_include_directories(talus_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(talus_test_support INTERFACE talus_workflow GTest::gtest GTest::gtest_main
                                                   nlohmann_json::nlohmann_json)

# One precompiled header for every test program: GoogleTest and standard headers only (never a
# project header, so that no test sees a name it did not include). A test reuses it through
# REUSE_FROM, which needs the same compile flags: the host links what every test links.
add_executable(talus_test_precompiled_header ${PROJECT_SOURCE_DIR}/tests/support/precompiled_header_host.cpp)
target_link_libraries(talus_test_precompiled_header PRIVATE talus_test_support)
# Test programs compile at -O1 in every build type: the work they time-step runs in the core and
# the plugins, which keep the build type's optimisation; the tests' own code (meshes, assertions,
# GoogleTest's macros) compiled at -O3 took a third longer for no measurable gain in run time.
#
# In the sanitizer build the test programs' own code is not instrumented (it is linked with the
# sanitizer runtimes, so what it calls in the core, the plugins and the tools is checked): the
# sanitizers' instrumentation doubled the compile time of a test program, and CI runs both
# builds and a fuzzing build within its time. What is checked is the code under test, except
# header-only code a test calls directly (its heap use is still checked by the linked allocator).
# Mixing is safe with libstdc++ as long as _GLIBCXX_SANITIZE_VECTOR stays undefined (no container
# annotations).
function(talus_test_compile_options target)
  target_compile_options(${target} PRIVATE -O1)
  if(TALUS_SANITIZE)
    get_target_property(options ${target} COMPILE_OPTIONS)
    list(REMOVE_ITEM options -fsanitize=address,undefined -fno-sanitize-recover=undefined)
    set_target_properties(${target} PROPERTIES COMPILE_OPTIONS "${options}")
  endif()
endfunction()
talus_test_compile_options(talus_test_precompiled_header)
target_precompile_headers(talus_test_precompiled_header PRIVATE <gtest/gtest.h> <string> <vector> <map>
                          <filesystem> <fstream> <sstream> <cmath> <algorithm>)

# talus_add_test(NAME SOURCES ... [LABELS ...]) builds one gtest program and registers its cases.
function(talus_add_test name)
  cmake_parse_arguments(TEST "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${TEST_SOURCES})
  target_link_libraries(${name} PRIVATE talus_test_support)
  talus_test_compile_options(${name})  # as the precompiled header (its flags must match)
  target_precompile_headers(${name} REUSE_FROM talus_test_precompiled_header)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(NOT TEST_LABELS)
    set(TEST_LABELS fast)
  endif()
  # A case whose name ends in "Validation" is long: it is not registered here (so the fast set
  # neither runs nor skips it) but by an add_test of its own with the label validation.
  gtest_discover_tests(${name} PROPERTIES LABELS "${TEST_LABELS}" DISCOVERY_TIMEOUT 60
                       TEST_FILTER "-*Validation")
endfunction()
