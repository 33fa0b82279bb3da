// finwing optimize DIR --gamma 0,1,5,... --speeds 1,2,5,... --out DIR2
//   [--k1 K] [--refine] [--adaptive] [--threads N]: optimal gaits on the
// constant-speed contours of a sweep (Sec. 4.1.3-4.2.5), see
// gait_optimization.h.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <thread>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "runner/cli/commands.h"
#include "runner/optimize/adaptive_search.h"
#include "runner/optimize/gait_optimization.h"
#include "runner/optimize/refine.h"
#include "runner/output/provenance.h"
#include "runner/sweep/axis.h"
#include "runner/sweep/fish_sweep.h"

namespace finwing::cli {
namespace {

using optimize::GaitOptimum;

struct OptimizeOptions {
  std::string dir;
  std::string gammas = "0,1,5,10,20,50,75,100";
  std::string speeds = "1,2,5,10,15,20";
  std::string out;
  double k1 = 0;
  bool refine = false;
  bool adaptive = false;
  int threads = 0;
};

std::vector<double> ParseList(const std::string& text, const std::string& key,
                              const std::string& where) {
  return sweep::ParseAxis(key, text, where).values;
}

// Runs task(k) for k in [0, n) on `threads` threads.
void ParallelFor(size_t n, int threads,
                 const std::function<void(size_t)>& task) {
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex mutex;
  auto work = [&] {
    for (size_t k; (k = next.fetch_add(1)) < n;) {
      try {
        task(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

std::string SliceHeader(const optimize::Slice& s) {
  std::string h;
  for (const auto& [k, v] : s.fixed) h += k + ",";
  return h;
}

std::string SliceValues(const optimize::Slice& s) {
  std::string h;
  for (const auto& [k, v] : s.fixed) h += FormatNumber(v) + ",";
  return h;
}

nlohmann::json SliceJson(const optimize::Slice& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : s.fixed) j[k] = v;
  return j;
}

nlohmann::json FitJson(const optimize::LineFit& f) {
  auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  return {{"n", f.n},
          {"slope", num(f.slope)},
          {"intercept", num(f.intercept)},
          {"r2", num(f.r2)}};
}

// The experiment of a sweep, for new simulations (--refine, --adaptive).
std::unique_ptr<sweep::FishModels> SweepModels(const optimize::GridTable& t) {
  const std::string file = t.meta["experiment"]["file"].get<std::string>();
  // The path is as the sweep was given it; name the sweep that holds it.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ConfigError(t.dir + "/sweep.json: key 'experiment.file': " +
                      "cannot read the experiment file '" + file +
                      "' that --refine and --adaptive rerun (a path "
                      "relative to the folder the sweep ran in?)");
  }
  sweep::Experiment e = sweep::LoadExperiment(file);
  if (output::Sha256Hex(e.text) !=
      t.meta["experiment"]["sha256"].get<std::string>()) {
    throw ConfigError(
        file + ": the experiment file changed since the sweep in " + t.dir +
        "; --refine and --adaptive rerun its gaits and "
        "need the same file");
  }
  e.run.fixed_horizon = t.meta.value("mode", "steady") == "fixed";
  return std::make_unique<sweep::FishModels>(e);
}

void OptimizeCommand(const OptimizeOptions& o) {
  const auto gammas = ParseList(o.gammas, "gamma", "--gamma");
  const auto speeds = ParseList(o.speeds, "speed", "--speeds");
  for (double g : gammas) {
    if (g < 0)
      throw ConfigError("--gamma: weights must be >= 0, got " +
                        FormatNumber(g));
  }
  for (double v : speeds) {
    if (!(v > 0))
      throw ConfigError("--speeds: speeds must be > 0 BL/s, got " +
                        FormatNumber(v));
  }
  if (o.k1 < 0) throw ConfigError("--k1: expected > 0 (0: the default rule)");
  if (o.threads < 0) {
    throw ConfigError(
        "--threads: expected a whole number >= 1 (0: all "
        "cores), got " +
        std::to_string(o.threads));
  }
  const optimize::GridTable table = optimize::ReadGridTable(o.dir);
  const auto slices = optimize::MakeSlices(table);
  const double k1 = o.k1 > 0 ? o.k1 : optimize::DefaultK1(table);
  std::unique_ptr<sweep::FishModels> models;
  if (o.refine || o.adaptive) models = SweepModels(table);
  const int threads = o.threads > 0
                          ? o.threads
                          : std::max(1u, std::thread::hardware_concurrency());
  assets::OutputFolder folder(
      o.out);  // removed again while empty if this fails
  const auto optima = optimize::OptimizeAll(slices, gammas, speeds, k1);
  const auto laws = optimize::FitLaws(optima, slices.size(), gammas);
  // optimal.csv
  std::ostringstream csv;
  csv << SliceHeader(slices[0])
      << "gamma,speed_bl,omega_hz,amp_deg,phi0,cost,cost_energy,stroke_length,"
         "strouhal,mean_speed,at_boundary\n";
  for (const auto& g : optima) {
    csv << SliceValues(slices[g.slice]) << FormatNumber(g.gamma) << ","
        << FormatNumber(g.speed_bl) << "," << FormatNumber(g.omega_hz) << ","
        << FormatNumber(g.amp_deg) << "," << FormatNumber(g.phi0) << ","
        << FormatNumber(g.cost) << "," << FormatNumber(g.cost_energy) << ","
        << FormatNumber(g.stroke_length) << "," << FormatNumber(g.strouhal)
        << "," << FormatNumber(g.mean_speed) << ","
        << (g.optimum.at_boundary ? 1 : 0) << "\n";
  }
  assets::WriteFileAtomically(o.out + "/optimal.csv", csv.str());
  // pareto.csv (Fig. 4.7)
  std::ostringstream pareto;
  pareto << SliceHeader(slices[0])
         << "speed_bl,amp_deg,omega_hz,cost_energy,stroke_length\n";
  for (const auto& s : slices) {
    for (double v : speeds) {
      for (const auto& p : optimize::ParetoFront(s.surface, {}, v)) {
        pareto << SliceValues(s) << FormatNumber(v) << "," << FormatNumber(p.x)
               << "," << FormatNumber(p.y) << "," << FormatNumber(p.cost_energy)
               << "," << FormatNumber(p.stroke_length) << "\n";
      }
    }
  }
  assets::WriteFileAtomically(o.out + "/pareto.csv", pareto.str());
  // linear_fits.json
  nlohmann::json fits;
  fits["provenance"] = output::Provenance();
  fits["sweep"] = o.dir;
  fits["k1"] = k1;
  fits["k1_rule"] = o.k1 > 0 ? "given (--k1)"
                             : "0.1 x median(J_E / J_SL) over the successful "
                               "gaits of the grid: gamma = 10 weighs J_E and "
                               "J_SL equally for the median gait";
  fits["gammas"] = gammas;
  fits["speeds_bl"] = speeds;
  fits["units"] = {{"phi0", "rad/s (phi_f,1,0 = amplitude x Omega)"},
                   {"omega", "rad/s"},
                   {"speed", "BL/s"},
                   {"amp_limits", "deg"}};
  nlohmann::json law_list = nlohmann::json::array();
  double st_lo = INFINITY, st_hi = -INFINITY;
  for (const auto& law : laws) {
    auto num = [](double v) {
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
    };
    law_list.push_back(
        {{"slice", SliceJson(slices[law.slice])},
         {"gamma", law.gamma},
         {"phi0_vs_speed", FitJson(law.phi0)},
         {"omega_vs_speed", FitJson(law.omega)},
         {"amp_low_speed_deg", num(law.amp_low_deg)},
         {"amp_high_speed_deg", num(law.amp_high_deg)},
         {"strouhal_min", num(law.strouhal_min)},
         {"strouhal_max", num(law.strouhal_max)},
         {"strouhal_at_top_speed", num(law.strouhal_at_top_speed)}});
    if (std::isfinite(law.strouhal_min))
      st_lo = std::min(st_lo, law.strouhal_min);
    if (std::isfinite(law.strouhal_max))
      st_hi = std::max(st_hi, law.strouhal_max);
  }
  fits["laws"] = law_list;
  size_t boundary = 0;
  for (const auto& g : optima) boundary += g.optimum.at_boundary;
  fits["optima"] = {
      {"found", optima.size()},
      {"at_boundary", boundary},
      {"requested", slices.size() * gammas.size() * speeds.size()}};
  if (st_lo <= st_hi) fits["strouhal_range"] = {st_lo, st_hi};
  std::cout << "optimize " << o.dir << ": " << slices.size()
            << " slice(s), k1 = " << k1 << "; " << optima.size() << " optima ("
            << boundary << " at the grid's edge, left out of the fits)\n";
  for (const auto& law : laws) {
    std::cout << "  " << SliceJson(slices[law.slice]).dump() << " gamma "
              << law.gamma << ": n = " << law.phi0.n
              << ", R^2(phi0) = " << law.phi0.r2
              << ", R^2(Omega) = " << law.omega.r2
              << ", amp low/high = " << law.amp_low_deg << "/"
              << law.amp_high_deg << " deg, St " << law.strouhal_min << "-"
              << law.strouhal_max << "\n";
  }
  // --refine
  if (o.refine) {
    std::vector<const GaitOptimum*> todo;
    for (const auto& g : optima) {
      if (!g.optimum.at_boundary) todo.push_back(&g);
    }
    std::vector<optimize::RefineResult> results(todo.size());
    ParallelFor(todo.size(), threads, [&](size_t k) {
      const GaitOptimum& g = *todo[k];
      const auto& s = slices[g.slice];
      optimize::GaitOracle oracle(
          *models, static_cast<size_t>(
                       table.rows[s.rows.front()][table.Column("index")]));
      const auto& x = s.surface.x();
      const auto& y = s.surface.y();
      optimize::RefineRequest r;
      r.speed_bl = g.speed_bl;
      r.gamma = g.gamma;
      r.k1 = k1;
      r.amp_deg = g.amp_deg;
      r.omega_hz = g.omega_hz;
      r.cell_amp = (x.back() - x.front()) / (x.size() - 1);
      r.cell_omega = (y.back() - y.front()) / (y.size() - 1);
      r.amp_lo = x.front();
      r.amp_hi = x.back();
      r.omega_lo = y.front();
      r.omega_hi = y.back();
      results[k] = optimize::RefineOptimum(oracle, r);
    });
    std::ostringstream rc;
    rc << SliceHeader(slices[0])
       << "gamma,speed_bl,grid_omega_hz,grid_amp_deg,grid_cost,omega_hz,"
          "amp_deg,cost,cost_energy,stroke_length,speed_achieved_bl,"
          "d_omega_hz,d_amp_deg,grid_cost_excess_percent,simulations,"
          "converged,message\n";
    int sims = 0, converged = 0;
    double worst = 0;
    for (size_t k = 0; k < todo.size(); ++k) {
      const auto& g = *todo[k];
      const auto& r = results[k];
      const double excess = 100 * (g.cost - r.cost) / r.cost;
      sims += r.simulations;
      converged += r.converged;
      if (r.converged) worst = std::max(worst, std::fabs(excess));
      rc << SliceValues(slices[g.slice]) << FormatNumber(g.gamma) << ","
         << FormatNumber(g.speed_bl) << "," << FormatNumber(g.omega_hz) << ","
         << FormatNumber(g.amp_deg) << "," << FormatNumber(g.cost) << ","
         << FormatNumber(r.omega_hz) << "," << FormatNumber(r.amp_deg) << ","
         << FormatNumber(r.cost) << "," << FormatNumber(r.cost_energy) << ","
         << FormatNumber(r.stroke_length) << "," << FormatNumber(r.speed_bl)
         << "," << FormatNumber(r.omega_hz - g.omega_hz) << ","
         << FormatNumber(r.amp_deg - g.amp_deg) << "," << FormatNumber(excess)
         << "," << r.simulations << "," << (r.converged ? 1 : 0) << ","
         << r.message << "\n";
    }
    assets::WriteFileAtomically(o.out + "/refined.csv", rc.str());
    fits["refine"] = {{"optima", todo.size()},
                      {"converged", converged},
                      {"simulations", sims},
                      {"max_grid_cost_excess_percent", worst}};
    std::cout << "  refine: " << converged << " of " << todo.size()
              << " optima converged with " << sims
              << " new simulations; the grid optima cost at most " << worst
              << " % more than the refined ones\n";
  }
  // --adaptive
  if (o.adaptive) {
    struct Task {
      size_t slice;
      double speed;
    };
    std::vector<Task> tasks;
    for (size_t s = 0; s < slices.size(); ++s) {
      for (double v : speeds) tasks.push_back({s, v});
    }
    std::vector<optimize::AdaptiveResult> results(tasks.size());
    ParallelFor(tasks.size(), threads, [&](size_t k) {
      const auto& s = slices[tasks[k].slice];
      optimize::GaitOracle oracle(
          *models, static_cast<size_t>(
                       table.rows[s.rows.front()][table.Column("index")]));
      results[k] = optimize::AdaptiveContour(oracle, s.surface.x(),
                                             s.surface.y(), tasks[k].speed);
    });
    nlohmann::json adaptive = nlohmann::json::array();
    std::ostringstream ac;
    ac << SliceHeader(slices[0])
       << "speed_bl,gamma,simulations,grid_points,"
          "adaptive_omega_hz,adaptive_amp_deg,adaptive_cost,grid_omega_hz,"
          "grid_amp_deg,grid_cost,at_boundary\n";
    std::ostringstream points;
    points << SliceHeader(slices[0]) << "speed_bl,order,amp_deg,omega_hz\n";
    for (size_t k = 0; k < tasks.size(); ++k) {
      const auto& r = results[k];
      const auto& s = slices[tasks[k].slice];
      adaptive.push_back(
          {{"slice", SliceJson(s)},
           {"speed_bl", tasks[k].speed},
           {"found", r.found},
           {"simulations", r.simulations},
           {"grid_points", r.grid_points},
           {"fraction", static_cast<double>(r.simulations) / r.grid_points}});
      for (size_t n = 0; n < r.order.size(); ++n) {
        points << SliceValues(s) << FormatNumber(tasks[k].speed) << "," << n
               << "," << FormatNumber(s.surface.x()[r.order[n].first]) << ","
               << FormatNumber(s.surface.y()[r.order[n].second]) << "\n";
      }
      for (double gamma : gammas) {
        const auto a = optimize::OptimizeOnContour(r.surface, {},
                                                   tasks[k].speed, gamma, k1);
        const auto g = optimize::OptimizeOnContour(s.surface, {},
                                                   tasks[k].speed, gamma, k1);
        ac << SliceValues(s) << FormatNumber(tasks[k].speed) << ","
           << FormatNumber(gamma) << "," << r.simulations << ","
           << r.grid_points << ","
           << (a.found ? FormatNumber(a.y) + "," + FormatNumber(a.x) + "," +
                             FormatNumber(a.cost)
                       : std::string("nan,nan,nan"))
           << ","
           << (g.found ? FormatNumber(g.y) + "," + FormatNumber(g.x) + "," +
                             FormatNumber(g.cost)
                       : std::string("nan,nan,nan"))
           << "," << (a.found && a.at_boundary ? 1 : 0) << "\n";
      }
      std::cout << "  adaptive " << SliceJson(s).dump() << " speed "
                << tasks[k].speed << " BL/s: " << r.simulations << " of "
                << r.grid_points << " grid points run"
                << (r.found ? "" : " (no contour found)") << "\n";
    }
    assets::WriteFileAtomically(o.out + "/adaptive.csv", ac.str());
    assets::WriteFileAtomically(o.out + "/adaptive_points.csv", points.str());
    fits["adaptive"] = adaptive;
  }
  assets::WriteFileAtomically(o.out + "/linear_fits.json", fits.dump(2) + "\n");
  folder.Keep();
  std::cout << "  wrote " << o.out
            << "/optimal.csv, pareto.csv, linear_fits.json"
            << (o.refine ? ", refined.csv" : "")
            << (o.adaptive ? ", adaptive.csv, adaptive_points.csv" : "")
            << "\n";
}

}  // namespace

void AddOptimizeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "optimize", "Optimal gaits on the constant-speed contours of a sweep");
  auto o = std::make_shared<OptimizeOptions>();
  cmd->add_option("dir", o->dir, "The --out folder of finwing sweep")
      ->required();
  cmd->add_option("--gamma", o->gammas, "Weights gamma of (4.9), a list");
  cmd->add_option("--speeds", o->speeds, "Contour speeds [BL/s], a list");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--k1", o->k1,
                  "Scale k1 of (4.9) (default: the rule of "
                  "linear_fits.json)");
  cmd->add_flag("--refine", o->refine,
                "Polish every optimum with NLopt COBYLA on new simulations");
  cmd->add_flag("--adaptive", o->adaptive,
                "Adaptive contour search (Sec. 4.3) with simulation counts");
  cmd->add_option("--threads", o->threads, "Threads for new simulations");
  cmd->callback([o] { OptimizeCommand(*o); });
}

}  // namespace finwing::cli
