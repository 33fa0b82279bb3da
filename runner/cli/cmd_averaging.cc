// finwing averaging MODEL --inputs J1,J2 --at J=V,... [--out DIR]
// The equilibrium conditions (2.18) of a model with vibrational inputs, the
// optimal waveforms and a run (Sec. 2.5): averaging::RunAveragingStudy.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "runner/averaging/averaging_study.h"
#include "runner/output/validators.h"

namespace finwing::cli {
namespace {

using Settings = averaging::AveragingStudySettings;

CLI::Validator Positive(const std::string& message) {
  return output::NumberCheck([](double v) { return v > 0 && std::isfinite(v); },
                             message);
}

void AveragingCommand(const Settings& s) {
  // The progress text goes to stderr when stdout carries the JSON.
  FILE* info = s.out.empty() ? stderr : stdout;
  const nlohmann::json j = averaging::RunAveragingStudy(
      s, [info](const std::string& text) { std::fputs(text.c_str(), info); });
  if (s.out.empty()) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "wrote " << s.out << "/averaging.json, optimal_waveforms.csv"
            << (s.simulate ? ", simulation_*.csv, averaged_*.csv" : "")
            << (s.plot ? ", fig_*.png" : "") << "\n";
}

// The model, the configuration and the waveforms sought.
void AddConditionOptions(CLI::App* cmd, Settings* s) {
  cmd->add_option("model", s->model, "MJCF model (hinges and slides)")
      ->required();
  cmd->add_option("--inputs", s->inputs, "Input joints J1,J2,...")
      ->required()
      ->delimiter(',');
  cmd->add_option("--at", s->at,
                  "Configuration JOINT=VALUE,... (m, rad or e.g. 20deg); "
                  "other joints at qpos0")
      ->required()
      ->check(output::TextCheck(
          [](const std::string& text) { return !text.empty(); },
          [](const std::string&) {
            return "--at: the configuration is required";
          }));
  cmd->add_flag("--absolute-angles", s->absolute_angles,
                "Also report the rows in absolute link angles (planar chains)");
  cmd->add_option("--step", s->step,
                  "Finite-difference step h along g_j [m or rad] (1e-3)")
      ->check(output::NumberCheck(
          [](double v) { return v > 0 && v < 0.1; },
          [](double v) {
            return "--step: expected a finite-difference step in (0, 0.1) "
                   "(m or rad), got " +
                   std::to_string(v);
          }));
  output::AddNameList(cmd, "--cost", &s->costs, averaging::ParseCost,
                      "--cost: expected amplitude, energy or impulse",
                      "Costs to optimise (energy,amplitude)");
  output::AddNameList(
      cmd, "--families", &s->families, averaging::ParseFamily,
      "--families: expected square, sine or fourier<l> with l in "
      "[1, 50]",
      "Families (square,sine,fourier1,fourier3,fourier5)");
  cmd->add_option("--period", s->period, "T of the input waveforms v (2 pi)")
      ->check(Positive("--period: expected T > 0"));
}

// The output folder and the runs.
void AddRunOptions(CLI::App* cmd, Settings* s) {
  cmd->add_option("--out", s->out,
                  "Output folder (else the JSON goes to stdout, no run)");
  cmd->add_flag_callback(
      "--no-simulate", [s] { s->simulate = false; }, "No MuJoCo run");
  cmd->add_option("--omega", s->omega,
                  "omega [1/s] of u = omega v(omega t) (the model's)")
      ->check(output::NumberCheck(
          [](double v) { return v >= 0 && std::isfinite(v); },
          "--omega: expected omega > 0 1/s (or 0: the model's)"));
  cmd->add_option("--duration", s->duration, "Simulated time [s] (20)")
      ->check(Positive("--duration: expected > 0 s"));
  cmd->add_option("--initial", s->initial,
                  "Initial configuration JOINT=VALUE,... (qpos0)");
  const auto steps =
      output::NumberCheck([](double v) { return v > 0; },
                          "--max-step, --averaged-step: expected > 0 s");
  cmd->add_option("--max-step", s->max_step,
                  "Largest time step [s] (2e-4; it divides the input period)")
      ->check(steps);
  cmd->add_option("--averaged-step", s->averaged_step,
                  "RK4 step of the averaged system [s] (1e-3)")
      ->check(steps);
  cmd->add_option("--last-periods", s->last_periods,
                  "Periods at the end for the mean configuration (10)")
      ->check(
          output::IntegerCheck([](int n) { return n >= 1; },
                               "--last-periods: expected a whole number >= 1"));
  cmd->add_flag_callback(
      "--no-plots", [s] { s->plot = false; }, "Do not draw the PNG figures");
  cmd->add_flag_callback(
      "--quiet", [s] { s->progress = false; }, "No progress bar");
}

}  // namespace

void AddAveragingCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "averaging",
      "Equilibrium conditions (2.18) of vibrational inputs from numerical "
      "symmetric products, optimal waveforms, and a run (Sec. 2.5)");
  auto s = std::make_shared<Settings>();
  AddConditionOptions(cmd, s.get());
  AddRunOptions(cmd, s.get());
  cmd->callback([s] { AveragingCommand(*s); });
}

}  // namespace finwing::cli
