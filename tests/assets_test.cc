// Meshes: assimp round trips keep vertex count, bounds and area; measuring
// a rectangular plate gives its chord, span and area exactly; generated
// foils and bodies are closed, outward and loadable by MuJoCo; empty
// and non-manifold files are clear errors.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "assets/generate.h"
#include "assets/measure.h"
#include "assets/mesh_io.h"
#include "tests/temp_dir.h"

namespace finwing::assets {
namespace {

class Assets : public test::TempDirTest {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
};

// Every directed edge once and its reverse once: closed and consistently
// wound.
bool ClosedAndConsistent(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1 || directed.count({e.second, e.first}) != 1) return false;
  }
  return true;
}

void ExpectSameGeometry(const Mesh& a, const Mesh& b, double tol) {
  EXPECT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(a.faces.size(), b.faces.size());
  const Box ba = Bounds(a), bb = Bounds(b);
  EXPECT_LT((ba.lo - bb.lo).norm(), tol);
  EXPECT_LT((ba.hi - bb.hi).norm(), tol);
  EXPECT_NEAR(SurfaceArea(a), SurfaceArea(b), tol * SurfaceArea(a));
}

TEST_F(Assets, RoundTripKeepsVerticesBoundsAndArea) {
  FoilOptions options;
  options.naca = "2412";
  options.taper = 0.6;
  options.sweep_deg = 15;
  options.span_stations = 5;
  const Mesh foil = FoilMesh(0.12, 0.3, options);
  for (const char* ext : {".obj", ".stl", ".ply", ".glb", ".dae"}) {
    const std::string path = dir_ + "/foil" + ext;
    WriteMesh(foil, path);
    const Mesh back = ReadMesh(path);
    SCOPED_TRACE(ext);
    ExpectSameGeometry(foil, back, 1e-6);
    EXPECT_TRUE(ClosedAndConsistent(back));
  }
  // --scale converts units: a file in millimetres.
  WriteMesh(foil, dir_ + "/mm.obj");
  const Mesh mm = ReadMesh(dir_ + "/mm.obj", 1000.0);
  EXPECT_NEAR(SurfaceArea(mm), 1e6 * SurfaceArea(foil),
              1e-6 * 1e6 * SurfaceArea(foil));
}

TEST_F(Assets, RectangularPlateMeasuresExactly) {
  // A flat plate, chord 0.375 m along x (leading edge at x = 0.125), span
  // 0.75 m along z, as two triangles; written by hand, not by WriteMesh.
  // assimp reads in single precision: binary fractions make "exactly" exact.
  const std::string path = Write("plate.obj",
                                 "v 0.125 0 -0.375\n"
                                 "v -0.25 0 -0.375\n"
                                 "v -0.25 0 0.375\n"
                                 "v 0.125 0 0.375\n"
                                 "f 1 2 3\n"
                                 "f 1 3 4\n");
  const FoilGeometry g = MeasureFoil(ReadMesh(path), {}, path);
  EXPECT_DOUBLE_EQ(g.area, 0.375 * 0.75);
  EXPECT_DOUBLE_EQ(g.span, 0.75);
  EXPECT_DOUBLE_EQ(g.mean_chord, 0.375);
  EXPECT_DOUBLE_EQ(g.mac, 0.375);
  EXPECT_DOUBLE_EQ(g.max_chord, 0.375);
  EXPECT_FALSE(g.closed);
  EXPECT_DOUBLE_EQ(g.thickness, 0.0);
  // Quarter chord a quarter of the chord behind the leading edge.
  EXPECT_DOUBLE_EQ(g.quarter_chord.x(), 0.125 - 0.375 / 4);
  EXPECT_NEAR(g.quarter_chord.z(), 0.0, 1e-12);
  ASSERT_GE(g.quarter_chord_line.size(), 2u);
  EXPECT_DOUBLE_EQ(g.quarter_chord_line.front().x(), 0.03125);
  EXPECT_LT(g.quarter_chord_line.front().z(), g.quarter_chord_line.back().z());
}

TEST_F(Assets, PlateOnOtherAxesNeedsTheAxesNamed) {
  // The same plate with the span along y and the thickness along z.
  const std::string path = Write("plate_y.obj",
                                 "v 0.125 -0.375 0\nv -0.25 -0.375 0\n"
                                 "v -0.25 0.375 0\nv 0.125 0.375 0\n"
                                 "f 1 2 3\nf 1 3 4\n");
  MeasureOptions axes;
  axes.span_axis = 1;
  const FoilGeometry g = MeasureFoil(ReadMesh(path), axes, path);
  EXPECT_DOUBLE_EQ(g.area, 0.375 * 0.75);
  EXPECT_DOUBLE_EQ(g.span, 0.75);
  // With the default axes the plate has no area in the x-z plane.
  EXPECT_THROW(MeasureFoil(ReadMesh(path), {}, path), MeshError);
}

