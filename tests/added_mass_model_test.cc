// Added mass inside MuJoCo (Sec. 3.2.2.1): the acceleration part through
// the acceleration solver, the velocity part (Kirchhoff) in qfrc_passive.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "plugins/added_mass/added_mass_plugin.h"
#include "plugins/host/accelerations.h"
#include "plugins/host/simulation.h"
#include "plugins/laws/added_mass.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

constexpr double kPi = std::numbers::pi;
const char* kAddedMass =
    R"(<plugin plugin="finwing.added_mass"><instance name="am">)"
    R"(<config key="foils" value="wing"/></instance></plugin>)";

// A foil with no lift or drag: every passive force is the added mass's.
// The velocity-dependent part of the fluid's reaction (the force at qdd = 0):
// qfrc_passive before the acceleration solver added the acceleration part
// -A qacc (plugins/host/accelerations.h).
Eigen::VectorXd VelocityPart(const Simulation& sim) {
  return sim.plugins().solver().passive_without_acceleration();
}

std::unique_ptr<Simulation> PlainFoil(
    const std::string& joints, double chord, double mass, double izz,
    const std::string& medium = "density=1000") {
  char foil[96];
  std::snprintf(foil, sizeof(foil), "site=wing_qc chord=%.17g cl=0 cd=0",
                chord);
  return Simulation::FromXml(
      test::OneFoilModel(joints, foil, medium, kAddedMass, "", mass, izz),
      "added_mass.xml");
}

TEST(AddedMassModel, TranslationAndRotationAccelerations) {
  const double m = 2.0, izz = 0.05, chord = 0.2, rho = 1000;
  const double m2 = kPi * rho * chord * chord;  // (3.9), span 1
  const double m3 = kPi * rho * std::pow(chord, 4) / 8.0;
  auto sim = PlainFoil("xyz", chord, m, izz);
  mjData* d = sim->data();
  const double F = 30.0, tau = 0.7;
  d->qfrc_applied[0] = F;  // along the chord (x)
  d->qfrc_applied[1] = F;  // along the normal (y)
  sim->Forward();
  EXPECT_NEAR(d->qacc[0], F / m, 1e-12);
  // The midpoint is l/4 behind the hinge: normal force there couples to
  // rotation; apply at the midpoint instead via a torque-free check below.
  // With the hinge at the quarter chord the 3x3 mass matrix is
  // [m 0 0; 0 m+m2 -m2 l/4; 0 -m2 l/4 I + m3 + m2 l^2/16].
  const double a = chord / 4;
  Eigen::Matrix3d M;
  M << m, 0, 0, 0, m + m2, -m2 * a, 0, -m2 * a, izz + m3 + m2 * a * a;
  const Eigen::Vector3d expected = M.inverse() * Eigen::Vector3d(F, F, 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d->qacc[i], expected[i], 1e-10);
  // Pure translation along the normal (no hinge) and pure spin about the
  // midpoint (hinge at the midpoint: slide-free model) give the textbook
  // values.
  auto normal = PlainFoil("y", chord, m, izz);
  normal->data()->qfrc_applied[0] = F;
  for (int step = 0; step < 2000; ++step) {
    normal->Forward();
    ASSERT_NEAR(normal->data()->qacc[0], F / (m + m2), 1e-12) << step;
    normal->Step();
  }
  EXPECT_NEAR(normal->data()->qvel[0], F / (m + m2) * normal->data()->time,
              1e-12);
  auto spin = Simulation::FromXml(
      R"(<mujoco><option timestep="0.001" integrator="RK4"/><extension>
      <plugin plugin="finwing.medium"><instance name="medium">
        <config key="density" value="1000"/></instance></plugin>
      <plugin plugin="finwing.foil"><instance name="wing">
        <config key="site" value="wing_qc"/><config key="chord" value="0.2"/>
        <config key="cl" value="0"/><config key="cd" value="0"/>
      </instance></plugin>
      <plugin plugin="finwing.added_mass"><instance name="am">
        <config key="foils" value="wing"/></instance></plugin></extension>
      <worldbody><body name="wing"><joint name="theta" type="hinge"
      axis="0 0 1"/><inertial pos="0 0 0" mass="2" diaginertia="0.025 0.025 0.05"/>
      <site name="wing_qc" pos="0.05 0 0"/></body></worldbody></mujoco>)",
      "spin.xml");
  spin->data()->qfrc_applied[0] = tau;
  spin->Forward();
  EXPECT_NEAR(spin->data()->qacc[0], tau / (izz + m3), 1e-12);
}

