// Rendering a bundled model: a real picture (not uniform), force arrows
// where the forces project through the camera, and agreement with a stored
// reference image. FINWING_UPDATE_REFERENCES=1 rewrites the reference
// (scripts/update-render-references.sh).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "plugins/host/simulation.h"
#include "render/draw.h"
#include "render/image.h"
#include "render/jobs.h"
#include "render/png.h"
#include "render/recorder.h"
#include "render/renderer.h"
#include "tests/test_models.h"

namespace finwing::render {
namespace {

std::string ModelPath(const std::string& file) {
  const char* dir = std::getenv("FINWING_MODELS");
  return std::string(dir ? dir : "models") + "/" + file;
}

std::string ReferencePath(const std::string& file) {
  return std::string(FINWING_TEST_DATA) + "/render/" + file;
}

// Pixel (column, row from the top) where MuJoCo's camera puts world point p:
// the look-at frame of mjr_lookAt and the frustum of mjr_render's setView.
Eigen::Vector2d Project(const mjvGLCamera& c, int width, int height,
                        const Eigen::Vector3d& p) {
  const Eigen::Vector3d pos(c.pos[0], c.pos[1], c.pos[2]);
  const Eigen::Vector3d f =
      Eigen::Vector3d(c.forward[0], c.forward[1], c.forward[2]).normalized();
  const Eigen::Vector3d up(c.up[0], c.up[1], c.up[2]);
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const Eigen::Vector3d d = p - pos;
  const double depth = d.dot(f);
  const double xn = d.dot(s) * c.frustum_near / depth;
  const double yn = d.dot(u) * c.frustum_near / depth;
  const double half_height = 0.5 * (c.frustum_top - c.frustum_bottom);
  const double half_width = half_height * width / height;
  const double ndc_x = (xn - c.frustum_center) / half_width;
  const double ndc_y =
      (yn - 0.5 * (c.frustum_top + c.frustum_bottom)) / half_height;
  return {0.5 * (ndc_x + 1) * width, height - 0.5 * (ndc_y + 1) * height};
}

// Pixels within `radius` of `at` that satisfy `is`.
template <class Pred>
int CountNear(const Image& image, const Eigen::Vector2d& at, int radius,
              Pred is) {
  int n = 0;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = static_cast<int>(std::lround(at.x())) + dx;
      const int y = static_cast<int>(std::lround(at.y())) + dy;
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      if (is(image.at(x, y))) ++n;
    }
  }
  return n;
}

bool Bluish(Rgb c) { return c.b > 120 && c.b > c.r + 60 && c.b > c.g + 30; }
bool Reddish(Rgb c) { return c.r > 120 && c.r > c.g + 60 && c.r > c.b + 60; }
bool Greyish(Rgb c) {
  return c.r > 60 && std::abs(c.r - c.g) < 20 && std::abs(c.r - c.b) < 20;
}

TEST(RenderImage, BundledModelIsNotUniform) {
  auto sim = Simulation::Load(ModelPath("bench_three_foils.xml"));
  CommonJob job;
  job.size = {320, 240};
  const Image image = RenderStill(*sim, job);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  EXPECT_GT(DistinctColours(image, 1000), 50);
  // The picture is not all background: a good share of pixels are lit.
  int lit = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      if (c.r + c.g + c.b > 90) ++lit;
    }
  }
  EXPECT_GT(lit, image.width * image.height / 100);
}

