#include "runner/output/validators.h"

#include <climits>
#include <cmath>
#include <cstdlib>

#include "plugins/config/config.h"

namespace finwing::output {

CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           std::function<std::string(double)> message) {
  return CLI::Validator(
      [ok = std::move(ok), message = std::move(message)](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return std::string();
        if (!ok(v)) throw ConfigError(message(v));
        return std::string();
      },
      "");
}

CLI::Validator NumberCheck(std::function<bool(double)> ok,
                           const std::string& message) {
  return NumberCheck(std::move(ok), [message](double) { return message; });
}

CLI::Validator IntegerCheck(std::function<bool(int)> ok,
                            std::function<std::string(int)> message) {
  const auto holds_int = [](double v) {
    return v == std::floor(v) && v >= INT_MIN && v <= INT_MAX;
  };
  return NumberCheck(
      [ok = std::move(ok), holds_int](double v) {
        return !holds_int(v) || ok(static_cast<int>(v));
      },
      [message = std::move(message)](double v) {
        return message(static_cast<int>(v));
      });
}

CLI::Validator IntegerCheck(std::function<bool(int)> ok,
                            const std::string& message) {
  return IntegerCheck(std::move(ok), [message](int) { return message; });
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
