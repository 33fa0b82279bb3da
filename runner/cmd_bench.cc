// finwing bench: step time with the plugins over the step time of the same
// tree in stock MuJoCo (mj_step, no plugins), measured side by side.
#include <algorithm>
#include <chrono>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include "plugins/host/simulation.h"
#include "runner/commands.h"
#include "runner/paths.h"

namespace finwing::cli {
namespace {

struct BenchCase {
  std::string name;
  std::string model;
  std::string what;
};

const std::vector<BenchCase>& Cases() {
  static const std::vector<BenchCase> cases = {
      {"three-foils", "bench_three_foils.xml",
       "3-link flag of 3 foils in a stream, RK4 (issue target <= 1.5)"},
  };
  return cases;
}

double SecondsPerStep(const std::function<void()>& step, int steps) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) step();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(t1 - t0).count() / steps;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Result {
  double bare_us;
  double plugin_us;
  double ratio;
};

Result RunCase(const BenchCase& c, int steps, int repeats) {
  const std::string path = BundledModel(c.model);
  auto sim = Simulation::Load(path);
  char error[1000];
  mjModel* bare_m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!bare_m) throw ConfigError(path + ": " + error);
  mjData* bare_d = mj_makeData(bare_m);
  auto plugin_step = [&] { sim->Step(); };
  auto bare_step = [&] { mj_step(bare_m, bare_d); };
  SecondsPerStep(plugin_step, steps / 10 + 1);
  SecondsPerStep(bare_step, steps / 10 + 1);
  std::vector<double> bare, plugin, ratio;
  for (int r = 0; r < repeats; ++r) {
    sim->Reset();
    mj_resetData(bare_m, bare_d);
    const double b = SecondsPerStep(bare_step, steps);
    const double p = SecondsPerStep(plugin_step, steps);
    bare.push_back(b);
    plugin.push_back(p);
    ratio.push_back(p / b);
  }
  mj_deleteData(bare_d);
  mj_deleteModel(bare_m);
  return {Median(bare) * 1e6, Median(plugin) * 1e6, Median(ratio)};
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Step time with finwing's plugins over stock MuJoCo's on the same tree");
  struct Options {
    std::vector<std::string> cases;
    int steps = 20000;
    int repeats = 7;
  };
  auto opt = std::make_shared<Options>();
  std::vector<std::string> names;
  for (const auto& c : Cases()) names.push_back(c.name);
  cmd->add_option("--case", opt->cases, "Cases to run (default all)")
      ->check(CLI::IsMember(names));
  cmd->add_option("--steps", opt->steps, "Steps per timed block")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--repeats", opt->repeats, "Timed blocks per case (median)")
      ->check(CLI::Range(1, 1000000));
  cmd->callback([opt] {
    std::cout << std::left << std::setw(14) << "case" << std::right
              << std::setw(12) << "bare us" << std::setw(12) << "finwing us"
              << std::setw(9) << "ratio"
              << "  what\n";
    for (const auto& c : Cases()) {
      if (!opt->cases.empty() && std::find(opt->cases.begin(), opt->cases.end(),
                                           c.name) == opt->cases.end()) {
        continue;
      }
      const Result r = RunCase(c, opt->steps, opt->repeats);
      std::cout << std::left << std::setw(14) << c.name << std::right
                << std::fixed << std::setprecision(3) << std::setw(12)
                << r.bare_us << std::setw(12) << r.plugin_us << std::setw(9)
                << r.ratio << "  " << c.what << "\n";
    }
  });
}

}  // namespace finwing::cli
