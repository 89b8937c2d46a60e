// fuzzc compile FILE.fuzzy -o OUT.hpp: the standalone header; fuzzc ir FILE.fuzzy: the flat IR.

#include <fmt/format.h>

#include <cstdio>

#include "cli.hpp"
#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/system_program.hpp"

namespace fuzzc {

const std::string_view ir_help = R"(usage: fuzzc ir FILE [--passes | --header [--scalar double|float]]

Prints the flat IR that the evaluators and the header writers read, for any
file (.fuzzy in any semantics, .fll, .fis): one line per slot (inputs,
memberships, the rules' strengths, the masks of which rules fire, the
defuzzifiers), then each output's activations.

--passes: the IR as lowered from the file, then after each pass (ir/passes/),
with the condition under which the pass is exact and how many slots it left.

--header: what the C++ header does with the IR besides writing it, each exact.
In fuzzc's semantics, the form its writer reads: memberships, then the shared
conjunction and aggregation steps, then each output term's activation slot.
Otherwise: slots left out, running sums kept off the select chain, two terms in
one evaluation's lanes, rules in lanes, integral outputs scanned side by side
(in the header's scalar).
)";

const std::string_view compile_help = R"(usage: fuzzc compile FILE.fuzzy -o OUT.hpp [--lang c++|c] [--namespace NS] [--scalar double|float|q15|q31]
       fuzzc compile FILE.fll|FILE.fis -o OUT.hpp|OUT.h [--lang c++|c] [--namespace NS] [--scalar double|float]

Writes a standalone header with the rules of FILE.fuzzy compiled into a
branch-free evaluator. C++17 (the default):

  namespace NS {                          (default: the file's system name)
    struct Inputs  { scalar <input>; ... };   declaration order
    struct Outputs { scalar <output>; ... };
    constexpr Outputs evaluate(const Inputs&) noexcept;
    void evaluate(const Inputs*, Outputs*, std::size_t n) noexcept;           array of structures
    void evaluate(const InputArrays&, const OutputArrays&, std::size_t n) noexcept;  structure of arrays
  }

--lang c: C99, every name prefixed with NS and static inline, bit for bit the
C++ header's results for the same scalar type:

  typedef struct NS_inputs { NS_scalar <input>; ... } NS_inputs;
  typedef struct NS_outputs { NS_scalar <output>; ... } NS_outputs;
  NS_outputs NS_evaluate(const NS_inputs* in);
  void NS_evaluate_aos(const NS_inputs* in, NS_outputs* out, size_t n);
  void NS_evaluate_soa(const NS_input_arrays* in, const NS_output_arrays* out, size_t n);

--scalar q15|q31 (with --lang c): integer-only fixed point, int16_t or int32_t
values with int32_t or int64_t arithmetic; the header's first comment gives
each input's and output's Q scale, and NS_inputs_from_real and
NS_outputs_to_real convert (in double, for host tools and tests).

A fuzzylite or MATLAB system (an .fll or .fis file, or a .fuzzy file under
`semantics fuzzylite|matlab`) is written as C++17 in double (or in float, with
--scalar float), for GCC and clang:

  namespace NS {
    struct Inputs { ... }; struct Outputs { ... };
    struct State { ... };  constexpr bool has_state;   (empty unless it carries values)
    Outputs evaluate(const Inputs&) noexcept;          (systems without state)
    Outputs evaluate(const Inputs&, State&) noexcept;
    void evaluate(const InputArrays&, const OutputArrays&, std::size_t n, State* states) noexcept;
  }

and with --lang c as C99 for any C compiler (scalar, no extension), double or float:

