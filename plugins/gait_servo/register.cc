// Registers MuJoCo plugin "finwing.gait_servo" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_gait_servo) {
  finwing::RegisterPluginClass<finwing::GaitServoPlugin>("finwing.gait_servo");
}
