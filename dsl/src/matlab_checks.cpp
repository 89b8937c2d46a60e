#include "matlab_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "fuzzy/dsl/spelling.hpp"
#include "fuzzy/engine/fis_names.hpp"

namespace fuzzy::dsl {
namespace {

class MatlabChecks {
 public:
  explicit MatlabChecks(Diagnostics& diagnostics) : diag_(diagnostics) {}

  void run(const ast::File& file) {
    std::size_t inputs = 0;
    for (const auto& d : file.declarations) {
      if (const auto* in = std::get_if<ast::InputDecl>(&d)) input_order_[in->name.text] = inputs++;
      if (const auto* out = std::get_if<ast::OutputDecl>(&d)) outputs_.insert(out->name.text);
    }
    // What a FIS's [System] always names.
    const auto declared = [&](std::string_view keyword) {
      return std::any_of(file.declarations.begin(), file.declarations.end(), [&](const ast::Declaration& d) {
        const auto* op = std::get_if<ast::OperatorDecl>(&d);
        return op != nullptr && op->keyword.text == keyword && op->value.text != "none";
      });
    };
    if (outputs_.empty()) diag_.error(file.system.position, "a FIS has at least one output");
    for (const auto keyword : {"conjunction", "disjunction", "defuzzifier"})
      if (!declared(keyword)) diag_.error(file.system.position, fmt::format("a FIS names every method: give the {}", keyword));
    for (const auto& d : file.declarations) std::visit([&](const auto& decl) { check(decl); }, d);
  }

 private:
  void refuse(const Position& at, std::string_view what) {
    diag_.error(at, fmt::format("{} is not in a FIS; under semantics matlab a file holds what a FIS holds", what));
  }

  void flags(const std::vector<ast::Name>& written) {
    for (const auto& f : written) refuse(f.position, fmt::format("'{}'", f.text));
  }

  void range(const Position& at, const std::optional<ast::Number>& low, const std::optional<ast::Number>& high) {
    if (!low || !high) return diag_.error(at, "a FIS variable needs a range (range LOW .. HIGH)");
    if (!(std::isfinite(low->value) && std::isfinite(high->value) && low->value < high->value))
      diag_.error(low->position, "a FIS range is two finite numbers, LOW < HIGH");
  }

  void term(const ast::InputTerm& t, bool output) {
    if (t.height) refuse(t.height->position, "a term's height");
    const auto names = fis_terms();
    const auto entry = std::find_if(names.begin(), names.end(), [&](const FisTerm& f) { return spelled(f.term, Spelling::fuzzy) == t.shape.text; });
    if (entry == names.end()) {
      std::string list;
      for (const FisTerm& f : names)
        if (f.count != 0 && f.fis != "constant") list += fmt::format("{}{} ({})", list.empty() ? "" : ", ", spelled(f.term, Spelling::fuzzy), f.fis);
      diag_.error(t.shape.position, fmt::format("'{}' has no MATLAB membership function; under semantics matlab the shapes are {}, and "
                                                "linear(...) for a Sugeno output",
                                                t.shape.text, list));
    } else if (entry->fis == "linear" && !output) {
      diag_.error(t.shape.position, "linear(...) is a Sugeno output's term");
    }
  }

  void check(const ast::InputDecl& in) {
    flags(in.flags);
    range(in.name.position, in.range_low, in.range_high);
    for (const auto& t : in.terms) term(t, false);
  }

  void check(const ast::OutputDecl& out) {
    flags(out.flags);
    range(out.name.position, out.range_low, out.range_high);
    if (out.default_value) diag_.error(out.default_value->position, "under semantics matlab the default is the middle of the range, as evalfis gives");
    for (const auto& op : out.settings)
      diag_.error(op.keyword.position, fmt::format("a FIS has one {} for every output: choose it at the top level", op.keyword.text));
    for (const auto& t : out.terms)
      if (t.set) term(*t.set, true);
  }

  void check(const ast::OperatorDecl& op) {
    if (op.keyword.text == "activation" && op.value.text != "general" && op.value.text != "none")
      refuse(op.value.position, fmt::format("activation '{}' (evalfis fires every rule)", op.value.text));
    const bool tnorm = op.keyword.text == "conjunction" || op.keyword.text == "implication";
    const bool snorm = op.keyword.text == "disjunction" || op.keyword.text == "aggregation";
    if (!tnorm && !snorm) return;
    if (op.value.text == "none") return;
    const auto names = tnorm ? fis_tnorms() : fis_snorms();
    if (std::none_of(names.begin(), names.end(), [&](const FisNorm& n) { return spelled(n.norm, Spelling::fuzzy) == op.value.text; })) {
      std::string list;
      for (const FisNorm& n : names)
        if (list.find(spelled(n.norm, Spelling::fuzzy)) == std::string::npos) list += (list.empty() ? "" : ", ") + spelled(n.norm, Spelling::fuzzy);
      diag_.error(op.value.position, fmt::format("{} '{}' has no FIS name; under semantics matlab it is one of {}", op.keyword.text, op.value.text, list));
    }
  }

