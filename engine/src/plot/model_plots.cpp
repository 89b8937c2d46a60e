#include "fuzzy/plot/model_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/engine/program.hpp"

namespace fuzzy::plot {
namespace {

constexpr std::array palette{"#2471a3", "#c0392b", "#1e8449", "#8e44ad", "#d68910", "#17a589", "#7f8c8d", "#a04000", "#273746"};
constexpr const char* input_marker = "#e74c3c";

std::string with_unit(const std::string& name, const std::string& unit) { return unit.empty() ? name : fmt::format("{} [{}]", name, unit); }

/// The input's extent and a margin beyond it, where every membership is constant.
Interval view_of(const InputVariable& input, double margin = 0.15) {
  const Range e = extent(input);
  const double pad = e.high > e.low ? margin * (e.high - e.low) : 1.0;
  return {e.low - pad, e.high + pad};
}

/// Every point where some term of `input` changes slope, inside `view`, and its ends:
/// the shapes are piecewise linear, so lines through these are exact.
std::vector<double> corners(const InputVariable& input, Interval view) {
  std::vector<double> x{view.low, view.high};
  for (const auto& term : input.terms)
    for (const double b : term.breakpoints)
      if (b > view.low && b < view.high) x.push_back(b);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  return x;
}

Series term_curve(const InputTerm& term, const std::vector<double>& x, const std::string& colour) {
  std::vector<double> y;
  for (const double v : x) y.push_back(membership(term.ramps, v));
  return line(colour, x, std::move(y), 2.0);
}

/// Where to write a term's name: the middle of where it is largest in view.
double peak_of(const Series& curve) {
  const double top = *std::max_element(curve.y.begin(), curve.y.end());
  double first = NAN, last = NAN;
  for (std::size_t i = 0; i < curve.x.size(); ++i) {
    if (curve.y[i] != top) continue;
    if (std::isnan(first)) first = curve.x[i];
    last = curve.x[i];
  }
  return (first + last) / 2;
}

Panel input_panel(const InputVariable& input) {
  const Interval view = view_of(input);
  const auto x = corners(input, view);
  Panel p = panel(input.name, with_unit(input.name, input.unit), "membership");
  p.x_range = view;
  p.y_range = Interval{0, 1.12};
  for (std::size_t t = 0; t < input.terms.size(); ++t) {
    Series curve = term_curve(input.terms[t], x, palette[t % palette.size()]);
    p.annotations.push_back(Annotation{peak_of(curve), 1.0, input.terms[t].name, curve.colour});
    p.series.push_back(std::move(curve));
  }
  return p;
}

/// The values of an output's singletons and a margin around them.
Interval values_view(const OutputVariable& output) {
  double low = INFINITY, high = -INFINITY;
  for (const auto& t : output.terms) low = std::min(low, t.value), high = std::max(high, t.value);
  if (!(high > low)) low -= 1, high += 1;
  const double pad = 0.08 * (high - low);
  return {low - pad, high + pad};
}

Panel output_panel(const OutputVariable& output) {
  Panel p = panel(output.name, with_unit(output.name, output.unit), "singleton");
  p.x_range = values_view(output);
  p.y_range = Interval{0, 1.4};
  std::vector<std::size_t> order(output.terms.size());
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = t;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return output.terms[a].value < output.terms[b].value; });
  // Names of singletons close together go on staggered lines so they do not overlap.
  const double close = 0.07 * (p.x_range->high - p.x_range->low);
  int level = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& term = output.terms[order[k]];
    const std::string colour = palette[order[k] % palette.size()];
    level = k > 0 && term.value - output.terms[order[k - 1]].value < close ? (level + 1) % 3 : 0;
    p.series.push_back(stems(colour, {term.value}, {1.0}));
    p.annotations.push_back(Annotation{term.value, 1.0 + 0.11 * level, term.name, colour});
  }
  return p;
}

std::string surface_title(const Model& model, const SurfaceRequest& r) {
  std::string held;
  for (std::size_t i = 0; i < model.inputs.size(); ++i)
    if (i != r.x && i != r.y) held += fmt::format("{}{} = {}", held.empty() ? "" : ", ", model.inputs[i].name, r.inputs[i]);
  return fmt::format("{}: control surface{}", model.system, held.empty() ? "" : " at " + held);
}

}  // namespace

