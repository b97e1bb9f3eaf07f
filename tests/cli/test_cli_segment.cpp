// weldbench-cli segment (issue 19) on a bundled frame, and its bad inputs.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <opencv2/core/persistence.hpp>
#include <sstream>
#include <vector>

#include "tests/cli/cli_fixture.h"

namespace wb::test {
namespace {

const std::string kFrames = WB_SOURCE_DIR "/resources/samples/frames/";

TEST_F(CliTest, SegmentABundledFrame) {
  const std::string mask = p("mask.png");
  const auto j = json(cli("segment " + kFrames + "curved-vgroove_frame.png -o " + mask));
  for (const char* k : {"roi", "mask_pixels", "confidence", "timing_ms", "network_input", "model"})
    EXPECT_TRUE(j.contains(k)) << k;
  const cv::Mat m = cv::imread(mask, cv::IMREAD_UNCHANGED);
  const cv::Mat labels = cv::imread(kFrames + "curved-vgroove_frame_labels.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(m.empty());
  ASSERT_EQ(m.size(), labels.size());
  ASSERT_EQ(m.type(), CV_8UC1);
  EXPECT_EQ(static_cast<std::size_t>(cv::countNonZero(m)), j["mask_pixels"].get<std::size_t>());
  // The ROI holds the mask.
  const auto r = j["roi"];
  const cv::Rect roi(r[0].get<int>(), r[1].get<int>(), r[2].get<int>(), r[3].get<int>());
  EXPECT_EQ(cv::countNonZero(m(roi)), cv::countNonZero(m));
}

std::vector<std::vector<double>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) r.push_back(std::stod(f));
    rows.push_back(r);
  }
  return rows;
}

// With the frame: the skeleton's samples, their 3-D points (each projects back onto its sample through the
// intrinsics' K) and the ROI's cloud, all agreeing with the JSON.
TEST_F(CliTest, SegmentWithTheFrameWritesSkeletonPointsAndRoiCloud) {
  const std::string f = kFrames + "curved-vgroove_frame";
  const auto j = json(cli("segment " + f + ".png --cloud " + f + ".pcd --intrinsics " + f + ".yaml -o " + p("m.png") +
                          " --skeleton " + p("s.csv") + " --points " + p("p.csv") + " --roi-cloud " + p("roi.pcd")));
  const auto samples = readCsv(p("s.csv"));
  const auto points = readCsv(p("p.csv"));
  ASSERT_EQ(samples.size(), j["skeleton_points"].size());
  ASSERT_EQ(points.size(), j["points"].get<std::size_t>());
  ASSERT_EQ(samples.size(), 100u);  // seed 003's 100 samples, the default
  ASSERT_EQ(points.size() + j["no_depth"].get<std::size_t>(), samples.size());
  cv::FileStorage fs(f + ".yaml", cv::FileStorage::READ);
  cv::Mat K;
  fs["camera_matrix"] >> K;
  ASSERT_EQ(K.rows, 3);
  if (j["no_depth"].get<int>() == 0) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double x = points[i][0], y = points[i][1], z = points[i][2];
      EXPECT_NEAR(K.at<double>(0, 0) * x / z + K.at<double>(0, 2), samples[i][0], 1e-3) << i;
      EXPECT_NEAR(K.at<double>(1, 1) * y / z + K.at<double>(1, 2), samples[i][1], 1e-3) << i;
    }
  }
  // The ROI's cloud keeps the frame's grid (NaN outside the ROI); info counts its points.
  const auto info = json(cli("info " + p("roi.pcd")));
  EXPECT_EQ(info["points"].get<std::size_t>(), j["roi_points"].get<std::size_t>());
  EXPECT_GT(j["roi_points"].get<std::size_t>(), 0u);
}

TEST_F(CliTest, SegmentRefusesBadModelsAndImages) {
  const std::string mask = p("mask.png");
  const std::string image = kFrames + "pipe_frame.png";
  expectBadInput(cli("segment " + image + " --model " + p("none.onnx") + " -o " + mask), "none.onnx", mask);
  write("bad.onnx", "not a network");
  expectBadInput(cli("segment " + image + " --model " + p("bad.onnx") + " -o " + mask), "bad.onnx", mask);
  write("bad.png", "not an image");
  expectBadInput(cli("segment " + p("bad.png") + " -o " + mask), "bad.png", mask);
  expectBadInput(cli("segment " + image), "-o", "");
  expectBadInput(cli("segment " + image + " --weld-probability 2 -o " + mask), "--weld-probability", mask);
  expectBadInput(cli("segment " + image + " --points " + p("p.csv") + " -o " + mask), "--points needs --cloud", mask);
}

}  // namespace
}  // namespace wb::test
