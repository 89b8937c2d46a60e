#include "fuzzy/engine/interpreter.hpp"

#include "fuzzy/engine/pairwise.hpp"

#include <stdexcept>
#include <string>

namespace fuzzy {

void evaluate(const Model& model, std::span<const double> inputs, Trace& trace) {
  if (inputs.size() != model.inputs.size())
    throw std::invalid_argument("model '" + model.system + "' takes " + std::to_string(model.inputs.size()) +
                                " inputs, got " + std::to_string(inputs.size()));

  trace.memberships.resize(model.inputs.size());
  for (std::size_t i = 0; i < model.inputs.size(); ++i) {
    const auto& terms = model.inputs[i].terms;
    trace.memberships[i].resize(terms.size());
    for (std::size_t t = 0; t < terms.size(); ++t) trace.memberships[i][t] = membership(terms[t].ramps, inputs[i]);
  }

  trace.activations.resize(model.outputs.size());
  for (std::size_t o = 0; o < model.outputs.size(); ++o)
    trace.activations[o].assign(model.outputs[o].terms.size(), 0.0);

  const auto conjoin = conjunction_specs[model.operators.conjunction].combine;
  const auto aggregate = aggregation_specs[model.operators.aggregation].combine;
  trace.strengths.resize(model.rules.size());
  for (std::size_t r = 0; r < model.rules.size(); ++r) {
    const Rule& rule = model.rules[r];
    double strength = 1.0;  // the identity of both min and prod over [0, 1]
    for (std::size_t i = 0; i < rule.conditions.size(); ++i)
      if (rule.conditions[i] != any_term) strength = conjoin(strength, trace.memberships[i][rule.conditions[i]]);
    trace.strengths[r] = strength;
    double& act = trace.activations[rule.output][rule.term];
    act = aggregate(act, strength);
  }

  const auto finish = defuzzifier_specs[model.operators.defuzzifier].finish;
  trace.outputs.resize(model.outputs.size());
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
    const auto& terms = model.outputs[o].terms;
    // Σ act·value over the terms whose value is not 0 (adding act·0 changes nothing), Σ act over all.
    auto& sums = trace.scratch;
    sums.clear();
    for (std::size_t t = 0; t < terms.size(); ++t)
      if (terms[t].value != 0.0) sums.push_back(trace.activations[o][t] * terms[t].value);
    const double num = pairwise_sum(std::span(sums));
    sums.assign(trace.activations[o].begin(), trace.activations[o].end());
    const double den = pairwise_sum(std::span(sums));
    trace.outputs[o] = den > 0.0 ? finish(num, den) : model.outputs[o].default_value;
  }
}

std::vector<double> evaluate(const Model& model, std::span<const double> inputs) {
  Trace trace;
  evaluate(model, inputs, trace);
  return std::move(trace.outputs);
}

}  // namespace fuzzy
