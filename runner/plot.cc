#include "runner/plot.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace finwing::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kPython = "/usr/bin/python3";

std::string ScriptPath(const std::string& script) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (const fs::path& dir :
       {exe.parent_path() / "../../runner/plots",
        exe.parent_path() / "../share/finwing/plots",
        fs::path(FINWING_SOURCE_DIR) / "runner/plots"}) {
    if (fs::is_regular_file(dir / script, ec)) {
      return fs::weakly_canonical(dir / script, ec).string();
    }
  }
  return "";
}

// Single-quoted for /bin/sh.
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool RunPlot(const std::string& script, const std::vector<std::string>& args) {
  const std::string path = ScriptPath(script);
  if (path.empty()) {
    std::cerr << "finwing: warning: plotting script " << script
              << " not found; the figure is not drawn (the data is written)\n";
    return false;
  }
  std::string command = std::string(kPython) + " " + Quote(path);
  for (const auto& a : args) command += " " + Quote(a);
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::cerr << "finwing: warning: " << script << " failed (" << kPython
              << " with matplotlib is needed: apt-get install "
                 "python3-matplotlib); the data is written\n";
    return false;
  }
  return true;
}

}  // namespace finwing::cli
