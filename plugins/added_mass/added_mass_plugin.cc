#include "plugins/added_mass/added_mass_plugin.h"

#include "plugins/foil/foil_list.h"
#include "plugins/host/kinematics.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

void AddedMassPlugin::Init(const mjModel* m, Config& config,
                           const PluginSet& plugins) {
  plugins_ = &plugins;
  where_ = config.where();
  rho_ = plugins.medium(where_).density;
  names_ = FoilNames(config, kFoils);
  const std::string form_name =
      config.Choice(kForm, "ellipse", {"ellipse", "flat_plate"});
  form_ = form_name == "flat_plate" ? laws::AddedMassForm::kFlatPlate
                                    : laws::AddedMassForm::kSlenderEllipse;
  config.Finish(Keys());
  nv_ = static_cast<size_t>(m->nv);
}

void AddedMassPlugin::Link(PluginSet& plugins) {
  foils_ = FindFoils(plugins, names_, where_, kFoils);
  for (const auto* foil : foils_) {
    added_.push_back(laws::FoilAddedMass(form_, rho_, foil->section().chord,
                                         foil->section().span));
    normal_rows_.emplace_back(nv_, 0.0);
    spin_rows_.emplace_back(nv_, 0.0);
  }
  bias_wrenches_.resize(foils_.size());
}

ExclusiveUses AddedMassPlugin::Exclusive() const {
  return {FoilObjects(names_), "act on",
          "its added mass would count twice; list each foil in one instance"};
}

void AddedMassPlugin::Compute(const mjModel* m, mjData* d, Capability) {
  ApplyBiasForces(m, d);
}

AddedMassPlugin::Projections AddedMassPlugin::FoilRows(const mjModel* m,
                                                       const mjData* d,
                                                       size_t k,
                                                       bool with_bias) {
  if (chains_.size() != foils_.size()) {
    for (const auto* foil : foils_)
      chains_.push_back(DofChain(m, foil->body()));
  }
  const FoilPlugin::State& s = foils_[k]->state();
  // cdof and cdof_dot are [angular; linear at subtree_com of the root]: the
  // point's velocity along b2 is (r x b2).angular + b2.linear. Local copies:
  // the rows written below cannot alias them.
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[foils_[k]->body()];
  const Eigen::Vector3d b2 = s.b2, e3 = s.e3;
  const Eigen::Vector3d r_x_b2 =
      (s.p_mid - Eigen::Vector3d(c[0], c[1], c[2])).cross(b2);
  const auto normal = [&](const mjtNum* axis) {
    return r_x_b2[0] * axis[0] + r_x_b2[1] * axis[1] + r_x_b2[2] * axis[2] +
           b2[0] * axis[3] + b2[1] * axis[4] + b2[2] * axis[5];
  };
  const auto spin = [&](const mjtNum* axis) {
    return e3[0] * axis[0] + e3[1] * axis[1] + e3[2] * axis[2];
  };
  mjtNum* normal_row = normal_rows_[k].data();
  mjtNum* spin_row = spin_rows_[k].data();
  mjtNum bias_acc[6] = {0, 0, 0, 0, 0, 0};  // sum of cdof_dot qvel
  for (int i : chains_[k]) {
    normal_row[i] = normal(d->cdof + 6 * i);
    spin_row[i] = spin(d->cdof + 6 * i);
    if (with_bias) {
      const mjtNum* axis_dot = d->cdof_dot + 6 * i;
      const mjtNum qvel = d->qvel[i];
      for (int j = 0; j < 6; ++j) bias_acc[j] += axis_dot[j] * qvel;
    }
  }
  return {normal(bias_acc), spin(bias_acc)};
}

void AddedMassPlugin::AddMassMatrix(const mjModel* m, const mjData* d,
                                    Eigen::MatrixXd* a) {
  // The rows of this evaluation's passive forces are at these positions,
  // except in the hooked stepper, which asks before the passive stage.
  const bool rows_current =
      rows_evaluation_ == plugins_->evaluation() && !plugins_->hooked();
  const auto nv = static_cast<size_t>(m->nv);
  mjtNum* a_data = a->data();
  for (size_t k = 0; k < foils_.size(); ++k) {
    if (!rows_current) {
      foils_[k]->UpdateFrame(m, d);
      FoilRows(m, d, k, /*with_bias=*/false);
    }
    // J_f^T diag(m_A2, m_A3) J_f on the dofs that move the foil.
    const mjtNum* normal_row = normal_rows_[k].data();
    const mjtNum* spin_row = spin_rows_[k].data();
    // The chain runs from the foil's last dof to the root: j after i in it
    // is j < i. Each pair once, mirrored.
    const double m2 = added_[k].m2, m3 = added_[k].m3;
    const std::vector<int>& chain = chains_[k];
    for (size_t p = 0; p < chain.size(); ++p) {
      const size_t i = static_cast<size_t>(chain[p]);
      const double n_i = m2 * normal_row[i], s_i = m3 * spin_row[i];
      a_data[i * nv + i] += n_i * normal_row[i] + s_i * spin_row[i];
      for (size_t q = p + 1; q < chain.size(); ++q) {
        const size_t j = static_cast<size_t>(chain[q]);
        const double a_ij = n_i * normal_row[j] + s_i * spin_row[j];
        a_data[i * nv + j] += a_ij;
        a_data[j * nv + i] += a_ij;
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
    // b2.a_bias of the midpoint: the bias of the spatial acceleration plus
    // the classical omega x v term; e3.alpha_bias is the spatial part's.
    const Projections bias = FoilRows(m, d, k, /*with_bias=*/true);
    const double a_bias_normal = bias.normal + s.b2.dot(s.omega.cross(s.v_mid));
    const Eigen::Vector3d u = s.v_mid - s.flow_mid;  // -(3.11)
    const laws::Wrench w = laws::AddedMassBiasWrench(
        added_[k], s.b2, s.e3, u, s.omega, a_bias_normal, bias.spin);
    plugins_->wrenches().Add(m, d, foil->body(), w.force, w.moment, s.p_mid);
    bias_wrenches_[k] = w;
  }
  rows_evaluation_ = evaluation;
}

laws::Wrench AddedMassPlugin::FoilReaction(const mjData* d, size_t k) const {
  if (k >= chains_.size()) return {};  // before the first evaluation
  double a_normal = 0, alpha_spin = 0;
  for (int i : chains_[k]) {
    a_normal += normal_rows_[k][i] * d->qacc[i];
    alpha_spin += spin_rows_[k][i] * d->qacc[i];
  }
  const FoilPlugin::State& s = foils_[k]->state();
  laws::Wrench w = laws::AddedMassAccelerationWrench(added_[k], s.b2, s.e3,
                                                     a_normal, alpha_spin);
  w.force += bias_wrenches_[k].force;
  w.moment += bias_wrenches_[k].moment;
  return w;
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
