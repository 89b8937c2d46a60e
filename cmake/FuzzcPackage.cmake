# What `cmake --install` and `cpack` lay out, beside each folder's own install
# rules: the CMake package (find_package(fuzzc)), the pkg-config file, the
# language reference and editor files, and the Debian packages.
#
# The libraries are static: fuzzc's API is young and changes between minor
# versions, so an application links the version it was built against and no
# SONAME promise is made. Only fmt (shared, from Debian) is needed at link time.
include(CMakePackageConfigHelpers)
set(FUZZC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzc)

install(EXPORT fuzzcTargets NAMESPACE fuzzc:: DESTINATION ${FUZZC_INSTALL_CMAKEDIR} COMPONENT development)
configure_package_config_file(cmake/templates/fuzzcConfig.cmake.in ${PROJECT_BINARY_DIR}/fuzzcConfig.cmake
                              INSTALL_DESTINATION ${FUZZC_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API, so 0.4 accepts only 0.4.*.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fuzzcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fuzzcConfig.cmake ${PROJECT_BINARY_DIR}/fuzzcConfigVersion.cmake cmake/FuzzcGenerate.cmake
        DESTINATION ${FUZZC_INSTALL_CMAKEDIR} COMPONENT development)

file(RELATIVE_PATH FUZZC_PC_TO_PREFIX /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(cmake/templates/fuzzc.pc.in ${PROJECT_BINARY_DIR}/fuzzc.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fuzzc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT development)

# The manual, one page per topic (the README is the repository's front page).
file(GLOB manual_pages ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${manual_pages} DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzc COMPONENT tools)
install(DIRECTORY docs/editors DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzc COMPONENT tools)

# cpack -G DEB: fuzzc (the two commands, man pages, docs) and fuzzc-dev (headers,
# libraries, the CMake and pkg-config files), the run-time dependencies read off
# the binaries by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME fuzzc)
set(CPACK_PACKAGE_VENDOR "fuzzc developers")
set(CPACK_PACKAGE_CONTACT "fuzzc developers <fuzzc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "fuzzc reads fuzzy rule maps written in its .fuzzy language and turns them into flat,\n"
    "branch-free C++ evaluators; segway-sim runs the closed loops of the thesis they come from.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL tools development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME fuzzc)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME fuzzc-dev)
# What fuzzcConfig.cmake finds (find_dependency).
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "libfmt-dev, libeigen3-dev (>= 3.4)")
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
include(CPack)
cpack_add_component(tools DISPLAY_NAME "fuzzc and segway-sim")
cpack_add_component(development DISPLAY_NAME "Headers, libraries, CMake package" DEPENDS tools)
