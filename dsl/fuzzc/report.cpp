// fuzzc report FILE.fuzzy -o OUT.html: one self-contained page with everything there is to see.

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "cli.hpp"
#include "fuzzy/engine/shortest.hpp"
#include "fuzzy/plot/model_plots.hpp"
#include "maps.hpp"

namespace fuzzc {

const std::string_view report_help = R"(usage: fuzzc report FILE.fuzzy -o OUT.html [--resolution N]

Writes one self-contained HTML page (inline SVG, no script, nothing fetched:
it works offline) with the system's summary, 'fuzzc check's warnings, every
membership function, every rule map as a coloured grid, and the control
surfaces of the three pairs of inputs that the most rules test together (the
other inputs at 0, or the middle of their range when 0 lies outside it;
--resolution samples per axis, default 201). '-o -' writes to standard output.
)";

namespace {

using fuzzy::plot::escape;

std::string summary(const fuzzy::Model& model) {
  std::string html = "<table>\n<tr><th>variable</th><th>unit</th><th>range</th><th>terms</th></tr>\n";
  for (const auto& input : model.inputs) {
    std::string terms;
    for (const auto& t : input.terms) {
      std::string points;
      for (const double b : t.breakpoints) points += (points.empty() ? "" : ", ") + fuzzy::shortest(b);
      terms += fmt::format("{}{} = {}({})", terms.empty() ? "" : "; ", t.name, fuzzy::shape_specs[t.shape].keyword, points);
    }
    const std::string range = input.range ? fmt::format("{} .. {}", fuzzy::shortest(input.range->low), fuzzy::shortest(input.range->high)) : "";
    html += fmt::format("<tr><td>input <b>{}</b></td><td>{}</td><td>{}</td><td>{}</td></tr>\n", escape(input.name), escape(input.unit), range,
                        escape(terms));
  }
  for (const auto& output : model.outputs) {
    std::string terms;
    for (const auto& t : output.terms) terms += fmt::format("{}{} = {}", terms.empty() ? "" : "; ", t.name, fuzzy::shortest(t.value));
    html += fmt::format("<tr><td>output <b>{}</b></td><td>{}</td><td>default {}</td><td>{}</td></tr>\n", escape(output.name),
                        escape(output.unit), fuzzy::shortest(output.default_value), escape(terms));
  }
  html += "</table>\n";
  html += fmt::format("<p>{} rules; conjunction <code>{}</code>, aggregation <code>{}</code>, defuzzifier <code>{}</code>.</p>\n",
                      model.rules.size(), fuzzy::conjunction_specs[model.operators.conjunction].keyword,
                      fuzzy::aggregation_specs[model.operators.aggregation].keyword,
                      fuzzy::defuzzifier_specs[model.operators.defuzzifier].keyword);
  return html;
}

/// The pairs of inputs that the most rules test together, most first (ties in declaration order).
std::vector<std::pair<std::size_t, std::size_t>> most_tested_pairs(const fuzzy::Model& model, std::size_t count) {
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> tested;
  for (const auto& rule : model.rules)
    for (std::size_t i = 0; i < rule.conditions.size(); ++i)
      for (std::size_t j = i + 1; j < rule.conditions.size(); ++j)
        if (rule.conditions[i] != fuzzy::any_term && rule.conditions[j] != fuzzy::any_term) ++tested[{i, j}];
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::size_t>> ranked(tested.begin(), tested.end());
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t k = 0; k < ranked.size() && k < count; ++k) pairs.push_back(ranked[k].first);
  return pairs;
}

std::string page(const std::string& path, const fuzzy::Model& model, const std::vector<std::string>& warnings, std::size_t resolution) {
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
                                 escape(model.system), escape(path), FUZZC_VERSION);
  html += summary(model);
  html += "<h2 id=\"check\">fuzzc check</h2>\n";
  if (warnings.empty()) html += "<p>No errors, no warnings.</p>\n";
  for (const auto& w : warnings) html += fmt::format("<pre>{}</pre>\n", escape(w));
  html += "<h2 id=\"memberships\">Membership functions</h2>\n" + fuzzy::plot::memberships_svg(model);
  const auto maps = rule_maps(path, [&](std::string_view name) { return model.output_index(name).value_or(0); });
  if (!maps.empty()) html += "<h2 id=\"maps\">Rule maps</h2>\n" + fuzzy::plot::maps_svg(model, maps);
  const auto pairs = most_tested_pairs(model, 3);
  if (!pairs.empty()) html += "<h2 id=\"surfaces\">Control surfaces</h2>\n";
  for (const auto& [x, y] : pairs) {
    fuzzy::plot::SurfaceRequest r{x, y, {}, {}, resolution};
    for (const auto& input : model.inputs) r.inputs.push_back(held_value(input));
    html += fuzzy::plot::surface_svg(model, r);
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
  const fuzzy::Model model = load_model(path, &warnings);
  return write_or_report(output, page(path, model, warnings, resolution));
}

}  // namespace fuzzc
