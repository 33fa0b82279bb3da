#include "runner/sweep/fish_sweep.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "assets/output_file.h"
#include "models/generator/fish_generator.h"
#include "models/generator/morphology.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "plugins/gait/gait.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "runner/output/provenance.h"
#include "runner/run/gait_run.h"

namespace finwing::sweep {
namespace {

std::string BaseKey(const std::string& key) {
  return key.substr(0, key.find('['));
}

bool IsGaitKey(const std::string& key) {
  const auto keys = gait::GaitKeys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

bool IsMorphologyKey(const std::string& key) {
  const auto keys = fish::Morphology::Keys();
  return std::find(keys.begin(), keys.end(), BaseKey(key)) != keys.end();
}

// "cl[1]" = 6 over "cl=1,6": replaces one element of a vector key.
void SetMorphologyValue(std::map<std::string, std::string>& values,
                        const std::string& key, double value,
                        const std::string& where) {
  const auto open = key.find('[');
  if (open == std::string::npos) {
    values[key] = FormatNumber(value);
    return;
  }
  const std::string base = key.substr(0, open);
  size_t element = 0;
  try {
    element = std::stoul(key.substr(open + 1));
  } catch (const std::exception&) {
    throw ConfigError(where + ": expected key[i] with a whole number i");
  }
  if (key.back() != ']') {
    throw ConfigError(where + ": expected key[i] with a whole number i");
  }
  std::vector<std::string> items;
  std::string item;
  std::stringstream ss(values[base]);
  while (std::getline(ss, item, ',')) items.push_back(item);
  if (element >= items.size()) {
    throw ConfigError(where + ": '" + base + "' has " +
                      std::to_string(items.size()) + " entries; index " +
                      std::to_string(element) + " is out of range [0, " +
                      std::to_string(items.size()) + ")");
  }
  items[element] = FormatNumber(value);
  std::string joined;
  for (const auto& s : items) joined += (joined.empty() ? "" : ",") + s;
  values[base] = joined;
}

std::map<std::string, std::string> ConfigMap(const std::string& text) {
  std::map<std::string, std::string> out;
  std::stringstream ss(text);
  std::string token;
  while (ss >> token) {
    const auto eq = token.find('=');
    if (eq != std::string::npos)
      out[token.substr(0, eq)] = token.substr(eq + 1);
  }
  return out;
}

constexpr double kDeg = 180 / std::numbers::pi;

// Sorts the axes into gait keys and morphology keys (a morphology needs a
// generated model); any other key is an error.
void SplitAxes(const Experiment& e, std::vector<int>& gait_axes,
               std::vector<int>& morph_axes) {
  for (size_t a = 0; a < e.axes.size(); ++a) {
    const std::string& key = e.axes[a].name;
    const std::string at = e.path + ": axis '" + key + "'";
    if (IsGaitKey(key)) {
      gait_axes.push_back(static_cast<int>(a));
    } else if (IsMorphologyKey(key)) {
      if (!e.model_file.empty()) {
        throw ConfigError(at +
                          ": a morphology key, but the model is the MJCF "
                          "file " +
                          e.model_file +
                          "; sweep morphology with [model] preset or "
                          "morphology");
      }
      morph_axes.push_back(static_cast<int>(a));
    } else {
      std::string keys;
      for (const auto& k : gait::GaitKeys()) keys += k + ", ";
      for (const auto& k : fish::Morphology::Keys()) keys += k + ", ";
      throw ConfigError(at +
                        ": the model has no such key; a swept key is a "
                        "gait key or a morphology key: " +
                        keys.substr(0, keys.size() - 2));
    }
  }
}

// The morphology the axes vary: the preset or morphology file with the
// [model.set] overrides; none when the model is an MJCF file.
std::optional<fish::Morphology> BaseMorphology(const Experiment& e) {
  if (!e.model_file.empty()) return std::nullopt;
  const fish::Morphology preset = fish::PresetNamed(
      e.preset.empty() ? "text" : e.preset, e.path + ": key 'model.preset'");
  std::optional<fish::Morphology> base =
      e.morphology_file.empty() ? preset
                                : fish::LoadMorphologyFile(e.morphology_file);
  if (!e.morphology_set.empty()) {
    base =
        fish::WithOverrides(*base, e.morphology_set, e.path + ": [model.set]");
  }
  return base;
}

// One model of the sweep: where it came from and its MJCF text.
struct ModelText {
  std::string label;
  std::string xml;
};

// The fish generated for morphology combination `slot` (last axis fastest),
// labelled with the experiment and the axis values.
ModelText GeneratedModel(const Experiment& e, const fish::Morphology& base,
                         const std::vector<int>& morph_axes, size_t slot) {
  auto values = ConfigMap(base.ToConfigString());
  size_t rest = slot;
  std::string suffix;
  for (int k = static_cast<int>(morph_axes.size()) - 1; k >= 0; --k) {
    const Axis& axis = e.axes[morph_axes[k]];
    const double v = axis.values[rest % axis.values.size()];
    rest /= axis.values.size();
    SetMorphologyValue(values, axis.name, v,
                       e.path + ": axis '" + axis.name + "'");
    suffix = " " + axis.name + "=" + FormatNumber(v) + suffix;
  }
  ModelText out;
  out.label = e.path + ": model" + suffix;
  const fish::Morphology morph =
      fish::WithOverrides(fish::Morphology::TextSet(), values, out.label);
  fish::FishModelOptions options;
  options.name = e.name;
  options.comment = "finwing sweep " + e.path + suffix;
  out.xml = fish::FishMjcf(morph, options);
  return out;
}

// A sweep drives the model's one gait servo and needs its morphology text
// for J_SL and body lengths; `at` names the model in the message.
void CheckSweepable(Simulation& sim, const std::string& at,
                    const std::string& label) {
  if (sim.plugins().All<GaitServoPlugin>().size() != 1) {
    throw ConfigError(at +
                      ": the model needs exactly one gait_servo "
                      "plugin to sweep gaits");
  }
  if (!run::ModelMorphology(sim.model(), label)) {
    throw ConfigError(at +
                      ": the model is not a generated fish (no "
                      "finwing:morphology text); sweeps need its "
                      "morphology for J_SL and body lengths");
  }
}

}  // namespace

namespace {

// What a grid point's result columns are made of.
// (cppcheck does not see the members' uses in FishFields' lambdas.)
struct FishPoint {
  // cppcheck-suppress unusedStructMember
  const run::RunSummary& s;
  // cppcheck-suppress unusedStructMember
  double amp;  // the first coordinate's amplitude [rad]; NaN: none
  // cppcheck-suppress unusedStructMember
  double omega;  // [rad/s]
};

// The result columns of a grid point, by name, in the order of grid.csv.
using FishField = std::pair<std::string, double (*)(const FishPoint&)>;

const std::vector<FishField>& FishFields() {
  static const std::vector<FishField> fields = {
      {"omega_hz", [](const FishPoint& p) { return p.s.omega_hz; }},
      {"amp_deg", [](const FishPoint& p) { return p.amp * kDeg; }},
      {"phi0", [](const FishPoint& p) { return p.amp * p.omega; }},
      {"mean_speed", [](const FishPoint& p) { return p.s.mean_speed; }},
      {"mean_speed_bl", [](const FishPoint& p) { return p.s.mean_speed_bl; }},
      {"turn_rate", [](const FishPoint& p) { return p.s.turn_rate; }},
      {"cost_energy", [](const FishPoint& p) { return p.s.cost_energy; }},
      {"stroke_length", [](const FishPoint& p) { return p.s.stroke_length; }},
      {"strouhal", [](const FishPoint& p) { return p.s.strouhal; }},
      {"strouhal_half_amplitude",
       [](const FishPoint& p) { return p.s.strouhal_half_amplitude; }},
      {"mean_power", [](const FishPoint& p) { return p.s.mean_power; }},
      {"cost_of_transport",
       [](const FishPoint& p) { return p.s.cost_of_transport; }},
      {"progress_speed", [](const FishPoint& p) { return p.s.progress_speed; }},
      {"sim_time", [](const FishPoint& p) { return p.s.sim_time; }},
      {"average_start", [](const FishPoint& p) { return p.s.average_start; }},
      {"timestep",
       [](const FishPoint& p) { return p.s.timesteps.back().choice.timestep; }},
      {"steps",
       [](const FishPoint& p) { return static_cast<double>(p.s.steps); }},
      {"max_tracking_error",
       [](const FishPoint& p) { return p.s.max_tracking_error; }}};
  return fields;
}

}  // namespace

const std::vector<std::string>& FishColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> names;
    for (const auto& [name, value] : FishFields()) names.push_back(name);
    return names;
  }();
  return columns;
}

