// Lowers a System into the flat IR (fuzzy/engine/system_program.hpp): the
// interpreter's evaluation unrolled, in its order, with every `if` of it a mask.

#include "fuzzy/engine/system_program.hpp"

#include "ir/lower_fuzzc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <tuple>

namespace fuzzy {
namespace {

using Slot = SystemProgram::Slot;
using Op = SystemProgram::Op;
using Instruction = SystemProgram::Instruction;

/// Whether a term's value depends on more than its argument.
bool reads_variables(const Term& term) {
  const TermSpec& spec = term_specs()[term.spec];
  if (spec.arity == TermArity::coefficients) return true;
  if (spec.arity != TermArity::formula) return false;
  for (const FormulaStep& step : term.formula.steps)
    if (step.kind == FormulaStep::Kind::input || step.kind == FormulaStep::Kind::output) return true;
  return false;
}

bool reads_outputs(const Term& term) {
  for (const FormulaStep& step : term.formula.steps)
    if (step.kind == FormulaStep::Kind::output) return true;
  return false;
}

class Lowering {
 public:
  explicit Lowering(const System& system) : s_(system) {
    p_.system = system.name;
    p_.source = system.source;
    p_.semantics = system.semantics;
    p_.tolerance = system.tolerance;
    if (!system.blocks.empty()) p_.conjunction = system.blocks.front().conjunction;
    for (const SystemInput& in : system.inputs) p_.inputs.push_back({in.name, in.low, in.high, in.lock_range, in.unit, in.origin});
    for (const SystemOutput& out : system.outputs) {
      SystemProgram::Output o;
      o.name = out.name;
      o.unit = out.unit;
      o.origin = out.origin;
      o.enabled = out.enabled;
      o.low = out.low;
      o.high = out.high;
      o.lock_range = out.lock_range;
      o.lock_previous = out.lock_previous;
      o.default_value = out.default_value;
      o.defuzzifier = out.defuzzifier;
      o.aggregation = out.aggregation;
      p_.outputs.push_back(std::move(o));
      if (!out.enabled || out.lock_previous) p_.stateful = true;
      for (const Term& t : out.terms)
        if (term_specs()[t.spec].arity == TermArity::formula && reads_outputs(t)) p_.stateful = true;
    }
    for (const SystemInput& in : system.inputs)
      for (const Term& t : in.terms)
        if (term_specs()[t.spec].arity == TermArity::formula && reads_outputs(t)) p_.stateful = true;
  }

  SystemProgram run() {
    zero_ = number(0.0);
    never_ = emit({Op::fires, 0, zero_});
    for (std::size_t i = 0; i < s_.inputs.size(); ++i) inputs_.push_back(emit({Op::input, index(i)}));
    tested_.assign(s_.outputs.size(), false);
    for (const RuleBlock& block : s_.blocks)
      for (const SystemRule& rule : block.rules)
        for (const Condition& c : rule.nodes)
          if (c.kind == Condition::Kind::proposition && c.proposition.on_output) tested_[c.proposition.variable] = true;
    for (std::size_t o = 0; o < s_.outputs.size(); ++o) {
      accumulated_.emplace_back(s_.outputs[o].terms.size(), zero_);
      p_.outputs[o].any_fired = never_;
    }
    p_.any_rule_fired = never_;
    rule_degrees_.resize(s_.blocks.size());
    for (std::size_t b = 0; b < s_.blocks.size(); ++b)
      if (s_.blocks[b].enabled) block(b);
    rule_origin_.clear();
    for (std::size_t o = 0; o < s_.outputs.size(); ++o) {
      if (!s_.outputs[o].enabled) {
        p_.outputs[o].value = emit({Op::output, index(o)});  // it keeps its value
        continue;
      }
      const Slot defuzzified = defuzzify(o);
      p_.outputs[o].value = note(emit({Op::finish, index(o), defuzzified}), fmt::format("{}'s value", s_.outputs[o].name));
    }
    return std::move(p_);
  }

 private:
  static std::uint32_t index(std::size_t i) { return static_cast<std::uint32_t>(i); }