TEST(AddedMassModel, MujocoEllipsoidModelLacksTheAccelerationTerm) {
  // The contrast that motivates the plugin: MuJoCo's ellipsoid fluid
  // model, a plate pushed from rest along its normal, accelerates at F/m.
  const std::string xml = R"(<mujoco><option density="1000" viscosity="0"
    gravity="0 0 0"/><worldbody><body><joint type="slide" axis="0 1 0"/>
    <geom type="box" size="0.1 0.005 0.5" mass="2" fluidshape="ellipsoid"/>
    </body></worldbody></mujoco>)";
  char error[1000];
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_addBufferVFS(&vfs, "e.xml", xml.data(), static_cast<int>(xml.size()));
  mjModel* m = mj_loadXML("e.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  d->qfrc_applied[0] = 10.0;
  mj_forward(m, d);
  EXPECT_NEAR(d->qacc[0], 10.0 / 2.0, 1e-9);  // no added mass at rest
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(AddedMassModel, LargeAddedMassIsStableAtTheSameTimeStep) {
  // m_A2 b = 1000 m: chord from pi rho l^2 = 1000 m with rho = 1000, m = 1.
  const double m = 1.0, chord = std::sqrt(1000.0 / (kPi * 1000.0));
  auto heavy = PlainFoil("xy", chord, m, 0.01);
  heavy->data()->qfrc_applied[1] = 5.0;
  heavy->data()->qvel[0] = 0.3;
  for (int i = 0; i < 20000; ++i) heavy->Step();
  const double t = heavy->data()->time;
  EXPECT_NEAR(heavy->data()->qvel[1], 5.0 / (m + 1000.0 * m) * t, 1e-11);
  EXPECT_NEAR(heavy->data()->qvel[0], 0.3, 1e-12);
  EXPECT_NEAR(heavy->data()->qpos[1], 0.5 * 5.0 / 1001.0 * t * t, 1e-10);
}

double TotalKineticEnergy(Simulation& sim, const laws::AddedMass& am,
                          double chord) {
  const mjData* d = sim.data();
  const double th = d->qpos[2];
  const Eigen::Vector3d b1(std::cos(th), std::sin(th), 0);
  const Eigen::Vector3d b2(-std::sin(th), std::cos(th), 0);
  const Eigen::Vector3d omega(0, 0, d->qvel[2]);
  const Eigen::Vector3d v_qc(d->qvel[0], d->qvel[1], 0);
  const Eigen::Vector3d v_mid = v_qc + omega.cross(-0.25 * chord * b1);
  const mjModel* m = sim.model();
  const double body = 0.5 * m->body_mass[1] * v_qc.squaredNorm() +
                      0.5 * m->body_inertia[5] * omega.squaredNorm();
  return body + laws::FluidKineticEnergy(am, b2, Eigen::Vector3d::UnitZ(),
                                         v_mid, omega);
}

// Largest relative energy drift over 20 s of free motion (the plate rocks
// about its broadside orientation, many periods) at time step dt.
double EnergyDrift(double dt, double* max_angle) {
  const double chord = 0.2;
  auto sim = PlainFoil("xyz", chord, 2.0, 0.05);
  sim->set_timestep(dt);
  mjData* d = sim->data();
  d->qvel[0] = 0.8;
  d->qvel[1] = -0.3;
  d->qvel[2] = 4.0;
  const laws::AddedMass am = laws::FoilAddedMass(
      laws::AddedMassForm::kSlenderEllipse, 1000, chord, 1.0);
  const double e0 = TotalKineticEnergy(*sim, am, chord);
  double worst = 0;
  *max_angle = 0;
  const long steps = std::lround(20.0 / dt);
  for (long i = 0; i < steps; ++i) {
    sim->Step();
    worst = std::max(worst,
                     std::fabs(TotalKineticEnergy(*sim, am, chord) - e0) / e0);
    *max_angle = std::max(*max_angle, std::fabs(d->qpos[2]));
  }
  return worst;
}

TEST(AddedMassModel, FreeFoilConservesBodyPlusFluidEnergy) {
  double angle = 0, angle_half = 0;
  const double drift = EnergyDrift(1e-3, &angle);
  const double drift_half = EnergyDrift(5e-4, &angle_half);
  EXPECT_LT(drift, 1e-6);
  // Integration error, not a modelling error: it falls as dt^4.
  EXPECT_GT(drift / drift_half, 10.0);
  EXPECT_GT(angle, 0.05);  // the plate did turn
}

TEST(AddedMassModel, MunkMomentTurnsThePlateBroadside) {
  const double chord = 0.2, m2 = kPi * 1000 * chord * chord;
  auto sim = PlainFoil("xyz", chord, 2.0, 0.05);
  mjData* d = sim->data();
  const double u = 0.6, v = 0.25;  // body-frame velocity (chord, normal)
  d->qvel[0] = u;
  d->qvel[1] = v;
  sim->Forward();
  // Closed form about the midpoint: N = -(m2 - m1) u v with m1 = 0; the
  // force is zero at omega = 0, so the generalized torque is N.
  const Eigen::VectorXd f = VelocityPart(*sim);
  EXPECT_NEAR(f[0], 0.0, 1e-12);
  EXPECT_NEAR(f[1], 0.0, 1e-12);
  EXPECT_NEAR(f[2], -m2 * u * v, 1e-9);
  // The angle between the velocity and the chord grows towards 90 deg.
  auto angle = [&] {
    const double th = d->qpos[2];
    const Eigen::Vector2d vel(d->qvel[0], d->qvel[1]);
    const Eigen::Vector2d b1(std::cos(th), std::sin(th));
    return std::acos(std::fabs(vel.normalized().dot(b1)));
  };
  const double a0 = angle();
  for (int i = 0; i < 200; ++i) sim->Step();
  EXPECT_GT(angle(), a0 + 0.05);
}

TEST(AddedMassModel, FoilAtRestInUniformStreamFeelsNoForce) {
  for (double alpha_deg : {0.0, 25.0, 90.0}) {
    const double a = alpha_deg * kPi / 180;
    const double U = 1.5, chord = 0.2, m2 = kPi * 1000 * chord * chord;
    char medium[128];
    std::snprintf(medium, sizeof(medium), "density=1000 velocity=%.17g,%.17g,0",
                  -U * std::cos(a), -U * std::sin(a));
    auto sim = PlainFoil("xyz", chord, 2.0, 0.05, medium);
    sim->Forward();
    const Eigen::VectorXd f = VelocityPart(*sim);
    EXPECT_NEAR(f[0], 0.0, 1e-9) << alpha_deg;
    EXPECT_NEAR(f[1], 0.0, 1e-9) << alpha_deg;
    // Only the Munk moment of the relative velocity u = -U remains; it
    // vanishes when the plate is aligned with the stream or broadside.
    const double ur = U * std::cos(a), vr = U * std::sin(a);
    EXPECT_NEAR(f[2], -m2 * ur * vr, 1e-6) << alpha_deg;
  }
}

// T_A of (3.10) for the single planar foil, written out independently.
double LagrangianTA(const Eigen::Vector3d& q, const Eigen::Vector3d& qd,
                    double m2, double m3, double a, const Eigen::Vector2d& U) {
  const double th = q[2];
  const Eigen::Vector2d b2(-std::sin(th), std::cos(th));
  const Eigen::Vector2d b1(std::cos(th), std::sin(th));
  // Midpoint at -a b1 from the hinge: v_mid = v + theta_dot e3 x (-a b1).
  const Eigen::Vector2d v_mid = Eigen::Vector2d(qd[0], qd[1]) -
                                a * qd[2] * Eigen::Vector2d(-b1.y(), b1.x());
  const double vn = b2.dot(v_mid - U);
  return 0.5 * m2 * vn * vn + 0.5 * m3 * qd[2] * qd[2];
}

TEST(AddedMassModel, KirchhoffFormEqualsLagrangianOfEq310) {
  const double chord = 0.2, rho = 1000, a = chord / 4;
  const double m2 = kPi * rho * chord * chord;
  const double m3 = kPi * rho * std::pow(chord, 4) / 8;
  const Eigen::Vector2d U(-0.7, 0.4);
  auto sim =
      PlainFoil("xyz", chord, 2.0, 0.05, "density=1000 velocity=-0.7,0.4,0");
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> r(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Vector3d q(r(rng), r(rng), 3 * r(rng));
    Eigen::Vector3d qd(r(rng), r(rng), 3 * r(rng));
    mjData* d = sim->data();
    for (int i = 0; i < 3; ++i) d->qpos[i] = q[i], d->qvel[i] = qd[i];
    sim->Forward();
    // Euler-Lagrange with qdd = 0: (d/dq dT/dqd) qd - dT/dq, by central
    // differences (step 1e-5; error ~1e-9 here).
    const double h = 1e-5;
    auto dT_dqd = [&](const Eigen::Vector3d& qq) {
      Eigen::Vector3d g;
      for (int i = 0; i < 3; ++i) {
        Eigen::Vector3d p = qd, mn = qd;
        p[i] += h;
        mn[i] -= h;
        g[i] = (LagrangianTA(qq, p, m2, m3, a, U) -
                LagrangianTA(qq, mn, m2, m3, a, U)) /
               (2 * h);
      }
      return g;
    };
    Eigen::Vector3d el = Eigen::Vector3d::Zero();
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      el += (dT_dqd(qp) - dT_dqd(qm)) / (2 * h) * qd[j];
      el[j] -= (LagrangianTA(qp, qd, m2, m3, a, U) -
                LagrangianTA(qm, qd, m2, m3, a, U)) /
               (2 * h);
    }
    const Eigen::VectorXd f = VelocityPart(*sim);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(f[i], -el[i], 1e-5 * (1 + el.norm()))
          << "trial " << trial << " dof " << i;
    }
  }
}

