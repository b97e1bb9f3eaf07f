#include "algorithms/vision/weld_segmenter.h"
#include "algorithms/core/stopwatch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "algorithms/core/error.h"

namespace wb::vision {

extern const char kShippedWeldModel[];
extern const std::size_t kShippedWeldModelSize;

namespace {

cv::Mat grey8(const cv::Mat& image) {
  cv::Mat g;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  } else if (image.type() == CV_8UC1) {
    g = image;
  } else if (image.type() == CV_16UC1) {
    image.convertTo(g, CV_8U, 1.0 / 257.0);
  } else {
    throw InputError("the segmentation network reads 8- or 16-bit grey or 8-bit colour images");
  }
  return g;
}

}  // namespace

cv::Size weldNetworkScaledSize(cv::Size image) {
  const double s =
      std::min(1.0, std::sqrt(static_cast<double>(kNetworkArea) / (static_cast<double>(image.width) * image.height)));
  return {std::max(1, static_cast<int>(std::floor(image.width * s + 0.5))),
          std::max(1, static_cast<int>(std::floor(image.height * s + 0.5)))};
}

cv::Mat weldNetworkInput(const cv::Mat& image, cv::Size* scaled) {
  if (image.empty()) throw InputError("the image is empty");
  const cv::Mat g = grey8(image);
  const cv::Size size = weldNetworkScaledSize(g.size());
  cv::Mat small;
  if (size == g.size())
    small = g;
  else
    cv::resize(g, small, size, 0, 0, cv::INTER_AREA);
  const int W16 = (size.width + kNetworkMultiple - 1) / kNetworkMultiple * kNetworkMultiple;
  const int H16 = (size.height + kNetworkMultiple - 1) / kNetworkMultiple * kNetworkMultiple;
  // The last row and column repeated: a zero border is an edge the network never saw in training.
  cv::Mat grown, padded;
  cv::copyMakeBorder(small, grown, 0, H16 - size.height, 0, W16 - size.width, cv::BORDER_REPLICATE);
  grown.convertTo(padded, CV_32F, 1.0 / 255.0);
  if (scaled) *scaled = size;
  const int dims[] = {1, 1, H16, W16};
  cv::Mat blob(4, dims, CV_32F);
  padded.copyTo(cv::Mat(H16, W16, CV_32F, blob.ptr<float>()));
  return blob;
}

const StageDecl& weldSegmenterDecl() {
  static const StageDecl d = [] {
    StageDecl s;
    s.type = "weld_segmenter";
    s.label = QT_TRANSLATE_NOOP("wb::Params", "Weld segmentation network");
    s.help = QT_TRANSLATE_NOOP("wb::Params",
                               "The weld's pixels found by a small U-Net trained on rendered frames (seed 003 §2.1), "
                               "its region of interest and confidence.");
    s.params.push_back(Param::real("weld_probability")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Mask probability"))
                           .range(0.01, 0.99)
                           .step(0.05)
                           .byDefault(0.5)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A pixel is weld where the network's probability is at least "
                                                   "this.")));
    s.params.push_back(Param::real("roi_margin")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "ROI margin"))
                           .range(0, 1)
                           .step(0.01)
                           .byDefault(0.05)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The region of interest is the mask's bounding box enlarged by "
                                                   "this share of its size on each side (seed 003: 5 %).")));
    s.params.push_back(Param::real("min_component_share")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Smallest mask part"))
                           .range(0, 1)
                           .step(0.01)
                           .byDefault(0.02)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Connected parts of the mask holding less than this share of its "
                                                   "pixels are dropped (specks of spatter or glare).")));
    return s;
  }();
  return d;
}

WeldSegmenterOptions weldSegmenterOptionsFrom(const nlohmann::json& v) {
  WeldSegmenterOptions o;
  o.threshold = v.at("weld_probability").get<double>();
  o.roi_margin = v.at("roi_margin").get<double>();
  o.min_component_share = v.at("min_component_share").get<double>();
  return o;
}

WeldSegmenter::WeldSegmenter() : source_("the shipped weld network") {
  try {
    net_ = cv::dnn::readNetFromONNX(kShippedWeldModel, kShippedWeldModelSize);
  } catch (const cv::Exception& e) {
    throwInput(source_, std::string("OpenCV DNN cannot read it: ") + e.what());
  }
  check();
}

WeldSegmenter::WeldSegmenter(const std::string& onnxPath) : source_(onnxPath) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(onnxPath, ec)) throwInput(onnxPath, "no such file");
  std::ifstream in(onnxPath, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throwInput(onnxPath, "cannot be read");
  if (bytes.empty()) throwInput(onnxPath, "the file is empty");
  try {
    net_ = cv::dnn::readNetFromONNX(bytes.data(), bytes.size());
  } catch (const cv::Exception&) {
    // OpenCV's message spans lines and names its own sources; ours names the file.
    throwInput(onnxPath, "not an ONNX network OpenCV DNN can read (corrupt, or an unsupported layer)");
  }
  check();
}

