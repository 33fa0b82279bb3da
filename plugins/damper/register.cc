// Registers MuJoCo plugin "finwing.damper" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/damper/damper_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_damper) {
  finwing::RegisterPluginClass<finwing::DamperPlugin>("finwing.damper");
}
