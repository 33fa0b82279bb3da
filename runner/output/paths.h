// Where finwing's data is, found one way in the build tree and once
// installed: PREFIX/share/finwing next to PREFIX/bin/finwing, with models/
// (the bundled MJCF models and meshes) and plots/ (the Python scripts that
// draw the figures). The build tree has the same layout: CMake links
// build/share/finwing/models and plots to the source's models/ and
// scripts/plots/.
#pragma once

#include <string>

namespace finwing::output {

// PREFIX/share/finwing of the running program.
std::string DataDir();
// The bundled models folder: $FINWING_MODELS, else DataDir()/models.
std::string ModelsDir();
// A bundled model by file name, e.g. BundledModel("tuna.xml").
std::string BundledModel(const std::string& file);
// A plotting script by file name, DataDir()/plots/FILE.
std::string PlotScript(const std::string& file);
// The Python that runs the plotting scripts (with matplotlib):
// $FINWING_PYTHON, else the build's .venv/bin/python while it exists, else
// python3 on the PATH.
std::string PythonProgram();

}  // namespace finwing::output
