// What `finwing model` prints of a generated model: the MJCF text when no
// file was asked for, else the line naming the file written.
#pragma once

#include <string>

namespace finwing::mjcf {

struct WrittenModel {
  std::string text;    // the model, for stdout; empty when written to a file
  std::string report;  // "wrote FILE (...)\n", for stderr; empty for stdout
};

}  // namespace finwing::mjcf
