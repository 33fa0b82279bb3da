// The axis and shard parsers take user input: every form, every error, and a
// fuzz loop that only ever sees values or ConfigError.
#include <gtest/gtest.h>

#include <random>

#include "plugins/config/config.h"
#include "runner/sweep/axis.h"
#include "runner/sweep/grid.h"

namespace finwing::sweep {
namespace {

TEST(ParseAxis, LinearRangeIncludesBothEnds) {
  const Axis a = ParseAxis("omega_hz", "1:40:100", "t");
  ASSERT_EQ(a.values.size(), 100u);
  EXPECT_EQ(a.values.front(), 1.0);
  EXPECT_EQ(a.values.back(), 40.0);
  EXPECT_NEAR(a.values[1] - a.values[0], 39.0 / 99, 1e-12);
}

TEST(ParseAxis, LogRange) {
  const Axis a = ParseAxis("omega_hz", "log:1:100:3", "t");
  ASSERT_EQ(a.values.size(), 3u);
  EXPECT_NEAR(a.values[1], 10.0, 1e-12);
}

TEST(ParseAxis, ListsSingleValuesAndUnits) {
  EXPECT_EQ(ParseAxis("beta_f", "0.1, 0.3,0.5", "t").values,
            (std::vector<double>{0.1, 0.3, 0.5}));
  EXPECT_EQ(ParseAxis("amp_deg", "7.5", "t").values, std::vector<double>{7.5});
  EXPECT_NEAR(ParseAxis("amp_deg", "0.5rad", "t").values[0], 28.6478897565,
              1e-9);
  EXPECT_NEAR(ParseAxis("omega_hz", "6.283185307179586 rad/s", "t").values[0],
              1.0, 1e-12);
  EXPECT_NEAR(ParseAxis("l0", "50cm:1m:2", "t").values[0], 0.5, 1e-12);
  EXPECT_NEAR(ParseAxis("beta_f", "50%", "t").values[0], 0.5, 1e-12);
  EXPECT_EQ(ParseAxis("amp_deg", "5deg:55deg:2", "t").values,
            (std::vector<double>{5, 55}));
}

TEST(ParseAxis, DescendingRangesKeepTheirOrder) {
  EXPECT_EQ(ParseAxis("omega_hz", "3:1:3", "t").values,
            (std::vector<double>{3, 2, 1}));
}

void ExpectError(const std::string& key, const std::string& text,
                 const std::string& fragment) {
  try {
    ParseAxis(key, text, "exp.toml: axis " + key);
    FAIL() << "no error for '" << text << "'";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exp.toml: axis " + key), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(ParseAxis, ErrorsNameWhereAndWhat) {
  ExpectError("omega_hz", "", "empty axis");
  ExpectError("omega_hz", "   ", "empty axis");
  ExpectError("omega_hz", "1:40:0", "must be in [1,");
  ExpectError("omega_hz", "1:40:-3", "must be in [1,");
  ExpectError("omega_hz", "1:40:2.5", "whole number");
  ExpectError("omega_hz", "5:5:10", "empty range");
  ExpectError("omega_hz", "1:40:1", "count 1");
  ExpectError("omega_hz", "log:0:40:10", "log spacing");
  ExpectError("omega_hz", "1:40", "not a range");
  ExpectError("omega_hz", "1:2:3:4", "not a range");
  ExpectError("omega_hz", "1:40:", "count");
  ExpectError("omega_hz", "nan", "finite number");
  ExpectError("omega_hz", "inf:3:3", "finite number");
  ExpectError("omega_hz", "1e400", "finite number");
  ExpectError("omega_hz", "abc", "finite number");
  ExpectError("omega_hz", "3deg", "does not fit");
  ExpectError("beta_f", "0.3m", "does not fit");
  ExpectError("beta_f", "0.1,,0.2", "empty entry");
  ExpectError("beta_f", "0.1,0.2,", "ends with a comma");
  ExpectError("beta_f", "0.1,0.1", "appears twice");
  ExpectError("omega_hz", "1:40:2000000", "must be in [1,");
}

TEST(AxisFromList, RejectsEmptyAndRepeats) {
  EXPECT_THROW(AxisFromList("amp_deg", {}, "t"), ConfigError);
  EXPECT_THROW(AxisFromList("amp_deg", {1, 1}, "t"), ConfigError);
  EXPECT_EQ(AxisFromList("amp_deg", {3, 1}, "t").values,
            (std::vector<double>{3, 1}));
}

TEST(ParseShard, FormsAndErrors) {
  const Shard s = ParseShard("2/5", "--shard");
  EXPECT_EQ(s.k, 2);
  EXPECT_EQ(s.n, 5);
  EXPECT_TRUE(s.Owns(1));
  EXPECT_TRUE(s.Owns(6));
  EXPECT_FALSE(s.Owns(2));
  for (const char* bad :
       {"", "0/3", "4/3", "1/0", "a/b", "1/", "/2", "1/2/3", "-1/2", "1 /2"}) {
    EXPECT_THROW(ParseShard(bad, "--shard"), ConfigError) << bad;
  }
}

TEST(Grid, RowMajorLastAxisFastest) {
  Grid g({Axis{"a", {1, 2}, ""}, Axis{"b", {10, 20, 30}, ""}});
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g.Point(0), (std::vector<double>{1, 10}));
  EXPECT_EQ(g.Point(1), (std::vector<double>{1, 20}));
  EXPECT_EQ(g.Point(3), (std::vector<double>{2, 10}));
  EXPECT_EQ(g.Index(g.Position(5)), 5u);
}

// Fuzz: random strings from the alphabet of the forms never crash and never
// throw anything but ConfigError; accepted axes are non-empty and finite.
TEST(ParseAxis, FuzzOnlyValuesOrConfigError) {
  const std::string alphabet = "0123456789.:,-+e log degradHzcm% \t";
  std::mt19937 rng(12345);
  for (int n = 0; n < 20000; ++n) {
    std::string text;
    const int len = static_cast<int>(rng() % 16);
    for (int k = 0; k < len; ++k) text += alphabet[rng() % alphabet.size()];
    for (const char* key : {"omega_hz", "amp_deg", "beta_f", "l0"}) {
      try {
        const Axis a = ParseAxis(key, text, "fuzz");
        ASSERT_FALSE(a.values.empty()) << text;
        for (double v : a.values) ASSERT_TRUE(std::isfinite(v)) << text;
      } catch (const ConfigError&) {
      }
    }
  }
}

}  // namespace
}  // namespace finwing::sweep
