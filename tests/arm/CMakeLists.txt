# The thesis controller's C header on Cortex-M: cross-compiled with Debian's
# arm-none-eabi-gcc, run on QEMU's MPS2 boards with semihosting, its outputs
# compared bit for bit with the same source built for the host, and its
# disassembly checked for conditional branches and counted.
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
                     -DELF=${CMAKE_CURRENT_BINARY_DIR}/${name}_${level}_one.elf -DEVALUATE=${ns}_evaluate -DLIBRARY=__aeabi_lmul
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}_${level} -P ${CMAKE_CURRENT_SOURCE_DIR}/disassembly.cmake)
  endforeach()
endforeach()
add_custom_target(arm_images ALL DEPENDS ${elves})
add_dependencies(arm_images arm_points arm_headers)
