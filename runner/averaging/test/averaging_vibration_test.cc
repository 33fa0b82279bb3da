// The vibration controller (2.16) and the two-link mechanism on a cart of
// Sec. 2.5: with the least-amplitude square waves that satisfy (2.18) at the
// desired configuration, MuJoCo settles on a periodic orbit whose mean lies
// within a distance of q_d that shrinks at least like 1/omega (Theorem 1.8).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "plugins/host/simulation.h"
#include "plugins/vibration/vibration_plugin.h"
#include "runner/averaging/mujoco_system.h"
#include "runner/averaging/symmetric_product.h"
#include "runner/averaging/vibration_run.h"
#include "runner/averaging/waveform_optimizer.h"
#include "tests/test_models.h"

namespace finwing::averaging {
namespace {

std::string ModelPath(const std::string& file) {
  const char* dir = std::getenv("FINWING_MODELS");
  return std::string(dir ? dir : "models") + "/" + file;
}

// The two-link cart with the vibration instance "v" configured by `data`
// ("k=v ..."); its joints=a,b names the joints of the instance's plugin
// actuators (gear 2 on the cart), in that order.
std::string TwoLinkWith(const std::string& data) {
  std::string config, actuators;
  std::istringstream in(data);
  std::string token;
  while (in >> token) {
    if (token.rfind("joints=", 0) != 0) {
      config += " " + token;
      continue;
    }
    std::istringstream joints(token.substr(7));
    std::string joint;
    while (std::getline(joints, joint, ',')) {
      actuators += "<plugin joint=\"" + joint + "\"" +
                   (joint == "cart" ? " gear=\"2\"" : "") +
                   " plugin=\"finwing.vibration\" instance=\"v\"/>";
    }
  }
  std::string xml =
      "<mujoco><extension>" + test::Plugin("vibration", "v", config) +
      "</extension><worldbody><body name=\"cart\">"
      "<joint name=\"cart\" type=\"slide\" axis=\"1 0 0\"/>"
      "<geom size=\"0.1\" mass=\"1\"/><body name=\"link\">"
      "<joint name=\"link\" type=\"hinge\" axis=\"0 0 1\"/>"
      "<geom type=\"capsule\" fromto=\"0 0 0 1 0 0\" size=\"0.02\" "
      "mass=\"1\"/></body></body></worldbody><actuator>" +
      actuators + "</actuator></mujoco>";
  return xml;
}

TEST(VibrationPlugin, AppliesTheControlLaw) {
  auto sim = Simulation::FromXml(
      TwoLinkWith("joints=cart,link kp=5,10 kd=2,0 target=0.1,-0.3 bias=0,1 "
                  "omega=30 shape=sine b=2,3 phi=0,0.5"),
      "vib.xml");
  auto* v = sim->plugins().Find<VibrationPlugin>("v");
  ASSERT_NE(v, nullptr);
  mjData* d = sim->data();
  d->time = 0.37;
  d->qpos[0] = 0.4;
  d->qpos[1] = 0.2;
  d->qvel[0] = -0.6;
  d->qvel[1] = 1.1;
  sim->Forward();
  const double w = 30, s = w * 0.37;
  // u = bias - kp (q - target) - kd qd + omega B cos(Omega s + phi), Omega = 1.
  const double u0 = -5 * (0.4 - 0.1) - 2 * (-0.6) + w * 2 * std::cos(s);
  const double u1 = 1 - 10 * (0.2 + 0.3) + w * 3 * std::cos(s + 0.5);
  EXPECT_NEAR(d->actuator_force[0] * 2, u0, 1e-9);  // gear 2
  EXPECT_NEAR(d->actuator_force[1], u1, 1e-9);
  EXPECT_NEAR(d->qfrc_actuator[0], u0, 1e-9);
  v->set_vibration_enabled(false);
  sim->Forward();
  EXPECT_NEAR(d->actuator_force[0] * 2, -5 * 0.3 + 1.2, 1e-12);
  EXPECT_NEAR(d->actuator_force[1], 1 - 5.0, 1e-12);
}

TEST(VibrationPlugin, BadConfigurationNamesTheKey) {
  auto message = [](const std::string& data) {
    try {
      Simulation::FromXml(TwoLinkWith(data), "vib.xml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("joints=cart,link b=1,1").find("key 'omega'"),
            std::string::npos);
  EXPECT_NE(message("joints=cart,link omega=-3 b=1").find("(0, inf)"),
            std::string::npos);
  EXPECT_NE(message("joints=cart,nope omega=3 b=1").find("nope"),
            std::string::npos);
  EXPECT_NE(message("joints=cart,link omega=3 b=1 kp=-1").find("key 'kp'"),
            std::string::npos);
  EXPECT_NE(message("joints=cart,link omega=3 b=1 speed=2").find("speed"),
            std::string::npos);
}

struct Settled {
  double mean_distance = 0;  // |mean over the last 10 periods - q_d|
  double orbit = 0;          // max |q - q_d| over the last period
  bool aligned = false;
};

// The least-amplitude square waves of (2.18) at q_d, run at omega from q_d
// with the velocity that puts the averaged system (1.10) at rest:
// qd(0) = -sum_i kappa_i g_i(q_d).
Settled RunAt(double omega, double duration) {
  auto sim = Simulation::Load(ModelPath("two_link_cart.xml"));
  const MujocoSystem system(*sim, {"cart", "link1"});
  const Eigen::Vector3d qd(0, -M_PI / 9, 2 * M_PI / 9);
  const EquilibriumConditions e =
      EquilibriumConditionsAt(system, qd, Eigen::Vector3d::Zero());
  const OptimalWaveforms w = OptimizeWaveforms(
      e.conditions, *ParseFamily("square"), Cost::kAmplitude, {});
  EXPECT_LT(w.residual, 1e-8);
  const Eigen::MatrixXd jac =
      AveragedJacobian(system, w.shape.mu, qd, Eigen::Vector3d::Zero());
  EXPECT_LT(
      Eigen::EigenSolver<Eigen::MatrixXd>(jac).eigenvalues().real().maxCoeff(),
      -0.1)
      << "the averaged equilibrium is not hyperbolically stable";
  VibrationRunSettings s;
  s.omega = omega;
  s.duration = duration;
  s.max_step = 2e-4;
  s.q0 = qd;
  s.qd0 = -InputVectorFields(system, qd) * w.shape.kappa;
  auto* plugin = sim->plugins().All<VibrationPlugin>()[0];
  const VibrationRun run = RunVibration(*sim, *plugin, w.inputs, s);
  Settled out;
  out.aligned = run.aligned;
  out.mean_distance = (MeanOfLastPeriods(run.record, 10) - qd).norm();
  for (size_t k = 0; k < run.record.t.size(); ++k) {
    if (run.record.t[k] >= duration - run.period - 1e-9) {
      out.orbit = std::max(out.orbit, (run.record.q[k] - qd).norm());
    }
  }
  return out;
}

TEST(TwoLinkCart, SettlesWithinADistanceShrinkingLikeOneOverOmega) {
  // The slowest averaged mode decays at 0.35 1/s; 20 s is seven time
  // constants.
  const Settled slow = RunAt(20, 20), fast = RunAt(40, 20);
  std::printf(
      "omega 20: mean %.3e orbit %.3e; omega 40: mean %.3e orbit %.3e\n",
      slow.mean_distance, slow.orbit, fast.mean_distance, fast.orbit);
  EXPECT_TRUE(slow.aligned);
  EXPECT_TRUE(fast.aligned);
  // Within O(1/omega): at most 2 / omega here, and halving at least when
  // omega doubles (it falls faster, like 1/omega^2, for the mean).
  EXPECT_LT(slow.mean_distance, 2.0 / 20);
  EXPECT_LT(fast.mean_distance, 2.0 / 40);
  EXPECT_LT(fast.mean_distance, 0.55 * slow.mean_distance)
      << slow.mean_distance << " -> " << fast.mean_distance;
  // The orbit itself (an O(1/omega) oscillation about the mean).
  EXPECT_LT(fast.orbit, 0.6 * slow.orbit) << slow.orbit << " -> " << fast.orbit;
  EXPECT_GT(fast.orbit, 0.3 * slow.orbit) << slow.orbit << " -> " << fast.orbit;
}

}  // namespace
}  // namespace finwing::averaging