  /// The instruction's slot; an equal pure instruction before it is reused.
  Slot emit(const Instruction& instruction) {
    const bool pure = instruction.op != Op::defuzzify && instruction.op != Op::finish && instruction.op != Op::output &&
                      !((instruction.op == Op::membership || instruction.op == Op::inverse) &&
                        term_specs()[p_.terms[instruction.index].spec].arity == TermArity::formula);
    const auto key = std::tuple(instruction.op, instruction.index, instruction.a, instruction.b, instruction.c,
                                std::bit_cast<std::uint64_t>(instruction.value));
    if (pure) {
      if (const auto found = seen_.find(key); found != seen_.end()) return found->second;
    }
    const Slot slot = static_cast<Slot>(p_.code.size());
    p_.code.push_back(instruction);
    p_.notes.emplace_back();
    const bool term = instruction.op == Op::membership || instruction.op == Op::inverse;
    p_.origins.push_back(term ? p_.terms[instruction.index].origin : rule_origin_);
    if (pure) seen_.emplace(key, slot);
    return slot;
  }
  Slot number(double v) { return emit({Op::number, 0, 0, 0, 0, v}); }
  /// `slot`, with `text` as its note unless it has one (a shared slot keeps its first).
  Slot note(Slot slot, std::string text) {
    if (p_.notes[slot].empty()) p_.notes[slot] = std::move(text);
    return slot;
  }
  Slot op(Op kind, Slot a, Slot b, std::uint32_t spec = 0) { return emit({kind, spec, a, b}); }
  Slot pick(Slot mask, Slot yes, Slot no) { return yes == no ? yes : emit({Op::pick, 0, mask, yes, no}); }

  std::uint32_t term(bool on_output, std::size_t variable, std::size_t t) {
    const auto key = std::tuple(on_output, variable, t);
    if (const auto found = terms_.find(key); found != terms_.end()) return found->second;
    const Term& source = on_output ? s_.outputs[variable].terms[t] : s_.inputs[variable].terms[t];
    const auto i = index(p_.terms.size());
    p_.terms.push_back(source);
    terms_.emplace(key, i);
    return i;
  }

  Slot proposition(const Proposition& prop) {
    const bool enabled = prop.on_output ? s_.outputs[prop.variable].enabled : s_.inputs[prop.variable].enabled;
    if (!enabled) return zero_;  // before any hedge, `not` included
    Slot mu = 0;
    if (prop.term == no_term)
      mu = number(1.0);
    else if (prop.on_output)
      mu = accumulated_[prop.variable][prop.term];
    else
      mu = note(emit({Op::membership, term(false, prop.variable, prop.term), inputs_[prop.variable]}),
                fmt::format("{} is {}", s_.inputs[prop.variable].name, s_.inputs[prop.variable].terms[prop.term].name));
    for (std::size_t h = prop.hedges.size(); h-- > 0;) {
      const Hedge& hedge = prop.hedges[h];
      if (!hedge_specs()[hedge.spec].replaces_term) mu = emit({Op::hedge, index(hedge.spec), mu, 0, 0, hedge.exponent});
    }
    return mu;
  }

  Slot condition(const RuleBlock& block, const SystemRule& rule, std::size_t node) {
    const Condition& c = rule.nodes[node];
    switch (c.kind) {
      case Condition::Kind::proposition: return proposition(c.proposition);
      case Condition::Kind::conjunction: {
        const Slot left = condition(block, rule, c.left);
        return op(Op::tnorm, left, condition(block, rule, c.right), index(block.conjunction));
      }
      case Condition::Kind::disjunction: {
        const Slot left = condition(block, rule, c.left);
        return op(Op::snorm, left, condition(block, rule, c.right), index(block.disjunction));
      }
    }
    return zero_;
  }

  Slot degree(const RuleBlock& block, std::size_t r) {
    const SystemRule& rule = block.rules[r];
    rule_origin_ = rule.origin;
    const Slot c = condition(block, rule, rule.nodes.size() - 1);
    return rule.weight == 1.0 ? c : op(Op::multiply, number(rule.weight), c);
  }

