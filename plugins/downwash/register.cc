// Registers MuJoCo plugin "finwing.downwash" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/downwash/downwash_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_downwash) {
  finwing::RegisterPluginClass<finwing::DownwashPlugin>("finwing.downwash");
}
