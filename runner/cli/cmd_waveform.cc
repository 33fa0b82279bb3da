// finwing waveform params KEY=VALUE ...
// finwing waveform optimize (--mu LIST | --conditions FILE) [--cost ...]
//                           [--families ...] --out DIR
// Shape parameters and costs of input waveforms, and the waveforms of least
// cost for given mu conditions: runner/averaging/waveform_study.h.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "assets/output_file.h"
#include "runner/averaging/waveform_study.h"
#include "runner/output/validators.h"

namespace finwing::cli {
namespace {

using OptimizationSettings = averaging::WaveformOptimizationSettings;

struct ParamsOptions {
  std::vector<std::string> keys;
  std::string out;
};

void ParamsCommand(const ParamsOptions& o) {
  const std::string text = averaging::WaveformParameters(o.keys).dump(2) + "\n";
  if (o.out.empty()) {
    std::cout << text;
  } else {
    assets::WriteFileAtomically(o.out, text);
    std::cout << "wrote " << o.out << "\n";
  }
}

void OptimizeCommand(const OptimizationSettings& s) {
  averaging::RunWaveformOptimization(
      s, [](const std::string& text) { std::cout << text; });
  std::cout << "wrote " << s.out << "/optimize.json, costs_<cost>.json, "
            << "waveforms_<cost>.csv" << (s.plot ? ", fig_<cost>.png" : "")
            << "\n";
}

void AddParamsCommand(CLI::App* waveform) {
  auto* params = waveform->add_subcommand(
      "params",
      "kappa, lambda, mu (Def. 1.7) by quadrature and in closed "
      "form, and the costs (Sec. 2.2), of input waveforms");
  auto o = std::make_shared<ParamsOptions>();
  params
      ->add_option("keys", o->keys,
                   "shape=sine|square|fourier v_period=T b=B1,B2,... "
                   "phi=... (or phi_deg=, sine) | fourier_a1=... "
                   "fourier_b1=... (A_i,n, B_i,n of (2.6))")
      ->required();
  params->add_option("--out", o->out, "Write the JSON here (else stdout)");
  params->callback([o] { ParamsCommand(*o); });
}

void AddOptimizeCommand(CLI::App* waveform) {
  auto* opt = waveform->add_subcommand(
      "optimize",
      "Waveforms of least cost within families for given mu "
      "(Fig. 2.1-2.3: --mu 1)");
  auto s = std::make_shared<OptimizationSettings>();
  opt->add_option("--mu", s->mu,
                  "Target mu: upper triangle mu11,mu12,...,mu22,... (m inputs)")
      ->delimiter(',');
  opt->add_option("--conditions", s->conditions,
                  "JSON with rows {mu11, mu12, mu22, rhs} (finwing averaging "
                  "output)");
  output::AddNameList(opt, "--cost", &s->costs, averaging::ParseCost,
                      "--cost: expected amplitude, energy or impulse",
                      "amplitude,energy,impulse (all)");
  output::AddNameList(
      opt, "--families", &s->families, averaging::ParseFamily,
      "--families: expected square, sine or fourier<l> with l in "
      "[1, 50]",
      "square,sine,fourier<l>,... (square,sine,fourier1,fourier3,"
      "fourier5)");
  opt->add_option("--period", s->period, "T of the inputs (2 pi)")
      ->check(output::NumberCheck(
          [](double v) { return v > 0 && std::isfinite(v); },
          [](double v) {
            return "--period: expected T > 0, got " + std::to_string(v);
          }));
  opt->add_option("--starts", s->starts, "Random SLSQP starts per family (12)")
      ->check(output::IntegerCheck(
          [](int n) { return n >= 0 && n <= 1000; },
          [](int n) {
            return "--starts: expected 0 to 1000, got " + std::to_string(n);
          }));
  opt->add_option("--seed", s->seed, "Random seed (1)");
  opt->add_option("--out", s->out, "Output folder")->required();
  opt->add_flag_callback(
      "--no-plots", [s] { s->plot = false; }, "Do not draw the PNG figures");
  opt->callback([s] { OptimizeCommand(*s); });
}

}  // namespace

void AddWaveformCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("waveform",
                         "Input waveforms of Ch. 2: shape parameters, costs, "
                         "optimal waveforms");
  cmd->require_subcommand(1);
  AddParamsCommand(cmd);
  AddOptimizeCommand(cmd);
}

}  // namespace finwing::cli
