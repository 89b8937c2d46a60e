# fuzzc::engine — the System (model/: every semantics, term class, hedge, norm
# and defuzzifier, one list each), its reference interpreter (interpreter/),
# the flat IR with its lowering, its passes (ir/passes/) and in-process
# evaluators (ir/), and the
# CSV and atomic-output helpers (io/). Knows nothing of the DSL.
add_library(fuzzc_engine
  src/model/fuzzc_semantics.cpp
  src/model/system_specs.cpp
  src/model/formula.cpp
  src/model/fis_names.cpp
  src/model/system_checks.cpp
  src/interpreter/inference.cpp
  src/ir/lower_fuzzc.cpp
  src/ir/passes/passes.cpp
  src/ir/passes/factor_lattice.cpp
  src/ir/fuzzc_form.cpp
  src/ir/mirror.cpp
  src/ir/dump.cpp
  src/ir/evaluator.cpp
  src/ir/system_evaluator.cpp
  src/ir/system_program.cpp
  src/ir/system_program_eval.cpp
  src/io/csv.cpp
  src/io/output_file.cpp
)
add_library(fuzzc::engine ALIAS fuzzc_engine)
target_include_directories(fuzzc_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(fuzzc_engine PRIVATE src)
target_compile_features(fuzzc_engine PUBLIC cxx_std_20)
target_link_libraries(fuzzc_engine PRIVATE fmt::fmt)

# fuzzc::codegen — the header writers (codegen/cpp: C++17, codegen/c: C99, each
# from the IR: its fuzzc form, or any other system's; codegen/common: what they share) and the
# exporters to fuzzylite's FLL and MATLAB's FIS (export/).
add_library(fuzzc_codegen
  src/codegen/common/codegen_common.cpp
  src/codegen/cpp/codegen.cpp
  src/codegen/c/codegen_c.cpp
  src/codegen/cpp/system_codegen.cpp
  src/codegen/c/system_c.cpp
  src/codegen/c/system_c_code.cpp
  src/codegen/c/system_c_fixed.cpp
  src/codegen/cpp/system_samples.cpp
  src/codegen/cpp/system_rule_lanes.cpp
  src/codegen/cpp/system_plan.cpp
  src/codegen/common/system_writing.cpp
  src/codegen/common/system_code.cpp
  src/codegen/cpp/system_support.cpp
  src/export/export_system_fll.cpp
  src/export/export_fuzzc_fis.cpp
  src/export/export_system_fis.cpp
)
add_library(fuzzc::codegen ALIAS fuzzc_codegen)
target_include_directories(fuzzc_codegen PRIVATE src/codegen)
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
