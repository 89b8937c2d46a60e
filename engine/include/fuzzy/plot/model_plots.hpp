#pragma once
// Pictures of a fuzzy system, as MATLAB's toolbox shows one: the membership
// functions, control surfaces, the rule maps as coloured grids, and one
// evaluation drawn as its rule viewer does. Each returns SVG text.

#include <cstddef>
#include <string>
#include <vector>

#include "fuzzy/engine/model.hpp"
#include "fuzzy/plot/svg.hpp"

namespace fuzzy::plot {

/// One panel per input (every term over the input's extent and a margin beyond
/// it, where shoulders saturate; term names at their peaks) and one per output
/// (its singletons as stems at their values).
[[nodiscard]] std::string memberships_svg(const Model& model);

/// An output over two inputs, the others held at `inputs` (one value per input,
/// declaration order; the two swept ones are ignored there).
struct SurfaceRequest {
  std::size_t x = 0, y = 1;
  std::vector<std::size_t> outputs;  ///< empty: every output
  std::vector<double> inputs;
  std::size_t resolution = 401;      ///< samples along each axis
};

/// The surfaces' values, computed by the in-process branch-free evaluator;
/// one heatmap per requested output, over each swept input's extent and 10 % beyond.
[[nodiscard]] std::vector<Heatmap> surfaces(const Model& model, const SurfaceRequest& request);
[[nodiscard]] std::string surface_svg(const Model& model, const SurfaceRequest& request);

/// A rule map as the file writes it (the DSL knows the grids; the model only its rules).
struct RuleMap {
  std::string title;                   ///< "Table 9: e_right when curv is N and phi3_dot is Z (line 95)"
  std::string row_axis, column_axis;   ///< "vel_right", "phi3"
  std::vector<std::string> rows, columns;
  std::vector<std::string> cells;      ///< rows × columns: an output term's name, or "-"
  std::size_t output = 0;              ///< whose terms the cells name (the map's first output)
};

/// Each map as a grid of cells coloured by the value of the term they name
/// (a diverging scale around 0), so a wrong cell stands out.
[[nodiscard]] std::string maps_svg(const Model& model, const std::vector<RuleMap>& maps);

/// One evaluation at `inputs`, drawn as MATLAB's rule viewer does: a row per
/// rule that fired (each tested term's membership, shaded up to its degree,
/// with the input marked; the concluded singleton at the rule's strength),
/// then a row with each output's activations and the defuzzified value.
/// At most `rule_rows` rules are drawn, the strongest first.
[[nodiscard]] std::string explain_svg(const Model& model, const std::vector<double>& inputs, std::size_t rule_rows = 12);

}  // namespace fuzzy::plot
