#include "runner/output/validators.h"

#include "plugins/config/config.h"

namespace finwing::output {
namespace {

// The value CLI11 assigns to a T option from `text` (an empty text is 0);
// false when it cannot convert it, which CLI11 then reports itself.
template <typename T>
bool Assigned(const std::string& text, T& value) {
  return CLI::detail::lexical_assign<T, T>(text, value);
}

template <typename T>
CLI::Validator ValueCheck(std::function<bool(T)> ok,
                          std::function<std::string(T)> message) {
  return CLI::Validator(
      [ok = std::move(ok), message = std::move(message)](std::string& text) {
        T value{};
        if (Assigned(text, value) && !ok(value)) {
          throw ConfigError(message(value));
        }
        return std::string();
      },
      "");
}

}  // namespace

CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           std::function<std::string(double)> message) {
  return ValueCheck<double>(std::move(ok), std::move(message));
}

CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           const std::string& message) {
  return NumberCheck(std::move(ok), [message](double) { return message; });
}

CLI::Validator IntegerCheck(std::function<bool(int)> ok,
                            std::function<std::string(int)> message) {
  return ValueCheck<int>(std::move(ok), std::move(message));
}

CLI::Validator IntegerCheck(std::function<bool(int)> ok,
                            const std::string& message) {
  return IntegerCheck(std::move(ok), [message](int) { return message; });
}

CLI::Validator WholeNumberInRange(const std::string& option, int lo, int hi) {
  return IntegerCheck([lo, hi](int v) { return v >= lo && v <= hi; },
                      [option, lo, hi](int v) {
                        return option + ": expected a whole number in [" +
                               std::to_string(lo) + ", " + std::to_string(hi) +
                               "], got " + std::to_string(v);
                      });
}

CLI::Validator ThreadsCheck() {
  return IntegerCheck(
      [](int v) { return v >= 0; },
      [](int v) {
        return "--threads: expected a whole number >= 1 (0: all cores), got " +
               std::to_string(v);
      });
}

CLI::Validator TextCheck(
    std::function<bool(const std::string&)> ok,
    std::function<std::string(const std::string&)> message) {
  return CLI::Validator(
      [ok = std::move(ok), message = std::move(message)](std::string& text) {
        if (!ok(text)) throw ConfigError(message(text));
        return std::string();
      },
      "");
}

}  // namespace finwing::output
