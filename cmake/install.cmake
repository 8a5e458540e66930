# cmake --install: the public headers, libcandela.so with its exported target candela::candela
# (lib/cmake/candela/candelaConfig.cmake), a pkg-config file (lib/pkgconfig/candela.pc), and the
# candela and candela-bench programs. Nothing installed refers to the build or source tree.
include(CMakePackageConfigHelpers)

install(TARGETS candela EXPORT candelaTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/candela DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h"
        PATTERN "distributed.h" EXCLUDE)  # libcandela_distributed is not installed yet
install(FILES ${CMAKE_BINARY_DIR}/include/candela/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/candela)
install(TARGETS candela_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(candela_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/candela)
install(EXPORT candelaTargets NAMESPACE candela:: DESTINATION ${candela_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/candelaConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/candelaConfig.cmake
                              INSTALL_DESTINATION ${candela_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/candelaConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/candelaConfig.cmake ${CMAKE_BINARY_DIR}/candelaConfigVersion.cmake
        DESTINATION ${candela_cmake_dir})

# pkg-config: paths relative to the .pc file's prefix, so a relocated install keeps working.
file(RELATIVE_PATH candela_pc_to_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${CMAKE_SOURCE_DIR}/cmake/candela.pc.in ${CMAKE_BINARY_DIR}/candela.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/candela.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
