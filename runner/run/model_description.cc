#include "runner/run/model_description.h"

#include "plugins/host/simulation.h"

namespace finwing::run {

void DescribeModels(const std::vector<std::string>& files,
                    std::ostream& report) {
  for (const auto& file : files) {
    auto sim = Simulation::Load(file);
    const PluginSet& plugins = sim->plugins();
    const mjModel* m = sim->model();
    report << file << ": ok (nq=" << m->nq << ", nv=" << m->nv
           << ", nbody=" << m->nbody << ", " << plugins.instances().size()
           << " plugin instances, timestep " << m->opt.timestep << " s, "
           << (sim->integrator() == Integrator::kRK4 ? "RK4" : "Euler")
           << ")\n";
    for (const auto& p : plugins.instances()) {
      report << p->class_name() << " instance '" << p->instance_name()
             << "':\n";
      p->Describe(report);
    }
  }
}

}  // namespace finwing::run