  void check(const ast::BlockDecl& block) { refuse(block.name.position, "a rule block"); }
  void check(const ast::MapDecl& map) { refuse(map.position, "a rule map (write its rules)"); }

  /// One connective over the inputs in declaration order, each tested once;
  /// a hedge only as NOT (and Octave's ^p after the term).
  void check(const ast::RuleDecl& rule) {
    std::optional<ast::ConditionNode::Kind> connective;
    long last = -1;
    int clauses = 0;
    const ast::Clause* any_at = nullptr;
    for (const auto& n : rule.conditions) {
      if (n.kind == ast::ConditionNode::Kind::group) {
        diag_.error(n.position, "a FIS rule joins its inputs with one connective: no parentheses");
        return;
      }
      if (n.kind != ast::ConditionNode::Kind::clause) {
        if (connective && *connective != n.kind) {
          diag_.error(n.position, "a FIS rule joins its inputs with one connective, all 'and' or all 'or'");
          return;
        }
        connective = n.kind;
        continue;
      }
      const auto& c = n.clause;
      const auto it = input_order_.find(c.variable.text);
      if (it == input_order_.end()) {
        // An output (a chained system) or an unknown name, which lowering reports.
        if (outputs_.contains(c.variable.text)) diag_.error(c.variable.position, "a FIS rule tests inputs only, not an output's activation");
        continue;
      }
      if (static_cast<long>(it->second) <= last) {
        diag_.error(c.variable.position, "a FIS rule tests its inputs in their declaration order, each once");
        return;
      }
      last = static_cast<long>(it->second);
      hedges(c, true);
      power(c, false);
      ++clauses;
      if (c.term.text == "any") any_at = &c;
    }
    // An input not tested is code 0, which `and` folds in as 1 and `or` as 0; a
    // rule of one `x is any` (always) or `x is not any` (never) is all zeros.
    if (any_at != nullptr && clauses > 1 && (connective == ast::ConditionNode::Kind::disjunction || !any_at->hedges.empty()))
      diag_.error(any_at->term.position, "in a FIS rule of several inputs, 'any' stands only plain and under 'and' (an input it does not test)");
    std::map<std::string, Position> concluded;
    for (const auto& c : rule.conclusions) {
      if (!concluded.emplace(c.variable.text, c.variable.position).second)
        diag_.error(c.variable.position, fmt::format("a FIS rule concludes '{}' once", c.variable.text));
      hedges(c, false);
      power(c, true);
    }
    if (rule.weight && !(rule.weight->value >= 0 && rule.weight->value <= 1))
      diag_.error(rule.weight->position, "a FIS rule's weight is between 0 and 1");
  }

  /// Octave's codes h give exponents 0.1 to 9.9 in tenths: μ^h in a condition,
  /// d^(1/h) in a (Sugeno) conclusion.
  void power(const ast::Clause& c, bool conclusion) {
    if (!c.power || !(c.power->value > 0)) return;  // lowering says what else is wrong
    const double p = c.power->value;
    const double h = std::round((conclusion ? 1 / p : p) * 10) / 10;
    if (h < 0.1 || h > 9.9 || (conclusion ? 1 / h : h) != p)
      diag_.error(c.power->position, conclusion ? "a conclusion's ^p is 1/h for one of Octave's hedge codes h, 0.1 to 9.9 in tenths"
                                                : "^p is one of Octave's hedge codes, 0.1 to 9.9 in tenths");
  }

  void hedges(const ast::Clause& c, bool condition) {
    for (std::size_t h = 0; h < c.hedges.size(); ++h) {
      const bool any = condition && c.hedges[h].text == "any";
      if ((c.hedges[h].text == "not" && h == 0) || any) continue;
      diag_.error(c.hedges[h].position, fmt::format("hedge '{}' is not in a FIS: only 'not' before the term, and Octave's term^p", c.hedges[h].text));
    }
  }

  Diagnostics& diag_;
  std::map<std::string, std::size_t, std::less<>> input_order_;
  std::set<std::string, std::less<>> outputs_;
};

}  // namespace

void check_matlab(const ast::File& file, Diagnostics& diagnostics) { MatlabChecks(diagnostics).run(file); }

}  // namespace fuzzy::dsl
