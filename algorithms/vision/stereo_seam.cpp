#include "algorithms/vision/stereo_seam.h"
#include "algorithms/core/robust_stats.h"
#include "algorithms/core/stopwatch.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "algorithms/core/error.h"
#include "algorithms/vision/seam_lift.h"

namespace wb::vision {
namespace {

using Eigen::Vector3d;

// A CV_32F image for Eq. 7's windows of (2 half + 1)^2 pixels. The windows' means and deviations are summed
// where a match needs them (along the searched part of a row) rather than box-filtered over the whole image:
// a seam's few thousand chain pixels need a sliver of it, and the box filters cost more than all the matching.
struct NccImage {
  cv::Mat image;  // CV_32F
  int half = 0;
};
NccImage nccImage(const cv::Mat& image, int half) {
  NccImage n;
  if (image.type() == CV_32F)
    n.image = image;  // shared, read only
  else
    image.convertTo(n.image, CV_32F);
  n.half = half;
  return n;
}

// NCC of a's window at p against b's at (p.x - sign d, p.y), d = dmin..dmax (index d - dmin).
std::vector<float> nccRow(const NccImage& a, const NccImage& b, cv::Point p, int dmin, int dmax, int sign) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int half = a.half;
  std::vector<float> out(static_cast<std::size_t>(std::max(0, dmax - dmin + 1)), nan);
  const int cols = a.image.cols, rows = a.image.rows;
  if (out.empty() || p.x - half < 0 || p.y - half < 0 || p.x + half >= cols || p.y + half >= rows ||
      p.y + half >= b.image.rows)
    return out;
  const int side = 2 * half + 1;
  const double n = double(side) * side;
  // a's window: its mean and deviation.
  double sa = 0, ssa = 0;
  for (int r = -half; r <= half; ++r) {
    const float* ra = a.image.ptr<float>(p.y + r) + p.x;
    for (int c = -half; c <= half; ++c) sa += ra[c], ssa += double(ra[c]) * ra[c];
  }
  const float meanA = float(sa / n), sdA = float(std::sqrt(std::max(0.0, ssa / n - (sa / n) * (sa / n))));
  if (sdA < 1e-2f) return out;
  // Centres in b: x = p.x - sign d over the range, clipped to where the window fits.
  int x0 = sign > 0 ? p.x - dmax : p.x + dmin, x1 = sign > 0 ? p.x - dmin : p.x + dmax;
  x0 = std::max(x0, half), x1 = std::min(x1, b.image.cols - 1 - half);
  if (x0 > x1) return out;
  const int m = x1 - x0 + 1;
  std::vector<float> acc(static_cast<std::size_t>(m), 0.0f);
  // b's column sums over the window's rows, for the columns the windows at x0 .. x1 cover.
  std::vector<double> colSum(static_cast<std::size_t>(m + 2 * half), 0.0), colSq(colSum.size(), 0.0);
  for (int r = -half; r <= half; ++r) {
    const float* ra = a.image.ptr<float>(p.y + r) + p.x;
    const float* rb = b.image.ptr<float>(p.y + r) + x0;
    for (int c = -half; c <= half; ++c) {
      const float va = ra[c];
      const float* __restrict q = rb + c;
      float* __restrict out = acc.data();
      for (int k = 0; k < m; ++k) out[k] += va * q[k];
    }
    const float* rbw = rb - half;
    for (std::size_t k = 0; k < colSum.size(); ++k) colSum[k] += rbw[k], colSq[k] += double(rbw[k]) * rbw[k];
  }
  double sb = 0, ssb = 0;
  for (int k = 0; k < side - 1; ++k) sb += colSum[std::size_t(k)], ssb += colSq[std::size_t(k)];
  for (int k = 0; k < m; ++k) {
    // The window at x0 + k spans columns k .. k + 2 half of the sums.
    sb += colSum[std::size_t(k + side - 1)], ssb += colSq[std::size_t(k + side - 1)];
    const double meanB = sb / n, sdB = std::sqrt(std::max(0.0, ssb / n - meanB * meanB));
    sb -= colSum[std::size_t(k)], ssb -= colSq[std::size_t(k)];
    if (sdB < 1e-2) continue;
    const float v = float((acc[static_cast<std::size_t>(k)] / n - meanA * meanB) / (sdA * sdB));
    const int x = x0 + k, d = sign > 0 ? p.x - x : x - p.x;
    out[static_cast<std::size_t>(d - dmin)] = std::clamp(v, -1.0f, 1.0f);
  }
  return out;
}

struct Best {
  bool ok = false;
  int d = 0;
  float score = 0;
};
Best bestOf(const std::vector<float>& s, int dmin) {
  Best b;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::isfinite(s[i]) && (!b.ok || s[i] > b.score)) b.ok = true, b.d = dmin + int(i), b.score = s[i];
  return b;
}

