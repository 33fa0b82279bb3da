#include "runner/averaging/waveform_study.h"

#include <algorithm>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/averaging/averaging_json.h"
#include "runner/averaging/shape_parameters.h"
#include "runner/output/plot.h"
#include "runner/output/provenance.h"

namespace finwing::averaging {
namespace {

// The closed form of the description's family.
ShapeParameters ClosedForm(const gait::InputWaveforms& w) {
  switch (w.shape) {
    case gait::InputWaveforms::Shape::kSine:
      return SineShapeParameters(w.b, w.phi, w.omega());
    case gait::InputWaveforms::Shape::kSquare:
      return SquareShapeParameters(w.b, w.phi, w.period);
    case gait::InputWaveforms::Shape::kFourier:
      return FourierShapeParameters(w.fourier_a, w.fourier_b, w.omega());
  }
  return {};
}

const char* ClosedFormEquation(gait::InputWaveforms::Shape shape) {
  return shape == gait::InputWaveforms::Shape::kSine     ? "(2.2)"
         : shape == gait::InputWaveforms::Shape::kSquare ? "(2.4)"
                                                         : "(2.7)";
}

nlohmann::json CostsJson(const std::vector<const gait::Waveform*>& waves) {
  nlohmann::json per_input = nlohmann::json::array();
  for (const auto* w : waves) {
    per_input.push_back({{"amplitude", Amplitude(*w)},
                         {"energy", MeanSquare(*w)},
                         {"impulse", Impulse(*w)}});
  }
  return {{"per_input", per_input},
          {"amplitude", CostValue(Cost::kAmplitude, waves)},
          {"energy", CostValue(Cost::kEnergy, waves)},
          {"impulse", CostValue(Cost::kImpulse, waves)},
          {"units",
           "amplitude (2.8) [input units], energy "
           "||v||^2_{T,2} (Thm. 2.4) [input units^2], "
           "impulse (2.11) [input units x T]"}};
}

// --mu: the upper triangle mu11, mu12, ..., mu1m, mu22, ... row by row.
MuConditions TargetFromList(const std::vector<double>& v) {
  int m = 0;
  while (PairCount(m) < static_cast<int>(v.size())) ++m;
  if (PairCount(m) != static_cast<int>(v.size()) || m == 0) {
    throw ConfigError(
        "--mu: expected the upper triangle of a symmetric "
        "matrix, m (m + 1) / 2 values (1, 3, 6, ...), got " +
        std::to_string(v.size()));
  }
  Eigen::MatrixXd target(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = i; j < m; ++j) {
      target(i, j) = target(j, i) = v[PairIndex(i, j, m)];
    }
  }
  return MuConditions::Target(target);
}

MuConditions ReadConditions(const WaveformOptimizationSettings& s) {
  if (s.mu.empty() == s.conditions.empty()) {
    throw ConfigError("waveform optimize: give either --mu or --conditions");
  }
  if (!s.mu.empty()) return TargetFromList(s.mu);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(assets::ReadFile(s.conditions));
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(s.conditions + ": not JSON: " + e.what());
  }
  return ConditionsFromJson(j, s.conditions);
}

// The figure of Ch. 2 each cost reproduces for one input and mu = 1.
const char* FigureOf(Cost c) {
  return c == Cost::kAmplitude ? "2.1" : c == Cost::kEnergy ? "2.2" : "2.3";
}

std::vector<OptimalWaveforms> OptimizeFamilies(
    const MuConditions& conditions, Cost cost,
    const WaveformOptimizationSettings& s) {
  OptimizerOptions options;
  options.period = s.period;
  options.starts = s.starts;
  options.seed = s.seed;
  std::vector<OptimalWaveforms> results;
  for (const Family& f : s.families) {
    try {
      results.push_back(OptimizeWaveforms(conditions, f, cost, options));
    } catch (const std::exception& e) {
      throw ConfigError(
          (s.mu.empty() ? "--conditions " + s.conditions : "--mu") + ": " +
          e.what());
    }
  }
  return results;
}

