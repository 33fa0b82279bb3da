#include "runner/output/paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace finwing::output {
namespace fs = std::filesystem;

std::string DataDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir =
      (ec ? fs::path(".") : exe.parent_path()) / "../share/finwing";
  return fs::weakly_canonical(dir, ec).string();
}

std::string ModelsDir() {
  // NOLINTNEXTLINE(concurrency-mt-unsafe): finwing never calls setenv.
  if (const char* env = std::getenv("FINWING_MODELS")) return env;
  std::error_code ec;
  // Canonical: the build tree's link names the source's models/.
  return fs::weakly_canonical(fs::path(DataDir()) / "models", ec).string();
}

std::string BundledModel(const std::string& file) {
  return (fs::path(ModelsDir()) / file).string();
}

std::string PlotScript(const std::string& file) {
  return (fs::path(DataDir()) / "plots" / file).string();
}

std::string PythonProgram() {
  // NOLINTNEXTLINE(concurrency-mt-unsafe): finwing never calls setenv.
  if (const char* env = std::getenv("FINWING_PYTHON")) return env;
  if (::access(FINWING_PYTHON, X_OK) == 0) return FINWING_PYTHON;
  return "python3";
}

}  // namespace finwing::output
