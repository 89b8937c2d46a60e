# fuzzc_generate(TARGET <target> RULES <file.fuzzy|file.fll|file.fis>... [NAMESPACE <ns>] [SCALAR double|float|q15|q31] [LANG c++|c])
#
# Compiles each rule file into a standalone header at build time and lets
# <target> include it: for rules/segway.fuzzy, `#include "segway.hpp"` (or
# "<stem>_float.hpp" with SCALAR float); for fuzzylite's Laundry.fll,
# "Laundry.hpp"; with LANG c the C99 header,
# "segway.h" (or "<stem>_float.h"); SCALAR q15 or q31 (fixed point, LANG c
# only) gives "<stem>_q15.h" or "<stem>_q31.h". The header is rebuilt when the rule
# file or fuzzc changes. The headers go to ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/<target>.
#
# fuzzc is FUZZC_EXECUTABLE when it is set; else the `fuzzc` target when this
# project is part of the build; else the installed fuzzc::fuzzc that
# find_package(fuzzc) imports; else the fuzzc found on PATH.
function(fuzzc_generate)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "TARGET;NAMESPACE;SCALAR;LANG" "RULES")
  if(NOT ARG_TARGET OR NOT ARG_RULES)
    message(FATAL_ERROR "fuzzc_generate: TARGET and RULES are required")
  endif()
  if(NOT ARG_SCALAR)
    set(ARG_SCALAR double)
  endif()
  if(NOT ARG_SCALAR MATCHES "^(double|float|q15|q31)$")
    message(FATAL_ERROR "fuzzc_generate: SCALAR is double, float, q15 or q31, not '${ARG_SCALAR}'")
  endif()
  if(NOT ARG_LANG)
    set(ARG_LANG c++)
  endif()
  if(ARG_LANG STREQUAL "c++")
    set(extension hpp)
  elseif(ARG_LANG STREQUAL "c")
    set(extension h)
  else()
    message(FATAL_ERROR "fuzzc_generate: LANG is c++ or c, not '${ARG_LANG}'")
  endif()
  if(ARG_SCALAR MATCHES "^q" AND NOT ARG_LANG STREQUAL "c")
    message(FATAL_ERROR "fuzzc_generate: fixed point (SCALAR ${ARG_SCALAR}) is written as C: add LANG c")
  endif()

  if(FUZZC_EXECUTABLE)
    set(fuzzc_command ${FUZZC_EXECUTABLE})
    set(fuzzc_dependency ${FUZZC_EXECUTABLE})
  elseif(TARGET fuzzc)
    set(fuzzc_command $<TARGET_FILE:fuzzc>)
    set(fuzzc_dependency fuzzc)
  elseif(TARGET fuzzc::fuzzc)
    set(fuzzc_command $<TARGET_FILE:fuzzc::fuzzc>)
    set(fuzzc_dependency $<TARGET_FILE:fuzzc::fuzzc>)
  else()
    find_program(FUZZC_EXECUTABLE fuzzc REQUIRED)
    set(fuzzc_command ${FUZZC_EXECUTABLE})
    set(fuzzc_dependency ${FUZZC_EXECUTABLE})
  endif()

  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/${ARG_TARGET})
  set(headers "")
  foreach(rules IN LISTS ARG_RULES)
    get_filename_component(rules ${rules} ABSOLUTE)
    get_filename_component(stem ${rules} NAME_WE)
    set(options --scalar ${ARG_SCALAR} --lang ${ARG_LANG})
    set(header ${out_dir}/${stem}.${extension})
    if(NOT ARG_SCALAR STREQUAL "double")
      set(header ${out_dir}/${stem}_${ARG_SCALAR}.${extension})
    endif()
    if(ARG_NAMESPACE)
      list(APPEND options --namespace ${ARG_NAMESPACE})
    endif()
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
      COMMAND ${fuzzc_command} compile ${rules} -o ${header} ${options}
      DEPENDS ${rules} ${fuzzc_dependency}
      COMMENT "fuzzc: compiling ${rules}"
      VERBATIM)
    list(APPEND headers ${header})
  endforeach()

  # One custom target per call, so a target may call this more than once.
  string(MD5 call_id "${headers}")
  string(SUBSTRING ${call_id} 0 8 call_id)
  add_custom_target(${ARG_TARGET}_fuzzc_${call_id} DEPENDS ${headers})
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_fuzzc_${call_id})
  get_target_property(type ${ARG_TARGET} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${ARG_TARGET} INTERFACE ${out_dir})
  else()
    target_include_directories(${ARG_TARGET} PUBLIC ${out_dir})
  endif()
endfunction()
