// The foils a plugin acts on, named by a list key of its configuration
// (added mass, downwash and balance read `foils`).
#pragma once

#include <string>
#include <vector>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

// The finwing.foil instances named in `names`, in that order. Throws
// ConfigError "<where>: key '<key>': '<name>' is not a finwing.foil
// instance" or "... is listed twice".
std::vector<FoilPlugin*> FindFoils(const PluginSet& plugins,
                                   const std::vector<std::string>& names,
                                   const std::string& where, const char* key);

}  // namespace finwing
