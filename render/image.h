// An 8-bit RGB image, rows from the top, and the few operations the montage,
// the tests and the reference comparison need.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace finwing::render {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct Image {
  Image() = default;
  Image(int width, int height, Rgb fill = {});

  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // 3 * width * height, row-major, top row first

  Rgb at(int x, int y) const {
    const uint8_t* p = &rgb[3 * (static_cast<size_t>(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb c) {
    uint8_t* p = &rgb[3 * (static_cast<size_t>(y) * width + x)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
};

// OpenGL reads rows bottom first; flips `bottom_up` rows into an Image.
Image FromBottomUpRows(const uint8_t* bottom_up, int width, int height);
// Copies `src` into `dst` with its top-left corner at (x, y); clipped.
void Blit(const Image& src, int x, int y, Image& dst);
// Mean of each factor x factor block (the last partial blocks dropped).
Image Downsample(const Image& image, int factor);
// Mean absolute difference per channel, in [0, 255]; sizes must match.
double MeanAbsoluteDifference(const Image& a, const Image& b);
// Number of distinct colours, counted up to `limit`.
int DistinctColours(const Image& image, int limit);

}  // namespace finwing::render
