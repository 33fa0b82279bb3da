// Added mass of foils (Sec. 3.2.2.1, (3.9)-(3.13)). Class name "added_mass".
// Per foil, in its frame at its midpoint: nothing along the chord, m_A2 along
// the normal, m_A3 about the span axis, times the span. The velocity part
// (Kirchhoff's equations with the relative velocity to the local flow, free
// stream plus downwash, (3.11)) enters qfrc_passive here; the acceleration
// part -J^T A J qacc is supplied by the acceleration solver
// (plugins/host/accelerations.h), which makes it exact under plain mj_step.
// MuJoCo plugin "finwing.added_mass":
//   <instance name="added_mass"><config key="foils" value="body,fin1"/>
#pragma once

#include <vector>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/plugin.h"
#include "plugins/laws/added_mass.h"

namespace finwing {

class AddedMassPlugin : public Plugin, public AccelerationForce {
 public:
  // Foil instance names. Required. Peduncles are not foils: they have none.
  static constexpr const char* kFoils = "foils";
  // ellipse: (3.9) as printed (default); flat_plate: semi-chord l/2.
  static constexpr const char* kForm = "form";

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  void Link(PluginSet& plugins) override;
  ExclusiveUses Exclusive() const override;
  static std::vector<std::string> Keys() { return {kFoils, kForm}; }
  static constexpr unsigned kCapabilities = kPassive;
  unsigned Capabilities() const override { return kCapabilities; }
  int Stage() const override { return 2; }
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;
  // J_f^T diag(0, m_A2, m_A3) J_f summed over the foils, (3.10).
  void AddMassMatrix(const mjModel* m, const mjData* d,
                     Eigen::MatrixXd* a) override;

  const std::vector<FoilPlugin*>& foils() const { return foils_; }
  const std::vector<laws::AddedMass>& coefficients() const { return added_; }
  laws::AddedMassForm form() const { return form_; }
  // The fluid's whole reaction on foil k of the last passive evaluation, at
  // its midpoint (the moment about it): the velocity part put into
  // qfrc_passive plus the acceleration part -A J_f qacc at d->qacc, (3.10).
  // Valid after the acceleration stage of the same evaluation.
  laws::Wrench FoilReaction(const mjData* d, size_t k) const;

 private:
  struct Projections {
    double normal = 0;  // along b2 at the midpoint
    double spin = 0;    // about e3
  };
  // Fills normal_rows_[k] and spin_rows_[k] on foil k's dof chain with its
  // Jacobian rows b2.J_p(p_mid) and e3.J_r and, `with_bias`, returns the same
  // projections of the velocity-dependent acceleration J_dot qvel (without
  // the point's omega x v). Needs the foil's frame updated.
  Projections FoilRows(const mjModel* m, const mjData* d, size_t k,
                       bool with_bias);
  void ApplyBiasForces(const mjModel* m, mjData* d);

  std::vector<std::string> names_;
  laws::AddedMassForm form_ = laws::AddedMassForm::kSlenderEllipse;
  std::string where_;
  double rho_ = 0;
  const PluginSet* plugins_ = nullptr;
  std::vector<FoilPlugin*> foils_;
  std::vector<laws::AddedMass> added_;
  std::vector<std::vector<int>> chains_;  // the dofs that move each foil
  size_t nv_ = 0;
  std::vector<std::vector<mjtNum>> normal_rows_, spin_rows_;  // per foil
  std::vector<laws::Wrench> bias_wrenches_;  // per foil, at the midpoint
  uint64_t rows_evaluation_ = 0;  // the evaluation the rows belong to
};

}  // namespace finwing
