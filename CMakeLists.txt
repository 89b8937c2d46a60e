cmake_minimum_required(VERSION 3.25)
project(fuzzc VERSION 0.4.0 LANGUAGES CXX C
        DESCRIPTION "Fuzzy rule maps: a DSL, a reference engine and a rule compiler")

# Release unless the user asks otherwise: the evaluators are what this project is about.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FUZZC_BUILD_TESTS "Build the test suite" ON)
option(FUZZC_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark, fuzzylite)" ON)
option(FUZZC_FUZZ "Build the libFuzzer target, everything with ASan and UBSan (clang only)" OFF)

find_package(fmt REQUIRED)
find_package(pegtl 3 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
# No fused multiply-add contraction (GCC's default wherever FMA is enabled): the
# interpreter, the evaluator and the generated headers must round alike.
add_compile_options(-ffp-contract=off)

# For this CPU only (benchmarks on the machine that runs them). It applies to
# every target, since Eigen's fixed-size types must have one layout throughout.
option(FUZZC_NATIVE "Compile everything with -march=native" OFF)
option(FUZZC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FUZZC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FUZZC_FUZZ)
  # Every library the fuzzer reaches is instrumented, so a finding points into our code.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FUZZC_NATIVE)
  add_compile_options(-march=native)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(FuzzcGenerate)
include(FuzzcBuildInfo)
include(FuzzcManualPage)

add_subdirectory(engine)
add_subdirectory(dsl)
add_subdirectory(plant)
add_subdirectory(tune)
include(FuzzcPackage)

# The literal transcription of the thesis's Anexo B: the tests' oracle, and a benchmark entry.
add_library(anexo_b_oracle STATIC tests/oracle/anexo_b.cpp)
target_include_directories(anexo_b_oracle PUBLIC tests/oracle)

if(FUZZC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FUZZC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(FUZZC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
