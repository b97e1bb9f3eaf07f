// Frames, stereo pairs and organised clouds through the real weldbench-cli
// (issue 14 items 1-2). Images are made with OpenCV's cv::imwrite, YAML by hand.
#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/cli/cli_fixture.h"

namespace {

using wb::test::CliTest;
using wb::test::slurp;

std::string matrix(int rows, int cols, const std::string& data) {
  return "!!opencv-matrix\n   rows: " + std::to_string(rows) + "\n   cols: " + std::to_string(cols) +
         "\n   dt: d\n   data: [ " + data + " ]\n";
}

// 4 x 3 pixels, fx 500, fy 400, cx 1.5, cy 1, depth values in 0.5 mm.
const std::string kCamYaml = "%YAML:1.0\n---\ncamera_matrix: " + matrix(3, 3, "500, 0, 1.5, 0, 400, 1, 0, 0, 1") +
                             "distortion_coefficients: " + matrix(1, 5, "0, 0, 0, 0, 0") +
                             "image_width: 4\nimage_height: 3\ndepth_scale_mm: 0.5\n";

std::string stereoYaml(const std::string& R) {
  const std::string K = matrix(3, 3, "500, 0, 1.5, 0, 500, 1, 0, 0, 1"), D = matrix(1, 4, "0, 0, 0, 0");
  return "%YAML:1.0\n---\nimage_width: 4\nimage_height: 3\nK1: " + K + "D1: " + D + "K2: " + K + "D2: " + D +
         "R: " + R + "T: " + matrix(3, 1, "-120, 0, 0");
}

class CliFrames : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    write("cam.yaml", kCamYaml);
    ASSERT_TRUE(cv::imwrite(p("f.png"), cv::Mat(3, 4, CV_8UC1, cv::Scalar(7))));
    cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(2000));
    depth.at<std::uint16_t>(1, 2) = 0;  // no depth at (u 2, v 1)
    ASSERT_TRUE(cv::imwrite(p("f_depth.png"), depth));
  }
};

TEST_F(CliFrames, InfoOnAFrameFromADepthImage) {
  const auto j = json(cli("info --image " + p("f.png") + " --depth " + p("f_depth.png") + " --intrinsics " +
                          p("cam.yaml") + " --json -"));
  EXPECT_EQ(j["width"], 4);
  EXPECT_EQ(j["height"], 3);
  EXPECT_EQ(j["image_type"], "grey8");
  EXPECT_EQ(j["points"], 11);
  EXPECT_EQ(j["dropped"], 1);
  // Depth 2000 x 0.5 = 1000 mm; x = (u - 1.5) / 500 * 1000 for u = 0..3, y = (v - 1) / 400 * 1000 for v = 0..2.
  EXPECT_DOUBLE_EQ(j["bounds_min"][0].get<double>(), -3.0);
  EXPECT_DOUBLE_EQ(j["bounds_max"][0].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j["bounds_min"][1].get<double>(), -2.5);
  EXPECT_DOUBLE_EQ(j["bounds_max"][2].get<double>(), 1000.0);
}

TEST_F(CliFrames, DepthImageOfAnotherSize) {
  ASSERT_TRUE(cv::imwrite(p("small_depth.png"), cv::Mat(2, 4, CV_16UC1, cv::Scalar(2000))));
  const auto r = cli("info --image " + p("f.png") + " --depth " + p("small_depth.png") + " --intrinsics " +
                     p("cam.yaml") + " --json " + p("out.json"));
  expectBadInput(r, p("small_depth.png") + ": the depth image is 4 x 2 but the image", p("out.json"));
}

TEST_F(CliFrames, DepthImageOfTheWrongType) {
  const auto r = cli("info --image " + p("f.png") + " --depth " + p("f.png") + " --intrinsics " + p("cam.yaml") +
                     " --json " + p("out.json"));
  expectBadInput(r, p("f.png") + ": depth image is 8-bit unsigned, 1 channel", p("out.json"));
}

TEST_F(CliFrames, TruncatedImage) {
  const std::string png = slurp(p("f.png"));
  write("cut.png", png.substr(0, png.size() / 2));
  const auto r = cli("info --image " + p("cut.png") + " --depth " + p("f_depth.png") + " --intrinsics " +
                     p("cam.yaml") + " --json " + p("out.json"));
  expectBadInput(r, p("cut.png") + ": truncated PNG", p("out.json"));
}

