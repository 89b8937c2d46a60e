// fuzzc import: a System written as .fuzzy text. The words are the spec
// lists' own in snake case; numbers are the shortest text that reads back to
// the same double, so nothing is rounded on the way.

#include "fuzzy/dsl/import.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <set>

#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/shortest.hpp"
#include "system_syntax.hpp"

namespace fuzzy::dsl {
namespace {

constexpr std::array reserved{"system", "input", "output", "range", "default", "conjunction", "aggregation", "defuzzifier", "map",
                              "when", "if", "then", "and", "is", "semantics", "block", "disjunction", "implication", "activation",
                              "or", "with", "height", "function", "inf", "nan", "any"};

std::string word(std::string_view keyword) { return spelled(keyword, Spelling::fuzzy); }

/// `text` as a .fuzzy name: each character other than a letter, a digit or
/// '_' becomes '_', a leading digit gets a '_' before it, a word of the
/// language one after it (MATLAB names such as 'Food-Quality' are common).
std::string fuzzy_name(const std::string& text) {
  std::string out;
  for (const char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), '_');
  if (std::find(reserved.begin(), reserved.end(), out) != reserved.end()) out += '_';
  return out;
}

/// Renames `named` (variables, or one variable's terms) to .fuzzy names; a
/// note for each name changed. Two names that would become one are an ImportError.
template <class Named>
std::vector<std::string> rename(std::vector<Named>& named, const std::string& origin) {
  std::vector<std::string> notes;
  std::set<std::string> taken;
  for (auto& item : named) {
    const std::string renamed = fuzzy_name(item.name);
    if (!taken.insert(renamed).second)
      throw ImportError(origin, fmt::format("'{}' would be '{}' in a .fuzzy file, which another name there already is", item.name, renamed));
    if (renamed != item.name) notes.push_back(fmt::format("'{}' is '{}' there", renamed, item.name));
    item.name = renamed;
  }
  return notes;
}

/// The system with .fuzzy names; what was renamed goes into the descriptions (comments).
System with_fuzzy_names(System system) {
  const auto note = [](std::string& description, const std::vector<std::string>& notes) {
    for (const auto& n : notes) description += (description.empty() ? "" : "; ") + n;
  };
  note(system.description, rename(system.inputs, system.source));
  std::vector<std::string> output_notes = rename(system.outputs, system.source);
  note(system.description, output_notes);
  for (auto& in : system.inputs) note(in.description, rename(in.terms, in.origin));
  for (auto& out : system.outputs) note(out.description, rename(out.terms, out.origin));
  if (system.name.empty()) system.name = "imported";
  system.name = fuzzy_name(system.name);
  return system;
}

std::string flags(bool lock_range, bool lock_previous, bool enabled) {
  std::string out;
  if (lock_range) out += " lock_range";
  if (lock_previous) out += " lock_previous";
  if (!enabled) out += " disabled";
  return out;
}

std::string range(double low, double high) {
  if (std::isinf(low) && std::isinf(high) && low < 0 && high > 0) return "";
  return fmt::format(" range {} .. {}", number_text(low), number_text(high));
}

std::string comment(const std::string& origin, const std::string& description) {
  std::string out = origin.empty() ? "" : "# " + origin + "\n";
  if (!description.empty()) out += "# " + description + "\n";
  return out;
}

/// An output's Constant is a bare number; an input's is written as a call (inputs take only shapes).
std::string term(const Term& t, bool output) {
  const TermSpec& s = term_specs()[t.spec];
  std::string text = fmt::format("  {} = ", t.name);
  if (s.keyword == "Constant" && output) return text + number_text(t.parameters[0]) + "\n";
  if (s.arity == TermArity::formula) return text + "function(" + t.formula.source + ")\n";
  std::vector<std::string> numbers;
  for (const double p : t.parameters) numbers.push_back(number_text(p));
  text += fmt::format("{}({})", word(s.keyword), fmt::join(numbers, ", "));
  if (s.height && t.height != 1.0) text += " height " + number_text(t.height);
  return text + "\n";
}

/// A rule with its origin as a comment.
std::string rule(const System& system, const SystemRule& r) {
  // A FIS rule may conclude nothing; under MATLAB's average it still counts in the divisor.
  if (r.conclusions.empty()) throw ImportError(r.origin, "this rule concludes no output, which a .fuzzy rule cannot say");
  return rule_text(system, r, Grouping::needed) + (r.origin.empty() ? "" : "  # " + r.origin) + "\n";
}

std::string activation(const RuleBlock& b) {
  const ActivationSpec& spec = activation_specs()[b.activation];
  const ActivationParameters& p = b.activation_parameters;
  const ActivationParameters defaults;
  std::string text = word(spec.keyword);
  if (spec.parameters == "n") text += fmt::format(" {}", number_text(p.count));
  if (spec.parameters == "n threshold" && (p.count != defaults.count || p.threshold != defaults.threshold))
    text += fmt::format(" {} {}", number_text(p.count), number_text(p.threshold));
  if (spec.parameters == "comparison value" && (p.comparison != defaults.comparison || p.threshold != defaults.threshold))
    text += fmt::format(" {} {}", threshold_comparisons()[p.comparison].keyword, number_text(p.threshold));
  return text;
}

std::string block(const System& system, const RuleBlock& b, const std::string& indent) {
  std::string text;
  if (b.conjunction != no_operator) text += indent + "conjunction " + word(tnorm_specs()[b.conjunction].keyword) + "\n";
  if (b.disjunction != no_operator) text += indent + "disjunction " + word(snorm_specs()[b.disjunction].keyword) + "\n";
  if (b.implication != no_operator) text += indent + "implication " + word(tnorm_specs()[b.implication].keyword) + "\n";
  text += fmt::format("{}activation {}\n", indent, activation(b));
  for (const auto& r : b.rules) text += indent + rule(system, r);
  return text;
}

std::string defuzzifier(const Defuzzifier& d) {
  switch (d.family) {
    case Defuzzifier::Family::none: return "none";
    case Defuzzifier::Family::integral: return fmt::format("{} {}", word(integral_defuzzifier_specs()[d.spec].keyword), d.resolution);
    case Defuzzifier::Family::weighted: break;
    case Defuzzifier::Family::fis: {
      const FisDefuzzifierSpec& spec = fis_defuzzifier_specs()[d.spec];
      return spec.defuzzify ? fmt::format("{} {}", spec.keyword, d.resolution) : std::string(spec.keyword);
    }
  }
  return fmt::format("{} {}", word(weighted_defuzzifier_specs()[d.spec].keyword), word(weighted_type_names[static_cast<int>(d.type)]));
}

/// An output's aggregation and defuzzifier; under semantics matlab the top level's, one for all.
std::string output_settings(const SystemOutput& o, const std::string& indent) {
  std::string out;
  if (o.aggregation != no_operator) out += indent + "aggregation " + word(snorm_specs()[o.aggregation].keyword) + "\n";
  return out + indent + "defuzzifier " + defuzzifier(o.defuzzifier) + "\n";
}

std::string text_of(const System& system) {
  const bool matlab = system.semantics == Semantics::matlab;
  std::string out = fmt::format("# Imported by fuzzc from {}: it means what {} computes for it.\n", system.source,
                                matlab ? "MATLAB's evalfis" : "fuzzylite 6");
  if (!system.description.empty()) out += "# " + system.description + "\n";
  out += fmt::format("system {}\nsemantics {}\n", system.name, matlab ? "matlab" : "fuzzylite");
  if (matlab && !system.outputs.empty()) out += "\n" + output_settings(system.outputs.front(), "");
  for (const auto& in : system.inputs) {
    out += fmt::format("\n{}", comment(in.origin, in.description));
    out += fmt::format("input {}{}{} {{\n", in.name, range(in.low, in.high), flags(in.lock_range, false, in.enabled));
    for (const auto& t : in.terms) out += term(t, false);
    out += "}\n";
  }
  for (const auto& o : system.outputs) {
    out += fmt::format("\n{}", comment(o.origin, o.description));
    out += fmt::format("output {}{}{} {{\n", o.name, range(o.low, o.high), flags(o.lock_range, o.lock_previous, o.enabled));
    for (const auto& t : o.terms) out += term(t, true);
    if (!matlab) {
      if (!std::isnan(o.default_value)) out += "  default = " + number_text(o.default_value) + "\n";
      out += output_settings(o, "  ");
    }
    out += "}\n";
  }
  // A first block without a name (and enabled) is the top level's, as .fuzzy reads it back.
  const bool top_level = !system.blocks.empty() && system.blocks[0].enabled && system.blocks[0].name.empty();
  for (std::size_t b = 0; b < system.blocks.size(); ++b) {
    const RuleBlock& rb = system.blocks[b];
    out += fmt::format("\n{}", comment(rb.origin, rb.description));
    if (b == 0 && top_level) {
      out += block(system, rb, "");
      continue;
    }
    const std::string block_name = fuzzy_name(rb.name.empty() ? fmt::format("block{}", b + 1) : rb.name);
    out += fmt::format("block {}{} {{\n", block_name, rb.enabled ? "" : " disabled") + block(system, rb, "  ") + "}\n";
  }
  return out;
}

}  // namespace

std::string to_fuzzy(const System& original) {
  const System system = with_fuzzy_names(original);
  const std::string raw = text_of(system);
  const std::string file = system.source.empty() ? "imported.fuzzy" : system.source + ".fuzzy";
  const Source source{file, raw};
  Diagnostics diagnostics;
  const auto tree = parse(source, diagnostics);
  const auto back = tree ? lower_system(*tree, source, diagnostics) : std::nullopt;
  if (!back || !same_meaning(*back, system)) {
    const auto& items = diagnostics.items();
    const auto first = std::find_if(items.begin(), items.end(), [](const Diagnostic& d) { return d.severity == Severity::error; });
    throw std::logic_error(fmt::format("fuzzc import wrote a file that does not mean what {} means ({})", system.source,
                                       first == items.end() ? "it reads back as another system"
                                                            : fmt::format("reading it back says, at line {}: {}", first->position.line, first->message)));
  }
  return formatted(*tree, source);
}

}  // namespace fuzzy::dsl
