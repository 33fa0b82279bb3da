#include "plugins/config/config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace finwing {

bool Range::Contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::ToString() const {
  std::ostringstream os;
  os << (lo_open || std::isinf(lo) ? "(" : "[") << lo << ", " << hi
     << (hi_open || std::isinf(hi) ? ")" : "]");
  return os.str();
}

std::optional<double> ParseNumber(const std::string& text, bool allow_inf) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end != begin + text.size() || errno == ERANGE) return std::nullopt;
  if (std::isnan(v)) return std::nullopt;
  if (std::isinf(v) && !allow_inf) return std::nullopt;
  return v;
}

std::vector<std::string> SplitList(const std::string& text, char sep) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::string item;
  std::istringstream is(text);
  while (std::getline(is, item, sep)) out.push_back(item);
  if (text.back() == sep) out.emplace_back();
  return out;
}

Config::Config(std::string where, const std::string& data)
    : where_(std::move(where)) {
  std::istringstream is(data);
  std::string token;
  while (is >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError(where_ + ": '" + token +
                        "' is not of the form key=value");
    }
    const std::string key = token.substr(0, eq);
    if (values_.contains(key)) {
      throw ConfigError(where_ + ": key '" + key + "' is given twice");
    }
    values_[key] = token.substr(eq + 1);
  }
}

Config::Config(std::string where, std::map<std::string, std::string> values)
    : where_(std::move(where)), values_(std::move(values)) {}

bool Config::Has(const std::string& key) const { return values_.contains(key); }

std::map<std::string, std::string> Config::Values(
    const std::vector<std::string>& keys) const {
  std::map<std::string, std::string> out;
  for (const auto& k : keys) {
    auto it = values_.find(k);
    if (it != values_.end()) out[k] = it->second;
  }
  return out;
}

std::string Config::KeyMessage(const std::string& key,
                               const std::string& what) const {
  return where_ + ": key '" + key + "': " + what;
}

const std::string& Config::Raw(const std::string& key) {
  read_.insert(key);
  return values_.at(key);
}

double Config::Number(const std::string& key, double fallback,
                      const Range& range, const std::string& unit,
                      bool allow_inf) {
  if (!Has(key)) return fallback;
  const std::string& raw = Raw(key);
  const auto v = ParseNumber(raw, allow_inf);
  const std::string expect = "expected a number in " + range.ToString() +
                             (unit.empty() ? "" : " " + unit);
  if (!v) throw ConfigError(KeyMessage(key, expect + ", got '" + raw + "'"));
  if (!range.Contains(*v)) {
    throw ConfigError(KeyMessage(key, expect + ", got " + raw));
  }
  return *v;
}

double Config::RequiredNumber(const std::string& key, const Range& range,
                              const std::string& unit, bool allow_inf) {
  if (!Has(key)) {
    throw ConfigError(KeyMessage(
        key, "missing; expected a number in " + range.ToString() + " " + unit));
  }
  return Number(key, 0.0, range, unit, allow_inf);
}

long Config::WholeNumber(const std::string& key, long fallback, long lo,
                         long hi) {
  if (!Has(key)) return fallback;
  const std::string& raw = Raw(key);
  const auto v = ParseNumber(raw, false);
  const std::string expect = "expected a whole number in [" +
                             std::to_string(lo) + ", " + std::to_string(hi) +
                             "], got ";
  if (!v || *v != std::floor(*v)) {
    throw ConfigError(KeyMessage(key, expect + "'" + raw + "'"));
  }
  if (*v < static_cast<double>(lo) || *v > static_cast<double>(hi)) {
    throw ConfigError(KeyMessage(key, expect + raw));
  }
  return static_cast<long>(*v);
}

std::vector<double> Config::NumberList(const std::string& key,
                                       const std::vector<double>& fallback,
                                       size_t count, const Range& range,
                                       const std::string& unit,
                                       bool allow_inf) {
  if (!Has(key)) return fallback;
  const std::string& raw = Raw(key);
  const auto items = SplitList(raw);
  std::vector<double> out;
  const std::string expect = "expected numbers in " + range.ToString() +
                             (unit.empty() ? "" : " " + unit);
  for (const auto& item : items) {
    const auto v = ParseNumber(item, allow_inf);
    if (!v || !range.Contains(*v)) {
      throw ConfigError(KeyMessage(key, expect + ", got '" + item + "'"));
    }
    out.push_back(*v);
  }
  if (out.empty()) throw ConfigError(KeyMessage(key, expect + ", got none"));
  if (count > 0 && out.size() == 1) out.assign(count, out[0]);
  if (count > 0 && out.size() != count) {
    throw ConfigError(KeyMessage(key, "expected 1 or " + std::to_string(count) +
                                          " values, got " +
                                          std::to_string(out.size())));
  }
  return out;
}

std::string Config::String(const std::string& key,
                           const std::string& fallback) {
  if (!Has(key)) return fallback;
  return Raw(key);
}

std::string Config::RequiredString(const std::string& key) {
  if (!Has(key) || values_.at(key).empty()) {
    throw ConfigError(KeyMessage(key, "missing; expected a name"));
  }
  return Raw(key);
}

std::vector<std::string> Config::RequiredList(const std::string& key) {
  auto items = SplitList(RequiredString(key));
  for (const auto& item : items) {
    if (item.empty()) {
      throw ConfigError(KeyMessage(key, "empty name in the list"));
    }
  }
  return items;
}

std::string Config::Choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& choices) {
  if (!Has(key)) return fallback;
  const std::string& raw = Raw(key);
  for (const auto& c : choices) {
    if (raw == c) return raw;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw ConfigError(
      KeyMessage(key, "expected one of {" + list + "}, got '" + raw + "'"));
}

bool Config::Bool(const std::string& key, bool fallback) {
  const std::string v =
      Choice(key, fallback ? "true" : "false", {"true", "false", "1", "0"});
  return v == "true" || v == "1";
}

void Config::Finish(const std::vector<std::string>& known) const {
  for (const auto& [key, value] : values_) {
    if (read_.contains(key)) continue;
    bool is_known = false;
    std::string list;
    for (const auto& k : known) {
      list += (list.empty() ? "" : ", ") + k;
      is_known = is_known || k == key;
    }
    if (is_known) {
      throw ConfigError(KeyMessage(key, "does not apply with these settings"));
    }
    throw ConfigError(
        KeyMessage(key, "unknown key (known keys: " + list + ")"));
  }
}

std::map<std::string, std::string> ParsePairs(
    const std::vector<std::string>& tokens, const std::string& origin) {
  std::map<std::string, std::string> out;
  for (const auto& token : tokens) {
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == token.size()) {
      throw ConfigError(origin + ": '" + token +
                        "' is not of the form key=value");
    }
    const std::string key = token.substr(0, eq);
    if (out.count(key)) {
      throw ConfigError(origin + ": key '" + key + "' is given twice");
    }
    out[key] = token.substr(eq + 1);
  }
  return out;
}

}  // namespace finwing
