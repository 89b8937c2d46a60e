#include "fuzzy/plot/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "png.hpp"

namespace fuzzy::plot {
namespace {

constexpr double title_height = 40;
constexpr double left = 70, right = 20, top = 36, bottom = 50;  // plot margins inside a panel
constexpr double colour_bar_margin = 96;                       // right margin of a heatmap panel

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  void settle() {
    if (!(low <= high)) low = -1, high = 1;
    if (high - low < 1e-12 * std::max(1.0, std::abs(high))) {
      const double pad = std::max(1e-3, std::abs(high) * 0.1);
      low -= pad;
      high += pad;
    }
  }
};

/// A 1-2-5 tick step giving about `count` ticks over the range.
double tick_step(double span, int count) {
  const double raw = span / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10 * magnitude;
}

std::string label_of(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", v, decimals);
}

using Rgb = std::array<double, 3>;

Rgb mix(const Rgb& a, const Rgb& b, double t) { return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t}; }

/// Piecewise-linear through evenly spaced stops, t in [0, 1].
template <std::size_t N>
Rgb along(const std::array<Rgb, N>& stops, double t) {
  t = std::clamp(std::isnan(t) ? 0.5 : t, 0.0, 1.0) * (N - 1);
  const auto i = std::min(static_cast<std::size_t>(t), N - 2);
  return mix(stops[i], stops[i + 1], t - static_cast<double>(i));
}

// ColorBrewer's RdBu (reversed: blue low, red high) and viridis, in 0..255.
constexpr std::array<Rgb, 7> diverging_stops{{{33, 102, 172}, {103, 169, 207}, {209, 229, 240}, {247, 247, 247},
                                              {253, 219, 199}, {239, 138, 98}, {178, 24, 43}}};
constexpr std::array<Rgb, 5> sequential_stops{{{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};

Rgb colour_at(double value, double low, double high, bool diverging) {
  if (diverging) {
    const double scale = std::max(std::abs(low), std::abs(high));
    return along(diverging_stops, scale > 0 ? 0.5 + value / (2 * scale) : 0.5);
  }
  return along(sequential_stops, high > low ? (value - low) / (high - low) : 0.5);
}

std::string hex(const Rgb& c) {
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c[0]), byte(c[1]), byte(c[2]));
}

struct Frame {  // where a panel's plot area lies, and its data ranges
  double x0, y0, w, h;
  Range xr, yr;
  [[nodiscard]] double px(double x) const { return x0 + (x - xr.low) / (xr.high - xr.low) * w; }
  [[nodiscard]] double py(double y) const { return y0 + (yr.high - y) / (yr.high - yr.low) * h; }
};

/// Ticks and their labels; grid lines unless they would cross a heatmap.
void draw_axes(std::string& out, const Frame& f, bool grid) {
  for (const auto& [range, vertical] : {std::pair{f.xr, true}, std::pair{f.yr, false}}) {
    // about one label per 70 px across and 55 px up, so small panels stay legible
    const int count = vertical ? std::clamp(static_cast<int>(f.w / 70), 3, 8) : std::clamp(static_cast<int>(f.h / 55), 3, 6);
    const double step = tick_step(range.high - range.low, count);
    for (double t = std::ceil(range.low / step) * step; t <= range.high + step * 1e-9; t += step) {
      if (vertical) {
        const double x = f.px(t);
        if (grid) out += fmt::format(R"svg(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}" stroke="#ddd"/>)svg" "\n", x, f.y0, f.y0 + f.h);
        out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="middle">{}</text>)svg" "\n", x, f.y0 + f.h + 16,
                           label_of(t, step));
      } else {
        const double y = f.py(t);
        if (grid) out += fmt::format(R"svg(<line x1="{1:.1f}" y1="{0:.1f}" x2="{2:.1f}" y2="{0:.1f}" stroke="#ddd"/>)svg" "\n", y, f.x0, f.x0 + f.w);
        out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="end">{}</text>)svg" "\n", f.x0 - 6, y + 4,
                           label_of(t, step));
      }
    }
  }
}

