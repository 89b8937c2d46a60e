# A user's project: finds the installed fuzzc, generates the controller's
# header at build time and links nothing of fuzzc's.
cmake_minimum_required(VERSION 3.25)
project(fuzzc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fuzzc 0.4 CONFIG REQUIRED)
add_executable(consumer main.cpp)
fuzzc_generate(TARGET consumer RULES ${RULES})
