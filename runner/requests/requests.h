// Every request's keys by name: the settings of each command of the
// `finwing` program that reads them from its declaration, for `finwing
// keys`, finwing.request_keys and the docs' key tables.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plugins/config/request_keys.h"

namespace finwing::requests {

struct Request {
  std::string name;  // the command: "tunnel", "run", ...
  const std::vector<KeyDecl>* keys;
};

// The requests, in the order of docs/cli.md.
const std::vector<Request>& AllRequests();
// The keys of a request; throws ConfigError naming the known requests.
const std::vector<KeyDecl>& RequestKeysOf(const std::string& name);
// The keys as JSON: name, option, kind, unit, range, choices, default, help.
nlohmann::json KeysJson(const std::vector<KeyDecl>& keys);

}  // namespace finwing::requests
