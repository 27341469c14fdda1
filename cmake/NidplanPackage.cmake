# What `cmake --install` puts under the prefix: the public headers (include/nidplan; the private
# headers beside the sources stay behind), the module libraries (NidplanModule.cmake), the
# nidplan program, the shipped primitives and domains (share/nidplan), and the CMake package
# that find_package(nidplan) reads.

include(CMakePackageConfigHelpers)

set(NIDPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/nidplan)
set(NIDPLAN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/nidplan)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/nidplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS nidplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# the primitives name their domain as ../domains/..., so both go side by side
install(DIRECTORY ${PROJECT_SOURCE_DIR}/primitives ${PROJECT_SOURCE_DIR}/domains
        DESTINATION ${NIDPLAN_INSTALL_DATADIR})

install(EXPORT nidplanTargets NAMESPACE nidplan:: DESTINATION ${NIDPLAN_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/nidplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/nidplanConfig.cmake
                              INSTALL_DESTINATION ${NIDPLAN_INSTALL_CMAKEDIR}
                              PATH_VARS NIDPLAN_INSTALL_DATADIR)
# 0.x: a minor version may break the interface
write_basic_package_version_file(${PROJECT_BINARY_DIR}/nidplanConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/nidplanConfig.cmake
              ${PROJECT_BINARY_DIR}/nidplanConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/NidplanLibraryDependencies.cmake
        DESTINATION ${NIDPLAN_INSTALL_CMAKEDIR})
