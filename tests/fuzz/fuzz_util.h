// What every fuzz target needs: the input as text, and a way to report a
// broken promise as a crash (libFuzzer then saves the input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace finwing::fuzz {

inline std::string AsText(const uint8_t* data, size_t size) {
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): bytes as chars
  return {reinterpret_cast<const char*>(data), size};
}

// A property the code promises; false is a finding.
inline void Require(bool condition) {
  if (!condition) __builtin_trap();
}

inline bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

}  // namespace finwing::fuzz
