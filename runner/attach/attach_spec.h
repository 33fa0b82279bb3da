// What `finwing attach` adds to an MJCF model: the medium, foils on chosen
// bodies, the gait servo on chosen joints, the downwash, the added mass and
// buoyancy (docs/attach.md lists every key with its symbol, unit and range).
#pragma once

#include <toml++/toml.h>

#include <Eigen/Dense>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace finwing::attach {

// One foil: what is given; the rest is measured from the body's geom.
struct FoilSpec {
  std::string body;
  std::string geom;             // the geom measured; empty: largest volume
  std::optional<double> chord;  // l [m]
  std::optional<double> span;   // b [m]
  std::optional<Eigen::Vector3d> chord_axis_B;  // b1, TE -> LE, body frame
  std::optional<Eigen::Vector3d> span_axis_B;   // e3, body frame
  // finwing.foil keys other than site, chord and span, as text (law, cl,
  // cd, cd0, cd_linear, bd).
  std::map<std::string, std::string> coefficients;
};

struct BuoyancySpec {
  std::string body;
  std::vector<std::string> geoms;        // empty: all of the body's
  std::optional<double> volume;          // V [m^3]
  std::optional<Eigen::Vector3d> cob_B;  // centre of buoyancy [m]
};

struct GaitSpec {
  std::vector<std::string> joints;  // upstream (head) first
  // finwing.gait_servo gait keys as text (omega_hz, amp_deg, phase_deg, ...).
  std::map<std::string, std::string> keys;
  std::optional<double> wave_deg;  // phase_deg_i = -i wave_deg, i = 0..
  bool replace_actuators = true;   // false: refuse joints with actuators
};

struct AttachSpec {
  std::string label;      // the spec's file or name, in messages
  double density = 1000;  // rho [kg/m^3]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // v_inf [m/s]
  std::optional<double> viscosity = 1e-6;              // nu [m^2/s]
  bool keep_mujoco_fluid = false;            // keep <option density/viscosity>
  std::optional<Eigen::Vector3d> forward_W;  // decides leading edges
  bool all_foils = false;                    // every moving body with a geom
  FoilSpec foil_defaults;  // for all_foils, and below any FoilSpec
  std::map<std::string, FoilSpec> foil_overrides;  // by body, for all_foils
  std::vector<FoilSpec> foils;
  bool foil_sensors = true;  // a finwing.foil_sensor on every foil
  bool downwash = false;
  std::map<std::string, std::string> downwash_keys;  // c_gamma, form, ...
  bool added_mass = false;
  std::string added_mass_form;  // empty: the plugin's default
  std::optional<GaitSpec> gait;
  bool all_buoyancy = false;
  std::vector<BuoyancySpec> buoyancy;
};

// Reads a spec table (a TOML file's root, or a table built by a binding).
// `label` names it in messages. Throws ConfigError naming the label, the
// key and its valid range.
AttachSpec ParseAttachSpec(const toml::table& spec, const std::string& label);
// Reads and parses a TOML file.
AttachSpec ReadAttachSpec(const std::string& path);

// Named media for the command line: "water", "air".
void SetMedium(AttachSpec& spec, const std::string& name);
// Foils on "all" bodies or on a comma list of bodies, with the spec's
// [foils] coefficients (the command line's --foils).
void SetFoilBodies(AttachSpec& spec, const std::string& bodies);

}  // namespace finwing::attach
