// The error of everything in render/: a message for the user that names the
// file, option or model element and what was expected.
#pragma once

#include <stdexcept>

namespace finwing::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run stopped on request (Ctrl-C) that a later run can resume.
class RenderInterrupted : public RenderError {
 public:
  using RenderError::RenderError;
};

}  // namespace finwing::render
