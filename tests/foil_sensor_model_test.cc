// finwing.foil_sensor under plain mj_step on the bundled tuna: its values
// are the plugins' state, lift and drag lie across and along the relative
// flow, the sensors' wrenches make up qfrc_passive, and the fluid power
// balances the servo's power over whole periods.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "plugins/foil/foil_plugin.h"
#include "plugins/foil_sensor/foil_sensor_plugin.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/plugin_set.h"

namespace finwing {
namespace {

using Vec3 = Eigen::Vector3d;
using Sensor = FoilSensorPlugin;

const std::string kTuna = std::string(FINWING_MODELS_DIR) + "/tuna.xml";

Vec3 At(const mjtNum* v) { return Vec3(v[0], v[1], v[2]); }

// The tuna loaded by MuJoCo alone, on its gait's path at 0.3 m/s (App.
// D.2), with its foil sensors.
struct Tuna {
  Tuna() {
    char error[512] = "";
    m.reset(mj_loadXML(kTuna.c_str(), nullptr, error, sizeof(error)));
    if (!m) throw std::runtime_error(error);
    d.reset(mj_makeData(m.get()));
    PluginSet* set = PluginSet::Of(m.get(), d.get());
    set->All<GaitServoPlugin>()[0]->SetStateOnPath(m.get(), d.get());
    d->qvel[0] = 0.3;
    v_inf = set->medium("test").velocity;
    for (int j = 0; j < m->nsensor; ++j) {
      if (m->sensor_type[j] != mjSENS_PLUGIN) continue;
      sensors.push_back(set->Find<Sensor>(m->names + m->name_sensoradr[j]));
      adr.push_back(m->sensor_adr[j]);
    }
  }
  // The values of sensor k at the current state.
  const mjtNum* Values(size_t k) const { return d->sensordata + adr[k]; }
  // The absolute linear and angular velocity of sensor k's foil at its
  // quarter-chord site, from MuJoCo.
  void SiteVelocity(size_t k, Vec3* v, Vec3* omega) const {
    mjtNum vel[6];
    mj_objectVelocity(m.get(), d.get(), mjOBJ_SITE, sensors[k]->foil().site(),
                      vel, 0);
    *omega = At(vel);
    *v = At(vel + 3);
  }
  double KineticEnergy() const {
    std::vector<mjtNum> mv(m->nv);
    mj_mulM(m.get(), d.get(), mv.data(), d->qvel);
    return 0.5 * mju_dot(mv.data(), d->qvel, m->nv);
  }

  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> m{nullptr,
                                                        &mj_deleteModel};
  std::unique_ptr<mjData, decltype(&mj_deleteData)> d{nullptr, &mj_deleteData};
  Vec3 v_inf = Vec3::Zero();
  std::vector<const Sensor*> sensors;
  std::vector<int> adr;
};

TEST(FoilSensorModel, ValuesAreThePluginStateAndThePowerOfTheLoad) {
  Tuna t;
  ASSERT_EQ(t.sensors.size(), 2u);  // body, fin1
  for (int step = 0; step < 300; ++step) {
    mj_step(t.m.get(), t.d.get());
    mj_forward(t.m.get(), t.d.get());
    for (size_t k = 0; k < t.sensors.size(); ++k) {
      const mjtNum* v = t.Values(k);
      const FoilPlugin::State& s = t.sensors[k]->foil().state();
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(v[Sensor::kLift + i], s.lift[i]) << step;
        ASSERT_EQ(v[Sensor::kDrag + i], s.drag[i]) << step;
        ASSERT_EQ(v[Sensor::kDownwash + i], s.downwash_qc[i]) << step;
      }
      // The power from MuJoCo's own velocities of the foil's points.
      Vec3 v_qc, omega;
      t.SiteVelocity(k, &v_qc, &omega);
      const Vec3 v_mid = v_qc + omega.cross(s.p_mid - s.p_qc);
      const double power =
          -(At(v + Sensor::kLift) + At(v + Sensor::kDrag)).dot(v_qc) -
          At(v + Sensor::kAddedMassForce).dot(v_mid) -
          At(v + Sensor::kCouple).dot(omega);
      ASSERT_NEAR(v[Sensor::kPower], power, 1e-10 * (1 + std::fabs(power)));
    }
  }
  // The fin feels the body's downwash; the body, foil 0, none.
  EXPECT_GT(At(t.Values(1) + Sensor::kDownwash).norm(), 1e-4);
  EXPECT_EQ(At(t.Values(0) + Sensor::kDownwash).norm(), 0.0);
}

TEST(FoilSensorModel, LiftAcrossAndDragAlongTheRelativeFlow) {
  Tuna t;
  for (int step = 0; step < 300; ++step) {
    mj_step(t.m.get(), t.d.get());
    mj_forward(t.m.get(), t.d.get());
    for (size_t k = 0; k < t.sensors.size(); ++k) {
      const mjtNum* v = t.Values(k);
      Vec3 v_qc, omega;
      t.SiteVelocity(k, &v_qc, &omega);
      // (3.24)/(3.27), from the sensor's downwash and MuJoCo's velocity.
      const Vec3 v_rel = t.v_inf + At(v + Sensor::kDownwash) - v_qc;
      const Vec3 lift = At(v + Sensor::kLift), drag = At(v + Sensor::kDrag);
      const double scale = v_rel.norm();
      ASSERT_GT(drag.norm(), 0.0) << step;
      ASSERT_NEAR(lift.dot(v_rel), 0.0, 1e-9 * lift.norm() * scale) << step;
      ASSERT_NEAR(drag.cross(v_rel).norm(), 0.0, 1e-9 * drag.norm() * scale)
          << step;
      ASSERT_GT(drag.dot(v_rel), 0.0) << step;  // drag goes with the flow
    }
  }
}

// Sum over the foils of J^T w, w the sensor's wrench (lift and drag at the
// quarter chord, the added-mass force at the midpoint, the couple), with
// MuJoCo's own Jacobians, equals qfrc_passive: the tuna has no other passive
// force. The power of that generalized force is minus the sensors' power.
TEST(FoilSensorModel, WrenchesMakeUpTheGeneralizedPassiveForce) {
  Tuna t;
  const int nv = t.m->nv;
  std::vector<mjtNum> jacp(3 * nv), jacr(3 * nv);
  for (int step = 0; step < 300; ++step) {
    mj_step(t.m.get(), t.d.get());
    mj_forward(t.m.get(), t.d.get());
    Eigen::VectorXd qfrc = Eigen::VectorXd::Zero(nv);
    double power = 0;
    for (size_t k = 0; k < t.sensors.size(); ++k) {
      const mjtNum* v = t.Values(k);
      const FoilPlugin& foil = t.sensors[k]->foil();
      const mjtNum* p_qc = t.d->site_xpos + 3 * foil.site();
      const mjtNum* r = t.d->site_xmat + 9 * foil.site();
      const Vec3 b1_W(r[0], r[3], r[6]);
      const Vec3 p_mid_W = At(p_qc) - 0.25 * foil.section().chord * b1_W;
      const auto add = [&](const Vec3& point, const Vec3& force,
                           const Vec3& couple) {
        mj_jac(t.m.get(), t.d.get(), jacp.data(), jacr.data(), point.data(),
               foil.body());
        for (int i = 0; i < nv; ++i) {
          for (int a = 0; a < 3; ++a) {
            qfrc[i] +=
                jacp[a * nv + i] * force[a] + jacr[a * nv + i] * couple[a];
          }
        }
      };
      add(At(p_qc), At(v + Sensor::kLift) + At(v + Sensor::kDrag),
          Vec3::Zero());
      add(p_mid_W, At(v + Sensor::kAddedMassForce), At(v + Sensor::kCouple));
      power += v[Sensor::kPower];
    }
    const Eigen::Map<const Eigen::VectorXd> passive(t.d->qfrc_passive, nv);
    const double scale = 1 + passive.cwiseAbs().maxCoeff();
    ASSERT_LT((qfrc - passive).cwiseAbs().maxCoeff(), 1e-10 * scale) << step;
    const double qvel_power = mju_dot(t.d->qvel, t.d->qfrc_passive, nv);
    ASSERT_NEAR(power, -qvel_power, 1e-10 * (1 + std::fabs(power))) << step;
  }
}

// Work and energy over three gait periods of the steadily swimming tuna
// (from 10 s, App. D.2): the servo's work equals the work given to the fluid
// plus the change of the body's kinetic energy,
//   int P_act dt = int sum_k P_k dt + Delta KE,
// exactly in continuous time (the generalized forces are the servo's, the
// sensors' and no other, gravity off). With trapezoids at 1 ms over 200
// steps the residual is the quadrature error of the force laws' kinks and
// curvature: measured 3.2e-5 of the work (1.0e-6 stepping at 0.5 ms), so
// 1e-4 of it; a power of the wrong sign or without the added mass misses by
// the whole work. Positive power: the tuna works on the water (25.8 kW, the
// mean power of `finwing run models/tuna.xml`).
TEST(FoilSensorModel, FluidPowerBalancesTheServoPowerOverPeriods) {
  Tuna t;
  const mjModel* m = t.m.get();
  mjData* d = t.d.get();
  const auto powers = [&](double* actuator, double* fluid) {
    mj_forward(m, d);
    *actuator = mju_dot(d->qvel, d->qfrc_actuator, m->nv);
    *fluid = 0;
    for (size_t k = 0; k < t.sensors.size(); ++k) {
      *fluid += t.Values(k)[Sensor::kPower];
    }
  };
  while (d->time < 10 - 1e-9) mj_step(m, d);
  const int steps = 200;  // three periods of 1/15 s at 1 ms
  double w_act = 0, w_fluid = 0, p_act0 = 0, p_fluid0 = 0;
  powers(&p_act0, &p_fluid0);
  const double ke0 = t.KineticEnergy();
  for (int i = 0; i < steps; ++i) {
    mj_step(m, d);
    double p_act = 0, p_fluid = 0;
    powers(&p_act, &p_fluid);
    const double h = m->opt.timestep;
    w_act += 0.5 * h * (p_act0 + p_act);
    w_fluid += 0.5 * h * (p_fluid0 + p_fluid);
    p_act0 = p_act;
    p_fluid0 = p_fluid;
  }
  const double dke = t.KineticEnergy() - ke0;
  const double duration = steps * m->opt.timestep;
  EXPECT_GT(w_fluid, 0.0);
  EXPECT_NEAR(w_act, w_fluid + dke, 1e-4 * w_act);
  // Steady: the body's energy changes by little over whole periods, so the
  // mean powers agree to within it.
  EXPECT_LT(std::fabs(dke), 0.01 * w_act);
  EXPECT_NEAR(w_act / duration, w_fluid / duration, 0.01 * w_act / duration);
}

}  // namespace
}  // namespace finwing
