// fuzzc plot FILE.fuzzy [--what ...]: a rule file's pictures, as SVG.

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "cli.hpp"
#include "fuzzy/plot/model_plots.hpp"
#include "maps.hpp"

namespace fuzzc {

const std::string_view plot_help = R"(usage: fuzzc plot FILE.fuzzy [--what memberships|surface|map|explain] [-o OUT.svg]
                  [--x INPUT --y INPUT] [--output OUTPUT] [--set INPUT=VALUE ...] [--resolution N]

Draws one picture of FILE.fuzzy as SVG, to OUT.svg (written atomically) or to
standard output without -o:

  memberships  (the default) one panel per input, every term over the input's
               range and beyond it where shoulders saturate, names at the peaks;
               one per output, its singletons as stems
  surface      each output (or --output's) over --x and --y (default: the first
               two inputs) as a heatmap with a colour bar and contour lines, the
               other inputs at their --set values (default 0, or the middle of
               the input's range when 0 lies outside it); --resolution samples
               per axis (default 401), computed by the branch-free evaluator
  map          each rule map as a grid, cells coloured by the value of their
               output term (blue below 0, red above), so a wrong cell stands out
  explain      one evaluation as MATLAB's rule viewer draws it: each rule that
               fired with its memberships and strength, then each output's
               activations and value; give every input with --set
)";

namespace {

std::size_t input_named(const fuzzy::Model& model, const std::string& name, std::size_t fallback) {
  if (name.empty()) return fallback;
  const auto index = model.input_index(name);
  if (!index) throw UsageError(fmt::format("plot: '{}' is not an input of {}", name, model.system));
  return *index;
}

fuzzy::plot::SurfaceRequest surface_request(const fuzzy::Model& model, const CommandLine& line) {
  if (model.inputs.size() < 2) throw UsageError(fmt::format("plot: a surface needs two inputs; {} has one", model.system));
  fuzzy::plot::SurfaceRequest r;
  r.x = input_named(model, line.value("--x"), 0);
  r.y = input_named(model, line.value("--y"), r.x == 0 ? 1 : 0);
  if (r.x == r.y) throw UsageError("plot: --x and --y name the same input");
  r.inputs = input_settings(model, line, "plot");
  for (std::size_t i = 0; i < r.inputs.size(); ++i)
    if (std::isnan(r.inputs[i])) r.inputs[i] = held_value(model.inputs[i]);
  if (const auto name = line.value("--output"); !name.empty()) {
    const auto index = model.output_index(name);
    if (!index) throw UsageError(fmt::format("plot: '{}' is not an output of {}", name, model.system));
    r.outputs.push_back(*index);
  }
  r.resolution = resolution_option(line, "plot", r.resolution);
  return r;
}

}  // namespace

int run_plot(Args args) {
  const CommandLine line("plot", args, {"--what", "-o", "--x", "--y", "--output", "--set", "--resolution"});
  const std::string path = line.file();
  std::string what = line.value("--what");
  if (what.empty()) what = "memberships";
  if (what != "memberships" && what != "surface" && what != "map" && what != "explain")
    throw UsageError(fmt::format("plot: --what is memberships, surface, map or explain, not '{}'", what));
  const std::string output = line.value("-o").empty() ? "-" : line.value("-o");

  const fuzzy::Model model = load_model(path);
  std::string svg;
  if (what == "memberships") svg = fuzzy::plot::memberships_svg(model);
  if (what == "surface") svg = fuzzy::plot::surface_svg(model, surface_request(model, line));
  if (what == "map") {
    const auto maps = rule_maps(path, [&](std::string_view name) { return model.output_index(name).value_or(0); });
    if (maps.empty()) {
      fmt::print(stderr, "{}: error: no rule map to draw (the file writes its rules one by one)\n", path);
      return exit_bad_input;
    }
    svg = fuzzy::plot::maps_svg(model, maps);
  }
  if (what == "explain") svg = fuzzy::plot::explain_svg(model, every_input(model, line, "plot"));
  return write_or_report(output, svg);
}

}  // namespace fuzzc
