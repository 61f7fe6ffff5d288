# `cmake --install BUILD --prefix P` puts the binary in P/bin, the engine library and its
# package files in P/lib (find_package(rdem) gives rdem::core), the headers under
# P/include/rdem (included as "simulation/simulation.hpp") and the tools the commands start
# under P/share/rdem/tools.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS rdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rdem_core EXPORT rdemTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set_target_properties(rdem_core PROPERTIES EXPORT_NAME core)
install(EXPORT rdemTargets NAMESPACE rdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rdem)
# The engine's headers; app/ is the command line and not part of the library.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rdem
        FILES_MATCHING PATTERN "*.hpp" PATTERN "app" EXCLUDE)
install(FILES ${RDEM_TOOLS} DESTINATION ${CMAKE_INSTALL_DATADIR}/rdem/tools)

configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/rdemConfig.cmake.in
  ${CMAKE_BINARY_DIR}/rdemConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rdem)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/rdemConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/rdemConfig.cmake ${CMAKE_BINARY_DIR}/rdemConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rdem)
