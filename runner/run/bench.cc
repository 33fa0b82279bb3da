#include "runner/run/bench.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <memory>

#include "assets/output_file.h"
#include "plugins/host/simulation.h"
#include "runner/output/paths.h"
#include "runner/run/bare_model.h"
#include "runner/run/gait_run.h"

namespace finwing::run {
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

using States = std::vector<std::vector<mjtNum>>;

// The plugin model's shared states before each of `steps` steps, from one
// second after rest with qvel[0] = 0.3.
States MovingStates(Simulation& sim, const mjModel* bare, long steps) {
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
  States states(static_cast<size_t>(std::min(steps, kMaxRecordedSteps)),
                std::vector<mjtNum>(size));
  for (auto& state : states) {
    mj_getState(sim.model(), sim.data(), state.data(), kSharedState);
    sim.Step();
  }
  return states;
}

// The plugin model of a case and its bare twin, with the work timed on each.
struct BenchPair {
  std::unique_ptr<Simulation> sim;
  mjModel* bare_m = nullptr;
  mjData* bare_d = nullptr;
  States states;  // replayed by both (empty for a full run)
  long steps = 0;
  std::function<void()> plugin_work, bare_work;
  BenchPair() = default;
  BenchPair(const BenchPair&) = delete;
  BenchPair& operator=(const BenchPair&) = delete;
  ~BenchPair() {
    mj_deleteData(bare_d);
    mj_deleteModel(bare_m);
  }
};

// `finwing run` with its defaults against as long a coast of the bare tree.
void SetFullRunWork(BenchPair& p) {
  p.steps = std::lround(30.0 / p.bare_m->opt.timestep);
  p.plugin_work = [&p] {
    RunSettings s;
    s.record = false;
    GaitRun run(*p.sim, s);
    run.Run();
  };
  p.bare_work = [&p] {
    mj_resetData(p.bare_m, p.bare_d);
    p.bare_d->qvel[0] = 0.3;
    for (long i = 0; i < p.steps; ++i) mj_step(p.bare_m, p.bare_d);
  };
}

// Both models step through the recorded states; setting the state costs
// both the same (a copy of time, qpos, qvel).
void SetReplayWork(BenchPair& p, long steps) {
  p.steps = steps;
  p.states = MovingStates(*p.sim, p.bare_m, steps);
  const auto state = [&p](long i) {
    return p.states[static_cast<size_t>(i) % p.states.size()].data();
  };
  p.plugin_work = [&p, state] {
    p.sim->Reset();
    for (long i = 0; i < p.steps; ++i) {
      mj_setState(p.sim->model(), p.sim->data(), state(i), kSharedState);
      p.sim->Step();
    }
  };
  p.bare_work = [&p, state] {
    mj_resetData(p.bare_m, p.bare_d);
    for (long i = 0; i < p.steps; ++i) {
      mj_setState(p.bare_m, p.bare_d, state(i), kSharedState);
      mj_step(p.bare_m, p.bare_d);
    }
  };
}

struct CaseTiming {
  double bare;  // seconds per block (steps, or one run)
  double plugin;
  double ratio;  // median of the blocks' ratios
  long steps;
};

CaseTiming TimeCase(const BenchCase& c, int steps, int repeats) {
  const std::string path = output::BundledModel(c.model);
  const std::string xml = assets::ReadFile(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  BenchPair p;
  p.sim =
      c.strip_servo
          ? std::make_unique<Simulation>(
                CompileWithoutPlugins(xml, path, dir, {"finwing.gait_servo"}),
                path)
          : Simulation::FromXml(xml, path, dir);
  p.bare_m = CompileWithoutPlugins(xml, path, dir);
  p.bare_d = mj_makeData(p.bare_m);
  if (c.full_run) {
    SetFullRunWork(p);
  } else {
    SetReplayWork(p, steps);
  }
  Seconds(p.plugin_work);  // warm-up
  Seconds(p.bare_work);
  std::vector<double> bare, plugin, ratio;
  for (int r = 0; r < repeats; ++r) {
    const double b = Seconds(p.bare_work);
    const double t = Seconds(p.plugin_work);
    bare.push_back(b);
    plugin.push_back(t);
    ratio.push_back(t / b);
  }
  return {Median(bare), Median(plugin), Median(ratio), p.steps};
}

void PrintRow(const BenchCase& c, const CaseTiming& r, std::ostream& report) {
  report << std::left << std::setw(12) << c.name << std::right << std::fixed
         << std::setprecision(3);
  if (c.full_run) {
    report << std::setw(11) << r.bare << " s" << std::setw(11) << r.plugin
           << " s" << std::setw(8) << r.ratio << "  " << c.what << "; "
           << std::setprecision(0) << r.steps / r.plugin << " steps/s vs "
           << r.steps / r.bare << " bare\n";
  } else {
    report << std::setw(10) << r.bare / r.steps * 1e6 << " us" << std::setw(10)
           << r.plugin / r.steps * 1e6 << " us" << std::setw(8) << r.ratio
           << "  " << c.what << "\n";
  }
}

}  // namespace

std::vector<std::string> BenchCaseNames() {
  std::vector<std::string> names;
  for (const auto& c : Cases()) names.push_back(c.name);
  return names;
}

void RunBench(const BenchSettings& settings, std::ostream& report) {
  report << std::left << std::setw(12) << "case" << std::right << std::setw(13)
         << "bare" << std::setw(13) << "finwing" << std::setw(8) << "ratio"
         << "  what\n";
  for (const auto& c : Cases()) {
    const auto& chosen = settings.cases;
    if (!chosen.empty() &&
        std::find(chosen.begin(), chosen.end(), c.name) == chosen.end()) {
      continue;
    }
    PrintRow(c, TimeCase(c, settings.steps, settings.repeats), report);
  }
}

}  // namespace finwing::run
