// RequestKeys (plugins/config/request_keys.h): one declaration reads text,
// checks values set in code with the same words, gives the defaults of the
// request struct, and documents itself.
#include "plugins/config/request_keys.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

namespace finwing {
namespace {

struct Demo {
  std::string model;
  double window = 0.05;
  std::optional<double> timestep;
  int periods = 3;
  std::string integrator = "rk4";
  bool fixed = false;
};

const RequestKeys<Demo>& DemoKeys() {
  static const RequestKeys<Demo> keys = [] {
    RequestKeys<Demo> k("demo");
    k.Text(
         "model", [](Demo& d) -> std::string& { return d.model; }, "Model file",
         true, true)
        .Number(
            "window", [](Demo& d) -> double& { return d.window; }, "s",
            Range::Positive(), "Averaging window")
        .OptionalNumber(
            "timestep",
            [](Demo& d) -> std::optional<double>& { return d.timestep; }, "s",
            Range::Positive(), "Time step", "the policy's")
        .Whole(
            "periods", [](Demo& d) -> int& { return d.periods; }, 1, 1000,
            "Periods averaged")
        .Choice(
            "integrator", [](Demo& d) -> std::string& { return d.integrator; },
            {"rk4", "euler"}, "Integrator")
        .Flag(
            "fixed", [](Demo& d) -> bool& { return d.fixed; }, "Fixed horizon");
    return k;
  }();
  return keys;
}

std::string ReadError(const std::map<std::string, std::string>& values) {
  Demo d;
  try {
    DemoKeys().Read(values, &d);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string CheckError(const Demo& d) {
  try {
    DemoKeys().Check(d);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RequestKeys, ReadsEveryKindOfKey) {
  Demo d;
  DemoKeys().Read({{"model", "m.xml"},
                   {"window", "0.25"},
                   {"timestep", "1e-4"},
                   {"periods", "7"},
                   {"integrator", "euler"},
                   {"fixed", "true"}},
                  &d);
  EXPECT_EQ(d.model, "m.xml");
  EXPECT_EQ(d.window, 0.25);
  EXPECT_EQ(d.timestep, 1e-4);
  EXPECT_EQ(d.periods, 7);
  EXPECT_EQ(d.integrator, "euler");
  EXPECT_TRUE(d.fixed);
}

TEST(RequestKeys, AbsentKeysKeepTheStructsDefaults) {
  Demo d;
  DemoKeys().Read({{"model", "m.xml"}}, &d);
  EXPECT_EQ(d.window, 0.05);
  EXPECT_FALSE(d.timestep.has_value());
  EXPECT_EQ(d.periods, 3);
}

TEST(RequestKeys, WholeNumbersAcceptIntegralTextOnly) {
  Demo d;
  DemoKeys().Read({{"model", "m"}, {"periods", "4.0"}}, &d);
  EXPECT_EQ(d.periods, 4);
  EXPECT_EQ(ReadError({{"model", "m"}, {"periods", "2.5"}}),
            "demo: key 'periods': expected a whole number in [1, 1000], got "
            "'2.5'");
  EXPECT_EQ(ReadError({{"model", "m"}, {"periods", "0"}}),
            "demo: key 'periods': expected a whole number in [1, 1000], got 0");
}

TEST(RequestKeys, BadTextNamesTheKeyAndTheRange) {
  EXPECT_EQ(ReadError({{"model", "m"}, {"window", "-1"}}),
            "demo: key 'window': expected a number in (0, inf) s, got -1");
  EXPECT_EQ(ReadError({{"model", "m"}, {"window", "nan"}}),
            "demo: key 'window': expected a number in (0, inf) s, got 'nan'");
  EXPECT_EQ(ReadError({{"model", "m"}, {"integrator", "RK4"}}),
            "demo: key 'integrator': expected one of {rk4, euler}, got 'RK4'");
  EXPECT_EQ(ReadError({{"window", "1"}}),
            "demo: key 'model': required: Model file");
  EXPECT_NE(ReadError({{"model", "m"}, {"windows", "1"}})
                .find("demo: key 'windows': unknown key (known keys: model, "
                      "window, timestep, periods, integrator, fixed)"),
            std::string::npos);
}

TEST(RequestKeys, CheckRefusesWhatReadRefusesWithTheSameWords) {
  Demo d;
  d.model = "m";
  EXPECT_EQ(CheckError(d), "");
  d.periods = 0;
  EXPECT_EQ(CheckError(d), ReadError({{"model", "m"}, {"periods", "0"}}));
  d.periods = 3;
  d.window = std::nan("");
  EXPECT_EQ(CheckError(d), ReadError({{"model", "m"}, {"window", "nan"}}));
  d.window = 1;
  d.timestep = 0.0;
  EXPECT_EQ(CheckError(d),
            "demo: key 'timestep': expected a number in (0, inf) s, got 0");
}

TEST(RequestKeys, ValuesRoundTripExactly) {
  Demo d;
  d.model = "m";
  d.window = 0.1 + 0.2;  // not a short decimal
  Demo back;
  DemoKeys().Read(DemoKeys().Values(d), &back);
  EXPECT_EQ(back.window, d.window);
}

TEST(RequestKeys, DeclarationsDocumentThemselves) {
  const auto& decls = DemoKeys().decls();
  ASSERT_EQ(decls.size(), 6u);
  EXPECT_EQ(decls[1].fallback, "0.05");
  EXPECT_EQ(decls[1].Option(), "--window");
  EXPECT_EQ(decls[0].Option(), "model");
  EXPECT_EQ(decls[3].HelpLine(),
            "Periods averaged; a whole number in [1, 1000] (3)");
  EXPECT_EQ(decls[2].HelpLine(),
            "Time step; a number in (0, inf) s (the policy's)");
  const std::string table = KeysMarkdown(decls);
  EXPECT_NE(table.find("| `periods` | `--periods` | a whole number in [1, "
                       "1000] | 3 | Periods averaged |"),
            std::string::npos)
      << table;
}

}  // namespace
}  // namespace finwing
