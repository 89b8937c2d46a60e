#include "system_syntax.hpp"

#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/engine/spec_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace fuzzy::dsl {
namespace {

class FormulaParser {
 public:
  FormulaParser(const Complain& complain, const System& system, ReadSoFar scope, std::vector<Word> words, Formula& formula)
      : complain_(complain), system_(system), scope_(scope), words_(std::move(words)), formula_(formula) {}

  bool parse(std::size_t end_byte) {
    end_byte_ = end_byte;
    if (!expression(0)) return false;
    if (at_ < words_.size()) return fail(words_[at_].byte, fmt::format("unexpected '{}' in the formula", words_[at_].text));
    if (max_depth_ > static_cast<int>(formula_depth)) return fail(words_.front().byte, fmt::format("the formula is nested more than {} deep", formula_depth));
    return true;
  }

 private:
  bool fail(std::size_t byte, std::string message) {
    complain_(byte, std::move(message));
    return false;
  }
  const Word* peek() const { return at_ < words_.size() ? &words_[at_] : nullptr; }

  const FormulaFunctionSpec* infix(std::size_t& index) const {
    const Word* w = peek();
    if (!w) return nullptr;
    const auto specs = formula_function_specs();
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (specs[i].is_operator && specs[i].arity == 2 && specs[i].keyword == w->text) {
        index = i;
        return &specs[i];
      }
    return nullptr;
  }

  void emit(FormulaStep step, int depth_change) {
    formula_.steps.push_back(step);
    depth_ += depth_change;
    max_depth_ = std::max(max_depth_, depth_);
  }

  /// Precedence climbing over the binary operators; same trees as fuzzylite's shunting-yard.
  bool expression(int min_precedence) {
    const Level level(nesting_);
    if (too_deep(peek() ? peek()->byte : end_byte_)) return false;
    if (!unary()) return false;
    std::size_t index = 0;
    while (const FormulaFunctionSpec* op = infix(index)) {
      if (op->precedence < min_precedence) break;
      ++at_;
      if (!expression(op->right_associative ? op->precedence : op->precedence + 1)) return false;
      emit({FormulaStep::Kind::function, 0.0, index}, -1);
    }
    return true;
  }

  /// Counts one level of nesting while it lives; too_deep() refuses one past nesting_limit.
  struct Level {
    explicit Level(std::size_t& nesting) : nesting_(++nesting) {}
    Level(const Level&) = delete;
    Level& operator=(const Level&) = delete;
    ~Level() { --nesting_; }
    std::size_t& nesting_;
  };
  /// True, after complaining at `byte`, once the nesting is past nesting_limit (the
  /// formula itself is the first level; each '(', call, prefix operator and right operand of
  /// '^' one more).
  bool too_deep(std::size_t byte) {
    if (nesting_ <= nesting_limit + 1) return false;
    fail(byte, too_deep_message());
    return true;
  }

  bool unary() {
    const Word* w = peek();
    if (!w) return fail(end_byte_, "the formula ends where a value was expected");
    const auto specs = formula_function_specs();
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (specs[i].is_operator && specs[i].arity == 1 && specs[i].keyword == w->text) {
        const Level level(nesting_);
        if (too_deep(w->byte)) return false;
        ++at_;
        if (!unary()) return false;
        emit({FormulaStep::Kind::function, 0.0, i}, 0);
        return true;
      }
    return primary();
  }

