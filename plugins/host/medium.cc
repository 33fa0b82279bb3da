#include "plugins/host/medium.h"

#include <cmath>

namespace finwing {

Medium Medium::FromConfig(Config& config) {
  Medium m;
  m.density = config.RequiredNumber(kDensity, Range::Positive(), "kg/m^3");
  const auto v =
      config.NumberList(kVelocity, {0.0, 0.0, 0.0}, 3, Range::Any(), "m/s");
  m.velocity = Eigen::Vector3d(v[0], v[1], v[2]);
  m.viscosity =
      config.Number(kViscosity, m.viscosity, Range::Positive(), "m^2/s");
  m.allow_mujoco_fluid = config.Bool(kAllowMujocoFluid, false);
  config.Finish(Keys());
  return m;
}

void Medium::Describe(std::ostream& os) const {
  os << "  density   = " << density << " kg/m^3\n"
     << "  velocity  = " << velocity[0] << ", " << velocity[1] << ", "
     << velocity[2] << " m/s\n"
     << "  viscosity = ";
  if (std::isnan(viscosity)) {
    os << "not set (Reynolds numbers unavailable)\n";
  } else {
    os << viscosity << " m^2/s\n";
  }
  if (allow_mujoco_fluid) os << "  MuJoCo's own fluid model also on\n";
}

}  // namespace finwing
