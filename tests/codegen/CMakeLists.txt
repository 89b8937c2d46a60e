# The generated headers: equal to the interpreter, strict-clean, branch-free.
set(cases ${PROJECT_SOURCE_DIR}/tests/dsl/cases/good)

add_library(generated_models INTERFACE)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy
                                             ${cases}/everything.fuzzy ${cases}/thesis_like.fuzzy ${cases}/partial.fuzzy)
fuzzc_generate(TARGET generated_models RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_float SCALAR float)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/generated_models)

add_executable(codegen_tests header_test.cpp evaluator_test.cpp program_test.cpp)
target_link_libraries(codegen_tests PRIVATE catch_main generated_models fuzzc::dsl fuzzc::engine anexo_b_oracle fmt::fmt)
target_compile_definitions(codegen_tests PRIVATE FUZZC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(codegen_tests)

# Compiled as an embedded user would: C++17, every warning an error, no exceptions, no RTTI.
set(strict -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -fno-exceptions -fno-rtti)
find_program(CLANGXX NAMES clang++ clang++-14)
foreach(header segway segway_float)
  add_test(NAME codegen.strict_gcc.${header}
           COMMAND ${CMAKE_CXX_COMPILER} ${strict} -O2 -DHEADER="${header}.hpp" -DNS=${header} -I${generated}
                   -c ${CMAKE_CURRENT_SOURCE_DIR}/strict.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/strict_gcc_${header}.o)
  if(CLANGXX)
    add_test(NAME codegen.strict_clang.${header}
             COMMAND ${CLANGXX} ${strict} -O2 -DHEADER="${header}.hpp" -DNS=${header} -I${generated}
                     -c ${CMAKE_CURRENT_SOURCE_DIR}/strict.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/strict_clang_${header}.o)
  else()
    message(STATUS "clang++ not found: the generated headers are checked with ${CMAKE_CXX_COMPILER} only")
  endif()
  # The disassembly of evaluate() at -O2 must hold no conditional jump.
  foreach(compiler gcc clang)
    if(compiler STREQUAL "gcc")
      set(cxx ${CMAKE_CXX_COMPILER})
    elseif(CLANGXX)
      set(cxx ${CLANGXX})
    else()
      continue()
    endif()
    add_test(NAME codegen.branch_free_${compiler}.${header}
             COMMAND ${CMAKE_COMMAND} -DCXX=${cxx} -DHEADER=${header}.hpp -DINCLUDE=${generated}
                     -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/strict.cpp -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/probe_${compiler}_${header}.o
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/branch_free.cmake)
  endforeach()
endforeach()

add_test(NAME codegen.evaluator_branch_free
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:fuzzc_engine> -P ${CMAKE_CURRENT_SOURCE_DIR}/evaluator_branch_free.cmake)
