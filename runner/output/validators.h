// CLI11 validators that refuse a bad option value as finwing refuses any bad
// input: a ConfigError (exit code 1) whose message names the option and the
// valid range. A value that is not a number at all is left to CLI11's own
// conversion error. The validators add nothing to --help.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace finwing::output {

// A number that must satisfy `ok`; else ConfigError(message(value)).
CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           std::function<std::string(double)> message);
// The same with a fixed message.
CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           const std::string& message);
// A text value that must satisfy `ok`; else ConfigError(message(value)).
CLI::Validator TextCheck(
    std::function<bool(const std::string&)> ok,
    std::function<std::string(const std::string&)> message);

}  // namespace finwing::output
