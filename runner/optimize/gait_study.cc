#include "runner/optimize/gait_study.h"

#include <memory>
#include <nlohmann/json.hpp>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "runner/optimize/study_reruns.h"
#include "runner/optimize/study_tables.h"
#include "runner/output/provenance.h"
#include "runner/output/validators.h"
#include "runner/sweep/axis.h"

namespace finwing::optimize {
namespace {

// The optima at the grid's edge, left out of the fits.
size_t AtBoundary(const std::vector<GaitOptimum>& optima) {
  size_t n = 0;
  for (const auto& g : optima) n += g.optimum.at_boundary;
  return n;
}

// linear_fits.json but for the refine and adaptive summaries.
nlohmann::json FitsJson(const GaitStudySettings& s, double k1,
                        const std::vector<Slice>& slices,
                        const std::vector<GaitOptimum>& optima,
                        const std::vector<GaitLaw>& laws) {
  nlohmann::json fits;
  fits["provenance"] = output::Provenance();
  fits["sweep"] = s.sweep;
  fits["k1"] = k1;
  fits["k1_rule"] = s.k1 > 0 ? "given (--k1)"
                             : "0.1 x median(J_E / J_SL) over the successful "
                               "gaits of the grid: gamma = 10 weighs J_E and "
                               "J_SL equally for the median gait";
  fits["gammas"] = s.gammas;
  fits["speeds_bl"] = s.speeds_bl;
  fits["units"] = {{"phi0", "rad/s (phi_f,1,0 = amplitude x Omega)"},
                   {"omega", "rad/s"},
                   {"speed", "BL/s"},
                   {"amp_limits", "deg"}};
  fits["laws"] = LawsJson(slices, laws);
  fits["optima"] = {
      {"found", optima.size()},
      {"at_boundary", AtBoundary(optima)},
      {"requested", slices.size() * s.gammas.size() * s.speeds_bl.size()}};
  const nlohmann::json strouhal = StrouhalRange(laws);
  if (!strouhal.is_null()) fits["strouhal_range"] = strouhal;
  return fits;
}

}  // namespace

std::vector<double> ParseGammas(const std::string& text) {
  auto gammas = sweep::ParseAxis("gamma", text, "--gamma").values;
  for (double g : gammas) {
    if (g < 0)
      throw ConfigError("--gamma: weights must be >= 0, got " +
                        FormatNumber(g));
  }
  return gammas;
}

std::vector<double> ParseContourSpeeds(const std::string& text) {
  auto speeds = sweep::ParseAxis("speed", text, "--speeds").values;
  for (double v : speeds) {
    if (!(v > 0))
      throw ConfigError("--speeds: speeds must be > 0 BL/s, got " +
                        FormatNumber(v));
  }
  return speeds;
}

void RunGaitStudy(const GaitStudySettings& s, std::ostream& report) {
  const GridTable table = ReadGridTable(s.sweep);
  const auto slices = MakeSlices(table);
  const double k1 = s.k1 > 0 ? s.k1 : DefaultK1(table);
  std::unique_ptr<sweep::FishModels> models;
  if (s.refine || s.adaptive) models = LoadSweepModels(table);
  // Removed again while empty if what follows fails.
  assets::OutputFolder folder(s.out);
  const auto optima = OptimizeAll(slices, s.gammas, s.speeds_bl, k1);
  const auto laws = FitLaws(optima, slices.size(), s.gammas);
  assets::WriteFileAtomically(s.out + "/optimal.csv",
                              OptimalCsv(slices, optima));
  assets::WriteFileAtomically(s.out + "/pareto.csv",
                              ParetoCsv(slices, s.speeds_bl));
  nlohmann::json fits = FitsJson(s, k1, slices, optima, laws);
  report << "optimize " << s.sweep << ": " << slices.size()
         << " slice(s), k1 = " << k1 << "; " << optima.size() << " optima ("
         << AtBoundary(optima)
         << " at the grid's edge, left out of the fits)\n";
  PrintLaws(report, slices, laws);
  if (models) {
    const Reruns reruns{table, slices, *models, k1,
                        sweep::WorkerThreads(s.threads)};
    if (s.refine) fits["refine"] = RefineOptima(reruns, optima, s.out, report);
    if (s.adaptive) {
      fits["adaptive"] =
          SearchContours(reruns, s.gammas, s.speeds_bl, s.out, report);
    }
  }
  assets::WriteFileAtomically(s.out + "/linear_fits.json", fits.dump(2) + "\n");
  folder.Keep();
  report << "  wrote " << s.out << "/optimal.csv, pareto.csv, linear_fits.json"
         << (s.refine ? ", refined.csv" : "")
         << (s.adaptive ? ", adaptive.csv, adaptive_points.csv" : "") << "\n";
}

}  // namespace finwing::optimize
