#include "plugins/foil/foil_plugin.h"

#include "plugins/host/kinematics.h"
#include "plugins/host/plugin_set.h"

namespace finwing {
namespace {

const char* LawName(laws::ForceLaw law) {
  switch (law) {
    case laws::ForceLaw::kAllen:
      return "allen";
    case laws::ForceLaw::kFlatPlate:
      return "flat_plate";
    case laws::ForceLaw::kDickinson:
      return "dickinson";
  }
  return "?";
}

}  // namespace

void FoilPlugin::Init(const mjModel* m, Config& config,
                      const PluginSet& plugins) {
  plugins_ = &plugins;
  const Medium& medium = plugins.medium(config.where());
  site_name_ = config.RequiredString(kSite);
  site_ = mj_name2id(m, mjOBJ_SITE, site_name_.c_str());
  if (site_ < 0) {
    throw ConfigError(config.KeyMessage(
        kSite, "no <site name=\"" + site_name_ + "\"> in the model"));
  }
  body_ = m->site_bodyid[site_];
  if (body_ == 0) {
    throw ConfigError(config.KeyMessage(
        kSite, "site '" + site_name_ + "' is on the world body"));
  }
  section_.rho = medium.density;
  section_.chord = config.RequiredNumber(kChord, Range::Positive(), "m");
  section_.span = config.Number(kSpan, 1.0, Range::Positive(), "m");
  const std::string law =
      config.Choice(kLaw, "allen", {"allen", "flat_plate", "dickinson"});
  const Range coefficient = Range::Closed(0, 100);
  if (law == "allen") {
    section_.law = laws::ForceLaw::kAllen;
  } else if (law == "flat_plate") {
    section_.law = laws::ForceLaw::kFlatPlate;
  } else {
    section_.law = laws::ForceLaw::kDickinson;
  }
  if (section_.law != laws::ForceLaw::kDickinson) {
    section_.cl = config.RequiredNumber(kCl, coefficient, "");
    section_.cd = config.RequiredNumber(kCd, coefficient, "");
  }
  if (section_.law == laws::ForceLaw::kFlatPlate) {
    section_.cd0 = config.Number(kCd0, 0.0, coefficient, "");
  }
  section_.cd_linear =
      config.Number(kCdLinear, 0.0, Range::NonNegative(), "m/s");
  bd_ = config.Number(kBd, 0.0, Range::NonNegative(), "N m s/rad");
  config.Finish(Keys());
}

void FoilPlugin::Reset() {
  state_ = State();
  kinematics_evaluation_ = 0;
}

void FoilPlugin::UpdateFrame(const mjModel* /*m*/, const mjData* d) {
  const mjtNum* p = d->site_xpos + 3 * site_;
  const mjtNum* r = d->site_xmat + 9 * site_;  // row-major; columns = axes
  state_.p_qc = Eigen::Vector3d(p[0], p[1], p[2]);
  state_.b1 = Eigen::Vector3d(r[0], r[3], r[6]);
  state_.b2 = Eigen::Vector3d(r[1], r[4], r[7]);
  state_.e3 = Eigen::Vector3d(r[2], r[5], r[8]);
  state_.p_mid = state_.p_qc - 0.25 * section_.chord * state_.b1;
}

void FoilPlugin::UpdateKinematics(const mjModel* m, const mjData* d,
                                  uint64_t evaluation) {
  if (kinematics_evaluation_ == evaluation) return;
  kinematics_evaluation_ = evaluation;
  v_inf_ = plugins_->medium_velocity();
  UpdateFrame(m, d);
  PointVelocity(m, d, body_, state_.p_qc, &state_.v_qc, &state_.omega);
  state_.v_mid = state_.v_qc + state_.omega.cross(state_.p_mid - state_.p_qc);
  // No downwash until the downwash plugin (stage 0) sets it.
  SetDownwash(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

void FoilPlugin::SetDownwash(const Eigen::Vector3d& w_qc,
                             const Eigen::Vector3d& w_mid) {
  state_.downwash_qc = w_qc;
  state_.downwash_mid = w_mid;
  state_.flow_qc = v_inf_ + w_qc;               // (3.27)
  state_.flow_mid = v_inf_ + w_mid;             // (3.12)
  state_.v_rel = state_.flow_qc - state_.v_qc;  // (3.24), (3.28)
}

Eigen::Vector3d FoilPlugin::Circulation() const {
  return laws::Circulation(section_, state_.v_rel, state_.b1, state_.e3);
}

void FoilPlugin::Compute(const mjModel* m, mjData* d, Capability /*cap*/) {
  UpdateKinematics(m, d, plugins_->evaluation());
  const laws::FoilForces f =
      laws::ComputeFoilForces(section_, state_.v_rel, state_.b1, state_.e3);
  state_.lift = f.lift;
  state_.drag = f.drag;
  state_.damping_moment = -bd_ * state_.omega.dot(state_.e3) * state_.e3;
  plugins_->wrenches().Add(m, d, body_, f.lift + f.drag, state_.damping_moment,
                           state_.p_qc);
}

void FoilPlugin::AppendSwitchingValues(std::vector<double>* out) const {
  if (section_.law == laws::ForceLaw::kFlatPlate) return;  // smooth in v_rel
  out->push_back(state_.v_rel.cross(state_.b1).dot(state_.e3));
  if (section_.law == laws::ForceLaw::kDickinson) {
    out->push_back(state_.v_rel.dot(state_.b1));
  }
}

ExclusiveUses FoilPlugin::Exclusive() const {
  return {{"site '" + site_name_ + "'"},
          "sit on",
          "its force would count twice; give each foil a site of its own"};
}

void FoilPlugin::Describe(std::ostream& os) const {
  os << "  site      = " << site_name_ << " (quarter-chord point)\n"
     << "  law       = " << LawName(section_.law) << "\n"
     << "  chord     = " << section_.chord << " m\n"
     << "  span      = " << section_.span << " m\n";
  if (section_.law != laws::ForceLaw::kDickinson) {
    os << "  cl        = " << section_.cl << "\n"
       << "  cd        = " << section_.cd << "\n";
  }
  if (section_.law == laws::ForceLaw::kFlatPlate) {
    os << "  cd0       = " << section_.cd0 << "\n";
  }
  os << "  cd_linear = " << section_.cd_linear << " m/s\n"
     << "  bd        = " << bd_ << " N m s/rad\n";
}

}  // namespace finwing
