// fuzzc eval FILE.fuzzy|FILE.fll|FILE.fis --csv IN.csv: the reference interpreter over a table of inputs.

#include <fmt/format.h>

#include <cstdio>
#include <span>
#include <optional>
#include <vector>

#include "cli.hpp"
#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/csv.hpp"
#include "fuzzy/engine/inference.hpp"

namespace fuzzc {

const std::string_view eval_help = R"(usage: fuzzc eval FILE.fuzzy|FILE.fll|FILE.fis --csv IN.csv

Evaluates the rules of FILE.fuzzy with the reference interpreter at every row
of IN.csv ('-' reads standard input) and writes a CSV to standard output.

A fuzzylite file (.fll), or a .fuzzy file that declares 'semantics
fuzzylite', means what fuzzylite 6 computes: its rows are evaluated in order
on one state, as fuzzylite's engine would see them, so an output with
lock-previous keeps its last value through rows where no rule fires. A
MATLAB FIS (.fis), or a .fuzzy file that declares 'semantics matlab', means
what MATLAB's evalfis computes (the middle of an output's range where no rule
fires).

IN.csv's header names the input variables, in any order; other columns are
ignored. The output has the inputs (in the file's declaration order) followed
by one column per output, each number the shortest text that reads back to
the same double.
)";
namespace {

/// The rows of `table_path` as numbers for the inputs `names`; nothing after printing why.
std::optional<std::vector<std::vector<double>>> read_rows(const std::string& table_path, const std::vector<std::string>& names) {
  fuzzy::dsl::Source table_source;
  try {
    table_source = fuzzy::dsl::read_source(table_path == "-" ? "/dev/stdin" : table_path);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return std::nullopt;
  }
  try {
    return fuzzy::csv::numbers(fuzzy::csv::parse(table_source.text), names);
  } catch (const fuzzy::csv::Error& e) {
    if (e.line() == 0)
      fmt::print(stderr, "{}: error: {}\n", table_path, e.what());
    else
      fmt::print(stderr, "{}:{}: error: {}\n", table_path, e.line(), e.what());
    return std::nullopt;
  }
}

/// Writes the inputs and outputs of every row, `evaluate` giving the outputs of one.
template <class Evaluate>
void write_table(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                 const std::vector<std::vector<double>>& rows, Evaluate evaluate) {
  std::string out;
  const auto cell = [&out](std::size_t column, std::string_view text) {
    if (column > 0) out += ',';
    out += text;
  };
  for (std::size_t i = 0; i < inputs.size(); ++i) cell(i, inputs[i]);
  for (std::size_t o = 0; o < outputs.size(); ++o) cell(inputs.size() + o, outputs[o]);
  out += '\n';
  for (const auto& row : rows) {
    const std::span<const double> y = evaluate(row);
    for (std::size_t i = 0; i < row.size(); ++i) cell(i, fuzzy::csv::format_number(row[i]));
    for (std::size_t o = 0; o < y.size(); ++o) cell(row.size() + o, fuzzy::csv::format_number(y[o]));
    out += '\n';
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
}

int eval_system(const std::string& path, const std::string& table_path) {
  const fuzzy::System system = load_system(path);
  const std::vector<std::string> inputs = fuzzy::names_of(system.inputs), outputs = fuzzy::names_of(system.outputs);
  const auto rows = read_rows(table_path, inputs);
  if (!rows) return exit_bad_input;
  fuzzy::SystemState state = fuzzy::initial_state(system);
  fuzzy::SystemTrace trace;
  write_table(inputs, outputs, *rows, [&](const std::vector<double>& row) {
    fuzzy::evaluate(system, row, state, trace);
    return std::span<const double>(trace.outputs);
  });
  return exit_ok;
}

}  // namespace

int run_eval(Args args) {
  const CommandLine line("eval", args, {"--csv"});
  const std::string rules = line.file();
  const std::string table_path = line.value("--csv");
  if (table_path.empty()) throw UsageError("eval: give the inputs with --csv IN.csv");
  return eval_system(rules, table_path);
}

}  // namespace fuzzc
