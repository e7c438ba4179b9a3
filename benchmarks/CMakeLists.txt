# Benchmarks: run on demand (README, "Benchmarks"); a smoke run is part of the tests.

add_library(flexbeam_rigid_chain STATIC RigidChainSpinUp.cpp SpatialBladeSpinUp.cpp
                                        RootMomentConvergence.cpp AccuracyBands.cpp TimeHistory.cpp
                                        ModalElastica.cpp FieldOrderStudy.cpp)
target_include_directories(flexbeam_rigid_chain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexbeam_rigid_chain PUBLIC flexbeam_spinup)
flexbeam_set_warnings(flexbeam_rigid_chain)

add_executable(spinup_benchmark spinup_benchmark.cpp)
target_link_libraries(spinup_benchmark PRIVATE flexbeam_rigid_chain)
flexbeam_set_warnings(spinup_benchmark)

if(FLEXBEAM_BUILD_TESTS)
  # The baseline is tested before it is trusted (its test lives with the others in tests/).
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_rigid_chain ${PROJECT_SOURCE_DIR}/tests/test_rigid_chain.cpp)
  target_link_libraries(test_rigid_chain PRIVATE flexbeam_rigid_chain GTest::gtest_main)
  flexbeam_set_warnings(test_rigid_chain)
  gtest_discover_tests(test_rigid_chain DISCOVERY_TIMEOUT 60)
  add_executable(test_spatial_blade ${PROJECT_SOURCE_DIR}/tests/test_spatial_blade.cpp)
  target_link_libraries(test_spatial_blade PRIVATE flexbeam_rigid_chain GTest::gtest_main)
  flexbeam_set_warnings(test_spatial_blade)
  gtest_discover_tests(test_spatial_blade DISCOVERY_TIMEOUT 60)
  add_executable(test_accuracy_bands ${PROJECT_SOURCE_DIR}/tests/test_accuracy_bands.cpp)
  target_link_libraries(test_accuracy_bands PRIVATE flexbeam_rigid_chain GTest::gtest_main)
  flexbeam_set_warnings(test_accuracy_bands)
  gtest_discover_tests(test_accuracy_bands DISCOVERY_TIMEOUT 60)
  add_executable(test_modal_elastica ${PROJECT_SOURCE_DIR}/tests/test_modal_elastica.cpp)
  target_link_libraries(test_modal_elastica PRIVATE flexbeam_rigid_chain GTest::gtest_main)
  flexbeam_set_warnings(test_modal_elastica)
  gtest_discover_tests(test_modal_elastica DISCOVERY_TIMEOUT 60)

  # A smoke run: every section of the benchmark runs on reduced cases and exits 0 (its numbers
  # are not checked; timing belongs to the benchmark, not to the tests).
  add_test(NAME benchmark_smoke COMMAND spinup_benchmark --quick)
  # The headline is not part of `all`; its rows and band choices run reduced too (about 10 s).
  add_test(NAME benchmark_headline_smoke COMMAND spinup_benchmark --section headline --quick)
endif()