TEST_F(Assets, GeneratedFoilMeasuresAsAsked) {
  const Mesh foil = FoilMesh(0.1, 0.2);
  EXPECT_TRUE(ClosedAndConsistent(foil));
  EXPECT_GT(SignedVolume(foil), 0);
  const FoilGeometry g = MeasureFoil(foil, {}, "foil");
  EXPECT_TRUE(g.closed);
  EXPECT_NEAR(g.span, 0.2, 1e-12);
  EXPECT_NEAR(g.mean_chord, 0.1, 1e-9);
  EXPECT_NEAR(g.area, 0.02, 1e-9);
  EXPECT_NEAR(g.thickness_ratio, 0.12, 1e-3);
  EXPECT_NEAR(g.quarter_chord.x(), -0.025, 1e-9);
  // The cross-section of a NACA 00xx has an area of about 0.685 t c^2.
  EXPECT_NEAR(SignedVolume(foil) / (0.2 * 0.12 * 0.01), 0.685, 0.01);
  // A tapered wing: area (1 + taper) / 2 of the root chord times span.
  FoilOptions tapered;
  tapered.taper = 0.5;
  const FoilGeometry t = MeasureFoil(FoilMesh(0.2, 1.0, tapered), {}, "t");
  EXPECT_NEAR(t.area, 0.75 * 0.2, 1e-9);
  EXPECT_NEAR(t.mac, 2.0 / 3.0 * 0.2 * (1 + 0.5 + 0.25) / 1.5, 1e-4);
}

TEST_F(Assets, FishBodyIsClosedAndAsWideAsAsked) {
  const Mesh body = FishBodyMesh(1.0, 0.15);
  EXPECT_TRUE(ClosedAndConsistent(body));
  EXPECT_GT(SignedVolume(body), 0);
  const Box box = Bounds(body);
  EXPECT_NEAR(box.hi.x(), 0.0, 1e-12);   // nose
  EXPECT_NEAR(box.lo.x(), -1.0, 1e-12);  // tail
  EXPECT_NEAR(box.hi.y() - box.lo.y(), 0.15, 2e-3);
  EXPECT_NEAR(box.hi.z() - box.lo.z(), 1.5 * 0.15, 3e-3);
  EXPECT_THROW(FishBodyMesh(1.0, 0.0), MeshError);
}

TEST_F(Assets, MujocoLoadsTheWrittenMeshes) {
  WriteMesh(FoilMesh(0.1, 0.2), dir_ + "/fin.stl");
  WriteMesh(FishBodyMesh(0.8, 0.15), dir_ + "/body.obj");
  const std::string xml = Write("fish.xml", R"(<mujoco>
  <asset>
    <mesh name="fin" file="fin.stl"/>
    <mesh name="body" file="body.obj"/>
  </asset>
  <worldbody>
    <body><geom type="mesh" mesh="body"/><geom type="mesh" mesh="fin"/></body>
  </worldbody>
</mujoco>)");
  char error[1000] = "";
  mjModel* m = mj_loadXML(xml.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nmesh, 2);
  // MuJoCo computed positive volumes (outward faces): positive masses.
  EXPECT_GT(m->body_mass[1], 0);
  mj_deleteModel(m);
}

TEST_F(Assets, EmptyAndNonManifoldFilesAreClearErrors) {
  const std::string empty = Write("empty.obj", "");
  try {
    ReadMesh(empty);
    FAIL() << "no error";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(empty), std::string::npos);
  }
  const std::string lines = Write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  EXPECT_THROW(ReadMesh(lines), MeshError);
  // Three triangles on one edge (a "book" of three pages).
  const std::string book = Write("book.obj",
                                 "v 0 0 0\nv 0 0 1\nv 1 0 0\nv 0 1 0\n"
                                 "v -1 0 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n");
  try {
    ReadMesh(book);
    FAIL() << "no error";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("not a manifold"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ReadMesh(dir_ + "/missing.stl"), MeshError);
  EXPECT_THROW(WriteMesh(FoilMesh(0.1, 0.1), dir_ + "/fin.xyz"), MeshError);
  EXPECT_THROW(WriteMesh(FoilMesh(0.1, 0.1), dir_ + "/no/such/dir/fin.obj"),
               std::runtime_error);
  EXPECT_THROW(ParseNaca4("12"), MeshError);
  // Nothing but the inputs this test wrote is left in the folder.
  EXPECT_EQ(Files(), 3);
}

}  // namespace
}  // namespace finwing::assets
