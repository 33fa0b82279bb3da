// The fish gait sweep: one user of the grid runner. Each grid point is a
// gait (gait-key axes) of a morphology (morphology-key axes); it is run to
// steady state (or the fixed horizon) and reduced to the metrics of Sec.
// 4.2.1 (mean speed, turn rate, J_E (4.5), J_SL (4.8), Strouhal number, ...).
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runner/sweep/experiment.h"
#include "runner/sweep/grid.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::sweep {

// Every result column of a fish sweep, in order; grid.csv leaves out those
// that are swept axes (omega_hz and amp_deg usually are).
const std::vector<std::string>& FishColumns();

// The compiled models of an experiment: one per combination of the values of
// its morphology axes, shared read-only by every worker.
class FishModels {
 public:
  // Builds and checks every model and every grid point's gait (so that a bad
  // axis fails before anything runs). Throws ConfigError.
  explicit FishModels(const Experiment& experiment);
  FishModels(const FishModels&) = delete;
  FishModels& operator=(const FishModels&) = delete;

  const Experiment& experiment() const { return experiment_; }
  const Grid& grid() const { return grid_; }
  // The model for grid point `index`.
  const mjModel* ModelFor(size_t index) const;
  // Gait overrides of grid point `index` (fixed keys and gait axes).
  std::map<std::string, std::string> GaitFor(size_t index) const;
  const std::string& SourceFor(size_t index) const;
  // SHA-256 of each model's MJCF text, by label.
  const std::map<std::string, std::string>& hashes() const { return hashes_; }
  // What changes results: the plan, the model hashes, the columns.
  std::string Fingerprint() const;
  // The result columns of this grid (FishColumns() less the axes).
  const std::vector<std::string>& columns() const { return columns_; }
  // Keeps the values of columns() from a full FishColumns() row.
  std::vector<double> SelectColumns(const std::vector<double>& all) const;

 private:
  size_t ModelSlot(size_t index) const;
  Experiment experiment_;
  Grid grid_;
  std::vector<int> gait_axes_, morph_axes_;
  // Owned here, also when the constructor throws part-way.
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  std::vector<std::unique_ptr<mjModel, ModelDeleter>> models_;
  std::vector<std::string> sources_;
  std::map<std::string, std::string> hashes_;
  std::vector<std::string> columns_;
  std::vector<size_t> column_index_;
};

// Runs one gait of a model as a grid point is run (steady state or fixed
// horizon per `plan`); values are all FishColumns(). A SimulationError
// propagates. Used by the sweep, --refine and the adaptive search.
PointResult RunFishGait(const RunPlan& plan, const mjModel* model,
                        const std::string& source,
                        const std::map<std::string, std::string>& gait,
                        const std::string& origin);

// Evaluates fish grid points (one per worker thread).
class FishEvaluator : public PointEvaluator {
 public:
  explicit FishEvaluator(const FishModels& models) : models_(models) {}
  PointResult Evaluate(size_t index, const std::vector<double>& point) override;

 private:
  const FishModels& models_;
};

}  // namespace finwing::sweep
