// Runs the finwing program (FINWING_BIN) with arguments and collects its exit
// status and output (stdout and stderr), for the command-line tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace finwing::testing {

struct ProcessResult {
  int status;
  std::string output;
};

inline ProcessResult RunFinwing(const std::string& args) {
  const std::string command = std::string(FINWING_BIN) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"),
                                             pclose);
  std::string out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe.get())) > 0) {
    out.append(buf.data(), n);
  }
  const int status = pclose(pipe.release());
  return {WEXITSTATUS(status), out};
}

}  // namespace finwing::testing
