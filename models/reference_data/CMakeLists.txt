# The reference data of data/, found at run time beside the program (reference_data.hpp): at the
# path from the programs' folder to the installed data folder, computed here from the install
# layout (bin/ and share/ by default: ../share/talus/data).
file(RELATIVE_PATH data_from_programs "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/talus/data")
add_library(talus_reference_data STATIC reference_data.cpp)
target_include_directories(talus_reference_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(talus_reference_data PRIVATE TALUS_DATA_FROM_PROGRAMS="${data_from_programs}")

# The build tree mirrors the installed layout: build/share/talus/data is a link to data/, as
# share/talus/data is data/ installed (the test programs in build/tests/ find it the same way).
# Nothing outside the repository is named.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/talus)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/talus/data SYMBOLIC)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/talus/data)
