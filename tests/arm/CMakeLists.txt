# The thesis controller's C header on Cortex-M: cross-compiled with Debian's
# arm-none-eabi-gcc, run on QEMU's MPS2 boards with semihosting, its outputs
# compared bit for bit with the same source built for the host, and its
# disassembly checked for conditional branches and counted. Then the C99
# headers of fuzzylite's and Octave's examples (at the end).
find_program(ARM_GCC arm-none-eabi-gcc)
find_program(ARM_OBJDUMP arm-none-eabi-objdump)
find_program(ARM_NM arm-none-eabi-nm)
find_program(QEMU_ARM qemu-system-arm)
if(NOT ARM_GCC OR NOT ARM_OBJDUMP OR NOT ARM_NM OR NOT QEMU_ARM OR NOT EXISTS /usr/lib/arm-none-eabi/include/math.h)
  add_test(NAME arm.toolchain COMMAND ${CMAKE_COMMAND} -E echo
           "arm-none-eabi-gcc, libnewlib-arm-none-eabi or qemu-system-arm missing: the Cortex-M tests are skipped")
  set_tests_properties(arm.toolchain PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  return()
endif()

add_library(arm_headers INTERFACE)
fuzzc_generate(TARGET arm_headers RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy LANG c)
fuzzc_generate(TARGET arm_headers RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_float SCALAR float LANG c)
fuzzc_generate(TARGET arm_headers RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_q15 SCALAR q15 LANG c)
fuzzc_generate(TARGET arm_headers RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_q31 SCALAR q31 LANG c)
set(headers ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/arm_headers)
set(points ${CMAKE_CURRENT_BINARY_DIR}/points.h)
add_custom_command(OUTPUT ${points}
  COMMAND ${CMAKE_COMMAND} -DCSV=${PROJECT_SOURCE_DIR}/tests/golden/segway_points.csv -DOUTPUT=${points} -P ${CMAKE_CURRENT_SOURCE_DIR}/points.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/tests/golden/segway_points.csv ${CMAKE_CURRENT_SOURCE_DIR}/points.cmake
  COMMENT "Writing the golden points as C")
# Built once, before whatever reads it: a rule listed by several targets runs in each.
add_custom_target(arm_points DEPENDS ${points})

# The host builds of the same source: the references.
foreach(scalar double float q15 q31)
  set(ns segway_${scalar})
  if(scalar STREQUAL "double")
    set(ns segway)
  endif()
  add_executable(arm_reference_${scalar} evaluate_points.c host_put.c)
  add_dependencies(arm_reference_${scalar} arm_points)
  target_include_directories(arm_reference_${scalar} PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${headers})
  target_compile_definitions(arm_reference_${scalar} PRIVATE HEADER="${ns}.h" NS=${ns} $<$<BOOL:$<STREQUAL:${scalar},q15>>:FIXED>
                                                              $<$<BOOL:$<STREQUAL:${scalar},q31>>:FIXED>)
  target_link_libraries(arm_reference_${scalar} PRIVATE arm_headers)
endforeach()

# target | CPU and FPU | scalar | board. QEMU has no Cortex-M0+ board: the
# M0+ images (ARMv6-M, a subset of the M4's instruction set) run on the M4's.
set(targets
  "m4f|-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard|float|mps2-an386"
  "m7|-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard|double|mps2-an500"
  "m0plus_q15|-mcpu=cortex-m0plus -mfloat-abi=soft|q15|mps2-an386"
  "m0plus_q31|-mcpu=cortex-m0plus -mfloat-abi=soft|q31|mps2-an386")
set(sources ${CMAKE_CURRENT_SOURCE_DIR}/startup.c ${CMAKE_CURRENT_SOURCE_DIR}/evaluate_points.c)
set(elves "")
foreach(target IN LISTS targets)
  string(REPLACE "|" ";" target "${target}")
  list(GET target 0 name)
  list(GET target 1 cpu)
  list(GET target 2 scalar)
  list(GET target 3 board)
  separate_arguments(cpu UNIX_COMMAND "${cpu}")
  set(ns segway_${scalar})
  set(fixed "")
  if(scalar STREQUAL "double")
    set(ns segway)
  elseif(scalar MATCHES "^q")
    set(fixed -DFIXED)
  endif()
  foreach(level O2 Os)
    foreach(variant all one)
      set(elf ${CMAKE_CURRENT_BINARY_DIR}/${name}_${level}_${variant}.elf)
      set(one "")
      if(variant STREQUAL "one")
        set(one -DONE_POINT)
      endif()
      add_custom_command(OUTPUT ${elf}
        COMMAND ${ARM_GCC} ${cpu} -mthumb -std=c99 -${level} -ffp-contract=off -fstack-usage -Wall -Wextra -Werror -nostdlib
                -T ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -DHEADER="${ns}.h" -DNS=${ns} ${fixed} ${one}
                -I${CMAKE_CURRENT_BINARY_DIR} -I${headers} ${sources} -lgcc -o ${elf}
        DEPENDS ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld ${points} ${headers}/${ns}.h
        COMMENT "arm-none-eabi-gcc: ${name} -${level} ${variant}"
        VERBATIM)
      list(APPEND elves ${elf})
    endforeach()
    set(prefix arm.${name}.${level})
    add_test(NAME ${prefix}.on_board
             COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_ARM} -DBOARD=${board} -DELF=${CMAKE_CURRENT_BINARY_DIR}/${name}_${level}_all.elf
                     -DREFERENCE=$<TARGET_FILE:arm_reference_${scalar}> -P ${CMAKE_CURRENT_SOURCE_DIR}/on_board.cmake)
    add_test(NAME ${prefix}.branch_free_and_counted
             COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_ARM} -DBOARD=${board} -DOBJDUMP=${ARM_OBJDUMP} -DNM=${ARM_NM}
                     -DELF=${CMAKE_CURRENT_BINARY_DIR}/${name}_${level}_one.elf -DEVALUATE=${ns}_evaluate -DPREFIX=${ns} -DLIBRARY=__aeabi_lmul
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}_${level} -P ${CMAKE_CURRENT_SOURCE_DIR}/disassembly.cmake)
  endforeach()
