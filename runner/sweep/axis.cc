#include "runner/sweep/axis.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "plugins/config/config.h"

namespace finwing::sweep {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// Units accepted for a key's unit, with the factor to it.
const std::map<std::string, double>& Conversions(const std::string& unit) {
  static const std::map<std::string, std::map<std::string, double>> table = {
      {"Hz", {{"Hz", 1.0}, {"rad/s", 0.5 / std::numbers::pi}}},
      {"rad/s", {{"rad/s", 1.0}, {"Hz", 2 * std::numbers::pi}}},
      {"deg", {{"deg", 1.0}, {"rad", 180 / std::numbers::pi}}},
      {"m", {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}}},
      {"kg", {{"kg", 1.0}, {"g", 0.001}}},
      {"kg m^2", {{"kg m^2", 1.0}, {"kg cm^2", 1e-4}}},
      {"", {{"%", 0.01}}},
  };
  static const std::map<std::string, double> none;
  const auto it = table.find(unit);
  return it == table.end() ? none : it->second;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

long ParseCount(const std::string& text, const std::string& where,
                const std::string& form) {
  const std::string t = Trim(text);
  long count = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), count);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) {
    throw ConfigError(where + ": the count in " + Quote(form) +
                      " must be a whole number in [1, " +
                      std::to_string(kMaxAxisValues) + "], got " + Quote(t));
  }
  if (count < 1 || count > kMaxAxisValues) {
    throw ConfigError(where + ": the count in " + Quote(form) +
                      " must be in [1, " + std::to_string(kMaxAxisValues) +
                      "], got " + std::to_string(count));
  }
  return count;
}

void CheckDistinct(const std::vector<double>& values,
                   const std::string& where) {
  std::set<double> seen;
  for (double v : values) {
    if (!seen.insert(v).second) {
      std::ostringstream os;
      os << where << ": the value " << v
         << " appears twice; grid values must be distinct";
      throw ConfigError(os.str());
    }
  }
}

}  // namespace

std::string KeyUnit(const std::string& key) {
  const std::string k = key.substr(0, key.find('['));
  if (k == "omega_hz" || k == "freq_hz") return "Hz";
  if (k == "omega_rad_s") return "rad/s";
  if (EndsWith(k, "_deg")) return "deg";
  if (k == "l0") return "m";
  if (StartsWith(k, "mass_")) return "kg";
  if (StartsWith(k, "inertia_")) return "kg m^2";
  if (k == "density") return "kg/m^3";
  if (k == "viscosity") return "m^2/s";
  if (k == "cd_linear") return "m/s";
  if (k == "span" || k == "vortex_span") return "m";
  if (StartsWith(k, "bd_")) return "N m s/rad";
  return "";
}

double ParseQuantity(const std::string& text, const std::string& unit,
                     const std::string& where) {
  const std::string t = Trim(text);
  double value = 0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  const std::string expected =
      "a finite number" +
      (unit.empty() ? std::string(" (dimensionless)") : " in " + unit);
  if (t.empty() || ec != std::errc() || !std::isfinite(value)) {
    throw ConfigError(where + ": expected " + expected + ", got " + Quote(t));
  }
  const std::string suffix = Trim(std::string(ptr, end));
  if (suffix.empty()) return value;
  if (suffix == unit) return value;
  const auto& conv = Conversions(unit);
  const auto it = conv.find(suffix);
  if (it == conv.end()) {
    std::string accepted = unit.empty() ? "none or %" : unit;
    for (const auto& [u, f] : conv) {
      if (u != unit && !(unit.empty() && u == "%")) accepted += ", " + u;
    }
    throw ConfigError(where + ": unit " + Quote(suffix) + " in " + Quote(t) +
                      " does not fit this key (accepted: " + accepted + ")");
  }
  const double converted = value * it->second;
  if (!std::isfinite(converted)) {
    throw ConfigError(where + ": " + Quote(t) + " overflows");
  }
  return converted;
}

Axis ParseAxis(const std::string& name, const std::string& text,
               const std::string& where) {
  const std::string unit = KeyUnit(name);
  const std::string t = Trim(text);
  Axis axis{name, {}, t};
  const std::string forms =
      "'start:stop:count', 'log:start:stop:count', a list 'a, b, c' or one "
      "value";
  if (t.empty()) {
    throw ConfigError(where + ": empty axis; expected " + forms);
  }
  if (t.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(t);
    std::string part;
    while (std::getline(ss, part, ':')) parts.push_back(part);
    if (!t.empty() && t.back() == ':') parts.push_back("");
    const bool log = !parts.empty() && Trim(parts[0]) == "log";
    if (log) parts.erase(parts.begin());
    if (parts.size() != 3) {
      throw ConfigError(where + ": " + Quote(t) + " is not a range; expected " +
                        forms);
    }
    const double start = ParseQuantity(parts[0], unit, where + " (start)");
    const double stop = ParseQuantity(parts[1], unit, where + " (stop)");
    const long count = ParseCount(parts[2], where, t);
    if (count == 1 && start != stop) {
      throw ConfigError(where + ": " + Quote(t) +
                        " has count 1 but start != stop; give one value");
    }
    if (count > 1 && start == stop) {
      throw ConfigError(where + ": " + Quote(t) +
                        " is an empty range (start == stop) with count " +
                        std::to_string(count));
    }
    if (log && !(start > 0 && stop > 0)) {
      throw ConfigError(where + ": log spacing in " + Quote(t) +
                        " needs start > 0 and stop > 0");
    }
    axis.values.resize(count);
    for (long i = 0; i < count; ++i) {
      const double s = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
      // Ends exact; inner values as linspace / logspace.
      double v = log ? std::exp(std::log(start) +
                                s * (std::log(stop) - std::log(start)))
                     : start + s * (stop - start);
      if (i == 0) v = start;
      if (i == count - 1) v = stop;
      axis.values[i] = v;
    }
    CheckDistinct(axis.values, where);
    return axis;
  }
  std::stringstream ss(t);
  std::string item;
  int index = 0;
  while (std::getline(ss, item, ',')) {
    if (Trim(item).empty()) {
      throw ConfigError(where + ": empty entry " + std::to_string(index + 1) +
                        " in the list " + Quote(t));
    }
    axis.values.push_back(ParseQuantity(
        item, unit, where + " (entry " + std::to_string(++index) + ")"));
    if (static_cast<long>(axis.values.size()) > kMaxAxisValues) {
      throw ConfigError(where + ": more than " +
                        std::to_string(kMaxAxisValues) + " values");
    }
  }
  if (t.back() == ',') {
    throw ConfigError(where + ": the list " + Quote(t) + " ends with a comma");
  }
  CheckDistinct(axis.values, where);
  return axis;
}

Axis AxisFromList(const std::string& name, const std::vector<double>& values,
                  const std::string& where) {
  if (values.empty()) {
    throw ConfigError(where + ": empty list; an axis needs at least one value");
  }
  if (static_cast<long>(values.size()) > kMaxAxisValues) {
    throw ConfigError(where + ": more than " + std::to_string(kMaxAxisValues) +
                      " values");
  }
  std::ostringstream spec;
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw ConfigError(where + ": entry " + std::to_string(i + 1) +
                        " is not a finite number");
    }
    spec << (i ? ", " : "") << values[i];
  }
  CheckDistinct(values, where);
  return Axis{name, values, spec.str()};
}

}  // namespace finwing::sweep
