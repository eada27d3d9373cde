# SDK consumer test: installs this build to a temporary prefix, builds the neo-Hookean and the
# Tibia Index examples out of tree against the installed TalusSDK package, loads the first and
# checks one element against the analytic stress, and evaluates the second on a run. The test drives cmake itself, so it needs to know the tools and folders.
talus_add_test(test_sdk_consumer SOURCES sdk_consumer_test.cpp LABELS fast)
target_compile_definitions(test_sdk_consumer PRIVATE
  TALUS_BINARY_DIRECTORY="${CMAKE_BINARY_DIR}"
  TALUS_SOURCE_DIRECTORY="${PROJECT_SOURCE_DIR}"
  TALUS_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
  TALUS_INSTALL_INCLUDEDIR="${CMAKE_INSTALL_INCLUDEDIR}"
  TALUS_CMAKE_COMMAND="${CMAKE_COMMAND}"
  TALUS_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
  TALUS_CMAKE_MAKE_PROGRAM="${CMAKE_MAKE_PROGRAM}"
  TALUS_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  TALUS_EXECUTABLE="$<TARGET_FILE:talus>")
# `cmake --install` copies what the build made, so everything installed must be built before
# the test runs: the core, the built-in plugins and the command line.
add_dependencies(test_sdk_consumer
  talus_core talus_workflow talus_material_elastic talus_element_hex8 talus_example_neo_hookean talus
  talus_knee_deck talus_knee_summary)
