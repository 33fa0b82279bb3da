#include "runner/compare/accuracy_grid.h"

#include <cstdio>
#include <iterator>
#include <memory>
#include <regex>
#include <sstream>

#include "assets/output_file.h"
#include "models/generator/fish_generator.h"
#include "plugins/config/number_text.h"
#include "plugins/gait/gait.h"
#include "plugins/host/registry.h"
#include "runner/output/paths.h"
#include "runner/output/provenance.h"
#include "runner/sweep/axis.h"
#include "runner/sweep/journal.h"

namespace finwing::compare {
namespace {

// App. D.2's grid (experiments/appendix_d2.toml), 10 x 10.
constexpr const char* kFrequencies = "1:40:10";  // omega_hz [Hz]
constexpr const char* kAmplitudes = "5:55:10";   // amp_deg [deg]
constexpr double kMeanStrokes[] = {0, 5};        // mean_deg [deg]
constexpr const char* kGridModels[] = {"tuna", "tuna_appendix"};
constexpr int kLinkedFish[] = {2, 4};
constexpr double kFastHz = 40;

std::string Short(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", v);
  return text;
}

AccuracyCase MakeCase(const std::string& model,
                      std::map<std::string, std::string> gait, double omega_hz,
                      double amp_deg, double mean_deg) {
  AccuracyCase c;
  c.model = model;
  c.omega_hz = omega_hz;
  c.amp_deg = amp_deg;
  c.mean_deg = mean_deg;
  gait[gait::kOmegaHz] = FormatNumber(omega_hz);
  gait[gait::kAmpDeg] = FormatNumber(amp_deg);
  gait[gait::kMeanDeg] = FormatNumber(mean_deg);
  c.gait = std::move(gait);
  c.name = model + "/omega_hz=" + Short(omega_hz) +
           "/amp_deg=" + Short(amp_deg) + "/mean_deg=" + Short(mean_deg);
  return c;
}

// The generator's default gait (fish::FishModelOptions::gait) as keys.
std::map<std::string, std::string> GeneratorGait() {
  std::istringstream in(fish::FishModelOptions().gait);
  const std::vector<std::string> tokens{std::istream_iterator<std::string>(in),
                                        {}};
  return ParsePairs(tokens, "the generator's default gait");
}

double Number(const std::map<std::string, std::string>& gait,
              const std::string& key) {
  return std::stod(gait.at(key));
}

std::vector<AccuracyCase> MakeCases() {
  const std::vector<double> frequencies =
      sweep::ParseAxis(gait::kOmegaHz, kFrequencies, "accuracy grid").values;
  const std::vector<double> amplitudes =
      sweep::ParseAxis(gait::kAmpDeg, kAmplitudes, "accuracy grid").values;
  std::vector<AccuracyCase> cases;
  for (const char* model : kGridModels) {
    for (double mean : kMeanStrokes) {
      for (double f : frequencies) {
        for (double a : amplitudes) {
          cases.push_back(AppendixD2Case(model, f, a, mean));
        }
      }
    }
  }
  const auto base = GeneratorGait();
  for (int links : kLinkedFish) {
    const std::string model = "text_L" + std::to_string(links);
    for (double f : {Number(base, gait::kOmegaHz), kFastHz}) {
      cases.push_back(MakeCase(model, base, f, Number(base, gait::kAmpDeg),
                               Number(base, gait::kMeanDeg)));
    }
  }
  return cases;
}

// One model of the grid, loaded once; each case runs on a copy.
struct LoadedModel {
  std::string source;  // the file, or the generator's keys
  FishSource fish;
};

LoadedModel LoadModel(const std::string& name, const std::string& models_dir) {
  LoadedModel m;
  if (name.rfind("text_L", 0) == 0) {
    const fish::Morphology morphology =
        TextSetWithLinks(std::stoi(name.substr(6)));
    m.source = "finwing model fish --set " + morphology.ToConfigString();
    m.fish = GeneratedFish(morphology, name);
  } else {
    m.source = models_dir + "/" + name + ".xml";
    m.fish = LoadFish(m.source);
  }
  return m;
}

class CaseEvaluator : public sweep::PointEvaluator {
 public:
  CaseEvaluator(const std::vector<AccuracyCase>& cases,
                const std::map<std::string, LoadedModel>& models,
                const CompareSettings& settings)
      : cases_(cases), models_(models), settings_(settings) {}

