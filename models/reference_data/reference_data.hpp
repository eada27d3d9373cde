// Where the reference data of data/ (ligament curves, anthropometry, PMHS corridors, bone tests)
// is found at run time, so that a model generator or a test needs no path from the build.
#pragma once

#include <filesystem>
#include <string>

namespace talus::reference_data {

/// The environment variable that names another reference data folder (same layout as data/).
inline constexpr const char* directory_variable = "TALUS_DATA_DIRECTORY";

/// The reference data folder: $TALUS_DATA_DIRECTORY when it is set, otherwise
/// <folder of the running program>/../share/talus/data (the path from the installed programs to
/// the installed data, as CMake's install layout gives it), which is where `cmake --install` puts
/// data/ and where the build tree links it (build/bin/ and build/tests/ both sit beside
/// build/share/). Throws std::runtime_error naming the places it looked when none exists.
std::filesystem::path directory();

/// `relative` (for example "tissue/vivaplus_knee_ligament_force_elongation.csv") inside
/// directory(). Throws std::runtime_error naming the file when it does not exist.
std::filesystem::path file(const std::string& relative);

}  // namespace talus::reference_data
