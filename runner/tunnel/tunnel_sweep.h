// `finwing tunnel`: the wind-tunnel campaign of Sec. 5.2 on the resumable
// parallel grid runner (runner/sweep/grid_runner.h). The grid is angle of
// attack x Reynolds number x flapping frequency; each point is one
// RunTunnelPoint. Outputs in the run folder:
//   journal.tsv, grid.csv  the engine's files (resume after a kill)
//   tunnel.csv             one row per point: alpha_deg, re, u, freq_hz, k,
//                          CL, CD, their spread over periods, and the rest
//   fits.json              the linear model (5.1) per alpha and Re with
//                          3-sigma intervals (Fig. 5.8), and the test setup
//   tunnel.json            provenance, timings, the definitions used
#pragma once

#include <string>
#include <vector>

#include "plugins/config/request_keys.h"
#include "runner/sweep/grid.h"
#include "runner/sweep/grid_runner.h"
#include "runner/tunnel/tunnel_model.h"
#include "runner/tunnel/tunnel_run.h"

namespace finwing::tunnel {

// The keys, units and ranges are declared once, in TunnelKeys().
struct TunnelOptions {
  std::string model;
  std::string alpha_deg = "0:50:11";
  std::string re = "6600,13000,21000";  // Table 5.2
  std::string freq_hz = "0,7,12,15";    // Table 5.2 and no flapping
  std::string out;
  // `out` is a temporary folder the caller removes afterwards.
  bool out_is_temporary = false;
  int threads = 0;
  TunnelSettings settings;
  bool progress = true;
};

// The keys of `finwing tunnel` and finwing.tunnel.
const RequestKeys<TunnelOptions>& TunnelKeys();

// The Reynolds numbers a tunnel point takes (U = Re nu / c): from a
// centimetre foil in slow air to a large wing (Table 5.2 is 6600-21000).
inline constexpr double kMinReynolds = 100;
inline constexpr double kMaxReynolds = 1e7;

// Result columns of a point, in order.
const std::vector<std::string>& TunnelColumns();

// The grid (axes alpha_deg, re, freq_hz) from the keys' texts, checked
// against the model: Re in [kMinReynolds, kMaxReynolds], alpha inside the
// sting's range, 0 <= f <= 1000 Hz. Throws ConfigError naming the key.
sweep::Grid TunnelGrid(const TunnelOptions& o, const TunnelModel& model);

class TunnelEvaluator : public sweep::PointEvaluator {
 public:
  TunnelEvaluator(const TunnelModel& model, const TunnelSettings& settings)
      : model_(model), settings_(settings) {}
  sweep::PointResult Evaluate(size_t index,
                              const std::vector<double>& point) override;

 private:
  const TunnelModel& model_;
  TunnelSettings settings_;
};

struct TunnelReport {
  sweep::GridRunReport run;
  size_t ok = 0;  // points with status ok
};

// Runs (or resumes) the campaign and writes every output but the plots.
// Throws ConfigError for bad input (TunnelKeys()) before anything is
// written. A point whose result is not finite is marked "nonphysical".
TunnelReport RunTunnel(const TunnelOptions& o);

}  // namespace finwing::tunnel