std::string memberships_svg(const Model& model) {
  std::vector<Panel> panels;
  for (const auto& input : model.inputs) panels.push_back(input_panel(input));
  for (const auto& output : model.outputs) panels.push_back(output_panel(output));
  return render_svg(fmt::format("{}: membership functions", model.system), panels, {2, 620, 340});
}

std::vector<Heatmap> surfaces(const Model& model, const SurfaceRequest& r) {
  const std::size_t n = std::max<std::size_t>(r.resolution, 2);
  const Interval xv = view_of(model.inputs.at(r.x), 0.1), yv = view_of(model.inputs.at(r.y), 0.1);
  std::vector<std::size_t> outputs = r.outputs;
  if (outputs.empty())
    for (std::size_t o = 0; o < model.outputs.size(); ++o) outputs.push_back(o);

  Evaluator evaluator(compile(model));
  std::vector<double> in = r.inputs, out(model.outputs.size());
  in.resize(model.inputs.size(), 0.0);
  std::vector<Heatmap> maps;
  for (const std::size_t o : outputs) {
    Heatmap& m = maps.emplace_back();
    m.x = xv;
    m.y = yv;
    m.columns = m.rows = n;
    m.values.resize(n * n);
    m.label = with_unit(model.outputs.at(o).name, model.outputs[o].unit);
  }
  for (std::size_t j = 0; j < n; ++j) {
    in[r.y] = yv.low + (yv.high - yv.low) * static_cast<double>(j) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
      in[r.x] = xv.low + (xv.high - xv.low) * static_cast<double>(i) / static_cast<double>(n - 1);
      evaluator.evaluate(in, out);
      for (std::size_t k = 0; k < outputs.size(); ++k) maps[k].values[j * n + i] = out[outputs[k]];
    }
  }
  for (auto& m : maps) {
    double low = INFINITY, high = -INFINITY;
    for (const double v : m.values)
      if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
    m.diverging = low < 0 && high > 0;
    for (const double level : nice_levels(low, high, 10))
      if (level > low && level < high) m.contours.push_back(level);
  }
  return maps;
}

std::string surface_svg(const Model& model, const SurfaceRequest& r) {
  std::vector<Panel> panels;
  const auto maps = surfaces(model, r);
  for (const auto& m : maps) {
    Panel p = panel(fmt::format("{} over {} and {}", m.label, model.inputs[r.x].name, model.inputs[r.y].name),
                    with_unit(model.inputs[r.x].name, model.inputs[r.x].unit), with_unit(model.inputs[r.y].name, model.inputs[r.y].unit));
    p.heatmap = m;
    panels.push_back(std::move(p));
  }
  return render_svg(surface_title(model, r), panels, {2, 620, 520});
}

std::string maps_svg(const Model& model, const std::vector<RuleMap>& maps) {
  std::vector<Panel> panels;
  for (const auto& map : maps) {
    const auto& output = model.outputs.at(map.output);
    Cells cells;
    cells.columns = map.columns;
    cells.rows = map.rows;
    cells.text = map.cells;
    cells.scale = 0;
    for (const auto& t : output.terms) cells.scale = std::max(cells.scale, std::abs(t.value));
    for (const auto& name : map.cells) {
      const auto term = std::find_if(output.terms.begin(), output.terms.end(), [&](const OutputTerm& t) { return t.name == name; });
      cells.values.push_back(term == output.terms.end() ? NAN : term->value);
    }
    Panel p = panel(map.title, map.column_axis, map.row_axis);
    p.cells = std::move(cells);
    panels.push_back(std::move(p));
  }
  return render_svg(fmt::format("{}: rule maps, each cell coloured by its output term's value", model.system), panels, {3, 520, 300});
}

