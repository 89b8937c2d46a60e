# fuzzy::engine — the lowered model, the membership shapes and operators, and
# the reference interpreter. Knows nothing of the DSL.
add_library(fuzzy_engine
  src/model.cpp
  src/interpreter.cpp
  src/csv.cpp
)
add_library(fuzzy::engine ALIAS fuzzy_engine)
target_include_directories(fuzzy_engine PUBLIC include)
target_compile_features(fuzzy_engine PUBLIC cxx_std_20)
