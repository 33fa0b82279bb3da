#include "runner/sweep/shard_merge.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/output/provenance.h"
#include "runner/sweep/grid.h"
#include "runner/sweep/sweep_folder.h"

namespace finwing::sweep {
namespace {

// Its moves only move a json, a string and a map, none of which throws.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct ShardData {
  nlohmann::json meta;
  std::string header;
  std::map<size_t, std::string> rows;  // index -> CSV line
};

// The values merge reads, with their types: a hand-edited or foreign
// sweep.json is named with its key, not by a bare JSON type error.
void CheckShardMeta(const nlohmann::json& meta, const std::string& path) {
  if (!meta["shard"].is_string()) {
    throw ConfigError(path + ": key 'shard': expected a string K/N");
  }
  if (!meta["points_total"].is_number_unsigned()) {
    throw ConfigError(path +
                      ": key 'points_total': expected a whole number >= 0");
  }
  if (!meta["experiment"].is_object() || !meta["experiment"].contains("plan")) {
    throw ConfigError(path +
                      ": key 'experiment': expected an object with 'plan'");
  }
}

ShardData ReadShard(const std::string& dir) {
  ShardData s;
  const std::string csv_path = dir + "/grid.csv";
  s.meta = ReadSweepMeta(
      dir, {"fingerprint", "shard", "points_total", "experiment", "models"});
  CheckShardMeta(s.meta, dir + "/sweep.json");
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

// Every shard 1..n of the split given, and every point of the grid.
void CheckComplete(const std::set<int>& seen_k, int n, size_t rows,
                   size_t total) {
  std::string missing;
  for (int k = 1; k <= n; ++k) {
    if (!seen_k.count(k)) missing.append(" ").append(Shard{k, n}.ToString());
  }
  if (!missing.empty()) throw ConfigError("merge: missing shards:" + missing);
  if (rows != total) {
    throw ConfigError("merge: " + std::to_string(rows) + " of " +
                      std::to_string(total) +
                      " points present; a shard is "
                      "unfinished (run its finwing sweep again)");
  }
}

// The rows of every shard by index, each checked against its shard and the
// first (the reference experiment).
std::map<size_t, std::string> JoinRows(const std::vector<ShardData>& shards,
                                       const std::vector<std::string>& dirs) {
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
    const std::string& dir = dirs[i];
    if (s.meta["experiment"]["plan"] != plan || s.meta["models"] != models ||
        s.header != first.header) {
      throw ConfigError(dir + ": a shard of another experiment than " +
                        dirs[0] + " (plan, models or columns differ)");
    }
    const auto shard = ParseShard(s.meta["shard"].get<std::string>(),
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
  CheckComplete(seen_k, n, rows.size(), total);
  return rows;
}

}  // namespace

MergeSummary MergeShards(const std::vector<std::string>& shard_dirs,
                         const std::string& out) {
  std::vector<ShardData> shards;
  for (const auto& dir : shard_dirs) shards.push_back(ReadShard(dir));
  const auto rows = JoinRows(shards, shard_dirs);
  const ShardData& first = shards.front();
  assets::EnsureOutputDir(out);
  std::string text = first.header + "\n";
  for (const auto& [index, line] : rows) text += line + "\n";
  assets::WriteFileAtomically(out + "/grid.csv", text);
  nlohmann::json j = first.meta;
  j["provenance"] = output::Provenance();
  j["shard"] = "1/1";
  j["points"] = rows.size();
  j["merged_from"] = shard_dirs;
  nlohmann::json timings = nlohmann::json::array();
  for (const auto& s : shards) timings.push_back(s.meta["timings"]);
  j["timings"] = {{"shards", timings}};
  j.erase("fingerprint");
  assets::WriteFileAtomically(out + "/sweep.json", j.dump(2) + "\n");
  return {shards.size(), rows.size()};
}

}  // namespace finwing::sweep
