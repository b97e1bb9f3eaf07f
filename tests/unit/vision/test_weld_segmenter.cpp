// The segmentation network's inference (issue 19): the input exactly as the
// training script makes it (hand-computed sizes and values), the shipped
// network's output against the Python (torch) output on the same images
// (resources/models/weld_unet_reference.json, written by
// tools/segmentation/train.py), and bad model files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/core/error.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/vision/frame_io.h"
#include "algorithms/vision/weld_segmenter.h"

namespace {

using namespace wb::vision;
namespace fs = std::filesystem;
const std::string kModels = WB_SOURCE_DIR "/resources/models/";

TEST(WeldNetworkInput, ScaledPaddedAndDividedBy255) {
  // 1000 x 600: s = sqrt(768 * 480 / 600000) = 0.783836..., 783.84 -> 784 and 470.30 -> 470;
  // padded to 784 x 480 (multiples of 16).
  cv::Mat image(600, 1000, CV_8U, cv::Scalar(200));
  cv::Size scaled;
  const cv::Mat blob = weldNetworkInput(image, &scaled);
  EXPECT_EQ(scaled, cv::Size(784, 470));
  ASSERT_EQ(blob.dims, 4);
  EXPECT_EQ(blob.size[0], 1);
  EXPECT_EQ(blob.size[1], 1);
  EXPECT_EQ(blob.size[2], 480);
  EXPECT_EQ(blob.size[3], 784);
  const cv::Mat plane(480, 784, CV_32F, const_cast<float*>(blob.ptr<float>()));
  EXPECT_NEAR(plane.at<float>(0, 0), 200.0f / 255.0f, 1e-6);
  EXPECT_NEAR(plane.at<float>(469, 783), 200.0f / 255.0f, 1e-6);
  EXPECT_NEAR(plane.at<float>(479, 783), 200.0f / 255.0f, 1e-6);  // the padding repeats the last row
  cv::Mat ramp(600, 1000, CV_8U);
  for (int v = 0; v < 600; ++v) ramp.row(v).setTo(v < 599 ? 0 : 255);  // a bright last row
  const cv::Mat rb = weldNetworkInput(ramp);
  const cv::Mat rp(480, 784, CV_32F, const_cast<float*>(rb.ptr<float>()));
  // INTER_AREA: scaled row 469 covers source rows 598.72-600 (600 / 470 = 1.2766 rows each), 1 / 1.2766 = 0.783
  // of it the bright row 599: 0.783 * 255 = 199.7 -> 200.
  EXPECT_NEAR(rp.at<float>(469, 10), 200.0f / 255.0f, 1.5f / 255.0f);
  EXPECT_EQ(rp.at<float>(479, 10), rp.at<float>(469, 10));
  EXPECT_EQ(rp.at<float>(0, 10), 0.0f);
}

TEST(WeldNetworkInput, SmallImagesAreNotEnlarged) {
  cv::Mat image(100, 50, CV_8U, cv::Scalar(51));
  cv::Size scaled;
  const cv::Mat blob = weldNetworkInput(image, &scaled);
  EXPECT_EQ(scaled, cv::Size(50, 100));
  EXPECT_EQ(blob.size[2], 112);
  EXPECT_EQ(blob.size[3], 64);
  for (std::size_t i = 0; i < blob.total(); ++i) ASSERT_NEAR(blob.ptr<float>()[i], 0.2f, 1e-6) << i;
}

TEST(WeldNetworkInput, SixteenBitAndColourBecomeEightBitGrey) {
  cv::Mat grey16(40, 40, CV_16U, cv::Scalar(257 * 100));  // 100 in 8 bits
  EXPECT_NEAR(weldNetworkInput(grey16).ptr<float>()[0], 100.0f / 255.0f, 1e-6);
  cv::Mat colour(40, 40, CV_8UC3, cv::Scalar(0, 0, 255));  // pure red (BGR): 0.299 * 255 = 76.2 -> 76
  EXPECT_NEAR(weldNetworkInput(colour).ptr<float>()[0], 76.0f / 255.0f, 1e-6);
  EXPECT_THROW(weldNetworkInput(cv::Mat(10, 10, CV_32F)), wb::InputError);
  EXPECT_THROW(weldNetworkInput(cv::Mat()), wb::InputError);
}

TEST(WeldSegmenter, ShippedNetworkMatchesTorchOnTheReferenceImages) {
  std::ifstream in(kModels + "weld_unet_reference.json");
  ASSERT_TRUE(in.good());
  const auto ref = nlohmann::json::parse(in);
  ASSERT_FALSE(ref["references"].empty());
  const WeldSegmenter net;
  for (const auto& r : ref["references"]) {
    // A bundled image, or a validation frame rendered again from its options (deterministic).
    const bool rendered = r.contains("render");
    const std::string path =
        rendered ? r["render"]["name"].get<std::string>() : kModels + r["image"].get<std::string>();
    SCOPED_TRACE(path);
    const cv::Mat image =
        rendered ? wb::simulateFrame(r["render"]["shape"].get<std::string>(), r["render"]["params"]).frame.image
                 : readImage(path);
    cv::Size scaled;
    const cv::Mat blob = weldNetworkInput(image, &scaled);
    EXPECT_EQ(scaled.width, r["scaled_size"][0].get<int>());
    EXPECT_EQ(scaled.height, r["scaled_size"][1].get<int>());
    EXPECT_EQ(blob.size[3], r["input_size"][0].get<int>());
    EXPECT_EQ(blob.size[2], r["input_size"][1].get<int>());
    // The same pixels in (a sum over up to ~400k values, in double on both sides).
    double sum = 0;
    for (std::size_t i = 0; i < blob.total(); ++i) sum += blob.ptr<float>()[i];
    // numpy divides in float32, convertTo multiplies by 1/255 in double and rounds: each value may differ
    // by one float rounding (6e-8 of at most 1).
    EXPECT_NEAR(sum, r["input_sum"].get<double>(), 6e-8 * static_cast<double>(blob.total()));
    const cv::Mat prob = net.networkOutput(image);
    double worst = 0;
    for (const auto& s : r["samples"]) {
      const int u = s[0].get<int>(), v = s[1].get<int>();
      worst = std::max(worst, std::abs(prob.at<float>(v, u) - s[2].get<double>()));
    }
    EXPECT_LE(worst, 1e-4) << r["samples"].size() << " samples";
  }
}

class BadModel : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wb_bad_model_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  void expectRefused(const std::string& path, const std::string& what) {
    try {
      WeldSegmenter net(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const wb::InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  fs::path dir_;
};

TEST_F(BadModel, MissingEmptyCorruptAndTruncatedFilesAreRefusedByName) {
  expectRefused((dir_ / "none.onnx").string(), "no such file");
  expectRefused(write("empty.onnx", ""), "empty");
  expectRefused(write("text.onnx", "this is not a network\n"), "not an ONNX network");
  std::ifstream in(kModels + "weld_unet.onnx", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  expectRefused(write("half.onnx", bytes.substr(0, bytes.size() / 2)), "not an ONNX network");
  // The shipped file itself is accepted.
  EXPECT_NO_THROW(WeldSegmenter(kModels + "weld_unet.onnx"));
}

}  // namespace
