// The one-parameter family of mu solving two conditions on two inputs, and
// its feasible part by Theorem 1.10 (mu11, mu22 >= 0, mu12^2 <= mu11 mu22).
#include <gtest/gtest.h>

#include <cmath>

#include "runner/averaging/solution_family.h"

namespace finwing::averaging {
namespace {

// Two rows over (mu11, mu12, mu22).
ReducedConditions Rows(const Eigen::Vector3d& a, double ra,
                       const Eigen::Vector3d& b, double rb) {
  ReducedConditions r;
  r.coef.resize(2, 3);
  r.coef.row(0) = a.transpose();
  r.coef.row(1) = b.transpose();
  r.rhs = Eigen::Vector2d(ra, rb);
  r.rank = 2;
  return r;
}

TEST(TwoInputFamily, FixedDiagonalLeavesMu12WithinTheBound) {
  // mu11 = 4, mu22 = 1: mu12 free, feasible for |mu12| <= 2.
  const OneParameterFamily f =
      FamilyOfSolutions(Rows({1, 0, 0}, 4, {0, 0, 1}, 1));
  EXPECT_NEAR((f.particular - Eigen::Vector3d(4, 0, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(std::fabs(f.direction[1]), 1, 1e-12);
  ASSERT_EQ(f.feasible.size(), 1u);
  EXPECT_NEAR(f.feasible[0].first, -2, 1e-9);
  EXPECT_NEAR(f.feasible[0].second, 2, 1e-9);
}

TEST(TwoInputFamily, EqualDiagonalIsFeasibleOnAHalfLine) {
  // mu11 = mu22, mu12 = 0: mu = s (1, 0, 1) / sqrt(2), feasible for s >= 0.
  const OneParameterFamily f =
      FamilyOfSolutions(Rows({1, 0, -1}, 0, {0, 1, 0}, 0));
  EXPECT_GT(f.direction[0] + f.direction[2], 0);
  ASSERT_EQ(f.feasible.size(), 1u);
  EXPECT_NEAR(f.feasible[0].first, 0, 1e-12);
  EXPECT_TRUE(std::isinf(f.feasible[0].second));
}

TEST(TwoInputFamily, NegativeMu11IsNeverFeasible) {
  const OneParameterFamily f =
      FamilyOfSolutions(Rows({1, 0, 0}, -1, {0, 1, 0}, 0));
  EXPECT_TRUE(f.feasible.empty());
}

}  // namespace
}  // namespace finwing::averaging
