// Provenance of every machine-readable output: program version, MuJoCo
// version, model hash, command line, time.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace finwing::output {

std::string Sha256Hex(const std::string& bytes);
// The command line of this process, set once by main().
void SetCommandLine(int argc, char** argv);
const std::string& CommandLine();
// {"finwing": version, "git": revision, "mujoco": version, "command": ...,
//  "time_utc": ...}
nlohmann::json Provenance();

}  // namespace finwing::output
