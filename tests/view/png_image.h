#pragma once
// A small PNG reader for the browser tests: enough for the screenshots Chromium writes (8-bit
// grey, RGB or RGBA, not interlaced), through zlib.

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace nidplan::testing {

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, rows top first

  std::uint32_t pixel(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
    return (std::uint32_t{rgb[i]} << 16) | (std::uint32_t{rgb[i + 1]} << 8) | rgb[i + 2];
  }
};

inline PngImage readPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
  static const std::uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (b.size() < 8 || !std::equal(signature, signature + 8, b.begin()))
    throw std::runtime_error(path + ": not a PNG file");
  auto u32 = [&](std::size_t at) {
    if (at + 4 > b.size())
      throw std::runtime_error(path + ": truncated");
    return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
           (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
  };
  PngImage img;
  int channels = 0;
  std::vector<std::uint8_t> packed;
  for (std::size_t at = 8; at + 8 <= b.size();) {
    const std::uint32_t length = u32(at);
    const std::string type(b.begin() + static_cast<long>(at) + 4,
                           b.begin() + static_cast<long>(at) + 8);
    const std::size_t data = at + 8;
    if (data + length > b.size())
      throw std::runtime_error(path + ": truncated chunk " + type);
    if (type == "IHDR") {
      img.width = static_cast<int>(u32(data));
      img.height = static_cast<int>(u32(data + 4));
      const int depth = b[data + 8], colour = b[data + 9], interlace = b[data + 12];
      channels = colour == 0 ? 1 : colour == 2 ? 3 : colour == 6 ? 4 : 0;
      if (depth != 8 || channels == 0 || interlace != 0)
        throw std::runtime_error(path + ": not an 8-bit grey, RGB or RGBA PNG without interlace");
    } else if (type == "IDAT") {
      packed.insert(packed.end(), b.begin() + static_cast<long>(data),
                    b.begin() + static_cast<long>(data + length));
    } else if (type == "IEND") {
      break;
    }
    at = data + length + 4;  // and the CRC
  }
  const std::size_t stride = static_cast<std::size_t>(img.width) * channels;
  std::vector<std::uint8_t> raw((stride + 1) * img.height);
  uLongf size = raw.size();
  if (channels == 0 || uncompress(raw.data(), &size, packed.data(), packed.size()) != Z_OK ||
      size != raw.size())
    throw std::runtime_error(path + ": bad image data");
  // undo the filters, row by row
  std::vector<std::uint8_t> out(stride * img.height), zero(stride, 0);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* line = &raw[y * (stride + 1) + 1];
    std::uint8_t* row = &out[y * stride];
    const std::uint8_t* up = y > 0 ? &out[(y - 1) * stride] : zero.data();
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? row[i - channels] : 0;
      const int c = i >= static_cast<std::size_t>(channels) ? up[i - channels] : 0;
      const int u = up[i];
      int p = 0;
      switch (filter) {
        case 0:
          p = 0;
          break;
        case 1:
          p = a;
          break;
        case 2:
          p = u;
          break;
        case 3:
          p = (a + u) / 2;
          break;
        case 4: {
          const int e = a + u - c, pa = std::abs(e - a), pb = std::abs(e - u), pc = std::abs(e - c);
          p = pa <= pb && pa <= pc ? a : pb <= pc ? u : c;
          break;
        }
        default:
          throw std::runtime_error(path + ": bad filter");
      }
      row[i] = static_cast<std::uint8_t>(line[i] + p);
    }
  }
  img.rgb.resize(3 * static_cast<std::size_t>(img.width) * img.height);
  for (std::size_t k = 0; k < static_cast<std::size_t>(img.width) * img.height; ++k)
    for (int ch = 0; ch < 3; ++ch)
      img.rgb[3 * k + ch] = out[k * channels + (channels == 1 ? 0 : ch)];
  return img;
}

}  // namespace nidplan::testing
