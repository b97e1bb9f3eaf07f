// weldbench-cli segment (issue 19) on a bundled frame, and its bad inputs.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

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
}

}  // namespace
}  // namespace wb::test
