// Swept axes of an experiment: the text forms a user writes for the values
// of one swept key, parsed strictly (these parsers take user input and are
// fuzzed by tests/sweep_axis_test.cc):
//   "start:stop:count"       count values, evenly spaced, both ends included
//   "log:start:stop:count"   count values, evenly spaced in log (start, stop >
//   0) "a, b, c"                a list (also a TOML array of numbers) "7.5" a
//   single value
// Each number may carry a unit that is converted to the key's unit, e.g.
// "5deg:55deg:100", "0.5rad", "6.283rad/s",
// "15cm". A key's unit follows from its name (omega_hz: Hz, *_deg: deg,
// lengths: m, masses: kg, otherwise dimensionless and no unit accepted).
#pragma once

#include <string>
#include <vector>

namespace finwing::sweep {

struct Axis {
  std::string name;            // a gait key or a morphology key
  std::vector<double> values;  // in the key's unit, in grid order
  std::string spec;            // the text the values came from
};

// The unit a key is in ("Hz", "deg", "rad/s", "m", "kg", "kg m^2", "" ...).
std::string KeyUnit(const std::string& key);

// One number with an optional unit suffix, converted to `unit`. `where`
// names the file and key in messages. Throws ConfigError.
double ParseQuantity(const std::string& text, const std::string& unit,
                     const std::string& where);

// The values of an axis from its text form (see above). Throws ConfigError
// naming `where` and the expected form: empty text, count of zero, a count
// that is not a whole number, start == stop with count > 1, log spacing
// with a bound <= 0, non-finite numbers, units that do not fit the key,
// repeated values and more than kMaxAxisValues values are errors.
Axis ParseAxis(const std::string& name, const std::string& text,
               const std::string& where);
// The values of an axis given as a list of numbers (a TOML array).
Axis AxisFromList(const std::string& name, const std::vector<double>& values,
                  const std::string& where);

inline constexpr long kMaxAxisValues = 1000000;

}  // namespace finwing::sweep
