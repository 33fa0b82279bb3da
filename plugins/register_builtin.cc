// One line per built-in plugin class.
#include "plugins/added_mass/added_mass_plugin.h"
#include "plugins/damper/damper_plugin.h"
#include "plugins/downwash/downwash_plugin.h"
#include "plugins/foil/foil_plugin.h"
#include "plugins/gait/gait_servo_plugin.h"
#include "plugins/host/registry.h"

namespace finwing {

void RegisterBuiltinPlugins(Registry& registry) {
  registry.Add<FoilPlugin>("foil");
  registry.Add<DownwashPlugin>("downwash");
  registry.Add<AddedMassPlugin>("added_mass");
  registry.Add<DamperPlugin>("damper");
  registry.Add<GaitServoPlugin>("gait_servo");
}

}  // namespace finwing
