// Text the studies print while they run. It goes through a callback so that
// the command chooses the stream (the averaging study's lines go to stderr
// when its JSON goes to stdout).
#pragma once

#include <functional>
#include <string>

namespace finwing::averaging {

using Printer = std::function<void(const std::string& text)>;

// printf's formatting into a string.
std::string Printf(const char* format, ...)
    __attribute__((format(printf, 1, 2)));

}  // namespace finwing::averaging
