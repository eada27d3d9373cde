talus_add_test(test_ligament_curve_material SOURCES ligament_curve_test.cpp)

# The VIVA+ knee ligament curves are the repository's reference data
# (data/tissue/vivaplus_knee_ligament_force_elongation.csv, found through models/reference_data).
talus_add_test(test_vivaplus_knee_ligaments SOURCES vivaplus_knee_test.cpp)
target_link_libraries(test_vivaplus_knee_ligaments PRIVATE talus_reference_data)
