#include "runner/output/provenance.h"

#include <mujoco/mujoco.h>
#include <openssl/evp.h>

#include <ctime>

#include "runner/output/version.h"

namespace finwing::output {
namespace {

std::string& StoredCommandLine() {
  static std::string command;
  return command;
}

}  // namespace

std::string Sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(),
             nullptr);
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += kHex[digest[i] >> 4];
    out += kHex[digest[i] & 15];
  }
  return out;
}

void SetCommandLine(int argc, char** argv) {
  std::string& c = StoredCommandLine();
  c.clear();
  for (int i = 0; i < argc; ++i) {
    if (i) c += ' ';
    c += argv[i];
  }
}

const std::string& CommandLine() { return StoredCommandLine(); }

nlohmann::json Provenance() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"finwing", kVersion},
          {"git", kGitRevision},
          {"mujoco", mj_versionString()},
          {"command", CommandLine()},
          {"time_utc", stamp}};
}

}  // namespace finwing::output
