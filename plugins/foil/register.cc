// Registers MuJoCo plugin "finwing.foil" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_foil) {
  finwing::RegisterPluginClass<finwing::FoilPlugin>("finwing.foil");
}
