#pragma once
// The header generators: write a compiled program (fuzzy::compile) as a
// standalone C++17 header or as a C99 header. They read the flat IR only; a
// program in fuzzc's semantics is written from its fuzzc form (the thesis's
// headers, a branch-free `constexpr evaluate`), any other by the System writers.

#include <stdexcept>
#include <string>
#include <utility>

#include "fuzzy/engine/system_program.hpp"

namespace fuzzy {

struct CodegenOptions {
  std::string name_space;       ///< empty: the system's name (C: the prefix of every name)
  std::string scalar = "double";  ///< "double" or "float"; for C also "q15" or "q31" (fixed point)
  std::string version;          ///< the generator's version, stamped in the header
};

/// A program the generator cannot write (a name C++ cannot use, say).
struct CodegenError : std::runtime_error {
  using std::runtime_error::runtime_error;
  CodegenError(const std::string& message, std::string at) : std::runtime_error(message), origin(std::move(at)) {}
  std::string origin;  ///< where in the source the error is, "file:line[:column]", when known
};

/// The header's text; deterministic, the same program and options giving the
/// same bytes. In fuzzc's semantics: `Inputs`, `Outputs`, a branch-free constexpr
/// `evaluate` and its batch form, double or float. Any other (every inference
/// family fuzzylite or MATLAB has): `Inputs`, `Outputs`, `evaluate(const Inputs&)` (and a `State` it
/// advances, `evaluate(const Inputs&, State&)`, when an output locks its
/// previous value or a formula reads an output) and the structure-of-arrays
/// batch form; needs GCC or clang. Throws CodegenError.
[[nodiscard]] std::string generate_header(const SystemProgram& program, const CodegenOptions& options);

/// What generate_header(program, options) does with the slots besides writing them (its
/// optimisations, each exact: slots left out, kept sums, terms and rules in lanes, integral
/// outputs scanned together), one line each, for `fuzzc ir --header`. In fuzzc's semantics:
/// the fuzzc form it writes (fuzzy::dump of fuzzy::fuzzc_form).
[[nodiscard]] std::string describe_header_plan(const SystemProgram& program, const CodegenOptions& options);

/// The C99 header: PREFIX_inputs, PREFIX_outputs, PREFIX_evaluate(const
/// PREFIX_inputs*) (with a PREFIX_state* when the program has state,
/// PREFIX_HAS_STATE 1, and PREFIX_initial_state()) and the batch forms, the
/// interpreter's outputs bit for bit in double. Plain C99: scalar, no compiler
/// extension. With scalar q15 or q31 the evaluator is integer-only (its Q
/// formats and error against double in the header's comment) and the header
/// adds PREFIX_inputs_from_real and PREFIX_outputs_to_real. Throws CodegenError.
[[nodiscard]] std::string generate_c_header(const SystemProgram& program, const CodegenOptions& options);

}  // namespace fuzzy
