#include "fuzzy/plot/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "fuzzy/engine/inference.hpp"

namespace fuzzy::plot {
namespace {

constexpr std::array palette{"#2471a3", "#c0392b", "#1e8449", "#8e44ad", "#d68910", "#17a589", "#7f8c8d", "#a04000", "#273746"};
constexpr const char* input_marker = "#e74c3c";
/// Samples across a view where some term is not piecewise linear.
constexpr int dense_samples = 400;

std::string with_unit(const std::string& name, const std::string& unit) { return unit.empty() ? name : fmt::format("{} [{}]", name, unit); }

bool takagi_sugeno(const Term& t) { return term_specs()[t.spec].takagi_sugeno; }
bool constant(const Term& t) { return term_specs()[t.spec].keyword == "Constant"; }
/// Lines through its parameters (and the view's ends) draw it exactly.
bool piecewise_linear(const Term& t) {
  const std::string_view k = term_specs()[t.spec].keyword;
  return k == "Triangle" || k == "Trapezoid" || k == "Ramp" || k == "Discrete";
}

/// What a term's membership reads besides its argument: the inputs and outputs at 0.
struct Context {
  explicit Context(const System& s) : inputs(s.inputs.size(), 0.0), outputs(s.outputs.size(), 0.0), terms{s.tolerance, inputs, outputs, s.semantics} {}
  std::vector<double> inputs, outputs;
  TermContext terms;
};

/// A variable's range, or under fuzzc's semantics its extent; see input_span.
template <class Variable>
Interval span_of(const System& system, const Variable& v) {
  const bool finite = std::isfinite(v.low) && std::isfinite(v.high);
  if (system.semantics != Semantics::fuzzc && finite && v.high > v.low) return {v.low, v.high};
  double low = finite ? v.low : INFINITY, high = finite ? v.high : -INFINITY;
  for (const Term& t : v.terms)
    for (const double p : t.parameters)
      if (std::isfinite(p)) low = std::min(low, p), high = std::max(high, p);
  if (!(low <= high)) return {-1, 1};
  return {low, high};
}

/// Where a variable's terms are drawn: its span, and `margin` of it beyond
/// where that is fuzzc's extent (every membership constant there) or no range.
template <class Variable>
Interval view_of(const System& system, const Variable& v, double margin = 0.15) {
  const Interval s = span_of(system, v);
  if (system.semantics != Semantics::fuzzc && std::isfinite(v.low) && std::isfinite(v.high) && v.high > v.low) return s;
  const double pad = s.high > s.low ? margin * (s.high - s.low) : 1.0;
  return {s.low - pad, s.high + pad};
}

/// Where the curves of `terms` are sampled in `view`: its ends and every
/// parameter inside it, which draws piecewise-linear terms exactly, and evenly
/// spaced samples when some term is not piecewise linear.
std::vector<double> samples(const std::vector<const Term*>& terms, Interval view) {
  std::vector<double> x{view.low, view.high};
  for (const Term* t : terms) {
    for (const double p : t->parameters)
      if (p > view.low && p < view.high) x.push_back(p);
    if (!piecewise_linear(*t))
      for (int k = 1; k < dense_samples; ++k) x.push_back(view.low + (view.high - view.low) * k / dense_samples);
  }
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  return x;
}
std::vector<double> samples(const std::vector<Term>& terms, Interval view) {
  std::vector<const Term*> all;
  for (const Term& t : terms) all.push_back(&t);
  return samples(all, view);
}

Series term_curve(const Term& term, const std::vector<double>& x, const std::string& colour, const TermContext& context) {
  std::vector<double> y;
  for (const double v : x) y.push_back(term.membership(v, context));
  return line(colour, x, std::move(y), 2.0);
}

/// The middle of where a curve is largest.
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

/// Where to write a term's name: at its peak, but far enough inside the view to be read whole.
double label_at(const Series& curve, Interval view) {
  const double inset = 0.05 * (view.high - view.low);
  return std::clamp(peak_of(curve), view.low + inset, view.high - inset);
}

/// The panel of a variable's fuzzy sets, each term's name at its peak.
template <class Variable>
Panel sets_panel(const System& system, const Variable& v, const std::vector<const Term*>& terms, const std::string& title) {
  const Context context(system);
  const Interval view = view_of(system, v);
  const auto x = samples(terms, view);
  Panel p = panel(title, with_unit(v.name, v.unit), "membership");
  p.x_range = view;
  p.y_range = Interval{0, 1.12};
  for (std::size_t t = 0; t < terms.size(); ++t) {
    Series curve = term_curve(*terms[t], x, palette[t % palette.size()], context.terms);
    p.annotations.push_back(Annotation{label_at(curve, view), 1.0, terms[t]->name, curve.colour});
    p.series.push_back(std::move(curve));
  }
  return p;
}

/// The values of an output's constants and a margin around them.
Interval values_view(const SystemOutput& output) {
  double low = INFINITY, high = -INFINITY;
  for (const auto& t : output.terms)
    if (constant(t)) low = std::min(low, t.parameters[0]), high = std::max(high, t.parameters[0]);
  if (!(high > low)) low -= 1, high += 1;
  const double pad = 0.08 * (high - low);
  return {low - pad, high + pad};
}

/// Whether an output concludes constants only: drawn as stems at their values.
bool constants_only(const SystemOutput& output) { return std::all_of(output.terms.begin(), output.terms.end(), constant); }

/// Where an output is drawn: around its constants, or its sets' view.
Interval output_view(const System& system, const SystemOutput& output) {
  return constants_only(output) ? values_view(output) : view_of(system, output);
}

Panel constants_panel(const SystemOutput& output, const std::string& title) {
  Panel p = panel(title, with_unit(output.name, output.unit), "singleton");
  p.x_range = values_view(output);
  p.y_range = Interval{0, 1.4};
  std::vector<std::size_t> order;
  for (std::size_t t = 0; t < output.terms.size(); ++t)
    if (constant(output.terms[t])) order.push_back(t);
  const auto value = [&](std::size_t t) { return output.terms[t].parameters[0]; };
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return value(a) < value(b); });
  // Names of singletons close together go on staggered lines so they do not overlap.
  const double close = 0.07 * (p.x_range->high - p.x_range->low);
  int level = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::string colour = palette[order[k] % palette.size()];
    level = k > 0 && value(order[k]) - value(order[k - 1]) < close ? (level + 1) % 3 : 0;
    p.series.push_back(stems(colour, {value(order[k])}, {1.0}));
    p.annotations.push_back(Annotation{value(order[k]), 1.0 + 0.11 * level, output.terms[order[k]].name, colour});
  }
  return p;
}

