#include "fuzzy/engine/inference.hpp"

#include "fuzzy/engine/pairwise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fuzzy {
namespace {

class Run {
 public:
  Run(const System& system, SystemTrace& trace, const TermContext& context)
      : system_(system), trace_(trace), context_(context) {}

  double activation_of(std::size_t output, std::size_t term) const {
    return term_activation(system_.outputs[output], trace_.activated[output], term, context_.tolerance);
  }

  double proposition(const Proposition& p) const {
    const bool enabled = p.on_output ? system_.outputs[p.variable].enabled : system_.inputs[p.variable].enabled;
    if (!enabled) return 0.0;  // before any hedge, `not` included
    const auto hedges = hedge_specs();
    double mu = 0.0;
    if (p.term == no_term) {
      mu = 1.0;  // `any`, the last hedge written; the ones before it still apply
    } else if (p.on_output) {
      mu = activation_of(p.variable, p.term);
    } else {
      mu = trace_.memberships[p.variable][p.term];
    }
    for (std::size_t h = p.hedges.size(); h-- > 0;)
      if (!hedges[p.hedges[h].spec].replaces_term) mu = p.hedges[h].apply(mu, context_.tolerance);
    return mu;
  }

  /// The node's value; `record` (when not null) keeps every node's, by index.
  double condition(const RuleBlock& block, const SystemRule& rule, std::size_t node, std::vector<double>* record) const {
    const Condition& c = rule.nodes[node];
    double value = 0.0;
    switch (c.kind) {
      case Condition::Kind::proposition: value = proposition(c.proposition); break;
      case Condition::Kind::conjunction:
        value = tnorm_specs()[block.conjunction].apply(condition(block, rule, c.left, record), condition(block, rule, c.right, record),
                                                      context_.tolerance);
        break;
      case Condition::Kind::disjunction:
        value = snorm_specs()[block.disjunction].apply(condition(block, rule, c.left, record), condition(block, rule, c.right, record),
                                                      context_.tolerance);
        break;
    }
    if (record != nullptr) (*record)[node] = value;
    return value;
  }

  void run_block(std::size_t b) {
    class Block final : public RuleFiring {
     public:
      Block(Run& run, std::size_t b) : run_(run), block_(run.system_.blocks[b]), degrees_(run.trace_.degrees[b]), fired_(run.trace_.fired[b]) {
        degrees_.assign(block_.rules.size(), 0.0);
        if (run.trace_.record_conditions) {
          records_ = &run.trace_.conditions[b];
          records_->resize(block_.rules.size());
          for (std::size_t r = 0; r < block_.rules.size(); ++r) (*records_)[r].assign(block_.rules[r].nodes.size(), 0.0);
        }
      }
      double degree(std::size_t r) override {
        const SystemRule& rule = block_.rules[r];
        return degrees_[r] = rule.weight * run_.condition(block_, rule, rule.nodes.size() - 1, records_ ? &(*records_)[r] : nullptr);
      }
      void trigger(std::size_t r, double degree) override {
        degrees_[r] = degree;
        if (!run_.context_.tolerance.gt(degree, 0.0)) return;
        fired_.push_back({r, degree});
        const bool each_from_firing = run_.system_.semantics == Semantics::matlab;
        const double firing = degree;
        for (const Conclusion& c : block_.rules[r].conclusions) {
          const SystemOutput& out = run_.system_.outputs[c.output];
          if (!out.enabled) continue;
          if (each_from_firing) degree = firing;
          for (std::size_t h = c.hedges.size(); h-- > 0;) degree = c.hedges[h].apply(degree, run_.context_.tolerance);
          run_.trace_.activated[c.output].push_back({&out.terms[c.term], degree, block_.implication});
        }
      }

     private:
      Run& run_;
      const RuleBlock& block_;
      std::vector<double>& degrees_;
      std::vector<Firing>& fired_;
      std::vector<std::vector<double>>* records_ = nullptr;
    } block(*this, b);
    const RuleBlock& rules = system_.blocks[b];
    activation_specs()[rules.activation].activate(rules.rules.size(), rules.activation_parameters, context_.tolerance, block);
  }

  double defuzzify(std::size_t o) const {
    const SystemOutput& out = system_.outputs[o];
    const auto& activated = trace_.activated[o];
    const Defuzzifier& d = out.defuzzifier;
    if (d.family == Defuzzifier::Family::integral) {
      const AggregatedSet set{activated, out.aggregation, &context_};
      const AggregatedSamples samples(set, out.low, out.high, d.resolution, false);
      return integral_defuzzifier_specs()[d.spec].defuzzify(samples, out.low, out.high, d.resolution, context_.tolerance);
    }
    if (d.family == Defuzzifier::Family::fis) return defuzzify_fis(o);
    if (system_.semantics == Semantics::fuzzc) return defuzzify_by_term(o);
    // Automatic means Tsukamoto: fuzzylite infers the type from the first
    // activated term's wrapper, never a Constant, Linear or Function; for those
    // Tsukamoto's z is their membership at w, exactly TakagiSugeno's.
    const bool takagi_sugeno = d.type == WeightedType::takagi_sugeno;
    double sum = 0.0, weights = 0.0;
    for (const Activated& a : activated) {
      const double w = a.degree;
      const double z = takagi_sugeno ? a.term->membership(w, context_) : a.term->tsukamoto(w, out.low, out.high, context_);
      sum += w * z;
      weights += w;
    }
    return weighted_defuzzifier_specs()[d.spec].averages ? sum / weights : sum;
  }

