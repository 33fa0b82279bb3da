#include "runner/averaging/averaging_json.h"

#include <iomanip>

#include "assets/output_file.h"
#include "plugins/config/config.h"

namespace finwing::averaging {

nlohmann::json MatrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    j.push_back(row);
  }
  return j;
}

nlohmann::json VectorJson(const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

nlohmann::json ShapeJson(const averaging::ShapeParameters& s) {
  return {{"kappa", VectorJson(s.kappa)},
          {"lambda", MatrixJson(s.lambda)},
          {"mu", MatrixJson(s.mu)},
          {"quadrature_error", s.error}};
}

nlohmann::json OptimalJson(const averaging::OptimalWaveforms& w) {
  return {{"family", w.family.Name()},
          {"cost", averaging::CostName(w.cost)},
          {"cost_value", w.cost_value},
          {"amplitude", w.amplitude},
          {"energy", w.energy},
          {"impulse", w.impulse},
          {"waveform_keys", w.inputs.ToString()},
          {"shape_parameters", ShapeJson(w.shape)},
          {"condition_residual", w.residual},
          {"starts",
           {{"feasible", w.feasible_starts},
            {"total", w.total_starts},
            {"objective_evaluations", w.evaluations}}}};
}

std::string PairName(int i, int j) {
  if (i > j) std::swap(i, j);
  // Appended piecewise: "mu" + to_string(...) trips GCC 12's -Wrestrict
  // false positive (PR 105329).
  std::string name = "mu";
  name += std::to_string(i + 1);
  name += std::to_string(j + 1);
  return name;
}

nlohmann::json ConditionRowsJson(const averaging::MuConditions& c,
                                 const std::vector<std::string>& names) {
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < c.coef.rows(); ++k) {
    nlohmann::json row;
    if (k < static_cast<int>(names.size())) row["coordinate"] = names[k];
    for (int i = 0; i < c.inputs; ++i) {
      for (int j = i; j < c.inputs; ++j) {
        row[PairName(i, j)] = c.coef(k, averaging::PairIndex(i, j, c.inputs));
      }
    }
    row["rhs"] = c.rhs[k];
    rows.push_back(row);
  }
  return rows;
}

averaging::MuConditions ConditionsFromJson(const nlohmann::json& j,
                                           const std::string& where) {
  const nlohmann::json& rows =
      j.is_object() && j.contains("rows") ? j["rows"] : j;
  if (!rows.is_array() || rows.empty()) {
    throw ConfigError(where +
                      ": expected a non-empty array \"rows\" of "
                      "{\"mu11\": a, \"mu12\": b, ..., \"rhs\": d}");
  }
  // The inputs: the largest index in the mu keys.
  int m = 0;
  for (const auto& row : rows) {
    if (!row.is_object()) throw ConfigError(where + ": a row is not an object");
    for (const auto& [key, value] : row.items()) {
      if (key.size() == 4 && key.rfind("mu", 0) == 0 && key[2] >= '1' &&
          key[2] <= '9' && key[3] >= '1' && key[3] <= '9') {
        m = std::max({m, key[2] - '0', key[3] - '0'});
      }
    }
  }
  if (m == 0) throw ConfigError(where + ": the rows have no mu<i><j> keys");
  averaging::MuConditions c;
  c.inputs = m;
  c.coef = Eigen::MatrixXd::Zero(rows.size(), averaging::PairCount(m));
  c.rhs.resize(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    auto number = [&](const std::string& key) {
      if (!row.contains(key) || !row[key].is_number()) {
        throw ConfigError(where + ": row " + std::to_string(k + 1) +
                          " needs a number \"" + key + "\"");
      }
      return row[key].get<double>();
    };
    for (int i = 0; i < m; ++i) {
      for (int jj = i; jj < m; ++jj) {
        c.coef(k, averaging::PairIndex(i, jj, m)) = number(PairName(i, jj));
      }
    }
    c.rhs[k] = number("rhs");
  }
  return c;
}

void WriteWaveformCsv(
    const std::string& path,
    const std::vector<std::pair<std::string, gait::InputWaveforms>>& sets,
    int samples) {
  std::vector<std::vector<std::unique_ptr<gait::Waveform>>> waves;
  assets::OutputFile f(path);
  auto& os = f.stream();
  os << "t";
  double period = 0;
  for (const auto& [label, inputs] : sets) {
    waves.push_back(inputs.Make());
    period = inputs.period;
    for (size_t i = 0; i < inputs.size(); ++i)
      os << "," << label << "_v" << i + 1;
  }
  os << "\n" << std::setprecision(10);
  for (int s = 0; s <= samples; ++s) {
    const double t = period * s / samples;
    os << t;
    for (const auto& set : waves) {
      for (const auto& w : set) os << "," << w->At(t).accel;
    }
    os << "\n";
  }
  f.Commit();
}

}  // namespace finwing::averaging
