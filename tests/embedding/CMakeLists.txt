# An application that embeds fuzzc: links the installed fuzzc::dsl and
# fuzzc::engine and evaluates a rule file it reads at run time.
cmake_minimum_required(VERSION 3.25)
project(fuzzc_embedding LANGUAGES CXX)

find_package(fuzzc 0.4 CONFIG REQUIRED)
add_executable(embedding main.cpp)
target_link_libraries(embedding PRIVATE fuzzc::dsl fuzzc::engine)
