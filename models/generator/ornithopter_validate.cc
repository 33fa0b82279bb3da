// The ornithopter's design keys and Validate (ornithopter_generator.h):
// every parameter in its range, and how they fit together, the errors naming
// the key.
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "models/generator/ornithopter_generator.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::ornithopter {
namespace {

void Require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw ConfigError("ornithopter: key '" + key + "': " + what);
}

using D = OrnithopterDesign;

// "min,max" [deg] of the sting's range.
std::array<double, 2> ParseAngleRange(const std::string& text,
                                      const std::string& where) {
  const auto items = SplitList(text);
  std::array<double, 2> range{};
  for (size_t i = 0; i < items.size() && i < 2; ++i) {
    const auto v = ParseNumber(items[i], false);
    if (!v) break;
    range[i] = *v;
    if (i == 1 && items.size() == 2) return range;
  }
  throw ConfigError(where + ": expected min,max [deg], got '" + text + "'");
}

// Table 5.1, the planform, the force law, the masses and the twist.
void AddWingKeys(RequestKeys<D>& k) {
  k.Number(
       "span", [](D& d) -> double& { return d.span; }, "m", Range::Positive(),
       "Total span b (Table 5.1)")
      .Number(
          "mac", [](D& d) -> double& { return d.mac; }, "m", Range::Positive(),
          "Mean aerodynamic chord (Table 5.1)")
      .Number(
          "mass", [](D& d) -> double& { return d.mass; }, "kg",
          Range::Positive(), "Ornithopter mass W/g (Table 5.1)")
      .Number(
          "flap_up_deg", [](D& d) -> double& { return d.flap_up_deg; }, "deg",
          Range::Closed(0, 90), "Upstroke limit (Gamma)_max")
      .Number(
          "flap_down_deg", [](D& d) -> double& { return d.flap_down_deg; },
          "deg", Range::Closed(0, 90), "Downstroke limit (Gamma)_min")
      .NumberList(
          "chord_stations",
          [](D& d) -> std::vector<double>& { return d.chord_stations; }, 0, "",
          Range::Closed(0, 1), "Spanwise stations eta = y/(b/2) of the chords")
      .NumberList(
          "chord_shape",
          [](D& d) -> std::vector<double>& { return d.chord_shape; }, 0, "",
          Range::Any(), "Relative chords at the stations (scaled to the MAC)")
      .Whole(
          "elements", [](D& d) -> int& { return d.elements; }, 1, 100,
          "Blade elements per wing")
      .Choice(
          "law", [](D& d) -> std::string& { return d.law; },
          {"dickinson", "allen", "flat_plate"},
          "Force law of each foil (docs/ornithopter.md)")
      .Number(
          "cl", [](D& d) -> double& { return d.cl; }, "", Range::Closed(0, 100),
          "C_L (allen) or C_La (flat_plate)")
      .Number(
          "cd", [](D& d) -> double& { return d.cd; }, "", Range::Closed(0, 100),
          "C_D (allen) or the sin^2 term (flat_plate)")
      .Number(
          "cd0", [](D& d) -> double& { return d.cd0; }, "",
          Range::Closed(0, 100), "C_D0 of flat_plate")
      .Number(
          "cd_linear", [](D& d) -> double& { return d.cd_linear; }, "m/s",
          Range::NonNegative(), "C_D,linear of (3.16)")
      .Number(
          "wing_mass", [](D& d) -> double& { return d.wing_mass; }, "kg",
          Range::Positive(), "Mass of each wing")
      .Number(
          "spar_fraction", [](D& d) -> double& { return d.spar_fraction; }, "",
          {0, 1, true, true}, "Part of the wing mass on the spar")
      .Number(
          "tail_mass", [](D& d) -> double& { return d.tail_mass; }, "kg",
          Range::Positive(), "Tail mass")
      .Flag(
          "rigid", [](D& d) -> bool& { return d.rigid; },
          "No passive twist (rigid wings)")
      .Number(
          "twist_gj", [](D& d) -> double& { return d.twist_gj; }, "N m^2/rad",
          Range::Positive(), "Torsional rigidity GJ of the wing")
      .Number(
          "twist_beta", [](D& d) -> double& { return d.twist_beta; }, "s",
          Range::NonNegative(), "Twist damping, stiffness-proportional");
}

