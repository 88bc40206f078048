# `cmake --install build [--prefix P]`: every layer library (gaitkit::util ... gaitkit::pipeline),
# the headers under include/gaitkit/, the gaitkit binary, the subject files and the Snakemake
# workflow (share/gaitkit/pipelines), and lib/cmake/gaitkit/gaitkitConfig.cmake so that another
# project can `find_package(gaitkit)` and link `gaitkit::pipeline` (or any lower layer).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(gaitkit_libraries GLOBAL PROPERTY GAITKIT_LIBRARIES)
set_target_properties(gaitkit_options PROPERTIES EXPORT_NAME options)
install(TARGETS ${gaitkit_libraries} gaitkit_options
        EXPORT gaitkitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS gaitkit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/gaitkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/generated/gaitkit/source_paths.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitkit)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipelines DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitkit
        USE_SOURCE_PERMISSIONS)
install(EXPORT gaitkitTargets NAMESPACE gaitkit::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitkit)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gaitkitConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/gaitkitConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitkit)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gaitkitConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gaitkitConfig.cmake
              ${PROJECT_BINARY_DIR}/gaitkitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitkit)
