// Registers MuJoCo plugin "finwing.balance" when the plugin library loads.
#include <mujoco/mjplugin.h>

#include "plugins/balance/balance_plugin.h"
#include "plugins/host/registry.h"

mjPLUGIN_LIB_INIT(finwing_balance) {
  finwing::RegisterPluginClass<finwing::BalancePlugin>("finwing.balance");
}