  /// The activation method as masks, in its order of triggering.
  void block(std::size_t b) {
    const RuleBlock& rules = s_.blocks[b];
    const std::size_t n = rules.rules.size();
    const ActivationSpec& method = activation_specs()[rules.activation];
    const ActivationParameters& parameters = rules.activation_parameters;
    rule_degrees_[b].assign(n, zero_);
    const std::string_view name = method.keyword;
    if (name == "General" || name == "Threshold") {
      for (std::size_t r = 0; r < n; ++r) {
        const Slot d = degree(rules, r);
        Slot fired = emit({Op::fires, 0, d});
        if (name == "Threshold")
          fired = op(Op::both, emit({Op::compare, index(parameters.comparison), d, 0, 0, parameters.threshold}), fired);
        trigger(b, r, d, fired);
      }
    } else if (name == "First" || name == "Last") {
      // fuzzylite counts the triggered rules in an int: `activated < count`.
      const double most = static_cast<double>(static_cast<int>(parameters.count));
      const std::size_t less = threshold_index("<"), at_least = threshold_index(">=");
      Slot count = zero_;
      const Slot one = number(1.0);
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t r = name == "First" ? k : n - 1 - k;
        const Slot d = degree(rules, r);
        const Slot eligible = op(Op::both, emit({Op::fires, 0, d}), emit({Op::compare, index(at_least), d, 0, 0, parameters.threshold}));
        const Slot fired = op(Op::both, eligible, emit({Op::compare, index(less), count, 0, 0, most}));
        trigger(b, r, d, fired);
        count = pick(fired, op(Op::add, count, one), count);
      }
    } else if (name == "Proportional") {
      std::vector<Slot> degrees;
      Slot sum = zero_;
      for (std::size_t r = 0; r < n; ++r) {
        degrees.push_back(degree(rules, r));
        sum = op(Op::add, sum, degrees.back());
      }
      for (std::size_t r = 0; r < n; ++r) {
        const Slot d = op(Op::divide, degrees[r], sum);
        trigger(b, r, d, emit({Op::fires, 0, d}));
      }
    } else if (name == "Highest" || name == "Lowest") {
      // Every degree first, then the triggers in the order the rules pop: the activations keep
      // a fixed order (place, then rule), and a rule concludes at place k where its rank is k.
      SystemProgram::Ranking ranking{name == "Highest", {}, 0};
      for (std::size_t r = 0; r < n; ++r) ranking.degrees.push_back(degree(rules, r));
      const int count = static_cast<int>(parameters.count);  // fuzzylite: `activated++ < count`, an int
      ranking.places = count <= 0 ? 0 : std::min(static_cast<std::size_t>(count), n);
      const std::uint32_t id = index(p_.rankings.size());
      p_.rankings.push_back(ranking);
      std::vector<Slot> places;
      for (std::size_t r = 0; r < n; ++r) places.push_back(emit({Op::rank, id, ranking.degrees[r], static_cast<Slot>(r)}));
      const std::uint32_t equal = index(threshold_index("=="));
      for (std::size_t k = 0; k < ranking.places; ++k)
        for (std::size_t r = 0; r < n; ++r)
          trigger(b, r, ranking.degrees[r], emit({Op::compare, equal, places[r], 0, 0, static_cast<double>(k)}),
                  fmt::format(" (place {} of {})", k + 1, name));
    }
    p_.rule_count += n;
  }

