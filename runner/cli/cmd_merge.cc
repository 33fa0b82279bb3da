// finwing merge --out DIR SHARD_DIR...: joins the shards of one sweep
// (finwing sweep --shard K/N, e.g. from a Slurm job array) into the grid.csv
// one process would have written.
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/cli/commands.h"
#include "runner/optimize/grid_table.h"
#include "runner/output/provenance.h"
#include "runner/sweep/grid.h"

namespace finwing::cli {
namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> shards;
};

// Its moves only move a json, a string and a map, none of which throws.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct ShardData {
  nlohmann::json meta;
  std::string header;
  std::map<size_t, std::string> rows;  // index -> CSV line
};

ShardData ReadShard(const std::string& dir) {
  ShardData s;
  const std::string csv_path = dir + "/grid.csv";
  s.meta = optimize::ReadSweepMeta(
      dir, {"fingerprint", "shard", "points_total", "experiment", "models"});
  // The values merge reads, with their types: a hand-edited or foreign
  // sweep.json is named with its key, not by a bare JSON type error.
  const std::string meta_path = dir + "/sweep.json";
  if (!s.meta["shard"].is_string()) {
    throw ConfigError(meta_path + ": key 'shard': expected a string K/N");
  }
  if (!s.meta["points_total"].is_number_unsigned()) {
    throw ConfigError(meta_path +
                      ": key 'points_total': expected a whole number >= 0");
  }
  if (!s.meta["experiment"].is_object() ||
      !s.meta["experiment"].contains("plan")) {
    throw ConfigError(meta_path +
                      ": key 'experiment': expected an object with 'plan'");
  }
  std::ifstream in(csv_path);
  std::getline(in, s.header);
  std::string line;
  size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    size_t index = 0;
    try {
      index = std::stoull(line.substr(0, line.find(',')));
    } catch (const std::exception&) {
      throw ConfigError(csv_path + ":" + std::to_string(number) +
                        ": expected a row starting with its index");
    }
    if (!s.rows.emplace(index, line).second) {
      throw ConfigError(csv_path + ":" + std::to_string(number) + ": index " +
                        std::to_string(index) + " appears twice");
    }
  }
  return s;
}

void MergeCommand(const MergeOptions& o) {
  std::vector<ShardData> shards;
  for (const auto& dir : o.shards) shards.push_back(ReadShard(dir));
  const ShardData& first = shards.front();
  // The fingerprint of a shard covers the shard spec; the experiment part
  // is what must agree: compare the experiment plan and the model hashes.
  const auto plan = first.meta["experiment"]["plan"];
  const auto models = first.meta["models"];
  const size_t total = first.meta["points_total"].get<size_t>();
  std::set<int> seen_k;
  int n = -1;
  std::map<size_t, std::string> rows;
  for (size_t i = 0; i < shards.size(); ++i) {
    const auto& s = shards[i];
    const std::string& dir = o.shards[i];
    if (s.meta["experiment"]["plan"] != plan || s.meta["models"] != models ||
        s.header != first.header) {
      throw ConfigError(dir + ": a shard of another experiment than " +
                        o.shards[0] + " (plan, models or columns differ)");
    }
    const auto shard = sweep::ParseShard(s.meta["shard"].get<std::string>(),
                                         dir + "/sweep.json: shard");
    if (n < 0) n = shard.n;
    if (shard.n != n) {
      throw ConfigError(dir + ": shard " + shard.ToString() +
                        " is of another split than " + std::to_string(n));
    }
    if (!seen_k.insert(shard.k).second) {
      throw ConfigError(dir + ": shard " + shard.ToString() + " given twice");
    }
    for (const auto& [index, line] : s.rows) {
      if (!shard.Owns(index) || index >= total) {
        throw ConfigError(dir + "/grid.csv: row " + std::to_string(index) +
                          " does not belong to shard " + shard.ToString());
      }
      rows.emplace(index, line);
    }
  }
  std::string missing;
  for (int k = 1; k <= n; ++k) {
    if (!seen_k.count(k))
      missing += " " + std::to_string(k) + "/" + std::to_string(n);
  }
  if (!missing.empty()) throw ConfigError("merge: missing shards:" + missing);
  if (rows.size() != total) {
    throw ConfigError("merge: " + std::to_string(rows.size()) + " of " +
                      std::to_string(total) +
                      " points present; a shard is "
                      "unfinished (run its finwing sweep again)");
  }
  assets::EnsureOutputDir(o.out);
  std::string text = first.header + "\n";
  for (const auto& [index, line] : rows) text += line + "\n";
  assets::WriteFileAtomically(o.out + "/grid.csv", text);
  nlohmann::json j = first.meta;
  j["provenance"] = output::Provenance();
  j["shard"] = "1/1";
  j["points"] = total;
  j["merged_from"] = o.shards;
  nlohmann::json timings = nlohmann::json::array();
  for (const auto& s : shards) timings.push_back(s.meta["timings"]);
  j["timings"] = {{"shards", timings}};
  j.erase("fingerprint");
  assets::WriteFileAtomically(o.out + "/sweep.json", j.dump(2) + "\n");
  std::cout << "merged " << shards.size() << " shards, " << total
            << " points\n  wrote " << o.out << "/grid.csv, " << o.out
            << "/sweep.json\n";
}

}  // namespace

void AddMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge", "Join the shards of a sweep (finwing sweep --shard K/N)");
  auto o = std::make_shared<MergeOptions>();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("shards", o->shards, "The shard folders")->required();
  cmd->callback([o] { MergeCommand(*o); });
}

}  // namespace finwing::cli
