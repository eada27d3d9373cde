# Plugin loading tests: deliberately good and broken plugins, each a small shared module built
# like any third-party plugin with talus_add_plugin(), and one gtest program that loads them.
# The modules go to their own folder, never next to the built-in plugins, so no other test
# (nor `talus`) ever loads them by accident; they are not installed.
set(test_plugin_directory ${CMAKE_BINARY_DIR}/tests/test_plugins)

# Module name -> source. The library file is lib<name>.so in ${test_plugin_directory}.
set(test_plugins
  talus_test_good_material:good_material_plugin.cpp
  talus_test_abi_major_mismatch:abi_major_mismatch_plugin.cpp
  talus_test_abi_minor_newer:abi_minor_newer_plugin.cpp
  talus_test_no_entry:no_entry_plugin.cpp
  talus_test_init_failure:init_failure_plugin.cpp
  talus_test_init_throws:init_throws_plugin.cpp
  talus_test_duplicate_kind_name:duplicate_kind_name_plugin.cpp
  talus_test_duplicate_keyword:duplicate_keyword_plugin.cpp
  talus_test_parameter_without_doc:parameter_without_doc_plugin.cpp
  talus_test_unknown_dimension:unknown_dimension_plugin.cpp
  talus_test_missing_properties:missing_properties_plugin.cpp
  talus_test_throwing_material:throwing_material_plugin.cpp
  talus_test_element_families:element_families_plugin.cpp
  talus_test_truncated_tensor_state:truncated_tensor_state_plugin.cpp)

set(test_plugin_targets)
foreach(item IN LISTS test_plugins)
  string(REPLACE ":" ";" pair ${item})
  list(GET pair 0 plugin_name)
  list(GET pair 1 plugin_source)
  talus_add_plugin(${plugin_name} SOURCES ${plugin_source} OUTPUT_DIRECTORY ${test_plugin_directory})
  list(APPEND test_plugin_targets ${plugin_name})
endforeach()

talus_add_test(test_plugin_loading SOURCES plugin_loading_test.cpp)
target_compile_definitions(test_plugin_loading PRIVATE
  TALUS_TEST_PLUGIN_DIRECTORY="${test_plugin_directory}")
# dlopen/dlerror: the DLOPEN_FAILED case compares the loader's message with dlerror's own text.
target_link_libraries(test_plugin_loading PRIVATE ${CMAKE_DL_LIBS})
# The test loads the modules and the built-in plugins at run time; build them first.
add_dependencies(test_plugin_loading ${test_plugin_targets}
  talus_material_elastic talus_element_hex8 talus_example_neo_hookean)

talus_add_test(test_element_families SOURCES element_families_test.cpp)
target_compile_definitions(test_element_families PRIVATE TALUS_TEST_PLUGIN_DIRECTORY="${test_plugin_directory}")
add_dependencies(test_element_families talus_test_element_families talus_material_elastic talus_element_hex8)

# A plugin of the previous minor ABI, 1.3: plain C against the frozen header in abi_1_3/ (not the
# SDK), as a third party's plugin built before 1.4 is. test_plugin_loading loads and runs it.
# Built twice: as it is, and with a kind whose density is misnamed (refused by the 1.3 rule).
foreach(variant abi_1_3_material abi_1_3_without_density)
  add_library(talus_test_${variant} MODULE abi_1_3_material_plugin.c)
  target_include_directories(talus_test_${variant} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi_1_3)
  set_target_properties(talus_test_${variant} PROPERTIES C_STANDARD 11 C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${test_plugin_directory})
  target_link_libraries(talus_test_${variant} PRIVATE m)
  target_link_options(talus_test_${variant} PRIVATE "LINKER:--no-undefined")
  add_dependencies(test_plugin_loading talus_test_${variant})
endforeach()
target_compile_definitions(talus_test_abi_1_3_without_density PRIVATE TALUS_TEST_WITHOUT_DENSITY)
add_dependencies(test_plugin_loading talus_contact_penalty)