void WeldSegmenter::check() {
  if (net_.empty()) throwInput(source_, "the network has no layers");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  // One small input: the network must map 1 x 1 x H x W to 1 x 1 x H x W.
  const int dims[] = {1, 1, 32, 32};
  cv::Mat probe(4, dims, CV_32F, cv::Scalar(0.5));
  cv::Mat out;
  try {
    net_.setInput(probe);
    out = net_.forward();
  } catch (const cv::Exception&) {
    throwInput(source_, "the network does not run on a 1 x 1 x H x W grey image");
  }
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != 1 || out.size[2] != 32 || out.size[3] != 32)
    throwInput(source_, "the network's output is not one probability per input pixel");
}

cv::Mat WeldSegmenter::forward(const cv::Mat& blob, cv::Size scaled) const {
  net_.setInput(blob);
  const cv::Mat out = net_.forward();
  const cv::Mat prob(out.size[2], out.size[3], CV_32F, const_cast<float*>(out.ptr<float>()));
  return prob(cv::Rect(0, 0, scaled.width, scaled.height)).clone();
}

cv::Mat WeldSegmenter::networkOutput(const cv::Mat& image) const {
  cv::Size scaled;
  const cv::Mat blob = weldNetworkInput(image, &scaled);
  return forward(blob, scaled);
}

WeldSegmentation WeldSegmenter::segment(const cv::Mat& image, const WeldSegmenterOptions& o) const {
  WeldSegmentation r;
  auto t0 = std::chrono::steady_clock::now();
  cv::Size scaled;
  const cv::Mat blob = weldNetworkInput(image, &scaled);
  r.network_input = cv::Size(blob.size[3], blob.size[2]);
  r.timing_ms["preprocess"] = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  const cv::Mat small = forward(blob, scaled);
  r.timing_ms["network"] = msSince(t0);
  t0 = std::chrono::steady_clock::now();

  // Components at the network's scale (cheap), the small ones dropped.
  cv::Mat small_mask = small >= o.threshold;
  cv::Mat comp, stats, centroids;
  const int n = cv::connectedComponentsWithStats(small_mask, comp, stats, centroids, 8, CV_32S);
  int total = 0;
  for (int i = 1; i < n; ++i) total += stats.at<int>(i, cv::CC_STAT_AREA);
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(n), 0);
  cv::Rect box;
  double sum = 0;
  int kept = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < o.min_component_share * total) continue;
    keep[static_cast<std::size_t>(i)] = 1;
    const cv::Rect b(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                     stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    box = kept == 0 ? b : (box | b);
    kept += area;
  }
  for (int v = 0; v < small.rows; ++v) {
    const int* c = comp.ptr<int>(v);
    const float* p = small.ptr<float>(v);
    for (int u = 0; u < small.cols; ++u)
      if (keep[static_cast<std::size_t>(c[u])]) sum += p[u];
  }
  r.confidence = kept > 0 ? sum / kept : 0.0;

  // Up to the image's size; the mask where the kept components are (dilated by one
  // network pixel, so that the upsampled band's edges stay in).
  cv::resize(small, r.probability, image.size(), 0, 0, cv::INTER_LINEAR);
  cv::Mat keep_small(small.size(), CV_8U);
  for (int v = 0; v < small.rows; ++v) {
    const int* c = comp.ptr<int>(v);
    std::uint8_t* k = keep_small.ptr<std::uint8_t>(v);
    for (int u = 0; u < small.cols; ++u) k[u] = keep[static_cast<std::size_t>(c[u])] ? 255 : 0;
  }
  cv::dilate(keep_small, keep_small, cv::Mat());
  cv::Mat keep_full;
  cv::resize(keep_small, keep_full, image.size(), 0, 0, cv::INTER_NEAREST);
  r.mask = (r.probability >= o.threshold) & keep_full;
  r.mask_pixels = static_cast<std::size_t>(cv::countNonZero(r.mask));
  if (kept > 0 && r.mask_pixels > 0) {
    const double sx = static_cast<double>(image.cols) / scaled.width,
                 sy = static_cast<double>(image.rows) / scaled.height;
    const cv::Rect full(static_cast<int>(std::floor(box.x * sx)), static_cast<int>(std::floor(box.y * sy)),
                        static_cast<int>(std::ceil(box.width * sx)), static_cast<int>(std::ceil(box.height * sy)));
    const int mx = static_cast<int>(std::ceil(o.roi_margin * full.width));
    const int my = static_cast<int>(std::ceil(o.roi_margin * full.height));
    r.roi = cv::Rect(full.x - mx, full.y - my, full.width + 2 * mx, full.height + 2 * my) &
            cv::Rect(0, 0, image.cols, image.rows);
  }
  r.timing_ms["mask"] = msSince(t0);
  return r;
}

}  // namespace wb::vision
