// finwing waveform params KEY=VALUE ...
// finwing waveform optimize (--mu LIST | --conditions FILE) [--cost ...]
//                           [--families ...] --out DIR
// Shape parameters and costs of input waveforms (Def. 1.7, Sec. 2.2) and the
// waveforms of least cost for given mu conditions (Fig. 2.1-2.3).
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

#include "assets/output_file.h"
#include "runner/averaging/averaging_json.h"
#include "runner/averaging/input_costs.h"
#include "runner/averaging/shape_parameters.h"
#include "runner/averaging/waveform_optimizer.h"
#include "runner/cli/commands.h"
#include "runner/output/plot.h"
#include "runner/output/provenance.h"

namespace finwing::cli {
namespace {

using averaging::Cost;
using averaging::Family;

struct ParamsOptions {
  std::vector<std::string> keys;
  std::string out;
};

// The closed form of the description's family.
averaging::ShapeParameters ClosedForm(const gait::InputWaveforms& w) {
  switch (w.shape) {
    case gait::InputWaveforms::Shape::kSine:
      return averaging::SineShapeParameters(w.b, w.phi, w.omega());
    case gait::InputWaveforms::Shape::kSquare:
      return averaging::SquareShapeParameters(w.b, w.phi, w.period);
    case gait::InputWaveforms::Shape::kFourier:
      return averaging::FourierShapeParameters(w.fourier_a, w.fourier_b,
                                               w.omega());
  }
  return {};
}

void ParamsCommand(const ParamsOptions& o) {
  Config config("finwing waveform params",
                ParsePairs(o.keys, "waveform params"));
  const gait::InputWaveforms inputs = gait::ParseInputWaveforms(config, 0);
  config.Finish(gait::InputWaveformKeys(inputs.size()));
  const auto waves = inputs.Make();
  std::vector<const gait::Waveform*> ptrs;
  for (const auto& w : waves) ptrs.push_back(w.get());
  const averaging::ShapeParameters quad =
      averaging::QuadratureShapeParameters(ptrs);
  const averaging::ShapeParameters closed = ClosedForm(inputs);
  nlohmann::json per_input = nlohmann::json::array();
  for (const auto* w : ptrs) {
    per_input.push_back({{"amplitude", averaging::Amplitude(*w)},
                         {"energy", averaging::MeanSquare(*w)},
                         {"impulse", averaging::Impulse(*w)}});
  }
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["waveform_keys"] = inputs.ToString();
  j["period"] = inputs.period;
  j["quadrature"] = averaging::ShapeJson(quad);
  j["closed_form"] = averaging::ShapeJson(closed);
  j["closed_form"]["equation"] =
      inputs.shape == gait::InputWaveforms::Shape::kSine     ? "(2.2)"
      : inputs.shape == gait::InputWaveforms::Shape::kSquare ? "(2.4)"
                                                             : "(2.7)";
  j["max_difference"] =
      std::max({(quad.kappa - closed.kappa).cwiseAbs().maxCoeff(),
                (quad.lambda - closed.lambda).cwiseAbs().maxCoeff(),
                (quad.mu - closed.mu).cwiseAbs().maxCoeff()});
  j["costs"] = {{"per_input", per_input},
                {"amplitude", averaging::CostValue(Cost::kAmplitude, ptrs)},
                {"energy", averaging::CostValue(Cost::kEnergy, ptrs)},
                {"impulse", averaging::CostValue(Cost::kImpulse, ptrs)},
                {"units",
                 "amplitude (2.8) [input units], energy "
                 "||v||^2_{T,2} (Thm. 2.4) [input units^2], "
                 "impulse (2.11) [input units x T]"}};
  const std::string text = j.dump(2) + "\n";
  if (o.out.empty()) {
    std::cout << text;
  } else {
    assets::WriteFileAtomically(o.out, text);
    std::cout << "wrote " << o.out << "\n";
  }
}

struct OptimizeOptions {
  std::vector<double> mu;
  std::string conditions;
  std::vector<std::string> costs = {"amplitude", "energy", "impulse"};
  std::vector<std::string> families = {"square", "sine", "fourier1", "fourier3",
                                       "fourier5"};
  double period = 2 * std::numbers::pi;
  int starts = 12;
  unsigned seed = 1;
  std::string out;
  bool no_plot = false;
};

// --mu: the upper triangle mu11, mu12, ..., mu1m, mu22, ... row by row.
averaging::MuConditions TargetFromList(const std::vector<double>& v) {
  int m = 0;
  while (averaging::PairCount(m) < static_cast<int>(v.size())) ++m;
  if (averaging::PairCount(m) != static_cast<int>(v.size()) || m == 0) {
    throw ConfigError(
        "--mu: expected the upper triangle of a symmetric "
        "matrix, m (m + 1) / 2 values (1, 3, 6, ...), got " +
        std::to_string(v.size()));
  }
  Eigen::MatrixXd target(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = i; j < m; ++j) {
      target(i, j) = target(j, i) = v[averaging::PairIndex(i, j, m)];
    }
  }
  return averaging::MuConditions::Target(target);
}

// The figure of Ch. 2 each cost reproduces for one input and mu = 1.
const char* FigureOf(Cost c) {
  return c == Cost::kAmplitude ? "2.1" : c == Cost::kEnergy ? "2.2" : "2.3";
}

void OptimizeCommand(const OptimizeOptions& o) {
  if (o.mu.empty() == o.conditions.empty()) {
    throw ConfigError("waveform optimize: give either --mu or --conditions");
  }
  averaging::MuConditions conditions;
  if (!o.mu.empty()) {
    conditions = TargetFromList(o.mu);
  } else {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(assets::ReadFile(o.conditions));
    } catch (const nlohmann::json::exception& e) {
      throw ConfigError(o.conditions + ": not JSON: " + e.what());
    }
    conditions = averaging::ConditionsFromJson(j, o.conditions);
  }
  std::vector<Cost> costs;
  for (const auto& name : o.costs) {
    const auto c = averaging::ParseCost(name);
    if (!c) {
      throw ConfigError("--cost: expected amplitude, energy or impulse, got '" +
                        name + "'");
    }
    costs.push_back(*c);
  }
  std::vector<Family> families;
  for (const auto& name : o.families) {
    const auto f = averaging::ParseFamily(name);
    if (!f) {
      throw ConfigError(
          "--families: expected square, sine or fourier<l> "
          "with l in [1, 50], got '" +
          name + "'");
    }
    families.push_back(*f);
  }
  if (!(o.period > 0) || !std::isfinite(o.period)) {
    throw ConfigError("--period: expected T > 0, got " +
                      std::to_string(o.period));
  }
  if (o.starts < 0 || o.starts > 1000) {
    throw ConfigError("--starts: expected 0 to 1000, got " +
                      std::to_string(o.starts));
  }
  assets::EnsureOutputDir(o.out);
  averaging::OptimizerOptions options;
  options.period = o.period;
  options.starts = o.starts;
  options.seed = o.seed;
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["inputs"] = conditions.inputs;
  j["period"] = o.period;
  j["conditions"] = averaging::ConditionRowsJson(conditions, {});
  std::vector<std::vector<std::string>> plots;  // drawn once the data exist
  for (Cost cost : costs) {
    const std::string name = averaging::CostName(cost);
    std::vector<averaging::OptimalWaveforms> results;
    std::vector<std::pair<std::string, gait::InputWaveforms>> sets;
    double top = 0;
    for (const Family& f : families) {
      try {
        results.push_back(
            averaging::OptimizeWaveforms(conditions, f, cost, options));
      } catch (const std::exception& e) {
        throw ConfigError(std::string(o.mu.empty()
                                          ? "--conditions " + o.conditions
                                          : std::string("--mu")) +
                          ": " + e.what());
      }
      top = std::max(top, results.back().cost_value);
      sets.emplace_back(f.Name(), results.back().inputs);
    }
    nlohmann::json block = nlohmann::json::array();
    std::cout << name;
    if (conditions.inputs == 1) {
      std::cout << " (Fig. " << FigureOf(cost) << " with mu = 1)";
    }
    std::cout << ":\n";
    for (const auto& r : results) {
      nlohmann::json e = averaging::OptimalJson(r);
      e["normalized_cost"] = top > 0 ? r.cost_value / top : 0.0;
      block.push_back(e);
      std::printf("  %-9s cost %.10g  normalized %.6f  (%s)\n",
                  r.family.Name().c_str(), r.cost_value,
                  top > 0 ? r.cost_value / top : 0.0,
                  r.inputs.ToString().c_str());
    }
    j["results"][name] = block;
    const std::string csv = o.out + "/waveforms_" + name + ".csv";
    const std::string costs_json = o.out + "/costs_" + name + ".json";
    averaging::WriteWaveformCsv(csv, sets, 1000);
    assets::WriteFileAtomically(costs_json, block.dump(2) + "\n");
    plots.push_back({costs_json, csv, name, FigureOf(cost),
                     o.out + "/fig_" + name + ".png"});
  }
  assets::WriteFileAtomically(o.out + "/optimize.json", j.dump(2) + "\n");
  if (!o.no_plot) {
    for (const auto& args : plots) output::RunPlot("waveform_optimum.py", args);
  }
  std::cout << "wrote " << o.out << "/optimize.json, costs_<cost>.json, "
            << "waveforms_<cost>.csv" << (o.no_plot ? "" : ", fig_<cost>.png")
            << "\n";
}

}  // namespace

void AddWaveformCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("waveform",
                         "Input waveforms of Ch. 2: shape parameters, costs, "
                         "optimal waveforms");
  cmd->require_subcommand(1);

  auto* params = cmd->add_subcommand(
      "params",
      "kappa, lambda, mu (Def. 1.7) by quadrature and in closed "
      "form, and the costs (Sec. 2.2), of input waveforms");
  auto p = std::make_shared<ParamsOptions>();
  params
      ->add_option("keys", p->keys,
                   "shape=sine|square|fourier v_period=T b=B1,B2,... "
                   "phi=... (or phi_deg=, sine) | fourier_a1=... "
                   "fourier_b1=... (A_i,n, B_i,n of (2.6))")
      ->required();
  params->add_option("--out", p->out, "Write the JSON here (else stdout)");
  params->callback([p] { ParamsCommand(*p); });

  auto* opt = cmd->add_subcommand(
      "optimize",
      "Waveforms of least cost within families for given mu "
      "(Fig. 2.1-2.3: --mu 1)");
  auto o = std::make_shared<OptimizeOptions>();
  opt->add_option("--mu", o->mu,
                  "Target mu: upper triangle mu11,mu12,...,mu22,... (m inputs)")
      ->delimiter(',');
  opt->add_option("--conditions", o->conditions,
                  "JSON with rows {mu11, mu12, mu22, rhs} (finwing averaging "
                  "output)");
  opt->add_option("--cost", o->costs, "amplitude,energy,impulse (all)")
      ->delimiter(',');
  opt->add_option("--families", o->families,
                  "square,sine,fourier<l>,... (square,sine,fourier1,fourier3,"
                  "fourier5)")
      ->delimiter(',');
  opt->add_option("--period", o->period, "T of the inputs (2 pi)");
  opt->add_option("--starts", o->starts, "Random SLSQP starts per family (12)");
  opt->add_option("--seed", o->seed, "Random seed (1)");
  opt->add_option("--out", o->out, "Output folder")->required();
  opt->add_flag("--no-plot", o->no_plot, "Do not draw the PNG figures");
  opt->callback([o] { OptimizeCommand(*o); });
}

}  // namespace finwing::cli
