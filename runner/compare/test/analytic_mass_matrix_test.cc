// The analytic mass matrix (Jacobian form of (3.8), added mass (3.9)-(3.10))
// against MuJoCo's (d->M after finwing's hooked forward pass, mapped to the
// dissertation's coordinates) and against the closed forms of App. B.1.1.
#include <gtest/gtest.h>

#include <random>

#include "runner/analytic/appendix_b1.h"
#include "runner/analytic/dynamics.h"
#include "runner/analytic/test/analytic_fixtures.h"
#include "runner/compare/compare.h"

namespace finwing {
namespace {

Eigen::VectorXd RandomConfiguration(std::mt19937& rng, int links) {
  std::uniform_real_distribution<double> pos(-2, 2), angle(-3.1, 3.1),
      shape(-1.2, 1.2);
  Eigen::VectorXd q(3 + 2 * links);
  q[0] = pos(rng);
  q[1] = pos(rng);
  q[2] = angle(rng);
  for (int k = 3; k < q.size(); ++k) q[k] = shape(rng);
  return q;
}

class MassMatrixTest : public ::testing::TestWithParam<std::tuple<int, bool>> {
};

TEST_P(MassMatrixTest, EqualsMujocoAt100RandomConfigurations) {
  const auto [links, added_mass] = GetParam();
  fish::Morphology m = testing::IrregularFish(links);
  m.added_mass = added_mass;
  auto sim = Simulation::FromXml(testing::FishXml(m), "irregular fish");
  std::mt19937 rng(1234 + links);
  double worst = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(rng, links);
    worst = std::max(worst, compare::MassMatrixRelError(*sim, m, q));
  }
  EXPECT_LT(worst, 1e-9) << "L = " << links << ", added mass " << added_mass;
}

INSTANTIATE_TEST_SUITE_P(Links, MassMatrixTest,
                         ::testing::Combine(::testing::Values(1, 2, 3, 4),
                                            ::testing::Bool()));

TEST(MassMatrixTest, AddedMassIsSeenByBothModels) {
  // The comparison above must be able to fail: the analytic model with added
  // mass against MuJoCo without it differs by far more than 1e-9.
  fish::Morphology with = testing::IrregularFish(2);
  fish::Morphology without = with;
  without.added_mass = false;
  auto sim = Simulation::FromXml(testing::FishXml(without), "no added mass");
  std::mt19937 rng(7);
  EXPECT_GT(
      compare::MassMatrixRelError(*sim, with, RandomConfiguration(rng, 2)),
      1e-3);
}

TEST(MassMatrixTest, FlatPlateFormIsFourAndSixteenTimesSmaller) {
  const auto ellipse = analytic::AddedMassOf("ellipse", 1000, 0.2, 1.5);
  const auto plate = analytic::AddedMassOf("flat_plate", 1000, 0.2, 1.5);
  EXPECT_NEAR(ellipse.m2, 4 * plate.m2, 1e-12 * ellipse.m2);
  EXPECT_NEAR(ellipse.m3, 16 * plate.m3, 1e-12 * ellipse.m3);
  EXPECT_NEAR(ellipse.m2, M_PI * 1000 * 0.04 * 1.5, 1e-9);
}

class AppendixB1Test : public ::testing::TestWithParam<int> {};

TEST_P(AppendixB1Test, ClosedFormsEqualTheKineticEnergy) {
  const int links = GetParam();
  const fish::Morphology m = testing::IrregularFish(links);
  const analytic::FishDynamics dynamics(m);
  std::mt19937 rng(99 + links);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(rng, links);
    const Eigen::MatrixXd jac = dynamics.RigidMassMatrix(q);
    const Eigen::MatrixXd b1 =
        analytic::AppendixB1MassMatrix(dynamics.chain(), q);
    ASSERT_LT((jac - b1).cwiseAbs().maxCoeff(),
              1e-12 * jac.cwiseAbs().maxCoeff())
        << "L = " << links << "\nJacobian form:\n"
        << jac << "\nApp. B.1.1:\n"
        << b1;
  }
}

INSTANTIATE_TEST_SUITE_P(Links, AppendixB1Test, ::testing::Values(1, 2, 3, 4));

}  // namespace
}  // namespace finwing