Panel output_panel(const System& system, const SystemOutput& output) {
  std::vector<const Term*> sets;
  std::string varying;
  for (const Term& t : output.terms) {
    if (!takagi_sugeno(t)) sets.push_back(&t);
    if (takagi_sugeno(t) && !constant(t)) varying += (varying.empty() ? "" : ", ") + t.name;
  }
  const std::string title = varying.empty() ? output.name : fmt::format("{} (not drawn, as they vary with the inputs: {})", output.name, varying);
  if (sets.empty()) return constants_panel(output, title);
  return sets_panel(system, output, sets, title);
}

std::string surface_title(const System& system, const SurfaceRequest& r) {
  std::string held;
  for (std::size_t i = 0; i < system.inputs.size(); ++i)
    if (i != r.x && i != r.y) held += fmt::format("{}{} = {}", held.empty() ? "" : ", ", system.inputs[i].name, r.inputs[i]);
  return fmt::format("{}: control surface{}", system.name, held.empty() ? "" : " at " + held);
}

/// Where a term stands on its output, for a map's colours: a constant's value, a set's peak.
double position_of(const System& system, const SystemOutput& output, const Term& term) {
  if (constant(term)) return term.parameters[0];
  if (takagi_sugeno(term)) return NAN;
  const Context context(system);
  const Interval view = view_of(system, output);
  return peak_of(term_curve(term, samples({&term}, view), "", context.terms));
}

/// A rule that fired: its block, its index there, its degree.
struct Fired {
  std::size_t block, rule;
  double degree;
};

/// The first proposition of the rule on input `input`, or nothing.
const Condition* tested(const SystemRule& rule, std::size_t input, std::size_t& node) {
  for (node = 0; node < rule.nodes.size(); ++node) {
    const Condition& c = rule.nodes[node];
    if (c.kind == Condition::Kind::proposition && !c.proposition.on_output && c.proposition.variable == input) return &c;
  }
  return nullptr;
}

/// A proposition's degree as a function of its input: the term's membership, then its hedges.
double hedged(const Proposition& p, const Term& term, double x, const TermContext& context) {
  double mu = term.membership(x, context);
  for (std::size_t h = p.hedges.size(); h-- > 0;)
    if (!hedge_specs()[p.hedges[h].spec].replaces_term) mu = p.hedges[h].apply(mu, context.tolerance);
  return mu;
}

