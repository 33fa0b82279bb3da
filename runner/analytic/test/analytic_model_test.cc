// The analytic model on its own: conservation laws with the fluid off, the
// partitioned inverse of (3.55)-(3.62) against the full equations of motion,
// and the velocity terms against the Euler-Lagrange equations of T + T_A
// taken by finite differences.
#include <gtest/gtest.h>

#include <random>

#include "plugins/config/config.h"
#include "runner/analytic/analytic_run.h"
#include "runner/analytic/appendix_b1.h"
#include "runner/analytic/group_dynamics.h"
#include "runner/analytic/test/analytic_fixtures.h"

namespace finwing {
namespace {

gait::Gait TestGait(int links, const std::string& keys) {
  Config config("test gait", keys);
  gait::GaitLayout layout;
  layout.angular.assign(2 * links, true);
  layout.pairs = true;
  gait::Gait g = gait::ParseGait(config, layout);
  config.Finish(gait::GaitKeys());
  return g;
}

fish::Morphology InVacuum(int links) {
  fish::Morphology m = testing::IrregularFish(links);
  m.cl.assign(links + 1, 0.0);
  m.cd.assign(links + 1, 0.0);
  m.cd_linear.assign(links + 1, 0.0);
  m.bd_body = 0;
  m.bd_peduncle.assign(links, 0.0);
  m.bd_fin.assign(links, 0.0);
  m.added_mass = false;
  return m;
}

class ConservationTest : public ::testing::TestWithParam<int> {};

TEST_P(ConservationTest, MomentumConstantAndEnergyChangesByJointWork) {
  const int links = GetParam();
  const analytic::FishDynamics dynamics(InVacuum(links));
  const analytic::AnalyticFish model(
      dynamics, TestGait(links,
                         "omega_hz=3 amp_deg=35 phase_deg=80 wave_deg=40 "
                         "mean_deg=8"));
  analytic::AnalyticSettings s;
  s.duration = 2.0;
  s.average_from = 1.0;
  s.rtol = 1e-11;
  s.atol = 1e-12;
  for (int i = 0; i <= 40; ++i) s.sample_times.push_back(0.05 * i);
  const analytic::AnalyticResult r = model.Run(s);
  ASSERT_EQ(r.samples.size(), s.sample_times.size());
  const auto& first = r.samples.front();
  const Eigen::Vector3d h0 = dynamics.Momentum(first.q, first.qdot);
  const double e0 = dynamics.KineticEnergy(first.q, first.qdot);
  double max_work = 0, max_dh = 0, max_de = 0;
  for (const auto& sample : r.samples) {
    const Eigen::Vector3d h = dynamics.Momentum(sample.q, sample.qdot);
    max_dh = std::max(max_dh, (h - h0).cwiseAbs().maxCoeff());
    const double de = dynamics.KineticEnergy(sample.q, sample.qdot) - e0;
    max_de = std::max(max_de, std::fabs(de - sample.joint_work));
    max_work = std::max(max_work, std::fabs(sample.joint_work));
  }
  // The shape does move, work is done on it, and the body does respond.
  EXPECT_GT(max_work, 1e-2);
  EXPECT_GT(std::fabs(r.samples.back().q[2]), 1e-3);
  EXPECT_LT(max_dh, 1e-8 * (1 + h0.cwiseAbs().maxCoeff()));
  EXPECT_LT(max_de, 1e-8 * max_work);
}

INSTANTIATE_TEST_SUITE_P(Links, ConservationTest, ::testing::Values(1, 2, 3));

// Euler-Lagrange terms d/dt dL/dqdot - dL/dq of L = T + T_A with the local
// flow frozen, by central differences of the Lagrangian built from the
// analytic point kinematics, against M qddot + C of Evaluate.
double Lagrangian(const analytic::FishDynamics& dyn, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& qd,
                  const std::vector<analytic::Vec2>& flow) {
  double l = dyn.KineticEnergy(q, qd);
  const auto& chain = dyn.chain();
  for (size_t f = 0; f < chain.foils().size(); ++f) {
    const int k = chain.foils()[f].link;
    const auto mid = chain.Point(q, qd, k, chain.link_table()[k].length / 2);
    const double un = analytic::Perp(chain.Angle(q, k)).dot(mid.v - flow[f]);
    const double w = chain.AngleRate(qd, k);
    l += 0.5 * dyn.added_masses()[f].m2 * un * un +
         0.5 * dyn.added_masses()[f].m3 * w * w;
  }
  return l;
}

TEST(AnalyticModelTest, VelocityTermsAreTheEulerLagrangeTermsOfTPlusTA) {
  fish::Morphology m = testing::IrregularFish(2);
  m.velocity = Eigen::Vector3d(-0.4, 0.1, 0);
  const analytic::FishDynamics dyn(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = dyn.dofs();
  Eigen::VectorXd q(n), qd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = u(rng);
    qd[i] = 2 * u(rng);
  }
  const analytic::Evaluation e = dyn.Evaluate(q, qd);
  std::vector<analytic::Vec2> flow;
  for (const auto& f : e.foils) flow.push_back(f.flow_mid);
  // With qddot = 0: d/dt dL/dqdot = (d^2 L / dqdot dq) qdot. Central
  // differences of L in q (which = 0) or qdot (which = 1).
  const double h = 1e-5;
  auto gradient = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv,
                      int which) {
    Eigen::VectorXd g(n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd qp = qq, qm = qq, vp = vv, vm = vv;
      (which ? vp : qp)[i] += h;
      (which ? vm : qm)[i] -= h;
      g[i] = (Lagrangian(dyn, qp, vp, flow) - Lagrangian(dyn, qm, vm, flow)) /
             (2 * h);
    }
    return g;
  };
  const Eigen::VectorXd ddt =
      (gradient(q + h * qd, qd, 1) - gradient(q - h * qd, qd, 1)) / (2 * h);
  const Eigen::VectorXd dl_dq = gradient(q, qd, 0);
  const Eigen::VectorXd c_fd = ddt - dl_dq;
  EXPECT_LT((c_fd - e.bias).cwiseAbs().maxCoeff(),
            1e-5 * e.bias.cwiseAbs().maxCoeff())
      << "finite differences " << c_fd.transpose() << "\nanalytic "
      << e.bias.transpose();
}

class AppendixB12Test : public ::testing::TestWithParam<int> {};

TEST_P(AppendixB12Test, CorrectedClosedFormsEqualTheVelocityTerms) {
  const int links = GetParam();
  const analytic::FishDynamics dyn(InVacuum(links));
  std::mt19937 rng(21 + links);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const int n = dyn.dofs();
  double printed_worst = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = u(rng);
      qd[i] = 2 * u(rng);
    }
    const Eigen::VectorXd c = dyn.Evaluate(q, qd).bias;
    const double scale = c.cwiseAbs().maxCoeff();
    const Eigen::VectorXd fixed = analytic::AppendixB12Bias(
        dyn.chain(), q, qd, analytic::B12Variant::kCorrected);
    ASSERT_LT((fixed - c).cwiseAbs().maxCoeff(), 1e-12 * scale)
        << "L = " << links << "\nvirtual work " << c.transpose()
        << "\nApp. B.1.2 corrected " << fixed.transpose();
    const Eigen::VectorXd printed = analytic::AppendixB12Bias(
        dyn.chain(), q, qd, analytic::B12Variant::kAsPrinted);
    printed_worst =
        std::max(printed_worst, (printed - c).cwiseAbs().maxCoeff() / scale);
  }
  // The misprint of c^(3+i)_(3,3) shows: the printed form is wrong.
  EXPECT_GT(printed_worst, 1e-3) << "L = " << links;
}

