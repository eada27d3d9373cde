# The knee four-point valgus bending case: a deck generator and its post-processing.
# The ligament curves and segment lengths come from data/ (models/reference_data).
add_executable(talus_knee_deck knee_deck.cpp knee_ligaments.cpp knee_landmarks.cpp)
target_link_libraries(talus_knee_deck PRIVATE talus_reference_data)
set_target_properties(talus_knee_deck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_executable(talus_knee_summary knee_summary.cpp)
target_link_libraries(talus_knee_summary PRIVATE talus_sdk nlohmann_json::nlohmann_json)
set_target_properties(talus_knee_summary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS talus_knee_deck talus_knee_summary RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# What scripts/setup-and-run builds: the solver, the knee tools and the plugins the deck uses.
add_custom_target(talus_knee_case)
add_dependencies(talus_knee_case talus talus_knee_deck talus_knee_summary talus_element_hex8 talus_element_discrete
                 talus_material_elastic talus_material_ligament_curve talus_material_ligament_blankevoort
                 talus_contact_penalty talus_injury_ligament_rupture talus_injury_bending_moment)
if(TALUS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
