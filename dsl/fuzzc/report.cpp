// fuzzc report FILE.fuzzy -o OUT.html: one self-contained page with everything there is to see.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "cli.hpp"
#include "fuzzy/dsl/spelling.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "fuzzy/engine/shortest.hpp"
#include "fuzzy/plot/plots.hpp"
#include "maps.hpp"

namespace fuzzc {

const std::string_view report_help = R"(usage: fuzzc report FILE.fuzzy|FILE.fll|FILE.fis -o OUT.html [--resolution N]

Writes one self-contained HTML page (inline SVG, no script, nothing fetched:
it works offline) with the system's summary, 'fuzzc check's warnings, every
membership function, every rule map as a coloured grid, and the control
surfaces of the three pairs of inputs that the most rules test together (the
other inputs at 0, or the middle of their range when 0 lies outside it;
--resolution samples per axis, default 201). '-o -' writes to standard output.
)";

namespace {

using fuzzy::plot::escape;

/// A term as the file would write it: fuzzc's shapes by their .fuzzy names, any other class in snake case.
std::string term_text(const fuzzy::System& system, const fuzzy::Term& t) {
  std::string numbers;
  const auto add = [&](double v) { numbers += (numbers.empty() ? "" : ", ") + fuzzy::shortest(v); };
  if (system.semantics == fuzzy::Semantics::fuzzc && fuzzy::term_specs()[t.spec].keyword == "Constant") return fuzzy::shortest(t.parameters[0]);
  if (system.semantics == fuzzy::Semantics::fuzzc) {
    const fuzzy::FuzzcShape shape = fuzzy::fuzzc_shape(t);
    for (const double b : shape.breakpoints) add(b);
    return fmt::format("{}({})", fuzzy::shape_specs[shape.shape].keyword, numbers);
  }
  if (fuzzy::term_specs()[t.spec].arity == fuzzy::TermArity::formula) return fmt::format("function({})", t.formula.source);
  for (const double p : t.parameters) add(p);
  return fmt::format("{}({})", fuzzy::dsl::spelled(fuzzy::term_specs()[t.spec].keyword, fuzzy::dsl::Spelling::fuzzy), numbers);
}

std::string terms_text(const fuzzy::System& system, const std::vector<fuzzy::Term>& terms) {
  std::string out;
  for (const auto& t : terms) out += fmt::format("{}{} = {}", out.empty() ? "" : "; ", t.name, term_text(system, t));
  return out;
}

std::string range_text(double low, double high) {
  return std::isfinite(low) && std::isfinite(high) ? fmt::format("{} .. {}", fuzzy::shortest(low), fuzzy::shortest(high)) : "";
}

std::string summary(const fuzzy::System& system) {
  std::string html = "<table>\n<tr><th>variable</th><th>unit</th><th>range</th><th>terms</th></tr>\n";
  for (const auto& input : system.inputs)
    html += fmt::format("<tr><td>input <b>{}</b></td><td>{}</td><td>{}</td><td>{}</td></tr>\n", escape(input.name), escape(input.unit),
                        range_text(input.low, input.high), escape(terms_text(system, input.terms)));
  for (const auto& output : system.outputs) {
    const std::string range = range_text(output.low, output.high);
    html += fmt::format("<tr><td>output <b>{}</b></td><td>{}</td><td>{}default {}</td><td>{}</td></tr>\n", escape(output.name),
                        escape(output.unit), range.empty() ? "" : range + ", ", fuzzy::shortest(output.default_value),
                        escape(terms_text(system, output.terms)));
  }
  html += "</table>\n";
  std::size_t rules = 0;
  for (const auto& b : system.blocks) rules += b.rules.size();
  html += fmt::format("<p>{} rules in {} block{}; {} semantics.</p>\n", rules, system.blocks.size(), system.blocks.size() == 1 ? "" : "s",
                      system.semantics == fuzzy::Semantics::fuzzc ? "fuzzc's own" : system.semantics == fuzzy::Semantics::matlab ? "MATLAB's" : "fuzzylite's");
  return html;
}

/// The pairs of inputs that the most rules test together, most first (ties in declaration order).
std::vector<std::pair<std::size_t, std::size_t>> most_tested_pairs(const fuzzy::System& system, std::size_t count) {
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> tested;
  for (const auto& block : system.blocks)
    for (const auto& rule : block.rules) {
      std::set<std::size_t> inputs;
      for (const auto& node : rule.nodes)
        if (node.kind == fuzzy::Condition::Kind::proposition && !node.proposition.on_output && node.proposition.term != fuzzy::no_term)
          inputs.insert(node.proposition.variable);
      for (auto i = inputs.begin(); i != inputs.end(); ++i)
        for (auto j = std::next(i); j != inputs.end(); ++j) ++tested[{*i, *j}];
    }
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::size_t>> ranked(tested.begin(), tested.end());
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t k = 0; k < ranked.size() && k < count; ++k) pairs.push_back(ranked[k].first);
  return pairs;
}

std::string page(const std::string& path, const fuzzy::System& system, const std::vector<std::string>& warnings, std::size_t resolution) {
  std::string html = fmt::format(R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{0}: fuzzc report</title>
<style>
body {{ font-family: sans-serif; margin: 2em; color: #222; background: #fff; }}
table {{ border-collapse: collapse; margin: 1em 0; }}
td, th {{ border: 1px solid #bbb; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }}
pre {{ background: #f4f4f4; padding: 0.6em; overflow-x: auto; }}
svg {{ max-width: 100%; height: auto; display: block; margin: 1em 0; }}
</style>
</head>
<body>
<h1>{0}</h1>
<p>Source: <code>{1}</code>, read by fuzzc {2}.</p>
<h2 id="summary">Summary</h2>
)",
                                 escape(system.name), escape(path), FUZZC_VERSION);
  html += summary(system);
  html += "<h2 id=\"check\">fuzzc check</h2>\n";
  if (warnings.empty()) html += "<p>No errors, no warnings.</p>\n";
  for (const auto& w : warnings) html += fmt::format("<pre>{}</pre>\n", escape(w));
  html += "<h2 id=\"memberships\">Membership functions</h2>\n" + fuzzy::plot::memberships_svg(system);
  const auto maps = maps_of(path, system);
  if (!maps.empty()) html += "<h2 id=\"maps\">Rule maps</h2>\n" + fuzzy::plot::maps_svg(system, maps);
  const auto pairs = most_tested_pairs(system, 3);
  if (!pairs.empty()) html += "<h2 id=\"surfaces\">Control surfaces</h2>\n";
  for (const auto& [x, y] : pairs) {
    fuzzy::plot::SurfaceRequest r{x, y, {}, {}, resolution};
    for (const auto& input : system.inputs) r.inputs.push_back(held_value(system, input));
    html += fuzzy::plot::surface_svg(system, r);
  }
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace

int run_report(Args args) {
  const CommandLine line("report", args, {"-o", "--resolution"});
  const std::string path = line.file();
  const std::string output = line.value("-o");
  if (output.empty()) throw UsageError("report: name the page with -o OUT.html");
  const std::size_t resolution = resolution_option(line, "report", 201);
  std::vector<std::string> warnings;
  const fuzzy::System system = load_system(path, &warnings);
  return write_or_report(output, page(path, system, warnings, resolution));
}

}  // namespace fuzzc
