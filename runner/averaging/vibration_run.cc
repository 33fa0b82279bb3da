#include "runner/averaging/vibration_run.h"

#include <algorithm>
#include <string>

namespace finwing::averaging {

VibrationRun RunVibration(Simulation& sim, VibrationPlugin& plugin,
                          const gait::InputWaveforms& inputs,
                          const VibrationRunSettings& s) {
  const mjModel* m = sim.model();
  if (!(s.omega > 0) || !(s.duration > 0) || !(s.max_step > 0)) {
    throw ConfigError(sim.source() +
                      ": the vibration run needs omega, "
                      "duration and max_step > 0");
  }
  if (s.q0.size() != m->nq || (s.qd0.size() != 0 && s.qd0.size() != m->nv)) {
    throw ConfigError(sim.source() + ": the initial state needs " +
                      std::to_string(m->nq) + " positions and " +
                      std::to_string(m->nv) + " velocities");
  }
  auto keys = inputs.ToKeys();
  keys[VibrationPlugin::kOmega] = std::to_string(s.omega);
  plugin.SetInputs(keys, sim.source() + ": vibration run");
  VibrationRun out;
  out.period = plugin.period();
  out.timestep =
      StepForPeriod(out.period, std::min(s.max_step, out.period / 100),
                    plugin.Breakpoints(), &out.aligned);
  sim.set_timestep(out.timestep);
  sim.Reset();
  mjData* d = sim.data();
  for (int k = 0; k < m->nq; ++k) d->qpos[k] = s.q0[k];
  for (int k = 0; k < s.qd0.size(); ++k) d->qvel[k] = s.qd0[k];
  const double sample =
      s.sample > 0 ? s.sample : std::min(0.01, out.period / 20);
  out.record = RecordRun(sim, s.duration, sample, out.period);
  return out;
}

}  // namespace finwing::averaging
