// `finwing render` on bad input: one clear message naming the option, a
// non-zero exit and no output file left behind (not even a temporary).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string err;
};

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/finwing-render-cli-XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    dir_ = name;
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result Run(const std::string& args) const {
    const std::string err = dir_ + "/stderr.txt";
    const std::string cmd = std::string(FINWING_CLI) + " render " + Model() +
                            " " + args + " >/dev/null 2>" + err;
    Result r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    fs::remove(err);
    return r;
  }
  static std::string Model() {
    return std::string(FINWING_MODELS_DIR) + "/bench_three_foils.xml";
  }
  // Files in the test folder (outputs and any temporaries).
  int Files() const {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      if (e.is_regular_file()) ++n;
    }
    return n;
  }
  void ExpectFailure(const std::string& args, const std::string& says) {
    const Result r = Run(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.err.find(says), std::string::npos)
        << args << "\nstderr: " << r.err;
    // One message, not a cascade.
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
    EXPECT_EQ(Files(), 0) << args << " left a file behind";
  }
  std::string dir_;
};

TEST_F(RenderCli, SizeBeyondTheOffscreenBuffer) {
  ExpectFailure("--size 5000x4000 --out " + dir_ + "/big.png",
                "off-screen buffer");
  ExpectFailure("--size 5000x4000 --montage 2 --period 0.1 --out " + dir_ +
                    "/big.png",
                "offwidth");
}

TEST_F(RenderCli, UnknownCamera) {
  ExpectFailure("--camera nosuchcam --out " + dir_ + "/cam.png",
                "--camera nosuchcam: the model has no such camera");
  ExpectFailure("--camera track:nobody --out " + dir_ + "/cam.png",
                "no such body");
}

TEST_F(RenderCli, MontageCountZero) {
  ExpectFailure("--montage 0 --period 0.5 --out " + dir_ + "/m.png",
                "--montage 0");
  ExpectFailure("--strobe 0 --period 0.5 --out " + dir_ + "/s.png",
                "--strobe 0");
}

TEST_F(RenderCli, MontageWithoutPeriod) {
  ExpectFailure("--montage 4 --out " + dir_ + "/m.png", "--period");
}

TEST_F(RenderCli, UnwritableOutputPath) {
  ExpectFailure("--out " + dir_ + "/missing/dir/x.png", "cannot write");
  ExpectFailure("--montage 2 --period 0.1 --out /proc/finwing.png",
                "cannot write");
  ExpectFailure("--video " + dir_ + "/missing/v.mp4 --duration 0.1",
                "cannot write");
  ExpectFailure("--out " + dir_ + "/x.jpg", ".png");
}

TEST_F(RenderCli, GoodMontageWritesOneFile) {
  const Result r =
      Run("--montage 2 --period 0.1 --size 160x120 --out " + dir_ + "/ok.png");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ + "/ok.png"));
  EXPECT_EQ(Files(), 1);
}

}  // namespace
