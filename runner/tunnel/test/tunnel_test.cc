// The wind tunnel: trends of Sec. 5.2 on the bundled ornithopter,
// the linear model (5.1) fits, trim, the medium's run-time velocity, and
// resume.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "assets/output_file.h"
#include "models/generator/ornithopter_generator.h"
#include "plugins/config/config.h"
#include "plugins/host/simulation.h"
#include "runner/tunnel/linear_model.h"
#include "runner/tunnel/trim.h"
#include "runner/tunnel/tunnel_model.h"
#include "runner/tunnel/tunnel_run.h"
#include "runner/tunnel/tunnel_sweep.h"

namespace finwing::tunnel {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const std::string kModel = std::string(FINWING_MODELS_DIR) + "/ornithopter.xml";

std::filesystem::path TempDir(const std::string& name) {
  auto dir =
      std::filesystem::temp_directory_path() / ("finwing_tunnel_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(TunnelTrends, LiftGrowsAndDragFallsWithReducedFrequencyAt10Deg) {
  // Sec. 5.2: flapping is a lift enhancement and makes thrust, at every Re.
  TunnelModel model(kModel);
  const std::vector<double> res = {6600, 13000, 21000};
  std::vector<TestPoint> points;
  for (double re : res) {
    std::vector<TunnelResult> by_f;
    for (double f : {0.0, 7.0, 12.0, 15.0}) {
      by_f.push_back(RunTunnelPoint(model, 10 * kDeg, re, f, {}));
      points.push_back({10, re, by_f.back().k, by_f.back().cl, by_f.back().cd});
    }
    for (size_t i = 1; i < by_f.size(); ++i) {
      EXPECT_LT(by_f[i].cd, by_f[i - 1].cd) << "Re " << re << " step " << i;
      // Among flapping frequencies the lift rises; from rest to the
      // slowest flapping it may dip where k is small (the stroke's dihedral
      // costs lift before the flapping speed adds it): (5.1)'s slope below.
      if (i >= 2) EXPECT_GT(by_f[i].cl, by_f[i - 1].cl) << "Re " << re;
    }
  }
  for (const Fit51& f : FitModel51(points)) {
    EXPECT_GT(f.cl.slope, 0) << "C_L,k at Re " << f.re;
    EXPECT_LT(f.cd.slope, 0) << "C_D,k at Re " << f.re;
  }
}

TEST(LinearModel, ExactLineHasZeroIntervalsAndNoisyLineCoversTruth) {
  const std::vector<double> k = {0, 0.5, 1.0, 1.5};
  std::vector<double> y;
  for (double x : k) y.push_back(0.8 * x + 0.3);
  const auto exact = FitWithIntervals(k, y);
  EXPECT_NEAR(exact.slope, 0.8, 1e-14);
  EXPECT_NEAR(exact.intercept, 0.3, 1e-14);
  EXPECT_NEAR(exact.slope_3sigma, 0, 1e-12);
  const std::vector<double> noise = {0.02, -0.03, 0.01, 0.005};
  for (size_t i = 0; i < y.size(); ++i) y[i] += noise[i];
  const auto noisy = FitWithIntervals(k, y);
  EXPECT_GT(noisy.slope_3sigma, 0);
  EXPECT_LT(std::fabs(noisy.slope - 0.8), noisy.slope_3sigma);
  EXPECT_LT(std::fabs(noisy.intercept - 0.3), noisy.intercept_3sigma);
  // Two points: a line but no interval.
  const auto two = FitWithIntervals({0, 1}, {1, 2});
  EXPECT_NEAR(two.slope, 1, 1e-15);
  EXPECT_TRUE(std::isnan(two.slope_3sigma));
}

// Fits whose trim is known: C_D = a_D k + b_D(alpha) with b_D rising with
// alpha and C_L = 2 k + alpha/10.
std::vector<Fit51> SyntheticFits(double re) {
  std::vector<Fit51> fits;
  for (double alpha : {0.0, 10.0, 20.0}) {
    Fit51 f;
    f.alpha_deg = alpha;
    f.re = re;
    f.k_min = 0;
    f.k_max = 1;
    f.cl = {4, 2.0, alpha / 10, 0, 0, 1};
    f.cd = {4, -1.0, 0.2 + alpha / 50, 0, 0, 1};
    fits.push_back(f);
  }
  return fits;
}

TEST(Trim, FindsTheLevelFlightOfKnownCoefficients) {
  TrimQuery q;
  q.density = 1.2;
  q.area = 0.02;
  q.chord = 0.05;
  q.viscosity = 1.5e-5;
  q.speed = 3.0;
  const double re = q.speed * q.chord / q.viscosity;
  // k* = 0.2 + alpha/50; C_L* = 2 k* + alpha/10 = 0.4 + 0.14 alpha.
  // Ask for C_L = 1.8: alpha = 10 deg, k = 0.4.
  q.weight = 1.8 * 0.5 * q.density * q.speed * q.speed * q.area;
  const TrimAnswer a = SolveTrim(SyntheticFits(re), q);
  ASSERT_EQ(a.solutions.size(), 1u) << a.reason;
  EXPECT_NEAR(a.solutions[0].alpha_deg, 10, 1e-9);
  EXPECT_NEAR(a.solutions[0].k, 0.4, 1e-9);
  EXPECT_NEAR(a.solutions[0].freq_hz, 0.4 * 3.0 / (std::numbers::pi * 0.05),
              1e-9);
  // Too heavy for the tested range: a statement, no answer.
  q.weight *= 10;
  const TrimAnswer heavy = SolveTrim(SyntheticFits(re), q);
  EXPECT_TRUE(heavy.solutions.empty());
  EXPECT_NE(heavy.reason.find("at most"), std::string::npos) << heavy.reason;
  // Outside the tested Reynolds numbers.
  q.speed = 30;
  EXPECT_NE(SolveTrim(SyntheticFits(re), q).reason.find("outside"),
            std::string::npos);
}

// The tunnel sets U on one compiled model: a run at a velocity set at run
// time is, bit for bit, the run of the model compiled with that velocity,
// and mj_resetData puts the model's velocity back.
TEST(MediumVelocity, SetAtRunTimeIsTheCompiledVelocity) {
  std::string xml = assets::ReadFile(kModel);
  const std::string model_velocity = "key=\"velocity\" value=\"3,0,0\"";
  ASSERT_NE(xml.find(model_velocity), std::string::npos);
  const auto set = Simulation::Load(kModel);
  xml.replace(xml.find(model_velocity), model_velocity.size(),
              "key=\"velocity\" value=\"4.25,0,-0.5\"");
  const auto compiled = Simulation::FromXml(xml, "4.25 m/s");
  MediumPlugin& medium = set->plugins().medium_plugin("test");
  EXPECT_EQ(medium.velocity(), Eigen::Vector3d(3, 0, 0));
  medium.SetVelocity(Eigen::Vector3d(4.25, 0, -0.5));
  EXPECT_EQ(set->plugins().medium_velocity(), Eigen::Vector3d(4.25, 0, -0.5));
  for (int i = 0; i < 300; ++i) {
    set->Step();
    compiled->Step();
  }
  const mjModel* m = set->model();
  for (int i = 0; i < m->nq; ++i) {
    EXPECT_EQ(set->data()->qpos[i], compiled->data()->qpos[i]) << i;
  }
  for (int i = 0; i < m->nsensordata; ++i) {
    EXPECT_EQ(set->data()->sensordata[i], compiled->data()->sensordata[i]);
  }
  // Simulation::Reset keeps the velocity a run set; mj_resetData does not.
  set->Reset();
  EXPECT_EQ(medium.velocity(), Eigen::Vector3d(4.25, 0, -0.5));
  mj_resetData(m, set->data());
  EXPECT_EQ(medium.velocity(), Eigen::Vector3d(3, 0, 0));
  try {
    medium.SetVelocity(Eigen::Vector3d(std::nan(""), 0, 0));
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              kModel +
                  ": finwing.medium instance 'medium': key 'velocity': "
                  "expected finite numbers [m/s], got nan,0,0");
  }
}

TEST(TunnelSweep, ResumesAndRewritesTheSameTable) {
  ornithopter::OrnithopterDesign d;
  d.rigid = true;
  d.elements = 4;
  const auto dir = TempDir("resume");
  std::filesystem::create_directories(dir);
  const std::string model = (dir / "rigid.xml").string();
  assets::WriteFileAtomically(model, ornithopter::OrnithopterMjcf(d));
  TunnelOptions o;
  o.model = model;
  o.alpha_deg = "0,20";
  o.re = "13000";
  o.freq_hz = "0,10";
  o.out = (dir / "run").string();
  o.threads = 2;
  o.progress = false;
  o.settings.settle_periods = 1;
  o.settings.periods = 2;
  const TunnelReport first = RunTunnel(o);
  EXPECT_EQ(first.run.evaluated, 4u);
  EXPECT_EQ(first.ok, 4u);
  const std::string table = assets::ReadFile(o.out + "/tunnel.csv");
  o.threads = 1;
  const TunnelReport second = RunTunnel(o);
  EXPECT_EQ(second.run.evaluated, 0u);
  EXPECT_EQ(second.run.resumed, 4u);
  EXPECT_EQ(assets::ReadFile(o.out + "/tunnel.csv"), table);
  EXPECT_NE(table.find("alpha_deg,re,u,freq_hz,k,CL,CD,CL_spread,CD_spread"),
            std::string::npos);
}

TEST(TunnelSweep, BadAxesNameTheOptionBeforeWritingAnything) {
  TunnelOptions o;
  o.model = kModel;
  o.out = TempDir("bad").string();
  auto message = [&o]() {
    try {
      RunTunnel(o);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  o.re = "0,13000";
  EXPECT_NE(message().find("tunnel: key 're'"), std::string::npos);
  o.re = "13000";
  o.alpha_deg = "0:70:8";
  EXPECT_NE(message().find("outside the sting's range"), std::string::npos);
  o.alpha_deg = "10";
  o.freq_hz = "0,-7";
  EXPECT_NE(message().find("tunnel: key 'freq_hz'"), std::string::npos);
  o.freq_hz = "7";
  o.settings.periods = 0;
  EXPECT_NE(message().find("tunnel: key 'periods': expected a whole number in "
                           "[1, 1000], got 0"),
            std::string::npos);
  o.settings.periods = 3;
  o.threads = -1;
  EXPECT_NE(message().find("tunnel: key 'threads'"), std::string::npos);
  o.threads = 0;
  o.settings.hold_period = std::nan("");
  EXPECT_NE(message().find("tunnel: key 'hold_period': expected a number in "
                           "(0, inf) s, got 'nan'"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(o.out));
}

}  // namespace
}  // namespace finwing::tunnel
