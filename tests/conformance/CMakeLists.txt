# What an FLL file means is what fuzzylite 6 computes: the examples Debian
# ships with their .fld tables, and the library itself evaluating the same
# files live. Its own executable, since fuzzylite's tolerance is process-wide.
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h REQUIRED)
find_library(FUZZYLITE_LIBRARY fuzzylite REQUIRED)
set(FUZZYLITE_EXAMPLES_DIR /usr/share/doc/fuzzylite/examples CACHE PATH "fuzzylite's examples (Debian package fuzzylite)")

# One header case: RULES compiled to a header at build time (in SCALAR, double
# unless given), named EXAMPLE in the runner registry (header_case.cpp.in), and
# listed for the test binary and the branch-free tests; and the same as a C99 header
# (LANG c, registered as c/EXAMPLE, compiled as strict C99 by GCC and clang).
# WIDE: the case is for the binary compiled for four lanes or more (below) instead.
function(add_header_case EXAMPLE NAMESPACE RULES)
  cmake_parse_arguments(ARG "WIDE" "SCALAR" "" ${ARGN})
  if(NOT ARG_SCALAR)
    set(ARG_SCALAR double)
  endif()
  get_filename_component(stem ${RULES} NAME_WE)
  add_library(header_${NAMESPACE} INTERFACE)
  fuzzc_generate(TARGET header_${NAMESPACE} RULES ${RULES} NAMESPACE ${NAMESPACE} SCALAR ${ARG_SCALAR})
  set(HEADER ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/header_${NAMESPACE}/${stem}.hpp)
  if(NOT ARG_SCALAR STREQUAL "double")
    set(HEADER ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/header_${NAMESPACE}/${stem}_${ARG_SCALAR}.hpp)
  endif()
  configure_file(header_case.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/header_cases/${NAMESPACE}.cpp @ONLY)
  set(header_of_${NAMESPACE} ${HEADER} PARENT_SCOPE)
  if(ARG_WIDE)
    set(wide_cases ${wide_cases} ${CMAKE_CURRENT_BINARY_DIR}/header_cases/${NAMESPACE}.cpp PARENT_SCOPE)
    set(wide_targets ${wide_targets} header_${NAMESPACE} PARENT_SCOPE)
    return()
  endif()
  # And the C99 header, compiled as C99 (c_header_case.c.in), behind the same interface.
  set(PREFIX c_${NAMESPACE})
  string(TOUPPER ${PREFIX} PREFIX_UPPER)
  fuzzc_generate(TARGET header_${NAMESPACE} RULES ${RULES} NAMESPACE ${PREFIX} SCALAR ${ARG_SCALAR} LANG c)
  set(HEADER ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/header_${NAMESPACE}/${stem}.h)
  if(NOT ARG_SCALAR STREQUAL "double")
    set(HEADER ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/header_${NAMESPACE}/${stem}_${ARG_SCALAR}.h)
  endif()
  set(C_NAMESPACE ${NAMESPACE})
  set(NAMESPACE ${PREFIX})
  set(FIXED 0)
  configure_file(c_header_case.c.in ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.c @ONLY)
  configure_file(c_header_case.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.cpp @ONLY)
  set(NAMESPACE ${C_NAMESPACE})
  set(c_header_sources ${c_header_sources} ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.c PARENT_SCOPE)
  list(APPEND header_cases ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.cpp)
  set(c_header_prefixes ${c_header_prefixes} ${PREFIX} PARENT_SCOPE)
  set(c_header_of_${PREFIX} ${HEADER} PARENT_SCOPE)
  set(header_cases ${header_cases} ${CMAKE_CURRENT_BINARY_DIR}/header_cases/${NAMESPACE}.cpp PARENT_SCOPE)
  set(header_targets ${header_targets} header_${NAMESPACE} PARENT_SCOPE)
  set(header_namespaces ${header_namespaces} ${NAMESPACE} PARENT_SCOPE)
endfunction()

# A fixed-point case: RULES compiled to a C99 header in SCALAR (q15, q31) alone, behind the
# same interface in real values (its conversions), registered as "c/SCALAR/EXAMPLE" for
# fixed_header_test.cpp.
function(add_fixed_case EXAMPLE NAMESPACE RULES SCALAR)
  get_filename_component(stem ${RULES} NAME_WE)
  set(PREFIX c_${SCALAR}_${NAMESPACE})
  string(TOUPPER ${PREFIX} PREFIX_UPPER)
  add_library(header_${PREFIX} INTERFACE)
  fuzzc_generate(TARGET header_${PREFIX} RULES ${RULES} NAMESPACE ${PREFIX} SCALAR ${SCALAR} LANG c)
  set(HEADER ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/header_${PREFIX}/${stem}_${SCALAR}.h)
  set(NAMESPACE ${PREFIX})
  set(FIXED 1)
  set(EXAMPLE ${SCALAR}/${EXAMPLE})
  configure_file(c_header_case.c.in ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.c @ONLY)
  configure_file(c_header_case.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.cpp @ONLY)
  set(c_header_sources ${c_header_sources} ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.c PARENT_SCOPE)
  set(header_cases ${header_cases} ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.cpp PARENT_SCOPE)
  set(header_targets ${header_targets} header_${PREFIX} PARENT_SCOPE)
  set(c_header_prefixes ${c_header_prefixes} ${PREFIX} PARENT_SCOPE)
  set(c_header_of_${PREFIX} ${HEADER} PARENT_SCOPE)
