// finwing trim RUN --speed U --mass-kg m: the angle of attack and flapping
// frequency of steady, straight and level flight from the fitted model (5.1)
// of a tunnel run (Sec. 5.2), or why there is none in the tested range.
#include <cmath>
#include <iostream>
#include <memory>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/cli/commands.h"
#include "runner/output/provenance.h"
#include "runner/tunnel/trim.h"

namespace finwing::cli {
namespace {

constexpr double kGravity = 9.80665;  // standard gravity [m/s^2]

struct TrimOptions {
  std::string run;
  double speed = std::nan("");
  double re = std::nan("");
  double weight = std::nan("");
  double mass = std::nan("");
  std::string out;
};

double Field(const nlohmann::json& j, const char* key, const std::string& f) {
  if (!j.contains(key) || !j.at(key).is_number()) {
    throw ConfigError(f + ": missing the number model." + key);
  }
  return j.at(key).get<double>();
}

void TrimCommand(const TrimOptions& o) {
  const std::string file = o.run + "/fits.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(assets::ReadFile(file));
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.contains("model") || !j.contains("fits") || !j["fits"].is_array()) {
    throw ConfigError(file + ": not a fits.json of `finwing tunnel`");
  }
  const auto& m = j["model"];
  tunnel::TrimQuery q;
  q.area = Field(m, "area_m2", file);
  q.chord = Field(m, "chord_m", file);
  q.density = Field(m, "density_kg_m3", file);
  q.viscosity = Field(m, "viscosity_m2_s", file);
  if (std::isnan(o.speed) == std::isnan(o.re)) {
    throw ConfigError(
        "--speed / --re: give exactly one of the flight speed "
        "[m/s] and the Reynolds number");
  }
  q.speed = std::isnan(o.speed) ? o.re * q.viscosity / q.chord : o.speed;
  if (!(q.speed > 0) || !std::isfinite(q.speed)) {
    throw ConfigError(std::string(std::isnan(o.speed) ? "--re" : "--speed") +
                      ": must be positive");
  }
  if (!std::isnan(o.weight) && !std::isnan(o.mass)) {
    throw ConfigError("--weight / --mass-kg: give at most one");
  }
  q.weight = !std::isnan(o.weight) ? o.weight
             : !std::isnan(o.mass) ? o.mass * kGravity
                                   : Field(m, "mass_kg", file) * kGravity;
  if (!(q.weight > 0) || !std::isfinite(q.weight)) {
    throw ConfigError(
        std::string(!std::isnan(o.weight) ? "--weight" : "--mass-kg") +
        ": must be positive");
  }
  std::vector<tunnel::Fit51> fits;
  for (size_t i = 0; i < j["fits"].size(); ++i) {
    fits.push_back(tunnel::Fit51FromJson(
        j["fits"][i], file + ": fits[" + std::to_string(i) + "]"));
  }
  const tunnel::TrimAnswer a = tunnel::SolveTrim(fits, q);
  std::cout << "trim: W = " << q.weight << " N at U = " << q.speed
            << " m/s (Re = " << a.re
            << "): lift = weight needs C_L = " << a.cl_required << "\n";
  if (a.re_used.size() == 2) {
    std::cout << "  (5.1) interpolated linearly between the tested Re = "
              << a.re_used[0] << " and " << a.re_used[1] << "\n";
  }
  // No trim is no answer to the question asked: an error (nothing written),
  // so that a script does not take the run for a trimmed one.
  if (a.solutions.empty()) {
    throw ConfigError(file +
                      ": no steady, straight, level flight in the tested "
                      "range: " +
                      a.reason);
  }
  nlohmann::json sol = nlohmann::json::array();
  for (const auto& s : a.solutions) {
    std::cout << "  alpha = " << s.alpha_deg << " deg, f = " << s.freq_hz
              << " Hz (k = " << s.k << "), C_L = " << s.cl << ", C_D = 0\n";
    sol.push_back({{"alpha_deg", s.alpha_deg},
                   {"freq_hz", s.freq_hz},
                   {"k", s.k},
                   {"CL", s.cl}});
  }
  if (!o.out.empty()) {
    nlohmann::json out = {{"provenance", output::Provenance()},
                          {"fits", file},
                          {"weight_n", q.weight},
                          {"speed_m_s", q.speed},
                          {"re", a.re},
                          {"re_used", a.re_used},
                          {"cl_required", a.cl_required},
                          {"solutions", sol},
                          {"reason", a.reason}};
    assets::WriteFileAtomically(o.out, out.dump(2) + "\n");
  }
}

}  // namespace

void AddTrimCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "trim",
      "Angle of attack and flapping frequency of level flight from "
      "a tunnel run's model (5.1)");
  auto o = std::make_shared<TrimOptions>();
  cmd->add_option("run", o->run, "Output folder of `finwing tunnel`")
      ->required();
  cmd->add_option("--speed", o->speed, "Flight speed U [m/s]");
  cmd->add_option("--re", o->re, "Or the Reynolds number U c / nu");
  cmd->add_option("--weight", o->weight, "Weight W [N]");
  cmd->add_option("--mass-kg", o->mass,
                  "Or the mass [kg] (default: the model's mass)");
  cmd->add_option("--out", o->out, "Also write the answer as JSON");
  cmd->callback([o] { TrimCommand(*o); });
}

}  // namespace finwing::cli
