// The program's options of a request's keys (plugins/config/request_keys.h):
// each key becomes its option (--settle-periods for settle_periods; a
// positional argument or a flag where declared so; --no-meshes for a flag
// meshes that is on by default), with the key's help,
// range and default in --help. The option's text is collected as it was
// typed and read by the request's own keys, so that the program refuses
// exactly what Python refuses, with the same words.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugins/config/request_keys.h"

namespace finwing::output {

// The texts of the options given, by key.
using KeyTexts = std::map<std::string, std::string>;

// Adds an option per key to `cmd`; the texts given land in `texts`.
void AddKeyOptions(CLI::App* cmd, const std::vector<KeyDecl>& keys,
                   const std::shared_ptr<KeyTexts>& texts);

}  // namespace finwing::output
