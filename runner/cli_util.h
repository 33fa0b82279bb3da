// Small helpers shared by the subcommands.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"

namespace finwing::cli {

// Parses "key=value" tokens (each token may hold one pair); `origin` names
// the option in messages. Throws ConfigError.
std::map<std::string, std::string> ParsePairs(
    const std::vector<std::string>& tokens, const std::string& origin);

// "rk4" | "euler" -> Integrator; throws ConfigError.
Integrator ParseIntegrator(const std::string& name);

}  // namespace finwing::cli