  sweep::PointResult Evaluate(size_t /*index*/,
                              const std::vector<double>& point) override {
    const AccuracyCase& c = cases_[static_cast<size_t>(point[0])];
    const FishSource& base = models_.at(c.model).fish;
    FishSource fish;
    fish.sim = Simulation::FromModel(base.sim->model(), c.name);
    fish.morphology = base.morphology;
    fish.label = c.name;
    fish.model_xml = base.model_xml;
    CompareSettings s = settings_;
    s.gait = c.gait;
    const CompareResult r = Compare(fish, s);
    sweep::PointResult out;
    out.values = {r.plugin.mean_speed,
                  r.analytic.mean_speed,
                  r.mean_speed_rel_err,
                  r.max_heading_err_rad,
                  r.max_position_err_bl,
                  r.acceptance.position_tolerance_bl,
                  r.acceptance.distance_swum_bl,
                  r.plugin.timesteps.back().choice.timestep,
                  static_cast<double>(r.plugin.steps)};
    if (!r.acceptance.agree()) {
      out.status = "disagree";
      out.reason = MissedCriteria(r);
    }
    return out;
  }

 private:
  const std::vector<AccuracyCase>& cases_;
  const std::map<std::string, LoadedModel>& models_;
  const CompareSettings& settings_;
};

// Everything that changes the results: the build (the program and the
// plugin library themselves: a rebuilt finwing must not resume a journal of
// the old one), the rule, the settings, the cases and the models.
std::string Fingerprint(const AccuracySettings& s,
                        const std::map<std::string, AccuracyModel>& models) {
  const CompareSettings& m = s.models;
  std::string text =
      "finwing accuracy\nbuild " +
      output::Sha256Hex(assets::ReadFile("/proc/self/exe")) + " " +
      output::Sha256Hex(assets::ReadFile(PluginLibraryPath())) + "\nrule " +
      Tolerances::Describe() + "\nduration " + FormatNumber(m.duration) +
      " average_from " + FormatNumber(m.average_from) + " initial_speed " +
      FormatNumber(m.initial_speed) + " timestep " +
      (m.timestep ? FormatNumber(*m.timestep) : "policy") + " rtol " +
      FormatNumber(m.rtol) + " atol " + FormatNumber(m.atol) + "\n";
  for (const auto& c : s.cases) {
    text += "case " + c.name + " on " + c.model;
    for (const auto& [key, value] : c.gait) text += " " + key + "=" + value;
    text += "\n";
  }
  for (const auto& model : models)
    text += "model " + model.second.sha256 + "\n";
  return output::Sha256Hex(text);
}

AccuracyRow RowOf(const AccuracyCase& c, const sweep::PointResult& r) {
  AccuracyRow row;
  row.c = c;
  row.status = r.status;
  row.reason = r.reason;
  double* fields[] = {&row.mean_speed_plugin,   &row.mean_speed_analytic,
                      &row.mean_speed_rel_err,  &row.max_heading_err_rad,
                      &row.max_position_err_bl, &row.position_tolerance_bl,
                      &row.distance_swum_bl,    &row.plugin_timestep,
                      &row.plugin_steps};
  for (size_t i = 0; i < std::size(fields); ++i) *fields[i] = r.values[i];
  return row;
}

}  // namespace

const std::vector<AccuracyCase>& AccuracyCases() {
  static const std::vector<AccuracyCase> cases = MakeCases();
  return cases;
}

AccuracyCase AppendixD2Case(const std::string& model, double omega_hz,
                            double amp_deg, double mean_deg) {
  return MakeCase(model, {{gait::kShape, "sine"}, {gait::kPhaseDeg, "90"}},
                  omega_hz, amp_deg, mean_deg);
}

std::vector<AccuracyCase> SelectCases(
    const std::vector<std::string>& patterns) {
  const auto& all = AccuracyCases();
  std::vector<bool> chosen(all.size(), patterns.empty());
  for (const auto& p : patterns) {
    std::regex re;
    try {
      re = std::regex(p, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw ConfigError("--only '" + p + "': not a regular expression (" +
                        e.what() + ")");
    }
    bool any = false;
    for (size_t i = 0; i < all.size(); ++i) {
      if (std::regex_search(all[i].name, re)) chosen[i] = any = true;
    }
    if (!any) {
      throw ConfigError("--only '" + p + "': matches none of the " +
                        std::to_string(all.size()) + " cases (names like '" +
                        all.front().name + "'; --list prints them)");
    }
  }
  std::vector<AccuracyCase> out;
  for (size_t i = 0; i < all.size(); ++i) {
    if (chosen[i]) out.push_back(all[i]);
  }
  return out;
}

fish::Morphology TextSetWithLinks(int links) {
  const fish::Morphology text = fish::Morphology::TextSet();
  const double pairs = links;
  auto per_fin = [links](double body, double fin) {
    std::string list = FormatNumber(body);
    for (int i = 0; i < links; ++i) list.append(",").append(FormatNumber(fin));
    return list;
  };
  return fish::WithOverrides(
      text,
      {{"links", std::to_string(links)},
       {"beta", FormatNumber(text.beta[0] / pairs)},
       {"mass_peduncle", FormatNumber(text.mass_peduncle[0] / pairs)},
       {"mass_fin", FormatNumber(text.mass_fin[0] / pairs)},
       {"cl", per_fin(text.cl[0], text.cl[1])},
       {"cd", per_fin(text.cd[0], text.cd[1])},
       {"cd_linear", per_fin(text.cd_linear[0], text.cd_linear[1])},
       {"c_gamma", per_fin(text.c_gamma[0], text.c_gamma[1])},
       {"span", per_fin(text.span[0], text.span[1])},
       {"vortex_span", per_fin(text.vortex_span[0], text.vortex_span[1])}},
      "the text set with L = " + std::to_string(links));
}

const std::vector<std::string>& AccuracyColumns() {
  static const std::vector<std::string> columns = {
      "mean_speed_plugin",   "mean_speed_analytic", "mean_speed_rel_err",
      "max_heading_err_rad", "max_position_err_bl", "position_tolerance_bl",
      "distance_swum_bl",    "plugin_timestep",     "plugin_steps"};
  return columns;
}

CompareSettings AccuracyCompareSettings() {
  CompareSettings s;
  s.duration = 10;
  s.average_from = 2;
  s.check_mass_matrix = false;
  s.diagnose = false;
  return s;
}

AccuracyRun RunAccuracyGrid(const AccuracySettings& s) {
  const CompareSettings& m = s.models;
  if (m.timestep && *m.timestep > m.duration - m.average_from) {
    throw ConfigError("--timestep " + FormatNumber(*m.timestep) +
                      " s is longer than the averaging window [" +
                      FormatNumber(m.average_from) + " s, " +
                      FormatNumber(m.duration) + " s]");
  }
  const std::string models_dir =
      s.models_dir.empty() ? output::ModelsDir() : s.models_dir;
  std::map<std::string, LoadedModel> models;
  AccuracyRun out;
  std::vector<double> places;  // the grid's one axis: 0, 1, ...
  for (const auto& c : s.cases) {
    places.push_back(static_cast<double>(places.size()));
    if (models.count(c.model)) continue;
    const LoadedModel& loaded = models[c.model] =
        LoadModel(c.model, models_dir);
    out.models[c.model] = {loaded.source,
                           output::Sha256Hex(loaded.fish.model_xml),
                           loaded.fish.morphology.ToConfigString()};
  }
  const sweep::Grid grid({sweep::Axis{"case", places, "the cases"}});
  sweep::GridRunOptions o;
  o.out_dir = s.out;
  o.fingerprint = Fingerprint(s, out.models);
  o.result_columns = AccuracyColumns();
  o.threads = s.threads;
  o.progress = s.progress;
  o.label = "accuracy";
  out.run = sweep::RunGrid(
      grid, [&] { return std::make_unique<CaseEvaluator>(s.cases, models, m); },
      o);
  // Every row, the resumed ones too, from the journal.
  const sweep::Journal journal(s.out + "/journal.tsv", o.fingerprint,
                               o.result_columns);
  for (size_t k = 0; k < s.cases.size(); ++k) {
    out.rows.push_back(RowOf(s.cases[k], journal.rows().at(k).result));
  }
  return out;
}

}  // namespace finwing::compare
