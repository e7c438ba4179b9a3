# Installation: headers, the two libraries and a relocatable CMake package, so that clients
# write find_package(FlexBeam) and link FlexBeam::FlexBeam (which brings Simbody and Eigen).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FLEXBEAM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FlexBeam)

install(TARGETS flexbeam_model flexbeam EXPORT FlexBeamTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/flexbeam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT FlexBeamTargets NAMESPACE FlexBeam:: DESTINATION ${FLEXBEAM_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FlexBeamConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/FlexBeamConfig.cmake
                              INSTALL_DESTINATION ${FLEXBEAM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FlexBeamConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FlexBeamConfig.cmake
              ${PROJECT_BINARY_DIR}/FlexBeamConfigVersion.cmake
        DESTINATION ${FLEXBEAM_CMAKE_DIR})
