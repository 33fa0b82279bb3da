#include "runner/averaging/run_record.h"

#include <cmath>
#include <stdexcept>

namespace finwing::averaging {

RunRecord RecordRun(Simulation& sim, double duration, double sample,
                    double period) {
  if (!(duration > 0) || !(sample > 0) || !(period > 0)) {
    throw std::invalid_argument("RecordRun needs duration, sample, period > 0");
  }
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const int nq = m->nq, nv = m->nv;
  auto state_q = [&] {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(d->qpos, nq));
  };
  auto state_v = [&] {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(d->qvel, nv));
  };
  RunRecord r;
  const double t0 = d->time, dt = sim.timestep();
  const long steps = std::lround(duration / dt);
  const long per_period = std::max(1L, std::lround(period / dt));
  if (std::fabs(per_period * dt - period) > 1e-9 * period) {
    throw std::invalid_argument(
        "the period must be a whole number of time steps (StepForPeriod)");
  }
  const long per_sample = std::max(1L, std::lround(sample / dt));
  Eigen::VectorXd sum_q = Eigen::VectorXd::Zero(nq),
                  sum_v = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd q = state_q(), v = state_v();
  for (long k = 0; k <= steps; ++k) {
    if (k % per_sample == 0 || k == steps) {
      r.t.push_back(d->time - t0);
      r.q.push_back(q);
      r.qd.push_back(v);
    }
    if (k == steps) break;
    sim.Step();
    const Eigen::VectorXd q1 = state_q(), v1 = state_v();
    sum_q += 0.5 * dt * (q + q1);
    sum_v += 0.5 * dt * (v + v1);
    q = q1;
    v = v1;
    if ((k + 1) % per_period == 0) {
      const double span = per_period * dt;
      r.period_start.push_back(d->time - t0 - span);
      r.mean_q.push_back(sum_q / span);
      r.mean_qd.push_back(sum_v / span);
      sum_q.setZero();
      sum_v.setZero();
    }
  }
  return r;
}

double StepForPeriod(double period, double max_step,
                     const std::vector<double>& breakpoints, bool* aligned) {
  const long n0 =
      std::max(1L, std::lround(std::ceil(period / max_step - 1e-9)));
  // The smallest whole count of steps from n0 on (up to 4 n0) that puts every
  // breakpoint on a step boundary: RK4 stages across a jump of a square-wave
  // input cost O(h) per switch, enough to make a lightly damped mode wander.
  for (long n = n0; n <= 4 * n0; ++n) {
    bool ok = true;
    for (double b : breakpoints) {
      double f = std::fmod(b / period, 1.0);
      if (f < 0) f += 1;
      const double k = f * n;
      if (std::fabs(k - std::round(k)) > 1e-6) {
        ok = false;
        break;
      }
    }
    if (ok) {
      if (aligned) *aligned = true;
      return period / n;
    }
  }
  if (aligned) *aligned = breakpoints.empty();
  return period / n0;
}

Eigen::VectorXd MeanOfLastPeriods(const RunRecord& r, int periods) {
  if (r.mean_q.empty()) throw std::invalid_argument("no complete period");
  const int n = static_cast<int>(r.mean_q.size());
  const int k = std::min(std::max(periods, 1), n);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(r.mean_q[0].size());
  for (int i = n - k; i < n; ++i) sum += r.mean_q[i];
  return sum / k;
}

}  // namespace finwing::averaging
