// `finwing render` and `finwing assets` from the command line: on bad input
// one clear message naming the option or file, a non-zero exit and no output
// file left behind (not even a temporary); good input works end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out, err;
};

class RenderAssetsCli : public finwing::test::TempDirTest {
 protected:
  // `finwing ARGS`, stdout and stderr kept.
  Result Finwing(const std::string& args) const {
    const std::string out = dir_ + "/stdout.txt";
    const std::string err = dir_ + "/stderr.txt";
    const std::string cmd =
        std::string(FINWING_CLI) + " " + args + " >" + out + " 2>" + err;
    Result r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = Slurp(out);
    r.err = Slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }
  Result Run(const std::string& args) const {
    return Finwing("render " + Model() + " " + args);
  }
  static std::string Slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  static std::string Model() {
    return std::string(FINWING_MODELS_DIR) + "/bench_three_foils.xml";
  }
  void ExpectFailure(const std::string& args, const std::string& says,
                     int inputs = 0) {
    ExpectFinwingFailure("render " + Model() + " " + args, says, inputs);
  }
  // `inputs`: files the test itself put in the folder.
  void ExpectFinwingFailure(const std::string& args, const std::string& says,
                            int inputs = 0) {
    const Result r = Finwing(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.err.find(says), std::string::npos)
        << args << "\nstderr: " << r.err;
    // One message, not a cascade.
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
    EXPECT_EQ(Files(), inputs) << args << " left a file behind";
  }
};

TEST_F(RenderAssetsCli, RenderSizeBeyondTheOffscreenBuffer) {
  ExpectFailure("--size 5000x4000 --out " + dir_ + "/big.png",
                "off-screen buffer");
  ExpectFailure(
      "--size 5000x4000 --montage 2 --period 0.1 --out " + dir_ + "/big.png",
      "offwidth");
}

TEST_F(RenderAssetsCli, RenderUnknownCamera) {
  ExpectFailure("--camera nosuchcam --out " + dir_ + "/cam.png",
                "--camera nosuchcam: the model has no such camera");
  ExpectFailure("--camera track:nobody --out " + dir_ + "/cam.png",
                "no such body");
}

TEST_F(RenderAssetsCli, RenderMontageCountZero) {
  ExpectFailure("--montage 0 --period 0.5 --out " + dir_ + "/m.png",
                "--montage 0");
  ExpectFailure("--strobe 0 --period 0.5 --out " + dir_ + "/s.png",
                "--strobe 0");
}

TEST_F(RenderAssetsCli, RenderMontageWithoutPeriod) {
  ExpectFailure("--montage 4 --out " + dir_ + "/m.png", "--period");
}

TEST_F(RenderAssetsCli, RenderUnwritableOutputPath) {
  ExpectFailure("--out " + dir_ + "/missing/dir/x.png", "cannot write");
  ExpectFailure("--montage 2 --period 0.1 --out /proc/finwing.png",
                "cannot write");
  ExpectFailure("--video " + dir_ + "/missing/v.mp4 --duration 0.1",
                "cannot write");
  ExpectFailure("--out " + dir_ + "/x.jpg", ".png");
}

TEST_F(RenderAssetsCli, RenderGoodMontageWritesOneFile) {
  const Result r =
      Run("--montage 2 --period 0.1 --size 160x120 --out " + dir_ + "/ok.png");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ + "/ok.png"));
  EXPECT_EQ(Files(), 1);
}

// Ctrl-C stops a video with one message and keeps the complete segments;
// the same command then finishes it.
TEST_F(RenderAssetsCli, RenderVideoStoppedByCtrlCResumes) {
  const std::string video = dir_ + "/v.mp4";
  const std::string args = Model() + " --video " + video +
                           " --size 160x120 --duration 1 --slowdown 2 "
                           "--segment-frames 4 --quiet";
  const std::string script = std::string(FINWING_CLI) + " render " + args +
                             " 2>" + dir_ +
                             "/err.txt & pid=$!; "
                             "while [ ! -e " +
                             video +
                             ".parts/segment_000001.mp4 ]; do "
                             "kill -0 $pid 2>/dev/null || break; sleep 0.02; "
                             "done; kill -INT $pid; wait $pid";
  const int raw = std::system((script + " >/dev/null").c_str());
  const std::string err = Slurp(dir_ + "/err.txt");
  fs::remove(dir_ + "/err.txt");
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_NE(WEXITSTATUS(raw), 0) << "finished before Ctrl-C";
  EXPECT_NE(err.find("interrupted"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(video));
  EXPECT_TRUE(fs::exists(video + ".parts/segment_000000.mp4"));
  const Result r = Finwing("render " + args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("kept from an interrupted run"), std::string::npos)
      << r.out;
  EXPECT_EQ(Files(), 1);
}

TEST_F(RenderAssetsCli, AssetsGenerateConvertAndMeasure) {
  Result r = Finwing("assets foil --chord 0.2 --span 0.5 --naca 0012 --out " +
                     dir_ + "/fin.stl");
  ASSERT_EQ(r.status, 0) << r.err;
  r = Finwing("assets convert " + dir_ + "/fin.stl " + dir_ + "/fin.obj");
  ASSERT_EQ(r.status, 0) << r.err;
  r = Finwing("assets measure --json " + dir_ + "/fin.obj");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["span"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(j["mean_chord"].get<double>(), 0.2, 1e-6);
  EXPECT_NEAR(j["area"].get<double>(), 0.1, 1e-6);
  EXPECT_TRUE(j["closed"].get<bool>());
  r = Finwing("assets fish --length 1 --thickness 0.15 --out " + dir_ +
              "/body.obj");
  ASSERT_EQ(r.status, 0) << r.err;
  r = Finwing("assets measure " + dir_ + "/body.obj");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("planform area"), std::string::npos) << r.out;
  EXPECT_EQ(Files(), 3);
}

TEST_F(RenderAssetsCli, AssetsBadInput) {
  std::ofstream(dir_ + "/empty.stl").close();
  ExpectFinwingFailure("assets measure " + dir_ + "/empty.stl", "empty.stl", 1);
  std::ofstream(dir_ + "/book.obj")
      << "v 0 0 0\nv 0 0 1\nv 1 0 0\nv 0 1 0\nv -1 0 0\n"
         "f 1 2 3\nf 1 2 4\nf 1 2 5\n";
  ExpectFinwingFailure(
      "assets convert " + dir_ + "/book.obj " + dir_ + "/out.stl",
      "not a manifold", 2);
  ExpectFinwingFailure(
      "assets foil --chord 0.1 --span 0.1 --naca 12 --out " + dir_ + "/x.obj",
      "--naca 12", 2);
  ExpectFinwingFailure(
      "assets foil --chord 0.1 --span 0.1 --out " + dir_ + "/x.fbx",
      ".obj, .stl", 2);
  ExpectFinwingFailure(
      "assets fish --length 1 --thickness 0.1 --out " + dir_ + "/no/such/x.obj",
      "cannot write", 2);
}

}  // namespace
