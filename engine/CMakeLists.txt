# fuzzy::engine — the lowered model, the membership shapes and operators, and
# the reference interpreter. Knows nothing of the DSL.
add_library(fuzzy_engine
  src/model.cpp
  src/interpreter.cpp
  src/csv.cpp
  src/compile.cpp
  src/dump.cpp
  src/evaluator.cpp
)
add_library(fuzzy::engine ALIAS fuzzy_engine)
target_include_directories(fuzzy_engine PUBLIC include)
target_compile_features(fuzzy_engine PUBLIC cxx_std_20)
target_link_libraries(fuzzy_engine PRIVATE fmt::fmt)

# fuzzy::codegen — writes a Program as a standalone C++17 header.
add_library(fuzzy_codegen src/codegen.cpp src/export_fll.cpp src/export_fis.cpp)
add_library(fuzzy::codegen ALIAS fuzzy_codegen)
target_link_libraries(fuzzy_codegen PUBLIC fuzzy::engine PRIVATE fmt::fmt)
