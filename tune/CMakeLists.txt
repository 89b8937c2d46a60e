# fuzzc::tune — `fuzzc tune`'s search: a vehicle controller's numbers scored on
# the nonlinear plant (tuning.cpp, the controller wired to it in controller.hpp),
# searched with NLopt (search.cpp) and reported (report.cpp). Not installed: the
# command is its interface.
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(Threads REQUIRED)
add_library(fuzzc_tune src/tuning.cpp src/search.cpp src/report.cpp)
add_library(fuzzc::tune ALIAS fuzzc_tune)
target_include_directories(fuzzc_tune PUBLIC include)
target_link_libraries(fuzzc_tune PUBLIC fuzzc::dsl fuzzc::engine fuzzc::plant NLopt::nlopt PRIVATE fmt::fmt Threads::Threads)
