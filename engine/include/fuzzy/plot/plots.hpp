#pragma once
// Pictures of any fuzzy system (fuzzc's, fuzzylite's or MATLAB's semantics),
// as MATLAB's toolbox shows one: the membership functions, control surfaces,
// the rule maps as coloured grids, and one evaluation drawn as its rule viewer
// does. Each returns SVG text. Every value drawn is the reference
// interpreter's (fuzzy/engine/inference.hpp).

#include <cstddef>
#include <string>
#include <vector>

#include "fuzzy/engine/system.hpp"
#include "fuzzy/plot/svg.hpp"

namespace fuzzy::plot {

/// Where an input's terms matter: its range; under fuzzc's semantics its
/// extent, the range (if any) widened to hold every breakpoint, beyond which
/// every membership is constant; the span of its terms' numbers when it has no range.
[[nodiscard]] Interval input_span(const System& system, const SystemInput& input);

/// One panel per input, every term over the input's range (under fuzzc's
/// semantics, its extent and a margin beyond it, where shoulders saturate;
/// term names at their peaks), and one per output: its constants (fuzzc's
/// singletons) as stems, its fuzzy sets as curves over its range; Linear and
/// Function terms, which depend on the inputs, are named in the panel's title.
[[nodiscard]] std::string memberships_svg(const System& system);

/// An output over two inputs, the others held at `inputs` (one value per input,
/// declaration order; the two swept ones are ignored there).
struct SurfaceRequest {
  std::size_t x = 0, y = 1;
  std::vector<std::size_t> outputs;  ///< empty: every output
  std::vector<double> inputs;
  std::size_t resolution = 401;      ///< samples along each axis
};

/// The surfaces' values, each sample evaluated from a fresh state; one heatmap
/// per requested output, over each swept input's view (fuzzc: 10 % beyond its extent).
[[nodiscard]] std::vector<Heatmap> surfaces(const System& system, const SurfaceRequest& request);
[[nodiscard]] std::string surface_svg(const System& system, const SurfaceRequest& request);

/// A rule map as the file writes it (the DSL knows the grids; the system only its rules).
struct RuleMap {
  std::string title;                   ///< "Table 9: e_right when curv is N and phi3_dot is Z (line 95)"
  std::string row_axis, column_axis;   ///< "vel_right", "phi3"
  std::vector<std::string> rows, columns;
  std::vector<std::string> cells;      ///< rows × columns: an output term's name, or "-"
  std::size_t output = 0;              ///< whose terms the cells name (the map's first output)
};

/// The grids a system's rules form, for a file that declares no map (an FLL or
/// FIS file, or rules written one by one): per block and output, the rules that
/// conclude that output alone and conjoin plain propositions on the same two
/// inputs (plain_conjunction), rows the first input's terms and columns the
/// second's, where there are at least 4 such rules, filling at least half of the
/// grid, no cell concluded twice.
[[nodiscard]] std::vector<RuleMap> rule_grids(const System& system);

/// Each map as a grid of cells coloured by where the term they name stands on
/// its output (a constant's value, a set's peak; a diverging scale around 0),
/// so a wrong cell stands out.
[[nodiscard]] std::string maps_svg(const System& system, const std::vector<RuleMap>& maps);

/// One evaluation at `inputs`, drawn as MATLAB's rule viewer does: a row per
/// rule that fired (the membership of each input it tests, shaded up to the
/// proposition's degree, with the input marked; what it concludes: a constant
/// at the rule's degree, or the implied fuzzy set), then a row with each
/// output's activations or aggregated set and the defuzzified value.
/// At most `rule_rows` rules are drawn, the strongest first.
[[nodiscard]] std::string explain_svg(const System& system, const std::vector<double>& inputs, std::size_t rule_rows = 12);

}  // namespace fuzzy::plot
