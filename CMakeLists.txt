cmake_minimum_required(VERSION 3.25)
project(fuzzc VERSION 0.1.0 LANGUAGES CXX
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

find_package(fmt REQUIRED)
find_package(pegtl 3 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FuzzcGenerate)

add_subdirectory(engine)
add_subdirectory(dsl)
add_subdirectory(plant)

if(FUZZC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
