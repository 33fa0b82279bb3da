// finwing model ornithopter / tunnel / trim from the command line: bad input
// gives one clear message, a non-zero exit and no output; a small run works
// end to end, plots included.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/finwing_process.h"

namespace {

using Result = finwing::testing::ProcessResult;

Result Finwing(const std::string& args) {
  return finwing::testing::RunFinwing(args);
}

const std::string kModel = std::string(FINWING_MODELS_DIR) + "/ornithopter.xml";

std::string Temp(const std::string& name) {
  const auto p =
      std::filesystem::temp_directory_path() / ("finwing_cli_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

void ExpectFails(const std::string& args, const std::vector<std::string>& parts,
                 const std::string& no_output = "") {
  const Result r = Finwing(args);
  EXPECT_NE(r.status, 0) << args << "\n" << r.output;
  for (const auto& p : parts) {
    EXPECT_NE(r.output.find(p), std::string::npos)
        << args << "\n"
        << r.output << "\nlacks: " << p;
  }
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  if (!no_output.empty()) {
    EXPECT_FALSE(std::filesystem::exists(no_output)) << no_output;
  }
}

TEST(TunnelCli, BadInputIsRefusedWithoutOutput) {
  const std::string out = Temp("bad");
  const std::string base = "tunnel " + kModel + " --out " + out + " ";
  ExpectFails(base + "--re 0", {"key 're'", "[100, 1e+07]", "got 0"}, out);
  ExpectFails(base + "--re 6600,0,21000", {"key 're'"}, out);
  ExpectFails(base + "--alpha-deg 0:70:8",
              {"key 'alpha_deg'", "70", "outside the sting's range", "-20, 60"},
              out);
  ExpectFails(base + "--freq-hz 0,7,-12", {"key 'freq_hz'", "-12"}, out);
  ExpectFails(base + "--freq-hz 0,,7", {"key 'freq_hz'", "empty entry"}, out);
  ExpectFails("tunnel /nonexistent.xml --out " + out, {"/nonexistent.xml"},
              out);
  ExpectFails(
      "tunnel " + std::string(FINWING_MODELS_DIR) + "/tuna.xml --out " + out,
      {"balance"}, out);
}

TEST(TunnelCli, ModelOptionsAreChecked) {
  const std::string out = Temp("model.xml");
  ExpectFails("model ornithopter --span -0.3 --out " + out,
              {"ornithopter: key 'span'", "(0, inf) m"}, out);
  ExpectFails("model ornithopter --alpha-deg 75 --out " + out,
              {"ornithopter: key 'alpha_deg'", "sting's range"}, out);
  ExpectFails("model ornithopter --law magic --out " + out,
              {"ornithopter: key 'law'"}, out);
  ExpectFails("model ornithopter --drive rocker --crank 0.03 --out " + out,
              {"'crank'", "not a crank-rocker"}, out);
}

TEST(TunnelCli, SmallRunWritesTablesFitsPlotsAndTrims) {
  const std::string dir = Temp("run");
  const Result r =
      Finwing("tunnel " + kModel +
              " --alpha-deg 0:20:3 --re 6600,21000 --freq-hz "
              "0,12 --periods 2 --settle-periods 2 --quiet --out " +
              dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("k = pi f c / U"), std::string::npos) << r.output;
  for (const char* f :
       {"tunnel.csv", "fits.json", "tunnel.json", "grid.csv", "journal.tsv",
        "fig5_6_cl_vs_k.png", "fig5_7_cd_vs_k.png", "fig5_8_coefficients.png",
        "fig5_9_cl_vs_alpha.png", "fig5_10_cd_vs_alpha.png",
        "fig5_11_drag_to_lift.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  }
  // The model's 13 g need more lift than this small run reaches; 5 g fly.
  const Result trim = Finwing(
      "trim " + dir + " --re 6600 --weight 0.05 --out " + dir + "/trim.json");
  EXPECT_EQ(trim.status, 0) << trim.output;
  EXPECT_NE(trim.output.find("needs C_L"), std::string::npos) << trim.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/trim.json"));
  ExpectFails("trim " + dir + " --re 6600 --out " + dir + "/no_trim.json",
              {"fits.json", "no steady, straight, level flight"},
              dir + "/no_trim.json");
  ExpectFails("trim " + dir + " --speed 1 --re 6600", {"exactly one"});
  ExpectFails("trim " + dir + " --speed -2", {"--speed", "positive"});
  ExpectFails("trim /nonexistent", {"fits.json"});
}

}  // namespace
