// Registers MuJoCo plugin "finwing.added_mass" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/added_mass/added_mass_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_added_mass) {
  finwing::RegisterPluginClass<finwing::AddedMassPlugin>("finwing.added_mass");
}
