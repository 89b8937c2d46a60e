# Installs the build into an empty PREFIX and checks the layout a user relies on.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${out}\n${err}")
endif()

foreach(file bin/fuzzc bin/segway-sim
             include/fuzzy/engine/fuzzc_semantics.hpp include/fuzzy/engine/evaluator.hpp include/fuzzy/engine/codegen.hpp
             include/fuzzy/dsl/parse.hpp include/fuzzy/plant/closed_loop.hpp
             lib/libfuzzc_engine.a lib/libfuzzc_codegen.a lib/libfuzzc_dsl.a lib/libfuzzc_plant.a
             lib/cmake/fuzzc/fuzzcConfig.cmake lib/cmake/fuzzc/fuzzcConfigVersion.cmake lib/cmake/fuzzc/fuzzcTargets.cmake
             lib/cmake/fuzzc/FuzzcGenerate.cmake lib/pkgconfig/fuzzc.pc
             share/man/man1/fuzzc.1 share/man/man1/segway-sim.1
             share/fuzzc/language.md share/fuzzc/codegen.md share/fuzzc/editors/README.md share/fuzzc/editors/fuzzy.vim)
  if(NOT EXISTS ${PREFIX}/${file})
    message(FATAL_ERROR "cmake --install did not install ${file}")
  endif()
endforeach()

# The parser's private headers (PEGTL's grammar) stay private.
file(GLOB_RECURSE private ${PREFIX}/include/*grammar* ${PREFIX}/include/*actions*)
if(private)
  message(FATAL_ERROR "private headers were installed: ${private}")
endif()

# Nothing installed may point back into the source or build tree.
file(GLOB_RECURSE texts ${PREFIX}/lib/cmake/*.cmake ${PREFIX}/lib/pkgconfig/*.pc)
foreach(text IN LISTS texts)
  file(READ ${text} content)
  foreach(tree ${SOURCE_DIR} ${BUILD_DIR})
    string(FIND "${content}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${text} names ${tree}")
    endif()
  endforeach()
endforeach()
