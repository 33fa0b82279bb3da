// `finwing model ornithopter` as one call: the model of a design, checked
// by loading it (plugins included), written to stdout or to a file.
#pragma once

#include <string>
#include <vector>

#include "models/files/model_file.h"
#include "models/generator/ornithopter_generator.h"

namespace finwing::ornithopter {

// The keys are declared once, in OrnithopterModelKeys().
struct OrnithopterModelRequest {
  OrnithopterDesign design;
  std::string out;  // the file; empty or "-": stdout
};

// The keys of `finwing model ornithopter` and finwing.ornithopter: the
// design's (OrnithopterDesignKeys()) and out.
const RequestKeys<OrnithopterModelRequest>& OrnithopterModelKeys();

// Throws ConfigError naming the key of a bad design, SimulationError if
// the model does not load, std::runtime_error if the file cannot be
// written.
mjcf::WrittenModel WriteOrnithopterModel(
    const OrnithopterModelRequest& request);

}  // namespace finwing::ornithopter
