#include "render/image.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <unordered_set>

#include "render/error.h"

namespace finwing::render {

Image::Image(int w, int h, Rgb fill) : width(w), height(h) {
  rgb.resize(3 * static_cast<size_t>(w) * h);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

Image FromBottomUpRows(const uint8_t* bottom_up, int width, int height) {
  Image image(width, height);
  const size_t row = 3 * static_cast<size_t>(width);
  for (int y = 0; y < height; ++y) {
    std::memcpy(&image.rgb[y * row], bottom_up + (height - 1 - y) * row, row);
  }
  return image;
}

void Blit(const Image& src, int x, int y, Image& dst) {
  for (int sy = 0; sy < src.height; ++sy) {
    const int dy = y + sy;
    if (dy < 0 || dy >= dst.height) continue;
    const int x0 = std::max(0, -x);
    const int x1 = std::min(src.width, dst.width - x);
    if (x1 <= x0) continue;
    std::memcpy(&dst.rgb[3 * (static_cast<size_t>(dy) * dst.width + x + x0)],
                &src.rgb[3 * (static_cast<size_t>(sy) * src.width + x0)],
                3 * static_cast<size_t>(x1 - x0));
  }
}

Image Downsample(const Image& image, int factor) {
  if (factor < 1) throw RenderError("Downsample: factor must be >= 1");
  Image out(image.width / factor, image.height / factor);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int j = 0; j < factor; ++j) {
        for (int i = 0; i < factor; ++i) {
          const Rgb c = image.at(x * factor + i, y * factor + j);
          sum[0] += c.r;
          sum[1] += c.g;
          sum[2] += c.b;
        }
      }
      const int n = factor * factor;
      out.set(x, y,
              {static_cast<uint8_t>((sum[0] + n / 2) / n),
               static_cast<uint8_t>((sum[1] + n / 2) / n),
               static_cast<uint8_t>((sum[2] + n / 2) / n)});
    }
  }
  return out;
}

double MeanAbsoluteDifference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) {
    throw RenderError("image sizes differ: " + std::to_string(a.width) + "x" +
                      std::to_string(a.height) + " and " +
                      std::to_string(b.width) + "x" + std::to_string(b.height));
  }
  if (a.rgb.empty()) return 0;
  long total = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    total += std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(b.rgb[i]));
  }
  return static_cast<double>(total) / static_cast<double>(a.rgb.size());
}

int DistinctColours(const Image& image, int limit) {
  std::unordered_set<uint32_t> seen;
  for (size_t i = 0;
       i < image.rgb.size() && static_cast<int>(seen.size()) < limit; i += 3) {
    seen.insert(image.rgb[i] << 16 | image.rgb[i + 1] << 8 | image.rgb[i + 2]);
  }
  return static_cast<int>(seen.size());
}

}  // namespace finwing::render
