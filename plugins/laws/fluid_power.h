// The power a foil gives to the fluid (docs/plugins.md, finwing.foil_sensor).
// Pure function: no MuJoCo types. World frame, SI units.
#pragma once

#include <Eigen/Dense>

namespace finwing::laws {

using Vec3 = Eigen::Vector3d;

// The fluid's load on one foil: lift and drag (3.15)-(3.16) at the
// quarter-chord point, the added-mass force (3.10) at the midpoint and the
// couple of the rotational damping (3.49) and the added mass.
struct FoilLoad {
  Vec3 f_qc_W = Vec3::Zero();    // f_L + f_D [N]
  Vec3 f_mid_W = Vec3::Zero();   // f_A [N]
  Vec3 couple_W = Vec3::Zero();  // tau_d + tau_A [N m]
};

// P = -(f_L + f_D).v_qc - f_A.v_mid - (tau_d + tau_A).omega [W]: minus the
// power of the fluid's load on the foil, so positive when the foil does
// work on the fluid (a swimmer's cost), negative when the fluid does work on
// the foil (a turbine, a glider's lift). v_qc_W, v_mid_W are the absolute
// velocities of the two points, omega_W the foil's angular velocity.
double FluidPower(const FoilLoad& load, const Vec3& v_qc_W, const Vec3& v_mid_W,
                  const Vec3& omega_W);

}  // namespace finwing::laws
