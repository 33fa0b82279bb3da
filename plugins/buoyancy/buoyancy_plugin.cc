#include "plugins/buoyancy/buoyancy_plugin.h"

#include "plugins/host/named_body.h"
#include "plugins/host/plugin_set.h"
#include "plugins/laws/buoyancy.h"

namespace finwing {

void BuoyancyPlugin::Init(const mjModel* m, Config& config,
                          const PluginSet& plugins) {
  plugins_ = &plugins;
  body_ = RequiredMovingBody(m, config, kBody, &body_name_);
  volume_ = config.RequiredNumber(kVolume, Range::Positive(), "m^3");
  const std::vector<double> cob =
      config.NumberList(kCob, {0, 0, 0}, 0, Range::Any(), "m");
  if (cob.size() != 3) {
    throw ConfigError(config.KeyMessage(
        kCob,
        "expected 3 numbers x,y,z [m], got " + std::to_string(cob.size())));
  }
  p_BC_ = Eigen::Vector3d(cob[0], cob[1], cob[2]);
  rho_ = plugins.medium(config.where()).density;
  config.Finish(Keys());
}

void BuoyancyPlugin::Compute(const mjModel* m, mjData* d, Capability) {
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(
      d->xmat + 9 * body_);
  const Eigen::Map<const Eigen::Vector3d> p_WB(d->xpos + 3 * body_);
  const Eigen::Map<const Eigen::Vector3d> g_W(m->opt.gravity);
  force_W_ = laws::BuoyancyForce(rho_, volume_, g_W);
  plugins_->wrenches().Add(m, d, body_, force_W_, Eigen::Vector3d::Zero(),
                           p_WB + R_WB * p_BC_);
}

void BuoyancyPlugin::Describe(std::ostream& os) const {
  os << "  body   = " << body_name_ << "\n  volume = " << volume_
     << " m^3\n  cob    = " << p_BC_.transpose() << " m (body frame)\n"
     << "  rho    = " << rho_ << " kg/m^3 (medium)\n";
}

}  // namespace finwing
