#include "runner/run/model_run.h"

#include <optional>

#include "assets/interrupt.h"
#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/output/progress.h"
#include "runner/output/provenance.h"
#include "runner/run/run_output.h"

namespace finwing::run {
namespace {

nlohmann::json SummaryFile(const ModelRunSettings& settings,
                           const Simulation& sim, const std::string& gait,
                           const RunSummary& summary) {
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {
      {"file", settings.model},
      {"sha256", output::Sha256Hex(assets::ReadFile(settings.model))}};
  j["gait"] = gait;
  j["settings"] = {
      {"duration", settings.run.duration},
      {"average_from", settings.run.average_from},
      {"timestep", summary.timesteps.back().choice.timestep},
      {"integrator", sim.integrator() == Integrator::kRK4 ? "RK4" : "Euler"}};
  j["summary"] = SummaryJson(summary);
  // The summary's keys also at the top level, where scripts read them.
  for (auto& [k, v] : j["summary"].items()) j[k] = v;
  return j;
}

// A signal stopped the run: the series so far goes to timeseries.csv (no
// summary: its averages need the whole window).
[[noreturn]] void KeepInterrupted(const assets::Interrupted& e,
                                  const GaitRun& run, const std::string& out,
                                  std::optional<assets::OutputFolder>& folder) {
  if (out.empty()) {
    throw assets::Interrupted(
        std::string(e.what()) + "; nothing kept (no output folder)",
        e.signal());
  }
  WriteTimeSeriesCsv(run.series(), out + "/timeseries.csv");
  folder->Keep();
  throw assets::Interrupted(std::string(e.what()) + "; kept " + out +
                                "/timeseries.csv up to then, no summary.json",
                            e.signal());
}

}  // namespace

const RequestKeys<ModelRunSettings>& ModelRunKeys() {
  using S = ModelRunSettings;
  static const RequestKeys<S> keys = [] {
    RequestKeys<S> k("run");
    k.Text(
         "model", [](S& s) -> std::string& { return s.model; }, "MJCF model",
         true, true)
        .Include(RunKeys(), [](S& s) -> RunSettings& { return s.run; })
        .Text(
            "out", [](S& s) -> std::string& { return s.out; },
            "Output folder for timeseries.csv and summary.json");
    return k;
  }();
  return keys;
}

RunSummary RunModel(const ModelRunSettings& settings, std::ostream& report) {
  ModelRunKeys().Check(settings);
  // From the start, so that a signal while the model loads stops the run at
  // its first step.
  std::optional<assets::InterruptScope> interrupt_scope(std::in_place);
  auto sim = Simulation::Load(settings.model);
  RunSettings run_settings = settings.run;
  run_settings.gait = ParsePairs(settings.gait, "gait");
  run_settings.record = !settings.out.empty();
  run_settings.interruptible = true;
  GaitRun run(*sim, run_settings);
  std::optional<assets::OutputFolder> folder;
  if (!settings.out.empty()) folder.emplace(settings.out);
  RunSummary summary;
  {
    output::ProgressBar progress("run", run_settings.duration, "sim s",
                                 !settings.quiet);
    try {
      summary = run.Run(&progress);
    } catch (const assets::Interrupted& e) {
      KeepInterrupted(e, run, settings.out, folder);
    }
  }
  interrupt_scope.reset();  // the outputs below take no time
  const std::string gait =
      run.servo() ? run.servo()->gait().ToString(run.servo()->layout())
                  : "(no gait servo)";
  report << settings.model << ": " << gait << "\n  " << SummaryLine(summary)
         << "\n";
  if (settings.out.empty()) return summary;
  const std::string& out = settings.out;
  WriteTimeSeriesCsv(run.series(), out + "/timeseries.csv");
  assets::WriteFileAtomically(
      out + "/summary.json",
      SummaryFile(settings, *sim, gait, summary).dump(2) + "\n");
  folder->Keep();
  report << "  wrote " << out << "/timeseries.csv, " << out
         << "/summary.json\n";
  return summary;
}

}  // namespace finwing::run
