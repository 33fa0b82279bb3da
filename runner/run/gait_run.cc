#include "runner/run/gait_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>

#include "assets/interrupt.h"
#include "plugins/foil/foil_plugin.h"
#include "plugins/foil_sensor/foil_sensor_plugin.h"
#include "runner/output/progress.h"

namespace finwing::run {
namespace {

constexpr int kPeriodSamples = 4096;

// "0.05 s", shortest form (std::to_string would print 0.050000).
std::string Seconds(double t) {
  std::ostringstream os;
  os << t << " s";
  return os.str();
}

int JointDof(const mjModel* m, const char* name) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name);
  return j < 0 ? -1 : m->jnt_dofadr[j];
}

}  // namespace

std::optional<fish::Morphology> ModelMorphology(const mjModel* m,
                                                const std::string& source) {
  for (int i = 0; i < m->ntext; ++i) {
    if (std::strcmp(m->names + m->name_textadr[i], kMorphologyText) != 0) {
      continue;
    }
    Config config(source + ": <text name=\"" + kMorphologyText + "\">",
                  m->text_data + m->text_adr[i]);
    return fish::Morphology::FromConfig(config);
  }
  return std::nullopt;
}

double CostEnergy(const GaitServoPlugin& servo) {
  const double T = servo.gait().period();
  double sum = 0;
  for (int i = 0; i < kPeriodSamples; ++i) {
    for (const auto& p : servo.CoordinatePaths(T * i / kPeriodSamples)) {
      sum += p.accel * p.accel;
    }
  }
  return std::sqrt(sum / kPeriodSamples);
}

double StrokeLength(const GaitServoPlugin& servo,
                    const fish::Morphology& morphology) {
  const double T = servo.gait().period();
  const int n = 2 * morphology.links;
  std::vector<double> lo(n, 1e300), hi(n, -1e300), length(n);
  for (int i = 0; i < morphology.links; ++i) {
    length[2 * i] = morphology.peduncle_length(i);
    length[2 * i + 1] = morphology.fin_length(i);
  }
  for (int s = 0; s < kPeriodSamples; ++s) {
    const auto paths = servo.CoordinatePaths(T * s / kPeriodSamples);
    // Body frame: link k points along (-cos phi_k, -sin phi_k); the lateral
    // coordinate of its trailing edge is -sum_{j<=k} l_j sin phi_j.
    double y = 0;
    for (int k = 0; k < n; ++k) {
      y -= length[k] * std::sin(paths[k].value);
      lo[k] = std::min(lo[k], y);
      hi[k] = std::max(hi[k], y);
    }
  }
  double sl = 0;
  for (int k = 0; k < n; ++k) sl = std::max(sl, hi[k] - lo[k]);
  return sl;
}

const RequestKeys<RunSettings>& RunKeys() {
  using S = RunSettings;
  static const RequestKeys<S> keys = [] {
    RequestKeys<S> k("run");
    k.Number(
         "duration", [](S& s) -> double& { return s.duration; }, "s",
         {0, kMaxDuration, true, false}, "Simulated time")
        .Number(
            "average_from", [](S& s) -> double& { return s.average_from; }, "s",
            Range::Closed(0, kMaxDuration),
            "The averages are over the whole gait periods in t >= this")
        .OptionalNumber(
            "initial_speed",
            [](S& s) -> std::optional<double>& { return s.initial_speed; },
            "m/s", Range::Closed(-100, 100),
            "Initial forward speed of a fish along its heading",
            "0.3 for a fish (App. D.2), 0 otherwise")
        .Number(
            "sample_interval",
            [](S& s) -> double& { return s.sample_interval; }, "s",
            Range::Closed(0, kMaxDuration),
            "Time-series interval; 0: min(5 ms, period / 40)")
        .OptionalNumber(
            "timestep",
            [](S& s) -> std::optional<double>& { return s.timestep; }, "s",
            {0, 1, true, false}, "A fixed time step instead of the policy's",
            "the time-step policy (docs/timestep.md)")
        .OptionalChoice<Integrator>(
            "integrator",
            [](S& s) -> std::optional<Integrator>& { return s.integrator; },
            IntegratorNames(), "MuJoCo's integrator", "the model's");
    return k;
  }();
  return keys;
}

