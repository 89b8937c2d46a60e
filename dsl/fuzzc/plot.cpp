// fuzzc plot FILE.fuzzy [--what ...]: a rule file's pictures, as SVG.

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "cli.hpp"
#include "fuzzy/plot/plots.hpp"
#include "maps.hpp"

namespace fuzzc {

const std::string_view plot_help = R"(usage: fuzzc plot FILE.fuzzy|FILE.fll|FILE.fis [--what memberships|surface|map|explain] [-o OUT.svg]
                  [--x INPUT --y INPUT] [--output OUTPUT] [--set INPUT=VALUE ...] [--resolution N]

Draws one picture of the system as SVG, to OUT.svg (written atomically) or to
standard output without -o:

  memberships  (the default) one panel per input, every term over the input's
               range (in fuzzc's own semantics, and beyond it where shoulders
               saturate), names at the peaks; one per output, its constants
               (singletons) as stems, its fuzzy sets as curves
  surface      each output (or --output's) over --x and --y (default: the first
               two inputs) as a heatmap with a colour bar and contour lines, the
               other inputs at their --set values (default 0, or the middle of
               the input's range when 0 lies outside it); --resolution samples
               per axis (default 401), computed by the reference interpreter
  map          each rule map as a grid, cells coloured by the value of their
               output term (blue below 0, red above), so a wrong cell stands out
  explain      one evaluation as MATLAB's rule viewer draws it: each rule that
               fired with its memberships and degree and what it concludes (a
               constant, or the implied fuzzy set), then each output's
               activations or aggregated set and its value; give every input
               with --set
)";

namespace {

std::size_t input_named(const fuzzy::System& system, const std::string& name, std::size_t fallback) {
  if (name.empty()) return fallback;
  const auto index = system.input_index(name);
  if (!index) throw UsageError(fmt::format("plot: '{}' is not an input of {}", name, system.name));
  return *index;
}

fuzzy::plot::SurfaceRequest surface_request(const fuzzy::System& system, const CommandLine& line) {
  if (system.inputs.size() < 2) throw UsageError(fmt::format("plot: a surface needs two inputs; {} has one", system.name));
  fuzzy::plot::SurfaceRequest r;
  r.x = input_named(system, line.value("--x"), 0);
  r.y = input_named(system, line.value("--y"), r.x == 0 ? 1 : 0);
  if (r.x == r.y) throw UsageError("plot: --x and --y name the same input");
  r.inputs = input_settings(fuzzy::names_of(system.inputs), system.name, line, "plot");
  for (std::size_t i = 0; i < r.inputs.size(); ++i)
    if (std::isnan(r.inputs[i])) r.inputs[i] = held_value(system, system.inputs[i]);
  if (const auto name = line.value("--output"); !name.empty()) {
    const auto index = system.output_index(name);
    if (!index) throw UsageError(fmt::format("plot: '{}' is not an output of {}", name, system.name));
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

  const fuzzy::System system = load_system(path);
  std::string svg;
  if (what == "memberships") svg = fuzzy::plot::memberships_svg(system);
  if (what == "surface") svg = fuzzy::plot::surface_svg(system, surface_request(system, line));
  if (what == "map") {
    const auto maps = maps_of(path, system);
    if (maps.empty()) {
      fmt::print(stderr, "{}: error: no rule map to draw (the file declares none, and no 4 rules on two inputs form a grid)\n", path);
      return exit_bad_input;
    }
    svg = fuzzy::plot::maps_svg(system, maps);
  }
  if (what == "explain") svg = fuzzy::plot::explain_svg(system, every_input(fuzzy::names_of(system.inputs), system.name, line, "plot"));
  return write_or_report(output, svg);
}

}  // namespace fuzzc