// Sub-pixel offset of a parabola's vertex through (-1, a), (0, b), (1, c).
double parabola(double a, double b, double c) {
  const double den = a - 2 * b + c;
  if (!(std::abs(den) > 1e-12)) return 0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

// The dark line's centre on row y near x (sub-pixel), or NaN.
double lineCentre(const cv::Mat& smooth, int x, int y, int width, double contrast) {
  const float* row = smooth.ptr<float>(y);
  const int w = smooth.cols, h = std::max(1, width / 2);
  int m = -1;
  for (int i = std::max(1, x - h); i <= std::min(w - 2, x + h); ++i)
    if (m < 0 || row[i] < row[m]) m = i;
  if (m < 0 || m == std::max(1, x - h) || m == std::min(w - 2, x + h)) return std::nan("");
  float left = row[m], right = row[m];
  for (int i = std::max(0, m - width); i < m; ++i) left = std::max(left, row[i]);
  for (int i = m + 1; i <= std::min(w - 1, m + width); ++i) right = std::max(right, row[i]);
  if (std::min(left, right) - row[m] < contrast) return std::nan("");
  return m + parabola(row[m - 1], row[m], row[m + 1]);
}

}  // namespace

const StageDecl& stereoSeamDecl() {
  static const StageDecl d = [] {
    const StageDecl& mono = monoSeamDecl();
    StageDecl s;
    s.type = "stereo_seam";
    s.label = QT_TRANSLATE_NOOP("wb::Params", "Seam from a stereo pair");
    s.help = QT_TRANSLATE_NOOP("wb::Params",
                               "Rectification, edge chains, sparse NCC matching along the rows, triangulation, "
                               "point filtering and a B-spline (seed 004 §3).");
    s.params.push_back(
        Param::choice("method", {"default", "paper004"})
            .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
            .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Default"), QT_TRANSLATE_NOOP("wb::Params", "NCC matching")})
            .help(QT_TRANSLATE_NOOP("wb::Params",
                                    "default: matches off the chain's median disparity dropped, the "
                                    "dark line's centre triangulated; paper004: seed 004's rules "
                                    "(lowest cost per row of a chain, each right pixel once).")));
    for (const char* k :
         {"sigma_px", "low_gradient", "high_gradient", "link_dx_px", "link_dy_px", "link_angle_deg", "min_chain_px"})
      s.params.push_back(Param::from(mono.at(k)));
    s.params.push_back(Param::real("min_depth_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Nearest depth"))
                           .unit("mm")
                           .range(1, 1e6)
                           .byDefault(150)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The seam is no nearer to the left camera than this: the "
                                                   "largest disparity searched.")));
    s.params.push_back(Param::real("max_depth_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Farthest depth"))
                           .unit("mm")
                           .range(1, 1e6)
                           .byDefault(1500)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The seam is no farther from the left camera than this: the "
                                                   "smallest disparity searched.")));
    s.params.push_back(Param::integer("ncc_window_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Matching window"))
                           .unit("px")
                           .range(3, 101)
                           .byDefault(15)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Side of the square window of the NCC (seed 004 Eq. 7); an even "
                                                   "value is taken one larger.")));
    s.params.push_back(Param::real("min_ncc")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Smallest correlation"))
                           .range(-1, 1)
                           .byDefault(0.6)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "A best match with a lower NCC is no match.")));
    s.params.push_back(Param::real("lr_tolerance_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Left-right tolerance"))
                           .unit("px")
                           .range(0, 100)
                           .byDefault(1)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The right pixel's best match back in the left image lies at "
                                                   "most this far from the left pixel.")));
    s.params.push_back(
        Param::integer("line_width_px")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Seam line width"))
            .unit("px")
            .range(2, 200)
            .byDefault(8)
            .help(QT_TRANSLATE_NOOP("wb::Params", "The seam's dark line is narrower than this along an image row.")));
    s.params.push_back(Param::real("min_line_contrast")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Seam line contrast"))
                           .range(0, 1e5)
                           .byDefault(15)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The row's grey value rises by at least this on both sides of "
                                                   "the seam's dark line.")));
    s.params.push_back(Param::real("max_disparity_dev_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Largest disparity deviation"))
                           .unit("px")
                           .range(0, 1000, Bound::Exclusive)
                           .byDefault(1)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "default: a match farther than this from the median disparity "
                                                   "of its neighbours along the chain is dropped.")));
    for (const char* k : {"max_deviation_mm", "max_gap_mm", "spacing_mm"}) s.params.push_back(Param::from(mono.at(k)));
    return s;
  }();
  return d;
}

