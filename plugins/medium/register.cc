// Registers MuJoCo plugin "finwing.medium", the fluid around the model
// (plugins/host/medium.h): its configuration, read by the other plugins,
// and the live free-stream velocity in plugin_state.
#include <mujoco/mjplugin.h>

#include "plugins/host/medium.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_medium) {
  finwing::RegisterPluginClass(
      finwing::PluginClass{"finwing.medium",
                           finwing::Medium::Keys(),
                           0,
                           {},
                           0,
                           finwing::MediumPlugin::kStateSize});
}
