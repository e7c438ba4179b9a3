# Bundled examples; each executable is named like its folder.

# What every example shares: the command-line parser, the atomic output file, the report loop.
add_library(flexbeam_examples_common STATIC common/CommandLine.cpp common/AtomicOutputFile.cpp
                                            common/ReportLoop.cpp common/Visualization.cpp)
target_include_directories(flexbeam_examples_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(flexbeam_examples_common PUBLIC flexbeam)
flexbeam_set_warnings(flexbeam_examples_common)

add_library(flexbeam_spinup STATIC spinup/SpinUp.cpp)
target_include_directories(flexbeam_spinup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/spinup)
target_link_libraries(flexbeam_spinup PUBLIC flexbeam_examples_common)
flexbeam_set_warnings(flexbeam_spinup)

add_executable(spinup spinup/main.cpp)
target_link_libraries(spinup PRIVATE flexbeam_spinup)
set_target_properties(spinup PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/spinup)
flexbeam_set_warnings(spinup)

add_library(flexbeam_princeton STATIC princeton/Princeton.cpp)
target_include_directories(flexbeam_princeton PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/princeton)
target_link_libraries(flexbeam_princeton PUBLIC flexbeam_examples_common)
flexbeam_set_warnings(flexbeam_princeton)

add_executable(princeton princeton/main.cpp)
target_link_libraries(princeton PRIVATE flexbeam_princeton)
set_target_properties(princeton PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/princeton)
flexbeam_set_warnings(princeton)

add_library(flexbeam_campbell STATIC campbell/Campbell.cpp)
target_include_directories(flexbeam_campbell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/campbell)
target_link_libraries(flexbeam_campbell PUBLIC flexbeam_examples_common)
flexbeam_set_warnings(flexbeam_campbell)

add_executable(campbell campbell/main.cpp)
target_link_libraries(campbell PRIVATE flexbeam_campbell)
set_target_properties(campbell PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/campbell)
flexbeam_set_warnings(campbell)

add_executable(flexible_arm flexible_arm/main.cpp)
target_link_libraries(flexible_arm PRIVATE flexbeam_examples_common)
set_target_properties(flexible_arm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/flexible_arm)
flexbeam_set_warnings(flexible_arm)

add_library(flexbeam_rotor STATIC rotor/Rotor.cpp)
target_include_directories(flexbeam_rotor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/rotor)
target_link_libraries(flexbeam_rotor PUBLIC flexbeam_examples_common)
# The blade table shipped with the example: the default of --table and the tests' input.
target_compile_definitions(flexbeam_rotor PUBLIC
                           FLEXBEAM_ROTOR_BLADE_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/rotor/blade.csv")
flexbeam_set_warnings(flexbeam_rotor)

add_executable(rotor rotor/main.cpp)
target_link_libraries(rotor PRIVATE flexbeam_rotor)
set_target_properties(rotor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/rotor)
flexbeam_set_warnings(rotor)
