#include "runner/cli_util.h"

namespace finwing::cli {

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

Integrator ParseIntegrator(const std::string& name) {
  if (name == "rk4" || name == "RK4") return Integrator::kRK4;
  if (name == "euler" || name == "Euler") return Integrator::kEuler;
  throw ConfigError("--integrator: expected rk4 or euler, got '" + name + "'");
}

}  // namespace finwing::cli
