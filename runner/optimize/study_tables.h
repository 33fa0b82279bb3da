// The tables and JSON of `finwing optimize` (gait_study.h) from the grid
// optima: each row starts with the values of its slice's other axes.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "runner/optimize/gait_optimization.h"

namespace finwing::optimize {

// "key1,key2,": the slice's other axes, for a CSV header.
std::string SliceHeader(const Slice& slice);
// Their values, "v1,v2,".
std::string SliceValues(const Slice& slice);
// {"key1": v1, ...}.
nlohmann::json SliceJson(const Slice& slice);

// The gait columns of an optimum: "omega_hz,...,not_steady" (no newline)
// and their values.
std::string GaitHeader();
std::string GaitColumns(const GaitOptimum& g);
// The same as JSON, with the slice.
nlohmann::json GaitJson(const Slice& slice, const GaitOptimum& g);

// Rows per grid.csv status over all slices: {"ok": n, "not_steady": n, ...}.
nlohmann::json StatusCounts(const std::vector<Slice>& slices);
// The optima interpolated from not_steady runs.
size_t NotSteadyCount(const std::vector<GaitOptimum>& optima);

// optimal.csv and pareto.csv.
std::string OptimalCsv(const std::vector<Slice>& slices,
                       const std::vector<GaitOptimum>& optima);
std::string ParetoCsv(const std::vector<Slice>& slices,
                      const std::vector<double>& speeds_bl, SpeedMetric metric);

// The "laws" of linear_fits.json.
nlohmann::json LawsJson(const std::vector<Slice>& slices,
                        const std::vector<GaitLaw>& laws);
// [min, max] of the Strouhal numbers of all laws; null when none has one.
nlohmann::json StrouhalRange(const std::vector<GaitLaw>& laws);
// R^2 of a fit, or "n/a (1 point)" where it is undefined.
std::string R2Text(const LineFit& fit);
// "amp low/high = A/B deg", flagged when a limit lies outside the grid's
// stroke amplitudes [lo, hi] deg (the law's limits are extrapolations).
std::string AmplitudeLimitsText(const GaitLaw& law, double grid_lo_deg,
                                double grid_hi_deg);
// One line per law: n, R^2 of both fits, the amplitude limits, St range.
void PrintLaws(std::ostream& report, const std::vector<Slice>& slices,
               const std::vector<GaitLaw>& laws);

}  // namespace finwing::optimize
