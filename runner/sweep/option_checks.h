// CLI11 checks of the number options of the simulation commands (sweep,
// optimize, tunnel, trim). Like runner/output/validators.h's, they refuse a
// bad value with ConfigError(message(value)) (exit code 1), but they check
// the value CLI11 itself assigns: an empty text is 0, and a text it cannot
// convert (e.g. "1e3" for a whole number) is left to its conversion error.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace finwing::sweep {

// A whole-number option: "OPTION: expected a whole number in [lo, hi], got N"
// outside [lo, hi].
CLI::Validator WholeNumberInRange(const std::string& option, int lo, int hi);
// A real-number option that must satisfy `ok`; else ConfigError(message).
CLI::Validator RealNumberCheck(std::function<bool(double)> ok,
                               const std::string& message);
CLI::Validator RealNumberCheck(std::function<bool(double)> ok,
                               std::function<std::string(double)> message);

// --threads N of the commands that run simulations in parallel: N >= 0.
CLI::Validator ThreadsCheck();
// The worker threads for --threads N: N, or one per core for N = 0.
int WorkerThreads(int requested);

}  // namespace finwing::sweep
