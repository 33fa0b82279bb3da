#include "runner/tunnel/tunnel_run.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <vector>

#include "models/generator/ornithopter_generator.h"
#include "plugins/balance/balance_plugin.h"
#include "plugins/config/number_text.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "runner/run/gait_run.h"
#include "runner/run/timestep_policy.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::tunnel {
namespace {

constexpr double kRadToDeg = 180 / std::numbers::pi;

struct Series {
  std::vector<double> sums;  // one per period
  void Add(int period, double v) {
    if (period >= static_cast<int>(sums.size())) sums.resize(period + 1, 0.0);
    sums[period] += v;
  }
};

// Mean and sample standard deviation of the period means from `first` on.
std::pair<double, double> MeanSpread(const Series& s, int first, int steps) {
  const int n = static_cast<int>(s.sums.size()) - first;
  double mean = 0;
  for (int p = first; p < first + n; ++p) mean += s.sums[p] / steps;
  mean /= n;
  double var = 0;
  for (int p = first; p < first + n; ++p) {
    const double d = s.sums[p] / steps - mean;
    var += d * d;
  }
  return {mean, n > 1 ? std::sqrt(var / (n - 1)) : 0.0};
}

// qpos address of the left wing's outermost twist joint (twist_lN with the
// largest N, the generator's names), or -1 for rigid wings.
int TipTwist(const mjModel* m) {
  int best = -1, address = -1;
  for (int j = 0; j < m->njnt; ++j) {
    const char* name = m->names + m->name_jntadr[j];
    if (std::strncmp(name, "twist_l", 7) != 0) continue;
    const int number = std::atoi(name + 7);
    if (number > best) {
      best = number;
      address = m->jnt_qposadr[j];
    }
  }
  return address;
}

}  // namespace

TunnelResult RunTunnelPoint(const TunnelModel& model, double alpha, double re,
                            double freq_hz, const TunnelSettings& settings) {
  const bool flapping = freq_hz > 0;
  auto sim = Simulation::FromModel(model.model(), model.path());
  sim->plugins()
      .medium_plugin(model.path())
      .SetVelocity(Eigen::Vector3d(model.Speed(re), 0, 0));
  BalancePlugin* balance = sim->plugins().All<BalancePlugin>()[0];
  GaitServoPlugin* servo = sim->plugins().All<GaitServoPlugin>()[0];
  mjModel* m = sim->mutable_model();
  const auto q = ornithopter::FuselageQuat(alpha);
  for (int i = 0; i < 4; ++i)
    m->body_quat[4 * balance->model_body() + i] = q[i];
  double period = settings.hold_period;
  if (flapping) {
    servo->SetGait({{gait::kOmegaHz, FormatNumber(freq_hz)}},
                   "tunnel: key 'freq_hz'");
    period = servo->gait().period();
  } else {
    servo->ReplaceGait(model.held_gait(), model.path() + ": held wings");
  }
  mjData* d = sim->data();
  servo->SetStateOnPath(m, d);
  // The one time-step policy; N samples tile each period exactly. Held
  // wings need no resolution of a stroke, only the bound and the time
  // constant.
  run::TimestepPolicy policy;
  policy.min_steps_per_period = flapping ? settings.min_steps : 1;
  const run::TimestepChoice choice = run::ChooseTimestep(
      period, flapping ? run::MaxPathRate(*servo) : 0.0,
      run::FastestTimeConstant(*sim, run::FreeDofs(m, servo->dofs())),
      sim->model_timestep(), policy);
  const int n = static_cast<int>(choice.steps_per_period);
  TunnelResult r;
  r.dt = choice.timestep;
  sim->set_timestep(r.dt);
  const int tip = TipTwist(m);
  Series lift, drag, moment, power;
  double twist_sum = 0, twist_min = INFINITY, twist_max = -INFINITY;
  const int settle = settings.settle_periods;
  long step = 0;
  sim->set_step_observer([&] {
    const int p = static_cast<int>(step / n);
    const Eigen::Vector3d f = balance->LoadForce(d);
    lift.Add(p, f.z());
    drag.Add(p, f.x());
    moment.Add(p, balance->LoadMoment(d).y());
    double w = 0;
    for (size_t j = 0; j < servo->dofs().size(); ++j) {
      w += servo->torques()[j] * d->qvel[servo->dofs()[j]];
    }
    power.Add(p, w);
    if (p >= settle && tip >= 0) {
      const double twist = d->qpos[tip];
      twist_sum += twist;
      twist_min = std::min(twist_min, twist);
      twist_max = std::max(twist_max, twist);
    }
  });
  const long total = static_cast<long>(settle + settings.periods) * n;
  for (step = 0; step < total; ++step) sim->Step();
  r.steps = total;
  r.u = model.Speed(re);
  r.k = std::numbers::pi * freq_hz * model.chord() / r.u;
  const double qs = 0.5 * model.density() * r.u * r.u * model.area();
  const auto [l, l_spread] = MeanSpread(lift, settle, n);
  const auto [dr, d_spread] = MeanSpread(drag, settle, n);
  r.lift = l;
  r.drag = dr;
  r.cl = l / qs;
  r.cd = dr / qs;
  r.cl_spread = l_spread / qs;
  r.cd_spread = d_spread / qs;
  r.cm = MeanSpread(moment, settle, n).first / (qs * model.chord());
  r.power = MeanSpread(power, settle, n).first;
  if (tip < 0) {
    r.twist_mean_deg = r.twist_amp_deg = std::nan("");
  } else {
    r.twist_mean_deg =
        twist_sum / (static_cast<double>(settings.periods) * n) * kRadToDeg;
    r.twist_amp_deg = 0.5 * (twist_max - twist_min) * kRadToDeg;
  }
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number > 0) {
      r.warning = "MuJoCo warning " + std::to_string(w);
    }
  }
  return r;
}

}  // namespace finwing::tunnel
