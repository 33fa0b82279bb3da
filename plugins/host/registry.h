// The registry of plugin classes: a name per class and a factory.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plugins/host/plugin.h"

namespace finwing {

using PluginFactory = std::function<std::unique_ptr<Plugin>()>;

class Registry {
 public:
  // The process-wide registry, with the built-in plugins registered.
  static Registry& Global();

  void Add(const std::string& class_name, PluginFactory factory);
  template <class T>
  void Add(const std::string& class_name) {
    Add(class_name, [] { return std::make_unique<T>(); });
  }
  // nullptr when the class is unknown.
  std::unique_ptr<Plugin> Create(const std::string& class_name) const;
  std::vector<std::string> ClassNames() const;

 private:
  struct Entry {
    std::string name;
    PluginFactory factory;
  };
  std::vector<Entry> entries_;
};

// Registers finwing's own plugins (plugins/register_builtin.cc).
void RegisterBuiltinPlugins(Registry& registry);

}  // namespace finwing
