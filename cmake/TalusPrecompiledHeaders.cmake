# talus_precompile_standard_headers(TARGET): the standard headers most sources of the core and the
# workflow library include, parsed once (about half of a source's compile time was parsing them).
# Never a project header: a source still has to include what it uses. TALUS_PRECOMPILE_HEADERS=OFF
# builds without, which shows a missing standard include (README, "Building").
function(talus_precompile_standard_headers target)
  if(TALUS_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE <algorithm> <array> <cmath> <cstdint> <cstdio> <filesystem>
                              <fstream> <functional> <map> <memory> <optional> <set> <sstream> <string>
                              <vector> <iostream> <limits> <numbers> <stdexcept>)
  endif()
endfunction()
