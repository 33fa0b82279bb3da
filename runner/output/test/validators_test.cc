// The CLI11 validators of validators.h refuse with a ConfigError naming the
// option, for the value CLI11 assigns ("" is 0), and leave texts CLI11
// cannot convert to its own error.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include "plugins/config/config.h"
#include "runner/output/validators.h"

namespace finwing::output {
namespace {

// The ConfigError message of parsing `--x text`, "ok", or "CLI11".
template <typename T>
std::string Parse(const CLI::Validator& check, const std::string& text) {
  CLI::App app;
  T value{};
  app.add_option("--x", value)->check(check);
  std::vector<std::string> args = {text, "--x"};  // CLI11 reads back to front
  try {
    app.parse(args);
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const CLI::ParseError&) {
    return "CLI11";
  }
  return "ok";
}

TEST(Validators, ThreadsRefuseNegativeCounts) {
  EXPECT_EQ(Parse<int>(ThreadsCheck(), "0"), "ok");
  EXPECT_EQ(Parse<int>(ThreadsCheck(), "-2"),
            "--threads: expected a whole number >= 1 (0: all cores), got -2");
  EXPECT_EQ(Parse<int>(ThreadsCheck(), "-2.5"), "CLI11");
  EXPECT_EQ(Parse<int>(ThreadsCheck(), "99999999999"), "CLI11");
}

TEST(Validators, WholeNumbersAreCheckedAsCliElevenReadsThem) {
  const auto periods = WholeNumberInRange("--periods", 1, 1000);
  EXPECT_EQ(Parse<int>(periods, "1000"), "ok");
  EXPECT_EQ(Parse<int>(periods, "0"),
            "--periods: expected a whole number in [1, 1000], got 0");
  EXPECT_EQ(Parse<int>(periods, ""),
            "--periods: expected a whole number in [1, 1000], got 0");
  EXPECT_EQ(Parse<int>(periods, "-010"),
            "--periods: expected a whole number in [1, 1000], got -8");
  EXPECT_EQ(Parse<int>(periods, "1e4"), "CLI11");
}

TEST(Validators, RealNumbers) {
  const auto positive =
      NumberCheck([](double v) { return v > 0; }, "--x: must be positive");
  EXPECT_EQ(Parse<double>(positive, "0.5"), "ok");
  EXPECT_EQ(Parse<double>(positive, "-1"), "--x: must be positive");
  EXPECT_EQ(Parse<double>(positive, ""), "--x: must be positive");
  EXPECT_EQ(Parse<double>(positive, "abc"), "CLI11");
}

TEST(Validators, IntegersAndTexts) {
  const auto at_least_one = IntegerCheck(
      [](int n) { return n >= 1; },
      [](int n) { return "--n: expected >= 1, got " + std::to_string(n); });
  EXPECT_EQ(Parse<int>(at_least_one, "2"), "ok");
  EXPECT_EQ(Parse<int>(at_least_one, "0"), "--n: expected >= 1, got 0");
  EXPECT_EQ(Parse<int>(at_least_one, "1.5"), "CLI11");
  const auto vowel = TextCheck(
      [](const std::string& t) { return t == "a" || t == "e"; },
      [](const std::string& t) { return "--v: not a vowel: '" + t + "'"; });
  EXPECT_EQ(Parse<std::string>(vowel, "e"), "ok");
  EXPECT_EQ(Parse<std::string>(vowel, "x"), "--v: not a vowel: 'x'");
}

}  // namespace
}  // namespace finwing::output
