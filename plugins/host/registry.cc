#include "plugins/host/registry.h"

#include <stdexcept>

namespace finwing {

Registry& Registry::Global() {
  static Registry* registry = [] {
    auto* r = new Registry();
    RegisterBuiltinPlugins(*r);
    return r;
  }();
  return *registry;
}

void Registry::Add(const std::string& class_name, PluginFactory factory) {
  for (const auto& e : entries_) {
    if (e.name == class_name) {
      throw std::logic_error("plugin class '" + class_name +
                             "' registered twice");
    }
  }
  entries_.push_back({class_name, std::move(factory)});
}

std::unique_ptr<Plugin> Registry::Create(const std::string& class_name) const {
  for (const auto& e : entries_) {
    if (e.name == class_name) return e.factory();
  }
  return nullptr;
}

std::vector<std::string> Registry::ClassNames() const {
  std::vector<std::string> names;
  for (const auto& e : entries_) names.push_back(e.name);
  return names;
}

}  // namespace finwing
