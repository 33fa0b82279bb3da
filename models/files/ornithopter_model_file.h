// `finwing model ornithopter` as one call: the model of a design, checked
// by loading it (plugins included), written to stdout or to a file.
#pragma once

#include <string>
#include <vector>

#include "models/files/model_file.h"
#include "models/generator/ornithopter_generator.h"

namespace finwing::ornithopter {

struct OrnithopterModelRequest {
  OrnithopterDesign design;
  // The sting's range min,max [deg] in place of the design's; empty: keep it.
  std::vector<double> alpha_range_deg;
  std::string out;  // the file; empty or "-": stdout
};

// Throws ConfigError naming the option of a bad design, SimulationError if
// the model does not load, std::runtime_error if the file cannot be
// written.
mjcf::WrittenModel WriteOrnithopterModel(
    const OrnithopterModelRequest& request);

}  // namespace finwing::ornithopter
