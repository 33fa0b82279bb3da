#include "runner/run/bench.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <memory>

#include "assets/output_file.h"
#include "plugins/host/simulation.h"
#include "plugins/host/stages.h"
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
  // --gait overrides: the motion starts as `finwing run` starts it, with the
  // time step of its policy (else from rest, at the model's time step).
  std::map<std::string, std::string> gait = {};
};

const std::vector<BenchCase>& Cases() {
  static const std::vector<BenchCase> cases = {
      {"three-foils", "bench_three_foils.xml",
       "3 foils on a 3-link flag, RK4 (target <= 1.3)"},
      {"tuna-hydro", "tuna.xml",
       "tuna chain: foils, downwash, added mass, RK4 (target <= 2.5)", true},
      {"tuna-servo", "tuna.xml",
       "tuna chain with the gait servo as well, RK4 (target <= 1.5)"},
      {"appendix-40hz",
       "tuna_appendix.xml",
       "App. D.2 fish at 40 Hz, 55 deg, the step of its finwing run",
       false,
       false,
       {{"omega_hz", "40"}, {"amp_deg", "55"}}},
      {"tuna-run", "tuna.xml",
       "finwing run, default 30 s, against as many bare mj_steps at its step",
       false, true},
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

// The start of the motion: from rest with qvel[0] = 0.3, or as `finwing run`
// starts the case's gait (its state on the path, its time step).
void StartMotion(Simulation& sim, const BenchCase& c) {
  if (c.gait.empty()) {
    sim.Reset();
    sim.data()->qvel[0] = 0.3;
    return;
  }
  RunSettings settings;
  settings.gait = c.gait;
  settings.gait_origin = "bench case " + c.name;
  GaitRun(sim, settings).Start();
}

// The plugin model's shared states before each of `steps` steps, from one
// second after the start of its motion.
States MovingStates(Simulation& sim, const BenchCase& c, const mjModel* bare,
                    long steps) {
  if (mj_stateSize(sim.model(), kSharedState) !=
      mj_stateSize(bare, kSharedState)) {
    throw ConfigError("bench: the bare model's tree differs from the model's");
  }
  StartMotion(sim, c);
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

// `finwing run` with its defaults against as many steps of a coast of the
// bare tree at the run's (last) time step.
void SetFullRunWork(BenchPair& p) {
  p.plugin_work = [&p] {
    RunSettings s;
    s.record = false;
    GaitRun run(*p.sim, s);
    const RunSummary summary = run.Run();
    p.steps = summary.steps;
    p.bare_m->opt.timestep = summary.timesteps.back().choice.timestep;
  };
  p.plugin_work();
  p.bare_work = [&p] {
    mj_resetData(p.bare_m, p.bare_d);
    p.bare_d->qvel[0] = 0.3;
    for (long i = 0; i < p.steps; ++i) mj_step(p.bare_m, p.bare_d);
  };
}

// Both models step through the recorded states; setting the state costs
// both the same (a copy of time, qpos, qvel). The plugin model steps as
// `finwing run` steps it: without the sensors, which it does not read.
void SetReplayWork(BenchPair& p, const BenchCase& c, long steps) {
  p.steps = steps;
  p.states = MovingStates(*p.sim, c, p.bare_m, steps);
  p.bare_m->opt.timestep = p.sim->timestep();
  p.sim->set_step_sensors(false);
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
  // Seconds per block (steps, or one run): bare mj_step, bare mj_step
  // without the stages finwing skips, finwing.
  double bare, bare_skipped, plugin;
  double ratio, ratio_skipped;  // finwing over each, medians of the blocks
  long steps;
  int skipped;  // mjtDisableBit flags finwing's step goes without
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
    SetReplayWork(p, c, steps);
  }
  // The stages Simulation switched off at load, and the sensors, which
  // neither the run nor the replay evaluates in its steps.
  const int own = p.bare_m->opt.disableflags;
  const int skipped = (p.sim->model()->opt.disableflags & ~own) | mjDSBL_SENSOR;
  const auto bare = [&p](int flags) {
    p.bare_m->opt.disableflags = flags;
    return Seconds(p.bare_work);
  };
  Seconds(p.plugin_work);  // warm-up
  bare(own);
  bare(own | skipped);
  std::vector<double> b, s, t, ratio, ratio_skipped;
  for (int r = 0; r < repeats; ++r) {
    b.push_back(bare(own));
    s.push_back(bare(own | skipped));
    t.push_back(Seconds(p.plugin_work));
    ratio.push_back(t.back() / b.back());
    ratio_skipped.push_back(t.back() / s.back());
  }
  return {Median(b), Median(s), Median(t), Median(ratio), Median(ratio_skipped),
          p.steps,   skipped};
}

void PrintRow(const BenchCase& c, const CaseTiming& r, std::ostream& report) {
  report << std::left << std::setw(14) << c.name << std::right << std::fixed
         << std::setprecision(3);
  const double scale = c.full_run ? 1.0 : 1e6 / r.steps;
  const char* unit = c.full_run ? " s " : " us";
  for (double t : {r.bare, r.bare_skipped, r.plugin}) {
    report << std::setw(9) << t * scale << unit;
  }
  report << std::setw(8) << r.ratio << std::setw(8) << r.ratio_skipped << "  "
         << c.what << "; skips " << StageNames(r.skipped);
  if (c.full_run) {
    report << "; " << std::setprecision(0) << r.steps / r.plugin
           << " steps/s vs " << r.steps / r.bare << " bare";
  }
  report << "\n";
}

}  // namespace

std::vector<std::string> BenchCaseNames() {
  std::vector<std::string> names;
  for (const auto& c : Cases()) names.push_back(c.name);
  return names;
}

void RunBench(const BenchSettings& settings, std::ostream& report) {
  report << std::left << std::setw(14) << "case" << std::right << std::setw(12)
         << "bare" << std::setw(12) << "bare-skip" << std::setw(12) << "finwing"
         << std::setw(8) << "/bare" << std::setw(8) << "/skip"
         << "  what; stages finwing's step skips\n";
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