StereoSeamOptions stereoSeamOptionsFrom(const nlohmann::json& p, const nlohmann::json& fitValidated) {
  StereoSeamOptions o;
  o.method = p["method"].get<std::string>() == "paper004" ? StereoSeamMethod::Paper004 : StereoSeamMethod::Default;
  edgeChainOptionsFrom(p, o.edges, o.chains);
  o.min_depth_mm = p["min_depth_mm"].get<double>();
  o.max_depth_mm = p["max_depth_mm"].get<double>();
  o.ncc_window_px = p["ncc_window_px"].get<int>();
  o.min_ncc = p["min_ncc"].get<double>();
  o.lr_tolerance_px = p["lr_tolerance_px"].get<double>();
  o.line_width_px = p["line_width_px"].get<int>();
  o.min_line_contrast = p["min_line_contrast"].get<double>();
  o.max_disparity_dev_px = p["max_disparity_dev_px"].get<double>();
  o.max_deviation_mm = p["max_deviation_mm"].get<double>();
  o.max_gap_mm = p["max_gap_mm"].get<double>();
  o.spacing_mm = p["spacing_mm"].get<double>();
  o.fit = traj::bsplineFitOptionsFrom(fitValidated);
  return o;
}

namespace {
// The last calibration's rectification: a cell's pair keeps its calibration from one part to the next, and
// initUndistortRectifyMap over both images costs more than the matching (about 20 ms a megapixel pair).
struct RectificationCache {
  std::mutex mutex;
  bool valid = false;
  StereoCalibration calibration;
  cv::Size size;
  Rectification rectification;
};
bool sameCalibration(const StereoCalibration& a, const StereoCalibration& b) {
  auto same = [](const CameraIntrinsics& x, const CameraIntrinsics& y) {
    return x.K == y.K && x.distortion == y.distortion && x.width == y.width && x.height == y.height;
  };
  return same(a.left, b.left) && same(a.right, b.right) && a.R == b.R && a.T == b.T;
}
Rectification computeRectification(const StereoCalibration& c, cv::Size size, const std::string& source);
}  // namespace

Rectification rectifyStereo(const StereoCalibration& c, cv::Size size, const std::string& source) {
  static RectificationCache cache;
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    if (cache.valid && cache.size == size && sameCalibration(cache.calibration, c)) return cache.rectification;
  }
  Rectification r = computeRectification(c, size, source);
  std::lock_guard<std::mutex> lock(cache.mutex);
  cache.valid = true, cache.size = size, cache.calibration = c, cache.rectification = r;
  return r;
}

