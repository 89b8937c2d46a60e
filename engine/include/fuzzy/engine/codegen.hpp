#pragma once
// The header generators: write a Program as a standalone C++17 header with a
// branch-free `constexpr evaluate`, or as a C99 header with the same
// evaluator as `static inline` functions. They read the flat IR only.

#include <stdexcept>
#include <string>
#include <utility>

#include "fuzzy/engine/program.hpp"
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

/// The header's text. Deterministic: the same program and options give the
/// same bytes. Throws CodegenError.
[[nodiscard]] std::string generate_header(const Program& program, const CodegenOptions& options);

/// The header of a System's program (any inference family fuzzylite or MATLAB
/// has): `Inputs`, `Outputs`, `evaluate(const Inputs&)` (and a `State` it
/// advances, `evaluate(const Inputs&, State&)`, when an output locks its
/// previous value or a formula reads an output) and the structure-of-arrays
/// batch form. Double only; needs GCC or clang. Throws CodegenError.
[[nodiscard]] std::string generate_header(const SystemProgram& program, const CodegenOptions& options);

/// The C99 header: PREFIX_inputs, PREFIX_outputs, PREFIX_evaluate(const
/// PREFIX_inputs*) and the batch forms, bit for bit what generate_header's
/// evaluate() computes for the same scalar type. With scalar q15 or q31 the
/// evaluator is integer-only (Q formats in the header's comment) and the
/// header adds PREFIX_inputs_from_real and PREFIX_outputs_to_real. Throws CodegenError.
[[nodiscard]] std::string generate_c_header(const Program& program, const CodegenOptions& options);

/// What generate_header(program, options) does with the slots besides writing them (its
/// optimisations, each exact: slots left out, kept sums, terms and rules in lanes, integral
/// outputs scanned together), one line each, for `fuzzc ir --header`.
[[nodiscard]] std::string describe_header_plan(const SystemProgram& program, const CodegenOptions& options);

/// The C99 header of a System's program: PREFIX_inputs, PREFIX_outputs,
/// PREFIX_evaluate(const PREFIX_inputs*) (with a PREFIX_state* when the program
/// has state, PREFIX_HAS_STATE 1, and PREFIX_initial_state()) and the batch
/// forms, the interpreter's outputs bit for bit in double. Plain C99: scalar,
/// no compiler extension. Double or float. Throws CodegenError.
[[nodiscard]] std::string generate_c_header(const SystemProgram& program, const CodegenOptions& options);

}  // namespace fuzzy
