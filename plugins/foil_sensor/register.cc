// Registers MuJoCo plugin "finwing.foil_sensor" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/foil_sensor/foil_sensor_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_foil_sensor) {
  finwing::RegisterPluginClass<finwing::FoilSensorPlugin>(
      "finwing.foil_sensor", finwing::FoilSensorPlugin::kDim);
}