TEST(AddedMassModel, MassMatrixIsSpdAndMujocoPlusJtAJ) {
  auto sim = Simulation::Load(std::string(FINWING_MODELS_DIR) + "/tuna.xml");
  // The hooked forward pass puts the added mass into MuJoCo's mass matrix.
  sim->set_stepper(Stepper::kHooked);
  const mjModel* m = sim->model();
  mjData* d = sim->data();
  // The copy keeps the plugin instances, but plain mj_forward leaves its
  // mass matrix MuJoCo's own.
  mjModel* bare_m = mj_copyModel(nullptr, m);
  mjData* bare_d = mj_makeData(bare_m);
  const auto* am = sim->plugins().All<AddedMassPlugin>()[0];
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> r(-1, 1);
  const int nv = m->nv;
  for (int trial = 0; trial < 50; ++trial) {
    for (int i = 0; i < m->nq; ++i) {
      d->qpos[i] = bare_d->qpos[i] = 1.5 * r(rng);
    }
    sim->Forward();
    mj_forward(bare_m, bare_d);
    Eigen::MatrixXd M(nv, nv), M0(nv, nv);
    mj_fullM(m, d, M.data());
    mj_fullM(bare_m, bare_d, M0.data());
    // Independent J^T A J at each foil's midpoint.
    Eigen::MatrixXd expected = M0;
    for (size_t k = 0; k < am->foils().size(); ++k) {
      const int site = am->foils()[k]->site();
      const int body = m->site_bodyid[site];
      const mjtNum* R = bare_d->site_xmat + 9 * site;
      const Eigen::Vector3d b1(R[0], R[3], R[6]), b2(R[1], R[4], R[7]),
          e3(R[2], R[5], R[8]);
      const double chord = am->foils()[k]->section().chord;
      Eigen::Vector3d p =
          Eigen::Map<const Eigen::Vector3d>(bare_d->site_xpos + 3 * site) -
          0.25 * chord * b1;
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, nv),
          jr(3, nv);
      mj_jac(bare_m, bare_d, jp.data(), jr.data(), p.data(), body);
      const double m2 = kPi * 1000 * chord * chord;
      const double m3 = kPi * 1000 * std::pow(chord, 4) / 8;
      expected += m2 * jp.transpose() * b2 * b2.transpose() * jp +
                  m3 * jr.transpose() * e3 * e3.transpose() * jr;
    }
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    EXPECT_LT((M - expected).norm(), 1e-10 * M.norm()) << trial;
    Eigen::LLT<Eigen::MatrixXd> llt(M);
    EXPECT_EQ(llt.info(), Eigen::Success);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M)
                  .eigenvalues()
                  .minCoeff(),
              0.0);
  }
  mj_deleteData(bare_d);
  mj_deleteModel(bare_m);
}

}  // namespace
}  // namespace finwing