GaitRun::GaitRun(Simulation& sim, const RunSettings& settings)
    : sim_(sim), settings_(settings) {
  const std::string& where = sim.source();
  RunKeys().Check(settings);
  if (!(settings.average_from < settings.duration)) {
    throw ConfigError(
        "run: key 'average_from': the averaging window "
        "starts at " +
        Seconds(settings.average_from) +
        ", not before the end of the run (key 'duration', " +
        Seconds(settings.duration) +
        "); give a longer duration or an earlier average_from");
  }
  if (settings.integrator) sim.set_integrator(*settings.integrator);
  auto servos = sim.plugins().All<GaitServoPlugin>();
  if (servos.size() > 1) {
    throw ConfigError(where + ": more than one gait_servo instance");
  }
  servo_ = servos.empty() ? nullptr : servos[0];
  if (!settings.gait.empty()) {
    if (!servo_) {
      throw ConfigError(where + ": " + settings.gait_origin +
                        " given but the model has no gait_servo plugin");
    }
    servo_->SetGait(settings.gait, settings.gait_origin);
  }
  morphology_ = ModelMorphology(sim.model(), where);
  foils_ = sim.plugins().All<FoilPlugin>();
  foil_sensors_ = sim.plugins().All<FoilSensorPlugin>();
  const mjModel* m = sim.model();
  x_dof_ = JointDof(m, "x");
  y_dof_ = JointDof(m, "y");
  theta_dof_ = JointDof(m, "theta");
  summary_.fish = morphology_ && x_dof_ >= 0 && y_dof_ >= 0 &&
                  theta_dof_ >= 0 && servo_ != nullptr;
  const double period = servo_ ? servo_->gait().period() : settings.duration;
  sample_interval_ = settings.sample_interval > 0
                         ? settings.sample_interval
                         : std::min(0.005, period / 40);
  const double rows = settings.duration / sample_interval_;
  if (settings.record && rows > kMaxSeriesRows) {
    throw ConfigError("run: key 'sample_interval': a time series of " +
                      Seconds(settings.duration) + " every " +
                      Seconds(sample_interval_) + " holds " +
                      std::to_string(static_cast<long>(std::ceil(rows))) +
                      " rows, more than " +
                      std::to_string(static_cast<long>(kMaxSeriesRows)) +
                      "; give a larger sample_interval or a shorter duration");
  }
  free_dofs_ = FreeDofs(m, servo_ ? servo_->dofs() : std::vector<int>{});
  max_path_rate_ = servo_ ? MaxPathRate(*servo_) : 0.0;
  check_interval_ = servo_ ? period : 0.1;
}

double MaxPathRate(const GaitServoPlugin& servo) {
  const double T = servo.gait().period();
  const std::vector<bool>& angular = servo.layout().angular;
  double rate = 0;
  for (int i = 0; i < kPeriodSamples; ++i) {
    const auto paths = servo.CoordinatePaths(T * i / kPeriodSamples);
    for (size_t k = 0; k < paths.size(); ++k) {
      if (k < angular.size() && angular[k]) {
        rate = std::max(rate, std::fabs(paths[k].rate));
      }
    }
  }
  return rate;
}

TimestepChoice GaitRun::PolicyTimestep() {
  const double period = servo_ ? servo_->gait().period() : 0.0;
  return ChooseTimestep(period, max_path_rate_,
                        FastestTimeConstant(sim_, free_dofs_),
                        sim_.model_timestep(), settings_.timestep_policy);
}

void GaitRun::CheckTimestep() {
  next_check_ = 2 * next_check_;
  if (settings_.timestep) return;
  const TimestepChoice c = PolicyTimestep();
  if (c.timestep < sim_.timestep() * (1 - 1e-12)) {
    sim_.set_timestep(c.timestep);
    summary_.timesteps.push_back({sim_.data()->time, c});
  }
}

