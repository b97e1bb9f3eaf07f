#pragma once
// The weld segmentation network's inference (issue 19, seed 003 §2.1) through
// OpenCV DNN: the image -> the network's input (exactly as
// tools/segmentation/preprocess.py makes it for training: grey 8-bit, scaled
// by s = min(1, sqrt(kNetworkArea / (w h))) with INTER_AREA, padded on the
// right and bottom to multiples of 16 by repeating the last row and column, / 255) -> the weld probability at that
// scale -> bilinearly up to the image's size -> the mask (p >= threshold).
//
// The ROI: seed 003 finds it with a second network (YOLOv8, confidence > 0.85,
// the box enlarged by 5 %); here it is the bounding box of the mask's
// components that hold at least min_component_share of its pixels, enlarged
// by roi_margin of its size on each side; its confidence is the mean weld
// probability over the mask. One network instead of two: see
// algorithms/vision/README.md for why.
//
// The shipped network (resources/models/weld_unet.onnx, its provenance in
// weld_unet.json) is compiled in; a file given with --model replaces it.
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <string>

#include "algorithms/core/params.h"

namespace wb::vision {

constexpr int kNetworkArea = 768 * 480;
constexpr int kNetworkMultiple = 16;

struct WeldSegmenterOptions {
  double threshold = 0.5;             // probability for the mask
  double roi_margin = 0.05;           // seed 003: the box enlarged by 5 %
  double min_component_share = 0.02;  // smaller components are left out of the ROI and the mask
};

struct WeldSegmentation {
  cv::Mat probability;  // CV_32F, the image's size
  cv::Mat mask;         // CV_8U 0/255, the image's size
  cv::Rect roi;         // empty when no weld was found
  double confidence = 0;
  std::size_t mask_pixels = 0;
  cv::Size network_input;  // the padded input the network saw
  std::map<std::string, double> timing_ms;
};

// The network's input for `image` (CV_8UC1, CV_16UC1 or CV_8UC3): a 1 x 1 x H16 x W16 CV_32F blob;
// `scaled` receives the scaled image's size (the blob's top-left part).
cv::Mat weldNetworkInput(const cv::Mat& image, cv::Size* scaled = nullptr);
// The scaled size of a w x h image (as the Python: floor(x + 0.5)).
cv::Size weldNetworkScaledSize(cv::Size image);

const StageDecl& weldSegmenterDecl();
WeldSegmenterOptions weldSegmenterOptionsFrom(const nlohmann::json& validated);

class WeldSegmenter {
 public:
  // The shipped network.
  WeldSegmenter();
  // An ONNX file; InputError "<path>: ..." when it is missing, unreadable or not a network of the right form.
  explicit WeldSegmenter(const std::string& onnxPath);

  // The weld probability at the network's scale (CV_32F, the scaled size).
  cv::Mat networkOutput(const cv::Mat& image) const;
  WeldSegmentation segment(const cv::Mat& image, const WeldSegmenterOptions& options = {}) const;
  const std::string& source() const { return source_; }

 private:
  void check();
  // The probabilities of the scaled image's part of the padded input `blob`.
  cv::Mat forward(const cv::Mat& blob, cv::Size scaled) const;
  mutable cv::dnn::Net net_;
  std::string source_;
};

}  // namespace wb::vision
