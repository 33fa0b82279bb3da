// finwing cart-fin [MODEL] --out DIR [--duration S] [--phase-deg PHI]
// The fin on a cart of Sec. 3.2.3.5 (Fig. 3.11-3.12), MuJoCo against the
// averaged dynamics: averaging::RunCartFinStudy.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "runner/averaging/cart_fin_study.h"
#include "runner/output/validators.h"

namespace finwing::cli {
namespace {

using Settings = averaging::CartFinStudySettings;

void CartFinCommand(const Settings& s) {
  averaging::RunCartFinStudy(
      s, [](const std::string& text) { std::cout << text; });
  std::cout << "wrote " << s.out
            << "/cart_fin.json, cart_fin_actual.csv, cart_fin_averaged.csv, "
               "cart_fin_periods.csv"
            << (s.plot ? ", fig_cart_fin.png" : "") << "\n";
}

}  // namespace

void AddCartFinCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("cart-fin",
                         "The fin on a cart (Sec. 3.2.3.5, Fig. 3.12): MuJoCo "
                         "against the averaged dynamics");
  auto s = std::make_shared<Settings>();
  cmd->add_option("model", s->model, "MJCF model (bundled cart_fin.xml)");
  cmd->add_option("--out", s->out, "Output folder")->required();
  cmd->add_option("--duration", s->duration, "Simulated time [s] (100)")
      ->check(output::NumberCheck(
          [](double v) { return v > 0 && std::isfinite(v); },
          "--duration: expected > 0 s"));
  cmd->add_option("--phase-deg", s->phase_deg,
                  "phi_theta [deg] of theta = theta0 cos(W t + phi) (model's)")
      ->check(output::NumberCheck(
          [](double v) { return std::isnan(v) || std::fabs(v) <= 360; },
          "--phase-deg: expected phi_theta in [-360, 360] deg"));
  cmd->add_option("--gait", s->gait, "Gait keys key=value for the servo")
      ->expected(1, -1);
  const auto steps =
      output::NumberCheck([](double v) { return v > 0; },
                          "--max-step and --sample-dt: expected > 0 s");
  cmd->add_option("--max-step", s->max_step,
                  "Largest time step [s] (0.002; it divides the period)")
      ->check(steps);
  cmd->add_option("--sample-dt", s->sample, "Time-series interval [s] (0.05)")
      ->check(steps);
  cmd->add_option("--settle", s->settle_periods,
                  "Compare period means after this many relaxation times (10)")
      ->check(output::IntegerCheck(
          [](int n) { return n >= 0; },
          [](int n) {
            return "--settle: expected a whole number >= 0, got " +
                   std::to_string(n);
          }));
  cmd->add_flag_callback(
      "--no-plots", [s] { s->plot = false; }, "Do not draw the PNG figure");
  cmd->add_flag_callback(
      "--quiet", [s] { s->progress = false; }, "No progress bar");
  cmd->callback([s] { CartFinCommand(*s); });
}

}  // namespace finwing::cli
