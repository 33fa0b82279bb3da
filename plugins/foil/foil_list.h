// The foils a plugin acts on, named by a list key of its configuration
// (added mass, downwash and balance read `foils`).
#pragma once

#include <string>
#include <vector>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

// The foil instance names of the list key `key`, required; throws
// ConfigError "key '<key>': '<name>' is listed twice" for a repeated name,
// before any per-foil list is read against the count.
std::vector<std::string> FoilNames(Config& config, const char* key);

// "foil 'a'", "foil 'b'", ...: what a plugin over these foils takes for
// itself (Plugin::Exclusive).
std::vector<std::string> FoilObjects(const std::vector<std::string>& names);

// The finwing.foil instances named in `names`, in that order. Throws
// ConfigError "<where>: key '<key>': '<name>' is not a finwing.foil
// instance" or "... is listed twice".
std::vector<FoilPlugin*> FindFoils(const PluginSet& plugins,
                                   const std::vector<std::string>& names,
                                   const std::string& where, const char* key);

}  // namespace finwing