FishModels::FishModels(const Experiment& experiment)
    : experiment_(experiment), grid_(experiment.axes) {
  const Experiment& e = experiment_;
  const std::string where = e.path;
  SplitAxes(e, gait_axes_, morph_axes_);
  const auto& all = FishColumns();
  for (size_t c = 0; c < all.size(); ++c) {
    if (grid_.AxisIndex(all[c]) >= 0) continue;
    columns_.push_back(all[c]);
    column_index_.push_back(c);
  }
  // One model per combination of morphology values.
  size_t slots = 1;
  for (int a : morph_axes_) slots *= e.axes[a].values.size();
  const std::optional<fish::Morphology> base = BaseMorphology(e);
  for (size_t slot = 0; slot < slots; ++slot) {
    const ModelText text =
        base ? GeneratedModel(e, *base, morph_axes_, slot)
             : ModelText{e.model_file, assets::ReadFile(e.model_file)};
    auto sim = base ? Simulation::FromXml(text.xml, text.label)
                    : Simulation::Load(e.model_file);
    // An MJCF model is named with the experiment key that gave it.
    CheckSweepable(
        *sim, base ? text.label : where + ": key 'model.file': " + text.label,
        text.label);
    hashes_[text.label] = output::Sha256Hex(text.xml);
    models_.emplace_back(mj_copyModel(nullptr, sim->model()));
    sources_.push_back(text.label);
  }
  // Every gait of the grid must parse (names the key and its range).
  for (size_t slot = 0; slot < slots; ++slot) {
    auto sim = Simulation::FromModel(models_[slot].get(), sources_[slot]);
    auto* servo = sim->plugins().All<GaitServoPlugin>()[0];
    for (size_t i = 0; i < grid_.size(); ++i) {
      if (ModelSlot(i) != slot) continue;
      servo->SetGait(GaitFor(i), where + ": grid point " + std::to_string(i) +
                                     " ([gait] and gait axes)");
    }
  }
}

