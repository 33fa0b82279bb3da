// The morphology of a multi-link fish (Sec. 3.2, 3.2.7, Fig. 3.14): a body
// and L peduncle/fin pairs, with masses, inertias, hydrodynamic coefficients,
// the fluid and the AM/DW switches of App. D.1. One description builds both
// the MJCF model (fish_generator.h) and the analytic model (runner/analytic).
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "plugins/config/config.h"

namespace finwing::fish {

struct Morphology {
  // Keys (same names in the finwing:morphology text and in TOML files).
  int links = 1;               // L >= 1
  double l0 = 1.0;             // overall length [m]
  double beta_b = 0.8;         // l_b / l0, (0, 1)
  std::vector<double> beta;    // beta_i: (l_p,i + l_f,i) / l0; sum 1 - beta_b
  std::vector<double> beta_f;  // beta_f,i: l_f,i / (l_p,i + l_f,i), (0, 1)
  double mass_body = 5;        // m_b [kg]
  std::vector<double> mass_peduncle;  // m_p,i [kg]
  std::vector<double> mass_fin;       // m_f,i [kg]
  // Moments of inertia about each link's midpoint [kg m^2]; absent: uniform
  // slender rod m l^2 / 12 (Sec. 4.2.1).
  std::optional<double> inertia_body;
  std::optional<std::vector<double>> inertia_peduncle;
  std::optional<std::vector<double>> inertia_fin;
  // Per foil: body first, then fin 1..L (peduncles are not foils).
  std::vector<double> cl;           // C_L [-]
  std::vector<double> cd;           // C_D [-]
  std::vector<double> cd_linear;    // C_D,linear [m/s]
  std::vector<double> c_gamma;      // C_Gamma [-] (downwash shed)
  std::vector<double> span;         // b [m]: forces per span (1 = per depth)
  std::vector<double> vortex_span;  // b_j of (3.20) [m], inf = 2-D (3.21)
  // Rotational damping b_d [N m s/rad] (3.49).
  double bd_body = 0;
  std::vector<double> bd_peduncle;
  std::vector<double> bd_fin;
  // Fluid.
  double density = 1000;                                        // rho [kg/m^3]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();           // v_inf [m/s]
  double viscosity = std::numeric_limits<double>::quiet_NaN();  // [m^2/s]
  // Switches (App. D.1) and the choices of docs/physics.md.
  bool added_mass = true;
  bool downwash = true;
  std::string downwash_form = "kutta";      // kutta | eq331
  std::string added_mass_form = "ellipse";  // ellipse | flat_plate

  // Derived.
  double body_length() const { return beta_b * l0; }
  double peduncle_length(int i) const;  // i = 0..L-1
  double fin_length(int i) const;
  double body_inertia() const;
  double peduncle_inertia(int i) const;
  double fin_inertia(int i) const;
  double total_mass() const;

  // Every key, in a canonical order.
  static std::vector<std::string> Keys();
  // Strict parse; checks sizes, ranges and sum(beta) = 1 - beta_b.
  static Morphology FromConfig(Config& config);
  // key=value form that FromConfig reads back exactly.
  std::string ToConfigString() const;
  // Validates the derived lengths and masses (throws ConfigError).
  void Check(const std::string& where) const;

  // The text set of Sec. 3.3 / 4.2.1 (docs/models.md), the default.
  static Morphology TextSet();
  // The code set of App. D.2.
  static Morphology AppendixSet();
  // Towards carangiform (L = 2) and anguilliform (L = 4) swimming (Fig.
  // 3.1); parameters documented in docs/models.md.
  static Morphology Carangiform();
  static Morphology Anguilliform();
};

// Reads a morphology file (TOML, keys as above; `preset = "text"` or
// "appendix" first fills the defaults the file then overrides).
Morphology LoadMorphologyFile(const std::string& path);
// Applies key=value overrides (e.g. from --set) over a morphology.
Morphology WithOverrides(const Morphology& base,
                         const std::map<std::string, std::string>& overrides,
                         const std::string& where);
// The presets' names: text, appendix, carangiform, anguilliform.
const std::vector<std::string>& PresetNames();
// "text, appendix, carangiform, anguilliform", for messages and help.
std::string PresetList();
// The named preset; nullopt for another name.
std::optional<Morphology> Preset(const std::string& name);
// The named preset; throws ConfigError "WHERE: expected one of {text,
// appendix, carangiform, anguilliform}, got 'NAME'" for another name.
Morphology PresetNamed(const std::string& name, const std::string& where);

}  // namespace finwing::fish