void GaitRun::Sample() {
  const mjModel* m = sim_.model();
  const mjData* d = sim_.data();
  if (series_.columns.empty()) {
    auto& c = series_.columns;
    c.push_back("t");
    if (summary_.fish) {
      for (const char* s : {"x", "y", "theta", "vx", "vy", "omega"}) {
        c.push_back(s);
      }
    }
    if (servo_) {
      const bool body_relative = servo_->body_relative();
      for (int j : servo_->joint_ids()) {
        const std::string name = m->names + m->name_jntadr[j];
        c.push_back((body_relative ? "phi_" : "q_") + name);
      }
      for (int j : servo_->joint_ids()) {
        c.push_back(std::string("torque_") + (m->names + m->name_jntadr[j]));
      }
    } else {
      for (int j = 0; j < m->njnt; ++j) {
        if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) {
          c.push_back(std::string("q_") + (m->names + m->name_jntadr[j]));
        }
      }
    }
    for (const auto* f : foils_) {
      for (const char* s :
           {"_lift_x", "_lift_y", "_drag_x", "_drag_y", "_alpha"}) {
        c.push_back(f->instance_name() + s);
      }
    }
    for (const auto* f : foil_sensors_) {
      for (const char* s : FoilSensorPlugin::ValueNames()) {
        c.push_back(f->instance_name() + "_" + s);
      }
    }
  }
  auto& v = series_.values;
  v.push_back(d->time);
  if (summary_.fish) {
    for (int dof : {x_dof_, y_dof_, theta_dof_}) {
      v.push_back(d->qpos[m->jnt_qposadr[m->dof_jntid[dof]]]);
    }
    for (int dof : {x_dof_, y_dof_, theta_dof_}) v.push_back(d->qvel[dof]);
  }
  if (servo_) {
    double phi = 0;
    for (int j : servo_->joint_ids()) {
      const double q = d->qpos[m->jnt_qposadr[j]];
      phi = servo_->body_relative() ? phi + q : q;
      v.push_back(phi);
    }
    for (int dof : servo_->dofs()) v.push_back(d->qfrc_actuator[dof]);
  } else {
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) {
        v.push_back(d->qpos[m->jnt_qposadr[j]]);
      }
    }
  }
  for (const auto* f : foils_) {
    const auto& s = f->state();
    v.insert(v.end(),
             {s.lift.x(), s.lift.y(), s.drag.x(), s.drag.y(), s.alpha()});
  }
  // What the sensors would read, from the state the steps left (after the
  // forward pass at d->time), without their stage in every step.
  for (const auto* f : foil_sensors_) {
    v.resize(v.size() + FoilSensorPlugin::kDim);
    f->Values(d, v.data() + v.size() - FoilSensorPlugin::kDim);
  }
}

void GaitRun::StopIfInterrupted() const {
  const int signal = assets::InterruptSignal();
  if (signal == 0) return;
  throw assets::Interrupted(sim_.source() + ": " + assets::SignalName(signal) +
                                " at t = " + Seconds(sim_.data()->time) +
                                " of " + Seconds(settings_.duration),
                            signal);
}

