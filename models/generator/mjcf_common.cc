#include "models/generator/mjcf_common.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::mjcf {
namespace {

constexpr const char* kOrder[] = {kMedium,    kFoil,       kDownwash,
                                  kAddedMass, kFoilSensor, kDamper,
                                  kBalance,   kGaitServo,  kVibration};

size_t Rank(const std::string& plugin) {
  const auto* end = std::end(kOrder);
  return static_cast<size_t>(std::find(std::begin(kOrder), end, plugin) -
                             std::begin(kOrder));
}

}  // namespace

std::string PluginLibraryComment(const std::string& indent) {
  const std::string more = indent + "     ";
  return indent +
         "<!-- This model uses finwing's engine plugins (finwing.*), which "
         "live in\n" +
         more +
         "finwing's plugin library libfinwing.so. The finwing program loads "
         "it\n" +
         more +
         "itself; any other MuJoCo program must load it first: in C with\n" +
         more +
         "mj_loadPluginLibrary, in Python with mujoco.mj_loadPluginLibrary. "
         "The\n" +
         more + "finwing option plugin-library prints its absolute path. -->\n";
}

std::string Extension(const std::vector<PluginInstance>& instances,
                      const std::string& indent) {
  if (instances.empty()) return "";
  // The plugins in finwing's order, then the others as they first appear.
  std::vector<std::string> plugins;
  for (const auto& i : instances) {
    if (std::find(plugins.begin(), plugins.end(), i.plugin) == plugins.end()) {
      plugins.push_back(i.plugin);
    }
  }
  std::stable_sort(plugins.begin(), plugins.end(),
                   [](const std::string& a, const std::string& b) {
                     return Rank(a) < Rank(b);
                   });
  const std::string i1 = indent + "  ", i2 = i1 + "  ", i3 = i2 + "  ";
  std::ostringstream os;
  os << PluginLibraryComment(indent) << indent << "<extension>\n";
  for (const auto& plugin : plugins) {
    os << i1 << "<plugin plugin=\"" << AttributeText(plugin) << "\">\n";
    for (const auto& instance : instances) {
      if (instance.plugin != plugin) continue;
      os << i2 << "<instance name=\"" << AttributeText(instance.name)
         << "\">\n";
      for (const auto& [key, value] : instance.config) {
        os << i3 << "<config key=\"" << AttributeText(key) << "\" value=\""
           << AttributeText(value) << "\"/>\n";
      }
      os << i2 << "</instance>\n";
    }
    os << i1 << "</plugin>\n";
  }
  os << indent << "</extension>\n";
  return os.str();
}

std::vector<PluginInstance> FoilSensors(const std::vector<std::string>& foils) {
  std::vector<PluginInstance> out;
  for (const auto& foil : foils) {
    out.push_back({kFoilSensor, foil + "_forces", {{"foil", foil}}});
  }
  return out;
}

std::string FoilSensorLines(const std::vector<std::string>& foils,
                            const std::string& indent) {
  std::string out;
  for (const auto& foil : foils) {
    const std::string name = AttributeText(foil + "_forces");
    out += indent + "<plugin name=\"" + name + "\" plugin=\"" + kFoilSensor +
           "\" instance=\"" + name + "\"/>\n";
  }
  return out;
}

std::string PluginActuator(const std::string& name, const std::string& joint,
                           const std::string& plugin,
                           const std::string& instance, double gear) {
  std::string out = "<plugin name=\"" + AttributeText(name) + "\" joint=\"" +
                    AttributeText(joint) + "\"";
  if (gear != 1) out += " gear=\"" + FormatNumber(gear) + "\"";
  return out + " plugin=\"" + AttributeText(plugin) + "\" instance=\"" +
         AttributeText(instance) + "\"/>";
}

ConfigPairs ParseConfig(const std::string& data, const std::string& label) {
  ConfigPairs out;
  std::istringstream in(data);
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos) {
      throw ConfigError(label + ": '" + token +
                        "' is not of the form key=value");
    }
    out.emplace_back(token.substr(0, eq), token.substr(eq + 1));
  }
  return out;
}

std::string CommentText(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 3, " --") == 0) {
      out += ",";
      out += ' ';
      i += 2;
      while (i + 1 < text.size() && text[i + 1] == '-') ++i;
      continue;
    }
    if (text[i] == '-' && !out.empty() && out.back() == '-') continue;
    out += text[i];
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

std::string AttributeText(const std::string& value) {
  std::string out;
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace finwing::mjcf