INSTANTIATE_TEST_SUITE_P(Links, AppendixB12Test, ::testing::Values(1, 2, 3, 4));

TEST(AnalyticModelTest, PartitionedInverseSolvesTheFullEquations) {
  const fish::Morphology m = testing::IrregularFish(3);
  const analytic::FishDynamics dyn(m);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = dyn.dofs();
  Eigen::VectorXd q(n), qd(n), sdd(n - 3);
  for (int i = 0; i < n; ++i) {
    q[i] = u(rng);
    qd[i] = u(rng);
  }
  for (int i = 0; i < n - 3; ++i) sdd[i] = 20 * u(rng);
  const analytic::Evaluation e = dyn.Evaluate(q, qd);
  const auto g = analytic::SolveGroup(e.mass, e.bias - e.hydro, sdd);
  // M qddot + C = F_Hydro + [0; u~] with qddot = (rddot, sddot).
  Eigen::VectorXd qdd(n), u_full = Eigen::VectorXd::Zero(n);
  qdd << g.rddot, sdd;
  u_full.tail(n - 3) = g.torques;
  const Eigen::VectorXd residual = e.mass * qdd + e.bias - e.hydro - u_full;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(),
            1e-10 * (e.mass * qdd).cwiseAbs().maxCoeff());
  // M_22^-1 is the shape block of M^-1 and its inverse the Schur complement.
  const auto p = analytic::Partition(e.mass);
  const Eigen::MatrixXd inv = e.mass.inverse();
  EXPECT_LT((inv.topLeftCorner(3, 3) - p.m11).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((inv.topRightCorner(3, n - 3) - p.m12).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((inv.bottomRightCorner(n - 3, n - 3) - p.m22).cwiseAbs().maxCoeff(),
            1e-9);
}

}  // namespace
}  // namespace finwing