void GaitRun::Observe() {
  const mjModel* m = sim_.model();
  const mjData* d = sim_.data();
  const double t = d->time;
  const double h = t - last_time_;
  // Force impulses: trapezoid between successive step starts.
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < foils_.size(); ++k) {
    const Eigen::Vector3d f = foils_[k]->state().lift + foils_[k]->state().drag;
    if (t > 0) summary_.impulses[k].impulse += 0.5 * h * (f + last_force_[k]);
    last_force_[k] = f;
    total += f;
  }
  if (t > 0 && servo_) {
    // Per-period impulses: split the step at a period boundary, the force
    // interpolated linearly, so each period covers exactly [kT, (k+1)T].
    const double T = servo_->gait().period();
    const double boundary = (period_index_ + 1) * T;
    if (t >= boundary - 1e-12 * T) {
      const double a = std::clamp((boundary - last_time_) / h, 0.0, 1.0);
      const Eigen::Vector3d f_b = last_total_ + a * (total - last_total_);
      period_impulse_ += 0.5 * a * h * (last_total_ + f_b);
      summary_.period_impulses.push_back(period_impulse_);
      period_impulse_ = 0.5 * (1 - a) * h * (f_b + total);
      ++period_index_;
    } else {
      period_impulse_ += 0.5 * h * (last_total_ + total);
    }
  }
  last_total_ = total;
  if (servo_) {
    const auto paths = servo_->JointPaths(t);
    for (size_t k = 0; k < servo_->joint_ids().size(); ++k) {
      const double q = d->qpos[m->jnt_qposadr[servo_->joint_ids()[k]]];
      summary_.max_tracking_error =
          std::max(summary_.max_tracking_error, std::fabs(q - paths[k].value));
    }
  }
  if (settings_.record && t >= next_sample_ - 1e-12) {
    Sample();
    next_sample_ += sample_interval_;
  }
  last_time_ = t;
  const double dt = sim_.timestep();
  if (settings_.steady_state && summary_.fish) {
    // Rectangle rule over [t, t + dt) for the period holding t.
    period_speed_ += dt * std::hypot(d->qvel[x_dof_], d->qvel[y_dof_]);
    period_turn_ += dt * d->qvel[theta_dof_];
    double power = 0;
    for (int dof : servo_->dofs())
      power += d->qfrc_actuator[dof] * d->qvel[dof];
    period_power_ += dt * power;
    period_time_ += dt;
  }
  if (t < window_.from - 1e-6 * dt || t >= window_.to - 1e-6 * dt) return;
  // Rectangle rule over [t, t + dt) inside the window.
  if (summary_.fish) {
    if (!window_started_) {
      window_started_ = true;
      window_start_nose_ =
          Eigen::Vector2d(d->qpos[m->jnt_qposadr[m->dof_jntid[x_dof_]]],
                          d->qpos[m->jnt_qposadr[m->dof_jntid[y_dof_]]]);
    }
    speed_integral_ += dt * std::hypot(d->qvel[x_dof_], d->qvel[y_dof_]);
    turn_integral_ += dt * d->qvel[theta_dof_];
  }
  if (servo_) {
    double power = 0;
    for (int dof : servo_->dofs())
      power += d->qfrc_actuator[dof] * d->qvel[dof];
    power_integral_ += dt * power;
  }
  window_time_ += dt;
}

int GaitRun::ClosePeriod() {
  const mjModel* m = sim_.model();
  const mjData* d = sim_.data();
  PeriodMean p;
  p.t_end = d->time;
  p.speed = period_speed_ / period_time_;
  p.turn_rate = period_turn_ / period_time_;
  p.power = period_power_ / period_time_;
  p.nose = Eigen::Vector2d(d->qpos[m->jnt_qposadr[m->dof_jntid[x_dof_]]],
                           d->qpos[m->jnt_qposadr[m->dof_jntid[y_dof_]]]);
  period_means_.push_back(p);
  period_speed_ = period_turn_ = period_power_ = period_time_ = 0;
  return settings_.steady_state(period_means_);
}

void GaitRun::AverageLastPeriods(int k) {
  const mjModel* m = sim_.model();
  const int n = static_cast<int>(period_means_.size());
  k = std::clamp(k, 1, n);
  double speed = 0, turn = 0, power = 0;
  for (int i = n - k; i < n; ++i) {
    speed += period_means_[i].speed;
    turn += period_means_[i].turn_rate;
    power += period_means_[i].power;
  }
  RunSummary& s = summary_;
  s.steady_stop = true;
  s.mean_speed = speed / k;
  s.turn_rate = turn / k;
  s.mean_power = power / k;
  const PeriodMean& last = period_means_.back();
  const Eigen::Vector2d start_nose =
      n > k ? period_means_[n - k - 1].nose
            : Eigen::Vector2d(m->qpos0[m->jnt_qposadr[m->dof_jntid[x_dof_]]],
                              m->qpos0[m->jnt_qposadr[m->dof_jntid[y_dof_]]]);
  s.average_start = n > k ? period_means_[n - k - 1].t_end : 0.0;
  s.average_end = last.t_end;
  s.progress_speed =
      (last.nose - start_nose).norm() / (last.t_end - s.average_start);
}