/// Marching squares: the segments where the sampled field crosses `level`, as SVG path data.
std::string contour_path(const Heatmap& m, double level, const Frame& f) {
  std::string d;
  const auto at = [&](std::size_t i, std::size_t j) { return m.values[j * m.columns + i]; };
  const auto x_of = [&](double i) { return f.px(m.x.low + (m.x.high - m.x.low) * i / static_cast<double>(m.columns - 1)); };
  const auto y_of = [&](double j) { return f.py(m.y.low + (m.y.high - m.y.low) * j / static_cast<double>(m.rows - 1)); };
  for (std::size_t j = 0; j + 1 < m.rows; ++j) {
    for (std::size_t i = 0; i + 1 < m.columns; ++i) {
      // corners counter-clockwise from the lower left, and the points where each edge crosses
      const std::array<double, 4> v{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      const std::array<std::array<double, 2>, 4> corner{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
      std::vector<std::array<double, 2>> crossings;
      for (int e = 0; e < 4; ++e) {
        const double a = v[e] - level, b = v[(e + 1) % 4] - level;
        if (!std::isfinite(a) || !std::isfinite(b) || (a < 0) == (b < 0)) continue;
        const double t = a / (a - b);
        const auto& p = corner[e];
        const auto& q = corner[(e + 1) % 4];
        crossings.push_back({p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t});
      }
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2)
        d += fmt::format("M{:.1f},{:.1f}L{:.1f},{:.1f}", x_of(static_cast<double>(i) + crossings[k][0]),
                         y_of(static_cast<double>(j) + crossings[k][1]), x_of(static_cast<double>(i) + crossings[k + 1][0]),
                         y_of(static_cast<double>(j) + crossings[k + 1][1]));
    }
  }
  return d;
}

void draw_heatmap(std::string& out, const Heatmap& m, const Frame& f) {
  Range values;
  for (const double v : m.values) values.add(v);
  if (m.scale) values.add(m.scale->low), values.add(m.scale->high);
  values.settle();
  std::vector<std::uint8_t> rgb;
  rgb.reserve(m.values.size() * 3);
  for (std::size_t j = m.rows; j-- > 0;)  // the image's first row is the top
    for (std::size_t i = 0; i < m.columns; ++i)
      for (const double c : std::isfinite(m.values[j * m.columns + i]) ? colour_at(m.values[j * m.columns + i], values.low, values.high, m.diverging)
                                                                      : Rgb{170, 170, 170})
        rgb.push_back(static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 255.0))));
  // Samples sit at the pixel centres: the image reaches half a sample beyond the ends.
  const double dx = f.w / static_cast<double>(m.columns - 1), dy = f.h / static_cast<double>(m.rows - 1);
  out += fmt::format(
      R"svg(<image x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" preserveAspectRatio="none" style="image-rendering:pixelated" href="data:image/png;base64,{}"/>)svg" "\n",
      f.x0 - dx / 2, f.y0 - dy / 2, f.w + dx, f.h + dy, base64(png_rgb(m.columns, m.rows, rgb)));
  for (const double level : m.contours) {
    const std::string d = contour_path(m, level, f);
    if (!d.empty()) out += fmt::format(R"svg(<path fill="none" stroke="#222" stroke-width="0.8" stroke-opacity="0.7" d="{}"/>)svg" "\n", d);
  }
  // the colour bar
  const double bx = f.x0 + f.w + 18, bw = 16;
  constexpr int steps = 64;
  for (int s = 0; s < steps; ++s) {
    const double v = values.high - (values.high - values.low) * (s + 0.5) / steps;
    out += fmt::format(R"svg(<rect x="{:.1f}" y="{:.2f}" width="{:.1f}" height="{:.2f}" fill="{}"/>)svg" "\n", bx, f.y0 + f.h * s / steps, bw,
                       f.h / steps + 0.3, hex(colour_at(v, values.low, values.high, m.diverging)));
  }
  out += fmt::format(R"svg(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="none" stroke="#444"/>)svg" "\n", bx, f.y0, bw, f.h);
  const double step = tick_step(values.high - values.low, 6);
  for (double t = std::ceil(values.low / step) * step; t <= values.high + step * 1e-9; t += step) {
    const double y = f.y0 + (values.high - t) / (values.high - values.low) * f.h;
    out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="11">{}</text>)svg" "\n", bx + bw + 4, y + 4, label_of(t, step));
  }
  // the bar's label runs up beside its numbers, clear of the panel's title
  out += fmt::format(R"svg(<text x="{0:.1f}" y="{1:.1f}" font-size="12" text-anchor="middle" transform="rotate(-90 {0:.1f} {1:.1f})">{2}</text>)svg" "\n",
                     bx + bw + 50, f.y0 + f.h / 2, escape(m.label));
}

