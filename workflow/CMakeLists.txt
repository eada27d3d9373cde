# libtalus_workflow: what runs around the solver: studies (reading, overrides, runs, index),
# injury evaluation (channels, units, criteria, injury.json), the ISO/TS 18571 rating, the report
# declaration, and the material-point driver of `talus material-test` and calibration. It links
# the core; the core never includes it (docs/architecture.md).
add_library(talus_workflow SHARED
  src/study/study_reader.cpp
  src/study/study_overrides.cpp
  src/study/study_runs.cpp
  src/study/study_runner.cpp
  src/study/study_index.cpp
  src/study/study_report_section.cpp
  src/study/report_declaration.cpp
  src/study/study_sensors.cpp
  src/injury/channel_table.cpp
  src/injury/injury_evaluation.cpp
  src/injury/injury_spec_reader.cpp
  src/injury/run_injury.cpp
  src/rating/iso18571.cpp
  src/material/material_point_driver.cpp
  src/material/curve_table.cpp)
target_include_directories(talus_workflow PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(talus_workflow PUBLIC talus_core PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
install(TARGETS talus_workflow LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
talus_precompile_standard_headers(talus_workflow)
