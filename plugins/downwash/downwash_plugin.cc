#include "plugins/downwash/downwash_plugin.h"

#include <cmath>

#include "plugins/foil/foil_list.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

void DownwashPlugin::Init(const mjModel* /*m*/, Config& config,
                          const PluginSet& plugins) {
  plugins_ = &plugins;
  where_ = config.where();
  names_ = FoilNames(config, kFoils);
  const size_t n = names_.size();
  c_gamma_ = config.NumberList(kCGamma, std::vector<double>(n, 1.0), n,
                               Range::NonNegative(), "");
  span_given_ = config.Has(kVortexSpan);
  vortex_span_ = config.NumberList(kVortexSpan, {}, n, Range::Positive(), "m",
                                   /*allow_inf=*/true);
  const std::string form_name =
      config.Choice(kForm, "kutta", {"kutta", "eq331"});
  form_ = form_name == "eq331" ? laws::DownwashForm::kEquation331
                               : laws::DownwashForm::kKuttaBiotSavart;
  if (config.Has(kReceivers)) receiver_names_ = config.RequiredList(kReceivers);
  config.Finish(Keys());
}

void DownwashPlugin::Link(PluginSet& plugins) {
  foils_ = FindFoils(plugins, names_, where_, kFoils);
  if (!span_given_) {
    for (const auto* f : foils_) vortex_span_.push_back(f->section().span);
  }
  gamma_.assign(foils_.size(), Eigen::Vector3d::Zero());
  receives_.assign(foils_.size(), receiver_names_.empty() ? 1 : 0);
  for (const auto& name : receiver_names_) {
    size_t k = 0;
    while (k < names_.size() && names_[k] != name) ++k;
    if (k == names_.size()) {
      throw ConfigError(where_ + ": key '" + kReceivers + "': '" + name +
                        "' is not one of the foils in '" + kFoils + "'");
    }
    receives_[k] = 1;
  }
  // A foil's circulation matters only to the receivers behind it.
  sheds_.assign(foils_.size(), 0);
  bool receiver_behind = false;
  for (size_t i = foils_.size(); i-- > 0;) {
    sheds_[i] = receiver_behind;
    receiver_behind = receiver_behind || receives_[i];
  }
}

ExclusiveUses DownwashPlugin::Exclusive() const {
  return {FoilObjects(names_), "act on",
          "each would replace the other's downwash on it; list the foils of "
          "one wake in one instance"};
}

void DownwashPlugin::Compute(const mjModel* m, mjData* d,
                             Capability /*capability*/) {
  const uint64_t evaluation = plugins_->evaluation();
  for (size_t i = 0; i < foils_.size(); ++i) {
    FoilPlugin* foil = foils_[i];
    foil->UpdateKinematics(m, d, evaluation);
    Eigen::Vector3d w_qc = Eigen::Vector3d::Zero();
    Eigen::Vector3d w_mid = Eigen::Vector3d::Zero();
    for (size_t j = 0; receives_[i] && j < i; ++j) {
      const Eigen::Vector3d& p_j = foils_[j]->state().p_qc;
      w_qc += laws::InducedVelocity(foil->state().p_qc - p_j, gamma_[j],
                                    c_gamma_[j], vortex_span_[j], form_);
      w_mid += laws::InducedVelocity(foil->state().p_mid - p_j, gamma_[j],
                                     c_gamma_[j], vortex_span_[j], form_);
    }
    foil->SetDownwash(w_qc, w_mid);
    if (sheds_[i]) gamma_[i] = foil->Circulation();
  }
}

void DownwashPlugin::Describe(std::ostream& os) const {
  os << "  form        = "
     << (form_ == laws::DownwashForm::kEquation331 ? "eq331 (3.31)"
                                                   : "kutta (3.19)+(3.20)")
     << "\n";
  for (size_t i = 0; i < names_.size(); ++i) {
    os << "  foil " << i << " = " << names_[i] << ": c_gamma = " << c_gamma_[i]
       << ", vortex_span = " << vortex_span_[i] << " m"
       << (receives_[i] ? "" : ", sheds only") << "\n";
  }
}

}  // namespace finwing