TEST(RenderImage, ArrowsAppearWhereTheForcesProject) {
  // One foil in a stream at an angle of attack: lift, drag and flow arrows
  // of known length; the body is grey so that the colours are the arrows'.
  std::string xml =
      test::OneFoilModel("z", "site=wing_qc chord=0.1 span=0.1 cl=2 cd=1",
                         "density=1000 velocity=-1,0.4,0");
  const std::string grey = R"(<geom type="box")";
  xml.replace(xml.find(grey), grey.size(),
              R"(<geom type="box" rgba="0.35 0.35 0.35 1")");
  auto sim = Simulation::FromXml(xml, "one_foil.xml");
  OverlayOptions overlays;
  overlays.trail = false;
  Recorder recorder(*sim, overlays);
  const std::vector<Instant> instants = recorder.Record({0.0});
  const Instant& in = instants[0];
  ASSERT_EQ(in.vectors.size(), 3u);
  const RenderSize size{400, 300};
  Renderer renderer(sim->model(), size);
  Camera camera(sim->model(), CameraSpec{});
  mjData* scratch = mj_makeData(sim->model());
  Style style = DefaultStyle(sim->model(), overlays);
  double max_force = 0;
  for (const VectorSample& v : in.vectors) {
    if (v.kind != Quantity::kFlow)
      max_force = std::max(max_force, v.value.norm());
  }
  ASSERT_GT(max_force, 1.0);
  // Longest force arrow 0.1 m, flow arrow 0.1 m.
  style.scales.force = max_force / 0.1;
  style.scales.flow = in.vectors[0].value.norm() / 0.1;
  Bounds bounds = InstantsBounds(sim->model(), recorder, instants, scratch);
  bounds.Add(in.vectors[0].origin, 0.15);
  camera.Fit(bounds, 4.0 / 3.0);
  style.overlay_offset =
      OverlayOffset(camera, bounds, instants, style.arrow_width);
  EXPECT_GT(style.overlay_offset.z(), 0.0);
  const Image image =
      DrawInstant(renderer, camera, recorder, in, scratch, style, {});
  const mjvGLCamera gl = renderer.gl_camera();
  mj_deleteData(scratch);
  int checked = 0;
  for (const VectorSample& v : in.vectors) {
    const bool force = v.kind != Quantity::kFlow;
    const Eigen::Vector3d arrow =
        v.value / (force ? style.scales.force : style.scales.flow);
    if (arrow.norm() < 0.03) continue;
    // The middle of the shaft: lift and drag start at the quarter-chord
    // point, the flow arrow ends there.
    const Eigen::Vector3d mid =
        v.origin + style.overlay_offset + (force ? 0.5 : -0.5) * arrow;
    const Eigen::Vector2d px = Project(gl, size.width, size.height, mid);
    ASSERT_TRUE(px.x() > 0 && px.x() < size.width && px.y() > 0 &&
                px.y() < size.height)
        << px.transpose();
    const int hits = v.kind == Quantity::kLift ? CountNear(image, px, 2, Bluish)
                     : v.kind == Quantity::kDrag
                         ? CountNear(image, px, 2, Reddish)
                         : CountNear(image, px, 2, Greyish);
    EXPECT_GE(hits, 3) << "quantity " << static_cast<int>(v.kind) << " at "
                       << px.transpose();
    // And the colour is not everywhere: far off the arrow it is absent.
    const Eigen::Vector2d off =
        Project(gl, size.width, size.height,
                v.origin + style.overlay_offset + (force ? -0.6 : 0.6) * arrow);
    if (v.kind == Quantity::kLift) {
      EXPECT_EQ(CountNear(image, off, 2, Bluish), 0) << off.transpose();
    }
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST(RenderImage, MatchesTheStoredReference) {
  auto sim = Simulation::Load(ModelPath("bench_three_foils.xml"));
  MontageJob job;
  job.common.size = {240, 180};
  job.common.samples = 4;
  job.count = 2;
  job.period = 0.2;
  const Image image = RenderMontage(*sim, job);
  const std::string path = ReferencePath("bench_three_foils_montage.png");
  if (std::getenv("FINWING_UPDATE_REFERENCES")) {
    WritePng(image, path, "reference");
    GTEST_SKIP() << "rewrote " << path;
  }
  const Image reference = ReadPng(path);
  ASSERT_EQ(reference.width, image.width);
  ASSERT_EQ(reference.height, image.height);
  // Driver versions move edges by a pixel and shading by a few levels; 4x4
  // block means absorb that. A wrong pose, camera or arrow does not pass.
  const double mad =
      MeanAbsoluteDifference(Downsample(image, 4), Downsample(reference, 4));
  EXPECT_LT(mad, 4.0);
  // The metric is able to fail: the same render with the first panel
  // shifted by 8 pixels is far off.
  Image shifted(image.width, image.height);
  Blit(image, 8, 0, shifted);
  EXPECT_GT(
      MeanAbsoluteDifference(Downsample(shifted, 4), Downsample(reference, 4)),
      mad + 1.0);
}

}  // namespace
}  // namespace finwing::render