/// A proposition over `view`, shaded up to `degree`: min(μ, degree) is drawn
/// through μ's samples and where μ crosses the degree.
Panel shaded_panel(Panel p, const Proposition& proposition, const Term& term, const std::vector<double>& x, double degree, const TermContext& context) {
  const auto mu = [&](double v) { return hedged(proposition, term, v, context); };
  std::vector<double> dense, clipped, curve;
  for (std::size_t c = 0; c < x.size(); ++c) {
    dense.push_back(x[c]);
    curve.push_back(mu(x[c]));
    if (c + 1 == x.size()) break;
    const double a = mu(x[c]) - degree, b = mu(x[c + 1]) - degree;
    if ((a < 0 && b > 0) || (a > 0 && b < 0)) dense.push_back(x[c] + (x[c + 1] - x[c]) * a / (a - b));
  }
  for (const double v : dense) clipped.push_back(std::min(mu(v), degree));
  Series shaded = line("#2471a3", dense, std::move(clipped), 0.0);
  shaded.fill = "#2471a3";
  p.series.push_back(std::move(shaded));
  p.series.push_back(line("#2471a3", x, std::move(curve), 2.0));
  return p;
}

/// What a fired rule concludes for its first output: a constant (or a
/// Takagi–Sugeno value) at the rule's degree, or the term implied by it.
Panel conclusion_panel(const System& system, const RuleBlock& block, const SystemRule& rule, double degree, const TermContext& context) {
  const Conclusion& c = rule.conclusions.front();
  const SystemOutput& output = system.outputs[c.output];
  const Term& term = output.terms[c.term];
  // Where the rule was written, without the folders: "Laundry.fll:41", "line 72, Table 6".
  Panel p = panel(fmt::format("{} is {}: {:.3g}", output.name, term.name, degree), rule.origin.substr(rule.origin.rfind('/') + 1), "");
  p.x_range = output_view(system, output);
  p.y_range = Interval{0, 1.05};
  if (takagi_sugeno(term)) {
    p.series.push_back(stems("#1e8449", {term.membership(degree, context)}, {degree}, 2.5));
    return p;
  }
  const auto x = samples({&term}, *p.x_range);
  std::vector<double> implied;
  for (const double v : x)
    implied.push_back(block.implication == no_operator ? std::min(term.membership(v, context), degree)
                                                        : tnorm_specs()[block.implication].apply(term.membership(v, context), degree, system.tolerance));
  Series set = line("#1e8449", x, std::move(implied), 0.0);
  set.fill = "#1e8449";
  p.series.push_back(std::move(set));
  p.series.push_back(term_curve(term, x, "#1e8449", context));
  return p;
}

/// An output after the evaluation: each term's activation at its value, or the aggregated set.
Panel result_panel(const System& system, std::size_t o, const SystemTrace& trace, const TermContext& context) {
  const SystemOutput& output = system.outputs[o];
  const double value = trace.outputs[o];
  Panel p = panel(fmt::format("{} = {:.6g}", output.name, value), with_unit(output.name, output.unit), "activation");
  p.x_range = output_view(system, output);
  p.y_range = Interval{0, 1.05};
  const auto& activated = trace.activated[o];
  const bool sets = std::any_of(activated.begin(), activated.end(), [](const Activated& a) { return !takagi_sugeno(*a.term); });
  if (sets && output.aggregation != no_operator) {
    std::vector<const Term*> terms;
    for (const Activated& a : activated) terms.push_back(a.term);
    const auto x = samples(terms, *p.x_range);
    const AggregatedSet set{activated, output.aggregation, &context};
    std::vector<double> y;
    for (const double v : x) y.push_back(set.membership(v));
    Series aggregated = line("#1e8449", x, std::move(y), 2.0);
    aggregated.fill = "#1e8449";
    p.series.push_back(std::move(aggregated));
  } else if (system.semantics == Semantics::fuzzc || constants_only(output)) {
    for (std::size_t t = 0; t < output.terms.size(); ++t) {
      const double activation = term_activation(output, activated, t, system.tolerance);
      if (!(activation > 0)) continue;
      const double at = output.terms[t].parameters[0];
      p.series.push_back(stems("#1e8449", {at}, {activation}, 2.5));
      p.annotations.push_back(Annotation{at, activation, output.terms[t].name, "#1e8449"});
    }
  } else {
    for (const Activated& a : activated) {
      const double z = a.term->membership(a.degree, context);
      p.series.push_back(stems("#1e8449", {z}, {a.degree}, 2.5));
      p.annotations.push_back(Annotation{z, a.degree, a.term->name, "#1e8449"});
    }
  }
  p.series.push_back(line(input_marker, {value, value}, {0, 1.05}, 2.0));
  return p;
}

}  // namespace