std::string explain_svg(const Model& model, const std::vector<double>& inputs, std::size_t rule_rows) {
  const System system = to_system(model);
  SystemState state = initial_state(system);
  SystemTrace trace;
  evaluate(system, inputs, state, trace);
  const std::vector<double>& strengths = trace.degrees.at(0);
  std::vector<std::size_t> fired;
  for (std::size_t r = 0; r < model.rules.size(); ++r)
    if (strengths[r] > 0) fired.push_back(r);
  std::stable_sort(fired.begin(), fired.end(), [&](auto a, auto b) { return strengths[a] > strengths[b]; });
  const std::size_t shown = std::min(fired.size(), rule_rows);

  const std::size_t columns = model.inputs.size() + 1;
  std::vector<Panel> panels;
  for (std::size_t k = 0; k < shown; ++k) {
    const Rule& rule = model.rules[fired[k]];
    for (std::size_t i = 0; i < model.inputs.size(); ++i) {
      const auto& input = model.inputs[i];
      if (rule.conditions[i] == any_term) {
        panels.push_back(blank_panel());
        continue;
      }
      const auto& term = input.terms[rule.conditions[i]];
      const double degree = membership(term.ramps, inputs[i]);
      const Interval view = view_of(input);
      Panel p = panel(fmt::format("{} is {}: {:.3g}", input.name, term.name, degree), k + 1 == shown ? with_unit(input.name, input.unit) : "", "");
      p.x_range = view;
      p.y_range = Interval{0, 1.05};
      // min(μ, degree) is piecewise linear too: its corners are μ's and where μ crosses the degree.
      std::vector<double> dense, clipped;
      const auto x = corners(input, view);
      for (std::size_t c = 0; c < x.size(); ++c) {
        dense.push_back(x[c]);
        if (c + 1 == x.size()) break;
        const double a = membership(term.ramps, x[c]) - degree, b = membership(term.ramps, x[c + 1]) - degree;
        if ((a < 0 && b > 0) || (a > 0 && b < 0)) dense.push_back(x[c] + (x[c + 1] - x[c]) * a / (a - b));
      }
      for (const double v : dense) clipped.push_back(std::min(membership(term.ramps, v), degree));
      Series shaded = line("#2471a3", dense, std::move(clipped), 0.0);
      shaded.fill = "#2471a3";
      p.series.push_back(std::move(shaded));
      p.series.push_back(term_curve(term, x, "#2471a3"));
      p.series.push_back(line(input_marker, {inputs[i], inputs[i]}, {0, 1.05}));
      panels.push_back(std::move(p));
    }
    const auto& output = model.outputs[rule.output];
    const auto& concluded = output.terms[rule.term];
    // "line 72, Table 6: phi3 is Z and ..." -> "line 72, Table 6": the panels above say the rest.
    Panel p = panel(fmt::format("{} is {}: {:.3g}", output.name, concluded.name, strengths[fired[k]]),
                    rule.origin.substr(0, rule.origin.find(':')), "",
                    {stems("#1e8449", {concluded.value}, {strengths[fired[k]]}, 2.5)});
    p.x_range = values_view(output);
    p.y_range = Interval{0, 1.05};
    panels.push_back(std::move(p));
  }
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
    const auto& output = model.outputs[o];
    Panel p = panel(fmt::format("{} = {:.6g}", output.name, trace.outputs[o]), with_unit(output.name, output.unit), "activation");
    p.x_range = values_view(output);
    p.y_range = Interval{0, 1.05};
    for (std::size_t t = 0; t < output.terms.size(); ++t) {
      const double activation = term_activation(system.outputs[o], trace.activated[o], t, system.tolerance);
      if (!(activation > 0)) continue;
      p.series.push_back(stems("#1e8449", {output.terms[t].value}, {activation}, 2.5));
      p.annotations.push_back(Annotation{output.terms[t].value, activation, output.terms[t].name, "#1e8449"});
    }
    p.series.push_back(line(input_marker, {trace.outputs[o], trace.outputs[o]}, {0, 1.05}, 2.0));
    panels.push_back(std::move(p));
  }
  while (panels.size() % columns != 0) panels.push_back(blank_panel());

  std::string at;
  for (std::size_t i = 0; i < model.inputs.size(); ++i) at += fmt::format("{}{} = {}", at.empty() ? "" : ", ", model.inputs[i].name, inputs[i]);
  std::string title = fmt::format("{}: {} of {} rules fired at {}", model.system, fired.size(), model.rules.size(), at);
  if (shown < fired.size()) title += fmt::format(" (the {} strongest drawn)", shown);
  return render_svg(title, panels, {static_cast<int>(columns), 300, 190});
}

}  // namespace fuzzy::plot
