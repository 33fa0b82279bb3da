// Steps that end at the kinks of the force laws. RK4's error analysis needs
// a smooth right-hand side; (3.16)'s |v_rel x b1| has a kink each time a
// foil's flow crosses its chord, and a step across one loses two orders, so
// that errors of fast gaits shrink erratically with the step. A step whose
// switching values change sign is taken again in parts that end where the
// straight line through the values at its start and end crosses zero.
#include <cmath>
#include <cstring>

#include "plugins/host/simulation.h"

namespace finwing {
namespace {

// A kink this close to a step's boundary (as a fraction of the step) needs
// no part of its own.
constexpr double kNegligibleFraction = 1e-9;
// A kink estimate is taken again when one secant step moves it by more than
// this fraction of the step.
constexpr double kRelocateFraction = 1e-7;

// The first value not yet `handled` that changes sign between `at` (at
// fraction `done` of the step) and `end` (at 1), and where the straight line
// between them crosses zero; index -1 when none does.
struct Kink {
  int index = -1;
  double fraction = 1;
};
Kink NextKink(const std::vector<double>& at, double done,
              const std::vector<double>& end,
              const std::vector<bool>& handled) {
  Kink first;
  for (size_t i = 0; i < at.size() && i < end.size(); ++i) {
    if (handled[i] || !(at[i] * end[i] < 0)) continue;
    const double f = done + (1 - done) * at[i] / (at[i] - end[i]);
    if (f < first.fraction) first = {static_cast<int>(i), f};
  }
  if (first.fraction - done < kNegligibleFraction ||
      1 - first.fraction < kNegligibleFraction) {
    first.index = -1;
  }
  return first;
}

// Restores opt.timestep when a part throws.
class TimestepScope {
 public:
  explicit TimestepScope(mjModel* m) : m_(m), h_(m->opt.timestep) {}
  ~TimestepScope() { m_->opt.timestep = h_; }
  TimestepScope(const TimestepScope&) = delete;
  TimestepScope& operator=(const TimestepScope&) = delete;

 private:
  mjModel* m_;
  mjtNum h_;
};

}  // namespace

void Simulation::SaveStepStart() {
  const int nq = m_->nq, nv = m_->nv, na = m_->na;
  start_state_.resize(nq + nv + na);
  start_rate_.resize(nv + na);
  std::memcpy(start_state_.data(), d_->qpos, sizeof(mjtNum) * nq);
  std::memcpy(start_state_.data() + nq, d_->qvel, sizeof(mjtNum) * nv);
  std::memcpy(start_state_.data() + nq + nv, d_->act, sizeof(mjtNum) * na);
  std::memcpy(start_rate_.data(), d_->qacc, sizeof(mjtNum) * nv);
  std::memcpy(start_rate_.data() + nv, d_->act_dot, sizeof(mjtNum) * na);
}

// RK4 reads only the state and its rates from the forward pass.
void Simulation::LoadStepStart() {
  const int nq = m_->nq, nv = m_->nv, na = m_->na;
  std::memcpy(d_->qpos, start_state_.data(), sizeof(mjtNum) * nq);
  std::memcpy(d_->qvel, start_state_.data() + nq, sizeof(mjtNum) * nv);
  std::memcpy(d_->act, start_state_.data() + nq + nv, sizeof(mjtNum) * na);
  std::memcpy(d_->qacc, start_rate_.data(), sizeof(mjtNum) * nv);
  std::memcpy(d_->act_dot, start_rate_.data() + nv, sizeof(mjtNum) * na);
}

void Simulation::StepLocatingKinks() {
  plugins_->SwitchingValues(&switching_start_);
  // History buffers and other libraries' plugin states advance in a step and
  // cannot be taken back with the state.
  if (switching_start_.empty() || m_->nhistory > 0 || plugin_state_advances_) {
    StepRK4();
    return;
  }
  const mjtNum t0 = d_->time;
  const mjtNum h = m_->opt.timestep;
  SaveStepStart();
  StepRK4();
  // RK4's last stage evaluates the forces near the state at t0 + h.
  plugins_->SwitchingValues(&switching_end_);
  kink_handled_.assign(switching_start_.size(), false);
  Kink kink = NextKink(switching_start_, 0, switching_end_, kink_handled_);
  if (kink.index < 0) return;
  ++split_steps_;
  TimestepScope restore_timestep(m_);
  // From `done` (the state saved, its values in switching_start_), a part to
  // the estimated kink, then one secant step on the value there.
  double done = 0;
  auto part_to = [&](double fraction) {
    LoadStepStart();
    d_->time = t0 + done * h;
    m_->opt.timestep = (fraction - done) * h;
    StepRK4();
    Forward(false);
    plugins_->SwitchingValues(&switching_part_);
  };
  while (kink.index >= 0) {
    const int i = kink.index;
    part_to(kink.fraction);
    const double s_done = switching_start_[i], s_end = switching_end_[i];
    const double s_kink = switching_part_[i];
    const double relocated =
        s_kink * s_done > 0
            ? kink.fraction + (1 - kink.fraction) * s_kink / (s_kink - s_end)
            : done + (kink.fraction - done) * s_done / (s_done - s_kink);
    if (std::fabs(relocated - kink.fraction) > kRelocateFraction &&
        relocated - done > kNegligibleFraction &&
        1 - relocated > kNegligibleFraction) {
      kink.fraction = relocated;
      part_to(kink.fraction);
    }
    kink_handled_[i] = true;
    done = kink.fraction;
    SaveStepStart();
    switching_start_.swap(switching_part_);
    kink = NextKink(switching_start_, done, switching_end_, kink_handled_);
  }
  LoadStepStart();
  d_->time = t0 + done * h;
  m_->opt.timestep = (1 - done) * h;
  StepRK4();
  d_->time = t0 + h;  // on the grid of whole steps, free of round-off
}

}  // namespace finwing