endfunction()

# Each shipped example compiled to a header at build time, put behind one
# interface (header_case.cpp.in) for header_test.cpp.
set(header_cases "")
set(header_targets "")
set(c_header_sources "")
set(c_header_prefixes "")
file(GLOB_RECURSE example_flls ${FUZZYLITE_EXAMPLES_DIR}/*.fll)
list(SORT example_flls)
set(float_count 0)
foreach(fll IN LISTS example_flls)
  string(REGEX REPLACE "\\.fll$" ".fld" fld "${fll}")
  if(fll MATCHES "/original/" OR NOT EXISTS "${fld}")
    continue()
  endif()
  file(RELATIVE_PATH EXAMPLE ${FUZZYLITE_EXAMPLES_DIR} ${fll})
  string(REGEX REPLACE "\\.fll$" "" NAMESPACE "${EXAMPLE}")
  string(REGEX REPLACE "[^A-Za-z0-9]" "_" NAMESPACE "${NAMESPACE}")
  add_header_case(${EXAMPLE} ${NAMESPACE} ${fll})
  # And in float, held to the double interpreter within the stated bounds (float_header_test.cpp).
  if(NOT FUZZC_SANITIZE)
    add_header_case(float/${EXAMPLE} float_${NAMESPACE} ${fll} SCALAR float)
    math(EXPR float_count "${float_count} + 1")
  endif()
endforeach()

# Made-up engines with every FLL feature fuzzc compiles, written at build time
# (make_engines.cpp) and compiled into headers the same way.
set(made_count 16)
if(FUZZC_SANITIZE)
  set(made_count 4)  # under the sanitizers a few suffice: the plain build checks all 16
endif()
set(made_dir ${CMAKE_CURRENT_BINARY_DIR}/made)
add_executable(make_engines make_engines.cpp)
target_link_libraries(make_engines PRIVATE fuzzc::engine fmt::fmt)
math(EXPR made_last "${made_count} - 1")
foreach(i RANGE ${made_last})
  add_custom_command(OUTPUT ${made_dir}/made_${i}.fll
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${made_dir}
                     COMMAND make_engines ${made_dir}/made_${i}.fll ${i} 20261215
                     DEPENDS make_engines
                     COMMENT "make_engines: made-up FLL engine ${i}"
                     VERBATIM)
  add_header_case(made/made_${i}.fll made_${i} ${made_dir}/made_${i}.fll)
endforeach()

# Octave's toolkit examples (.fis, MATLAB's semantics), when Octave's
# fuzzy-logic-toolkit is installed, compiled the same way.
file(GLOB toolkit_dirs /usr/share/octave/packages/fuzzy-logic-toolkit-*)
set(FUZZC_OCTAVE_TOOLKIT_DIR "${toolkit_dirs}" CACHE PATH "Octave's fuzzy-logic-toolkit (Debian package octave-fuzzy-logic-toolkit)")
set(fis_count 0)
if(FUZZC_OCTAVE_TOOLKIT_DIR)
  file(GLOB toolkit_fis ${FUZZC_OCTAVE_TOOLKIT_DIR}/*.fis)
  list(SORT toolkit_fis)
  foreach(fis IN LISTS toolkit_fis)
    get_filename_component(stem ${fis} NAME_WE)
    set(EXAMPLE fis/${stem}.fis)
    set(NAMESPACE fis_${stem})
    add_header_case(${EXAMPLE} ${NAMESPACE} ${fis})
    math(EXPR fis_count "${fis_count} + 1")
  endforeach()
endif()

set(fixed_count 0)
if(NOT FUZZC_SANITIZE)
  foreach(scalar q15 q31)
    foreach(example IN LISTS FUZZC_FIXED_POINT_EXAMPLES)
      string(REGEX REPLACE "\\.f[il][sl]$" "" ns "${example}")
      string(REGEX REPLACE "[^A-Za-z0-9]" "_" ns "${ns}")
      if(example MATCHES "^fis/")
        if(NOT FUZZC_OCTAVE_TOOLKIT_DIR)
          continue()
        endif()
        string(REGEX REPLACE "^fis/" "${FUZZC_OCTAVE_TOOLKIT_DIR}/" rules "${example}")
      else()
        set(rules ${FUZZYLITE_EXAMPLES_DIR}/${example})
      endif()
      add_fixed_case(${example} ${ns} ${rules} ${scalar})
      math(EXPR fixed_count "${fixed_count} + 1")
    endforeach()
    # And an engine written with every construct fixed point computes; and Octave's Mamdani
    # tipper under each of MATLAB's other integral defuzzifiers (written here from it).
    add_fixed_case(written/fixed_point_all.fll written_fixed_point_all ${CMAKE_CURRENT_SOURCE_DIR}/engines/fixed_point_all.fll ${scalar})
    math(EXPR fixed_count "${fixed_count} + 1")
    if(FUZZC_OCTAVE_TOOLKIT_DIR)
      file(READ ${FUZZC_OCTAVE_TOOLKIT_DIR}/mamdani_tip_calculator.fis tipper)
      foreach(method bisector mom som lom)
        string(REPLACE "DefuzzMethod='centroid'" "DefuzzMethod='${method}'" variant "${tipper}")
        file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/defuzzified/mamdani_tip_${method}.fis "${variant}")
        add_fixed_case(defuzzified/mamdani_tip_${method}.fis defuzzified_mamdani_tip_${method}
                       ${CMAKE_CURRENT_BINARY_DIR}/defuzzified/mamdani_tip_${method}.fis ${scalar})
        math(EXPR fixed_count "${fixed_count} + 1")
      endforeach()
    endif()
  endforeach()
endif()

# Engines written for one construct each, which the examples and the made-up engines may miss.
file(GLOB written_flls ${CMAKE_CURRENT_SOURCE_DIR}/engines/*.fll)
list(SORT written_flls)
list(LENGTH written_flls written_count)
foreach(fll IN LISTS written_flls)
  get_filename_component(stem ${fll} NAME_WE)
  set(EXAMPLE written/${stem}.fll)
  set(NAMESPACE written_${stem})
  add_header_case(${EXAMPLE} ${NAMESPACE} ${fll})
endforeach()

# The C99 headers' wrappers, compiled as strict C99: what a C compiler accepts of them.
add_library(conformance_c_headers STATIC ${c_header_sources})
set_target_properties(conformance_c_headers PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(conformance_c_headers PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
target_link_libraries(conformance_c_headers PRIVATE ${header_targets} m)

add_executable(conformance_tests fld_test.cpp fuzzylite_live_test.cpp compiled_test.cpp header_test.cpp c_header_test.cpp header_check.cpp float_header_test.cpp
                                 fixed_header_test.cpp examples.cpp scan_threshold_test.cpp ${header_cases})
target_compile_definitions(conformance_tests PRIVATE FUZZC_THRESHOLD_HEADER="${header_of_mamdani_Laundry}" FUZZC_THRESHOLD_NAMESPACE=mamdani_Laundry)
if(header_of_float_mamdani_Laundry)
  target_compile_definitions(conformance_tests PRIVATE FUZZC_THRESHOLD_FLOAT_HEADER="${header_of_float_mamdani_Laundry}"
                                                     FUZZC_THRESHOLD_FLOAT_NAMESPACE=float_mamdani_Laundry)
endif()
target_include_directories(conformance_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(conformance_tests PRIVATE ${header_targets} conformance_c_headers)
target_include_directories(conformance_tests PRIVATE ${FUZZYLITE_INCLUDE_DIR})
target_link_libraries(conformance_tests PRIVATE catch_main fuzzc::dsl fuzzc::engine fuzzc::codegen ${FUZZYLITE_LIBRARY} fmt::fmt)
target_compile_definitions(conformance_tests PRIVATE FUZZYLITE_EXAMPLES_DIR="${FUZZYLITE_EXAMPLES_DIR}"
                                                   FUZZC_FUZZYLITE_CASES_DIR="${PROJECT_SOURCE_DIR}/tests/dsl/cases/fuzzylite_good"
                                                   FUZZC_MADE_ENGINES_DIR="${made_dir}" FUZZC_MADE_ENGINES=${made_count}
                                                   FUZZC_WRITTEN_ENGINES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/engines" FUZZC_WRITTEN_ENGINES=${written_count}
                                                   FUZZC_OCTAVE_TOOLKIT_DIR="${FUZZC_OCTAVE_TOOLKIT_DIR}" FUZZC_TOOLKIT_EXAMPLES=${fis_count}
                                                   FUZZC_FLOAT_HEADERS=${float_count} FUZZC_FIXED_HEADERS=${fixed_count}
                                                   FUZZC_DEFUZZIFIED_DIR="${CMAKE_CURRENT_BINARY_DIR}/defuzzified")
catch_discover_tests(conformance_tests TEST_PREFIX "conformance.")

# One evaluation scans for a maximum on thresholds only where the vectors have four lanes
# or more, which this build's baseline (SSE2) does not: the headers that do it, compiled
# with -mavx2 into a binary of their own, on a CPU that runs AVX2.
set(wide_cases "")
set(wide_targets "")
add_header_case(wide/mamdani/Laundry.fll wide_mamdani_Laundry ${FUZZYLITE_EXAMPLES_DIR}/mamdani/Laundry.fll WIDE)
add_header_case(wide/written/maxima_near_ties.fll wide_written_maxima_near_ties ${CMAKE_CURRENT_SOURCE_DIR}/engines/maxima_near_ties.fll WIDE)
add_header_case(wide/written/gaps.fll wide_written_gaps ${CMAKE_CURRENT_SOURCE_DIR}/engines/gaps.fll WIDE)
add_executable(conformance_wide_tests wide_header_test.cpp header_check.cpp examples.cpp scan_threshold_test.cpp ${wide_cases})
target_compile_options(conformance_wide_tests PRIVATE -mavx2)
target_include_directories(conformance_wide_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${FUZZYLITE_INCLUDE_DIR})
target_link_libraries(conformance_wide_tests PRIVATE ${wide_targets} catch_main fuzzc::dsl fuzzc::engine ${FUZZYLITE_LIBRARY} fmt::fmt)
target_compile_definitions(conformance_wide_tests PRIVATE FUZZYLITE_EXAMPLES_DIR="${FUZZYLITE_EXAMPLES_DIR}"
                                                        FUZZC_WRITTEN_ENGINES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/engines"
                                                        FUZZC_THRESHOLD_HEADER="${header_of_wide_mamdani_Laundry}" FUZZC_THRESHOLD_NAMESPACE=wide_mamdani_Laundry)
set(cpu_flags "")
if(EXISTS /proc/cpuinfo)
  file(STRINGS /proc/cpuinfo cpu_flags REGEX "^flags" LIMIT_COUNT 1)
endif()
if(cpu_flags MATCHES " avx2( |$)")
  catch_discover_tests(conformance_wide_tests TEST_PREFIX "conformance.wide.")
else()
  message(STATUS "conformance_wide_tests: not run, this CPU has no AVX2")
endif()

# Each example's header, compiled strictly at -O2 by GCC and by clang: its
# evaluate() holds no conditional jump but loop latches and the guards of the
# C library calls it names (system_branch_free.cmake). Once, in the plain
# build: they compile the headers themselves, without the build's flags.
find_program(CLANGXX NAMES clang++ clang++-14)
if(FUZZC_SANITIZE)
  set(header_namespaces "")
endif()
foreach(NAMESPACE IN LISTS header_namespaces)
  foreach(compiler IN ITEMS ${CMAKE_CXX_COMPILER} ${CLANGXX})
    get_filename_component(compiler_name ${compiler} NAME)
    add_test(NAME conformance.header_branch_free.${compiler_name}.${NAMESPACE}
             COMMAND ${CMAKE_COMMAND} -DCOMPILER=${compiler} -DHEADER=${header_of_${NAMESPACE}} -DNS=${NAMESPACE}
                     -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/branch_free/${compiler_name}_${NAMESPACE}.o
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/system_branch_free.cmake)
  endforeach()
endforeach()

# Each C99 header (through its wrapper, which calls all of it) compiled by clang as strict
# C99 too: the library above is GCC's. Once, in the plain build.
# And each one's evaluate held to the same branch-free test by GCC and clang.
find_program(CLANG NAMES clang clang-14)
if(CLANG AND NOT FUZZC_SANITIZE)
  foreach(PREFIX IN LISTS c_header_prefixes)
    add_test(NAME conformance.c_header_strict.clang.${PREFIX}
             COMMAND ${CLANG} -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -fsyntax-only ${CMAKE_CURRENT_BINARY_DIR}/c_header_cases/${PREFIX}.c)
    foreach(compiler IN ITEMS ${CMAKE_C_COMPILER} ${CLANG})
      get_filename_component(compiler_name ${compiler} NAME)
      add_test(NAME conformance.c_header_branch_free.${compiler_name}.${PREFIX}
               COMMAND ${CMAKE_COMMAND} -DCOMPILER=${compiler} -DLANG=c -DHEADER=${c_header_of_${PREFIX}} -DNS=${PREFIX}
                       -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/c_branch_free/${compiler_name}_${PREFIX}.o
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/system_branch_free.cmake)
    endforeach()
  endforeach()
endif()
