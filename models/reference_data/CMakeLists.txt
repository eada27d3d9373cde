# The reference data of data/, found at run time beside the program (reference_data.hpp).
add_library(talus_reference_data STATIC reference_data.cpp)
target_include_directories(talus_reference_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The build tree mirrors the installed layout: build/share/talus/data is a link to data/, as
# share/talus/data is data/ installed. Nothing outside the repository is named.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/talus)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/share/talus/data SYMBOLIC)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/talus/data)
