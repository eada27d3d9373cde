# The report and comparison pages (talus report, talus compare), a library so that tests link it.
add_library(talus_report STATIC report/svg_plot.cpp report/html_page.cpp
  report/run_results.cpp report/response_curve.cpp report/run_page.cpp report/study_page.cpp
  report/comparison.cpp)
target_include_directories(talus_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(talus_report PUBLIC talus_workflow nlohmann_json::nlohmann_json)

add_executable(talus main.cpp run_command.cpp check_command.cpp plugins_command.cpp study_command.cpp
  material_test_command.cpp injury_command.cpp
  rate_command.cpp report_command.cpp compare_command.cpp)
target_link_libraries(talus PRIVATE talus_workflow talus_report Boost::program_options nlohmann_json::nlohmann_json)
set_target_properties(talus PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
install(TARGETS talus RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
