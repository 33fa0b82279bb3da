// CLI11 validators that refuse a bad option value as finwing refuses any bad
// input: a ConfigError (exit code 1) whose message names the option and the
// valid range. They check the value CLI11 itself assigns (an empty text is
// 0); a text it cannot convert (e.g. "1e3" for a whole number) is left to
// its own conversion error. The validators add nothing to --help.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace finwing::output {

// A number that must satisfy `ok`; else ConfigError(message(value)).
CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           std::function<std::string(double)> message);
// The same with a fixed message.
CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           const std::string& message);
// A whole number (an int option) that must satisfy `ok`; else
// ConfigError(message(value)).
CLI::Validator IntegerCheck(std::function<bool(int)> ok,
                            std::function<std::string(int)> message);
CLI::Validator IntegerCheck(std::function<bool(int)> ok,
                            const std::string& message);
// "OPTION: expected a whole number in [lo, hi], got N" outside [lo, hi].
CLI::Validator WholeNumberInRange(const std::string& option, int lo, int hi);
// --threads N of the commands that run simulations in parallel: N >= 0
// (0: one per core).
CLI::Validator ThreadsCheck();
// A text value that must satisfy `ok`; else ConfigError(message(value)).
CLI::Validator TextCheck(
    std::function<bool(const std::string&)> ok,
    std::function<std::string(const std::string&)> message);

// A comma-separated list option of names that `parse` knows; given, it
// replaces `values`. An unknown name is refused with "<expected>, got
// '<name>'".
template <class T>
CLI::Option* AddNameList(CLI::App* cmd, const std::string& flag,
                         std::vector<T>* values,
                         std::optional<T> (*parse)(const std::string&),
                         const std::string& expected, const std::string& help) {
  auto replace = [values, parse](const std::vector<std::string>& names) {
    values->clear();
    for (const auto& name : names) values->push_back(*parse(name));
  };
  return cmd->add_option_function<std::vector<std::string>>(flag, replace, help)
      ->delimiter(',')
      ->check(TextCheck(
          [parse](const std::string& name) { return parse(name).has_value(); },
          [expected](const std::string& name) {
            return expected + ", got '" + name + "'";
          }));
}

}  // namespace finwing::output
