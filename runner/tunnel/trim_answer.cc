#include "runner/tunnel/trim_answer.h"

#include <nlohmann/json.hpp>
#include <vector>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/output/provenance.h"
#include "runner/tunnel/trim.h"

namespace finwing::tunnel {
namespace {

double Field(const nlohmann::json& j, const char* key, const std::string& f) {
  if (!j.contains(key) || !j.at(key).is_number()) {
    throw ConfigError(f + ": missing the number model." + key);
  }
  return j.at(key).get<double>();
}

nlohmann::json ReadFits(const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(assets::ReadFile(file));
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.contains("model") || !j.contains("fits") || !j["fits"].is_array()) {
    throw ConfigError(file + ": not a fits.json of `finwing tunnel`");
  }
  return j;
}

// U from --speed, or from --re with the model's chord and viscosity.
double FlightSpeed(const TrimSettings& s, const TrimQuery& q) {
  if (std::isnan(s.speed) == std::isnan(s.re)) {
    throw ConfigError(
        "--speed / --re: give exactly one of the flight speed "
        "[m/s] and the Reynolds number");
  }
  if (!std::isnan(s.speed)) return s.speed;
  const double u = s.re * q.viscosity / q.chord;
  if (!(u > 0) || !std::isfinite(u)) {
    throw ConfigError("--re: must be positive");
  }
  return u;
}

// W from --weight, --mass-kg or the model's mass.
double Weight(const TrimSettings& s, const nlohmann::json& m,
              const std::string& file) {
  if (!std::isnan(s.weight) && !std::isnan(s.mass)) {
    throw ConfigError("--weight / --mass-kg: give at most one");
  }
  if (!std::isnan(s.weight)) return s.weight;
  if (!std::isnan(s.mass)) return s.mass * kStandardGravity;
  const double w = Field(m, "mass_kg", file) * kStandardGravity;
  if (!(w > 0) || !std::isfinite(w)) {
    throw ConfigError("--mass-kg: must be positive");
  }
  return w;
}

// The query from the settings and the model of fits.json.
TrimQuery Query(const TrimSettings& s, const nlohmann::json& m,
                const std::string& file) {
  TrimQuery q;
  q.area = Field(m, "area_m2", file);
  q.chord = Field(m, "chord_m", file);
  q.density = Field(m, "density_kg_m3", file);
  q.viscosity = Field(m, "viscosity_m2_s", file);
  q.speed = FlightSpeed(s, q);
  q.weight = Weight(s, m, file);
  return q;
}

void WriteAnswer(const std::string& path, const std::string& fits_file,
                 const TrimQuery& q, const TrimAnswer& a) {
  nlohmann::json sol = nlohmann::json::array();
  for (const auto& s : a.solutions) {
    sol.push_back({{"alpha_deg", s.alpha_deg},
                   {"freq_hz", s.freq_hz},
                   {"k", s.k},
                   {"CL", s.cl}});
  }
  nlohmann::json out = {{"provenance", output::Provenance()},
                        {"fits", fits_file},
                        {"weight_n", q.weight},
                        {"speed_m_s", q.speed},
                        {"re", a.re},
                        {"re_used", a.re_used},
                        {"cl_required", a.cl_required},
                        {"solutions", sol},
                        {"reason", a.reason}};
  assets::WriteFileAtomically(path, out.dump(2) + "\n");
}

}  // namespace

void AnswerTrim(const TrimSettings& s, std::ostream& report) {
  const std::string file = s.run + "/fits.json";
  const nlohmann::json j = ReadFits(file);
  const TrimQuery q = Query(s, j["model"], file);
  std::vector<Fit51> fits;
  for (size_t i = 0; i < j["fits"].size(); ++i) {
    fits.push_back(Fit51FromJson(j["fits"][i],
                                 file + ": fits[" + std::to_string(i) + "]"));
  }
  const TrimAnswer a = SolveTrim(fits, q);
  report << "trim: W = " << q.weight << " N at U = " << q.speed
         << " m/s (Re = " << a.re
         << "): lift = weight needs C_L = " << a.cl_required << "\n";
  if (a.re_used.size() == 2) {
    report << "  (5.1) interpolated linearly between the tested Re = "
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
  for (const auto& t : a.solutions) {
    report << "  alpha = " << t.alpha_deg << " deg, f = " << t.freq_hz
           << " Hz (k = " << t.k << "), C_L = " << t.cl << ", C_D = 0\n";
  }
  if (!s.out.empty()) WriteAnswer(s.out, file, q, a);
}

}  // namespace finwing::tunnel
