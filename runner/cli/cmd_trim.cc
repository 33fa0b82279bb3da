// finwing trim RUN --speed U --mass-kg m: the angle of attack and flapping
// frequency of steady, straight and level flight from the fitted model (5.1)
// of a tunnel run (Sec. 5.2), or why there is none in the tested range; see
// runner/tunnel/trim_answer.h.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "runner/output/validators.h"
#include "runner/tunnel/trim_answer.h"

namespace finwing::cli {
namespace {

// A given value > 0 and finite (NaN counts as not given).
bool PositiveOrUnset(double v) {
  return std::isnan(v) || (v > 0 && std::isfinite(v));
}

}  // namespace

void AddTrimCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "trim",
      "Angle of attack and flapping frequency of level flight from "
      "a tunnel run's model (5.1)");
  auto s = std::make_shared<tunnel::TrimSettings>();
  cmd->add_option("run", s->run, "Output folder of `finwing tunnel`")
      ->required();
  cmd->add_option("--speed", s->speed, "Flight speed U [m/s]")
      ->check(
          output::NumberCheck(PositiveOrUnset, "--speed: must be positive"));
  cmd->add_option("--re", s->re, "Or the Reynolds number U c / nu");
  cmd->add_option("--weight", s->weight, "Weight W [N]")
      ->check(
          output::NumberCheck(PositiveOrUnset, "--weight: must be positive"));
  cmd->add_option("--mass-kg", s->mass,
                  "Or the mass [kg] (default: the model's mass)")
      ->check(output::NumberCheck(
          [](double v) {
            return PositiveOrUnset(v * tunnel::kStandardGravity);
          },
          "--mass-kg: must be positive"));
  cmd->add_option("--out", s->out, "Also write the answer as JSON");
  cmd->callback([s] { tunnel::AnswerTrim(*s, std::cout); });
}

}  // namespace finwing::cli
