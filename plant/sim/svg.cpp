#include "svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace segway_sim {
namespace {

constexpr double panel_width = 620, panel_height = 380, title_height = 40;
constexpr double left = 70, right = 20, top = 36, bottom = 50;  // plot margins inside a panel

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

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string label_of(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", v, decimals);
}

void draw_panel(std::string& out, const Panel& p, double ox, double oy) {
  Range xr, yr;
  for (const auto& s : p.series) {
    for (const double v : s.x) xr.add(v);
    for (const double v : s.y) yr.add(v);
  }
  xr.settle();
  yr.settle();
  double w = panel_width - left - right, h = panel_height - top - bottom;
  // Pad the y range a little so lines do not run along the frame.
  const double ypad = (yr.high - yr.low) * 0.05;
  yr.low -= ypad;
  yr.high += ypad;
  if (p.equal_aspect) {  // grow the shorter range so both axes have one scale
    const double scale = std::max((xr.high - xr.low) / w, (yr.high - yr.low) / h);
    const double xc = (xr.low + xr.high) / 2, yc = (yr.low + yr.high) / 2;
    xr = {xc - scale * w / 2, xc + scale * w / 2};
    yr = {yc - scale * h / 2, yc + scale * h / 2};
  }
  const auto px = [&](double x) { return ox + left + (x - xr.low) / (xr.high - xr.low) * w; };
  const auto py = [&](double y) { return oy + top + (yr.high - y) / (yr.high - yr.low) * h; };

  out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="15" font-weight="bold" text-anchor="middle">{}</text>)svg" "\n",
                     ox + left + w / 2, oy + 22, escape(p.title));
  out += fmt::format(R"svg(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="white" stroke="#444"/>)svg" "\n",
                     ox + left, oy + top, w, h);
  for (const auto& [range, vertical] : {std::pair{xr, true}, std::pair{yr, false}}) {
    const double step = tick_step(range.high - range.low, vertical ? 8 : 6);
    for (double t = std::ceil(range.low / step) * step; t <= range.high + step * 1e-9; t += step) {
      if (vertical) {
        const double x = px(t);
        out += fmt::format(R"svg(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}" stroke="#ddd"/>)svg" "\n", x, oy + top, oy + top + h);
        out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="middle">{}</text>)svg" "\n", x, oy + top + h + 16,
                           label_of(t, step));
      } else {
        const double y = py(t);
        out += fmt::format(R"svg(<line x1="{1:.1f}" y1="{0:.1f}" x2="{2:.1f}" y2="{0:.1f}" stroke="#ddd"/>)svg" "\n", y, ox + left, ox + left + w);
        out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="end">{}</text>)svg" "\n", ox + left - 6, y + 4,
                           label_of(t, step));
      }
    }
  }
  out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="13" text-anchor="middle">{}</text>)svg" "\n", ox + left + w / 2,
                     oy + panel_height - 12, escape(p.x_label));
  out += fmt::format(R"svg(<text x="{0:.1f}" y="{1:.1f}" font-size="13" text-anchor="middle" transform="rotate(-90 {0:.1f} {1:.1f})">{2}</text>)svg" "\n",
                     ox + 18, oy + top + h / 2, escape(p.y_label));

  out += fmt::format(R"svg(<clipPath id="clip{0:.0f}_{1:.0f}"><rect x="{2:.1f}" y="{3:.1f}" width="{4:.1f}" height="{5:.1f}"/></clipPath>)svg" "\n",
                     ox, oy, ox + left, oy + top, w, h);
  out += fmt::format(R"svg(<g clip-path="url(#clip{:.0f}_{:.0f})">)svg" "\n", ox, oy);
  for (const auto& s : p.series) {
    std::string points;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points += fmt::format("{:.2f},{:.2f} ", px(s.x[i]), py(s.y[i]));
    out += fmt::format(R"svg(<polyline fill="none" stroke="{}" stroke-width="{}" points="{}"/>)svg" "\n", s.colour, s.width, points);
  }
  out += "</g>\n";

  double ly = oy + top + 16;
  for (const auto& s : p.series) {
    if (s.label.empty()) continue;
    const double lx = ox + left + w - 150;
    out += fmt::format(R"svg(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="3"/>)svg" "\n", lx, ly - 4, lx + 22,
                       ly - 4, s.colour);
    out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="12">{}</text>)svg" "\n", lx + 28, ly, escape(s.label));
    ly += 16;
  }
}

}  // namespace

std::string render_svg(const std::string& title, const std::vector<Panel>& panels, int columns) {
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const double width = columns * panel_width, height = title_height + rows * panel_height;
  std::string out = fmt::format(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.0f} {1:.0f}" font-family="sans-serif">)svg" "\n"
      R"svg(<rect width="100%" height="100%" fill="#f8f8f8"/>)svg" "\n"
      R"svg(<text x="{2:.1f}" y="27" font-size="19" font-weight="bold" text-anchor="middle">{3}</text>)svg" "\n",
      width, height, width / 2, escape(title));
  for (std::size_t i = 0; i < panels.size(); ++i)
    draw_panel(out, panels[i], static_cast<double>(static_cast<int>(i) % columns) * panel_width,
               title_height + static_cast<double>(static_cast<int>(i) / columns) * panel_height);
  out += "</svg>\n";
  return out;
}

}  // namespace segway_sim
