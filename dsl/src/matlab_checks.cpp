#include "matlab_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "fuzzy/dsl/spelling.hpp"
#include "fuzzy/engine/fis_names.hpp"

namespace fuzzy::dsl {
namespace {

class MatlabChecks {
 public:
  explicit MatlabChecks(Diagnostics& diagnostics) : diag_(diagnostics) {}

  void run(const ast::File& file) {
    std::size_t inputs = 0;
    for (const auto& d : file.declarations)
      if (const auto* in = std::get_if<ast::InputDecl>(&d)) input_order_[in->name.text] = inputs++;
    for (const auto& d : file.declarations) std::visit([&](const auto& decl) { check(decl); }, d);
  }

 private:
  void refuse(const Position& at, std::string_view what) {
    diag_.error(at, fmt::format("{} is not in a FIS; under semantics matlab a file holds what a FIS holds", what));
  }

  void flags(const std::vector<ast::Name>& written) {
    for (const auto& f : written) refuse(f.position, fmt::format("'{}'", f.text));
  }

  void range(const Position& at, const std::optional<ast::Number>& low) {
    if (!low) diag_.error(at, "a FIS variable needs a range (range LOW .. HIGH)");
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
    range(in.name.position, in.range_low);
    for (const auto& t : in.terms) term(t, false);
  }

  void check(const ast::OutputDecl& out) {
    flags(out.flags);
    range(out.name.position, out.range_low);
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
      if (it == input_order_.end()) continue;  // lowering says what it is
      if (static_cast<long>(it->second) <= last) {
        diag_.error(c.variable.position, "a FIS rule tests its inputs in their declaration order, each once");
        return;
      }
      last = static_cast<long>(it->second);
      hedges(c, true);
    }
    std::map<std::string, Position> concluded;
    for (const auto& c : rule.conclusions) {
      if (!concluded.emplace(c.variable.text, c.variable.position).second)
        diag_.error(c.variable.position, fmt::format("a FIS rule concludes '{}' once", c.variable.text));
      hedges(c, false);
    }
    if (rule.weight && !(rule.weight->value >= 0 && rule.weight->value <= 1))
      diag_.error(rule.weight->position, "a FIS rule's weight is between 0 and 1");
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
};

}  // namespace

void check_matlab(const ast::File& file, Diagnostics& diagnostics) { MatlabChecks(diagnostics).run(file); }

}  // namespace fuzzy::dsl
