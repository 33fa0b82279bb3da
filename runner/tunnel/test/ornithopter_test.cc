// The ornithopter model: planform, balance, and the tunnel's
// cycle-averaged coefficients against an independent blade-element
// quadrature of the rigid wing (its own kinematics of the flapping wing, no
// MuJoCo, no foil plugin; only the section coefficients c_l(a), c_d(a) of the
// chosen law are shared).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "assets/output_file.h"
#include "models/generator/ornithopter_generator.h"
#include "plugins/balance/balance_plugin.h"
#include "plugins/foil/foil_plugin.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "plugins/laws/foil_laws.h"
#include "runner/tunnel/tunnel_model.h"
#include "runner/tunnel/tunnel_run.h"

namespace finwing::ornithopter {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// Cycle-averaged C_L, C_D of the two rigid wings by strip theory, with the
// flapping angle Gamma(t) = mean - amp cos(2 pi f t) about the fuselage x axis
// (both wings up for Gamma > 0), for the fuselage at alpha in the stream U.
struct Coefficients {
  double cl = 0, cd = 0;
};
Coefficients Quadrature(const OrnithopterDesign& d, laws::ForceLaw law,
                        double alpha, double freq_hz, int samples) {
  const Planform p = d.planform();
  const auto strips = BladeElements(p, d.elements);
  laws::FoilSection section;
  section.law = law;
  section.cl = d.cl;
  section.cd = d.cd;
  section.cd0 = d.cd0;
  const double u = d.speed();
  const double mean = 0.5 * (d.flap_up_deg - d.flap_down_deg) * kDeg;
  const double amp = 0.5 * (d.flap_up_deg + d.flap_down_deg) * kDeg;
  const double omega = 2 * kPi * freq_hz;
  // Body frame: x to the nose, y to the left wing, z up. The stream comes
  // from ahead and below at alpha; lift is normal to it, drag along it.
  const Eigen::Vector3d v_inf(-u * std::cos(alpha), 0, u * std::sin(alpha));
  const Eigen::Vector3d up(std::sin(alpha), 0, std::cos(alpha));
  const Eigen::Vector3d downstream = v_inf / u;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int n = 0; n < samples; ++n) {
    // Held wings (f = 0) rest at the path's time-mean.
    const double t = n / (samples * std::max(freq_hz, 1.0));
    const double g = freq_hz > 0 ? mean - amp * std::cos(omega * t) : mean;
    const double g_dot = amp * omega * std::sin(omega * t);
    for (double s : {1.0, -1.0}) {  // left, right
      const Eigen::Vector3d span(0, s * std::cos(g), std::sin(g));
      // Upper-surface normal: the direction the strip moves for dGamma > 0.
      const Eigen::Vector3d normal(0, -s * std::sin(g), std::cos(g));
      const Eigen::Vector3d chord(1, 0, 0);
      for (const BladeElement& e : strips) {
        // The strip's points move with r dGamma/dt along its normal.
        const Eigen::Vector3d v_rel = v_inf - e.mid() * g_dot * normal;
        const Eigen::Vector3d v = v_rel - v_rel.dot(span) * span;
        // The laws' convention (plugins/laws/foil_laws.h): alpha from the
        // chord axis to where the flow comes from, signed about the span
        // axis; lift along span x flow.
        const double speed = v.norm();
        const Eigen::Vector3d from = -v / speed;
        const double a =
            std::atan2(chord.cross(from).dot(span), chord.dot(from));
        const auto c = laws::Coefficients(section, a);
        const Eigen::Vector3d flow = v / speed;
        const Eigen::Vector3d lift_dir = span.cross(flow);
        const double q = 0.5 * d.density * speed * speed;
        total += q * e.area() * (c.cl * lift_dir + c.cd * flow);
      }
    }
  }
  total /= samples;
  const double qs = 0.5 * d.density * u * u * p.Area();
  return {total.dot(up) / qs, total.dot(downstream) / qs};
}

// Writes the model of `d` to a file for the tunnel.
std::string WriteModel(const OrnithopterDesign& d, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "finwing_orn";
  std::filesystem::create_directories(dir);
  std::string path = (dir / name).string();
  assets::WriteFileAtomically(path, OrnithopterMjcf(d));
  return path;
}

OrnithopterDesign RigidNoTail(const std::string& law) {
  OrnithopterDesign d;
  d.rigid = true;
  d.tail = false;
  d.law = law;
  d.timestep = 5e-4;
  return d;
}

laws::ForceLaw LawOf(const std::string& law) {
  return law == "allen"        ? laws::ForceLaw::kAllen
         : law == "flat_plate" ? laws::ForceLaw::kFlatPlate
                               : laws::ForceLaw::kDickinson;
}

TEST(Planform, Table51SpanAndMeanAerodynamicChord) {
  const OrnithopterDesign d;
  const Planform p = d.planform();
  EXPECT_NEAR(p.span, 0.334, 1e-15);
  EXPECT_NEAR(p.MeanAerodynamicChord(), 0.065, 1e-12);
  double area = 0;
  for (const auto& e : BladeElements(p, d.elements)) area += 2 * e.area();
  EXPECT_NEAR(area, p.Area(), 1e-15);
  // A rectangle: MAC = chord, S = b c.
  const Planform r = ScaledToMac(0.3, {0, 1}, {1, 1}, 0.05);
  EXPECT_NEAR(r.chords[0], 0.05, 1e-15);
  EXPECT_NEAR(r.Area(), 0.015, 1e-15);
}

