// Validate (ornithopter_generator.h): every design parameter in its range,
// the errors naming the command-line option.
#include "models/generator/ornithopter_generator.h"

#include <cmath>
#include <string>
#include <utility>

#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::ornithopter {
namespace {

void Require(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw ConfigError(option + ": " + what);
}

void Positive(double v, const std::string& option, const std::string& unit) {
  Require(v > 0 && std::isfinite(v), option,
          "expected a positive number" + (unit.empty() ? "" : " in " + unit) +
              ", got " + FormatNumber(v));
}

}  // namespace

void Validate(const OrnithopterDesign& d) {
  Positive(d.span, "--span", "m");
  Positive(d.mac, "--mac", "m");
  Positive(d.mass, "--mass", "kg");
  Require(d.flap_up_deg >= 0 && d.flap_up_deg <= 90, "--flap-up-deg",
          "expected [0, 90] deg, got " + FormatNumber(d.flap_up_deg));
  Require(d.flap_down_deg >= 0 && d.flap_down_deg <= 90, "--flap-down-deg",
          "expected [0, 90] deg, got " + FormatNumber(d.flap_down_deg));
  const std::string problem =
      PlanformProblem(Planform{d.span, d.chord_stations, d.chord_shape},
                      "--chord-stations/--chord-shape");
  Require(problem.empty(), "--chord-shape", problem);
  Require(
      d.elements >= 1 && d.elements <= 100, "--elements",
      "expected a whole number in [1, 100], got " + std::to_string(d.elements));
  Require(d.law == "dickinson" || d.law == "allen" || d.law == "flat_plate",
          "--law",
          "expected dickinson, allen or flat_plate, got '" + d.law + "'");
  for (auto [v, option] :
       {std::pair{d.cl, "--cl"}, {d.cd, "--cd"}, {d.cd0, "--cd0"}}) {
    Require(v >= 0 && v <= 100, option,
            "expected a coefficient in [0, 100], got " + FormatNumber(v));
  }
  Require(d.cd_linear >= 0 && std::isfinite(d.cd_linear), "--cd-linear",
          "expected [0, inf) m/s, got " + FormatNumber(d.cd_linear));
  Positive(d.wing_mass, "--wing-mass", "kg");
  Require(d.spar_fraction > 0 && d.spar_fraction < 1, "--spar-fraction",
          "expected (0, 1), got " + FormatNumber(d.spar_fraction));
  Positive(d.tail_mass, "--tail-mass", "kg");
  Require(d.mass > 2 * d.wing_mass + (d.tail ? d.tail_mass : 0), "--mass",
          "the wings and the tail weigh more than the ornithopter (" +
              FormatNumber(d.mass) + " kg)");
  if (!d.rigid) {
    Positive(d.twist_gj, "--twist-gj", "N m^2/rad");
    Require(d.twist_beta >= 0 && std::isfinite(d.twist_beta), "--twist-beta",
            "expected [0, inf) s, got " + FormatNumber(d.twist_beta));
  }
  if (d.tail) {
    Positive(d.tail_span, "--tail-span", "m");
    Positive(d.tail_chord, "--tail-chord", "m");
    const double root_te = -d.planform().chords.front();
    Require(d.tail_le_x < root_te, "--tail-le-x",
            "the tail's leading edge must lie behind the wing root's trailing "
            "edge (x < " +
                FormatNumber(root_te) + " m), got " +
                FormatNumber(d.tail_le_x));
    Require(d.tail_elements >= 1 && d.tail_elements <= 20, "--tail-elements",
            "expected a whole number in [1, 20], got " +
                std::to_string(d.tail_elements));
  }
  Require(d.drive == "sine" || d.drive == "rocker", "--drive",
          "expected sine or rocker, got '" + d.drive + "'");
  if (d.drive == "rocker") {
    const std::string why = gait::CrankRockerProblem(d.rocker);
    Require(why.empty(), "--crank/--coupler/--rocker-arm/--ground", why);
  }
  Require(d.freq_hz > 0 && d.freq_hz <= 1000, "--freq-hz",
          "expected (0, 1000] Hz, got " + FormatNumber(d.freq_hz));
  Require(d.alpha_range_deg[0] < d.alpha_range_deg[1] &&
              d.alpha_range_deg[0] >= -90 && d.alpha_range_deg[1] <= 90,
          "--alpha-range-deg", "expected min,max with -90 <= min < max <= 90");
  Require(d.alpha_deg >= d.alpha_range_deg[0] &&
              d.alpha_deg <= d.alpha_range_deg[1],
          "--alpha-deg",
          "expected an angle within the sting's range [" +
              FormatNumber(d.alpha_range_deg[0]) + ", " +
              FormatNumber(d.alpha_range_deg[1]) + "] deg, got " +
              FormatNumber(d.alpha_deg));
  Positive(d.re, "--re", "");
  Positive(d.density, "--density", "kg/m^3");
  Positive(d.viscosity, "--viscosity", "m^2/s");
  Positive(d.timestep, "--timestep", "s");
}

}  // namespace finwing::ornithopter
