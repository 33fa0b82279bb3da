#include "plugins/host/medium.h"

#include <cmath>

#include "plugins/config/number_text.h"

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

void MediumPlugin::Reset() {
  if (mjtNum* s = state()) {
    for (int k = 0; k < 3; ++k) s[k] = medium_.velocity[k];
  }
}

Eigen::Vector3d MediumPlugin::velocity() const {
  const mjtNum* s = state();
  return s ? Eigen::Vector3d(s[0], s[1], s[2]) : medium_.velocity;
}

void MediumPlugin::SetVelocity(const Eigen::Vector3d& v_inf) {
  if (!v_inf.allFinite()) {
    throw ConfigError(where_ + ": key '" + Medium::kVelocity +
                      "': expected finite numbers [m/s], got " +
                      FormatNumber(v_inf.x()) + "," + FormatNumber(v_inf.y()) +
                      "," + FormatNumber(v_inf.z()));
  }
  mjtNum* s = state();
  if (!s) {
    throw ConfigError(where_ + ": the medium has no mjData to set");
  }
  for (int k = 0; k < 3; ++k) s[k] = v_inf[k];
}

void MediumPlugin::Describe(std::ostream& os) const {
  medium_.Describe(os);
  const Eigen::Vector3d v = velocity();
  if (v != medium_.velocity) {
    os << "  velocity set at run time: " << v[0] << ", " << v[1] << ", " << v[2]
       << " m/s\n";
  }
}

}  // namespace finwing
