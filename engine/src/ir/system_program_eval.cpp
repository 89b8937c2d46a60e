// The in-process evaluator of the flat IR, and its text dump. Each
// instruction calls the same list entry the interpreter calls.

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "fuzzy/engine/shortest.hpp"
#include "fuzzy/engine/system_program.hpp"

namespace fuzzy {
namespace {

using Op = SystemProgram::Op;

/// The aggregated set at the samples, from the output's tables and the
/// activations' slots: AggregatedSet::membership's fold, term by term.
class TableSamples final : public SetSamples {
 public:
  TableSamples(const SystemProgram::Output& output, const std::vector<double>& slots, const Tolerance& tolerance)
      : out_(output), slots_(slots), tolerance_(tolerance) {}
  double at(int i) const override { return fold(static_cast<std::size_t>(i)); }
  double from_high(int j) const override { return fold(static_cast<std::size_t>(SystemProgram::samples(out_) + j)); }

 private:
  double fold(std::size_t sample) const {
    double mu = 0.0;
    for (const SystemProgram::Activation& a : out_.activations) {
      if (slots_[a.fired] == 0.0) continue;
      const double implied = tnorm_specs()[a.implication].apply(out_.tables[a.table][sample], slots_[a.degree], tolerance_);
      mu = snorm_specs()[out_.aggregation].apply(mu, implied, tolerance_);
    }
    return mu;
  }
  const SystemProgram::Output& out_;
  const std::vector<double>& slots_;
  const Tolerance& tolerance_;
};

double defuzzify(const SystemProgram& p, const SystemProgram::Output& out, const std::vector<double>& slots) {
  const TableSamples samples(out, slots, p.tolerance);
  const Defuzzifier& d = out.defuzzifier;
  if (d.family == Defuzzifier::Family::fis) return fis_defuzzifier_specs()[d.spec].defuzzify(samples, out.low, out.high, d.resolution);
  return integral_defuzzifier_specs()[d.spec].defuzzify(samples, out.low, out.high, d.resolution, p.tolerance);
}

/// Each rule's place in the ranking's order (0 first), the number of rules for those it does not trigger.
std::vector<double> places(const SystemProgram::Ranking& ranking, const std::vector<double>& slots, const Tolerance& tolerance) {
  std::vector<double> degrees;
  for (const SystemProgram::Slot d : ranking.degrees) degrees.push_back(slots[d]);
  std::vector<double> place(degrees.size(), static_cast<double>(degrees.size()));
  const std::vector<std::size_t> order = ranked_rules(degrees, ranking.greatest_first, tolerance);
  for (std::size_t k = 0; k < order.size(); ++k) place[order[k]] = static_cast<double>(k);
  return place;
}

}  // namespace

void evaluate(const SystemProgram& p, std::span<const double> inputs, ProgramState& state, std::vector<double>& slots) {
  if (inputs.size() != p.inputs.size())
    throw std::invalid_argument(fmt::format("system '{}' takes {} inputs, got {}", p.system, p.inputs.size(), inputs.size()));
  if (state.values.size() != p.outputs.size() || state.previous.size() != p.outputs.size())
    throw std::invalid_argument(fmt::format("the state given is not one of system '{}'", p.system));
  const std::size_t n = p.code.size();
  slots.resize(n + inputs.size());
  const std::span<double> locked(slots.data() + n, inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i)
    locked[i] = p.inputs[i].lock_range ? lock_to_range(inputs[i], p.inputs[i].low, p.inputs[i].high) : inputs[i];
  const TermContext context{p.tolerance, locked, state.values, p.semantics};
  const Tolerance& q = p.tolerance;
  std::vector<std::vector<double>> ranked(p.rankings.size());  // each ranking's places, at its first rank instruction
  for (std::size_t s = 0; s < n; ++s) {
    const SystemProgram::Instruction& k = p.code[s];
    const double a = slots[k.a], b = slots[k.b];
    double& v = slots[s];
    switch (k.op) {
      case Op::number: v = k.value; break;
      case Op::input: v = locked[k.index]; break;
      case Op::output: v = state.values[k.index]; break;
      case Op::membership: v = p.terms[k.index].membership(a, context); break;
      case Op::inverse: v = p.terms[k.index].tsukamoto(a, p.outputs[k.b].low, p.outputs[k.b].high, context); break;
      case Op::hedge: v = hedge_specs()[k.index].apply(a, k.value, q); break;
      case Op::tnorm: v = tnorm_specs()[k.index].apply(a, b, q); break;
      case Op::snorm: v = snorm_specs()[k.index].apply(a, b, q); break;
      case Op::add: v = a + b; break;
      case Op::multiply: v = a * b; break;
      case Op::divide: v = a / b; break;
      case Op::fires: v = q.gt(a, 0.0) ? 1.0 : 0.0; break;
      case Op::compare: v = threshold_comparisons()[k.index].passes(a, k.value, q) ? 1.0 : 0.0; break;
      case Op::both: v = a != 0.0 && b != 0.0 ? 1.0 : 0.0; break;
      case Op::either: v = a != 0.0 || b != 0.0 ? 1.0 : 0.0; break;
      case Op::pick: v = a != 0.0 ? b : slots[k.c]; break;
      case Op::rank: {
        std::vector<double>& place = ranked[k.index];
        if (place.empty()) place = places(p.rankings[k.index], slots, q);
        v = place[k.b];
        break;
      }
      case Op::defuzzify: v = defuzzify(p, p.outputs[k.index], slots); break;
      case Op::finish: {
        const SystemProgram::Output& out = p.outputs[k.index];
        if (std::isfinite(state.values[k.index])) state.previous[k.index] = state.values[k.index];
        const double previous = state.previous[k.index];
        double value = out.default_value;
        if (p.semantics == Semantics::matlab)
          value = slots[p.any_rule_fired] != 0.0 ? a : out.default_value;
        else if (slots[out.any_fired] != 0.0)
          value = a;
        else if (out.lock_previous && !std::isnan(previous))
          value = previous;
        v = state.values[k.index] = out.lock_range ? lock_to_range(value, out.low, out.high) : value;
        break;
      }
    }
  }
}

std::string dump(const SystemProgram& p) {
  static constexpr std::string_view names[] = {"number", "input",  "output", "membership", "inverse", "hedge",  "tnorm",     "snorm",
                                               "add",    "multiply", "divide", "fires",      "compare", "both",   "either",    "pick",
                                               "rank",   "defuzzify", "finish"};
  std::string out = fmt::format("system {} ({}): {} slots, {} terms\n", p.system, p.source, p.code.size(), p.terms.size());
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    const SystemProgram::Instruction& k = p.code[s];
    std::string detail;
    switch (k.op) {
      case Op::number: detail = shortest(k.value); break;
      case Op::input: detail = p.inputs[k.index].name; break;
      case Op::output: case Op::defuzzify: detail = p.outputs[k.index].name; break;
      case Op::finish: detail = fmt::format("{} s{}", p.outputs[k.index].name, k.a); break;
      case Op::membership: case Op::inverse: detail = fmt::format("{} s{}", p.terms[k.index].name, k.a); break;
      case Op::hedge: detail = fmt::format("{} s{}", hedge_specs()[k.index].keyword, k.a); break;
      case Op::tnorm: detail = fmt::format("{} s{} s{}", tnorm_specs()[k.index].keyword, k.a, k.b); break;
      case Op::snorm: detail = fmt::format("{} s{} s{}", snorm_specs()[k.index].keyword, k.a, k.b); break;
      case Op::compare: detail = fmt::format("s{} {} {}", k.a, threshold_comparisons()[k.index].keyword, shortest(k.value)); break;
      case Op::fires: detail = fmt::format("s{}", k.a); break;
      case Op::pick: detail = fmt::format("s{} s{} s{}", k.a, k.b, k.c); break;
      case Op::rank: detail = fmt::format("rule {} of ranking {} (s{})", k.b + 1, k.index, k.a); break;
      default: detail = fmt::format("s{} s{}", k.a, k.b); break;
    }
    out += fmt::format("s{} = {} {}{}\n", s, names[static_cast<std::size_t>(k.op)], detail, p.notes[s].empty() ? "" : "  # " + p.notes[s]);
  }
  for (const auto& o : p.outputs) {
    out += fmt::format("output {} = s{}:", o.name, o.value);
    for (const auto& a : o.activations) out += fmt::format(" {}(s{} if s{})", p.terms[a.term].name, a.degree, a.fired);
    out += '\n';
  }
  return out;
}

}  // namespace fuzzy
