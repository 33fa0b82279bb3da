// The heaving and pitching foil of Table 3.2 / (3.22) (Sec. 3.2.3.5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plugins/laws/foil_laws.h"
#include "runner/run/gait_run.h"

namespace finwing {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPitch = 30 * kPi / 180;

// Independent quadrature of (3.15)-(3.16) over one period of (3.22): the net
// impulse in x, with the foil's chord axis b1 = (cos theta, sin theta).
double QuadratureImpulseX(double a_y, double phi_theta) {
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    const double th = kPitch * std::cos(t + phi_theta);
    const Eigen::Vector3d b1(std::cos(th), std::sin(th), 0);
    const Eigen::Vector3d v_rel(-3, a_y * std::sin(t), 0);  // v_inf - v_qc
    const Eigen::Vector3d f = laws::AllenLift(1, 1, 1.5, v_rel, b1) +
                              laws::AllenDrag(1, 1, 0.5, 0.5, v_rel, b1);
    sum += f.x();
  }
  return sum * 2 * kPi / n;
}

run::RunSummary RunFoil(double a_y, double phi_theta_deg) {
  auto sim = Simulation::Load(std::string(FINWING_MODELS_DIR) +
                              "/foil_heave_pitch.xml");
  run::RunSettings s;
  // (3.22) a cos(t + phi) is the servo's mean - A cos(t + phi + 180 deg).
  s.gait = {{"amp", "0," + std::to_string(a_y) + ",0.5235987755982988"},
            {"phase_deg", "270,180," + std::to_string(phi_theta_deg + 180)}};
  s.duration = 4 * 2 * kPi + 1e-3;
  s.average_from = 0;
  s.record = false;
  run::GaitRun run(*sim, s);
  return run.Run();
}

TEST(FoilHeavePitch, NoNetSideForceOverEachPeriod) {
  for (int phi = -180; phi < 180; phi += 45) {
    const auto r = RunFoil(1.5, phi);
    ASSERT_EQ(r.period_impulses.size(), 4u);
    for (const auto& p : r.period_impulses) {
      EXPECT_LT(std::fabs(p.y()), 1e-5) << "phi_theta " << phi;
    }
  }
}

TEST(FoilHeavePitch, NetForceMatchesIndependentQuadrature) {
  for (double a_y : {1.5, 2.5}) {
    for (int phi : {-90, 0, 90}) {
      const auto r = RunFoil(a_y, phi);
      const double expected = QuadratureImpulseX(a_y, phi * kPi / 180);
      for (const auto& p : r.period_impulses) {
        EXPECT_NEAR(p.x(), expected, 1e-4 * std::fabs(expected))
            << "a_y " << a_y << " phi " << phi;
      }
    }
  }
}

TEST(FoilHeavePitch, SomePitchPhasesGiveThrustOthersDrag) {
  // With Table 3.2 as printed (a_y = 1.5) every phase gives net drag in the
  // quasi-steady model (docs/models.md); from a_y ~ 1.9 the best phases
  // give thrust (+x, against the stream (-3, 0)).
  int thrust = 0, drag = 0;
  for (int phi = -180; phi < 180; phi += 30) {
    const double fx = RunFoil(2.5, phi).period_impulses.back().x();
    (fx > 0 ? thrust : drag) += 1;
  }
  EXPECT_GT(thrust, 0);
  EXPECT_GT(drag, 0);
  double best = -1e9;
  for (int phi = -180; phi < 180; phi += 30) {
    best = std::max(best, RunFoil(1.5, phi).period_impulses.back().x());
  }
  EXPECT_LT(best, 0.0);
}

}  // namespace
}  // namespace finwing
