# The SDK: the C ABI header and header-only C++ helpers, installed with a CMake package.
add_library(talus_sdk INTERFACE)
add_library(Talus::sdk ALIAS talus_sdk)
target_include_directories(talus_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(talus_sdk INTERFACE cxx_std_20)
set_target_properties(talus_sdk PROPERTIES EXPORT_NAME sdk)
include(TalusAddPlugin)

install(DIRECTORY include/talus DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS talus_sdk EXPORT TalusSDKTargets)
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/TalusSDK)
install(EXPORT TalusSDKTargets NAMESPACE Talus:: DESTINATION ${config_dir})
# The ABI version the package announces, read from the header that defines it.
foreach(part MAJOR MINOR)
  file(STRINGS include/talus/abi.h line REGEX "^#define TALUS_ABI_VERSION_${part} [0-9]+")
  string(REGEX REPLACE ".* ([0-9]+)$" "\\1" TALUS_ABI_VERSION_${part} "${line}")
endforeach()
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/TalusSDKConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/TalusSDKConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TalusSDKConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TalusSDKConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/TalusSDKConfigVersion.cmake cmake/TalusAddPlugin.cmake
  DESTINATION ${config_dir})
install(DIRECTORY examples DESTINATION ${CMAKE_INSTALL_DATADIR}/talus/sdk)

