#include "plugins/balance/balance_plugin.h"

#include <cmath>
#include <numbers>

#include "plugins/foil/foil_list.h"
#include "plugins/host/plugin_set.h"

namespace finwing {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

Eigen::Vector3d SiteToWorld(const mjData* d, int site, const mjtNum* v) {
  const mjtNum* r = d->site_xmat + 9 * site;  // row-major, local -> world
  return Eigen::Vector3d(r[0] * v[0] + r[1] * v[1] + r[2] * v[2],
                         r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
                         r[6] * v[0] + r[7] * v[1] + r[8] * v[2]);
}

// sensordata[0..2] -= R^T v, R the site's orientation.
void SubtractInSiteFrame(const mjData* d, int site, const Eigen::Vector3d& v,
                         mjtNum* sensordata) {
  const mjtNum* r = d->site_xmat + 9 * site;
  for (int k = 0; k < 3; ++k) {
    sensordata[k] -= r[k] * v[0] + r[3 + k] * v[1] + r[6 + k] * v[2];
  }
}

}  // namespace

void BalancePlugin::Init(const mjModel* m, Config& config,
                         const PluginSet& /*plugins*/) {
  where_ = config.where();
  model_ = m;
  site_name_ = config.RequiredString(kSite);
  site_ = mj_name2id(m, mjOBJ_SITE, site_name_.c_str());
  if (site_ < 0) {
    throw ConfigError(config.KeyMessage(
        kSite, "no <site name=\"" + site_name_ + "\"> in the model"));
  }
  sting_ = m->site_bodyid[site_];
  if (sting_ == 0 || m->body_weldid[sting_] != 0) {
    throw ConfigError(config.KeyMessage(
        kSite, "site '" + site_name_ +
                   "' must be on the sting: a body welded to the world (no "
                   "joints between them), not the world body itself"));
  }
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_objtype[s] != mjOBJ_SITE || m->sensor_objid[s] != site_ ||
        (m->sensor_type[s] != mjSENS_FORCE &&
         m->sensor_type[s] != mjSENS_TORQUE)) {
      continue;
    }
    // The correction follows MuJoCo's reading; a clipped or delayed reading
    // would not be the one it corrects.
    if (m->sensor_cutoff[s] > 0 || m->sensor_historyadr[s] >= 0) {
      const char* name = mj_id2name(m, mjOBJ_SENSOR, s);
      throw ConfigError(config.KeyMessage(
          kSite, "sensor '" + std::string(name ? name : "unnamed") +
                     "' on the site has a cutoff, delay or history; the "
                     "balance corrects the plain reading, so give it none"));
    }
    if (m->sensor_type[s] == mjSENS_FORCE) force_adr_ = m->sensor_adr[s];
    if (m->sensor_type[s] == mjSENS_TORQUE) torque_adr_ = m->sensor_adr[s];
  }
  if (force_adr_ < 0) {
    throw ConfigError(config.KeyMessage(
        kSite, "no <force site=\"" + site_name_ + "\"/> sensor on the site"));
  }
  model_body_name_ = config.RequiredString(kModelBody);
  model_body_ = mj_name2id(m, mjOBJ_BODY, model_body_name_.c_str());
  if (model_body_ <= 0 || model_body_ == sting_ ||
      !InSubtree(m, model_body_, sting_) || m->body_weldid[model_body_] != 0) {
    throw ConfigError(config.KeyMessage(
        kModelBody, "'" + model_body_name_ +
                        "' must be a body below the sting, fixed to it (no "
                        "joints)"));
  }
  area_ = config.RequiredNumber(kArea, Range::Positive(), "m^2");
  chord_ = config.RequiredNumber(kChord, Range::Positive(), "m");
  const auto range = config.NumberList(kAlphaRangeDeg, {-20, 60}, 2,
                                       Range::Closed(-90, 90), "deg");
  if (!(range[0] < range[1])) {
    throw ConfigError(
        config.KeyMessage(kAlphaRangeDeg, "expected min,max with min < max"));
  }
  alpha_min_ = range[0] * kDeg;
  alpha_max_ = range[1] * kDeg;
  if (config.Has(kFoils)) foil_names_ = config.RequiredList(kFoils);
  config.Finish(Keys());
}

void BalancePlugin::Link(PluginSet& plugins) {
  foils_ = foil_names_.empty()
               ? plugins.All<FoilPlugin>()
               : FindFoils(plugins, foil_names_, where_, kFoils);
  for (const auto* foil : foils_) {
    if (!InSubtree(model_, foil->body(), sting_)) {
      throw ConfigError(where_ + ": key '" + kFoils + "': foil '" +
                        foil->instance_name() +
                        "' is not on the sting's subtree; the balance "
                        "cannot see it");
    }
  }
}

void BalancePlugin::Compute(const mjModel* /*m*/, mjData* d, Capability) {
  // cfrc_int of the sting lacks minus the foils' wrench (the foils' loads are
  // in qfrc_passive, not cfrc_ext): force and moment about the site [world].
  const Eigen::Vector3d p_site(d->site_xpos[3 * site_],
                               d->site_xpos[3 * site_ + 1],
                               d->site_xpos[3 * site_ + 2]);
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const FoilPlugin* foil : foils_) {
    const FoilPlugin::State& s = foil->state();
    const Eigen::Vector3d f = s.lift + s.drag;
    force += f;
    moment += s.damping_moment + (s.p_qc - p_site).cross(f);
  }
  SubtractInSiteFrame(d, site_, force, d->sensordata + force_adr_);
  if (torque_adr_ >= 0) {
    SubtractInSiteFrame(d, site_, moment, d->sensordata + torque_adr_);
  }
}

Eigen::Vector3d BalancePlugin::LoadForce(const mjData* d) const {
  return -SiteToWorld(d, site_, d->sensordata + force_adr_);
}

Eigen::Vector3d BalancePlugin::LoadMoment(const mjData* d) const {
  if (torque_adr_ < 0) return Eigen::Vector3d::Constant(std::nan(""));
  return -SiteToWorld(d, site_, d->sensordata + torque_adr_);
}

void BalancePlugin::Describe(std::ostream& os) const {
  const char* sting = mj_id2name(model_, mjOBJ_BODY, sting_);
  os << "  site       = " << site_name_ << " (sting body "
     << (sting ? sting : "unnamed") << ")\n"
     << "  sensors    = force at " << force_adr_ << ", torque at "
     << torque_adr_ << " (sensordata)\n"
     << "  model_body = " << model_body_name_ << "\n"
     << "  area       = " << area_ << " m^2\n"
     << "  chord      = " << chord_ << " m\n"
     << "  alpha      = [" << alpha_min_ / kDeg << ", " << alpha_max_ / kDeg
     << "] deg\n"
     << "  foils      = " << foils_.size() << "\n";
}

}  // namespace finwing