// Issue 20 §5: libpng's own warnings never reach stderr. A gAMA chunk of gamma 0 (after IHDR, its CRC
// 0x8b25604d) made libpng print "libpng warning: gAMA: gamma value out of range"; the frame is read silently.
TEST_F(CliFrames, PngAncillaryChunkWarningsStayOffStderr) {
  const std::string png = slurp(p("f.png"));
  const std::string gama("\0\0\0\x04gAMA\0\0\0\0\x8b\x25\x60\x4d", 16);
  write("gamma.png", png.substr(0, 33) + gama + png.substr(33));
  const auto r = cli("info --image " + p("gamma.png") + " --depth " + p("f_depth.png") + " --intrinsics " +
                     p("cam.yaml") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["image_type"], "grey8");
  EXPECT_EQ(j["points"], 11);
}

TEST_F(CliFrames, IntrinsicsWithoutCameraMatrix) {
  std::string yaml = kCamYaml;
  yaml.replace(yaml.find("camera_matrix"), 13, "K");
  write("nok.yaml", yaml);
  const auto r = cli("info --image " + p("f.png") + " --depth " + p("f_depth.png") + " --intrinsics " + p("nok.yaml") +
                     " --json " + p("out.json"));
  expectBadInput(r, p("nok.yaml") + ": missing key camera_matrix", p("out.json"));
}

TEST_F(CliFrames, StereoPairAndAStereoYamlWithA2x2R) {
  ASSERT_TRUE(cv::imwrite(p("left.png"), cv::Mat(3, 4, CV_8UC1, cv::Scalar(1))));
  ASSERT_TRUE(cv::imwrite(p("right.png"), cv::Mat(3, 4, CV_8UC1, cv::Scalar(2))));
  write("stereo.yaml", stereoYaml(matrix(3, 3, "1, 0, 0, 0, 1, 0, 0, 0, 1")));
  const auto j = json(cli("info --left " + p("left.png") + " --right " + p("right.png") + " --stereo " +
                          p("stereo.yaml") + " --json -"));
  EXPECT_DOUBLE_EQ(j["baseline_mm"].get<double>(), 120.0);
  EXPECT_EQ(j["width"], 4);

  write("bad.yaml", stereoYaml(matrix(2, 2, "1, 0, 0, 1")));
  const auto r = cli("info --left " + p("left.png") + " --right " + p("right.png") + " --stereo " + p("bad.yaml") +
                     " --json " + p("out.json"));
  expectBadInput(r, p("bad.yaml") + ": R must be a 3 x 3 matrix, found 2 x 2", p("out.json"));
}

const std::string kMilk = std::string(WB_SHARED_DATASETS) + "/pcl/milk_cartoon_all_small_clorox.pcd";

TEST_F(CliTest, FilterKeepOrganizedWritesTheGrid) {
  ASSERT_TRUE(std::filesystem::exists(kMilk)) << "missing test data " << kMilk;
  const auto in = json(cli("info " + kMilk + " --json -"));
  EXPECT_EQ(in["organized"], true);
  EXPECT_EQ(in["width"], 640);
  EXPECT_EQ(in["height"], 480);
  const double zmid = 0.5 * (in["bounds_min"][2].get<double>() + in["bounds_max"][2].get<double>());
  write("near.json",
        R"({"version": 1, "stages": [{"type": "pass_through", "field": "z", "max": )" + std::to_string(zmid) + "}]}");
  const auto f = json(
      cli("filter " + kMilk + " --recipe " + p("near.json") + " -o " + p("near.pcd") + " --keep-organized --json -"));
  EXPECT_EQ(f["width"], 640);
  EXPECT_EQ(f["height"], 480);
  const auto out = json(cli("info " + p("near.pcd") + " --json -"));
  EXPECT_EQ(out["organized"], true);
  EXPECT_EQ(out["width"], 640);
  EXPECT_EQ(out["height"], 480);
  EXPECT_EQ(out["points"], f["points_out"]);
  EXPECT_LT(out["points"].get<std::size_t>(), in["points"].get<std::size_t>());
  EXPECT_EQ(out["dropped"].get<std::size_t>(), 640u * 480u - out["points"].get<std::size_t>());
  EXPECT_LE(out["bounds_max"][2].get<double>(), zmid);
  // The header says so (the file is written whole: WIDTH x HEIGHT records).
  const std::string bytes = slurp(p("near.pcd"));
  EXPECT_NE(bytes.find("\nWIDTH 640\nHEIGHT 480\n"), std::string::npos);
  EXPECT_NE(bytes.find("\nPOINTS 307200\n"), std::string::npos);

  // Without the flag the same recipe writes the dense list.
  json(cli("filter " + kMilk + " --recipe " + p("near.json") + " -o " + p("dense.pcd")));
  EXPECT_EQ(json(cli("info " + p("dense.pcd") + " --json -"))["organized"], false);
}

