#pragma once
// Just enough PNG to embed a heatmap in an SVG: 8-bit RGB, zlib-compressed.

#include <cstdint>
#include <string>
#include <vector>

namespace fuzzy::plot {

/// A PNG file of `width` × `height` pixels, `rgb` row by row from the top.
[[nodiscard]] std::string png_rgb(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb);

/// RFC 4648 base64, for a data: URI.
[[nodiscard]] std::string base64(const std::string& bytes);

}  // namespace fuzzy::plot
