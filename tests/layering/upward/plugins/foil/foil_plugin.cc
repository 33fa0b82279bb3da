// A plugin that reaches up into the runner: the layering check must refuse it.
#include "runner/run/gait_run.h"