Interval input_span(const System& system, const SystemInput& input) { return span_of(system, input); }

std::vector<RuleMap> rule_grids(const System& system) {
  std::vector<RuleMap> grids;
  for (std::size_t b = 0; b < system.blocks.size(); ++b) {
    const RuleBlock& block = system.blocks[b];
    for (std::size_t o = 0; o < system.outputs.size(); ++o) {
      // The rules of each pair of inputs, in the order they were written.
      std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::vector<std::size_t>, const SystemRule*>>> pairs;
      for (const SystemRule& rule : block.rules) {
        if (rule.conclusions.size() != 1 || rule.conclusions[0].output != o || !rule.conclusions[0].hedges.empty()) continue;
        auto terms = plain_conjunction(system, rule);
        if (!terms) continue;
        std::vector<std::size_t> tested;
        for (std::size_t i = 0; i < terms->size(); ++i)
          if ((*terms)[i] != no_term) tested.push_back(i);
        if (tested.size() == 2) pairs[{tested[0], tested[1]}].emplace_back(std::move(*terms), &rule);
      }
      for (const auto& [axes, rules] : pairs) {
        const SystemInput &row = system.inputs[axes.first], &column = system.inputs[axes.second];
        const std::string& first = rules.front().second->origin;  // "file:line"
        RuleMap grid{.title = fmt::format("{}{} (rules of {} and {}{})", system.outputs[o].name,
                                          block.name.empty() ? "" : fmt::format(", block {}", block.name), row.name, column.name,
                                          first.empty() ? "" : ", from line " + first.substr(first.rfind(':') + 1)),
                     .row_axis = row.name, .column_axis = column.name, .rows = names_of(row.terms), .columns = names_of(column.terms),
                     .cells = std::vector<std::string>(row.terms.size() * column.terms.size(), "-"), .output = o};
        bool twice = false;
        for (const auto& [terms, rule] : rules) {
          std::string& cell = grid.cells[terms[axes.first] * column.terms.size() + terms[axes.second]];
          twice = twice || cell != "-";
          cell = system.outputs[o].terms[rule->conclusions[0].term].name;
        }
        if (!twice && rules.size() >= 4 && 2 * rules.size() >= grid.cells.size()) grids.push_back(std::move(grid));
      }
    }
  }
  return grids;
}

std::string memberships_svg(const System& system) {
  std::vector<Panel> panels;
  for (const auto& input : system.inputs) {
    std::vector<const Term*> terms;
    for (const Term& t : input.terms) terms.push_back(&t);
    panels.push_back(sets_panel(system, input, terms, input.name));
  }
  for (const auto& output : system.outputs) panels.push_back(output_panel(system, output));
  return render_svg(fmt::format("{}: membership functions", system.name), panels, {2, 620, 340});
}

