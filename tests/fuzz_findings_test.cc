// Inputs the fuzzers (tests/fuzz) found to break a promise, kept as unit tests
// in the ordinary build. ctest runs each test in a fresh process, so a test
// can be the first use of MuJoCo in its process, as the input was.
#include <gtest/gtest.h>

#include <string>

#include "plugins/host/simulation.h"

namespace finwing {
namespace {

// fuzz_model_xml, first input: empty text made mj_makeEmptyFileVFS call
// MuJoCo's default error handler, which exits the process, because the
// handlers were installed only later, by the load itself.
TEST(FuzzFindings, EmptyModelTextIsAConfigErrorNotAnExit) {
  try {
    Simulation::FromXml("", "empty.xml");
    FAIL() << "accepted an empty model";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "empty.xml: the model text is empty");
  }
}

}  // namespace
}  // namespace finwing
