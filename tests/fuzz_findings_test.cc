// Inputs the fuzzers (tests/fuzz) found to break a promise, kept as unit tests
// in the ordinary build. ctest runs each test in a fresh process, so a test
// can be the first use of MuJoCo in its process, as the input was.
#include <gtest/gtest.h>

#include <string>

#include "plugins/gait/gait.h"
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

// fuzz_gait: a Fourier gait with cosine harmonics only printed
// "fourier_sin=" in its canonical text (what `finwing run` prints and
// records), which does not read back ("got none").
TEST(FuzzFindings, FourierGaitWithOneKindOfHarmonicReadsBack) {
  const gait::GaitLayout layout{{true, true}, false};
  for (const std::string harmonics :
       {"fourier_cos=1,0,0.3", "fourier_sin=0.5"}) {
    Config config("fuzz",
                  "shape=fourier omega_hz=1 amp_deg=10,20 " + harmonics);
    const std::string text = gait::ParseGait(config, layout).ToString(layout);
    Config again("canonical", text);
    EXPECT_EQ(gait::ParseGait(again, layout).ToString(layout), text);
  }
}

}  // namespace
}  // namespace finwing
