// An application embedding fuzzc through its installed libraries: loads a
// .fuzzy file at run time, evaluates it at the rows of a CSV with both the
// reference interpreter and the in-process evaluator, and prints the CSV that
// `fuzzc eval` prints. Exits 1 if the two evaluators ever disagree.
//
//   embedding RULES.fuzzy POINTS.csv
#include <cstdio>
#include <string>
#include <vector>

#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/csv.hpp"
#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/engine/fuzzc_form.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: embedding RULES.fuzzy POINTS.csv\n");
    return 2;
  }
  const fuzzy::dsl::Source rules = fuzzy::dsl::read_source(argv[1]);
  fuzzy::dsl::Diagnostics diagnostics;
  const auto model = fuzzy::dsl::load_system(rules, diagnostics);
  const std::string report = fuzzy::dsl::format(rules, diagnostics);
  std::fputs(report.c_str(), stderr);
  if (!model) return 1;

  std::vector<std::string> names;
  for (const auto& input : model->inputs) names.push_back(input.name);
  const auto points = fuzzy::dsl::read_source(argv[2]);
  const auto rows = fuzzy::csv::numbers(fuzzy::csv::parse(points.text), names);

  fuzzy::Evaluator evaluator(fuzzy::compile(*model));
  const fuzzy::System system = *model;
  fuzzy::SystemState state = fuzzy::initial_state(system);
  std::string out;
  for (const auto& name : names) out += name + ",";
  for (const auto& output : model->outputs) out += output.name + (&output == &model->outputs.back() ? "\n" : ",");
  for (const auto& row : rows) {
    const std::vector<double> reference = fuzzy::evaluate(system, row, state);
    const std::vector<double> flat = evaluator.evaluate(row);
    for (std::size_t o = 0; o < reference.size(); ++o) {
      if (!(reference[o] == flat[o]) && !(reference[o] != reference[o] && flat[o] != flat[o])) {
        std::fprintf(stderr, "the evaluator gives %.17g where the interpreter gives %.17g\n", flat[o], reference[o]);
        return 1;
      }
    }
    for (const double x : row) out += fuzzy::csv::format_number(x) + ",";
    for (std::size_t o = 0; o < reference.size(); ++o)
      out += fuzzy::csv::format_number(reference[o]) + (o + 1 == reference.size() ? "\n" : ",");
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}
