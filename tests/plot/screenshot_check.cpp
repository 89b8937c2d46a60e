// screenshot_check SHOT.png [#rrggbb...]: exits 0 when the screenshot shows a
// rendered page (not blank: many colours, much of it not background) and every
// colour named appears in it; says what it found either way.
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "png_reader.hpp"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  std::ifstream in(argv[1], std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const fuzzc_test::Image image = fuzzc_test::read_png(bytes.str());
  std::set<std::array<std::uint8_t, 3>> colours(image.pixels.begin(), image.pixels.end());
  std::size_t inked = 0;
  for (const auto& p : image.pixels) inked += p != std::array<std::uint8_t, 3>{255, 255, 255};
  const double share = image.pixels.empty() ? 0 : static_cast<double>(inked) / static_cast<double>(image.pixels.size());
  std::printf("%zux%zu pixels, %zu colours, %.1f%% not white\n", image.width, image.height, colours.size(), 100 * share);
  bool ok = colours.size() >= 64 && share > 0.05;
  for (int i = 2; i < argc; ++i) {
    unsigned r = 0, g = 0, b = 0;
    if (std::sscanf(argv[i], "#%02x%02x%02x", &r, &g, &b) != 3) return 2;
    const bool found = colours.count({static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b)}) > 0;
    std::printf("%s %s\n", argv[i], found ? "found" : "MISSING");
    ok = ok && found;
  }
  return ok ? 0 : 1;
}
