# fuzzc as a user installs it: `cmake --install` into an empty prefix, then
# projects and tools that see only that prefix; and the Debian packages.
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(prefix ${work}/prefix)
set(scripts ${CMAKE_CURRENT_SOURCE_DIR})
set(golden ${PROJECT_SOURCE_DIR}/tests/golden)
# The installed libraries carry no sanitizer link options; a sanitized build's
# outside projects link with the same flags as the build.
set(sanitize_flags "")
if(FUZZC_SANITIZE)
  set(sanitize_flags "-fsanitize=address,undefined")
endif()

add_test(NAME install.prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPREFIX=${prefix}
                 -P ${scripts}/install_prefix.cmake)
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP installed)

# tests/consumer: find_package(fuzzc) + fuzzc_generate(); the header's outputs are the golden map's.
# tests/embedding: links fuzzc::dsl and fuzzc::engine and reads the rule file at run time.
# tests/consumer_c: the same as C99, with fuzzc_generate(... LANG c).
foreach(project consumer embedding consumer_c)
  set(rules_argument $<STREQUAL:${project},embedding>)
  add_test(NAME install.${project}_project
           COMMAND ${CMAKE_COMMAND} -DPROJECT=${PROJECT_SOURCE_DIR}/tests/${project} -DPREFIX=${prefix}
                   -DWORK=${work}/${project} -DRULES=${PROJECT_SOURCE_DIR}/rules/segway.fuzzy
                   -DPOINTS=${golden}/segway_points.csv -DGOLDEN=${golden}/segway_map.csv "-DFLAGS=${sanitize_flags}"
                   -DRULES_ARGUMENT=${rules_argument} -P ${scripts}/outside_project.cmake)
  set_tests_properties(install.${project}_project PROPERTIES FIXTURES_REQUIRED installed)
endforeach()

# tests/consumer_fll: fuzzc_generate() on one of fuzzylite's examples (.fll); the
# header's outputs are the installed fuzzc's interpreter's, byte for byte.
add_test(NAME install.consumer_fll_project
         COMMAND ${CMAKE_COMMAND} -DPROJECT=${PROJECT_SOURCE_DIR}/tests/consumer_fll -DPREFIX=${prefix} -DWORK=${work}/consumer_fll
                 -DRULES=/usr/share/doc/fuzzylite/examples/mamdani/Laundry.fll -DPOINTS=${PROJECT_SOURCE_DIR}/tests/consumer_fll/laundry.csv
                 -DGOLDEN=eval "-DFLAGS=${sanitize_flags}" -P ${scripts}/outside_project.cmake)
set_tests_properties(install.consumer_fll_project PROPERTIES FIXTURES_REQUIRED installed)

find_program(PKG_CONFIG_EXECUTABLE pkg-config)
if(PKG_CONFIG_EXECUTABLE)
  add_test(NAME install.pkg_config
           COMMAND ${CMAKE_COMMAND} -DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE} -DCXX=${CMAKE_CXX_COMPILER} -DPREFIX=${prefix}
                   -DSOURCE=${PROJECT_SOURCE_DIR}/tests/embedding/main.cpp -DWORK=${work}/pkg_config
                   -DRULES=${PROJECT_SOURCE_DIR}/rules/segway.fuzzy -DPOINTS=${golden}/segway_points.csv
                   -DGOLDEN=${golden}/segway_map.csv "-DFLAGS=${sanitize_flags}" -P ${scripts}/pkg_config.cmake)
  set_tests_properties(install.pkg_config PROPERTIES FIXTURES_REQUIRED installed)
else()
  message(STATUS "pkg-config not found: install.pkg_config is not run")
endif()

find_program(MAN_EXECUTABLE man)
if(MAN_EXECUTABLE)
  add_test(NAME install.man_pages
           COMMAND ${CMAKE_COMMAND} -DMAN=${MAN_EXECUTABLE} -DPREFIX=${prefix} -DHELPERS=${PROJECT_SOURCE_DIR}/cmake/HelpText.cmake
                   -P ${scripts}/man_pages.cmake)
  set_tests_properties(install.man_pages PROPERTIES FIXTURES_REQUIRED installed)
else()
  message(STATUS "man not found: install.man_pages is not run")
endif()

find_program(DPKG_DEB_EXECUTABLE dpkg-deb)
find_program(DPKG_SHLIBDEPS_EXECUTABLE dpkg-shlibdeps)
if(DPKG_DEB_EXECUTABLE AND DPKG_SHLIBDEPS_EXECUTABLE)
  add_test(NAME install.debian_package
           COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DDPKG_DEB=${DPKG_DEB_EXECUTABLE} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK=${work}/deb -DVERSION=${PROJECT_VERSION} -P ${scripts}/debian_package.cmake)
  # CPack builds the preinstall target first, which may relink test binaries: alone, so no
  # test running beside it finds its executable half-written (tests run two at a time).
  set_tests_properties(install.debian_package PROPERTIES RUN_SERIAL TRUE)
else()
  message(STATUS "dpkg-deb or dpkg-shlibdeps not found (package dpkg-dev): install.debian_package is not run")
endif()
