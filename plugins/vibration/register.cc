// Registers MuJoCo plugin "finwing.vibration" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/host/registry.h"
#include "plugins/vibration/vibration_plugin.h"

mjPLUGIN_LIB_INIT(finwing_vibration) {
  finwing::RegisterPluginClass<finwing::VibrationPlugin>("finwing.vibration");
}
