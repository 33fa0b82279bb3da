#include "plugins/damper/damper_plugin.h"

#include "plugins/host/named_body.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

void DamperPlugin::Init(const mjModel* m, Config& config,
                        const PluginSet& plugins) {
  plugins_ = &plugins;
  body_ = RequiredMovingBody(m, config, kBody, &body_name_);
  bd_ = config.RequiredNumber(kBd, Range::NonNegative(), "N m s/rad");
  config.Finish(Keys());
}

void DamperPlugin::Compute(const mjModel* m, mjData* d, Capability) {
  const mjtNum* r = d->xmat + 9 * body_;
  const Eigen::Vector3d e3(r[2], r[5], r[8]);
  const mjtNum* cvel = d->cvel + 6 * body_;
  const Eigen::Vector3d omega(cvel[0], cvel[1], cvel[2]);
  moment_ = -bd_ * omega.dot(e3) * e3;
  const mjtNum* p = d->xpos + 3 * body_;
  plugins_->wrenches().Add(m, d, body_, Eigen::Vector3d::Zero(), moment_,
                           Eigen::Vector3d(p[0], p[1], p[2]));
}

void DamperPlugin::Describe(std::ostream& os) const {
  os << "  body = " << body_name_ << "\n  bd   = " << bd_ << " N m s/rad\n";
}

}  // namespace finwing
