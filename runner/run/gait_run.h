// One run of a model with its gait: initial state on the path, stepping,
// the time series and the summary metrics of Sec. 4.2.1 (mean speed, turn
// rate, J_E (4.5), stroke length (4.8), Strouhal number, power, cost of
// transport) and the force impulses of Sec. 3.2.3.5.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "models/generator/morphology.h"
#include "plugins/config/request_keys.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "runner/run/timestep_policy.h"

namespace finwing {
class FoilPlugin;
class FoilSensorPlugin;
}  // namespace finwing

namespace finwing::output {
class ProgressBar;
}  // namespace finwing::output

namespace finwing::run {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The means over one full gait period [kT, (k+1)T], for the steady-state
// hook (rectangle rule; exact period ends when the time step divides T).
struct PeriodMean {
  double t_end = 0;      // [s]
  double speed = 0;      // mean nose speed [m/s]
  double turn_rate = 0;  // mean d theta_b / dt [rad/s]
  double power = 0;      // mean sum u_k qdot_k [W]
  Eigen::Vector2d nose = Eigen::Vector2d::Zero();  // nose at t_end [m]
};

// Steady-state early stop: called after every full gait period of a fish
// with the means of all periods so far. Returning k > 0 ends the run there
// and the summary averages over the last k periods instead of [average_from,
// duration]; 0 goes on (at most to `duration`).
using SteadyStateHook = std::function<int(const std::vector<PeriodMean>&)>;

// The keys, units and ranges are declared once, in RunKeys().
struct RunSettings {
  double duration = 30;      // [s] (App. D.2)
  double average_from = 10;  // [s] averages over whole periods in t >= this
  // Initial forward speed of a fish along its heading [m/s]; none: 0.3 (App.
  // D.2) for fish, 0 for other models.
  std::optional<double> initial_speed;
  double sample_interval = 0;  // [s] time series; 0: min(5 ms, period / 40)
  std::map<std::string, std::string> gait;  // --gait overrides
  std::string gait_origin = "gait";
  std::optional<double> timestep;  // override of the policy [s]
  TimestepPolicy timestep_policy;
  std::optional<Integrator> integrator;
  bool record = true;
  SteadyStateHook steady_state;  // empty: the fixed horizon
  // Run() polls assets::InterruptSignal() after every step and throws
  // assets::Interrupted, with the series so far kept, when it is set; the
  // caller holds an assets::InterruptScope.
  bool interruptible = false;
};

// The keys of a run's settings, for `finwing run` (ModelRunKeys()) and
// finwing.run: duration, average_from, initial_speed, sample_interval,
// timestep, integrator.
const RequestKeys<RunSettings>& RunKeys();

// The longest run and the most samples of a recorded time series: a day of
// simulated time, and 2e6 rows (some hundred MB).
inline constexpr double kMaxDuration = 86400;
inline constexpr double kMaxSeriesRows = 2e6;

struct FoilImpulse {
  std::string foil;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();  // int (f_L + f_D) dt
};

struct RunSummary {
  bool fish = false;
  double mean_speed = kNaN;         // mean nose speed over the window [m/s]
  double mean_speed_bl = kNaN;      // ... in body lengths l0 per s
  double progress_speed = kNaN;     // net nose displacement / window [m/s]
  double turn_rate = kNaN;          // mean d theta_b / dt [rad/s]
  double cost_energy = kNaN;        // J_E (4.5) [rad/s^2]
  double stroke_length = kNaN;      // J_SL (4.8) [m]
  double strouhal = kNaN;           // f J_SL / U (peak-to-peak)
  double mean_power = kNaN;         // mean sum u_k qdot_k [W]
  double cost_of_transport = kNaN;  // P / (m U) [J/(kg m)]
  double body_length = kNaN;        // l0 [m]
  double total_mass = kNaN;         // [kg]
  // f (J_SL / 2) / U: the amplitude A is half the stroke length (Sec. 4.2.5)
  double strouhal_half_amplitude = kNaN;
  double omega_hz = kNaN;
  double period = kNaN;           // [s]
  double max_tracking_error = 0;  // max |q - q_path| of servo joints
  std::vector<FoilImpulse> impulses;
  // Total force impulse of all foils over each full gait period.
  std::vector<Eigen::Vector3d> period_impulses;
  // Set when the steady-state hook ended the run: the averages are over
  // [average_start, sim_time] (else over the whole periods of
  // [average_from, duration], gait::WholePeriods).
  bool steady_stop = false;
  double average_start = kNaN;  // [s]
  double average_end = kNaN;    // [s]
  long steps = 0;
  // Of those, the steps taken in parts that end at the kinks of the force
  // laws (Simulation::locate_kinks).
  long split_steps = 0;
  // The steps used, the first from t = 0 (timestep_policy.h).
  std::vector<TimestepSegment> timesteps;
  double sim_time = 0;
  double wall_seconds = 0;
};

struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major
  size_t rows() const {
    return columns.empty() ? 0 : values.size() / columns.size();
  }
};

