// finwing validate MODEL.xml...: load, list plugin instances with their
// resolved parameters, exit 0; or one message naming file, instance and key.
#include <iostream>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "runner/cli/commands.h"

namespace finwing::cli {

void AddValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "validate", "Load models and print their plugin instances and units");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("models", *files, "MJCF files")->required();
  cmd->callback([files] {
    for (const auto& file : *files) {
      auto sim = Simulation::Load(file);
      const PluginSet& plugins = sim->plugins();
      const mjModel* m = sim->model();
      std::cout << file << ": ok (nq=" << m->nq << ", nv=" << m->nv
                << ", nbody=" << m->nbody << ", " << plugins.instances().size()
                << " plugin instances, timestep " << m->opt.timestep << " s, "
                << (sim->integrator() == Integrator::kRK4 ? "RK4" : "Euler")
                << ")\n";
      for (const auto& p : plugins.instances()) {
        std::cout << p->class_name() << " instance '" << p->instance_name()
                  << "':\n";
        p->Describe(std::cout);
      }
    }
  });
}

}  // namespace finwing::cli
