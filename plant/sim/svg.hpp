#pragma once
// A small SVG plotter: panels of line series on nice 1-2-5 axes. Enough for
// the thesis's figures without a plotting program at run time.

#include <string>
#include <vector>

namespace segway_sim {

struct Series {
  std::string label;  ///< empty: not in the legend
  std::string colour;
  std::vector<double> x, y;
  double width = 1.5;
};

struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool equal_aspect = false;  ///< one metre is as long across as up (the silhouette)
};

/// The figure as SVG text: a title and the panels in a grid of `columns`.
[[nodiscard]] std::string render_svg(const std::string& title, const std::vector<Panel>& panels, int columns = 2);

}  // namespace segway_sim
