// Writing a run's results: the time series CSV and summary JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "runner/run/gait_run.h"

namespace finwing::run {

nlohmann::json SummaryJson(const RunSummary& s);
void WriteTimeSeriesCsv(const TimeSeries& series, const std::string& path);
// A one-line human summary of a run.
std::string SummaryLine(const RunSummary& s);

}  // namespace finwing::run
