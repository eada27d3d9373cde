# libtalus_core: data model, keyword reader, plugin host, explicit loop, results. Studies, injury
# evaluation, rating and the material-point driver are libtalus_workflow (workflow/).
add_library(talus_core SHARED
  src/model/error.cpp
  src/model/curve.cpp
  src/model/model.cpp
  src/model/material_properties.cpp
  src/model/dimensions.cpp
  src/model/units.cpp
  src/input/expression.cpp
  src/input/deck_parameters.cpp
  src/input/field_reader.cpp
  src/model/nearest_name.cpp
  src/input/keyword_reader.cpp
  src/input/card_helpers.cpp
  src/input/geometry_cards.cpp
  src/input/condition_cards.cpp
  src/input/control_cards.cpp
  src/input/cross_section_cards.cpp
  src/input/sensor_cards.cpp
  src/input/mass_cards.cpp
  src/input/rigid_wall_cards.cpp
  src/input/contact_cards.cpp
  src/input/control_contact_cards.cpp
  src/input/segment_set_cards.cpp
  src/input/element_set_cards.cpp
  src/input/material_cards.cpp
  src/input/rigid_body_cards.cpp
  src/input/joint_stiffness_cards.cpp
  src/input/inertia_cards.cpp
  src/model/rigid_material.cpp
  src/model/coordinate_systems.cpp
  src/input/element_family_cards.cpp
  src/input/deck_builder.cpp
  src/plugin/plugin_host.cpp
  src/plugin/injury_kind_validation.cpp
  src/solver/solver.cpp
  src/solver/time_loop.cpp
  src/solver/rigid_bodies.cpp
  src/solver/rigid_body_mass.cpp
  src/solver/joints.cpp
  src/solver/joint_stiffness.cpp
  src/solver/rigid_body_inertia.cpp
  src/solver/rigid_shell_beam_mass.cpp
  src/solver/rotations.cpp
  src/solver/mass_scaling.cpp
  src/solver/point_masses.cpp
  src/sensors/cross_sections.cpp
  src/sensors/node_sensors.cpp
  src/sensors/element_sensors.cpp
  src/contact/rigid_walls.cpp
  src/contact/contact_surfaces.cpp
  src/contact/contact_interfaces.cpp
  src/contact/self_contact.cpp
  src/contact/tied_contacts.cpp
  src/contact/shell_segments.cpp
  src/contact/shell_sides.cpp
  src/contact/contact_erosion.cpp
  src/contact/initial_penetration_removal.cpp
  src/contact/tie_points.cpp
  src/contact/segment_orientation.cpp
  src/solver/rigid_tied_slaves.cpp
  src/solver/rigid_body_start_acceleration.cpp
  src/output/mass_report.cpp
  src/solver/nodal_fields.cpp
  src/solver/solid_connectivity.cpp
  src/output/results.cpp
  src/output/history_output.cpp
  src/output/field_sampling.cpp
  src/output/field_output.cpp
  src/output/vtu_file.cpp
  src/output/pvd_index.cpp)
target_include_directories(talus_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(talus_core PRIVATE TALUS_VERSION_STRING="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(talus_core PRIVATE Threads::Threads)
target_link_libraries(talus_core PUBLIC Talus::sdk PRIVATE nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
install(TARGETS talus_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
talus_precompile_standard_headers(talus_core)  # cmake/TalusPrecompiledHeaders.cmake
