#pragma once
// Reads the PNG files the tests meet (8-bit RGB or RGBA, not interlaced, as our
// encoder and Chromium's screenshots write them) into RGB pixels.

#include <zlib.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace fuzzc_test {

struct Image {
  std::size_t width = 0, height = 0;
  std::vector<std::array<std::uint8_t, 3>> pixels;  ///< row by row from the top
};

inline Image read_png(const std::string& bytes) {
  const auto u32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes.at(at))) << 24 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes.at(at + 1))) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes.at(at + 2))) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes.at(at + 3)));
  };
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) throw std::runtime_error("not a PNG file");
  Image image;
  std::size_t channels = 0;
  std::string compressed;
  for (std::size_t at = 8; at + 8 <= bytes.size();) {
    const std::size_t length = u32(at);
    const std::string type = bytes.substr(at + 4, 4);
    const std::string data = bytes.substr(at + 8, length);
    if (type == "IHDR") {
      image.width = u32(at + 8);
      image.height = u32(at + 12);
      const int depth = data.at(8), colour = data.at(9), interlace = data.at(12);
      if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0) throw std::runtime_error("unsupported PNG format");
      channels = colour == 2 ? 3 : 4;
    }
    if (type == "IDAT") compressed += data;
    at += 12 + length;
  }
  const std::size_t stride = image.width * channels;
  std::string raw(image.height * (stride + 1), '\0');
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(compressed.data()),
                 static_cast<uLong>(compressed.size())) != Z_OK || size != raw.size())
    throw std::runtime_error("PNG data does not inflate to the image");
  std::vector<std::uint8_t> previous(stride, 0), row(stride);
  for (std::size_t y = 0; y < image.height; ++y) {
    const auto* line = reinterpret_cast<const std::uint8_t*>(raw.data()) + y * (stride + 1);
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= channels ? row[i - channels] : 0, b = previous[i], c = i >= channels ? previous[i - channels] : 0;
      int predicted = 0;
      switch (line[0]) {
        case 0: predicted = 0; break;
        case 1: predicted = a; break;
        case 2: predicted = b; break;
        case 3: predicted = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predicted = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: throw std::runtime_error("unknown PNG filter");
      }
      row[i] = static_cast<std::uint8_t>(line[1 + i] + predicted);
    }
    for (std::size_t x = 0; x < image.width; ++x)
      image.pixels.push_back({row[x * channels], row[x * channels + 1], row[x * channels + 2]});
    previous = row;
  }
  return image;
}

}  // namespace fuzzc_test
