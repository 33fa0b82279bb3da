// finwing model ornithopter: write the MJCF model of the Ch. 5 ornithopter
// in a wind tunnel from its design parameters (Table 5.1 defaults).
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

#include "assets/output_file.h"
#include "models/generator/ornithopter_generator.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "runner/cli/commands.h"

namespace finwing::cli {
namespace {

struct OrnithopterOptions {
  ornithopter::OrnithopterDesign design;
  std::vector<double> alpha_range;
  bool no_tail = false;
  std::string out;
};

void RunOrnithopter(OrnithopterOptions o, const std::string& command) {
  auto& d = o.design;
  if (!o.alpha_range.empty()) {
    if (o.alpha_range.size() != 2) {
      throw ConfigError("--alpha-range-deg: expected min,max");
    }
    d.alpha_range_deg = {o.alpha_range[0], o.alpha_range[1]};
  }
  d.tail = !o.no_tail;
  d.comment = command;
  const std::string xml = ornithopter::OrnithopterMjcf(d);
  // The model must load, plugins included, before it is written.
  auto sim = Simulation::FromXml(xml, o.out.empty() ? "<generated>" : o.out);
  const auto* servo = sim->plugins().Find<GaitServoPlugin>(ornithopter::kServo);
  const double amp = servo->gait().amplitude.front();
  const double mean = servo->gait().mean.front();
  if (o.out.empty() || o.out == "-") {
    std::cout << xml;
    return;
  }
  assets::WriteFileAtomically(o.out, xml);
  const auto p = d.planform();
  constexpr double kDeg = 180 / std::numbers::pi;
  std::cerr << "wrote " << o.out << " (S = " << p.Area()
            << " m^2, MAC = " << p.MeanAerodynamicChord() << " m, "
            << d.elements << " elements per wing, "
            << (d.rigid ? "rigid" : "twisting") << ", law " << d.law
            << ", drive " << d.drive << ": flapping " << (mean - amp) * kDeg
            << " .. " << (mean + amp) * kDeg << " deg)\n";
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

}  // namespace

void AddOrnithopterModelCommand(CLI::App& model) {
  auto* cmd = model.add_subcommand(
      "ornithopter",
      "The Ch. 5 ornithopter on a sting in a wind tunnel (Table 5.1)");
  auto o = std::make_shared<OrnithopterOptions>();
  auto& d = o->design;
  cmd->add_option("--span", d.span, "Total span b [m] (Table 5.1: 0.334)");
  cmd->add_option("--mac", d.mac, "Mean aerodynamic chord [m] (0.065)");
  cmd->add_option("--mass", d.mass, "Ornithopter mass W/g [kg] (0.013)");
  cmd->add_option("--flap-up-deg", d.flap_up_deg,
                  "Upstroke limit (Gamma)_max [deg] (35)");
  cmd->add_option("--flap-down-deg", d.flap_down_deg,
                  "Downstroke limit (Gamma)_min [deg] (20)");
  cmd->add_option("--chord-stations", d.chord_stations,
                  "Spanwise stations eta = y/(b/2) of the chords, 0 .. 1")
      ->delimiter(',');
  cmd->add_option("--chord-shape", d.chord_shape,
                  "Relative chords at the stations (scaled to the MAC)")
      ->delimiter(',');
  cmd->add_option("--elements", d.elements, "Blade elements per wing (8)");
  cmd->add_option("--law", d.law, "dickinson (default) | allen | flat_plate");
  cmd->add_option("--cl", d.cl, "C_L (allen) or C_La (flat_plate) (2 pi)");
  cmd->add_option("--cd", d.cd, "C_D (allen) or sin^2 term (flat_plate) (2)");
  cmd->add_option("--cd0", d.cd0, "C_D0 of flat_plate (0.02)");
  cmd->add_option("--cd-linear", d.cd_linear, "C_D,linear of (3.16) [m/s]");
  cmd->add_option("--wing-mass", d.wing_mass, "Mass of each wing [kg]");
  cmd->add_option("--spar-fraction", d.spar_fraction,
                  "Part of the wing mass on the spar (0.4)");
  cmd->add_option("--tail-mass", d.tail_mass, "Tail mass [kg]");
  cmd->add_flag("--rigid", d.rigid, "No passive twist (rigid wings)");
  cmd->add_option("--twist-gj", d.twist_gj,
                  "Torsional rigidity GJ of the wing [N m^2/rad] (5e-3)");
  cmd->add_option("--twist-beta", d.twist_beta,
                  "Twist damping, stiffness-proportional [s] (1e-3)");
  cmd->add_flag("--no-tail", o->no_tail, "No horizontal tail");
  cmd->add_option("--tail-span", d.tail_span, "Tail span [m] (0.14)");
  cmd->add_option("--tail-chord", d.tail_chord, "Tail chord [m] (0.05)");
  cmd->add_option("--tail-le-x", d.tail_le_x,
                  "Tail leading edge, x from the wing root [m] (-0.13)");
  cmd->add_option("--tail-elements", d.tail_elements, "Tail foils (2)");
  cmd->add_option("--drive", d.drive, "sine (default) | rocker");
  cmd->add_option("--crank", d.rocker.crank, "Rocker drive: crank [m]");
  cmd->add_option("--coupler", d.rocker.coupler, "Rocker drive: coupler [m]");
  cmd->add_option("--rocker-arm", d.rocker.rocker,
                  "Rocker drive: rocker arm on the spar [m]");
  cmd->add_option("--ground", d.rocker.ground,
                  "Rocker drive: crank axle to flapping hinge [m]");
  cmd->add_option("--freq-hz", d.freq_hz, "Flapping frequency [Hz] (12)");
  cmd->add_option("--alpha-deg", d.alpha_deg,
                  "Angle of attack of the sting [deg] (10)");
  cmd->add_option("--alpha-range-deg", o->alpha_range,
                  "The sting's range min,max [deg] (-20,60)")
      ->delimiter(',');
  cmd->add_option("--re", d.re, "Reynolds number U MAC / nu (13000)");
  cmd->add_option("--density", d.density, "Air density [kg/m^3] (1.225)");
  cmd->add_option("--viscosity", d.viscosity,
                  "Kinematic viscosity [m^2/s] (1.5e-5)");
  cmd->add_option("--timestep", d.timestep, "Largest time step [s] (5e-4)");
  cmd->add_option("--name", d.name, "Model name");
  cmd->add_option("--out", o->out, "Output file (default stdout)");
  cmd->callback([o, cmd] {
    RunOrnithopter(*o, "finwing model ornithopter" + GivenOptions(*cmd));
  });
}

}  // namespace finwing::cli
