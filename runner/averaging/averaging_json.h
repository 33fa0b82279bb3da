// JSON and CSV forms of the averaging results shared by the waveform,
// averaging and cart-fin subcommands.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "runner/averaging/shape_parameters.h"
#include "runner/averaging/waveform_optimizer.h"

namespace finwing::averaging {

nlohmann::json MatrixJson(const Eigen::MatrixXd& m);
nlohmann::json VectorJson(const Eigen::VectorXd& v);
nlohmann::json ShapeJson(const averaging::ShapeParameters& s);
nlohmann::json OptimalJson(const averaging::OptimalWaveforms& w);

// The name of pair (i, j) (0-based) in rows: "mu11", "mu12", ... (1-based).
std::string PairName(int i, int j);
// {"coordinate": name, "mu11": ..., "mu12": ..., "mu22": ..., "rhs": ...}
// per row; the mu12 coefficient counts both the mu12 and the mu21 terms.
nlohmann::json ConditionRowsJson(const averaging::MuConditions& c,
                                 const std::vector<std::string>& names);
// Reads rows written by ConditionRowsJson (the "rows" of `finwing averaging`
// output, or an object holding them). `where` names the file in messages.
// Throws ConfigError.
averaging::MuConditions ConditionsFromJson(const nlohmann::json& j,
                                           const std::string& where);

// One period of several input sets: columns t, then LABEL_v1..LABEL_vm for
// each (label, waveforms); `samples` rows (plus the endpoint).
void WriteWaveformCsv(
    const std::string& path,
    const std::vector<std::pair<std::string, gait::InputWaveforms>>& sets,
    int samples);

}  // namespace finwing::averaging
