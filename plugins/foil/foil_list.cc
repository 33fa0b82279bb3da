#include "plugins/foil/foil_list.h"

#include <algorithm>

#include "plugins/config/config.h"

namespace finwing {

std::vector<FoilPlugin*> FindFoils(const PluginSet& plugins,
                                   const std::vector<std::string>& names,
                                   const std::string& where, const char* key) {
  std::vector<FoilPlugin*> foils;
  for (const auto& name : names) {
    auto* foil = plugins.Find<FoilPlugin>(name);
    if (!foil) {
      throw ConfigError(where + ": key '" + key + "': '" + name +
                        "' is not a finwing.foil instance");
    }
    if (std::find(foils.begin(), foils.end(), foil) != foils.end()) {
      throw ConfigError(where + ": key '" + key + "': '" + name +
                        "' is listed twice");
    }
    foils.push_back(foil);
  }
  return foils;
}

}  // namespace finwing
