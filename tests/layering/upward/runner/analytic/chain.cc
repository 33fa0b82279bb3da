// The analytic model on plugin code (it may use only the pure layers):
// refused; the pure gait description is allowed.
#include "plugins/foil/foil_plugin.h"
#include "plugins/gait/gait.h"