  static std::size_t threshold_index(std::string_view keyword) {
    const auto list = threshold_comparisons();
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].keyword == keyword) return i;
    return 0;
  }

  void trigger(std::size_t b, std::size_t r, Slot degree, Slot fired, std::string_view place = "") {
    const RuleBlock& block = s_.blocks[b];
    const SystemRule& rule = block.rules[r];
    rule_origin_ = rule.origin;
    // The file's name without its folder: generated code must not depend on where it was built.
    const std::string origin = rule.origin.substr(rule.origin.find_last_of('/') == std::string::npos ? 0 : rule.origin.find_last_of('/') + 1);
    note(fired, fmt::format("{} fires{}: {}", origin.empty() ? fmt::format("rule {}", r + 1) : origin, place, rule_text(s_, rule, Grouping::needed)));
    rule_degrees_[b][r] = degree;
    p_.any_rule_fired = p_.any_rule_fired == never_ ? fired : op(Op::either, p_.any_rule_fired, fired);
    Slot running = degree;
    for (const Conclusion& c : block.rules[r].conclusions) {
      const SystemOutput& out = s_.outputs[c.output];
      if (!out.enabled) continue;
      if (s_.semantics == Semantics::matlab) running = degree;
      for (std::size_t h = c.hedges.size(); h-- > 0;)
        running = emit({Op::hedge, index(c.hedges[h].spec), running, 0, 0, c.hedges[h].exponent});
      SystemProgram::Output& o = p_.outputs[c.output];
      o.activations.push_back({term(true, c.output, c.term), running, fired, block.implication, 0, {}});
      o.any_fired = o.any_fired == never_ ? fired : op(Op::either, o.any_fired, fired);
      if (!tested_[c.output]) continue;
      Slot& acc = accumulated_[c.output][c.term];
      const Slot more = out.aggregation == no_operator ? op(Op::add, acc, running) : op(Op::snorm, acc, running, index(out.aggregation));
      acc = pick(fired, more, acc);
    }
  }

  Slot defuzzify(std::size_t o) {
    const SystemOutput& out = s_.outputs[o];
    SystemProgram::Output& program_output = p_.outputs[o];
    const Defuzzifier& d = out.defuzzifier;
    const bool integral = d.family == Defuzzifier::Family::integral ||
                          (d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify != nullptr);
    if (integral) {
      tabulate(o);
      return emit({Op::defuzzify, index(o)});
    }
    if (d.family != Defuzzifier::Family::weighted && d.family != Defuzzifier::Family::fis)
      throw SystemCompileError(out.origin, fmt::format("output '{}' has no defuzzifier", out.name));
    const bool fis = d.family == Defuzzifier::Family::fis;
    const bool takagi_sugeno = fis || d.type == WeightedType::takagi_sugeno;
    Slot sum = zero_, weights = zero_;
    for (const SystemProgram::Activation& a : program_output.activations) {
      const Term& t = p_.terms[a.term];
      const bool inverse = !takagi_sugeno && term_specs()[t.spec].tsukamoto != nullptr;
      const Slot z = emit({inverse ? Op::inverse : Op::membership, a.term, a.degree, index(o)});
      sum = pick(a.fired, op(Op::add, sum, op(Op::multiply, a.degree, z)), sum);
      weights = pick(a.fired, op(Op::add, weights, a.degree), weights);
    }
    const bool averages = fis ? fis_defuzzifier_specs()[d.spec].averages : weighted_defuzzifier_specs()[d.spec].averages;
    if (!averages) return sum;
    if (fis) {
      // evalfis divides by every rule's degree: those that do not conclude this output too.
      for (std::size_t b = 0; b < s_.blocks.size(); ++b) {
        if (!s_.blocks[b].enabled) continue;
        for (std::size_t r = 0; r < s_.blocks[b].rules.size(); ++r) {
          const auto& c = s_.blocks[b].rules[r].conclusions;
          if (std::none_of(c.begin(), c.end(), [&](const Conclusion& k) { return k.output == o; }))
            weights = op(Op::add, weights, rule_degrees_[b][r]);
        }
      }
    }
    return op(Op::divide, sum, weights);
  }

  /// The output terms' memberships where the defuzzifier samples them.
  void tabulate(std::size_t o) {
    const SystemOutput& out = s_.outputs[o];
    SystemProgram::Output& program_output = p_.outputs[o];
    const int n = SystemProgram::samples(program_output);
    const bool fis = out.defuzzifier.family == Defuzzifier::Family::fis;
    const bool bisector = !fis && integral_defuzzifier_specs()[out.defuzzifier.spec].keyword == "Bisector";
    const TermContext context{s_.tolerance, {}, {}};
    std::map<std::uint32_t, std::uint32_t> tables;
    for (SystemProgram::Activation& a : program_output.activations) {
      if (const auto found = tables.find(a.term); found != tables.end()) {
        a.table = found->second;
        continue;
      }
      const Term& t = p_.terms[a.term];
      if (reads_variables(t))
        throw SystemCompileError(out.origin, fmt::format("output '{}' integrates term '{}', which reads the variables: its "
                                                         "samples are not constants, so they cannot be tabulated",
                                                         out.name, t.name));
      std::vector<double> table;
      if (std::isfinite(out.low + out.high)) {  // else the defuzzifier gives NaN without sampling
        for (int i = 0; i < n; ++i)
          table.push_back(t.membership(fis ? matlab_sample(out.low, out.high, n, i) : fuzzylite_sample(out.low, out.high, n, i), context));
        for (int j = 0; bisector && j < n; ++j) table.push_back(t.membership(fuzzylite_sample_from_high(out.low, out.high, n, j), context));
      }
      a.table = index(program_output.tables.size());
      tables.emplace(a.term, a.table);
      program_output.tables.push_back(std::move(table));
    }
  }

  const System& s_;
  SystemProgram p_;
  Slot zero_ = 0, never_ = 0;
  std::string rule_origin_;  ///< the rule being lowered: its slots' origin
  std::vector<Slot> inputs_;
  std::vector<bool> tested_;                     ///< per output: whether a rule tests it (a chained system)
  std::vector<std::vector<Slot>> accumulated_;   ///< per output term: its activation so far (chained rules read it)
  std::vector<std::vector<Slot>> rule_degrees_;  ///< [block][rule]
  std::map<std::tuple<bool, std::size_t, std::size_t>, std::uint32_t> terms_;
  std::map<std::tuple<Op, std::uint32_t, Slot, Slot, Slot, std::uint64_t>, Slot> seen_;
};

}  // namespace

std::size_t slot_operands(Op op) noexcept {
  switch (op) {
    case Op::number: case Op::input: case Op::output: case Op::defuzzify: return 0;
    case Op::membership: case Op::inverse: case Op::hedge: case Op::fires: case Op::compare: case Op::rank: case Op::finish: return 1;
    case Op::pick: return 3;
    default: return 2;  // tnorm, snorm, add, multiply, divide, both, either
  }
}

int SystemProgram::samples(const Output& output) noexcept { return output.defuzzifier.resolution; }

SystemProgram lower(const System& system) { return system.semantics == Semantics::fuzzc ? lower_fuzzc(system) : Lowering(system).run(); }

SystemProgram compile(const System& system) {
  SystemProgram program = lower(system);
  for (const Pass& pass : passes()) program = pass.run(std::move(program));
  return program;
}

ProgramState initial_state(const SystemProgram& program) {
  return {std::vector<double>(program.outputs.size(), std::nan("")), std::vector<double>(program.outputs.size(), std::nan(""))};
}

}  // namespace fuzzy