TEST(Balance, ReadsTheWholeAerodynamicLoadAtRest) {
  // Held wings, steady flow: no accelerations, so the balance must read the
  // sum of every foil's force (wings through their hinges, tail directly).
  OrnithopterDesign d;
  d.rigid = true;
  auto sim = Simulation::FromXml(OrnithopterMjcf(d), "balance test");
  auto* servo = sim->plugins().All<GaitServoPlugin>()[0];
  servo->SetGait({{"amp_deg", "0"}}, "test");
  servo->SetStateOnPath(sim->model(), sim->data());
  sim->Forward(true);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto* f : sim->plugins().All<FoilPlugin>()) {
    sum += f->state().lift + f->state().drag;
  }
  const auto* balance = sim->plugins().All<BalancePlugin>()[0];
  const Eigen::Vector3d load = balance->LoadForce(sim->data());
  EXPECT_GT(sum.z(), 0.01);  // lift up at alpha = 10 deg
  EXPECT_GT(sum.x(), 0.0);   // drag downstream
  EXPECT_NEAR((load - sum).norm(), 0, 1e-9 * sum.norm());
}

TEST(Tunnel, RigidFlappingWingMatchesBladeElementQuadrature) {
  for (const std::string law : {"dickinson", "flat_plate", "allen"}) {
    const OrnithopterDesign d = RigidNoTail(law);
    tunnel::TunnelModel model(WriteModel(d, "rigid_" + law + ".xml"));
    for (const auto& [alpha_deg, f] :
         {std::pair{10.0, 12.0}, {30.0, 7.0}, {0.0, 15.0}}) {
      const auto sim = tunnel::RunTunnelPoint(model, alpha_deg * kDeg, d.re, f,
                                              tunnel::TunnelSettings{});
      const auto ref = Quadrature(d, LawOf(law), alpha_deg * kDeg, f, 4000);
      const double scale = std::max(std::fabs(ref.cl), 0.1);
      EXPECT_NEAR(sim.cl, ref.cl, 0.01 * scale)
          << law << " alpha " << alpha_deg << " f " << f;
      EXPECT_NEAR(sim.cd, ref.cd, 0.01 * std::max(std::fabs(ref.cd), 0.1))
          << law << " alpha " << alpha_deg << " f " << f;
      std::cout << law << " alpha " << alpha_deg << " f " << f << ": C_L "
                << sim.cl << " vs " << ref.cl << ", C_D " << sim.cd << " vs "
                << ref.cd << "\n";
    }
  }
}

TEST(Tunnel, HeldRigidWingIsTheLawIntegratedOverThePlanform) {
  for (const std::string law : {"dickinson", "flat_plate"}) {
    const OrnithopterDesign d = RigidNoTail(law);
    tunnel::TunnelModel model(WriteModel(d, "held_" + law + ".xml"));
    for (int k = 0; k <= 5; ++k) {
      const double alpha_deg = 10.0 * k;
      const auto sim = tunnel::RunTunnelPoint(model, alpha_deg * kDeg, d.re,
                                              0.0, tunnel::TunnelSettings{});
      const auto ref = Quadrature(d, LawOf(law), alpha_deg * kDeg, 0.0, 1);
      EXPECT_NEAR(sim.cl, ref.cl, 1e-6) << law << " " << alpha_deg;
      EXPECT_NEAR(sim.cd, ref.cd, 1e-6) << law << " " << alpha_deg;
      EXPECT_NEAR(sim.cl_spread, 0, 1e-9);
    }
  }
}

TEST(Twist, LiftTwistsTheWingNoseDown) {
  // The lift acts at the quarter chord behind the spar: the flexible
  // trailing edge rises (washout), lowering the local angle of attack.
  OrnithopterDesign d;
  tunnel::TunnelModel model(WriteModel(d, "flexible.xml"));
  const auto r = tunnel::RunTunnelPoint(model, 20 * kDeg, 21000, 0.0,
                                        tunnel::TunnelSettings{});
  EXPECT_LT(r.twist_mean_deg, -0.1);
  OrnithopterDesign rigid = d;
  rigid.rigid = true;
  tunnel::TunnelModel stiff(WriteModel(rigid, "rigid_tail.xml"));
  const auto s = tunnel::RunTunnelPoint(stiff, 20 * kDeg, 21000, 0.0,
                                        tunnel::TunnelSettings{});
  EXPECT_LT(r.cl, s.cl);
}

TEST(Tail, SitsInTheWingsDownwash) {
  OrnithopterDesign d;
  d.rigid = true;
  auto sim = Simulation::FromXml(OrnithopterMjcf(d), "tail test");
  auto* servo = sim->plugins().All<GaitServoPlugin>()[0];
  servo->SetGait({{"amp_deg", "0"}}, "test");
  sim->Forward(true);
  const auto* tail = sim->plugins().Find<FoilPlugin>("tail1");
  ASSERT_NE(tail, nullptr);
  // Lifting wings push the flow down at the tail (world z up).
  EXPECT_LT(tail->state().downwash_qc.z(), 0.0);
  // The wing elements do not feel each other (receivers = the tail).
  EXPECT_EQ(sim->plugins().Find<FoilPlugin>("wl3")->state().downwash_qc.norm(),
            0.0);
}

}  // namespace
}  // namespace finwing::ornithopter
