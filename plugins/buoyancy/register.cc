// Registers MuJoCo plugin "finwing.buoyancy" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/buoyancy/buoyancy_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_buoyancy) {
  finwing::RegisterPluginClass<finwing::BuoyancyPlugin>("finwing.buoyancy");
}
