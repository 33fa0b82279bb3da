// A MuJoCo run recorded for comparison with averaged dynamics: samples of
// (q, qd) and the exact means of q and qd over consecutive periods of the
// fast inputs (trapezoidal over every time step).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "plugins/host/simulation.h"

namespace finwing::averaging {

struct RunRecord {
  std::vector<double> t;  // samples
  std::vector<Eigen::VectorXd> q, qd;
  // Period k covers [k P, (k + 1) P]; its means of q and qd.
  std::vector<double> period_start;
  std::vector<Eigen::VectorXd> mean_q, mean_qd;
};

// Steps `sim` from its current state for `duration` seconds, sampling every
// `sample` seconds, with period means over `period` (P > 0) counted from the
// starting time. Throws SimulationError if the run diverges.
RunRecord RecordRun(Simulation& sim, double duration, double sample,
                    double period);

// The largest time step <= max_step that divides `period` into whole steps
// and, where a count up to 4 times the least one allows, puts every
// breakpoint (times of jumps in the inputs, any multiple of the period
// apart) on a step boundary; `aligned` (optional) tells whether it did.
double StepForPeriod(double period, double max_step,
                     const std::vector<double>& breakpoints = {},
                     bool* aligned = nullptr);

// The mean of the last `periods` period means of q (all of them if fewer).
Eigen::VectorXd MeanOfLastPeriods(const RunRecord& r, int periods);

}  // namespace finwing::averaging
