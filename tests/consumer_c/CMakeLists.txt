# A C project: finds the installed fuzzc and generates the controller's C99
# header at build time; links nothing of fuzzc's.
cmake_minimum_required(VERSION 3.25)
project(fuzzc_consumer_c LANGUAGES C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

find_package(fuzzc 0.4 CONFIG REQUIRED)
add_executable(consumer_c main.c)
fuzzc_generate(TARGET consumer_c RULES ${RULES} LANG c)
