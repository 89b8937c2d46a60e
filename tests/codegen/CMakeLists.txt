# The generated headers: equal to the interpreter, strict-clean, branch-free.
set(cases ${PROJECT_SOURCE_DIR}/tests/dsl/cases/good)

add_library(generated_models INTERFACE)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy
                                             ${cases}/everything.fuzzy ${cases}/thesis_like.fuzzy ${cases}/partial.fuzzy
                                             ${cases}/mirrored.fuzzy)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_float SCALAR float)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy LANG c)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_float SCALAR float LANG c)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_q15 SCALAR q15 LANG c)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_q31 SCALAR q31 LANG c)
# A map with holes and a term no rule tests: its headers must compile as strictly.
fuzzc_generate(TARGET generated_models RULES ${cases}/partial.fuzzy LANG c)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/generated_models)

add_executable(codegen_tests header_test.cpp evaluator_test.cpp program_test.cpp mirror_test.cpp c_header_test.cpp c_evaluate.c c_fixed.c)
target_link_libraries(codegen_tests PRIVATE catch_main generated_models fuzzc::dsl fuzzc::engine anexo_b_oracle fmt::fmt)
target_compile_definitions(codegen_tests PRIVATE FUZZC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(codegen_tests)

# Compiled as an embedded user would: every warning an error; C++17 without
# exceptions or RTTI, and C99. Then the disassembly of the evaluation at -O2
# must hold no conditional jump, with GCC and with clang.
set(strict_c++ -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -fno-exceptions -fno-rtti)
set(strict_c -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
find_program(CLANGXX NAMES clang++ clang++-14)
find_program(CLANG NAMES clang clang-14)
set(gcc_c++ ${CMAKE_CXX_COMPILER})
set(gcc_c ${CMAKE_C_COMPILER})
set(clang_c++ ${CLANGXX})
set(clang_c ${CLANG})
if(NOT CLANGXX OR NOT CLANG)
  message(STATUS "clang not found: the generated headers are checked with GCC only")
endif()
foreach(lang c++ c)
  set(extension hpp)
  set(source strict.cpp)
  set(headers segway segway_float partial)
  if(lang STREQUAL "c")
    set(extension h)
    set(source strict.c)
    list(APPEND headers segway_q15 segway_q31)
  endif()
  foreach(header IN LISTS headers)
    foreach(compiler gcc clang)
      set(cc ${${compiler}_${lang}})
      if(NOT cc)
        continue()
      endif()
      set(object ${CMAKE_CURRENT_BINARY_DIR}/${compiler}_${header}.${extension})
      set(thesis "")
      if(header MATCHES "^segway")
        set(thesis -DTHESIS_TABLES)  # strict.cpp checks one entry of Table 6 at compile time
      endif()
      add_test(NAME codegen.strict_${compiler}.${header}.${extension}
               COMMAND ${cc} ${strict_${lang}} -O2 -DHEADER="${header}.${extension}" -DNS=${header} ${thesis} -I${generated}
                       -c ${CMAKE_CURRENT_SOURCE_DIR}/${source} -o ${object}.strict.o)
      if(header STREQUAL "partial")
        continue()  # too small for the disassembly test's floor of 100 instructions
      endif()
      add_test(NAME codegen.branch_free_${compiler}.${header}.${extension}
               COMMAND ${CMAKE_COMMAND} -DCXX=${cc} -DLANG=${lang} -DHEADER=${header}.${extension} -DINCLUDE=${generated}
                       -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/${source} -DOBJECT=${object}.probe.o
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/branch_free.cmake)
    endforeach()
  endforeach()
endforeach()

add_test(NAME codegen.evaluator_branch_free
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:fuzzc_engine> -P ${CMAKE_CURRENT_SOURCE_DIR}/evaluator_branch_free.cmake)

# A floating-point header refuses -ffast-math, which would reorder its sums and drop its NaN
# tests, unless FUZZC_ALLOW_FAST_MATH says the user takes that (the goldens: what fuzzc writes).
foreach(golden segway.hpp segway.h mamdani_tip_calculator.hpp)
  set(as c++)
  set(standard -std=c++17)
  if(golden MATCHES "\\.h$")
    set(as c)
    set(standard -std=c99)
  endif()
  set(header ${PROJECT_SOURCE_DIR}/tests/golden/${golden})
  add_test(NAME codegen.refuses_fast_math.${golden} COMMAND ${CMAKE_CXX_COMPILER} ${standard} -ffast-math -fsyntax-only -x ${as} ${header})
  set_tests_properties(codegen.refuses_fast_math.${golden} PROPERTIES PASS_REGULAR_EXPRESSION "error: #error \"-ffast-math changes this header's results")
  add_test(NAME codegen.fast_math_allowed.${golden} COMMAND ${CMAKE_CXX_COMPILER} ${standard} -ffast-math -DFUZZC_ALLOW_FAST_MATH -fsyntax-only -x ${as} ${header})
endforeach()
