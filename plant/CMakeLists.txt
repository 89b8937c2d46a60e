# fuzzc::plant — the thesis's linearised vehicle + user, its discretisation,
# the LQR baseline and the closed loops. Knows nothing of the DSL: the fuzzy
# controller comes in as a callable (the sim uses the generated header).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(fuzzc_plant
  src/model.cpp
  src/discretise.cpp
  src/lqr.cpp
  src/scenario.cpp
  src/closed_loop.cpp
  src/nonlinear.cpp
  src/nonlinear_loop.cpp
  src/holding.cpp
)
add_library(fuzzc::plant ALIAS fuzzc_plant)
target_include_directories(fuzzc_plant PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fuzzc_plant PUBLIC Eigen3::Eigen fuzzc::engine)
target_compile_features(fuzzc_plant PUBLIC cxx_std_20)

# segway-sim: the closed-loop comparison, with the fuzzy controllers that fuzzc
# generates from rules/segway.fuzzy and rules/segway_tuned.fuzzy at build time.
add_executable(segway-sim sim/main.cpp sim/main_job.cpp sim/run.cpp sim/model.cpp sim/limits.cpp sim/sweep.cpp sim/rhs.cpp sim/montecarlo.cpp
  sim/controllers.cpp sim/options.cpp sim/plots.cpp)
find_package(Threads REQUIRED)
target_link_libraries(segway-sim PRIVATE fuzzc::plant fuzzc::engine fuzzc::plot fmt::fmt Threads::Threads)
fuzzc_generate(TARGET segway-sim RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)
fuzzc_generate(TARGET segway-sim RULES ${PROJECT_SOURCE_DIR}/rules/segway_tuned.fuzzy NAMESPACE segway_tuned)
fuzzc_describe_build(TARGET segway-sim)
fuzzc_manual_page(TARGET segway-sim SUMMARY "the thesis's closed loops of a two-wheeled vehicle for a standing user")

set_target_properties(fuzzc_plant PROPERTIES EXPORT_NAME plant)
install(TARGETS fuzzc_plant EXPORT fuzzcTargets ARCHIVE COMPONENT development)
install(DIRECTORY include/ TYPE INCLUDE COMPONENT development)
install(TARGETS segway-sim RUNTIME COMPONENT tools)
