#include "render/png.h"

#include <lodepng.h>

#include "assets/output_file.h"
#include "render/error.h"

namespace finwing::render {

namespace {

std::string Encode(const Image& image, const std::string& path) {
  std::vector<unsigned char> bytes;
  const unsigned error =
      lodepng::encode(bytes, image.rgb, image.width, image.height, LCT_RGB, 8);
  if (error) {
    throw RenderError(path + ": PNG encoding failed (" +
                      lodepng_error_text(error) + ")");
  }
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

void WritePng(const Image& image, const std::string& path,
              const std::string& what) {
  assets::WriteFileAtomically(path, Encode(image, path), what);
}

void WritePng(const Image& image, assets::OutputFile& out) {
  out.WriteAndCommit(Encode(image, out.path()));
}

Image ReadPng(const std::string& path) {
  std::vector<unsigned char> pixels;
  unsigned w = 0, h = 0;
  const unsigned error = lodepng::decode(pixels, w, h, path, LCT_RGB, 8);
  if (error) {
    throw RenderError(path + ": cannot read PNG (" +
                      std::string(lodepng_error_text(error)) + ")");
  }
  Image image;
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  image.rgb = std::move(pixels);
  return image;
}

}  // namespace finwing::render