  bool primary() {
    const Word w = *peek();
    ++at_;
    if (w.text == "(") {
      if (!expression(0)) return false;
      return close(w);
    }
    if (w.text == "-") return fail(w.byte, "fuzzylite formulas have no unary minus: write '~' or '(0 - ...)'");
    if (const auto v = fll_number(w.text); v && (std::isdigit(static_cast<unsigned char>(w.text[0])) || w.text[0] == '.')) {
      emit({FormulaStep::Kind::number, *v, 0}, 1);
      return true;
    }
    const auto specs = formula_function_specs();
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (!specs[i].is_operator && specs[i].keyword == w.text) return call(w, i);
    // The argument x hides a variable of that name (fuzzylite sets it last).
    if (const auto in = system_.input_index(w.text); w.text != "x" && in) {
      if (*in >= scope_.inputs) return not_read_yet(w);
      emit({FormulaStep::Kind::input, 0.0, *in}, 1);
      return true;
    }
    if (const auto out = system_.output_index(w.text); w.text != "x" && out) {
      if (*out >= scope_.outputs) return not_read_yet(w);
      emit({FormulaStep::Kind::output, 0.0, *out}, 1);
      return true;
    }
    if (w.text == "x") {
      emit({FormulaStep::Kind::argument, 0.0, 0}, 1);
      return true;
    }
    if (w.text.find_first_not_of("0123456789.eE") == std::string_view::npos)
      return fail(w.byte, fmt::format("'{}' is not a number fuzzylite reads in a formula (it takes no exponents)", w.text));
    return fail(w.byte, fmt::format("unknown name '{}' in the formula: a formula may use x, the variables and fuzzylite's "
                                    "arithmetic functions, nothing else", w.text));
  }

  bool not_read_yet(const Word& w) {
    return fail(w.byte, fmt::format("the formula names '{}', which fuzzylite has not read when it reads this term: it evaluates "
                                    "a formula as it reads it, and fails on the term's own variable or one declared after it",
                                    w.text));
  }

  bool call(const Word& name, std::size_t index) {
    const FormulaFunctionSpec& f = formula_function_specs()[index];
    const Word* open = peek();
    if (!open || open->text != "(") return fail(name.byte, fmt::format("expected '(' after the function '{}'", f.keyword));
    ++at_;
    for (std::size_t a = 0; a < f.arity; ++a) {
      if (a > 0) {
        const Word* comma = peek();
        if (!comma || comma->text != ",") return fail(comma ? comma->byte : end_byte_, fmt::format("'{}' takes {} arguments", f.keyword, f.arity));
        ++at_;
      }
      if (!expression(0)) return false;
    }
    if (!close(*open)) return false;
    emit({FormulaStep::Kind::function, 0.0, index}, f.arity == 2 ? -1 : 0);
    return true;
  }

  bool close(const Word& open) {
    const Word* w = peek();
    if (!w || w->text != ")") return fail(w ? w->byte : open.byte, w ? fmt::format("expected ')', not '{}'", w->text) : std::string("this '(' is not closed"));
    ++at_;
    return true;
  }

  const Complain& complain_;
  const System& system_;
  ReadSoFar scope_;
  std::vector<Word> words_;
  Formula& formula_;
  std::size_t at_ = 0;
  std::size_t end_byte_ = 0;
  int depth_ = 0;
  int max_depth_ = 0;
  std::size_t nesting_ = 0;
};


}  // namespace

Word trimmed(std::string_view text, std::size_t base) {
  std::size_t first = 0, last = text.size();
  while (first < last && is_space(text[first])) ++first;
  while (last > first && is_space(text[last - 1])) --last;
  return {text.substr(first, last - first), base + first};
}

std::optional<int> whole_number(const Word& w, int least, int most) {
  const auto n = fll_number(w.text);
  if (!n || *n != std::floor(*n) || *n < least || *n > most) return std::nullopt;
  return static_cast<int>(*n);
}

std::vector<Word> split_words(std::string_view text, std::size_t base, std::string_view marks) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (is_space(text[i])) {
      ++i;
    } else if (marks.find(text[i]) != std::string_view::npos) {
      out.push_back({text.substr(i, 1), base + i});
      ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && !is_space(text[i]) && marks.find(text[i]) == std::string_view::npos) ++i;
      out.push_back({text.substr(start, i - start), base + start});
    }
  }
  return out;
}

