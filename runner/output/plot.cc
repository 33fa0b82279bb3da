#include "runner/output/plot.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "runner/output/paths.h"

namespace finwing::output {
namespace fs = std::filesystem;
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

std::string PlotsDir() {
  const fs::path models(ModelsDir());
  for (const fs::path& candidate :
       {models.parent_path() / "scripts/plots", models.parent_path() / "plots",
        fs::path(FINWING_SOURCE_DIR) / "scripts/plots"}) {
    std::error_code ec;
    if (fs::is_directory(candidate, ec)) return candidate.string();
  }
  return (fs::path(FINWING_SOURCE_DIR) / "scripts/plots").string();
}

}  // namespace

void RunPlot(const std::string& script, const std::vector<std::string>& args) {
  const char* env = std::getenv("FINWING_PYTHON");
  std::string command = Quote(env ? env : FINWING_PYTHON) + " " +
                        Quote(PlotsDir() + "/" + script);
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