class GaitRun {
 public:
  // Throws ConfigError if the settings (RunKeys()) or the gait are bad.
  GaitRun(Simulation& sim, const RunSettings& settings);

  RunSummary Run(output::ProgressBar* progress = nullptr);
  // The initial state of a run (reset, joints on their paths, a fish's
  // initial speed), which Run() starts from; for callers that step the
  // simulation themselves (finwing render).
  void Start();
  const TimeSeries& series() const { return series_; }
  const std::optional<fish::Morphology>& morphology() const {
    return morphology_;
  }
  GaitServoPlugin* servo() const { return servo_; }

 private:
  void Observe();
  void Sample();
  // Throws assets::Interrupted when a signal has come (interruptible).
  void StopIfInterrupted() const;
  // Closes a full period for the steady-state hook; returns its answer.
  int ClosePeriod();
  // The summary means over the last k periods (steady-state stop).
  void AverageLastPeriods(int k);
  // The policy's step at the current state; the first one from Start().
  TimestepChoice PolicyTimestep();
  // At the ends of periods 1, 2, 4, ...: a shorter step when the state's
  // time constant asks for it.
  void CheckTimestep();

  Simulation& sim_;
  RunSettings settings_;
  GaitServoPlugin* servo_ = nullptr;
  std::vector<FoilPlugin*> foils_;  // the model's foils, for Observe()
  // The model's foil sensors: their values are columns of the series.
  std::vector<FoilSensorPlugin*> foil_sensors_;
  std::optional<fish::Morphology> morphology_;
  int x_dof_ = -1, y_dof_ = -1, theta_dof_ = -1;
  double sample_interval_ = 0;
  double next_sample_ = 0;
  TimeSeries series_;
  RunSummary summary_;
  // Accumulators.
  // The averaging window: the whole periods of [average_from, duration].
  gait::TimeWindow window_;
  double window_time_ = 0, speed_integral_ = 0, turn_integral_ = 0;
  double power_integral_ = 0;
  Eigen::Vector2d window_start_nose_ = Eigen::Vector2d::Zero();
  bool window_started_ = false;
  double last_time_ = 0;
  std::vector<Eigen::Vector3d> last_force_;
  Eigen::Vector3d period_impulse_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_total_ = Eigen::Vector3d::Zero();
  int period_index_ = 0;
  // Per-period integrals for the steady-state hook.
  double period_speed_ = 0, period_turn_ = 0, period_power_ = 0;
  double period_time_ = 0;
  std::vector<PeriodMean> period_means_;
  std::vector<int> free_dofs_;  // the dofs no servo prescribes
  double max_path_rate_ = 0;    // [rad/s] largest coordinate rate
  double check_interval_ = 0;   // T, or 0.1 s without a gait [s]
  double next_check_ = 0;       // [s]
};

// The largest |rate| of the servo's angular coordinate paths over a period.
double MaxPathRate(const GaitServoPlugin& servo);

// J_E (4.5) of the servo's coordinate paths, by quadrature over a period.
double CostEnergy(const GaitServoPlugin& servo);
// J_SL (4.8): the largest peak-to-peak lateral excursion, in the body frame,
// of the leading and trailing edges of the peduncles and fins over a period.
double StrokeLength(const GaitServoPlugin& servo,
                    const fish::Morphology& morphology);
// The morphology stored in a generated fish model, if any.
std::optional<fish::Morphology> ModelMorphology(const mjModel* m,
                                                const std::string& source);

}  // namespace finwing::run