void draw_cells(std::string& out, const Cells& c, double x0, double y0, double w, double h) {
  const double cw = w / static_cast<double>(c.columns.size()), ch = h / static_cast<double>(c.rows.size());
  std::size_t longest = 1;  // a long name gets a smaller font rather than running past its cell
  for (const auto& t : c.text) longest = std::max(longest, t.size());
  const double font = std::clamp(std::min({cw / 3.2, ch / 2.2, cw / (0.62 * static_cast<double>(longest) + 1)}), 9.0, 18.0);
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      const std::size_t i = r * c.columns.size() + k;
      const double x = x0 + cw * static_cast<double>(k), y = y0 + ch * static_cast<double>(r);
      const std::string fill = std::isnan(c.values[i]) ? "#ffffff" : diverging_colour(c.values[i], c.scale);
      out += fmt::format(R"svg(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="{}" stroke="#666"/>)svg" "\n", x, y, cw, ch, fill);
      const bool dark = !std::isnan(c.values[i]) && std::abs(c.values[i]) > 0.6 * c.scale;
      out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="{:.0f}" text-anchor="middle" fill="{}">{}</text>)svg" "\n", x + cw / 2,
                         y + ch / 2 + font / 3, font, dark ? "#ffffff" : "#111111", escape(c.text[i]));
    }
    out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="13" text-anchor="end">{}</text>)svg" "\n", x0 - 6,
                       y0 + ch * (static_cast<double>(r) + 0.5) + 4, escape(c.rows[r]));
  }
  for (std::size_t k = 0; k < c.columns.size(); ++k)
    out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="13" text-anchor="middle">{}</text>)svg" "\n",
                       x0 + cw * (static_cast<double>(k) + 0.5), y0 + h + 16, escape(c.columns[k]));
}

void draw_series(std::string& out, const Series& s, const Frame& f) {
  if (s.stems) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double x = f.px(s.x[i]), y = f.py(s.y[i]);
      out += fmt::format(R"svg(<line x1="{0:.2f}" y1="{1:.2f}" x2="{0:.2f}" y2="{2:.2f}" stroke="{3}" stroke-width="{4}"/>)svg" "\n", x, f.py(0), y,
                         s.colour, s.width);
      out += fmt::format(R"svg(<circle cx="{:.2f}" cy="{:.2f}" r="3.5" fill="{}"/>)svg" "\n", x, y, s.colour);
    }
    return;
  }
  std::string points;
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points += fmt::format("{:.2f},{:.2f} ", f.px(s.x[i]), f.py(s.y[i]));
  if (!s.fill.empty() && !s.x.empty()) {
    const std::string ends = fmt::format("{:.2f},{:.2f} {:.2f},{:.2f}", f.px(s.x.back()), f.py(0), f.px(s.x.front()), f.py(0));
    out += fmt::format(R"svg(<polygon fill="{}" fill-opacity="0.35" stroke="none" points="{}{}"/>)svg" "\n", s.fill, points, ends);
  }
  out += fmt::format(R"svg(<polyline fill="none" stroke="{}" stroke-width="{}" points="{}"/>)svg" "\n", s.colour, s.width, points);
}

void draw_panel(std::string& out, const Panel& p, double ox, double oy, const Layout& layout) {
  if (p.blank) return;
  const double right_margin = p.heatmap ? colour_bar_margin : right;
  // A grid's row labels stand left of it: room for the longest (13 px text, about 7.2 px a character).
  std::size_t longest_row = 0;
  if (p.cells)
    for (const auto& r : p.cells->rows) longest_row = std::max(longest_row, r.size());
  const double row_labels = std::max(0.0, 7.2 * static_cast<double>(longest_row) + 30 - left);
  Frame f{ox + left + row_labels, oy + top, layout.panel_width - left - row_labels - right_margin, layout.panel_height - top - bottom, {}, {}};
  // A long title gets a smaller font rather than running into the next panel.
  const double title_font = std::clamp(layout.panel_width / (0.62 * static_cast<double>(std::max<std::size_t>(p.title.size(), 1))), 9.0, 15.0);
  out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="{:.1f}" font-weight="bold" text-anchor="middle">{}</text>)svg" "\n",
                     p.cells ? ox + layout.panel_width / 2 : f.x0 + f.w / 2, oy + 22, title_font, escape(p.title));
  out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="13" text-anchor="middle">{}</text>)svg" "\n", f.x0 + f.w / 2,
                     oy + layout.panel_height - 12, escape(p.x_label));
  out += fmt::format(R"svg(<text x="{0:.1f}" y="{1:.1f}" font-size="13" text-anchor="middle" transform="rotate(-90 {0:.1f} {1:.1f})">{2}</text>)svg" "\n",
                     ox + 18, f.y0 + f.h / 2, escape(p.y_label));
  if (p.cells) {
    draw_cells(out, *p.cells, f.x0, f.y0, f.w, f.h);
    return;
  }

  for (const auto& s : p.series) {
    for (const double v : s.x) f.xr.add(v);
    for (const double v : s.y) f.yr.add(v);
    if (s.stems || !s.fill.empty()) f.yr.add(0);
  }
  if (p.heatmap) {
    f.xr = {p.heatmap->x.low, p.heatmap->x.high};
    f.yr = {p.heatmap->y.low, p.heatmap->y.high};
  }
  f.xr.settle();
  f.yr.settle();
  if (!p.heatmap) {  // pad the y range a little so lines do not run along the frame
    const double ypad = (f.yr.high - f.yr.low) * 0.05;
    f.yr.low -= ypad;
    f.yr.high += ypad;
  }
  if (p.x_range) f.xr = {p.x_range->low, p.x_range->high};
  if (p.y_range) f.yr = {p.y_range->low, p.y_range->high};
  if (p.equal_aspect) {  // grow the shorter range so both axes have one scale
    const double scale = std::max((f.xr.high - f.xr.low) / f.w, (f.yr.high - f.yr.low) / f.h);
    const double xc = (f.xr.low + f.xr.high) / 2, yc = (f.yr.low + f.yr.high) / 2;
    f.xr = {xc - scale * f.w / 2, xc + scale * f.w / 2};
    f.yr = {yc - scale * f.h / 2, yc + scale * f.h / 2};
  }

  out += fmt::format(R"svg(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="white" stroke="#444"/>)svg" "\n", f.x0, f.y0, f.w, f.h);
  if (p.heatmap) draw_heatmap(out, *p.heatmap, f);
  draw_axes(out, f, !p.heatmap);

  const std::string clip = fmt::format("clip{:.0f}_{:.0f}", ox, oy);
  out += fmt::format(R"svg(<clipPath id="{}"><rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}"/></clipPath>)svg" "\n", clip, f.x0,
                     f.y0, f.w, f.h);
  out += fmt::format(R"svg(<g clip-path="url(#{})">)svg" "\n", clip);
  for (const auto& s : p.series) draw_series(out, s, f);
  for (const auto& a : p.annotations)
    out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="middle" fill="{}">{}</text>)svg" "\n", f.px(a.x),
                       f.py(a.y) - 4, a.colour, escape(a.text));
  out += "</g>\n";

  double ly = f.y0 + 16;
  for (const auto& s : p.series) {
    if (s.label.empty()) continue;
    const double lx = f.x0 + f.w - 150;
    out += fmt::format(R"svg(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="3"/>)svg" "\n", lx, ly - 4, lx + 22,
                       ly - 4, s.colour);
    out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="12">{}</text>)svg" "\n", lx + 28, ly, escape(s.label));
    ly += 16;
  }
}