// The tail, the drive and the tunnel's test point.
void AddTailDriveTunnelKeys(RequestKeys<D>& k) {
  k.Flag(
       "tail", [](D& d) -> bool& { return d.tail; }, "A horizontal tail")
      .Number(
          "tail_span", [](D& d) -> double& { return d.tail_span; }, "m",
          Range::Positive(), "Tail span")
      .Number(
          "tail_chord", [](D& d) -> double& { return d.tail_chord; }, "m",
          Range::Positive(), "Tail chord")
      .Number(
          "tail_le_x", [](D& d) -> double& { return d.tail_le_x; }, "m",
          Range::Any(), "Tail leading edge, x from the wing root")
      .Whole(
          "tail_elements", [](D& d) -> int& { return d.tail_elements; }, 1, 20,
          "Tail foils")
      .Choice(
          "drive", [](D& d) -> std::string& { return d.drive; },
          {"sine", "rocker"}, "Flapping drive")
      .Number(
          "crank", [](D& d) -> double& { return d.rocker.crank; }, "m",
          Range::Any(), "Rocker drive: crank")
      .Number(
          "coupler", [](D& d) -> double& { return d.rocker.coupler; }, "m",
          Range::Any(), "Rocker drive: coupler")
      .Number(
          "rocker_arm", [](D& d) -> double& { return d.rocker.rocker; }, "m",
          Range::Any(), "Rocker drive: rocker arm on the spar")
      .Number(
          "ground", [](D& d) -> double& { return d.rocker.ground; }, "m",
          Range::Any(), "Rocker drive: crank axle to flapping hinge")
      .Number(
          "freq_hz", [](D& d) -> double& { return d.freq_hz; }, "Hz",
          {0, 1000, true, false}, "Flapping frequency")
      .Number(
          "alpha_deg", [](D& d) -> double& { return d.alpha_deg; }, "deg",
          Range::Closed(-90, 90),
          "Angle of attack of the sting, within its range")
      .Parsed<std::array<double, 2>>(
          "alpha_range_deg",
          [](D& d) -> std::array<double, 2>& { return d.alpha_range_deg; },
          ParseAngleRange,
          [](const std::array<double, 2>& range) -> std::optional<std::string> {
            return FormatNumber(range[0]) + "," + FormatNumber(range[1]);
          },
          "min,max [deg] with -90 <= min < max <= 90", "The sting's range")
      .Number(
          "re", [](D& d) -> double& { return d.re; }, "", Range::Positive(),
          "Reynolds number U MAC / nu")
      .Number(
          "density", [](D& d) -> double& { return d.density; }, "kg/m^3",
          Range::Positive(), "Air density")
      .Number(
          "viscosity", [](D& d) -> double& { return d.viscosity; }, "m^2/s",
          Range::Positive(), "Kinematic viscosity")
      .Number(
          "timestep", [](D& d) -> double& { return d.timestep; }, "s",
          Range::Positive(), "Largest time step")
      .Text(
          "name", [](D& d) -> std::string& { return d.name; }, "Model name")
      .Flag(
          "foil_sensors", [](D& d) -> bool& { return d.foil_sensors; },
          "A finwing.foil_sensor per foil (docs/plugins.md)");
}

}  // namespace

const RequestKeys<OrnithopterDesign>& OrnithopterDesignKeys() {
  static const RequestKeys<D> keys = [] {
    RequestKeys<D> k("ornithopter");
    AddWingKeys(k);
    AddTailDriveTunnelKeys(k);
    return k;
  }();
  return keys;
}

void Validate(const OrnithopterDesign& d) {
  OrnithopterDesignKeys().Check(d);
  const std::string problem =
      PlanformProblem(Planform{d.span, d.chord_stations, d.chord_shape},
                      "ornithopter: keys 'chord_stations' and 'chord_shape'");
  if (!problem.empty()) throw ConfigError(problem);
  Require(d.mass > 2 * d.wing_mass + (d.tail ? d.tail_mass : 0), "mass",
          "the wings and the tail weigh more than the ornithopter (" +
              FormatNumber(d.mass) + " kg)");
  if (d.tail) {
    const double root_te = -d.planform().chords.front();
    Require(d.tail_le_x < root_te, "tail_le_x",
            "the tail's leading edge must lie behind the wing root's trailing "
            "edge (x < " +
                FormatNumber(root_te) + " m), got " +
                FormatNumber(d.tail_le_x));
  }
  if (d.drive == "rocker") {
    const std::string why = gait::CrankRockerProblem(d.rocker);
    if (!why.empty()) {
      throw ConfigError(
          "ornithopter: keys 'crank', 'coupler', 'rocker_arm' and 'ground': " +
          why);
    }
  }
  Require(d.alpha_range_deg[0] < d.alpha_range_deg[1] &&
              d.alpha_range_deg[0] >= -90 && d.alpha_range_deg[1] <= 90,
          "alpha_range_deg", "expected min,max with -90 <= min < max <= 90");
  Require(d.alpha_deg >= d.alpha_range_deg[0] &&
              d.alpha_deg <= d.alpha_range_deg[1],
          "alpha_deg",
          "expected an angle within the sting's range [" +
              FormatNumber(d.alpha_range_deg[0]) + ", " +
              FormatNumber(d.alpha_range_deg[1]) + "] deg, got " +
              FormatNumber(d.alpha_deg));
}

}  // namespace finwing::ornithopter
