#include "runner/compare/accuracy_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/number_text.h"
#include "runner/compare/compare_outputs.h"
#include "runner/output/provenance.h"

namespace finwing::compare {
namespace {

std::string Sci(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2e", v);
  return text;
}

std::string Short(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", v);
  return text;
}

std::string CsvText(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

bool Failing(const AccuracyRow& r) { return r.status != "ok"; }

// The largest of the three errors over their tolerances.
double WorstRatio(const AccuracyRow& r) {
  return std::max({r.mean_speed_rel_err / Tolerances::kMeanSpeedRel,
                   r.max_heading_err_rad / Tolerances::kHeadingRad,
                   r.max_position_err_bl / r.position_tolerance_bl});
}

void Consider(WorstCase& w, double error, double tolerance,
              const std::string& name) {
  if (std::isnan(error)) return;
  if (w.name.empty() || error / tolerance > w.error / w.tolerance) {
    w = {error, tolerance, name};
  }
}

void Add(ModelSummary& s, const AccuracyRow& r) {
  ++s.cases;
  if (Failing(r)) ++s.failing;
  Consider(s.mean_speed, r.mean_speed_rel_err, Tolerances::kMeanSpeedRel,
           r.c.name);
  Consider(s.heading, r.max_heading_err_rad, Tolerances::kHeadingRad, r.c.name);
  Consider(s.position, r.max_position_err_bl, r.position_tolerance_bl,
           r.c.name);
}

std::string AccuracyCsv(const std::vector<AccuracyRow>& rows) {
  std::ostringstream os;
  os << "case,model,omega_hz,amp_deg,mean_deg";
  for (const auto& c : AccuracyColumns()) os << "," << c;
  os << ",status,reason\n";
  for (const auto& r : rows) {
    os << r.c.name << "," << r.c.model << "," << FormatNumber(r.c.omega_hz)
       << "," << FormatNumber(r.c.amp_deg) << "," << FormatNumber(r.c.mean_deg);
    for (double v :
         {r.mean_speed_plugin, r.mean_speed_analytic, r.mean_speed_rel_err,
          r.max_heading_err_rad, r.max_position_err_bl, r.position_tolerance_bl,
          r.distance_swum_bl, r.plugin_timestep, r.plugin_steps}) {
      os << "," << FormatNumber(v);
    }
    os << "," << r.status << "," << CsvText(r.reason) << "\n";
  }
  return os.str();
}

nlohmann::json WorstJson(const WorstCase& w) {
  if (w.name.empty()) return nullptr;
  return {{"value", w.error}, {"tolerance", w.tolerance}, {"case", w.name}};
}

std::string AccuracyJson(const AccuracyCommand& command,
                         const AccuracyRun& run) {
  const CompareSettings& m = command.grid.models;
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["settings"] = {{"duration", m.duration},
                   {"average_from", m.average_from},
                   {"initial_speed", m.initial_speed},
                   {"plugin_timestep", m.timestep ? nlohmann::json(*m.timestep)
                                                  : nlohmann::json("policy")},
                   {"analytic_rtol", m.rtol},
                   {"analytic_atol", m.atol},
                   {"only", command.only}};
  j["tolerances"] = TolerancesJson();
  for (const auto& [name, model] : run.models) {
    j["models"][name] = {{"source", model.source},
                         {"sha256", model.sha256},
                         {"morphology", model.morphology}};
  }
  for (const auto& s : Summarize(run.rows)) {
    j["summary"].push_back(
        {{"model", s.model},
         {"cases", s.cases},
         {"failing", s.failing},
         {"worst_mean_speed_rel_err", WorstJson(s.mean_speed)},
         {"worst_max_heading_err_rad", WorstJson(s.heading)},
         {"worst_max_position_err_bl", WorstJson(s.position)}});
  }
  j["failing_cases"] = nlohmann::json::array();
  for (const auto& r : run.rows) {
    if (Failing(r)) {
      j["failing_cases"].push_back(
          {{"case", r.c.name}, {"status", r.status}, {"reason", r.reason}});
    }
  }
  j["files"] = {{"cases", "accuracy.csv"},
                {"summary", "accuracy.md"},
                {"journal", "journal.tsv"},
                {"grid", "grid.csv"}};
  return j.dump(2) + "\n";
}

std::string WorstCell(const WorstCase& w) {
  if (w.name.empty()) return "–";
  return Sci(w.error) + " / " + Sci(w.tolerance) + " (`" + w.name + "`)";
}

void SummaryTable(const std::vector<AccuracyRow>& rows, std::ostream& os) {
  os << "| model | cases | failing | mean speed rel. err / tol. | heading "
        "[rad] / tol. | nose [l0] / tol. |\n|---|---|---|---|---|---|\n";
  for (const auto& s : Summarize(rows)) {
    os << "| " << s.model << " | " << s.cases << " | " << s.failing << " | "
       << WorstCell(s.mean_speed) << " | " << WorstCell(s.heading) << " | "
       << WorstCell(s.position) << " |\n";
  }
}

std::string RatioCell(const AccuracyRow* r) {
  if (r == nullptr) return "–";
  if (r->status == "diverged") return "**diverged**";
  char ratio[32];
  std::snprintf(ratio, sizeof(ratio), "%.2g", WorstRatio(*r));
  return Failing(*r) ? "**" + std::string(ratio) + "**" : ratio;
}

// Rows omega_hz, columns amp_deg, of one model at one mean stroke.
void RatioTable(const std::vector<AccuracyRow>& rows, const std::string& model,
                double mean, std::ostream& os) {
  std::set<double> freqs, amps;
  std::map<std::pair<double, double>, const AccuracyRow*> cells;
  for (const auto& r : rows) {
    if (r.c.model != model || r.c.mean_deg != mean) continue;
    freqs.insert(r.c.omega_hz);
    amps.insert(r.c.amp_deg);
    cells[{r.c.omega_hz, r.c.amp_deg}] = &r;
  }
  os << "\n`" << model << "`, mean_deg = " << Short(mean)
     << " (rows omega_hz [Hz], columns amp_deg [deg]):\n\n| |";
  for (double a : amps) os << " " << Short(a) << " |";
  os << "\n|---|";
  for (size_t k = 0; k < amps.size(); ++k) os << "---|";
  os << "\n";
  for (double f : freqs) {
    os << "| " << Short(f) << " |";
    for (double a : amps) {
      const auto it = cells.find({f, a});
      os << " " << RatioCell(it == cells.end() ? nullptr : it->second) << " |";
    }
    os << "\n";
  }
}

void PrintSummary(const std::vector<ModelSummary>& summary, size_t resumed,
                  std::ostream& report) {
  report << "accuracy: " << summary.back().cases << " cases (" << resumed
         << " from the journal), " << summary.back().failing << " failing; "
         << Tolerances::Describe() << "\n";
  for (const auto& s : summary) {
    report << "  " << s.model << ": " << s.failing << " of " << s.cases
           << " failing; worst mean speed " << WorstCell(s.mean_speed)
           << ", heading " << WorstCell(s.heading) << ", nose "
           << WorstCell(s.position) << "\n";
  }
}

}  // namespace

std::vector<ModelSummary> Summarize(const std::vector<AccuracyRow>& rows) {
  std::vector<ModelSummary> out;
  ModelSummary all;
  all.model = "all";
  for (const auto& r : rows) {
    if (out.empty() || out.back().model != r.c.model) {
      out.push_back(ModelSummary{});
      out.back().model = r.c.model;
    }
    Add(out.back(), r);
    Add(all, r);
  }
  out.push_back(all);
  return out;
}

std::string AccuracyMarkdown(const AccuracyRun& run) {
  const nlohmann::json p = output::Provenance();
  const ModelSummary all = Summarize(run.rows).back();
  std::ostringstream os;
  os << "Written by `" << p["command"].get<std::string>() << "` on "
     << p["time_utc"].get<std::string>() << " (finwing "
     << p["finwing"].get<std::string>() << ", git "
     << p["git"].get<std::string>() << ", MuJoCo "
     << p["mujoco"].get<std::string>() << "): " << all.cases << " cases, "
     << all.failing << " failing. The rule: " << Tolerances::Describe()
     << ". The worst case of each criterion (largest error over its "
        "tolerance):\n\n";
  SummaryTable(run.rows, os);
  os << "\nEach case's largest error over its tolerance (bold: fails; –: not "
        "run):\n";
  std::set<std::pair<std::string, double>> tables;
  for (const auto& r : run.rows) {
    if (tables.insert({r.c.model, r.c.mean_deg}).second) {
      RatioTable(run.rows, r.c.model, r.c.mean_deg, os);
    }
  }
  return os.str();
}

std::string ReplaceMarkedSection(const std::string& text,
                                 const std::string& section,
                                 const std::string& path) {
  auto line_at = [&text](const std::string& marker) {
    const size_t at = text.find(marker);
    const bool own_line =
        at != std::string::npos && (at == 0 || text[at - 1] == '\n') &&
        (at + marker.size() == text.size() || text[at + marker.size()] == '\n');
    const bool once = at == std::string::npos ||
                      text.find(marker, at + 1) == std::string::npos;
    return own_line && once ? at : std::string::npos;
  };
  const size_t begin = line_at(kAccuracyBegin);
  const size_t end = line_at(kAccuracyEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    throw ConfigError(path + ": expected the lines " + kAccuracyBegin +
                      " and " + kAccuracyEnd +
                      ", once each and in that order, around the section "
                      "--update-docs replaces");
  }
  const size_t from = begin + std::string(kAccuracyBegin).size() + 1;
  return text.substr(0, from) + section + text.substr(end);
}

AccuracyRun RunAccuracy(const AccuracyCommand& command, std::ostream& report) {
  std::string docs;
  if (!command.update_docs.empty()) {
    docs = assets::ReadFile(command.update_docs);
    ReplaceMarkedSection(docs, "", command.update_docs);
  }
  AccuracySettings settings = command.grid;
  settings.cases = SelectCases(command.only);
  const std::string& out = settings.out;
  AccuracyRun run = RunAccuracyGrid(settings);
  const std::string markdown = AccuracyMarkdown(run);
  assets::WriteFileAtomically(out + "/accuracy.csv", AccuracyCsv(run.rows));
  assets::WriteFileAtomically(out + "/accuracy.json",
                              AccuracyJson(command, run));
  assets::WriteFileAtomically(out + "/accuracy.md", markdown);
  const auto summary = Summarize(run.rows);
  PrintSummary(summary, run.run.resumed, report);
  report << "  wrote " << out << "/accuracy.csv, accuracy.json, accuracy.md";
  if (!command.update_docs.empty()) {
    assets::WriteFileAtomically(
        command.update_docs,
        ReplaceMarkedSection(docs, markdown, command.update_docs));
    report << ", " << command.update_docs;
  }
  report << "\n";
  if (command.strict && summary.back().failing > 0) {
    throw ConfigError(
        "accuracy --strict: " + std::to_string(summary.back().failing) +
        " of " + std::to_string(summary.back().cases) + " cases fail");
  }
  return run;
}

}  // namespace finwing::compare