  /// fuzzc's: over the output's terms, each activated as its rules aggregate,
  /// Σ act·value (terms whose value is not 0) and Σ act in pairwise order.
  double defuzzify_by_term(std::size_t o) const {
    const SystemOutput& out = system_.outputs[o];
    std::vector<double> products, activations;
    for (std::size_t t = 0; t < out.terms.size(); ++t) {
      const double act = activation_of(o, t), value = out.terms[t].parameters[0];
      if (value != 0.0) products.push_back(act * value);
      activations.push_back(act);
    }
    const double num = pairwise_sum(std::span(products));
    return weighted_defuzzifier_specs()[out.defuzzifier.spec].averages ? num / pairwise_sum(std::span(activations)) : num;
  }

  /// MATLAB's: Mamdani over the aggregated set; Sugeno over the fired rules,
  /// dividing by every rule's degree, a rule that concludes the output with
  /// the degree its conclusion gives it (after Octave's hedges).
  double defuzzify_fis(std::size_t o) const {
    const SystemOutput& out = system_.outputs[o];
    const auto& activated = trace_.activated[o];
    const FisDefuzzifierSpec& spec = fis_defuzzifier_specs()[out.defuzzifier.spec];
    if (spec.defuzzify) {
      const AggregatedSet set{activated, out.aggregation, &context_};
      const int points = out.defuzzifier.resolution;
      return spec.defuzzify(AggregatedSamples(set, out.low, out.high, points, true), out.low, out.high, points);
    }
    double sum = 0.0, weights = 0.0;
    for (const Activated& a : activated) {
      sum += a.degree * a.term->membership(a.degree, context_);
      weights += a.degree;
    }
    if (!spec.averages) return sum;
    for (std::size_t b = 0; b < system_.blocks.size(); ++b) {
      const auto& rules = system_.blocks[b].rules;
      for (std::size_t r = 0; r < rules.size(); ++r) {
        const auto& c = rules[r].conclusions;
        if (std::none_of(c.begin(), c.end(), [&](const Conclusion& k) { return k.output == o; })) weights += trace_.degrees[b][r];
      }
    }
    return sum / weights;
  }

 private:
  const System& system_;
  SystemTrace& trace_;
  const TermContext& context_;
};

}  // namespace

double term_activation(const SystemOutput& output, std::span<const Activated> activated, std::size_t term, const Tolerance& tolerance) {
  double result = 0.0;
  for (const Activated& a : activated) {
    if (a.term != &output.terms[term]) continue;
    result = output.aggregation == no_operator ? result + a.degree : snorm_specs()[output.aggregation].apply(result, a.degree, tolerance);
  }
  return result;
}

SystemState initial_state(const System& system) {
  return {std::vector<double>(system.outputs.size(), std::nan("")), std::vector<double>(system.outputs.size(), std::nan(""))};
}

void evaluate(const System& system, std::span<const double> inputs, SystemState& state, SystemTrace& trace) {
  if (inputs.size() != system.inputs.size())
    throw std::invalid_argument("system '" + system.name + "' takes " + std::to_string(system.inputs.size()) + " inputs, got " +
                                std::to_string(inputs.size()));
  if (state.values.size() != system.outputs.size() || state.previous.size() != system.outputs.size())
    throw std::invalid_argument("the state given is not one of system '" + system.name + "'");

  trace.inputs.resize(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const SystemInput& in = system.inputs[i];
    trace.inputs[i] = in.lock_range ? lock_to_range(inputs[i], in.low, in.high) : inputs[i];
  }
  const TermContext context{system.tolerance, trace.inputs, state.values, system.semantics};
  trace.memberships.resize(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto& terms = system.inputs[i].terms;
    trace.memberships[i].resize(terms.size());
    for (std::size_t t = 0; t < terms.size(); ++t) trace.memberships[i][t] = terms[t].membership(trace.inputs[i], context);
  }
  trace.activated.resize(system.outputs.size());
  for (auto& a : trace.activated) a.clear();
  trace.degrees.resize(system.blocks.size());
  trace.fired.resize(system.blocks.size());
  for (auto& f : trace.fired) f.clear();
  if (trace.record_conditions) trace.conditions.resize(system.blocks.size());

  Run run(system, trace, context);
  for (std::size_t b = 0; b < system.blocks.size(); ++b)
    if (system.blocks[b].enabled) run.run_block(b);

  // MATLAB's evalfis: every output takes its default only when no rule fires.
  bool fired_any = false;
  for (const auto& block : trace.fired) fired_any = fired_any || !block.empty();

  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    const SystemOutput& out = system.outputs[o];
    if (!out.enabled) continue;  // its value stays as it was
    if (std::isfinite(state.values[o])) state.previous[o] = state.values[o];
    double value = 0.0;
    if (system.semantics == Semantics::matlab)
      value = fired_any ? run.defuzzify(o) : out.default_value;
    else if (!trace.activated[o].empty())
      value = run.defuzzify(o);  // NaN from a fired rule stays NaN: no default
    else
      value = out.lock_previous && !std::isnan(state.previous[o]) ? state.previous[o] : out.default_value;
    state.values[o] = out.lock_range ? lock_to_range(value, out.low, out.high) : value;
  }
  trace.outputs.assign(state.values.begin(), state.values.end());
}

std::vector<double> evaluate(const System& system, std::span<const double> inputs, SystemState& state) {
  SystemTrace trace;
  evaluate(system, inputs, state, trace);
  return std::move(trace.outputs);
}

}  // namespace fuzzy
