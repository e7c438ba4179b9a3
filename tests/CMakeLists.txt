find_package(GTest REQUIRED)
include(GoogleTest)

# Tests of the beam mathematics may use the model's internal headers (plugin/model).
function(flexbeam_model_test name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/plugin/model
                                             ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE flexbeam_model GTest::gtest_main)
  flexbeam_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

flexbeam_model_test(test_beam_section)
flexbeam_model_test(test_finite_elements)
flexbeam_model_test(test_craig_bampton)
flexbeam_model_test(test_free_tip_modes)
flexbeam_model_test(test_cantilever_modes)
flexbeam_model_test(test_linear_statics)
flexbeam_model_test(test_invariants)
flexbeam_model_test(test_second_order_kinematics)
flexbeam_model_test(test_centrifugal_stiffening)
flexbeam_model_test(test_beam_dynamics)
flexbeam_model_test(test_api_fuzz)
flexbeam_model_test(test_blade_sections)
flexbeam_model_test(test_higher_order_field)
flexbeam_model_test(test_station_table_defects)
flexbeam_model_test(test_station_table_properties)

# The build must refuse -DNDEBUG (flexbeam/BuildCheck.h): compiling this object must fail.
add_library(ndebug_must_not_compile OBJECT EXCLUDE_FROM_ALL ndebug_must_not_compile.cpp)
target_link_libraries(ndebug_must_not_compile PRIVATE flexbeam_model)
target_compile_definitions(ndebug_must_not_compile PRIVATE NDEBUG)
add_test(NAME build_refuses_NDEBUG
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ndebug_must_not_compile)
set_tests_properties(build_refuses_NDEBUG PROPERTIES WILL_FAIL TRUE)

# Tests of the Simbody element.
function(flexbeam_simbody_test name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/plugin/model
                                             ${PROJECT_SOURCE_DIR}/plugin/simbody
                                             ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE flexbeam GTest::gtest_main)
  flexbeam_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

flexbeam_simbody_test(test_coupling_equivalence)
flexbeam_simbody_test(test_free_tip_beam)
flexbeam_simbody_test(test_cantilever_beam)
flexbeam_simbody_test(test_tree_joint_solve)
flexbeam_simbody_test(test_flexible_beam)
flexbeam_simbody_test(test_inextensible)
flexbeam_simbody_test(test_statics_gradient)
flexbeam_simbody_test(test_input_validation)
flexbeam_simbody_test(test_api_fuzz_simbody)
flexbeam_simbody_test(test_reduction_options)

add_executable(test_spinup test_spinup.cpp)
target_link_libraries(test_spinup PRIVATE flexbeam_spinup GTest::gtest_main)
flexbeam_set_warnings(test_spinup)
gtest_discover_tests(test_spinup DISCOVERY_TIMEOUT 60)
flexbeam_simbody_test(test_beam_series)
flexbeam_simbody_test(test_flexible_double_pendulum)
flexbeam_simbody_test(test_distributed_load)
flexbeam_simbody_test(test_linearization)
flexbeam_simbody_test(test_solver_defects)

# The installed package works for a client project outside the source tree.
if(NOT FLEXBEAM_SANITIZE)
  add_test(NAME installed_package_consumer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_package_consumer.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

add_executable(test_princeton test_princeton.cpp)
target_link_libraries(test_princeton PRIVATE flexbeam_princeton GTest::gtest_main)
flexbeam_set_warnings(test_princeton)
gtest_discover_tests(test_princeton DISCOVERY_TIMEOUT 60)

add_executable(test_campbell test_campbell.cpp)
target_link_libraries(test_campbell PRIVATE flexbeam_campbell GTest::gtest_main)
flexbeam_set_warnings(test_campbell)
gtest_discover_tests(test_campbell DISCOVERY_TIMEOUT 60)

# The examples' command lines: output formats, bad flags, unwritable outputs.
add_test(NAME examples_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples_cli.sh ${PROJECT_BINARY_DIR})

# simbody-visualizer draws the beam (a frame rendered under Xvfb; skipped without it).
if(NOT FLEXBEAM_SANITIZE)
  add_test(NAME visualizer_frame
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/visualizer_frame.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(visualizer_frame PROPERTIES SKIP_RETURN_CODE 77)
endif()

add_executable(test_rotor test_rotor.cpp)
target_link_libraries(test_rotor PRIVATE flexbeam_rotor GTest::gtest_main)
flexbeam_set_warnings(test_rotor)
gtest_discover_tests(test_rotor DISCOVERY_TIMEOUT 60)

# Regression tests of the public-API defects of issue #29.
flexbeam_simbody_test(test_api_defects)

# A client with `using namespace SimTK;` at file scope can call the functions returning
# fixed-size Eigen types (issue #29, item 16): compiling this object must succeed.
add_library(client_using_namespace_simtk OBJECT EXCLUDE_FROM_ALL client_using_namespace_simtk.cpp)
target_link_libraries(client_using_namespace_simtk PRIVATE flexbeam)
flexbeam_set_warnings(client_using_namespace_simtk)
add_test(NAME client_using_namespace_SimTK_compiles
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
                 --target client_using_namespace_simtk)
# The same for a client of the Simbody-free ReducedBeam.h alone.
add_library(client_reduced_beam_using_namespace_simtk OBJECT EXCLUDE_FROM_ALL
            client_reduced_beam_using_namespace_simtk.cpp)
target_link_libraries(client_reduced_beam_using_namespace_simtk PRIVATE flexbeam)
flexbeam_set_warnings(client_reduced_beam_using_namespace_simtk)
add_test(NAME client_reduced_beam_using_namespace_SimTK_compiles
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
                 --target client_reduced_beam_using_namespace_simtk)

# The examples refuse models that take minutes to build, with the reason (issue #29).
add_executable(test_example_limits test_example_limits.cpp)
target_link_libraries(test_example_limits PRIVATE flexbeam_campbell flexbeam_rotor
                                                  GTest::gtest_main)
flexbeam_set_warnings(test_example_limits)
gtest_discover_tests(test_example_limits DISCOVERY_TIMEOUT 60)