endforeach()
add_custom_target(arm_images ALL DEPENDS ${elves})
add_dependencies(arm_images arm_points arm_headers)

# fuzzylite's 18 examples and Octave's 6, their C99 headers (double on the M7,
# float on the M4F, and Q15 and Q31 on the M0+ for the examples fixed point computes) on the boards: each one's outputs on its points
# (example_points.cpp: inside its input ranges) against the host build of the same
# source, bit for bit where the header calls none of the C library's inexact
# functions, within 1e-9 (double) or 1e-6 (float) of the output's range where it
# does (newlib's libm against glibc's); with the evaluation's size and stack
# (system_on_board.cmake). Once, in the plain build: the board images do not
# change with the sanitizers, and the conformance suite runs these headers on
# the host under them.
if(FUZZC_SANITIZE)
  return()
endif()
add_executable(arm_example_points example_points.cpp)
target_link_libraries(arm_example_points PRIVATE fuzzc::dsl fuzzc::engine fmt::fmt)
file(GLOB_RECURSE arm_example_flls ${FUZZYLITE_EXAMPLES_DIR}/*.fll)
file(GLOB arm_example_fis /usr/share/octave/packages/fuzzy-logic-toolkit-*/*.fis)
set(arm_examples "")
foreach(fll IN LISTS arm_example_flls)
  string(REGEX REPLACE "\\.fll$" ".fld" fld "${fll}")
  if(NOT fll MATCHES "/original/" AND EXISTS "${fld}")
    list(APPEND arm_examples ${fll})
  endif()
