// The plugin instances of one model, built from its finwing:* custom texts.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plugins/host/medium.h"
#include "plugins/host/plugin.h"

namespace finwing {

// Name prefix of the custom texts that configure finwing.
inline constexpr const char* kTextPrefix = "finwing:";
inline constexpr const char* kMediumText = "finwing:medium";
// The fish morphology the model was generated from (read by the runner and
// the analytic model, not by plugins).
inline constexpr const char* kMorphologyText = "finwing:morphology";

class PluginSet {
 public:
  // Reads every <text name="finwing:CLASS:INSTANCE" data="..."/> of m and the
  // medium <text name="finwing:medium">. `source` (usually the file name)
  // prefixes every message. Throws ConfigError.
  static std::unique_ptr<PluginSet> FromModel(const mjModel* m,
                                              const std::string& source);

  const std::string& source() const { return source_; }
  bool has_medium() const { return medium_.has_value(); }
  // The medium; throws ConfigError naming `user` when the model has none.
  const Medium& medium(const std::string& user) const;

  const std::vector<std::unique_ptr<Plugin>>& instances() const {
    return instances_;
  }
  Plugin* FindAny(const std::string& instance) const;
  template <class T>
  T* Find(const std::string& instance) const {
    return dynamic_cast<T*>(FindAny(instance));
  }
  template <class T>
  std::vector<T*> All() const {
    std::vector<T*> out;
    for (const auto& p : instances_) {
      if (auto* t = dynamic_cast<T*>(p.get())) out.push_back(t);
    }
    return out;
  }

  bool Has(Capability capability) const;
  // Runs every instance with the capability, in stage order.
  void Compute(const mjModel* m, mjData* d, Capability capability);
  void Reset(const mjModel* m, mjData* d);

  // Incremented before each passive evaluation; plugins use it to know
  // whether a cached quantity belongs to the current evaluation.
  uint64_t evaluation() const { return evaluation_; }

 private:
  std::string source_;
  std::optional<Medium> medium_;
  std::vector<std::unique_ptr<Plugin>> instances_;
  std::vector<Plugin*> by_capability_[3];
  uint64_t evaluation_ = 0;
};

}  // namespace finwing
