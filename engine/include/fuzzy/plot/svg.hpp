#pragma once
// A small SVG plotter: panels of line series on nice 1-2-5 axes, heatmaps with
// a colour bar and contour lines, and coloured grids of labelled cells. Enough
// for the thesis's figures and a rule file's pictures without a plotting
// program at run time. Output is deterministic: the same figure, the same bytes.

#include <optional>
#include <string>
#include <vector>

namespace fuzzy::plot {

struct Series {
  std::string label;  ///< empty: not in the legend
  std::string colour;
  std::vector<double> x, y;
  double width = 1.5;
  bool stems = false;  ///< a stem from 0 up to each point, with a dot on top, instead of a line
  std::string fill;    ///< not empty: the area between the line and 0 is filled with this colour, faintly
};

/// Text at a point given in the panel's data coordinates.
struct Annotation {
  double x = 0, y = 0;
  std::string text;
  std::string colour = "#222222";
};

struct Interval {
  double low = 0, high = 0;
};

/// A field of values sampled on a regular grid over `x` × `y`: drawn as an
/// image (one pixel per sample; a sample that is not finite is grey), a colour
/// bar, and contour lines at `contours`.
struct Heatmap {
  Interval x, y;
  std::size_t columns = 0, rows = 0;
  std::vector<double> values;  ///< rows × columns, row 0 at y.low, column 0 at x.low (samples at the ends)
  std::string label;           ///< the colour bar's
  std::vector<double> contours;
  bool diverging = true;       ///< blue below 0, red above, white at 0; else a sequential scale
  std::optional<Interval> scale;  ///< values the colours span besides the data's (maps side by side share one)
};

/// A grid of labelled cells over categorical axes, each coloured by its value
/// on a diverging scale around 0 (NaN: left blank).
struct Cells {
  std::vector<std::string> columns, rows;  ///< rows top to bottom
  std::vector<std::string> text;           ///< rows × columns
  std::vector<double> values;              ///< rows × columns
  double scale = 1;                        ///< |value| that takes the strongest colour
};

struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::vector<Annotation> annotations;
  std::optional<Heatmap> heatmap;
  std::optional<Cells> cells;
  std::optional<Interval> x_range, y_range;  ///< fixed axes; otherwise fitted to the data
  bool equal_aspect = false;                 ///< one unit is as long across as up (the silhouette)
  bool blank = false;                        ///< draws nothing: leaves its place in the grid empty
};

/// A line through the points (in the legend when `label` is not empty).
[[nodiscard]] Series line(std::string colour, std::vector<double> x, std::vector<double> y, double width = 1.5, std::string label = "");
/// A stem from 0 up to each point.
[[nodiscard]] Series stems(std::string colour, std::vector<double> x, std::vector<double> y, double width = 2.0);
[[nodiscard]] Panel panel(std::string title, std::string x_label, std::string y_label, std::vector<Series> series = {});
/// A place in the grid left empty.
[[nodiscard]] Panel blank_panel();

struct Layout {
  int columns = 2;
  double panel_width = 620, panel_height = 380;
};

/// The figure as SVG text: a title and the panels in a grid.
[[nodiscard]] std::string render_svg(const std::string& title, const std::vector<Panel>& panels, const Layout& layout = {});

/// About `count` round values (1-2-5 steps) from `low` to `high`: axis ticks, contour levels.
[[nodiscard]] std::vector<double> nice_levels(double low, double high, int count);

/// `text` with &, < and > escaped for XML.
[[nodiscard]] std::string escape(const std::string& text);

/// The colour of `value` on the diverging scale (|value| = scale is the strongest), as #rrggbb.
[[nodiscard]] std::string diverging_colour(double value, double scale);

}  // namespace fuzzy::plot