endforeach()
list(SORT arm_examples)
list(SORT arm_example_fis)
list(APPEND arm_examples ${arm_example_fis})
set(FUZZYLITE_EXAMPLES_DIR /usr/share/doc/fuzzylite/examples CACHE PATH "fuzzylite's examples (Debian package fuzzylite)")
set(system_elves "")
set(system_header_targets "")
foreach(example IN LISTS arm_examples)
  get_filename_component(stem ${example} NAME_WE)
  if(example MATCHES "\\.fis$")
    set(id fis_${stem})
    set(listed fis/${stem}.fis)
  else()
    file(RELATIVE_PATH id ${FUZZYLITE_EXAMPLES_DIR} ${example})
    set(listed ${id})
    string(REGEX REPLACE "\\.fll$" "" id "${id}")
    string(REGEX REPLACE "[^A-Za-z0-9]" "_" id "${id}")
  endif()
  set(targets "m7|-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard|double|mps2-an500"
              "m4f|-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard|float|mps2-an386")
  if(listed IN_LIST FUZZC_FIXED_POINT_EXAMPLES)
    list(APPEND targets "m0plus_q15|-mcpu=cortex-m0plus -mfloat-abi=soft|q15|mps2-an386"
                        "m0plus_q31|-mcpu=cortex-m0plus -mfloat-abi=soft|q31|mps2-an386")
  endif()
  set(points_h ${CMAKE_CURRENT_BINARY_DIR}/points_${id}.h)
  # A target per example: examples in different folders share a file name.
  add_library(arm_headers_${id} INTERFACE)
  list(APPEND system_header_targets arm_headers_${id})
  set(system_headers ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/arm_headers_${id})
  add_custom_command(OUTPUT ${points_h} COMMAND arm_example_points ${example} ${points_h} 200 DEPENDS arm_example_points ${example}
                     COMMENT "example_points: ${id}" VERBATIM)
  foreach(target IN LISTS targets)
    string(REPLACE "|" ";" target "${target}")
    list(GET target 0 name)
    list(GET target 1 cpu)
    list(GET target 2 scalar)
    list(GET target 3 board)
    separate_arguments(cpu UNIX_COMMAND "${cpu}")
    set(ns ${scalar}_${id})
    string(TOUPPER ${ns} upper)
    fuzzc_generate(TARGET arm_headers_${id} RULES ${example} NAMESPACE ${ns} SCALAR ${scalar} LANG c)
    set(header ${system_headers}/${stem}.h)
    if(NOT scalar STREQUAL "double")
      set(header ${system_headers}/${stem}_${scalar}.h)
    endif()
    set(fixed 0)
    if(scalar MATCHES "^q")
      set(fixed 1)
    endif()
    set(defines -DHEADER="${header}" -DPOINTS="${points_h}" -DNS=${ns} -DSTATE=${upper}_HAS_STATE -DFIXED=${fixed})
    add_executable(arm_reference_${ns} evaluate_system.c host_put.c ${points_h})
    target_compile_definitions(arm_reference_${ns} PRIVATE HEADER="${header}" POINTS="${points_h}" NS=${ns} STATE=${upper}_HAS_STATE FIXED=${fixed})
    target_link_libraries(arm_reference_${ns} PRIVATE arm_headers_${id} m)
    set(elf ${CMAKE_CURRENT_BINARY_DIR}/${name}_${id}.elf)
    add_custom_command(OUTPUT ${elf}
      COMMAND ${ARM_GCC} ${cpu} -mthumb -std=c99 -O2 -ffp-contract=off -fstack-usage -Wall -Wextra -Werror -nostdlib
              -T ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld ${defines} ${CMAKE_CURRENT_SOURCE_DIR}/startup.c
              ${CMAKE_CURRENT_SOURCE_DIR}/evaluate_system.c -lm -lc -lgcc -o ${elf}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/startup.c ${CMAKE_CURRENT_SOURCE_DIR}/evaluate_system.c ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld
              ${points_h} ${header}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      COMMENT "arm-none-eabi-gcc: ${name} ${id}"
      VERBATIM)
    list(APPEND system_elves ${elf})
    add_test(NAME arm.${name}.example.${id}
             COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_ARM} -DBOARD=${board} -DELF=${elf} -DREFERENCE=$<TARGET_FILE:arm_reference_${ns}>
                     -DCOMPARE=$<TARGET_FILE:arm_example_points> -DSYSTEM=${example} -DEVALUATE=${ns}_evaluate -DPREFIX=${ns} -DHEADER=${header} -DNM=${ARM_NM} -DOBJDUMP=${ARM_OBJDUMP}
                     -DSU=${elf}-evaluate_system.su -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}_${id} -DFIXED=${fixed}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/system_on_board.cmake)
  endforeach()
endforeach()
add_custom_target(arm_system_images ALL DEPENDS ${system_elves})
add_dependencies(arm_system_images ${system_header_targets})