void GaitRun::Start() {
  mjData* d = sim_.data();
  sim_.Reset();
  if (servo_) servo_->SetStateOnPath(sim_.model(), d);
  const double v0 = settings_.initial_speed.value_or(summary_.fish ? 0.3 : 0);
  if (summary_.fish) d->qvel[x_dof_] = v0;
  TimestepChoice c;
  if (settings_.timestep) {
    c.timestep = *settings_.timestep;
    c.rule = TimestepRule::kOverride;
  } else {
    c = PolicyTimestep();
  }
  sim_.set_timestep(c.timestep);
  summary_.timesteps = {{0.0, c}};
  next_check_ = check_interval_;
  window_ = gait::WholePeriods(settings_.average_from, settings_.duration,
                               servo_ ? servo_->gait().period() : 0.0);
}

RunSummary GaitRun::Run(output::ProgressBar* progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  mjData* d = sim_.data();
  const mjModel* m = sim_.model();
  Start();
  // A step longer than the averaging window leaves no sample to average.
  if (sim_.timestep() > settings_.duration - settings_.average_from) {
    throw ConfigError(
        sim_.source() + ": the time step " + Seconds(sim_.timestep()) +
        " is longer than the averaging window [" +
        Seconds(settings_.average_from) + ", " + Seconds(settings_.duration) +
        "]; give a smaller timestep or a longer duration");
  }
  summary_.impulses.clear();
  for (const auto* f : foils_) {
    summary_.impulses.push_back({f->instance_name()});
  }
  last_force_.assign(foils_.size(), Eigen::Vector3d::Zero());
  sim_.set_step_observer([this] { Observe(); });
  // Observe() reads no sensor; the final Forward() below evaluates them.
  sim_.set_step_sensors(false);
  const bool hooked = settings_.steady_state && summary_.fish;
  const double period = servo_ ? servo_->gait().period() : settings_.duration;
  period_means_.clear();
  period_speed_ = period_turn_ = period_power_ = period_time_ = 0;
  int stop_periods = 0;
  long steps = 0;
  const long split_before = sim_.split_steps();
  while (d->time + 0.5 * sim_.timestep() < settings_.duration &&
         stop_periods == 0) {
    sim_.Step();
    ++steps;
    if (settings_.interruptible) StopIfInterrupted();
    const double dt = sim_.timestep();
    if (progress && (steps & 255) == 0) progress->Update(d->time);
    if (hooked && d->time >= (period_means_.size() + 1) * period - 1e-9 * dt) {
      stop_periods = ClosePeriod();
    }
    if (d->time >= next_check_ - 1e-9 * dt) CheckTimestep();
  }
  sim_.set_step_observer(nullptr);
  sim_.set_step_sensors(true);
  sim_.Forward();
  Observe();  // the final state closes the impulses and the series
  if (progress) progress->Finish();
  RunSummary& s = summary_;
  s.steps = steps;
  s.split_steps = sim_.split_steps() - split_before;
  s.sim_time = d->time;
  if (servo_) {
    s.omega_hz = servo_->gait().omega_hz();
    s.period = servo_->gait().period();
    s.cost_energy = CostEnergy(*servo_);
    if (!s.steady_stop) s.mean_power = power_integral_ / window_time_;
  }
  if (stop_periods > 0) AverageLastPeriods(stop_periods);
  if (s.fish) {
    const fish::Morphology& morph = *morphology_;
    s.body_length = morph.l0;
    s.total_mass = morph.total_mass();
    if (!s.steady_stop) {
      s.mean_speed = speed_integral_ / window_time_;
      s.turn_rate = turn_integral_ / window_time_;
      const Eigen::Vector2d nose(d->qpos[m->jnt_qposadr[m->dof_jntid[x_dof_]]],
                                 d->qpos[m->jnt_qposadr[m->dof_jntid[y_dof_]]]);
      s.progress_speed = (nose - window_start_nose_).norm() / window_time_;
      s.average_start = window_.from;
      s.average_end = window_.to;
    }
    s.mean_speed_bl = s.mean_speed / morph.l0;
    s.stroke_length = StrokeLength(*servo_, morph);
    s.strouhal = s.omega_hz * s.stroke_length / s.mean_speed;
    s.strouhal_half_amplitude =
        s.omega_hz * (s.stroke_length / 2) / s.mean_speed;
    s.cost_of_transport = s.mean_power / (s.total_mass * s.mean_speed);
  }
  s.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
          .count();
  return s;
}

}  // namespace finwing::run
