# fuzzc::engine — the lowered model, the membership shapes and operators, and
# the reference interpreter. Knows nothing of the DSL.
add_library(fuzzc_engine
  src/model.cpp
  src/csv.cpp
  src/output_file.cpp
  src/compile.cpp
  src/dump.cpp
  src/evaluator.cpp
  src/formula.cpp
  src/system_specs.cpp
  src/inference.cpp
  src/fuzzc_semantics.cpp
  src/system_checks.cpp
  src/system_program.cpp
  src/system_program_eval.cpp
  src/fis_names.cpp
  src/mirror.cpp
)
add_library(fuzzc::engine ALIAS fuzzc_engine)
target_include_directories(fuzzc_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fuzzc_engine PUBLIC cxx_std_20)
target_link_libraries(fuzzc_engine PRIVATE fmt::fmt)

# fuzzc::codegen — writes a Program as a standalone C++17 header, and a Model
# in fuzzylite's FLL or MATLAB's FIS.
add_library(fuzzc_codegen src/codegen_common.cpp src/codegen.cpp src/codegen_c.cpp src/system_codegen.cpp src/system_samples.cpp src/system_rule_lanes.cpp src/system_writing.cpp src/system_code.cpp src/system_support.cpp src/export_fll.cpp src/export_system_fll.cpp src/export_fis.cpp src/export_system_fis.cpp)
add_library(fuzzc::codegen ALIAS fuzzc_codegen)
target_link_libraries(fuzzc_codegen PUBLIC fuzzc::engine PRIVATE fmt::fmt)

# fuzzc_plot — SVG figures: the simulator's plots and a rule file's pictures.
# Used by fuzzc and segway-sim; not installed.
find_package(ZLIB REQUIRED)
add_library(fuzzc_plot src/plot/svg.cpp src/plot/png.cpp src/plot/plots.cpp)
add_library(fuzzc::plot ALIAS fuzzc_plot)
target_link_libraries(fuzzc_plot PUBLIC fuzzc::engine PRIVATE fmt::fmt ZLIB::ZLIB)

set_target_properties(fuzzc_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(fuzzc_codegen PROPERTIES EXPORT_NAME codegen)
install(TARGETS fuzzc_engine fuzzc_codegen EXPORT fuzzcTargets ARCHIVE COMPONENT development)
install(DIRECTORY include/ TYPE INCLUDE COMPONENT development PATTERN plot EXCLUDE)
