// fuzzc eval FILE.fuzzy --csv IN.csv: the reference interpreter over a table of inputs.

#include <fmt/format.h>

#include <cstdio>
#include <vector>

#include "cli.hpp"
#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/csv.hpp"
#include "fuzzy/engine/interpreter.hpp"

namespace fuzzc {

const std::string_view eval_help = R"(usage: fuzzc eval FILE.fuzzy --csv IN.csv

Evaluates the rules of FILE.fuzzy with the reference interpreter at every row
of IN.csv ('-' reads standard input) and writes a CSV to standard output.

IN.csv's header names the input variables, in any order; other columns are
ignored. The output has the inputs (in the file's declaration order) followed
by one column per output, each number the shortest text that reads back to
the same double.
)";
int run_eval(Args args) {
  const CommandLine line("eval", args, {"--csv"});
  const std::string rules = line.file();
  const std::string table_path = line.value("--csv");
  if (table_path.empty()) throw UsageError("eval: give the inputs with --csv IN.csv");

  const fuzzy::Model model = load_model(rules);
  fuzzy::dsl::Source table_source;
  try {
    table_source = fuzzy::dsl::read_source(table_path == "-" ? "/dev/stdin" : table_path);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return exit_bad_input;
  }
  std::vector<std::string> names;
  for (const auto& input : model.inputs) names.push_back(input.name);
  std::vector<std::vector<double>> rows;
  try {
    rows = fuzzy::csv::numbers(fuzzy::csv::parse(table_source.text), names);
  } catch (const fuzzy::csv::Error& e) {
    if (e.line() == 0)
      fmt::print(stderr, "{}: error: {}\n", table_path, e.what());
    else
      fmt::print(stderr, "{}:{}: error: {}\n", table_path, e.line(), e.what());
    return exit_bad_input;
  }

  std::string out;
  const auto cell = [&out](std::size_t column, std::string_view text) {
    if (column > 0) out += ',';
    out += text;
  };
  for (std::size_t i = 0; i < names.size(); ++i) cell(i, names[i]);
  for (std::size_t o = 0; o < model.outputs.size(); ++o) cell(names.size() + o, model.outputs[o].name);
  out += '\n';
  fuzzy::Trace trace;
  for (const auto& row : rows) {
    fuzzy::evaluate(model, row, trace);
    for (std::size_t i = 0; i < row.size(); ++i) cell(i, fuzzy::csv::format_number(row[i]));
    for (std::size_t o = 0; o < trace.outputs.size(); ++o) cell(row.size() + o, fuzzy::csv::format_number(trace.outputs[o]));
    out += '\n';
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return exit_ok;
}

}  // namespace fuzzc
