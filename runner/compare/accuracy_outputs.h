// `finwing accuracy`: runs the grid of accuracy_grid.h and writes to its
// output folder accuracy.csv (one row per case, in grid order),
// accuracy.json (provenance, settings, the rule, the models, the worst
// errors per criterion and model, the failing cases) and accuracy.md (the
// summary); optionally it replaces the marked section of a markdown file
// with that summary (docs/analytic.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "runner/compare/accuracy_grid.h"

namespace finwing::compare {

inline constexpr const char* kAccuracyBegin = "<!-- accuracy-table:begin -->";
inline constexpr const char* kAccuracyEnd = "<!-- accuracy-table:end -->";

struct AccuracyCommand {
  std::vector<std::string> only;  // SelectCases' patterns
  AccuracySettings grid;          // its cases set from `only`
  std::string update_docs;  // a markdown file with the markers; empty: none
  // Throw ConfigError, after writing, when a case fails.
  bool strict = false;
};

// The worst case of one criterion: the largest error over its tolerance.
struct WorstCase {
  double error = 0;
  double tolerance = 0;
  std::string name;  // empty: no case evaluated
};

struct ModelSummary {
  std::string model;  // a model's name, or "all"
  size_t cases = 0;
  size_t failing = 0;  // disagree or diverged
  WorstCase mean_speed, heading, position;
};

// Per model in the order of the grid, then "all". Diverged cases count as
// failing and have no errors.
std::vector<ModelSummary> Summarize(const std::vector<AccuracyRow>& rows);

// The summary in markdown: provenance line, the table per model, and for
// each model and mean stroke a table (frequency x amplitude) of each case's
// largest error over its tolerance.
std::string AccuracyMarkdown(const AccuracyRun& run);

// `text` with the lines between the markers replaced by `section`; throws
// ConfigError naming `path` unless each marker is on a line of its own,
// once, begin before end.
std::string ReplaceMarkedSection(const std::string& text,
                                 const std::string& section,
                                 const std::string& path);

// Runs the command, writes the outputs, prints the summary to `report`.
// Bad settings throw ConfigError before anything runs.
AccuracyRun RunAccuracy(const AccuracyCommand& command, std::ostream& report);

}  // namespace finwing::compare
