#include "plugins/foil_sensor/foil_sensor_plugin.h"

#include <algorithm>

#include "plugins/added_mass/added_mass_plugin.h"
#include "plugins/foil/foil_plugin.h"
#include "plugins/host/plugin_set.h"
#include "plugins/laws/fluid_power.h"

namespace finwing {
namespace {

void Put(const Eigen::Vector3d& v, mjtNum* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

// "body, fin1": the foil instances a foil sensor can name.
std::string FoilNames(const PluginSet& plugins) {
  std::string names;
  for (const FoilPlugin* f : plugins.All<FoilPlugin>()) {
    names += (names.empty() ? "" : ", ") + f->instance_name();
  }
  return names.empty() ? "none in the model" : names;
}

}  // namespace

const std::array<const char*, FoilSensorPlugin::kDim>&
FoilSensorPlugin::ValueNames() {
  static const std::array<const char*, kDim> names = {
      "lift_x",       "lift_y",     "lift_z",       "drag_x",
      "drag_y",       "drag_z",     "added_mass_x", "added_mass_y",
      "added_mass_z", "couple_x",   "couple_y",     "couple_z",
      "downwash_x",   "downwash_y", "downwash_z",   "power"};
  return names;
}

void FoilSensorPlugin::Init(const mjModel* m, Config& config,
                            const PluginSet& /*plugins*/) {
  where_ = config.where();
  foil_name_ = config.RequiredString(kFoil);
  config.Finish(Keys());
  for (int j = 0; j < m->nsensor; ++j) {
    if (m->sensor_type[j] == mjSENS_PLUGIN &&
        m->sensor_plugin[j] == instance_id()) {
      sensor_adr_.push_back(m->sensor_adr[j]);
    }
  }
}

void FoilSensorPlugin::Link(PluginSet& plugins) {
  // Linked, not initialised, against the foils: they may come after it.
  foil_ = plugins.Find<FoilPlugin>(foil_name_);
  if (!foil_) {
    throw ConfigError(where_ + ": key '" + kFoil + "': '" + foil_name_ +
                      "' is not a finwing.foil instance; expected one of: " +
                      FoilNames(plugins));
  }
  for (const AddedMassPlugin* am : plugins.All<AddedMassPlugin>()) {
    const auto& foils = am->foils();
    const auto it = std::find(foils.begin(), foils.end(), foil_);
    if (it != foils.end()) {
      added_mass_.emplace_back(am, static_cast<size_t>(it - foils.begin()));
    }
  }
}

void FoilSensorPlugin::Values(const mjData* d, mjtNum* out) const {
  const FoilPlugin::State& s = foil_->state();
  laws::FoilLoad load;
  load.f_qc_W = s.lift + s.drag;
  load.couple_W = s.damping_moment;
  for (const auto& [am, k] : added_mass_) {
    const laws::Wrench w = am->FoilReaction(d, k);
    load.f_mid_W += w.force;
    load.couple_W += w.moment;
  }
  Put(s.lift, out + kLift);
  Put(s.drag, out + kDrag);
  Put(load.f_mid_W, out + kAddedMassForce);
  Put(load.couple_W, out + kCouple);
  Put(s.downwash_qc, out + kDownwash);
  out[kPower] = laws::FluidPower(load, s.v_qc, s.v_mid, s.omega);
}

void FoilSensorPlugin::Compute(const mjModel* /*m*/, mjData* d,
                               Capability /*capability*/) {
  for (int adr : sensor_adr_) Values(d, d->sensordata + adr);
}

void FoilSensorPlugin::Describe(std::ostream& os) const {
  os << "  foil    = " << foil_name_ << "\n  values  = " << kDim
     << " (world frame): lift, drag, added-mass force [N], couple [N m], "
        "downwash [m/s] (x, y, z each), power to the fluid [W]\n";
}

}  // namespace finwing
