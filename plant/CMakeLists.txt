# fuzzy::plant — the thesis's linearised vehicle + user, its discretisation,
# the LQR baseline and the closed loops. Knows nothing of the DSL: the fuzzy
# controller comes in as a callable (the sim uses the generated header).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(fuzzy_plant
  src/model.cpp
  src/discretise.cpp
  src/lqr.cpp
  src/scenario.cpp
  src/closed_loop.cpp
)
add_library(fuzzy::plant ALIAS fuzzy_plant)
target_include_directories(fuzzy_plant PUBLIC include)
target_link_libraries(fuzzy_plant PUBLIC Eigen3::Eigen fuzzy::engine)
target_compile_features(fuzzy_plant PUBLIC cxx_std_20)

# segway-sim: the closed-loop comparison, with the fuzzy controller that fuzzc
# generates from rules/segway.fuzzy at build time.
add_executable(segway-sim sim/main.cpp sim/plots.cpp sim/svg.cpp)
target_link_libraries(segway-sim PRIVATE fuzzy::plant fuzzy::engine fmt::fmt)
fuzzc_generate(TARGET segway-sim RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)
