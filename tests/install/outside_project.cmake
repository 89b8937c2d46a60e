# Configures PROJECT as a separate project that sees only the installed PREFIX
# (CMAKE_PREFIX_PATH, nothing from the source tree: the rule file is copied
# into WORK first), builds it, runs it on POINTS (after the rule file, with
# RULES_ARGUMENT) and requires GOLDEN byte for byte (GOLDEN=eval: what the
# installed `fuzzc eval` prints for the rule file on the same rows).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${RULES} DESTINATION ${WORK})
get_filename_component(rules ${RULES} NAME)
set(rules ${WORK}/${rules})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed:\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run("configuring ${PROJECT}" ${CMAKE_COMMAND} -S ${PROJECT} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${PREFIX} -DRULES=${rules}
    "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
file(STRINGS ${WORK}/build/CMakeCache.txt found REGEX "^fuzzc_DIR:")
if(NOT found STREQUAL "fuzzc_DIR:PATH=${PREFIX}/lib/cmake/fuzzc")
  message(FATAL_ERROR "find_package(fuzzc) did not take the installed package: ${found}")
endif()
run("building ${PROJECT}" ${CMAKE_COMMAND} --build ${WORK}/build)
get_filename_component(name ${PROJECT} NAME)
set(arguments ${POINTS})
if(RULES_ARGUMENT)
  set(arguments ${rules} ${POINTS})
endif()
run("running ${name}" ${WORK}/build/${name} ${arguments})
if(GOLDEN STREQUAL "eval")  # what the installed fuzzc's interpreter gives on the same rows
  set(header_out "${out}")
  run("fuzzc eval" ${PREFIX}/bin/fuzzc eval ${rules} --csv ${POINTS})
  set(golden "${out}")
  set(out "${header_out}")
else()
  file(READ ${GOLDEN} golden)
endif()
if(NOT out STREQUAL golden)
  file(WRITE ${WORK}/output.csv "${out}")
  message(FATAL_ERROR "${name}'s outputs differ from ${GOLDEN}; see ${WORK}/output.csv")
endif()
