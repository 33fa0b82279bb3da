// A montage has N panels of the asked size, in the order of Fig. 3.20 (left
// to right along the top row, then the bottom row): a red ball sliding at
// constant speed along +x encodes the phase in its position on each panel.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "plugins/host/simulation.h"
#include "render/compose.h"
#include "render/error.h"
#include "render/jobs.h"

namespace finwing::render {
namespace {

constexpr const char* kSlider = R"(<mujoco model="slider">
  <option timestep="0.001" gravity="0 0 0"/>
  <asset><material name="glow" rgba="1 0 0 1" emission="1"/></asset>
  <worldbody>
    <geom type="box" pos="0.5 0 -0.05" size="0.6 0.2 0.01" rgba="0.3 0.3 0.3 1"/>
    <body name="ball">
      <joint name="x" type="slide" axis="1 0 0"/>
      <geom type="sphere" size="0.08" material="glow" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";

bool Red(Rgb c) { return c.r > 150 && c.g < 60 && c.b < 60; }

// Mean column of the red pixels inside panel i, relative to the panel, or
// -1 when there are none.
double RedColumn(const Image& image, const GridLayout& layout, int i) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y < layout.panel_height; ++y) {
    for (int x = 0; x < layout.panel_width; ++x) {
      if (Red(image.at(layout.x(i) + x, layout.y(i) + y))) {
        sum += x;
        ++n;
      }
    }
  }
  return n > 20 ? sum / n : -1;
}

Image SliderMontage(int count, int width, int height, int columns = 0) {
  auto sim = Simulation::FromXml(kSlider, "slider.xml");
  sim->data()->qvel[0] = 1.0;  // 1 m/s: x = t over the period of 1 s
  MontageJob job;
  job.common.size = {width, height};
  job.common.overlays.trail = false;
  job.count = count;
  job.period = 1.0;
  job.columns = columns;
  return RenderMontage(*sim, job);
}

TEST(RenderMontage, EightPanelsInTwoRowsOfFourInPhaseOrder) {
  const int w = 160, h = 120;
  const Image image = SliderMontage(8, w, h);
  const GridLayout layout = MontageLayout(8, w, h, 4);
  ASSERT_EQ(layout.rows, 2);
  ASSERT_EQ(layout.columns, 4);
  ASSERT_EQ(image.width, 4 * w + 3 * 4);
  ASSERT_EQ(image.height, 2 * h + 4);
  // The gaps between panels are white.
  for (int y = 0; y < image.height; ++y) {
    const Rgb c = image.at(w + 1, y);
    EXPECT_TRUE(c.r == 255 && c.g == 255 && c.b == 255) << "row " << y;
  }
  double previous = -1;
  for (int i = 0; i < 8; ++i) {
    const double column = RedColumn(image, layout, i);
    ASSERT_GE(column, 0) << "panel " << i << " shows no ball";
    EXPECT_GT(column, previous + 5) << "panel " << i << " out of order";
    previous = column;
  }
  // The ball moves 7/8 m of the 1.25 m the top view spans from the first
  // panel to the last: about 0.7 of a 160 px panel, give or take the fit.
  const double travel =
      RedColumn(image, layout, 7) - RedColumn(image, layout, 0);
  EXPECT_GT(travel, 0.45 * w);
  EXPECT_LT(travel, 0.95 * w);
}

TEST(RenderMontage, LayoutFollowsCountAndColumns) {
  EXPECT_EQ(MontageLayout(3, 10, 10, 0).columns, 3);
  EXPECT_EQ(MontageLayout(6, 10, 10, 0).columns, 3);
  EXPECT_EQ(MontageLayout(6, 10, 10, 0).rows, 2);
  EXPECT_EQ(MontageLayout(12, 10, 10, 0).columns, 4);
  EXPECT_EQ(MontageLayout(12, 10, 10, 0).rows, 3);
  EXPECT_EQ(MontageLayout(5, 10, 10, 0, 1).rows, 5);
  const Image image = SliderMontage(3, 120, 90, 1);
  EXPECT_EQ(image.width, 120);
  EXPECT_EQ(image.height, 3 * 90 + 2 * 4);
  const GridLayout layout = MontageLayout(3, 120, 90, 4, 1);
  EXPECT_LT(RedColumn(image, layout, 0), RedColumn(image, layout, 2));
}

// Strobe: the ball's four instants in one image (world frame: the slider's
// root body moves, so the default would be the body frame), older ones
// darker.
TEST(RenderStrobe, InstantsOverlaidAndFadingWithAge) {
  // A lit ball, not a glowing one: glow saturates and would hide the fade.
  std::string xml = kSlider;
  const std::string glow = R"(material="glow")";
  xml.replace(xml.find(glow), glow.size(), R"(rgba="1 0 0 1")");
  auto sim = Simulation::FromXml(xml, "slider.xml");
  sim->data()->qvel[0] = 1.0;
  StrobeJob job;
  job.common.size = {400, 200};
  job.common.overlays.trail = false;
  job.count = 4;
  job.period = 1.0;
  job.frame = StrobeFrame::kWorld;
  const Image image = RenderStrobe(*sim, job);
  // Columns holding reddish pixels, grouped into blobs left to right, with
  // their redness r - g (older balls are darker and let the grey box show
  // through).
  std::vector<std::pair<int, double>> blobs;  // (pixel count, sum of r - g)
  bool in_blob = false;
  for (int x = 0; x < image.width; ++x) {
    int n = 0;
    double red = 0;
    for (int y = 0; y < image.height; ++y) {
      const Rgb c = image.at(x, y);
      if (c.r > c.g + 12 && c.r > c.b + 12) {
        ++n;
        red += c.r - c.g;
      }
    }
    if (n > 0 && !in_blob) blobs.push_back({0, 0});
    in_blob = n > 0;
    if (n > 0) {
      blobs.back().first += n;
      blobs.back().second += red;
    }
  }
  ASSERT_EQ(blobs.size(), 4u);
  for (size_t i = 1; i < blobs.size(); ++i) {
    const double older = blobs[i - 1].second / blobs[i - 1].first;
    const double newer = blobs[i].second / blobs[i].first;
    EXPECT_GT(newer, older + 10) << "instant " << i;
  }
  EXPECT_EQ(DefaultStrobeFrame(sim->model()), StrobeFrame::kBody);
}

TEST(RenderMontage, ZeroPanelsIsAClearError) {
  try {
    SliderMontage(0, 100, 100);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("--montage"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace finwing::render
