cmake_minimum_required(VERSION 3.16)
project(FlexBeam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEXBEAM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLEXBEAM_BUILD_BENCHMARKS "Build the on-demand benchmarks (benchmarks/)" ON)
option(FLEXBEAM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(FLEXBEAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BUILD_SHARED_LIBS "Build shared libraries (OFF: static)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(FlexBeamCompilerSettings)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody 3.7 REQUIRED)

# NDEBUG stays undefined (cmake/FlexBeamCompilerSettings.cmake), which would also keep Eigen's
# index and size assertions in every coefficient access of the libraries' small-matrix
# arithmetic. EIGEN_NO_DEBUG turns off only those; the sanitizer build keeps them as a check.
# Inputs are validated by the libraries themselves (README, "Limits and errors"), not by Eigen.
function(flexbeam_set_eigen_checks target)
  if(NOT FLEXBEAM_SANITIZE)
    target_compile_definitions(${target} PRIVATE EIGEN_NO_DEBUG)
  endif()
endfunction()

if(FLEXBEAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layer 1: the beam mathematics, free of Simbody (docs/theory.md).
add_library(flexbeam_model
  plugin/model/BeamSection.cpp
  plugin/model/ReferenceSection.cpp
  plugin/model/BeamStationTable.cpp
  plugin/model/FiniteElementMesh.cpp
  plugin/model/ModalAnalysis.cpp
  plugin/model/CraigBampton.cpp
  plugin/model/CantileverModes.cpp
  plugin/model/FreeTipModes.cpp
  plugin/model/SecondOrderField.cpp
  plugin/model/SecondOrderKinematics.cpp
  plugin/model/PlanarHigherOrderField.cpp
  plugin/model/MonomialBasis.cpp
  plugin/model/InertiaInvariants.cpp
  plugin/model/InertiaEvaluation.cpp
  plugin/model/TipPoseMap.cpp
  plugin/model/ReductionOptions.cpp
  plugin/model/ReducedBeam.cpp)
target_include_directories(flexbeam_model
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plugin/model)
target_link_libraries(flexbeam_model PUBLIC Eigen3::Eigen)
set_target_properties(flexbeam_model PROPERTIES POSITION_INDEPENDENT_CODE ON
                      EXPORT_NAME Model OUTPUT_NAME flexbeam_model)
flexbeam_set_warnings(flexbeam_model)
flexbeam_set_eigen_checks(flexbeam_model)

# Layer 2: the Simbody element (docs/simbody.md).
add_library(flexbeam
  plugin/simbody/FlexibleBeamSubsystem.cpp
  plugin/simbody/TreeJointSolve.cpp
  plugin/simbody/BeamElement.cpp
  plugin/simbody/FlexibleBeam.cpp
  plugin/simbody/FlexibleBeamSeries.cpp
  plugin/simbody/StaticEquilibrium.cpp
  plugin/simbody/StaticsProblem.cpp
  plugin/simbody/Linearization.cpp
  plugin/simbody/LinearizationProblem.cpp
  plugin/simbody/FlexibleBeamModes.cpp
  plugin/simbody/SpinUpMotion.cpp)
target_include_directories(flexbeam
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plugin/simbody ${CMAKE_CURRENT_SOURCE_DIR}/plugin/model)
# Threads: flexbeam/ParallelSweep.h runs points on std::thread.
find_package(Threads REQUIRED)
target_link_libraries(flexbeam PUBLIC flexbeam_model SimTKsimbody SimTKmath SimTKcommon Threads::Threads)
# Clients inherit -UNDEBUG: a Release client of Debian's Simbody 3.7 must not define NDEBUG
# (cmake/FlexBeamCompilerSettings.cmake says why); it comes after CMake's -DNDEBUG, so it wins.
target_compile_options(flexbeam INTERFACE -UNDEBUG)
set_target_properties(flexbeam PROPERTIES EXPORT_NAME FlexBeam
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
set_target_properties(flexbeam_model PROPERTIES
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
flexbeam_set_warnings(flexbeam)
flexbeam_set_eigen_checks(flexbeam)
add_library(FlexBeam::FlexBeam ALIAS flexbeam)

include(FlexBeamInstall)

add_subdirectory(examples)

if(FLEXBEAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FLEXBEAM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# API reference of the public headers: cmake --build build --target docs (needs doxygen; a
# documentation warning fails the build).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
                    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                    COMMENT "API reference in ${PROJECT_BINARY_DIR}/docs/html" VERBATIM)
endif()
