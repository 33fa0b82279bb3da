// The buoyancy law (plugins/laws/buoyancy.h): F = -rho V g, the weight of
// the displaced fluid, and its properties.
#include "plugins/laws/buoyancy.h"

#include <gtest/gtest.h>

namespace finwing::laws {
namespace {

const Eigen::Vector3d kGravity(0, 0, -9.81);

TEST(BuoyancyLaw, IsTheWeightOfTheDisplacedFluid) {
  const Eigen::Vector3d f = BuoyancyForce(1000, 0.002, kGravity);
  EXPECT_NEAR(f.x(), 0, 1e-15);
  EXPECT_NEAR(f.y(), 0, 1e-15);
  EXPECT_NEAR(f.z(), 1000 * 0.002 * 9.81, 1e-12);
}

TEST(BuoyancyLaw, OpposesGravityInAnyDirection) {
  const Eigen::Vector3d g(3, -4, 12);  // |g| = 13
  const Eigen::Vector3d f = BuoyancyForce(1.2, 0.5, g);
  EXPECT_NEAR(f.cross(g).norm(), 0, 1e-12);
  EXPECT_LT(f.dot(g), 0);
  EXPECT_NEAR(f.norm(), 1.2 * 0.5 * 13, 1e-12);
}

TEST(BuoyancyLaw, IsLinearInDensityAndVolume) {
  const Eigen::Vector3d f = BuoyancyForce(1000, 0.01, kGravity);
  EXPECT_TRUE(BuoyancyForce(2000, 0.01, kGravity).isApprox(2 * f));
  EXPECT_TRUE(BuoyancyForce(1000, 0.03, kGravity).isApprox(3 * f));
  EXPECT_EQ(BuoyancyForce(1000, 0.01, Eigen::Vector3d::Zero()).norm(), 0.0);
}

TEST(BuoyancyLaw, BalancesTheWeightOfABodyAsDenseAsTheFluid) {
  const double rho = 1025, volume = 0.3;
  const Eigen::Vector3d weight = rho * volume * kGravity;
  EXPECT_NEAR((BuoyancyForce(rho, volume, kGravity) + weight).norm(), 0, 1e-9);
}

}  // namespace
}  // namespace finwing::laws