TEST_F(CliTest, FilterKeepOrganizedRefusesWhatHasNoGrid) {
  ASSERT_TRUE(std::filesystem::exists(kMilk)) << "missing test data " << kMilk;
  write("voxel.json", R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": 0.01}]})");
  expectBadInput(cli("filter " + kMilk + " --recipe " + p("voxel.json") + " -o " + p("o.pcd") + " --keep-organized"),
                 "stage 1 (voxel_grid) makes new points", p("o.pcd"));
  expectBadInput(cli("filter " + kMilk + " --recipe " + p("voxel.json") + " -o " + p("o.ply") + " --keep-organized"),
                 p("o.ply") + ": --keep-organized writes an organised PCD", p("o.ply"));
  json(cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("scan.pcd") + " --truth " + p("t.json")));
  write("all.json", R"({"version": 1, "stages": [{"type": "pass_through", "field": "z", "max": 1000}]})");
  expectBadInput(
      cli("filter " + p("scan.pcd") + " --recipe " + p("all.json") + " -o " + p("o.pcd") + " --keep-organized"),
      p("scan.pcd") + ": --keep-organized needs an organised cloud", p("o.pcd"));
}

// The seam from a stereo pair (seed 004 §3, DESIGN §4.1): the simulator's S seam, its points against the true curve
// in the left camera's frame; the accuracy itself is test_seam's (StereoSeamAccuracy).
TEST_F(CliTest, SeamFromAStereoPair) {
  std::filesystem::create_directories(dir_ / "pair");
  json(cli("simulate narrow-seam --path s_curve --seed 3 --stereo " + p("pair") + "/"));
  const auto truth = nlohmann::json::parse(slurp(dir_ / "pair" / "truth.json"));
  const std::string pair =
      " --left " + p("pair/left.png") + " --right " + p("pair/right.png") + " --stereo " + p("pair/stereo.yaml");
  for (const char* method : {"default", "paper004"}) {
    const auto j = json(cli("seam" + pair + " --method " + method + " -o " + p("seam.csv") + " --json -"));
    for (const char* k : {"points", "chains", "curve", "fit_rms_mm", "length_mm", "timing_ms", "matches"})
      EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["method"], method);
    ASSERT_FALSE(j["chains"].empty());
    EXPECT_EQ(j["chains"][0]["pixels"].size(), j["chains"][0]["length_px"].get<std::size_t>());
    EXPECT_EQ(j["curve"]["degree"], 3);
    EXPECT_GT(j["matches"].get<std::size_t>(), 1000u);  // the seam spans about 1000 rows, two edges each
    std::istringstream csv(slurp(p("seam.csv")));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "x,y,z");
    std::vector<std::array<double, 3>> pts;
    while (std::getline(csv, line)) {
      std::array<double, 3> q{};
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &q[0], &q[1], &q[2]), 3) << line;
      pts.push_back(q);
    }
    EXPECT_EQ(pts.size(), j["points"].get<std::size_t>());
    EXPECT_GT(pts.size(), 140u);  // 159 mm of seam, 1 mm apart
    for (const auto& q : pts) {
      double best = 1e9;
      for (const auto& c : truth["seams"][0]["points"])  // 0.05 mm apart
        best =
            std::min(best, std::hypot(q[0] - c[0].get<double>(), q[1] - c[1].get<double>(), q[2] - c[2].get<double>()));
      EXPECT_LT(best, 0.3) << method;
    }
    // In order along the seam: neighbours 1 mm apart.
    for (std::size_t i = 1; i < pts.size(); ++i)
      EXPECT_NEAR(std::hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1], pts[i][2] - pts[i - 1][2]), 1.0,
                  0.05);
  }

  // An ROI (left image pixels) round the middle of the seam: rows 300-800 of its true pixels, 25 px around.
  {
    const auto& seam = truth["seams"][0];
    double x0 = 1e9, x1 = -1, s0 = 1e9, s1 = -1;
    for (std::size_t i = 0; i < seam["pixels_left"].size(); ++i) {
      const double x = seam["pixels_left"][i][0].get<double>(), y = seam["pixels_left"][i][1].get<double>();
      if (y < 300 || y > 800) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x);
      s0 = std::min(s0, seam["points"][i][1].get<double>()), s1 = std::max(s1, seam["points"][i][1].get<double>());
    }
    const std::string roi = std::to_string(int(x0) - 25) + ",275," + std::to_string(int(x1 - x0) + 50) + ",550";
    const auto j = json(cli("seam" + pair + " --roi " + roi + " -o " + p("roi.csv") + " --json -"));
    // The seam's y (mm, along the plate) spans s1 - s0 between those rows; the found curve is at least that long
    // and shorter than the whole seam.
    EXPECT_GE(j["length_mm"].get<double>(), 0.95 * (s1 - s0));
    EXPECT_LE(j["length_mm"].get<double>(), 0.7 * 159);
  }

  // Seed 004's grey-level ROI (§3.1.2) on the left image taken again at high exposure: it holds every visible
  // true seam pixel, and the seam found in it is the whole seam's.
  {
    std::filesystem::create_directories(dir_ / "bright");
    json(cli("simulate narrow-seam --path s_curve --seed 3 --exposure 2.5 --stereo " + p("bright") + "/"));
    const auto j = json(
        cli("seam" + pair + " --roi grey --roi-image " + p("bright/left.png") + " -o " + p("grey.csv") + " --json -"));
    const auto& roi = j["roi"];
    ASSERT_EQ(roi.size(), 4u);
    const cv::Rect r(roi[0].get<int>(), roi[1].get<int>(), roi[2].get<int>(), roi[3].get<int>());
    EXPECT_LT(r.area(), 827 * 1133);
    const auto& seam = truth["seams"][0];
    for (std::size_t i = 0; i < seam["pixels_left"].size(); ++i)
      if (seam["visible_left"][i].get<int>())
        EXPECT_TRUE(r.contains(cv::Point(int(std::lround(seam["pixels_left"][i][0].get<double>())),
                                         int(std::lround(seam["pixels_left"][i][1].get<double>())))))
            << i;
    EXPECT_GE(j["length_mm"].get<double>(), 0.9 * 159);
  }

  // Bad inputs: exit 2, one line naming the file and the problem, no output.
  expectBadInput(cli("seam" + pair + " --roi grey:300 -o " + p("a.csv")), "not a grey threshold", p("a.csv"));
  expectBadInput(cli("seam" + pair + " --roi-image " + p("bright/left.png") + " -o " + p("a.csv")), "needs --roi grey",
                 p("a.csv"));
  expectBadInput(cli("seam" + pair + " --roi 0,0,40,40 --roi-image " + p("bright/left.png") + " -o " + p("a.csv")),
                 "--roi grey", p("a.csv"));
  expectBadInput(cli("seam" + pair + " --roi grey:0 -o " + p("a.csv")), "not a grey threshold", p("a.csv"));
  expectBadInput(cli("seam" + pair + " --roi 0,0,40,40 -o " + p("a.csv")),
                 p("pair/left.png") + ": no seam in the region of interest", p("a.csv"));
  expectBadInput(cli("seam" + pair + " --roi 800,0,100,40 -o " + p("a.csv")), "not inside the 827 x 1133 image",
                 p("a.csv"));
  const std::string yaml = slurp(dir_ / "pair" / "stereo.yaml");
  const auto t = yaml.find("T: !!opencv-matrix");
  ASSERT_NE(t, std::string::npos);
  write("zero.yaml", yaml.substr(0, t) + "T: " + matrix(3, 1, "0, 0, 0"));
  expectBadInput(cli("seam --left " + p("pair/left.png") + " --right " + p("pair/right.png") + " --stereo " +
                     p("zero.yaml") + " -o " + p("a.csv")),
                 p("zero.yaml") + ": the baseline |T| is zero", p("a.csv"));
  expectBadInput(cli("seam" + pair + " --method paper001 -o " + p("a.csv")), "method", p("a.csv"));
  expectBadInput(cli("seam" + pair + " --image " + p("pair/left.png") + " -o " + p("a.csv")), "not both", p("a.csv"));
  expectBadInput(cli("seam --left " + p("pair/left.png") + " --stereo " + p("pair/stereo.yaml") + " -o " + p("a.csv")),
                 "--right", p("a.csv"));
}

}  // namespace