/// The figure title's font: 19 px, smaller (to 10) where a long title would run past the figure's width.
double title_font(const std::string& title, double width) {
  return std::clamp(std::floor(width / (0.62 * static_cast<double>(std::max<std::size_t>(title.size(), 1)))), 10.0, 19.0);
}

}  // namespace

Series line(std::string colour, std::vector<double> x, std::vector<double> y, double width, std::string label) {
  Series s;
  s.label = std::move(label);
  s.colour = std::move(colour);
  s.x = std::move(x);
  s.y = std::move(y);
  s.width = width;
  return s;
}

Series stems(std::string colour, std::vector<double> x, std::vector<double> y, double width) {
  Series s = line(std::move(colour), std::move(x), std::move(y), width);
  s.stems = true;
  return s;
}

Panel panel(std::string title, std::string x_label, std::string y_label, std::vector<Series> series) {
  Panel p;
  p.title = std::move(title);
  p.x_label = std::move(x_label);
  p.y_label = std::move(y_label);
  p.series = std::move(series);
  return p;
}

Panel blank_panel() {
  Panel p;
  p.blank = true;
  return p;
}

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::vector<double> nice_levels(double low, double high, int count) {
  std::vector<double> levels;
  if (!(high > low)) return levels;
  const double step = tick_step(high - low, count);
  for (double t = std::ceil(low / step) * step; t <= high + step * 1e-9; t += step) levels.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return levels;
}

std::string diverging_colour(double value, double scale) { return hex(colour_at(value, -scale, scale, true)); }

std::string render_svg(const std::string& title, const std::vector<Panel>& panels, const Layout& layout) {
  const int columns = std::max(1, std::min(layout.columns, static_cast<int>(panels.size())));
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const double width = columns * layout.panel_width, height = title_height + rows * layout.panel_height;
  std::string out = fmt::format(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.0f} {1:.0f}" font-family="sans-serif">)svg" "\n"
      R"svg(<rect width="100%" height="100%" fill="#f8f8f8"/>)svg" "\n"
      R"svg(<text x="{2:.1f}" y="27" font-size="{4:g}" font-weight="bold" text-anchor="middle">{3}</text>)svg" "\n",
      width, height, width / 2, escape(title), title_font(title, width));
  for (std::size_t i = 0; i < panels.size(); ++i)
    draw_panel(out, panels[i], static_cast<double>(static_cast<int>(i) % columns) * layout.panel_width,
               title_height + static_cast<double>(static_cast<int>(i) / columns) * layout.panel_height, layout);
  out += "</svg>\n";
  return out;
}

}  // namespace fuzzy::plot
