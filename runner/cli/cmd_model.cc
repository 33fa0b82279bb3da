// finwing model fish | ornithopter: write the MJCF model of a multi-link
// fish from a morphology (preset, TOML file, key=value overrides), or of
// the Ch. 5 ornithopter in a wind tunnel from its design parameters (Table
// 5.1 defaults).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "models/files/fish_model_file.h"
#include "models/files/ornithopter_model_file.h"
#include "models/generator/morphology.h"
#include "runner/output/validators.h"

namespace finwing::cli {
namespace {

void Print(const mjcf::WrittenModel& model) {
  std::cout << model.text;
  std::cerr << model.report;
}

void AddFish(CLI::App& model) {
  auto* fish = model.add_subcommand(
      "fish", "A multi-link fish (Sec. 3.2) from a morphology (Fig. 3.14)");
  auto r = std::make_shared<fish::FishModelRequest>();
  fish->add_option("--preset", r->preset,
                   "text (Sec. 3.3, default) | appendix (App. D.2) | "
                   "carangiform (L=2) | anguilliform (L=4)")
      ->check(output::TextCheck(
          [](const std::string& name) {
            return fish::Preset(name).has_value();
          },
          [](const std::string& name) {
            return "--preset: expected text, appendix, carangiform or "
                   "anguilliform, got '" +
                   name + "'";
          }));
  fish->add_option("--morphology", r->morphology_file,
                   "TOML morphology file (keys of docs/models.md)");
  fish->add_option("--set", r->set,
                   "Morphology overrides key=value (e.g. beta_f=0.3,0.3)")
      ->expected(1, -1);
  fish->add_option("--gait", r->gait, "Default gait of the model, key=value")
      ->expected(1, -1);
  fish->add_flag_callback(
      "--no-added-mass", [r] { r->added_mass = false; },
      "AM switch off (App. D.1)");
  fish->add_flag_callback(
      "--no-downwash", [r] { r->downwash = false; },
      "DW switch off (App. D.1)");
  fish->add_flag_callback(
      "--no-foil-sensors", [r] { r->foil_sensors = false; },
      "No finwing.foil_sensor per foil (docs/plugins.md)");
  fish->add_option("--name", r->name, "Model name");
  fish->add_option("--timestep", r->timestep, "Time step [s]")
      ->check(CLI::PositiveNumber);
  fish->add_option("--integrator", r->integrator, "RK4 (default) | Euler");
  fish->add_flag_callback(
      "--no-meshes", [r] { r->meshes = false; },
      "Primitive geoms instead of generated meshes/NAME_*.obj");
  fish->add_option("--out", r->out, "Output file (default stdout)");
  fish->callback([r] { Print(fish::WriteFishModel(*r)); });
}

// The options as given, without --out, for the file's comment (so that the
// same options give the same file wherever it is written).
std::string GivenOptions(const CLI::App& cmd) {
  std::string text;
  for (const CLI::Option* opt : cmd.get_options()) {
    if (opt->count() == 0 || opt->get_name() == "--out" ||
        opt->get_name() == "--help") {
      continue;
    }
    text += " " + opt->get_name();
    const auto results = opt->results();
    if (opt->get_expected_max() == 0) continue;  // a flag
    std::string joined;
    for (const auto& r : results) joined += (joined.empty() ? "" : ",") + r;
    text += " " + joined;
  }
  return text;
}

// Table 5.1, the planform, the force law, the masses and the twist.
void AddWingOptions(CLI::App& cmd, ornithopter::OrnithopterDesign& d) {
  cmd.add_option("--span", d.span, "Total span b [m] (Table 5.1: 0.334)");
  cmd.add_option("--mac", d.mac, "Mean aerodynamic chord [m] (0.065)");
  cmd.add_option("--mass", d.mass, "Ornithopter mass W/g [kg] (0.013)");
  cmd.add_option("--flap-up-deg", d.flap_up_deg,
                 "Upstroke limit (Gamma)_max [deg] (35)");
  cmd.add_option("--flap-down-deg", d.flap_down_deg,
                 "Downstroke limit (Gamma)_min [deg] (20)");
  cmd.add_option("--chord-stations", d.chord_stations,
                 "Spanwise stations eta = y/(b/2) of the chords, 0 .. 1")
      ->delimiter(',');
  cmd.add_option("--chord-shape", d.chord_shape,
                 "Relative chords at the stations (scaled to the MAC)")
      ->delimiter(',');
  cmd.add_option("--elements", d.elements, "Blade elements per wing (8)");
  cmd.add_option("--law", d.law, "dickinson (default) | allen | flat_plate");
  cmd.add_option("--cl", d.cl, "C_L (allen) or C_La (flat_plate) (2 pi)");
  cmd.add_option("--cd", d.cd, "C_D (allen) or sin^2 term (flat_plate) (2)");
  cmd.add_option("--cd0", d.cd0, "C_D0 of flat_plate (0.02)");
  cmd.add_option("--cd-linear", d.cd_linear, "C_D,linear of (3.16) [m/s]");
  cmd.add_option("--wing-mass", d.wing_mass, "Mass of each wing [kg]");
  cmd.add_option("--spar-fraction", d.spar_fraction,
                 "Part of the wing mass on the spar (0.4)");
  cmd.add_option("--tail-mass", d.tail_mass, "Tail mass [kg]");
  cmd.add_flag("--rigid", d.rigid, "No passive twist (rigid wings)");
  cmd.add_option("--twist-gj", d.twist_gj,
                 "Torsional rigidity GJ of the wing [N m^2/rad] (5e-3)");
  cmd.add_option("--twist-beta", d.twist_beta,
                 "Twist damping, stiffness-proportional [s] (1e-3)");
}

// The tail, the drive and the tunnel's test point.
void AddTailDriveTunnelOptions(CLI::App& cmd,
                               ornithopter::OrnithopterModelRequest& r) {
  ornithopter::OrnithopterDesign& d = r.design;
  cmd.add_flag_callback(
      "--no-tail", [&d] { d.tail = false; }, "No horizontal tail");
  cmd.add_option("--tail-span", d.tail_span, "Tail span [m] (0.14)");
  cmd.add_option("--tail-chord", d.tail_chord, "Tail chord [m] (0.05)");
  cmd.add_option("--tail-le-x", d.tail_le_x,
                 "Tail leading edge, x from the wing root [m] (-0.13)");
  cmd.add_option("--tail-elements", d.tail_elements, "Tail foils (2)");
  cmd.add_option("--drive", d.drive, "sine (default) | rocker");
  cmd.add_option("--crank", d.rocker.crank, "Rocker drive: crank [m]");
  cmd.add_option("--coupler", d.rocker.coupler, "Rocker drive: coupler [m]");
  cmd.add_option("--rocker-arm", d.rocker.rocker,
                 "Rocker drive: rocker arm on the spar [m]");
  cmd.add_option("--ground", d.rocker.ground,
                 "Rocker drive: crank axle to flapping hinge [m]");
  cmd.add_option("--freq-hz", d.freq_hz, "Flapping frequency [Hz] (12)");
  cmd.add_option("--alpha-deg", d.alpha_deg,
                 "Angle of attack of the sting [deg] (10)");
  cmd.add_option("--alpha-range-deg", r.alpha_range_deg,
                 "The sting's range min,max [deg] (-20,60)")
      ->delimiter(',');
  cmd.add_option("--re", d.re, "Reynolds number U MAC / nu (13000)");
  cmd.add_option("--density", d.density, "Air density [kg/m^3] (1.225)");
  cmd.add_option("--viscosity", d.viscosity,
                 "Kinematic viscosity [m^2/s] (1.5e-5)");
  cmd.add_option("--timestep", d.timestep, "Largest time step [s] (5e-4)");
  cmd.add_option("--name", d.name, "Model name");
  cmd.add_flag_callback(
      "--no-foil-sensors", [&d] { d.foil_sensors = false; },
      "No finwing.foil_sensor per foil (docs/plugins.md)");
  cmd.add_option("--out", r.out, "Output file (default stdout)");
}

void AddOrnithopter(CLI::App& model) {
  auto* cmd = model.add_subcommand(
      "ornithopter",
      "The Ch. 5 ornithopter on a sting in a wind tunnel (Table 5.1)");
  auto r = std::make_shared<ornithopter::OrnithopterModelRequest>();
  AddWingOptions(*cmd, r->design);
  AddTailDriveTunnelOptions(*cmd, *r);
  cmd->callback([r, cmd] {
    ornithopter::OrnithopterModelRequest request = *r;
    request.design.comment = "finwing model ornithopter" + GivenOptions(*cmd);
    Print(ornithopter::WriteOrnithopterModel(request));
  });
}

}  // namespace

void AddModelCommand(CLI::App& app) {
  auto* model = app.add_subcommand("model", "Write MJCF models");
  model->require_subcommand(1);
  AddFish(*model);
  AddOrnithopter(*model);
}

}  // namespace finwing::cli