namespace {
Rectification computeRectification(const StereoCalibration& c, cv::Size size, const std::string& source) {
  const double b = c.T.norm();
  if (!(b > 1e-6)) throwInput(source, "the baseline |T| is zero: the pair cannot be rectified");
  if (std::abs(c.T.x()) < std::max(std::abs(c.T.y()), std::abs(c.T.z())))
    throwInput(source, "the baseline T = (" + std::to_string(c.T.x()) + ", " + std::to_string(c.T.y()) + ", " +
                           std::to_string(c.T.z()) +
                           ") mm is not mostly along x: rows of the rectified pair would not be its epipolar lines");
  if (c.T.x() > 0)
    throwInput(source, "T's x is positive: the right camera is to the left of the left one (swap the images)");
  cv::Mat K1, D1, K2, D2, R, T;
  K1 = cv::Mat(3, 3, CV_64F), K2 = cv::Mat(3, 3, CV_64F), R = cv::Mat(3, 3, CV_64F), T = cv::Mat(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    T.at<double>(i) = c.T(i);
    for (int j = 0; j < 3; ++j)
      R.at<double>(i, j) = c.R(i, j), K1.at<double>(i, j) = c.left.K(i, j), K2.at<double>(i, j) = c.right.K(i, j);
  }
  if (!c.left.distortion.empty()) D1 = cv::Mat(c.left.distortion, true);
  if (!c.right.distortion.empty()) D2 = cv::Mat(c.right.distortion, true);
  Rectification r;
  cv::stereoRectify(K1, D1, K2, D2, size, R, T, r.R1, r.R2, r.P1, r.P2, r.Q, cv::CALIB_ZERO_DISPARITY, -1, size);
  r.focal_px = r.P1.at<double>(0, 0);
  r.baseline_mm = -r.P2.at<double>(0, 3) / r.P2.at<double>(0, 0);
  r.doffs_px = r.P1.at<double>(0, 2) - r.P2.at<double>(0, 2);
  if (!cv::checkRange(r.Q) || !(r.baseline_mm > 0) || std::abs(r.P2.at<double>(1, 3)) > 1e-9 * b)
    throwInput(source, "cv::stereoRectify gives no horizontal rectification for this calibration");
  cv::initUndistortRectifyMap(K1, D1, r.R1, r.P1, size, CV_32FC1, r.map1x, r.map1y);
  cv::initUndistortRectifyMap(K2, D2, r.R2, r.P2, size, CV_32FC1, r.map2x, r.map2y);
  return r;
}
}  // namespace

std::vector<float> nccAlongRow(const cv::Mat& left, const cv::Mat& right, cv::Point p, int dmin, int dmax, int half) {
  return nccRow(nccImage(left, half), nccImage(right, half), p, dmin, dmax, +1);
}

Vector3d triangulateRectified(const cv::Mat& Q, double u, double v, double d) {
  Eigen::Vector4d x(u, v, d, 1), X;
  for (int i = 0; i < 4; ++i)
    X(i) =
        Q.at<double>(i, 0) * x(0) + Q.at<double>(i, 1) * x(1) + Q.at<double>(i, 2) * x(2) + Q.at<double>(i, 3) * x(3);
  return X.head<3>() / X(3);
}

