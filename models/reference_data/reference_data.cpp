// Finding data/ beside the running program; see reference_data.hpp.
#include "reference_data.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace talus::reference_data {

std::filesystem::path directory() {
  if (const char* named = std::getenv(directory_variable); named != nullptr && *named != '\0') {
    const std::filesystem::path folder(named);
    if (!std::filesystem::is_directory(folder))
      throw std::runtime_error(std::string(directory_variable) + " names " + folder.string() +
                               ", which is not a folder");
    return folder;
  }
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error)
    throw std::runtime_error("cannot locate the running program (/proc/self/exe: " + error.message() +
                             ") to find the reference data; set " + directory_variable);
  const std::filesystem::path folder = (program.parent_path() / TALUS_DATA_FROM_PROGRAMS).lexically_normal();
  if (!std::filesystem::is_directory(folder))
    throw std::runtime_error("the reference data folder " + folder.string() +
                             " does not exist (it is the repository's data/, installed or linked "
                             "into the build tree by CMake); set " +
                             directory_variable + " to another copy");
  return folder;
}

std::filesystem::path file(const std::string& relative) {
  const std::filesystem::path path = directory() / relative;
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("the reference data file " + path.string() + " does not exist");
  return path;
}

}  // namespace talus::reference_data
