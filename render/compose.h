// Montage layout: N panels of one size in a grid, filled left to right along
// the top row, then the next row (Fig. 3.20: two rows of four for N = 8).
#pragma once

#include <vector>

#include "render/image.h"

namespace finwing::render {

struct GridLayout {
  int rows = 1;
  int columns = 1;
  int gap = 0;  // [px] between panels
  int panel_width = 0;
  int panel_height = 0;
  int width() const { return columns * panel_width + (columns - 1) * gap; }
  int height() const { return rows * panel_height + (rows - 1) * gap; }
  // Top-left corner of panel i.
  int x(int i) const { return (i % columns) * (panel_width + gap); }
  int y(int i) const { return (i / columns) * (panel_height + gap); }
};

// Rows of at most four panels, as even as possible (8 -> 2 x 4, 6 -> 2 x 3,
// 12 -> 3 x 4); `columns` > 0 forces the column count.
GridLayout MontageLayout(int count, int panel_width, int panel_height, int gap,
                         int columns = 0);
// The panels on a white background.
Image ComposeGrid(const std::vector<Image>& panels, const GridLayout& layout);

}  // namespace finwing::render