// One cost's optima within the families, each with its cost normalized by
// the largest; writes its CSV and JSON and returns the JSON and the figure's
// arguments.
nlohmann::json OptimizeCost(const MuConditions& conditions, Cost cost,
                            const WaveformOptimizationSettings& s,
                            const Printer& print,
                            std::vector<std::vector<std::string>>* plots) {
  const std::string name = CostName(cost);
  const std::vector<OptimalWaveforms> results =
      OptimizeFamilies(conditions, cost, s);
  double top = 0;
  std::vector<std::pair<std::string, gait::InputWaveforms>> sets;
  for (const auto& r : results) {
    top = std::max(top, r.cost_value);
    sets.emplace_back(r.family.Name(), r.inputs);
  }
  std::string text = name;
  if (conditions.inputs == 1) {
    text += std::string(" (Fig. ") + FigureOf(cost) + " with mu = 1)";
  }
  print(text + ":\n");
  nlohmann::json block = nlohmann::json::array();
  for (const auto& r : results) {
    const double normalized = top > 0 ? r.cost_value / top : 0.0;
    nlohmann::json e = OptimalJson(r);
    e["normalized_cost"] = normalized;
    block.push_back(e);
    print(Printf("  %-9s cost %.10g  normalized %.6f  (%s)\n",
                 r.family.Name().c_str(), r.cost_value, normalized,
                 r.inputs.ToString().c_str()));
  }
  const std::string csv = s.out + "/waveforms_" + name + ".csv";
  const std::string costs_json = s.out + "/costs_" + name + ".json";
  WriteWaveformCsv(csv, sets, 1000);
  assets::WriteFileAtomically(costs_json, block.dump(2) + "\n");
  plots->push_back(
      {costs_json, csv, name, FigureOf(cost), s.out + "/fig_" + name + ".png"});
  return block;
}

}  // namespace

nlohmann::json WaveformParameters(const std::vector<std::string>& keys) {
  Config config("finwing waveform params", ParsePairs(keys, "waveform params"));
  const gait::InputWaveforms inputs = gait::ParseInputWaveforms(config, 0);
  config.Finish(gait::InputWaveformKeys(inputs.size()));
  const auto waves = inputs.Make();
  std::vector<const gait::Waveform*> ptrs;
  for (const auto& w : waves) ptrs.push_back(w.get());
  const ShapeParameters quad = QuadratureShapeParameters(ptrs);
  const ShapeParameters closed = ClosedForm(inputs);
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["waveform_keys"] = inputs.ToString();
  j["period"] = inputs.period;
  j["quadrature"] = ShapeJson(quad);
  j["closed_form"] = ShapeJson(closed);
  j["closed_form"]["equation"] = ClosedFormEquation(inputs.shape);
  j["max_difference"] =
      std::max({(quad.kappa - closed.kappa).cwiseAbs().maxCoeff(),
                (quad.lambda - closed.lambda).cwiseAbs().maxCoeff(),
                (quad.mu - closed.mu).cwiseAbs().maxCoeff()});
  j["costs"] = CostsJson(ptrs);
  return j;
}

void RunWaveformOptimization(const WaveformOptimizationSettings& settings,
                             const Printer& print) {
  const MuConditions conditions = ReadConditions(settings);
  assets::EnsureOutputDir(settings.out);
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["inputs"] = conditions.inputs;
  j["period"] = settings.period;
  j["conditions"] = ConditionRowsJson(conditions, {});
  std::vector<std::vector<std::string>> plots;  // drawn once the data exist
  for (const Cost cost : settings.costs) {
    j["results"][CostName(cost)] =
        OptimizeCost(conditions, cost, settings, print, &plots);
  }
  assets::WriteFileAtomically(settings.out + "/optimize.json",
                              j.dump(2) + "\n");
  if (settings.plot) {
    for (const auto& args : plots) output::RunPlot("waveform_optimum.py", args);
  }
}

}  // namespace finwing::averaging
