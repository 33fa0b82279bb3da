#include "runner/sweep/experiment.h"

#include <toml++/toml.h>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "runner/run/gait_run.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::sweep {
namespace {

namespace fs = std::filesystem;

std::string Where(const std::string& path, const toml::node& node,
                  const std::string& key) {
  std::ostringstream os;
  os << path;
  if (node.source().begin.line > 0) os << ":" << node.source().begin.line;
  os << ": key '" << key << "'";
  return os.str();
}

std::string Join(const std::set<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

void CheckKeys(const toml::table& table, const std::set<std::string>& allowed,
               const std::string& path, const std::string& section) {
  for (const auto& [k, node] : table) {
    const std::string key(k.str());
    if (!allowed.count(key)) {
      throw ConfigError(Where(path, node, section + key) +
                        ": unknown key; expected one of " + Join(allowed));
    }
  }
}

std::string Scalar(const toml::node& node, const std::string& where) {
  if (auto v = node.as_floating_point()) return FormatNumber(v->get());
  if (auto v = node.as_integer()) return std::to_string(v->get());
  if (auto v = node.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = node.as_string()) return v->get();
  if (auto a = node.as_array()) {
    std::string joined;
    for (const auto& item : *a) {
      if (item.is_array() || item.is_table()) {
        throw ConfigError(where +
                          ": expected a number, boolean, string or a "
                          "flat array of them");
      }
      joined += (joined.empty() ? "" : ",") + Scalar(item, where);
    }
    return joined;
  }
  throw ConfigError(where +
                    ": expected a number, boolean, string or array of them");
}

double Number(const toml::table& t, const std::string& key, double fallback,
              const Range& range, const std::string& path,
              const std::string& section) {
  const toml::node* node = t.get(key);
  if (!node) return fallback;
  const std::string where = Where(path, *node, section + key);
  std::optional<double> v;
  if (auto f = node->as_floating_point()) v = f->get();
  if (auto i = node->as_integer()) v = static_cast<double>(i->get());
  if (!v || !std::isfinite(*v) || !range.Contains(*v)) {
    throw ConfigError(where + ": expected a number in " + range.ToString() +
                      (v ? ", got " + FormatNumber(*v) : ""));
  }
  return *v;
}

int Integer(const toml::table& t, const std::string& key, int fallback, int lo,
            int hi, const std::string& path, const std::string& section) {
  const toml::node* node = t.get(key);
  if (!node) return fallback;
  auto i = node->as_integer();
  if (!i || i->get() < lo || i->get() > hi) {
    throw ConfigError(Where(path, *node, section + key) +
                      ": expected a whole number in [" + std::to_string(lo) +
                      ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(i->get());
}

std::string String(const toml::table& t, const std::string& key,
                   const std::string& fallback, const std::string& path,
                   const std::string& section) {
  const toml::node* node = t.get(key);
  if (!node) return fallback;
  auto s = node->as_string();
  if (!s) {
    throw ConfigError(Where(path, *node, section + key) +
                      ": expected a string");
  }
  return s->get();
}

const toml::table* Section(const toml::table& root, const std::string& key,
                           const std::string& path) {
  const toml::node* node = root.get(key);
  if (!node) return nullptr;
  if (!node->is_table()) {
    throw ConfigError(Where(path, *node, key) + ": expected a table [" + key +
                      "]");
  }
  return node->as_table();
}

std::string Resolve(const std::string& experiment, const std::string& file,
                    const std::string& where) {
  fs::path p(file);
  if (p.is_relative()) p = fs::path(experiment).parent_path() / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    throw ConfigError(where + ": cannot read the file '" + p.string() +
                      "' (it does not exist or is not a regular file)");
  }
  return p.lexically_normal().string();
}

void ReadModel(const toml::table& root, const std::string& path,
               Experiment& e) {
  const toml::table* model = Section(root, "model", path);
  if (!model) {
    throw ConfigError(path +
                      ": missing table [model] (preset, morphology or "
                      "file)");
  }
  CheckKeys(*model, {"preset", "morphology", "file", "set"}, path, "model.");
  e.preset = String(*model, "preset", "", path, "model.");
  if (const auto* m = model->get("morphology")) {
    e.morphology_file =
        Resolve(path, String(*model, "morphology", "", path, "model."),
                Where(path, *m, "model.morphology"));
  }
  if (const auto* f = model->get("file")) {
    e.model_file = Resolve(path, String(*model, "file", "", path, "model."),
                           Where(path, *f, "model.file"));
  }
  if (!e.model_file.empty() &&
      (!e.preset.empty() || !e.morphology_file.empty())) {
    throw ConfigError(path +
                      ": [model] takes either file (an MJCF model) or "
                      "preset/morphology, not both");
  }
  if (e.model_file.empty() && e.preset.empty() && e.morphology_file.empty()) {
    throw ConfigError(path + ": [model] needs preset, morphology or file");
  }
  if (const toml::table* set = Section(*model, "set", path)) {
    if (!e.model_file.empty()) {
      throw ConfigError(path +
                        ": [model.set] needs a morphology (preset or "
                        "morphology), not an MJCF file");
    }
    for (const auto& [k, node] : *set) {
      const std::string key(k.str());
      e.morphology_set[key] =
          Scalar(node, Where(path, node, "model.set." + key));
    }
  }
}

void ReadAxes(const toml::table& root, const std::string& path, Experiment& e) {
  const toml::node* node = root.get("axis");
  if (!node) {
    throw ConfigError(path +
                      ": no [[axis]]; an experiment sweeps at least "
                      "one key");
  }
  const toml::array* axes = node->as_array();
  if (!axes || axes->empty()) {
    throw ConfigError(Where(path, *node, "axis") +
                      ": expected [[axis]] tables with key and values");
  }
  std::set<std::string> seen;
  for (const auto& item : *axes) {
    const toml::table* t = item.as_table();
    if (!t) {
      throw ConfigError(Where(path, item, "axis") + ": expected a table");
    }
    CheckKeys(*t, {"key", "values"}, path, "axis.");
    const toml::node* key_node = t->get("key");
    const toml::node* values = t->get("values");
    if (!key_node || !key_node->is_string() || !values) {
      throw ConfigError(Where(path, item, "axis") +
                        ": each [[axis]] needs key = \"...\" and values");
    }
    const std::string key = key_node->as_string()->get();
    const std::string where = Where(path, *values, "axis " + key + ": values");
    if (!seen.insert(key).second) {
      throw ConfigError(where + ": the key is swept twice");
    }
    if (e.gait.count(key)) {
      throw ConfigError(where + ": the key is also fixed in [gait]");
    }
    if (auto s = values->as_string()) {
      e.axes.push_back(ParseAxis(key, s->get(), where));
    } else if (auto a = values->as_array()) {
      std::vector<double> v;
      for (const auto& x : *a) {
        if (auto f = x.as_floating_point()) {
          v.push_back(f->get());
        } else if (auto i = x.as_integer()) {
          v.push_back(static_cast<double>(i->get()));
        } else {
          throw ConfigError(where + ": list entries must be numbers");
        }
      }
      e.axes.push_back(AxisFromList(key, v, where));
    } else {
      throw ConfigError(where +
                        ": expected a string (\"start:stop:count\", "
                        "\"log:start:stop:count\", \"a, b\") or an "
                        "array of numbers");
    }
  }
}

// [run]: the mode and the run length and averaging.
void ReadRunTable(const toml::table& run, const std::string& path, RunPlan& r) {
  CheckKeys(run,
            {"mode", "duration", "average_from", "max_time", "initial_speed"},
            path, "run.");
  const std::string mode = String(run, "mode", "steady", path, "run.");
  if (mode != "steady" && mode != "fixed") {
    throw ConfigError(Where(path, *run.get("mode"), "run.mode") +
                      ": expected steady or fixed, got '" + mode + "'");
  }
  r.fixed_horizon = mode == "fixed";
  // The ranges of `finwing run`'s keys.
  const auto& keys = run::RunKeys();
  r.duration = Number(run, "duration", r.duration, keys.Key("duration").range,
                      path, "run.");
  r.average_from = Number(run, "average_from", r.average_from,
                          keys.Key("average_from").range, path, "run.");
  r.max_time = Number(run, "max_time", r.max_time, keys.Key("duration").range,
                      path, "run.");
  r.initial_speed = Number(run, "initial_speed", r.initial_speed,
                           keys.Key("initial_speed").range, path, "run.");
  if (!(r.average_from < r.duration)) {
    throw ConfigError(
        path + ": key 'run.average_from' (" + FormatNumber(r.average_from) +
        " s) must be before run.duration (" + FormatNumber(r.duration) + " s)");
  }
}

// [steady]: the steady-state test (steady_state.h).
void ReadSteadyTable(const toml::table& s, const std::string& path,
                     SteadyStateCriterion& c) {
  CheckKeys(s,
            {"rtol", "speed_atol", "turn_atol", "min_block_periods",
             "min_block_time", "passes", "min_time"},
            path, "steady.");
  c.rtol = Number(s, "rtol", c.rtol, Range::Positive(), path, "steady.");
  c.speed_atol = Number(s, "speed_atol", c.speed_atol, Range::NonNegative(),
                        path, "steady.");
  c.turn_atol = Number(s, "turn_atol", c.turn_atol, Range::NonNegative(), path,
                       "steady.");
  c.min_block_periods = Integer(s, "min_block_periods", c.min_block_periods, 1,
                                1000, path, "steady.");
  c.min_block_time = Number(s, "min_block_time", c.min_block_time,
                            Range::NonNegative(), path, "steady.");
  c.passes = Integer(s, "passes", c.passes, 1, 1000, path, "steady.");
  c.min_time =
      Number(s, "min_time", c.min_time, Range::NonNegative(), path, "steady.");
}

// solver.timestep: a fixed step, no longer than the averaging window (which
// leaves no sample, as GaitRun would find only once the points run).
void ReadFixedTimestep(const toml::table& s, const std::string& path,
                       RunPlan& r) {
  r.timestep = Number(s, "timestep", 0, Range::Positive(), path, "solver.");
  const double from = r.fixed_horizon || r.average_from < r.max_time
                          ? r.average_from
                          : r.max_time / 3;
  const double window = (r.fixed_horizon ? r.duration : r.max_time) - from;
  if (*r.timestep > window) {
    throw ConfigError(Where(path, *s.get("timestep"), "solver.timestep") +
                      ": " + FormatNumber(*r.timestep) +
                      " s is longer than the averaging window of the run (" +
                      FormatNumber(window) + " s)");
  }
}

// [solver]: the integrator and the time-step rule or a fixed time step.
void ReadSolverTable(const toml::table& s, const std::string& path,
                     RunPlan& r) {
  CheckKeys(
      s,
      {"integrator", "steps_per_period", "max_timestep", "max_stroke_step",
       "time_constant_fraction", "timestep_divisor", "timestep"},
      path, "solver.");
  if (s.contains("integrator")) {
    r.integrator =
        ParseIntegrator(String(s, "integrator", "", path, "solver."),
                        Where(path, *s.get("integrator"), "solver.integrator"));
  }
  run::TimestepPolicy& rule = r.timestep_policy;
  rule.min_steps_per_period =
      Integer(s, "steps_per_period", rule.min_steps_per_period, 4, 1000000,
              path, "solver.");
  if (s.get("max_timestep")) {
    rule.max_timestep =
        Number(s, "max_timestep", 1.0, Range::Positive(), path, "solver.");
  }
  rule.max_stroke_step = Number(s, "max_stroke_step", rule.max_stroke_step,
                                Range::Positive(), path, "solver.");
  rule.time_constant_fraction =
      Number(s, "time_constant_fraction", rule.time_constant_fraction,
             Range{0.0, 2.7, true, false}, path, "solver.");
  rule.divisor =
      Integer(s, "timestep_divisor", rule.divisor, 1, 1024, path, "solver.");
  if (s.get("timestep")) ReadFixedTimestep(s, path, r);
}

// [run], [steady] and [solver], in this order: the time-step check needs
// the run's length.
void ReadRun(const toml::table& root, const std::string& path, Experiment& e) {
  if (const toml::table* run = Section(root, "run", path)) {
    ReadRunTable(*run, path, e.run);
  }
  if (const toml::table* s = Section(root, "steady", path)) {
    ReadSteadyTable(*s, path, e.run.steady);
  }
  if (const toml::table* s = Section(root, "solver", path)) {
    ReadSolverTable(*s, path, e.run);
  }
}

}  // namespace

Experiment LoadExperiment(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ConfigError(path +
                      ": cannot read the experiment file (it does not "
                      "exist or is not a regular file)");
  }
  Experiment e;
  e.path = path;
  e.text = assets::ReadFile(path);
  toml::table root;
  try {
    root = toml::parse(e.text, path);
  } catch (const toml::parse_error& err) {
    std::ostringstream os;
    os << path << ":" << err.source().begin.line << ":"
       << err.source().begin.column << ": " << err.description();
    throw ConfigError(os.str());
  }
  CheckKeys(root,
            {"name", "description", "model", "gait", "axis", "run", "steady",
             "solver"},
            path, "");
  e.name = String(root, "name", fs::path(path).stem().string(), path, "");
  e.description = String(root, "description", "", path, "");
  ReadModel(root, path, e);
  if (const toml::table* gait = Section(root, "gait", path)) {
    for (const auto& [k, node] : *gait) {
      const std::string key(k.str());
      e.gait[key] = Scalar(node, Where(path, node, "gait." + key));
    }
  }
  ReadAxes(root, path, e);
  ReadRun(root, path, e);
  return e;
}

std::string CanonicalPlan(const Experiment& e) {
  std::ostringstream os;
  os << "preset=" << e.preset << "\nmorphology_file=" << e.morphology_file
     << "\nmodel_file=" << e.model_file << "\n";
  for (const auto& [k, v] : e.morphology_set)
    os << "set." << k << "=" << v << "\n";
  for (const auto& [k, v] : e.gait) os << "gait." << k << "=" << v << "\n";
  for (const auto& a : e.axes) {
    os << "axis." << a.name << "=";
    for (double v : a.values) os << FormatNumber(v) << ",";
    os << "\n";
  }
  const RunPlan& r = e.run;
  os << "fixed_horizon=" << r.fixed_horizon;
  if (r.fixed_horizon) {
    os << "\nduration=" << FormatNumber(r.duration)
       << "\naverage_from=" << FormatNumber(r.average_from);
  } else {
    const auto& c = r.steady;
    os << "\nmax_time=" << FormatNumber(r.max_time)
       << "\nsteady=" << FormatNumber(c.rtol) << ","
       << FormatNumber(c.speed_atol) << "," << FormatNumber(c.turn_atol) << ","
       << c.min_block_periods << "," << FormatNumber(c.min_block_time) << ","
       << c.passes << "," << FormatNumber(c.min_time);
  }
  os << "\ninitial_speed=" << FormatNumber(r.initial_speed)
     << "\nintegrator=" << (r.integrator == Integrator::kRK4 ? "rk4" : "euler");
  if (r.timestep) {
    os << "\ntimestep=" << FormatNumber(*r.timestep);
  } else {
    const run::TimestepPolicy& p = r.timestep_policy;
    os << "\nsteps_per_period=" << p.min_steps_per_period
       << "\nmax_timestep=" << FormatNumber(p.max_timestep)
       << "\nmax_stroke_step=" << FormatNumber(p.max_stroke_step)
       << "\ntime_constant_fraction=" << FormatNumber(p.time_constant_fraction)
       << "\ntimestep_divisor=" << p.divisor;
  }
  os << "\n";
  return os.str();
}

}  // namespace finwing::sweep
