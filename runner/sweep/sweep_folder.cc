#include "runner/sweep/sweep_folder.h"

#include <fstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"

namespace finwing::sweep {

nlohmann::json ReadSweepMeta(const std::string& dir,
                             const std::vector<std::string>& keys) {
  const std::string meta_path = dir + "/sweep.json";
  for (const auto& p : {meta_path, dir + "/grid.csv"}) {
    std::ifstream probe(p);
    if (!probe) {
      throw ConfigError(p + ": cannot read the file; is " + dir +
                        " the --out folder of a finished finwing sweep?");
    }
  }
  try {
    nlohmann::json meta = nlohmann::json::parse(assets::ReadFile(meta_path));
    for (const auto& k : keys) (void)meta.at(k);
    return meta;
  } catch (const std::exception& e) {
    throw ConfigError(meta_path + ": not a sweep.json of finwing sweep (" +
                      e.what() + ")");
  }
}

}  // namespace finwing::sweep
