// MJCF pieces every finwing model writer shares: the comment above
// <extension> that tells other MuJoCo programs to load finwing's plugin
// library, the <extension> section that declares the instances of finwing's
// engine plugins with their <config> keys, plugin actuators, and comment
// text that XML accepts.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace finwing::mjcf {

// finwing's engine plugins, in the order the instances appear in a model.
inline constexpr const char* kMedium = "finwing.medium";
inline constexpr const char* kFoil = "finwing.foil";
inline constexpr const char* kDownwash = "finwing.downwash";
inline constexpr const char* kAddedMass = "finwing.added_mass";
inline constexpr const char* kFoilSensor = "finwing.foil_sensor";
inline constexpr const char* kDamper = "finwing.damper";
inline constexpr const char* kBalance = "finwing.balance";
inline constexpr const char* kGaitServo = "finwing.gait_servo";
inline constexpr const char* kVibration = "finwing.vibration";

// The configuration of one instance: key, value; written in this order.
using ConfigPairs = std::vector<std::pair<std::string, std::string>>;

struct PluginInstance {
  std::string plugin;  // e.g. kFoil
  std::string name;    // the instance name, e.g. "fin1"
  ConfigPairs config;
};

// The comment every model carries just above <extension>, each line
// starting with `indent` (continuation lines aligned after "<!-- ").
std::string PluginLibraryComment(const std::string& indent = "  ");

// That comment and the <extension> element with one <plugin> per plugin
// class, in the order of the k* constants above (other plugins after them,
// in the order they first appear); within a plugin the instances keep their
// order. Empty when there are no instances.
std::string Extension(const std::vector<PluginInstance>& instances,
                      const std::string& indent = "  ");

// One finwing.foil_sensor instance per foil, "FOIL_forces" naming "FOIL".
std::vector<PluginInstance> FoilSensors(const std::vector<std::string>& foils);
// Their sensors, one line each: <plugin name="FOIL_forces"
// plugin="finwing.foil_sensor" instance="FOIL_forces"/>.
std::string FoilSensorLines(const std::vector<std::string>& foils,
                            const std::string& indent);

// A plugin actuator on a joint:
//   <plugin name="NAME" joint="JOINT" plugin="PLUGIN" instance="INSTANCE"/>
// with gear="GEAR" only when it is not 1.
std::string PluginActuator(const std::string& name, const std::string& joint,
                           const std::string& plugin,
                           const std::string& instance, double gear = 1);

// "k=v k2=v2" (whitespace separated) as pairs in their order. A token without
// '=' throws ConfigError "LABEL: 'TOKEN' is not of the form key=value".
ConfigPairs ParseConfig(const std::string& data, const std::string& label);

// `text` made safe inside <!-- ... -->: an option's "--" becomes ", "
// ("finwing model fish --preset text" -> "finwing model fish, preset
// text"), any other "--" a single '-', and it never ends in '-'.
std::string CommentText(const std::string& text);

// `value` with &, <, > and " escaped, for an attribute value in quotes.
std::string AttributeText(const std::string& value);

}  // namespace finwing::mjcf
