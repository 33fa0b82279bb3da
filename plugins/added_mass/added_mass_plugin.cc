#include "plugins/added_mass/added_mass_plugin.h"

#include "plugins/host/kinematics.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

void AddedMassPlugin::Init(const mjModel* m, Config& config,
                           const PluginSet& plugins) {
  plugins_ = &plugins;
  where_ = config.where();
  rho_ = plugins.medium(where_).density;
  names_ = config.RequiredList(kFoils);
  const std::string form_name =
      config.Choice(kForm, "ellipse", {"ellipse", "flat_plate"});
  form_ = form_name == "flat_plate" ? laws::AddedMassForm::kFlatPlate
                                    : laws::AddedMassForm::kSlenderEllipse;
  config.Finish(Keys());
  normal_row_.resize(m->nv);
  spin_row_.resize(m->nv);
}

void AddedMassPlugin::Link(PluginSet& plugins) {
  for (const auto& name : names_) {
    auto* foil = plugins.Find<FoilPlugin>(name);
    if (!foil) {
      throw ConfigError(where_ + ": key '" + kFoils + "': '" + name +
                        "' is not a finwing.foil instance");
    }
    for (const auto* f : foils_) {
      if (f == foil) {
        throw ConfigError(where_ + ": key '" + kFoils + "': '" + name +
                          "' is listed twice");
      }
    }
    foils_.push_back(foil);
    added_.push_back(laws::FoilAddedMass(form_, rho_, foil->section().chord,
                                         foil->section().span));
  }
}

void AddedMassPlugin::Compute(const mjModel* m, mjData* d, Capability) {
  ApplyBiasForces(m, d);
}

void AddedMassPlugin::AddMassMatrix(const mjModel* m, const mjData* d,
                                    Eigen::MatrixXd* a) {
  if (chains_.size() != foils_.size()) {
    for (const auto* foil : foils_)
      chains_.push_back(DofChain(m, foil->body()));
  }
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < foils_.size(); ++k) {
    FoilPlugin* foil = foils_[k];
    foil->UpdateFrame(m, d);
    const auto& s = foil->state();
    // Rows of J_f on the dofs that move the foil: b2^T J_p (normal
    // translation) and e3^T J_r (spin), each J^T of a unit force or couple;
    // then J_f^T diag(m_A2, m_A3) J_f.
    const std::vector<int>& chain = chains_[k];
    for (int i : chain) normal_row_[i] = spin_row_[i] = 0;
    ApplyWrench(m, d, foil->body(), s.b2, zero, s.p_mid, normal_row_.data());
    ApplyWrench(m, d, foil->body(), zero, s.e3, s.p_mid, spin_row_.data());
    const laws::AddedMass& am = added_[k];
    for (int i : chain) {
      for (int j : chain) {
        (*a)(i, j) += am.m2 * normal_row_[i] * normal_row_[j] +
                      am.m3 * spin_row_[i] * spin_row_[j];
      }
    }
  }
}

void AddedMassPlugin::ApplyBiasForces(const mjModel* m, mjData* d) {
  const uint64_t evaluation = plugins_->evaluation();
  for (size_t k = 0; k < foils_.size(); ++k) {
    FoilPlugin* foil = foils_[k];
    foil->UpdateKinematics(m, d, evaluation);
    const auto& s = foil->state();
    Eigen::Vector3d a_bias, alpha_bias;
    BiasAcceleration(m, d, foil->body(), s.p_mid, &a_bias, &alpha_bias);
    const Eigen::Vector3d u = s.v_mid - s.flow_mid;  // -(3.11)
    laws::Wrench w = laws::AddedMassBiasWrench(added_[k], s.b2, s.e3, u,
                                               s.omega, a_bias, alpha_bias);
    ApplyWrench(m, d, foil->body(), w.force, w.moment, s.p_mid,
                d->qfrc_passive);
  }
}

void AddedMassPlugin::Describe(std::ostream& os) const {
  os << "  form = "
     << (form_ == laws::AddedMassForm::kFlatPlate ? "flat_plate"
                                                  : "ellipse (3.9)")
     << "\n";
  for (size_t k = 0; k < foils_.size(); ++k) {
    os << "  " << names_[k] << ": m_A2 = " << added_[k].m2
       << " kg, m_A3 = " << added_[k].m3 << " kg m^2 (times span)\n";
  }
}

}  // namespace finwing