StereoSeam findStereoSeam(const StereoPair& pair, const StereoSeamOptions& options, const std::string& source,
                          const std::string& calibrationSource) {
  StereoSeam out;
  auto t = std::chrono::steady_clock::now();
  if (!(options.min_depth_mm < options.max_depth_mm)) throwInput(source, "min_depth_mm must be less than max_depth_mm");
  if (pair.left.size() != pair.right.size())
    throwInput(source, "the left and right images differ in size: the pair cannot be rectified");
  const cv::Size size = pair.left.size();
  const Rectification rect =
      rectifyStereo(pair.calibration, size, calibrationSource.empty() ? source : calibrationSource);
  cv::Mat left, right;
  cv::remap(greyFloat(pair.left), left, rect.map1x, rect.map1y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::remap(greyFloat(pair.right), right, rect.map2x, rect.map2y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  const double fb = rect.focal_px * rect.baseline_mm;
  out.min_disparity_px = std::max(1, static_cast<int>(std::floor(fb / options.max_depth_mm + rect.doffs_px)) - 1);
  out.max_disparity_px =
      std::min(size.width - 1, static_cast<int>(std::ceil(fb / options.min_depth_mm + rect.doffs_px)) + 1);
  if (out.min_disparity_px > out.max_disparity_px)
    throwInput(source, "the depth range " + std::to_string(options.min_depth_mm) + "-" +
                           std::to_string(options.max_depth_mm) + " mm gives no disparity inside the image");
  // The ROI of the original left image, in the rectified one.
  cv::Rect roi(0, 0, size.width, size.height);
  if (!options.chains.roi.empty()) {
    cv::Mat mask = cv::Mat::zeros(size, CV_8U), rmask;
    mask(options.chains.roi & roi).setTo(255);
    cv::remap(mask, rmask, rect.map1x, rect.map1y, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    roi = cv::boundingRect(rmask);
    if (roi.empty()) throwInput(source, "the region of interest lies outside the rectified left image");
  }
  out.timing_ms["rectify"] = lapMs(t);

  const int margin = static_cast<int>(std::ceil(4 * options.edges.sigma_px)) + 3;
  const cv::Rect crop = cv::Rect(roi.x - margin, roi.y - margin, roi.width + 2 * margin, roi.height + 2 * margin) &
                        cv::Rect(0, 0, size.width, size.height);
  ChainOptions chainOptions = options.chains;
  chainOptions.roi = roi - crop.tl();
  // The crop smoothed once, for the edges and for the dark line's centre.
  cv::Mat smooth;
  if (options.edges.sigma_px > 0)
    cv::GaussianBlur(left(crop), smooth, cv::Size(0, 0), options.edges.sigma_px, options.edges.sigma_px,
                     cv::BORDER_REPLICATE);
  else
    smooth = left(crop).clone();
  EdgeOptions edgeOptions = options.edges;
  edgeOptions.sigma_px = 0;  // smoothed already
  EdgeMap map = detectEdges(smooth, edgeOptions);
  out.timing_ms["edges"] = lapMs(t);
  // Only edge pixels beside a narrow dark line are chained: a plate's border (dark on one side) is not, and
  // so cannot join the seam's edges where they meet it.
  cv::Mat centre(size, CV_64F, cv::Scalar(std::nan("")));
  std::size_t edgePixels = 0;
  for (int y = 0; y < map.edges.rows; ++y) {
    auto* e = map.edges.ptr<std::uint8_t>(y);
    for (int x = 0; x < map.edges.cols; ++x) {
      if (!e[x]) continue;
      ++edgePixels;
      const double c = lineCentre(smooth, x, y, options.line_width_px, options.min_line_contrast);
      if (std::isfinite(c))
        centre.at<double>(y + crop.y, x + crop.x) = c + crop.x;
      else
        e[x] = 0;
    }
  }
  std::vector<EdgeChain> chains = linkEdgeChains(map.edges, map.direction_deg, chainOptions);
  for (EdgeChain& c : chains)
    for (cv::Point& p : c.pixels) p += crop.tl();
  out.candidate_chains = chains.size();
  out.timing_ms["chains"] = lapMs(t);
  if (edgePixels == 0) throwInput(source, "no edge pixel in the region of interest");
  if (chains.empty())
    throwInput(source, "no seam in the region of interest: no chain of at least " +
                           std::to_string(options.chains.min_length_px) + " edge pixels beside a narrow dark line");

  struct Candidate {
    std::size_t chain, index;
    double centre, d, cost;
    int xr;
    bool ok;
  };
  std::vector<std::vector<Candidate>> perChain;
  for (EdgeChain& chain : chains) {
    std::vector<Candidate> cs(chain.length());
    for (std::size_t i = 0; i < chain.length(); ++i)
      cs[i] = {perChain.size(), i, centre.at<double>(chain.pixels[i]), 0, 2, 0, false};
    perChain.push_back(std::move(cs));
    out.chains.push_back(std::move(chain));
  }

  // Matching.
  const bool paper = options.method == StereoSeamMethod::Paper004;
  const int half = options.ncc_window_px / 2;
  const NccImage nccLeft = nccImage(left, half), nccRight = nccImage(right, half);
  const int dmin = out.min_disparity_px, dmax = out.max_disparity_px;
  // Ours searches a chain pixel's disparity near its chain neighbour's (a seam's disparity changes by a
  // fraction of a pixel from one chain pixel to the next) and the whole range only where that finds nothing
  // or its best lies on the window's edge: 2 kGuide + 1 disparities instead of several hundred. The paper's
  // method searches the whole range at every pixel (seed 004 §3.3).
  constexpr int kGuide = 8;
  for (std::size_t c = 0; c < out.chains.size(); ++c) {
    double guide = std::nan("");  // the disparity of the chain's last match
    for (Candidate& k : perChain[c]) {
      const cv::Point p = out.chains[c].pixels[k.index];
      if (!paper && !std::isfinite(k.centre)) continue;
      ++out.candidates;
      int lo = dmin, hi = dmax;
      if (!paper && std::isfinite(guide)) {
        lo = std::max(dmin, static_cast<int>(std::lround(guide)) - kGuide);
        hi = std::min(dmax, static_cast<int>(std::lround(guide)) + kGuide);
      }
      std::vector<float> s = nccRow(nccLeft, nccRight, p, lo, hi, +1);
      Best b = bestOf(s, lo);
      const bool onEdge = b.ok && ((b.d == lo && lo > dmin) || (b.d == hi && hi < dmax));
      if ((lo > dmin || hi < dmax) && (!b.ok || b.score < options.min_ncc || onEdge)) {
        lo = dmin, hi = dmax;
        s = nccRow(nccLeft, nccRight, p, lo, hi, +1);
        b = bestOf(s, lo);
      }
      if (!b.ok || b.score < options.min_ncc) continue;
      const int xr = p.x - b.d;
      // The left-right check over the range searched (the whole range where the match was searched so).
      const int backLo = lo > dmin || hi < dmax ? std::max(dmin, b.d - kGuide) : dmin;
      const int backHi = lo > dmin || hi < dmax ? std::min(dmax, b.d + kGuide) : dmax;
      const Best back = bestOf(nccRow(nccRight, nccLeft, {xr, p.y}, backLo, backHi, -1), backLo);
      if (!back.ok || std::abs(back.d - b.d) > options.lr_tolerance_px) continue;
      const std::size_t i = static_cast<std::size_t>(b.d - lo);
      double sub = 0;
      if (i > 0 && i + 1 < s.size() && std::isfinite(s[i - 1]) && std::isfinite(s[i + 1]))
        sub = parabola(s[i - 1], s[i], s[i + 1]);
      k.d = b.d + sub, k.cost = 1 - b.score, k.xr = xr, k.ok = true;
      guide = k.d;
    }
  }
  if (paper) {
    // Seed 004 rule 1: of a chain's pixels adjacent on one row, the lowest cost only.
    for (std::size_t c = 0; c < out.chains.size(); ++c) {
      auto& cs = perChain[c];
      const auto& px = out.chains[c].pixels;
      for (std::size_t i0 = 0; i0 < cs.size();) {
        std::size_t i1 = i0 + 1;
        while (i1 < cs.size() && px[i1].y == px[i0].y && std::abs(px[i1].x - px[i1 - 1].x) <= 1) ++i1;
        std::size_t best = i0;
        for (std::size_t i = i0; i < i1; ++i)
          if (cs[i].ok && (!cs[best].ok || cs[i].cost < cs[best].cost)) best = i;
        for (std::size_t i = i0; i < i1; ++i)
          if (i != best) cs[i].ok = false;
        i0 = i1;
      }
    }
    // Rule 2: lower cost first, each right pixel once.
    std::vector<Candidate*> all;
    for (auto& cs : perChain)
      for (auto& k : cs)
        if (k.ok) all.push_back(&k);
    std::stable_sort(all.begin(), all.end(), [](const Candidate* a, const Candidate* b) { return a->cost < b->cost; });
    std::set<std::pair<int, int>> taken;
    for (Candidate* k : all)
      if (!taken.insert({out.chains[k->chain].pixels[k->index].y, k->xr}).second) k->ok = false;
  } else {
    // Disparity continuity along the chain.
    constexpr std::size_t kWindow = 15;
    for (auto& cs : perChain) {
      std::vector<char> keep(cs.size(), 0);
      std::vector<double> ds;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        if (!cs[i].ok) continue;
        ds.clear();
        for (std::size_t j = i > kWindow ? i - kWindow : 0; j < std::min(cs.size(), i + kWindow + 1); ++j)
          if (cs[j].ok) ds.push_back(cs[j].d);
        keep[i] = ds.size() >= 3 && std::abs(cs[i].d - upperMedian(ds)) <= options.max_disparity_dev_px;
      }
      for (std::size_t i = 0; i < cs.size(); ++i) cs[i].ok = cs[i].ok && keep[i];
    }
  }
  out.timing_ms["match"] = lapMs(t);

  // Triangulation into the left camera's frame, and the filter along each chain.
  Eigen::Matrix3d R1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R1(i, j) = rect.R1.at<double>(i, j);
  std::vector<Vector3d> lifted;
  for (std::size_t c = 0; c < out.chains.size(); ++c) {
    const auto& cs = perChain[c];
    std::vector<Vector3d> pts(cs.size());
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (!cs[i].ok) continue;
      ++out.matches;
      const cv::Point p = out.chains[c].pixels[i];
      const double u = paper ? p.x : cs[i].centre;
      pts[i] = R1.transpose() * triangulateRectified(rect.Q, u, p.y, cs[i].d);
      idx.push_back(i);
    }
    constexpr std::size_t kWindow = 15;
    std::vector<double> xs, ys, zs;
    for (std::size_t a = 0; a < idx.size(); ++a) {
      xs.clear(), ys.clear(), zs.clear();
      for (std::size_t b = a > kWindow ? a - kWindow : 0; b < std::min(idx.size(), a + kWindow + 1); ++b)
        xs.push_back(pts[idx[b]].x()), ys.push_back(pts[idx[b]].y()), zs.push_back(pts[idx[b]].z());
      const Vector3d m(upperMedian(xs), upperMedian(ys), upperMedian(zs));
      if (xs.size() >= 3 && (pts[idx[a]] - m).norm() <= options.max_deviation_mm)
        lifted.push_back(pts[idx[a]]);
      else
        ++out.rejected;
    }
  }
  out.triangulated = lifted;
  out.timing_ms["triangulate"] = lapMs(t);
  if (lifted.size() < 2)
    throwInput(source, "only " + std::to_string(lifted.size()) + " of the seam's " + std::to_string(out.candidates) +
                           " chain pixels found a match in the right image");

  std::vector<Vector3d> ordered;
  {
    std::vector<Vector3d> all;
    for (std::size_t i : traj::orderAlongCurve(lifted)) all.push_back(lifted[i]);
    std::size_t best0 = 0, best1 = 0;
    for (std::size_t i0 = 0, i = 1; i <= all.size(); ++i)
      if (i == all.size() || (all[i] - all[i - 1]).norm() > options.max_gap_mm) {
        if (i - i0 > best1 - best0) best0 = i0, best1 = i;
        i0 = i;
      }
    ordered.assign(all.begin() + static_cast<std::ptrdiff_t>(best0), all.begin() + static_cast<std::ptrdiff_t>(best1));
    out.rejected += all.size() - ordered.size();
  }
  out.fit = traj::fitBSpline(ordered, options.fit, source);
  out.fitted = ordered;
  if (!paper) {
    const double limit = std::max(3 * out.fit.rms_mm, 0.1);
    std::vector<Vector3d> kept;
    for (std::size_t i = 0; i < ordered.size(); ++i)
      if ((out.fit.curve.eval(out.fit.parameters[i]) - ordered[i]).norm() <= limit) kept.push_back(ordered[i]);
    out.rejected += ordered.size() - kept.size();
    if (kept.size() < ordered.size()) {
      out.fit = traj::fitBSpline(kept, options.fit, source);
      out.fitted = std::move(kept);
    }
  }
  out.length_mm = out.fit.curve.length();
  const auto count = static_cast<std::size_t>(std::max(2.0, std::round(out.length_mm / options.spacing_mm) + 1));
  out.points = traj::sampleEqualArcLength(out.fit.curve, count);
  out.timing_ms["fit"] = lapMs(t);
  return out;
}

}  // namespace wb::vision
