// fuzzc explain FILE.fuzzy --set NAME=VALUE ...: one evaluation, step by step.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cli.hpp"
#include "fuzzy/engine/interpreter.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzc {

const std::string_view explain_help = R"(usage: fuzzc explain FILE.fuzzy --set INPUT=VALUE ...

Evaluates the rules once, with the reference interpreter, and shows each step:
every input's memberships, the rules that fired with their strengths (strongest
first), each output term's activation (to 6 digits), and the defuzzified value
(in full). Give every input with --set (nan and inf are accepted).
)";
namespace {



std::string unit_of(const std::string& unit) { return unit.empty() ? "" : fmt::format(" [{}]", unit); }

}  // namespace

int run_explain(Args args) {
  const CommandLine line("explain", args, {"--set"});
  const std::string rules = line.file();
  const fuzzy::Model model = load_model(rules);
  const std::vector<double> x = every_input(model, line, "explain");

  fuzzy::Trace trace;
  fuzzy::evaluate(model, x, trace);
  fmt::print("memberships\n");
  for (std::size_t i = 0; i < model.inputs.size(); ++i) {
    const auto& input = model.inputs[i];
    std::string terms;
    for (std::size_t t = 0; t < input.terms.size(); ++t)
      terms += fmt::format("  {} {:.6g}", input.terms[t].name, trace.memberships[i][t]);
    fmt::print("  {} = {}{}:{}\n", input.name, fuzzy::shortest(x[i]), unit_of(input.unit), terms);
  }
  std::vector<std::size_t> fired(model.rules.size());
  std::iota(fired.begin(), fired.end(), 0);
  fired.erase(std::remove_if(fired.begin(), fired.end(), [&](std::size_t r) { return !(trace.strengths[r] > 0); }), fired.end());
  std::stable_sort(fired.begin(), fired.end(), [&](std::size_t a, std::size_t b) { return trace.strengths[a] > trace.strengths[b]; });
  fmt::print("\n{} of {} rules fired ({})\n", fired.size(), model.rules.size(),
             fuzzy::conjunction_specs[model.operators.conjunction].keyword);
  for (const std::size_t r : fired) {
    const auto& rule = model.rules[r];
    fmt::print("  {:<9.6g} {} -> {} is {}\n", trace.strengths[r], rule.origin, model.outputs[rule.output].name,
               model.outputs[rule.output].terms[rule.term].name);
  }
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
    const auto& output = model.outputs[o];
    fmt::print("\n{}{}: activations ({})\n", output.name, unit_of(output.unit), fuzzy::aggregation_specs[model.operators.aggregation].keyword);
    for (std::size_t t = 0; t < output.terms.size(); ++t)
      fmt::print("  {:<6} = {:<8} {:.6g}\n", output.terms[t].name, fuzzy::shortest(output.terms[t].value), trace.activations[o][t]);
    const bool fired_any = std::any_of(trace.activations[o].begin(), trace.activations[o].end(), [](double a) { return a > 0; });
    fmt::print("  {} = {}{}\n", output.name, fuzzy::shortest(trace.outputs[o]),
               fired_any ? fmt::format(" ({})", fuzzy::defuzzifier_specs[model.operators.defuzzifier].meaning)
                         : " (no rule fired: the default)");
  }
  return exit_ok;
}

}  // namespace fuzzc
