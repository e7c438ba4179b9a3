# Compiler settings shared by every FlexBeam target.

# Debian's Simbody 3.7 is built with assertions on, and SimTK::CacheEntryInfo has members that
# exist only when NDEBUG is undefined. A client compiled with -DNDEBUG (CMake's Release and
# RelWithDebInfo default) therefore disagrees with the library about that class's layout and
# crashes in realizeTopology when it allocates a cache entry. Strip NDEBUG from every
# configuration; include/flexbeam/BuildCheck.h refuses to compile if it comes back.
foreach(config_flags CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO
                     CMAKE_CXX_FLAGS_MINSIZEREL CMAKE_CXX_FLAGS_DEBUG)
  string(REGEX REPLACE "(^| )[-/]D *NDEBUG($| )" " " ${config_flags} "${${config_flags}}")
endforeach()

function(flexbeam_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(FLEXBEAM_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
