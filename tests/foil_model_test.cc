// The foil plugin inside MuJoCo: qfrc_passive against J^T f computed
// independently, exponential decay with linear drag, rotational damping.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/simulation.h"
#include "plugins/laws/foil_laws.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

TEST(FoilModel, GeneralizedForceIsJacobianTransposeTimesForce) {
  auto sim = Simulation::FromXml(
      test::OneFoilModel("xyz",
                         "site=wing_qc chord=0.2 span=0.5 cl=1.3 cd=0.8 "
                         "cd_linear=0.4 bd=0.01",
                         "density=1000 velocity=-2,0.5,0"),
      "one_foil.xml");
  mjData* d = sim->data();
  const mjModel* m = sim->model();
  d->qpos[0] = 0.3;
  d->qpos[1] = -0.1;
  d->qpos[2] = 0.4;
  d->qvel[0] = 0.7;
  d->qvel[1] = -1.1;
  d->qvel[2] = 2.0;
  sim->Forward();
  // Independent: Jacobian of the site, velocity J qdot, (3.15)-(3.16).
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  mj_jacSite(m, d, jacp.data(), jacr.data(), 0);
  Eigen::Map<Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>> jp(
      jacp.data(), 3, m->nv);
  Eigen::Map<Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>> jr(
      jacr.data(), 3, m->nv);
  Eigen::Map<const Eigen::VectorXd> qvel(d->qvel, m->nv);
  const Eigen::Vector3d v_qc = jp * qvel;
  const Eigen::Vector3d omega = jr * qvel;
  const double th = d->qpos[2];
  const Eigen::Vector3d b1(std::cos(th), std::sin(th), 0);
  const Eigen::Vector3d v_rel = Eigen::Vector3d(-2, 0.5, 0) - v_qc;
  const Eigen::Vector3d f =
      0.5 * laws::AllenLift(1000, 0.2, 1.3, v_rel, b1) +
      0.5 * laws::AllenDrag(1000, 0.2, 0.8, 0.4, v_rel, b1);
  const Eigen::Vector3d tau(0, 0, -0.01 * omega.z());
  const Eigen::VectorXd expected = jp.transpose() * f + jr.transpose() * tau;
  for (int i = 0; i < m->nv; ++i) {
    EXPECT_NEAR(d->qfrc_passive[i], expected[i], 1e-9 * (1 + expected.norm()))
        << "dof " << i;
  }
  const auto* foil = sim->plugins().Find<FoilPlugin>("wing");
  ASSERT_NE(foil, nullptr);
  EXPECT_NEAR((foil->state().v_rel - v_rel).norm(), 0.0, 1e-12);
  EXPECT_NEAR((foil->state().lift + foil->state().drag - f).norm(), 0.0, 1e-9);
}

TEST(FoilModel, LinearDragDecaysExponentially) {
  // Slide along the chord, only C_D,linear: m dv/dt = -(rho l b / 2) C_Dl v.
  const double m = 2.0, rho = 1000, l = 0.1, b = 0.2, cdl = 0.05;
  auto sim = Simulation::FromXml(
      test::OneFoilModel("x",
                         "site=wing_qc chord=0.1 span=0.2 cl=0 cd=0 "
                         "cd_linear=0.05",
                         "density=1000", "", "", m),
      "slide.xml");
  const double tau = m / (0.5 * rho * l * b * cdl);  // 4 s
  sim->data()->qvel[0] = 1.5;
  const int steps = 3000;  // 3 s at 1 ms
  for (int i = 0; i < steps; ++i) sim->Step();
  const double t = sim->data()->time;
  EXPECT_NEAR(t, 3.0, 1e-9);
  EXPECT_NEAR(sim->data()->qvel[0], 1.5 * std::exp(-t / tau), 1e-10);
  EXPECT_NEAR(sim->data()->qpos[0], 1.5 * tau * (1 - std::exp(-t / tau)), 1e-9);
}

TEST(FoilModel, RotationalDampingDecaysSpin) {
  // Hinge at the quarter-chord point, still fluid: only -b_d omega acts.
  const double izz = 0.02, bd = 0.004;
  auto sim = Simulation::FromXml(
      test::OneFoilModel("z", "site=wing_qc chord=0.1 cl=1 cd=1 bd=0.004",
                         "density=1000", "", "", 1.0, izz),
      "spin.xml");
  sim->data()->qvel[0] = 3.0;
  for (int i = 0; i < 2000; ++i) sim->Step();
  const double t = sim->data()->time;
  EXPECT_NEAR(sim->data()->qvel[0], 3.0 * std::exp(-t * bd / izz), 1e-9);
}

TEST(FoilModel, OwnRk4MatchesMujocoRk4WithoutPlugins) {
  // The bundled flag with its plugins stripped: finwing's RK4 on the hooked
  // pipeline reproduces mj_RungeKutta to round-off.
  const std::string xml = R"(<mujoco><option timestep="0.002" integrator="RK4"/>
  <worldbody><body name="a"><joint type="hinge" axis="0 1 0" damping="0.1"/>
  <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/>
  <body pos="0.3 0 0"><joint type="hinge" axis="0 1 0"/>
  <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/>
  <body pos="0.3 0 0"><joint type="ball"/>
  <geom type="box" size="0.05 0.02 0.1"/></body></body></body>
  <body pos="0 0 1"><freejoint/><geom type="ellipsoid" size="0.1 0.2 0.3"/>
  </body></worldbody></mujoco>)";
  auto sim = Simulation::FromXml(xml, "rk4.xml");
  mjModel* m = mj_copyModel(nullptr, sim->model());
  mjData* d = mj_makeData(m);
  sim->data()->qvel[0] = 1.0;
  d->qvel[0] = 1.0;
  sim->data()->qvel[9] = 2.0;  // free body spin
  d->qvel[9] = 2.0;
  for (int i = 0; i < 500; ++i) {
    sim->Step();
    mj_step(m, d);
  }
  for (int i = 0; i < m->nq; ++i) {
    EXPECT_NEAR(sim->data()->qpos[i], d->qpos[i], 1e-12) << "qpos " << i;
  }
  for (int i = 0; i < m->nv; ++i) {
    EXPECT_NEAR(sim->data()->qvel[i], d->qvel[i], 1e-11) << "qvel " << i;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace finwing
