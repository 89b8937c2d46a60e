# A user's project on one of fuzzylite's own examples: finds the installed
# fuzzc and compiles the FLL file into a header at build time, linking nothing
# of fuzzc's (nor of fuzzylite's).
cmake_minimum_required(VERSION 3.25)
project(fuzzc_consumer_fll LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fuzzc 0.4 CONFIG REQUIRED)
add_executable(consumer_fll main.cpp)
fuzzc_generate(TARGET consumer_fll RULES ${RULES})
