// laws::FluidPower (plugins/laws/fluid_power.h) against its formula and its
// properties: minus the power of the load, zero at rest, the sign of drag
// and of lift in still fluid, invariance under a rotation.
#include "plugins/laws/fluid_power.h"

#include <gtest/gtest.h>

#include <numbers>

#include "plugins/laws/foil_laws.h"

namespace finwing::laws {
namespace {

FoilLoad Load(const Vec3& f_qc, const Vec3& f_mid, const Vec3& couple) {
  FoilLoad load;
  load.f_qc_W = f_qc;
  load.f_mid_W = f_mid;
  load.couple_W = couple;
  return load;
}

TEST(FluidPower, IsMinusThePowerOfTheLoad) {
  const FoilLoad load = Load(Vec3(1, 2, 3), Vec3(-4, 5, 0.5), Vec3(0, 0, 7));
  const Vec3 v_qc(0.5, -1, 2), v_mid(1, 0, -3), omega(0.1, 0.2, -0.3);
  // -(1*0.5 - 2 + 6) - (-4 + 0 - 1.5) - (-2.1) = -4.5 + 5.5 + 2.1.
  EXPECT_NEAR(FluidPower(load, v_qc, v_mid, omega), 3.1, 1e-14);
}

TEST(FluidPower, ZeroForAFoilAtRest) {
  const FoilLoad load = Load(Vec3(1, 2, 3), Vec3(4, 5, 6), Vec3(7, 8, 9));
  EXPECT_EQ(FluidPower(load, Vec3::Zero(), Vec3::Zero(), Vec3::Zero()), 0.0);
}

// A foil moving through still fluid: drag opposes its motion, so it works on
// the fluid (P > 0), and lift is normal to the flow, so it costs nothing.
TEST(FluidPower, DragCostsAndLiftIsFreeInStillFluid) {
  const FoilSection s{
      .rho = 1000, .chord = 0.1, .cl = 6, .cd = 2, .cd_linear = 0.5};
  const Vec3 b1(1, 0, 0), e3(0, 0, 1);
  for (double deg = -170; deg <= 180; deg += 10) {
    const double a = deg * std::numbers::pi / 180;
    const Vec3 v_qc(-std::cos(a), std::sin(a), 0);  // the foil's velocity
    const FoilForces f = ComputeFoilForces(s, -v_qc, b1, e3);
    const Vec3 zero = Vec3::Zero();
    EXPECT_GT(FluidPower(Load(f.drag, zero, zero), v_qc, zero, zero), 0.0)
        << deg;
    EXPECT_NEAR(FluidPower(Load(f.lift, zero, zero), v_qc, zero, zero), 0.0,
                1e-12 * f.lift.norm())
        << deg;
  }
}

TEST(FluidPower, SameInARotatedFrame) {
  const FoilLoad load = Load(Vec3(1, -2, 3), Vec3(0.4, 5, -6), Vec3(7, 0, 9));
  const Vec3 v_qc(0.3, 1, -2), v_mid(-1, 2, 0.5), omega(3, -0.2, 1);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Vec3(1, 2, -1).normalized()).toRotationMatrix();
  const FoilLoad rotated =
      Load(r * load.f_qc_W, r * load.f_mid_W, r * load.couple_W);
  EXPECT_NEAR(FluidPower(rotated, r * v_qc, r * v_mid, r * omega),
              FluidPower(load, v_qc, v_mid, omega), 1e-12);
}

}  // namespace
}  // namespace finwing::laws
