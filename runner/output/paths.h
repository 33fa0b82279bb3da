// Where the bundled models and data live, for the build tree and installs.
#pragma once

#include <string>

namespace finwing::output {

// The bundled models folder: $FINWING_MODELS, else next to the executable
// (build tree or install prefix), else the source tree.
std::string ModelsDir();
// A bundled model by file name, e.g. BundledModel("tuna.xml").
std::string BundledModel(const std::string& file);

}  // namespace finwing::output
