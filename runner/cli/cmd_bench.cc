// finwing bench: step time with the plugins over the step time of the same
// tree in stock MuJoCo (mj_step, no plugins), measured side by side in one
// run, interleaved, medians of several blocks. Both step through the same
// states: the plugin model's own motion, recorded after one second of it,
// is set before every step of both. MuJoCo's own cost depends on the state
// (its sines and cosines cost more at larger joint angles), and a bare tree
// left to coast drifts to other states than the swimming one.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>

#include "assets/output_file.h"
#include "plugins/host/simulation.h"
#include "runner/cli/commands.h"
#include "runner/output/paths.h"
#include "runner/run/bare_model.h"
#include "runner/run/gait_run.h"

namespace finwing::cli {
namespace {

struct BenchCase {
  std::string name;
  std::string model;
  std::string what;
  bool strip_servo = false;  // drop the gait servo (hydrodynamics only)
  bool full_run = false;     // time `finwing run` (30 s) instead of steps
};

const std::vector<BenchCase>& Cases() {
  static const std::vector<BenchCase> cases = {
      {"three-foils", "bench_three_foils.xml",
       "3 foils on a 3-link flag, RK4 (target <= 1.3)"},
      {"tuna-hydro", "tuna.xml",
       "tuna chain: foils, downwash, added mass, RK4 (target <= 2.5)", true},
      {"tuna-servo", "tuna.xml",
       "tuna chain with the gait servo as well, RK4 (target <= 1.5)"},
      {"tuna-run", "tuna.xml",
       "finwing run, default 30 s, against 30 s of bare mj_step", false, true},
  };
  return cases;
}

double Seconds(const std::function<void()>& work) {
  const auto t0 = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
      .count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Time, positions and velocities: the part of MuJoCo's state that the plugin
// and the bare model share (the same tree).
constexpr int kSharedState = mjSTATE_TIME | mjSTATE_QPOS | mjSTATE_QVEL;

// At most this many recorded states; longer blocks replay them in a loop.
constexpr long kMaxRecordedSteps = 5000;

// The plugin model's shared states before each of `steps` steps, from one
// second after rest with qvel[0] = 0.3.
std::vector<std::vector<mjtNum>> MovingStates(Simulation& sim,
                                              const mjModel* bare, long steps) {
  if (mj_stateSize(sim.model(), kSharedState) !=
      mj_stateSize(bare, kSharedState)) {
    throw ConfigError("bench: the bare model's tree differs from the model's");
  }
  sim.Reset();
  sim.data()->qvel[0] = 0.3;
  const long settle = std::lround(1.0 / sim.model()->opt.timestep);
  for (long i = 0; i < settle; ++i) sim.Step();
  const auto size =
      static_cast<size_t>(mj_stateSize(sim.model(), kSharedState));
  std::vector<std::vector<mjtNum>> states(
      static_cast<size_t>(std::min(steps, kMaxRecordedSteps)),
      std::vector<mjtNum>(size));
  for (auto& state : states) {
    mj_getState(sim.model(), sim.data(), state.data(), kSharedState);
    sim.Step();
  }
  return states;
}

struct Result {
  double bare;  // seconds per step (or per run)
  double plugin;
  double ratio;
  long steps;
};

Result RunCase(const BenchCase& c, int steps, int repeats) {
  const std::string path = output::BundledModel(c.model);
  const std::string xml = assets::ReadFile(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  auto sim = c.strip_servo ? std::make_unique<Simulation>(
                                 run::CompileWithoutPlugins(
                                     xml, path, dir, {"finwing.gait_servo"}),
                                 path)
                           : Simulation::FromXml(xml, path, dir);
  mjModel* bare_m = run::CompileWithoutPlugins(xml, path, dir);
  mjData* bare_d = mj_makeData(bare_m);
  const double dt = bare_m->opt.timestep;
  std::function<void()> plugin_work, bare_work;
  long n = steps;
  const std::vector<std::vector<mjtNum>> states =
      c.full_run ? std::vector<std::vector<mjtNum>>()
                 : MovingStates(*sim, bare_m, steps);
  if (c.full_run) {
    n = std::lround(30.0 / dt);
    plugin_work = [&] {
      run::RunSettings s;
      s.record = false;
      run::GaitRun run(*sim, s);
      run.Run();
    };
    bare_work = [&] {
      mj_resetData(bare_m, bare_d);
      bare_d->qvel[0] = 0.3;
      for (long i = 0; i < n; ++i) mj_step(bare_m, bare_d);
    };
  } else {
    // Setting the state costs both the same (a copy of time, qpos, qvel).
    const auto state = [&states](long i) {
      return states[static_cast<size_t>(i) % states.size()].data();
    };
    plugin_work = [&, state] {
      sim->Reset();
      for (long i = 0; i < n; ++i) {
        mj_setState(sim->model(), sim->data(), state(i), kSharedState);
        sim->Step();
      }
    };
    bare_work = [&, state] {
      mj_resetData(bare_m, bare_d);
      for (long i = 0; i < n; ++i) {
        mj_setState(bare_m, bare_d, state(i), kSharedState);
        mj_step(bare_m, bare_d);
      }
    };
  }
  Seconds(plugin_work);  // warm-up
  Seconds(bare_work);
  std::vector<double> bare, plugin, ratio;
  for (int r = 0; r < repeats; ++r) {
    const double b = Seconds(bare_work);
    const double p = Seconds(plugin_work);
    bare.push_back(b);
    plugin.push_back(p);
    ratio.push_back(p / b);
  }
  mj_deleteData(bare_d);
  mj_deleteModel(bare_m);
  return {Median(bare), Median(plugin), Median(ratio), n};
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
    for (const auto& name : opt->cases) {
      bool known = false;
      for (const auto& c : Cases()) known = known || c.name == name;
      if (!known) {
        throw ConfigError("--case: unknown case '" + name + "' (known: " + [] {
          std::string s;
          for (const auto& c : Cases()) {
            s += (s.empty() ? "" : ", ") + c.name;
          }
          return s;
        }() + ")");
      }
    }
    std::cout << std::left << std::setw(12) << "case" << std::right
              << std::setw(13) << "bare" << std::setw(13) << "finwing"
              << std::setw(8) << "ratio"
              << "  what\n";
    for (const auto& c : Cases()) {
      if (!opt->cases.empty() && std::find(opt->cases.begin(), opt->cases.end(),
                                           c.name) == opt->cases.end()) {
        continue;
      }
      const Result r = RunCase(c, opt->steps, opt->repeats);
      std::cout << std::left << std::setw(12) << c.name << std::right
                << std::fixed << std::setprecision(3);
      if (c.full_run) {
        std::cout << std::setw(11) << r.bare << " s" << std::setw(11)
                  << r.plugin << " s" << std::setw(8) << r.ratio << "  "
                  << c.what << "; " << std::setprecision(0)
                  << r.steps / r.plugin << " steps/s vs " << r.steps / r.bare
                  << " bare\n";
      } else {
        std::cout << std::setw(10) << r.bare / r.steps * 1e6 << " us"
                  << std::setw(10) << r.plugin / r.steps * 1e6 << " us"
                  << std::setw(8) << r.ratio << "  " << c.what << "\n";
      }
    }
  });
}

}  // namespace finwing::cli