std::vector<Heatmap> surfaces(const System& system, const SurfaceRequest& r) {
  const std::size_t n = std::max<std::size_t>(r.resolution, 2);
  const Interval xv = view_of(system, system.inputs.at(r.x), 0.1), yv = view_of(system, system.inputs.at(r.y), 0.1);
  std::vector<std::size_t> outputs = r.outputs;
  if (outputs.empty())
    for (std::size_t o = 0; o < system.outputs.size(); ++o) outputs.push_back(o);

  const SystemState fresh = initial_state(system);
  SystemState state;
  SystemTrace trace;
  std::vector<double> in = r.inputs;
  in.resize(system.inputs.size(), 0.0);
  std::vector<Heatmap> maps;
  for (const std::size_t o : outputs) {
    Heatmap& m = maps.emplace_back();
    m.x = xv;
    m.y = yv;
    m.columns = m.rows = n;
    m.values.resize(n * n);
    m.label = with_unit(system.outputs.at(o).name, system.outputs[o].unit);
  }
  for (std::size_t j = 0; j < n; ++j) {
    in[r.y] = yv.low + (yv.high - yv.low) * static_cast<double>(j) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
      in[r.x] = xv.low + (xv.high - xv.low) * static_cast<double>(i) / static_cast<double>(n - 1);
      state = fresh;
      evaluate(system, in, state, trace);
      for (std::size_t k = 0; k < outputs.size(); ++k) maps[k].values[j * n + i] = trace.outputs[outputs[k]];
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

std::string surface_svg(const System& system, const SurfaceRequest& r) {
  std::vector<Panel> panels;
  const auto maps = surfaces(system, r);
  const auto& x = system.inputs[r.x];
  const auto& y = system.inputs[r.y];
  for (const auto& m : maps) {
    Panel p = panel(fmt::format("{} over {} and {}", m.label, x.name, y.name), with_unit(x.name, x.unit), with_unit(y.name, y.unit));
    p.heatmap = m;
    panels.push_back(std::move(p));
  }
  return render_svg(surface_title(system, r), panels, {2, 620, 520});
}

std::string maps_svg(const System& system, const std::vector<RuleMap>& maps) {
  std::vector<Panel> panels;
  for (const auto& map : maps) {
    const auto& output = system.outputs.at(map.output);
    std::map<std::string, double> position;
    Cells cells;
    cells.columns = map.columns;
    cells.rows = map.rows;
    cells.text = map.cells;
    cells.scale = 0;
    for (const auto& t : output.terms) {
      position[t.name] = position_of(system, output, t);
      if (std::isfinite(position[t.name])) cells.scale = std::max(cells.scale, std::abs(position[t.name]));
    }
    for (const auto& name : map.cells) cells.values.push_back(position.contains(name) ? position[name] : NAN);
    Panel p = panel(map.title, map.column_axis, map.row_axis);
    p.cells = std::move(cells);
    panels.push_back(std::move(p));
  }
  return render_svg(fmt::format("{}: rule maps, each cell coloured by its output term's value", system.name), panels, {3, 520, 300});
}

std::string explain_svg(const System& system, const std::vector<double>& inputs, std::size_t rule_rows) {
  SystemState state = initial_state(system);
  SystemTrace trace;
  trace.record_conditions = true;
  evaluate(system, inputs, state, trace);
  const TermContext context{system.tolerance, trace.inputs, state.values, system.semantics};
  std::vector<Fired> fired;
  std::size_t rules = 0;
  for (std::size_t b = 0; b < system.blocks.size(); ++b) {
    rules += system.blocks[b].rules.size();
    for (const Firing& f : trace.fired[b]) fired.push_back({b, f.rule, f.degree});
  }
  std::stable_sort(fired.begin(), fired.end(), [](const Fired& a, const Fired& b) { return a.degree > b.degree; });
  const std::size_t shown = std::min(fired.size(), rule_rows);

  const std::size_t columns = system.inputs.size() + 1;
  std::vector<Panel> panels;
  for (std::size_t k = 0; k < shown; ++k) {
    const RuleBlock& block = system.blocks[fired[k].block];
    const SystemRule& rule = block.rules[fired[k].rule];
    for (std::size_t i = 0; i < system.inputs.size(); ++i) {
      const auto& input = system.inputs[i];
      std::size_t node = 0;
      const Condition* c = tested(rule, i, node);
      if (c == nullptr || c->proposition.term == no_term) {
        panels.push_back(blank_panel());
        continue;
      }
      const Term& term = input.terms[c->proposition.term];
      const double degree = trace.conditions[fired[k].block][fired[k].rule][node];
      const Interval view = view_of(system, input);
      Panel p = panel(fmt::format("{}: {:.3g}", proposition_text(system, c->proposition), degree),
                      k + 1 == shown ? with_unit(input.name, input.unit) : "", "");
      p.x_range = view;
      p.y_range = Interval{0, 1.05};
      p = shaded_panel(std::move(p), c->proposition, term, samples(input.terms, view), degree, context);
      p.series.push_back(line(input_marker, {inputs[i], inputs[i]}, {0, 1.05}));
      panels.push_back(std::move(p));
    }
    panels.push_back(conclusion_panel(system, block, rule, fired[k].degree, context));
  }
  for (std::size_t o = 0; o < system.outputs.size(); ++o) panels.push_back(result_panel(system, o, trace, context));
  while (panels.size() % columns != 0) panels.push_back(blank_panel());

  std::string at;
  for (std::size_t i = 0; i < system.inputs.size(); ++i) at += fmt::format("{}{} = {}", at.empty() ? "" : ", ", system.inputs[i].name, inputs[i]);
  std::string title = fmt::format("{}: {} of {} rules fired at {}", system.name, fired.size(), rules, at);
  if (shown < fired.size()) title += fmt::format(" (the {} strongest drawn)", shown);
  return render_svg(title, panels, {static_cast<int>(columns), 300, 190});
}

}  // namespace fuzzy::plot
