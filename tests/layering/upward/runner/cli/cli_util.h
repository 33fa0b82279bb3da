// A helper header in the command line: refused (it belongs in a library).
#pragma once
