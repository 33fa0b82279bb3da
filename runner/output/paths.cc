#include "runner/output/paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace finwing::output {
namespace fs = std::filesystem;

namespace {

fs::path ExecutableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : exe.parent_path();
}

}  // namespace

std::string ModelsDir() {
  // NOLINTNEXTLINE(concurrency-mt-unsafe): finwing never calls setenv.
  if (const char* env = std::getenv("FINWING_MODELS")) return env;
  const fs::path exe_dir = ExecutableDir();
  for (const fs::path& candidate :
       {exe_dir / "../../models", exe_dir / "../share/finwing/models",
        fs::path(FINWING_SOURCE_DIR) / "models"}) {
    std::error_code ec;
    if (fs::is_directory(candidate, ec)) {
      return fs::weakly_canonical(candidate, ec).string();
    }
  }
  return (fs::path(FINWING_SOURCE_DIR) / "models").string();
}

std::string BundledModel(const std::string& file) {
  return (fs::path(ModelsDir()) / file).string();
}

}  // namespace finwing::output
