#include "render/compose.h"

#include "render/error.h"

namespace finwing::render {

GridLayout MontageLayout(int count, int panel_width, int panel_height, int gap,
                         int columns) {
  if (count < 1) throw RenderError("--montage: the panel count must be >= 1");
  GridLayout layout;
  if (columns > 0) {
    layout.columns = std::min(columns, count);
  } else {
    const int rows = (count + 3) / 4;
    layout.columns = (count + rows - 1) / rows;
  }
  layout.rows = (count + layout.columns - 1) / layout.columns;
  layout.gap = gap;
  layout.panel_width = panel_width;
  layout.panel_height = panel_height;
  return layout;
}

Image ComposeGrid(const std::vector<Image>& panels, const GridLayout& layout) {
  Image out(layout.width(), layout.height(), {255, 255, 255});
  for (size_t i = 0; i < panels.size(); ++i) {
    const int k = static_cast<int>(i);
    Blit(panels[i], layout.x(k), layout.y(k), out);
  }
  return out;
}

}  // namespace finwing::render
