// Reading and replacing the configuration of one instance of an engine
// plugin in MJCF text,
//   <extension><plugin plugin="PLUGIN"><instance name="NAME">
//     <config key="KEY" value="VALUE"/> ...
// so that the tunnel can set the free stream and the held gait of a model it
// was given as a file. Plain text surgery on that one instance: the rest of
// the file is kept byte for byte. Comments, processing instructions and
// CDATA sections are skipped; attribute values may use the five predefined
// XML entities.
#pragma once

#include <map>
#include <string>

namespace finwing::tunnel {

// The configuration of the instance `instance` of plugin `plugin` (e.g.
// "finwing.medium") declared in <extension>: key -> value (a <config>
// without a value maps to ""). An empty `instance` means the plugin's only
// instance, whatever its name. Throws ConfigError naming `label` when there
// is no such instance (or more than one).
std::map<std::string, std::string> InstanceConfig(const std::string& xml,
                                                  const std::string& plugin,
                                                  const std::string& instance,
                                                  const std::string& label);

// `xml` with the <config> elements of that instance replaced by one per
// entry of `config`, in the map's order, indented like the old ones.
std::string WithInstanceConfig(const std::string& xml,
                               const std::string& plugin,
                               const std::string& instance,
                               const std::map<std::string, std::string>& config,
                               const std::string& label);

}  // namespace finwing::tunnel