std::string spelled(std::string_view keyword, Spelling spelling) {
  if (spelling == Spelling::fll) return std::string(keyword);
  std::string out;
  for (std::size_t i = 0; i < keyword.size(); ++i) {
    const char c = keyword[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

std::optional<double> fll_number(std::string_view text) {
  if (text == "nan" || text == "-nan") return std::nan("");
  if (text == "inf") return INFINITY;
  if (text == "-inf") return -INFINITY;
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string_view::npos) return std::nullopt;
  const std::string copy(text);
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return std::nullopt;
  return value;
}

bool read_activation(const std::vector<Word>& w, Spelling spelling, RuleBlock& block, const Complain& complain) {
  const auto a = find_spelled(activation_specs(), w[0].text, spelling);
  if (!a) {
    complain(w[0].byte, fmt::format("unknown activation method '{}': expected {}", w[0].text, spelled_list(activation_specs(), spelling)));
    return false;
  }
  block.activation = *a;
  const ActivationSpec& spec = activation_specs()[*a];
  const std::string name = spelled(spec.keyword, spelling);
  const std::size_t given = w.size() - 1;
  auto& p = block.activation_parameters;
  bool ok = true;
  const auto count = [&](const Word& word) {
    const auto n = fll_number(word.text);
    if (!n || !std::isfinite(*n) || *n < 0 || *n != std::floor(*n) || *n > 1e9) {
      complain(word.byte, fmt::format("expected how many rules, a whole number, not '{}'", word.text));
      ok = false;
    } else {
      p.count = *n;
    }
  };
  const auto real = [&](const Word& word, double& out) {
    const auto v = fll_number(word.text);
    if (!v || std::isnan(*v)) {
      complain(word.byte, fmt::format("expected a number, not '{}'", word.text));
      ok = false;
    } else {
      out = *v;
    }
  };
  if (spec.parameters.empty()) {
    if (given > 0) {
      complain(w[1].byte, fmt::format("{} takes no parameters", name));
      return false;
    }
  } else if (spec.parameters == "n") {
    if (given != 1) {
      complain(w[0].byte, fmt::format("{} takes how many rules to fire: '{} N'", name, name));
      return false;
    }
    count(w[1]);
  } else if (given > 0) {  // "n threshold" or "comparison value": both or none
    if (given != 2) {
      complain(w[1].byte, fmt::format("{} takes both parameters or none: '{} {}'", name, name,
                                      spec.parameters == "n threshold" ? "N THRESHOLD" : "COMPARISON VALUE"));
      return false;
    }
    if (spec.parameters == "n threshold") {
      count(w[1]);
    } else if (const auto c = find_spelled(threshold_comparisons(), w[1].text, Spelling::fll)) {
      p.comparison = *c;
    } else {
      complain(w[1].byte, fmt::format("unknown comparison '{}': expected <, <=, ==, !=, >= or >", w[1].text));
      ok = false;
    }
    real(w[2], p.threshold);
  }
  return ok;
}

bool read_defuzzifier(const std::vector<Word>& w, Spelling spelling, Defuzzifier& d, const Complain& complain) {
  constexpr int max_resolution = 1000000;
  if (w.size() > 2) {
    complain(w[2].byte, "a defuzzifier takes one parameter at most");
    return false;
  }
  if (const auto i = find_spelled(integral_defuzzifier_specs(), w[0].text, spelling)) {
    d = {Defuzzifier::Family::integral, *i};
    if (w.size() == 2) {
      const auto n = whole_number(w[1], 1, max_resolution);
      if (!n) {
        complain(w[1].byte, fmt::format("expected the resolution, a whole number from 1 to {}, not '{}'", max_resolution, w[1].text));
        return false;
      }
      d.resolution = *n;
    }
    return true;
  }
  if (const auto k = find_spelled(weighted_defuzzifier_specs(), w[0].text, spelling)) {
    d = {Defuzzifier::Family::weighted, *k};
    if (w.size() == 2) {
      const auto* type = std::find_if(std::begin(weighted_type_names), std::end(weighted_type_names),
                                      [&](std::string_view t) { return spelled(t, spelling) == w[1].text; });
      if (type == std::end(weighted_type_names)) {
        complain(w[1].byte, fmt::format("unknown type '{}' of {}: expected {}, {} or {}", w[1].text, w[0].text,
                                        spelled(weighted_type_names[0], spelling), spelled(weighted_type_names[1], spelling),
                                        spelled(weighted_type_names[2], spelling)));
        return false;
      }
      d.type = static_cast<WeightedType>(type - std::begin(weighted_type_names));
    }
    return true;
  }
  complain(w[0].byte, fmt::format("unknown defuzzifier '{}': expected none, {}, {}", w[0].text, spelled_list(integral_defuzzifier_specs(), spelling),
                                  spelled_list(weighted_defuzzifier_specs(), spelling)));
  return false;
}

bool read_fis_defuzzifier(const std::vector<Word>& w, Defuzzifier& d, const Complain& complain) {
  constexpr int max_points = 1000000;
  const auto specs = fis_defuzzifier_specs();
  const auto spec = find_spec(specs, w[0].text);
  if (!spec) {
    complain(w[0].byte, fmt::format("unknown defuzzifier '{}' under semantics matlab: expected none, {}", w[0].text, keywords_of(specs)));
    return false;
  }
  d = Defuzzifier{Defuzzifier::Family::fis, *spec, fis_sample_points, WeightedType::automatic};
  const bool integrates = specs[*spec].defuzzify != nullptr;
  if (w.size() > (integrates ? 2u : 1u)) {
    complain(w[integrates ? 2 : 1].byte, integrates ? "a defuzzifier takes one parameter at most" : fmt::format("{} takes no parameters", w[0].text));
    return false;
  }
  if (w.size() == 2) {
    const auto n = whole_number(w[1], 2, max_points);
    if (!n) {
      complain(w[1].byte, fmt::format("expected the number of points, a whole number from 2 to {}, not '{}'", max_points, w[1].text));
      return false;
    }
    d.resolution = *n;
  }
  return true;
}

std::string too_deep_message() { return fmt::format("nested more than {} levels deep", nesting_limit); }
std::string too_long_message() { return fmt::format("a rule's condition tests at most {} propositions", proposition_limit); }

bool read_formula(Word text, const System& system, ReadSoFar scope, Formula& formula, const Complain& complain) {
  // fuzzylite's tokens: these characters stand alone, the rest split at blanks.
  std::vector<Word> words = split_words(text.text, text.byte, "()!~^*/%+-,");
  formula.source = std::string(text.text);
  formula.steps.clear();
  if (words.empty()) {
    complain(text.byte, "the formula is empty");
    return false;
  }
  FormulaParser parser(complain, system, scope, std::move(words), formula);
  if (parser.parse(text.byte + text.text.size())) return true;
  formula.steps.clear();
  return false;
}

void check_system(const System& system, const std::vector<Concluded>& concluded, const std::vector<std::pair<const Term*, std::size_t>>& linear_terms,
                  Spelling spelling, const Complain& complain) {
  for (const auto& [block, output, term, byte] : concluded) {
    const SystemOutput& out = system.outputs[output];
    const Defuzzifier& d = out.defuzzifier;
    if (d.family == Defuzzifier::Family::none) {
      complain(byte, fmt::format("output '{}' has no defuzzifier, so a rule that concludes it cannot be evaluated", out.name));
    } else if (d.family == Defuzzifier::Family::integral || (d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify)) {
      const bool fis = d.family == Defuzzifier::Family::fis;
      const std::string name = fis ? std::string(fis_defuzzifier_specs()[d.spec].keyword) : spelled(integral_defuzzifier_specs()[d.spec].keyword, spelling);
      if (out.aggregation == no_operator)
        complain(byte, fmt::format("output '{}' is defuzzified by {} and needs an aggregation (it has none)", out.name, name));
      if (system.blocks[block].implication == no_operator)
        complain(byte, fmt::format("output '{}' is defuzzified by {}, so this rule block needs an implication (it has none)", out.name, name));
      if (fis && term_specs()[out.terms[term].spec].takagi_sugeno)
        complain(byte, fmt::format("output '{}' is defuzzified by {} (Mamdani), so its terms are membership functions, not '{}'", out.name, name,
                                   out.terms[term].name));
    } else if (d.family == Defuzzifier::Family::fis) {
      if (!term_specs()[out.terms[term].spec].takagi_sugeno)
        complain(byte, fmt::format("output '{}' is defuzzified by {} (Sugeno), so its terms are numbers or linear(...), not '{}'", out.name,
                                   fis_defuzzifier_specs()[d.spec].keyword, out.terms[term].name));
    }
  }
  for (const auto& [t, byte] : linear_terms)
    if (t->parameters.size() > system.inputs.size() + 1)
      complain(byte, fmt::format("a {} term takes one coefficient per input ({}) and a constant, not {} numbers",
                                 spelled("Linear", spelling), system.inputs.size(), t->parameters.size()));
}

}  // namespace fuzzy::dsl
