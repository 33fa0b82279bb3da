// Strict key=value configuration of a plugin instance, read from its MJCF
// <instance><config key="..." value="..."/> elements (or from "key=value"
// text given on the command line).
// Every key is read once through a typed accessor that states its unit and
// range; Finish() rejects keys nobody read. Errors name the file, the text
// element and the key.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace finwing {

// A user-facing error in a model or its configuration: the message names the
// file, the element and the key, with the valid range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A closed/open interval for numeric keys.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Range Positive() { return {0.0, kInf, true, false}; }
  static Range NonNegative() { return {0.0, kInf, false, false}; }
  static Range Any() { return {-kInf, kInf, false, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool Contains(double v) const;
  std::string ToString() const;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

// Parses a finite number (or "inf" where allow_inf); nullopt otherwise.
std::optional<double> ParseNumber(const std::string& text, bool allow_inf);
// Splits "a,b,c" into {"a","b","c"}; an empty string gives {}.
std::vector<std::string> SplitList(const std::string& text, char sep = ',');

class Config {
 public:
  // `where` locates the configuration for messages, e.g.
  // "models/tuna.xml: finwing.foil instance 'fin1'".
  Config(std::string where, const std::string& data);
  Config(std::string where, std::map<std::string, std::string> values);

  const std::string& where() const { return where_; }
  bool Has(const std::string& key) const;

  // Numeric keys. `unit` is printed in messages and in Describe output.
  double Number(const std::string& key, double fallback, const Range& range,
                const std::string& unit, bool allow_inf = false);
  double RequiredNumber(const std::string& key, const Range& range,
                        const std::string& unit, bool allow_inf = false);
  // A whole number in [lo, hi]; "3", "3.0" and "3e0" are the same.
  long WholeNumber(const std::string& key, long fallback, long lo, long hi);
  // A comma list of numbers; a single value is repeated `count` times when
  // count > 0; count == 0 accepts any length.
  std::vector<double> NumberList(const std::string& key,
                                 const std::vector<double>& fallback,
                                 size_t count, const Range& range,
                                 const std::string& unit,
                                 bool allow_inf = false);
  std::string String(const std::string& key, const std::string& fallback);
  std::string RequiredString(const std::string& key);
  std::vector<std::string> RequiredList(const std::string& key);
  // One of `choices`; `fallback` must be one of them.
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  bool Bool(const std::string& key, bool fallback);

  // The raw values of the given keys that are present (for merging with
  // overrides, e.g. a gait from the model and one from the command line).
  std::map<std::string, std::string> Values(
      const std::vector<std::string>& keys) const;

  // Throws if any key was not read by an accessor.
  void Finish(const std::vector<std::string>& known) const;

  // "WHERE: key 'K'" prefix for messages raised by callers.
  std::string KeyMessage(const std::string& key, const std::string& what) const;

 private:
  const std::string& Raw(const std::string& key);
  std::string where_;
  std::map<std::string, std::string> values_;
  std::set<std::string> read_;
};

// Parses "key=value" tokens (each token holds one pair) of a command-line
// option; `origin` names the option in messages. Throws ConfigError.
std::map<std::string, std::string> ParsePairs(
    const std::vector<std::string>& tokens, const std::string& origin);

}  // namespace finwing
