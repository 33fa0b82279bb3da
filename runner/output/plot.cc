#include "runner/output/plot.h"

#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>

#include "runner/output/paths.h"

namespace finwing::output {
namespace {

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

void RunPlot(const std::string& script, const std::vector<std::string>& args) {
  std::string command =
      Quote(PythonProgram()) + " " + Quote(PlotScript(script));
  for (const auto& a : args) command += " " + Quote(a);
  const int status = std::system(command.c_str());
  if (status != 0) {
    throw std::runtime_error("plot " + script + " failed (exit status " +
                             std::to_string(WEXITSTATUS(status)) +
                             "); are the Python packages of .venv/ installed "
                             "(scripts/install-deps.sh)?");
  }
}

}  // namespace finwing::output