  NS_outputs NS_evaluate(const NS_inputs* in);                  (NS_HAS_STATE 0)
  NS_outputs NS_evaluate(const NS_inputs* in, NS_state* state);  (NS_HAS_STATE 1; NS_initial_state())
  void NS_evaluate_aos(...); void NS_evaluate_soa(...);           (and NS_state* states)

bit for bit the interpreter's (fuzzylite's, MATLAB's) outputs; in float within
the bounds docs/codegen.md states of them; and with --scalar q15|q31 in fixed
point where every input term is piecewise linear (Triangle, Trapezoid,
Rectangle, Ramp, Binary, Discrete, Constant) and every consequent a Constant,
a Linear or an integral output's set, within the error docs/codegen.md
measures. Refused, at their line: an integral output over a term that reads the
variables, a Discrete term with its x out of order, and in fixed point anything
else (a curved input term, a Function or Tsukamoto consequent, a square root).

The output is the same bytes on every run. OUT is replaced only once the whole
header is written: on any error fuzzc exits 1 and leaves an existing OUT as it was.
'-o -' writes to standard output.
)";
int run_compile(Args args) {
  const CommandLine line("compile", args, {"-o", "--namespace", "--scalar", "--lang"});
  const std::string rules = line.file();
  const std::string out_path = line.value("-o");
  if (out_path.empty()) throw UsageError("compile: name the header with -o OUT.hpp");
  fuzzy::CodegenOptions options;
  options.version = FUZZC_VERSION;
  options.name_space = line.value("--namespace");
  if (!line.value("--scalar").empty()) options.scalar = line.value("--scalar");
  const std::string language = line.value("--lang").empty() ? "c++" : line.value("--lang");
  if (language != "c++" && language != "c") throw UsageError(fmt::format("compile: --lang is c++ or c, not '{}'", language));
  if (options.scalar == "q15" || options.scalar == "q31") {
    if (language != "c") throw UsageError("compile: fixed point (--scalar q15|q31) is written as C: add --lang c");
  } else if (options.scalar != "double" && options.scalar != "float") {
    throw UsageError(fmt::format("compile: --scalar is double or float (or, with --lang c, q15 or q31), not '{}'", options.scalar));
  }

  const fuzzy::System system = load_system(rules);
  std::string header;
  try {
    const fuzzy::SystemProgram program = fuzzy::compile(system);
    header = language == "c" ? fuzzy::generate_c_header(program, options) : fuzzy::generate_header(program, options);
  } catch (const fuzzy::SystemCompileError& e) {
    report_at_origin(e.origin, rules, e.what());
    return exit_bad_input;
  } catch (const fuzzy::CodegenError& e) {
    report_at_origin(e.origin, rules, e.what());
    return exit_bad_input;
  }
  return write_or_report(out_path, header);
}

int run_ir(Args args) {
  const CommandLine line("ir", args, {"--scalar"}, {"--header", "--passes"});
  const std::string file = line.file();
  fuzzy::CodegenOptions options;
  if (!line.value("--scalar").empty()) options.scalar = line.value("--scalar");
  if (options.scalar != "double" && options.scalar != "float") throw UsageError("ir: --scalar is double or float");
  if (line.flag("--header") && line.flag("--passes")) throw UsageError("ir: --passes or --header, not both");
  const fuzzy::System system = load_system(file);
  std::string text;
  try {
    if (line.flag("--passes")) {
      fuzzy::SystemProgram program = fuzzy::lower(system);
      text = fmt::format("# lowered: {} slots\n{}", program.code.size(), fuzzy::dump(program));
      for (const fuzzy::Pass& pass : fuzzy::passes()) {
        program = pass.run(std::move(program));
        text += fmt::format("\n# after {} (exact where {}): {} slots\n{}", pass.name, pass.exact_when, program.code.size(), fuzzy::dump(program));
      }
    } else {
      const fuzzy::SystemProgram program = fuzzy::compile(system);
      // fuzzc's header writer reads the fuzzc form, which describe_header_plan gives alone.
      if (program.semantics != fuzzy::Semantics::fuzzc || !line.flag("--header")) text = fuzzy::dump(program);
      if (line.flag("--header")) text += fuzzy::describe_header_plan(program, options);
    }
  } catch (const fuzzy::SystemCompileError& e) {
    report_at_origin(e.origin, file, e.what());
    return exit_bad_input;
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
  return exit_ok;
}

}  // namespace fuzzc
