# fuzzc_describe_build(TARGET <target>)
#
# Tells <target>'s sources what build they are part of, for --version and for
# the benchmarks' context: FUZZC_VERSION ("0.4.0"), FUZZC_COMPILER ("GNU
# 12.2.0"), FUZZC_BUILD_TYPE ("Release") and FUZZC_FLAGS, every flag the C++
# sources of this project compile with (the configuration's flags and the
# options added for the whole project, such as -ffp-contract=off).
function(fuzzc_describe_build)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "TARGET" "")
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  get_directory_property(options DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
  list(JOIN options " " options)
  string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${config}} ${options}" flags)
  string(REGEX REPLACE " +" " " flags "${flags}")
  target_compile_definitions(${ARG_TARGET} PRIVATE
    FUZZC_VERSION="${PROJECT_VERSION}"
    FUZZC_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
    FUZZC_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
    FUZZC_FLAGS="${flags}")
endfunction()