size_t FishModels::ModelSlot(size_t index) const {
  const auto pos = grid_.Position(index);
  size_t slot = 0;
  for (int a : morph_axes_)
    slot = slot * experiment_.axes[a].values.size() + pos[a];
  return slot;
}

const mjModel* FishModels::ModelFor(size_t index) const {
  return models_[ModelSlot(index)].get();
}

const std::string& FishModels::SourceFor(size_t index) const {
  return sources_[ModelSlot(index)];
}

std::map<std::string, std::string> FishModels::GaitFor(size_t index) const {
  auto gait = experiment_.gait;
  const auto point = grid_.Point(index);
  for (int a : gait_axes_) {
    gait[experiment_.axes[a].name] = FormatNumber(point[a]);
  }
  return gait;
}

std::vector<double> FishModels::SelectColumns(
    const std::vector<double>& all) const {
  std::vector<double> out;
  for (size_t c : column_index_) out.push_back(all[c]);
  return out;
}

std::string FishModels::Fingerprint() const {
  std::string text = CanonicalPlan(experiment_);
  for (const auto& [label, hash] : hashes_) text += "model " + hash + "\n";
  for (const auto& c : columns_) text += c + ",";
  return output::Sha256Hex(text);
}

PointResult RunFishGait(const RunPlan& plan, const mjModel* model,
                        const std::string& source,
                        const std::map<std::string, std::string>& gait_keys,
                        const std::string& origin) {
  auto sim = Simulation::FromModel(model, source);
  GaitServoPlugin* servo = sim->plugins().All<GaitServoPlugin>()[0];
  servo->SetGait(gait_keys, origin);
  const gait::Gait& gait = servo->gait();
  const double period = gait.period();
  run::RunSettings settings;
  settings.record = false;
  settings.initial_speed = plan.initial_speed;
  settings.integrator = plan.integrator;
  settings.timestep = plan.timestep;
  settings.timestep_policy = plan.timestep_policy;
  SteadyStateTrace trace;
  if (plan.fixed_horizon) {
    settings.duration = plan.duration;
    settings.average_from = plan.average_from;
  } else {
    settings.duration = plan.max_time;
    settings.average_from = plan.average_from < plan.max_time
                                ? plan.average_from
                                : plan.max_time / 3;
    settings.steady_state = MakeSteadyStateHook(plan.steady, period, &trace);
  }
  run::GaitRun steady_run(*sim, settings);
  PointResult r;
  const run::RunSummary s = steady_run.Run();
  const double amp = gait.amplitude.empty() ? std::nan("") : gait.amplitude[0];
  const FishPoint point{s, amp, gait.omega};
  for (const auto& [name, value] : FishFields()) {
    r.values.push_back(value(point));
  }
  const mjData* d = sim->data();
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number > 0) {
      r.status = "diverged";
      r.reason = "MuJoCo warning " + std::to_string(w) +
                 " at t = " + FormatNumber(d->time) + " s";
      return r;
    }
  }
  // The metrics every run has; a NaN or an infinity there is no result.
  const std::pair<const char*, double> metrics[] = {
      {"mean_speed", s.mean_speed},
      {"turn_rate", s.turn_rate},
      {"mean_power", s.mean_power},
      {"max_tracking_error", s.max_tracking_error}};
  for (const auto& [name, value] : metrics) {
    if (!std::isfinite(value)) {
      r.status = "nonphysical";
      r.reason = std::string(name) + " = " + FormatNumber(value);
      return r;
    }
  }
  if (!plan.fixed_horizon && !trace.converged) {
    r.status = "not_steady";
    r.reason = "speed and turn rate not converged within max_time " +
               FormatNumber(plan.max_time) + " s (last block changes " +
               FormatNumber(trace.speed_change) + " m/s, " +
               FormatNumber(trace.turn_change) + " rad/s); means over t >= " +
               FormatNumber(settings.average_from) + " s";
  }
  return r;
}

PointResult FishEvaluator::Evaluate(size_t index,
                                    const std::vector<double>& /*point*/) {
  PointResult r = RunFishGait(models_.experiment().run, models_.ModelFor(index),
                              models_.SourceFor(index), models_.GaitFor(index),
                              "grid point " + std::to_string(index));
  r.values = models_.SelectColumns(r.values);
  return r;
}

}  // namespace finwing::sweep
