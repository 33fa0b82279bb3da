// PNG files through lodepng.
#pragma once

#include <string>

#include "assets/output_file.h"
#include "render/image.h"

namespace finwing::render {

// Writes `image` to `path` whole or not at all (temporary file, rename).
// `what` names the option in messages. Throws.
void WritePng(const Image& image, const std::string& path,
              const std::string& what = "--out");
// Writes `image` into `out`'s temporary file and commits it.
void WritePng(const Image& image, assets::OutputFile& out);
// Reads an 8-bit RGB (or convertible) PNG. Throws RenderError.
Image ReadPng(const std::string& path);

}  // namespace finwing::render
