#include "plugins/host/plugin_set.h"

#include <algorithm>
#include <cstring>

#include "plugins/host/registry.h"

namespace finwing {
namespace {

int CapabilityIndex(Capability c) {
  switch (c) {
    case kPassive:
      return 0;
    case kMassMatrix:
      return 1;
    case kControl:
      return 2;
  }
  return 0;
}

std::string TextElement(const std::string& source, const std::string& name) {
  return source + ": <text name=\"" + name + "\">";
}

}  // namespace

std::unique_ptr<PluginSet> PluginSet::FromModel(const mjModel* m,
                                                const std::string& source) {
  auto set = std::make_unique<PluginSet>();
  set->source_ = source;
  const size_t prefix_len = std::strlen(kTextPrefix);
  for (int i = 0; i < m->ntext; ++i) {
    if (std::strcmp(m->names + m->name_textadr[i], kMediumText) != 0) continue;
    Config config(TextElement(source, kMediumText),
                  m->text_data + m->text_adr[i]);
    set->medium_ = Medium::FromConfig(config);
  }
  for (int i = 0; i < m->ntext; ++i) {
    const std::string name = m->names + m->name_textadr[i];
    if (name.rfind(kTextPrefix, 0) != 0 || name == kMediumText ||
        name == kMorphologyText) {
      continue;
    }
    const std::string data = m->text_data + m->text_adr[i];
    const std::string where = TextElement(source, name);
    const std::string rest = name.substr(prefix_len);
    const auto colon = rest.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) {
      throw ConfigError(where +
                        ": expected the name finwing:CLASS:INSTANCE or "
                        "finwing:medium");
    }
    const std::string class_name = rest.substr(0, colon);
    const std::string instance = rest.substr(colon + 1);
    auto plugin = Registry::Global().Create(class_name);
    if (!plugin) {
      std::string known;
      for (const auto& c : Registry::Global().ClassNames()) {
        known += (known.empty() ? "" : ", ") + c;
      }
      throw ConfigError(where + ": unknown plugin class '" + class_name +
                        "' (known: " + known + ")");
    }
    if (set->FindAny(instance)) {
      throw ConfigError(where + ": instance name '" + instance +
                        "' is used twice");
    }
    plugin->SetNames(class_name, instance);
    set->instances_.push_back(std::move(plugin));
    Config config(where, data);
    set->instances_.back()->Init(m, config, *set);
  }
  if (!set->instances_.empty() && !set->medium_) {
    throw ConfigError(source +
                      ": the model has finwing plugins but no <text "
                      "name=\"finwing:medium\" data=\"density=...\"/>");
  }
  if (set->medium_ && !set->medium_->allow_mujoco_fluid &&
      (m->opt.density > 0 || m->opt.viscosity > 0)) {
    throw ConfigError(
        source +
        ": <option density/viscosity> turns on MuJoCo's own fluid model as "
        "well as finwing's; set density=\"0\" viscosity=\"0\" in <option>, or "
        "allow_mujoco_fluid=true in <text name=\"finwing:medium\"> to apply "
        "both");
  }
  for (auto& p : set->instances_) p->Link(*set);
  for (auto& p : set->instances_) {
    for (Capability c : {kPassive, kMassMatrix, kControl}) {
      if (p->Capabilities() & c) {
        set->by_capability_[CapabilityIndex(c)].push_back(p.get());
      }
    }
  }
  for (auto& list : set->by_capability_) {
    std::stable_sort(list.begin(), list.end(), [](Plugin* a, Plugin* b) {
      return a->Stage() < b->Stage();
    });
  }
  return set;
}

const Medium& PluginSet::medium(const std::string& user) const {
  if (!medium_) {
    throw ConfigError(user + ": needs <text name=\"finwing:medium\">");
  }
  return *medium_;
}

Plugin* PluginSet::FindAny(const std::string& instance) const {
  for (const auto& p : instances_) {
    if (p->instance_name() == instance) return p.get();
  }
  return nullptr;
}

bool PluginSet::Has(Capability capability) const {
  return !by_capability_[CapabilityIndex(capability)].empty();
}

void PluginSet::Compute(const mjModel* m, mjData* d, Capability capability) {
  if (capability == kPassive) ++evaluation_;
  for (Plugin* p : by_capability_[CapabilityIndex(capability)]) {
    p->Compute(m, d, capability);
  }
}

void PluginSet::Reset(const mjModel* m, mjData* d) {
  for (auto& p : instances_) p->Reset(m, d);
}

}  // namespace finwing
