// Inputs the fuzzers (tests/fuzz) found to break a promise, kept as unit tests
// in the ordinary build. ctest runs each test in a fresh process, so a test
// can be the first use of MuJoCo in its process, as the input was.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>

#include "assets/measure.h"
#include "models/generator/fish_generator.h"
#include "models/generator/morphology.h"
#include "plugins/gait/gait.h"
#include "plugins/host/simulation.h"

namespace finwing {
namespace {

// fuzz_model_xml, first input: empty text made mj_makeEmptyFileVFS call
// MuJoCo's default error handler, which exits the process, because the
// handlers were installed only later, by the load itself.
TEST(FuzzFindings, EmptyModelTextIsAConfigErrorNotAnExit) {
  try {
    Simulation::FromXml("", "empty.xml");
    FAIL() << "accepted an empty model";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "empty.xml: the model text is empty");
  }
}

// fuzz_gait: a Fourier gait with cosine harmonics only printed
// "fourier_sin=" in its canonical text (what `finwing run` prints and
// records), which does not read back ("got none").
TEST(FuzzFindings, FourierGaitWithOneKindOfHarmonicReadsBack) {
  const gait::GaitLayout layout{{true, true}, false};
  for (const std::string harmonics :
       {"fourier_cos=1,0,0.3", "fourier_sin=0.5"}) {
    Config config("fuzz",
                  "shape=fourier omega_hz=1 amp_deg=10,20 " + harmonics);
    const std::string text = gait::ParseGait(config, layout).ToString(layout);
    Config again("canonical", text);
    EXPECT_EQ(gait::ParseGait(again, layout).ToString(layout), text);
  }
}

// fuzz_morphology: l0 = 1e-8 m was accepted, then MuJoCo refused the model
// (mass and inertia under mjMINVAL). Lengths, masses and inertias have the
// lower bounds of a physical fish, and a fish at those bounds loads.
TEST(FuzzFindings, MorphologyBelowPhysicalBoundsIsRefusedByFinwing) {
  const fish::Morphology text = *fish::Preset("text");
  const auto error = [&](const std::map<std::string, std::string>& set) {
    try {
      fish::WithOverrides(text, set, "fuzz");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"l0", "1e-8"}}),
            "fuzz: key 'l0': expected a number in [0.001, inf) m, got 1e-8");
  EXPECT_EQ(error({{"mass_fin", "1e-9"}}),
            "fuzz: key 'mass_fin': expected numbers in [1e-06, inf) kg, got "
            "'1e-9'");
  EXPECT_EQ(error({{"inertia_body", "1e-20"}}),
            "fuzz: key 'inertia_body': expected a number in [1e-12, inf) kg "
            "m^2, got 1e-20");
  EXPECT_EQ(error({{"beta_f", "0.0003"}}),
            "fuzz: key 'beta_f': fin 1 (l0 beta_1 beta_f,1) would be 6e-05 m "
            "long; every link must be at least 0.001 m");
  const fish::Morphology smallest =
      fish::WithOverrides(text,
                          {{"l0", "0.004"},
                           {"beta_b", "0.5"},
                           {"beta", "0.5"},
                           {"beta_f", "0.5"},
                           {"mass_body", "1e-6"},
                           {"mass_peduncle", "1e-6"},
                           {"mass_fin", "1e-6"}},
                          "fuzz");
  EXPECT_NO_THROW(Simulation::FromXml(
      fish::FishMjcf(smallest, fish::FishModelOptions()), "smallest.xml"));
}

// fuzz_mesh: an OBJ vertex at 1e39 (past float range, read as inf) off the
// triangles' plane gave an infinite thickness, against MeasureFoil's promise
// of finite geometry.
TEST(FuzzFindings, MeshWithAnInfiniteVertexIsRefused) {
  assets::Mesh mesh;
  mesh.vertices = {{0, 0, -1},
                   {1, 0, 1},
                   {0, 0, 1},
                   {0, std::numeric_limits<double>::infinity(), 0}};
  mesh.faces = {{0, 1, 2}, {0, 1, 3}};
  try {
    assets::MeasureFoil(mesh, {}, "fin.obj");
    FAIL() << "measured a mesh with an infinite vertex";
  } catch (const assets::MeshError& e) {
    EXPECT_EQ(std::string(e.what()),
              "fin.obj: vertex 3 of 4 is at (0, inf, 0); every coordinate "
              "must be a finite number");
  }
}

}  // namespace
}  // namespace finwing
