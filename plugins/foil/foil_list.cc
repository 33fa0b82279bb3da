#include "plugins/foil/foil_list.h"

#include <algorithm>

#include "plugins/config/config.h"

namespace finwing {
namespace {

std::string ListedTwice(const std::string& name) {
  return "'" + name + "' is listed twice";
}

}  // namespace

std::vector<std::string> FoilNames(Config& config, const char* key) {
  std::vector<std::string> names = config.RequiredList(key);
  for (auto it = names.begin(); it != names.end(); ++it) {
    if (std::find(names.begin(), it, *it) != it) {
      throw ConfigError(config.KeyMessage(key, ListedTwice(*it)));
    }
  }
  return names;
}

std::vector<std::string> FoilObjects(const std::vector<std::string>& names) {
  std::vector<std::string> objects;
  for (const auto& name : names) objects.push_back("foil '" + name + "'");
  return objects;
}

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
      throw ConfigError(where + ": key '" + key + "': " + ListedTwice(name));
    }
    foils.push_back(foil);
  }
  return foils;
}

}  // namespace finwing
