#include "runner/analytic/analytic_run.h"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "runner/analytic/group_dynamics.h"

namespace finwing::analytic {
namespace odeint = boost::numeric::odeint;

AnalyticFish::AnalyticFish(const FishDynamics& dynamics, const gait::Gait& gait)
    : dynamics_(dynamics),
      waveforms_(gait.Waveforms()),
      period_(gait.period()) {
  const size_t shape = dynamics.dofs() - 3;
  if (waveforms_.size() != shape) {
    throw std::invalid_argument(
        "analytic model: the gait has " + std::to_string(waveforms_.size()) +
        " coordinates, the fish " + std::to_string(shape) + " (2L)");
  }
}

void AnalyticFish::Shape(double t, VecX* s, VecX* sdot, VecX* sddot) const {
  const int n = static_cast<int>(waveforms_.size());
  s->resize(n);
  sdot->resize(n);
  sddot->resize(n);
  for (int k = 0; k < n; ++k) {
    const gait::PathSample p = waveforms_[k]->At(t);
    (*s)[k] = p.value;
    (*sdot)[k] = p.rate;
    (*sddot)[k] = p.accel;
  }
}

void AnalyticFish::Full(const GroupState& x, double t, VecX* q,
                        VecX* qdot) const {
  VecX s, sdot, sddot;
  Shape(t, &s, &sdot, &sddot);
  const int n = dynamics_.dofs();
  q->resize(n);
  qdot->resize(n);
  *q << x[0], x[1], x[2], s;
  *qdot << x[3], x[4], x[5], sdot;
}

void AnalyticFish::Rate(const GroupState& x, double t, GroupState* dxdt,
                        VecX* torques) const {
  VecX s, sdot, sddot;
  Shape(t, &s, &sdot, &sddot);
  const int n = dynamics_.dofs();
  VecX q(n), qdot(n);
  q << x[0], x[1], x[2], s;
  qdot << x[3], x[4], x[5], sdot;
  const Evaluation e = dynamics_.Evaluate(q, qdot);
  const GroupAcceleration g = SolveGroup(e.mass, e.bias - e.hydro, sddot);
  (*dxdt)[0] = x[3];
  (*dxdt)[1] = x[4];
  (*dxdt)[2] = x[5];
  (*dxdt)[3] = g.rddot[0];
  (*dxdt)[4] = g.rddot[1];
  (*dxdt)[5] = g.rddot[2];
  (*dxdt)[6] = g.torques.dot(sdot);
  (*dxdt)[7] = std::hypot(x[3], x[4]);
  if (torques) *torques = g.torques;
}

AnalyticResult AnalyticFish::Run(const AnalyticSettings& o) const {
  const auto wall0 = std::chrono::steady_clock::now();
  AnalyticResult r;
  r.window = gait::WholePeriods(o.average_from, o.duration, period_);
  // Observation times: the window's ends and the requested samples.
  std::vector<double> times = {0.0, r.window.from, r.window.to, o.duration};
  for (double t : o.sample_times) times.push_back(t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  long evaluations = 0;
  auto system = [&](const GroupState& x, GroupState& dxdt, double t) {
    ++evaluations;
    Rate(x, t, &dxdt);
  };
  GroupState at_from{}, at_end{};
  size_t next_sample = 0;
  auto observer = [&](const GroupState& x, double t) {
    if (o.on_observe) o.on_observe(t);
    if (t == r.window.from) at_from = x;
    if (t == r.window.to) at_end = x;
    while (next_sample < o.sample_times.size() &&
           o.sample_times[next_sample] <= t + 1e-12) {
      AnalyticSample s;
      s.t = t;
      Full(x, t, &s.q, &s.qdot);
      GroupState rate;
      Rate(x, t, &rate, &s.torques);
      s.joint_work = x[6];
      r.samples.push_back(std::move(s));
      ++next_sample;
    }
  };
  GroupState x0 = {0, 0, 0, o.initial_speed, 0, 0, 0, 0};
  auto stepper = odeint::make_dense_output(
      o.atol, o.rtol, odeint::runge_kutta_dopri5<GroupState>());
  r.steps = static_cast<long>(odeint::integrate_times(
      stepper, system, x0, times.begin(), times.end(), 1e-4, observer));
  r.rhs_evaluations = evaluations;
  const double window = r.window.to - r.window.from;
  r.mean_speed = (at_end[7] - at_from[7]) / window;
  r.turn_rate = (at_end[2] - at_from[2]) / window;
  r.distance = at_end[7];
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
          .count();
  return r;
}

}  // namespace finwing::analytic
