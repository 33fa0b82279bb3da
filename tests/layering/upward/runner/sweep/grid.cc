// A domain library that includes the command line: refused.
#include "runner/cli/commands.h"
