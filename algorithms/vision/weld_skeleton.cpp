#include "algorithms/vision/weld_skeleton.h"
#include "algorithms/core/stopwatch.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <queue>

#include "algorithms/core/error.h"
#include "algorithms/planning/trajectory/bspline.h"

namespace wb::vision {
namespace {

void checkMask(const cv::Mat& mask, const std::string& source) {
  if (mask.empty()) throwInput(source, "the mask is empty");
  if (mask.type() != CV_8UC1)
    throwInput(source, "the mask must be 8-bit single-channel (CV_8UC1), got type " + std::to_string(mask.type()) +
                           " with " + std::to_string(mask.channels()) + " channel(s)");
}

// The skeleton's pixels as a graph: sorted keys y * width + x, and for each
// pixel its 8-neighbours (index, step length).
struct PixelGraph {
  std::vector<cv::Point> px;
  std::vector<std::array<int, 8>> nb;  // -1 = none
  std::vector<std::uint8_t> diagonal;  // bit k: neighbour k is diagonal

  explicit PixelGraph(const cv::Mat& skeleton) {
    cv::findNonZero(skeleton, px);  // row order: sorted by (y, x)
    const std::int64_t W = skeleton.cols;
    std::vector<std::int64_t> keys(px.size());
    for (std::size_t i = 0; i < px.size(); ++i) keys[i] = px[i].y * W + px[i].x;
    nb.assign(px.size(), {-1, -1, -1, -1, -1, -1, -1, -1});
    diagonal.assign(px.size(), 0);
    for (std::size_t i = 0; i < px.size(); ++i) {
      int k = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int x = px[i].x + dx, y = px[i].y + dy;
          if (x < 0 || y < 0 || x >= skeleton.cols || y >= skeleton.rows) continue;
          const std::int64_t key = y * W + x;
          const auto it = std::lower_bound(keys.begin(), keys.end(), key);
          if (it == keys.end() || *it != key) continue;
          nb[i][k] = static_cast<int>(it - keys.begin());
          if (dx != 0 && dy != 0) diagonal[i] |= std::uint8_t(1u << k);
          ++k;
        }
    }
  }

  // Geodesic distances from `from` (infinite outside its component) and the predecessors.
  void dijkstra(int from, std::vector<double>& dist, std::vector<int>& prev) const {
    dist.assign(px.size(), std::numeric_limits<double>::infinity());
    prev.assign(px.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    dist[from] = 0;
    q.push({0.0, from});
    while (!q.empty()) {
      const auto [d, i] = q.top();
      q.pop();
      if (d > dist[i]) continue;
      for (int k = 0; k < 8 && nb[i][k] >= 0; ++k) {
        const int j = nb[i][k];
        const double nd = d + ((diagonal[i] >> k) & 1u ? M_SQRT2 : 1.0);
        if (nd < dist[j]) dist[j] = nd, prev[j] = i, q.push({nd, j});
      }
    }
  }
};

// Points along the polyline with the arc length of each vertex.
std::vector<double> cumulativeLength(const std::vector<cv::Point2d>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + cv::norm(p[i] - p[i - 1]);
  return s;
}

double cubic(const Eigen::Vector4d& a, double u) { return ((a[0] * u + a[1]) * u + a[2]) * u + a[3]; }

}  // namespace

const StageDecl& weldSkeletonDecl() {
  static const StageDecl d = [] {
    StageDecl s;
    s.type = "weld_skeleton";
    s.label = QT_TRANSLATE_NOOP("wb::Params", "Weld skeleton");
    s.help = QT_TRANSLATE_NOOP("wb::Params",
                               "Zhang-Suen thinning of the weld mask, its main path, smoothing, equal arc-length "
                               "samples and their 3x3 median depth (seed 003 §2.1.3).");
    s.params.push_back(Param::choice("method", {"default", "paper003"})
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
                           .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Default"),
                                          QT_TRANSLATE_NOOP("wb::Params", "Regularised cubic")})
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "default: a least-squares cubic B-spline along the main path; "
                                                   "paper003: one cubic polynomial over the normalised arc "
                                                   "length (seed 003 §2.2.1).")));
    s.params.push_back(Param::integer("samples")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Samples"))
                           .range(2, 100000)
                           .byDefault(100)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Points at equal arc length along the skeleton "
                                                   "(seed 003: 100).")));
    s.params.push_back(
        Param::real("min_path_px")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Shortest skeleton"))
            .unit("px")
            .range(0, 1e6)
            .byDefault(20)
            .help(QT_TRANSLATE_NOOP("wb::Params", "A mask whose skeleton's main path is shorter is refused.")));
    return s;
  }();
  return d;
}

WeldSkeletonOptions weldSkeletonOptionsFrom(const nlohmann::json& p) {
  WeldSkeletonOptions o;
  o.method = p["method"].get<std::string>() == "paper003" ? SkeletonSmoothing::Paper003 : SkeletonSmoothing::Default;
  o.samples = p["samples"].get<int>();
  o.min_path_px = p["min_path_px"].get<double>();
  return o;
}

cv::Mat zhangSuenThinning(const cv::Mat& mask, const std::string& source) {
  checkMask(mask, source);
  cv::Mat binary, out;
  cv::compare(mask, 0, binary, cv::CMP_GT);  // thinning wants 0/255
  cv::ximgproc::thinning(binary, out, cv::ximgproc::THINNING_ZHANGSUEN);
  return out;
}

cv::Mat zhangSuenThinningSparse(const cv::Mat& mask, const std::string& source) {
  checkMask(mask, source);
  cv::Mat img;
  cv::compare(mask, 0, img, cv::CMP_GT);
  img /= 255;  // 0/1 as ximgproc's loop sees it
  const int W = img.cols, H = img.rows;
  // Candidates: foreground pixels off the outermost rows and columns (ximgproc never touches those).
  std::vector<int> alive;
  for (int y = 1; y + 1 < H; ++y) {
    const uchar* r = img.ptr<uchar>(y);
    for (int x = 1; x + 1 < W; ++x)
      if (r[x]) alive.push_back(y * W + x);
  }
  uchar* d = img.data;  // continuous: made by compare
  const int step = static_cast<int>(img.step);
  std::vector<int> removed;
  auto subIteration = [&](int iter) {
    removed.clear();
    for (const int i : alive) {
      const int y = i / W, x = i - y * W;
      const uchar* c = d + y * step + x;
      const int p2 = c[-step], p3 = c[-step + 1], p4 = c[1], p5 = c[step + 1], p6 = c[step], p7 = c[step - 1],
                p8 = c[-1], p9 = c[-step - 1];
      const int A = (p2 == 0 && p3 == 1) + (p3 == 0 && p4 == 1) + (p4 == 0 && p5 == 1) + (p5 == 0 && p6 == 1) +
                    (p6 == 0 && p7 == 1) + (p7 == 0 && p8 == 1) + (p8 == 0 && p9 == 1) + (p9 == 0 && p2 == 1);
      const int B = p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9;
      const int m1 = iter == 0 ? (p2 * p4 * p6) : (p2 * p4 * p8);
      const int m2 = iter == 0 ? (p4 * p6 * p8) : (p2 * p6 * p8);
      if (A == 1 && B >= 2 && B <= 6 && m1 == 0 && m2 == 0) removed.push_back(i);
    }
    for (const int i : removed) {
      const int y = i / W, x = i - y * W;
      d[y * step + x] = 0;
    }
    if (!removed.empty())
      alive.erase(std::remove_if(alive.begin(), alive.end(),
                                 [&](int i) {
                                   const int y = i / W, x = i - y * W;
                                   return d[y * step + x] == 0;
                                 }),
                  alive.end());
    return !removed.empty();
  };
  for (;;) {
    const bool a = subIteration(0);
    const bool b = subIteration(1);
    if (!a && !b) break;
  }
  img *= 255;  // in place: a fresh buffer costs its page faults
  return img;
}

std::vector<cv::Point> skeletonMainPath(const cv::Mat& skeleton, double* length_px) {
  if (length_px) *length_px = 0;
  if (skeleton.empty()) return {};
  const PixelGraph g(skeleton);
  const int n = static_cast<int>(g.px.size());
  if (n == 0) return {};
  // The largest component (most pixels).
  std::vector<int> label(n, -1);
  int bestSize = 0, bestSeed = 0;
  std::vector<int> stack;
  for (int i = 0, c = 0; i < n; ++i) {
    if (label[i] >= 0) continue;
    int size = 0;
    stack.assign(1, i);
    label[i] = c;
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      ++size;
      for (int k = 0; k < 8 && g.nb[j][k] >= 0; ++k)
        if (label[g.nb[j][k]] < 0) label[g.nb[j][k]] = c, stack.push_back(g.nb[j][k]);
    }
    if (size > bestSize) bestSize = size, bestSeed = i;
    ++c;
  }
  std::vector<double> dist;
  std::vector<int> prev;
  auto farthest = [&] {
    int f = -1;
    double fd = -1;
    for (int i = 0; i < n; ++i)
      if (std::isfinite(dist[i]) && dist[i] > fd) fd = dist[i], f = i;
    return f;
  };
  g.dijkstra(bestSeed, dist, prev);
  const int a = farthest();
  g.dijkstra(a, dist, prev);
  const int b = farthest();
  if (length_px) *length_px = dist[b];
  std::vector<cv::Point> path;
  for (int i = b; i >= 0; i = prev[i]) path.push_back(g.px[i]);
  std::reverse(path.begin(), path.end());  // from a to b
  return path;
}

double polylineLength(const std::vector<cv::Point2d>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += cv::norm(p[i] - p[i - 1]);
  return s;
}

std::vector<cv::Point2d> resampleEqualLength(const std::vector<cv::Point2d>& p, int count) {
  if (p.empty() || count < 1) return {};
  if (count == 1) return {p.front()};
  const std::vector<double> s = cumulativeLength(p);
  const double total = s.back();
  std::vector<cv::Point2d> out;
  out.reserve(static_cast<std::size_t>(count));
  if (!(total > 0)) return std::vector<cv::Point2d>(static_cast<std::size_t>(count), p.front());
  std::size_t seg = 1;
  for (int k = 0; k < count; ++k) {
    const double target = total * k / (count - 1);
    while (seg + 1 < p.size() && s[seg] < target) ++seg;
    const double len = s[seg] - s[seg - 1];
    const double f = len > 0 ? std::clamp((target - s[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(p[seg - 1] + f * (p[seg] - p[seg - 1]));
  }
  out.back() = p.back();  // exactly the end, whatever the rounding
  return out;
}

void fitCubicArcLength(const std::vector<cv::Point2d>& pts, const std::vector<double>& u, double lambda,
                       Eigen::Vector4d& ax, Eigen::Vector4d& ay) {
  // Normal equations (A^T A + lambda R) a = A^T x with rows [u^3 u^2 u 1];
  // integral_0^1 (6 a0 u + 2 a1)^2 du = 12 a0^2 + 12 a0 a1 + 4 a1^2 = a^T R a.
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  Eigen::Vector4d bx = Eigen::Vector4d::Zero(), by = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector4d r(u[i] * u[i] * u[i], u[i] * u[i], u[i], 1.0);
    M += r * r.transpose();
    bx += r * pts[i].x;
    by += r * pts[i].y;
  }
  M(0, 0) += lambda * 12;
  M(0, 1) += lambda * 6;
  M(1, 0) += lambda * 6;
  M(1, 1) += lambda * 4;
  const auto ldlt = M.ldlt();
  ax = ldlt.solve(bx);
  ay = ldlt.solve(by);
}

std::vector<cv::Point2d> smoothPath(const std::vector<cv::Point2d>& path, int count, SkeletonSmoothing method) {
  const double length = polylineLength(path);
  if (method == SkeletonSmoothing::Paper003) {
    // Seed 003: equal path-length samples, then the cubic over their normalised arc length.
    const auto samples = resampleEqualLength(path, count);
    std::vector<double> u(samples.size());
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = u.size() > 1 ? double(i) / double(u.size() - 1) : 0.0;
    // Seed 003 writes the cubic over t = 1..K (K samples); its lambda * integral |P''(t)|^2 dt is
    // lambda / (K - 1)^3 * integral_0^1 |P''(u)|^2 du over u = (t - 1) / (K - 1).
    const double k1 = std::max<double>(1, static_cast<double>(samples.size()) - 1);
    Eigen::Vector4d ax, ay;
    fitCubicArcLength(samples, u, kPaper003Lambda / (k1 * k1 * k1), ax, ay);
    const int dense = std::max(200, 20 * count);
    std::vector<cv::Point2d> curve(static_cast<std::size_t>(dense) + 1);
    for (int i = 0; i <= dense; ++i) {
      const double t = double(i) / dense;
      curve[static_cast<std::size_t>(i)] = {cubic(ax, t), cubic(ay, t)};
    }
    return resampleEqualLength(curve, count);
  }
  // Default: the B-spline through the path resampled every pixel, chord-length
  // parameters (the resampled points are equally spaced along the path already).
  const int m = std::max(2, static_cast<int>(std::lround(length)) + 1);
  const auto dense = resampleEqualLength(path, m);
  traj::BSplineFitOptions o;
  o.control_points = std::max(4, static_cast<int>(std::lround(length / kDefaultControlSpacingPx)));
  o.control_points = std::min(o.control_points, m - 2);
  o.parameter_iterations = 0;
  if (o.control_points < 4) return resampleEqualLength(path, count);  // too short to fit: the path itself
  std::vector<Eigen::Vector3d> X(dense.size());
  for (std::size_t i = 0; i < dense.size(); ++i) X[i] = {dense[i].x, dense[i].y, 0.0};
  const traj::BSplineFit fit = traj::fitBSpline(X, o, "skeleton");
  const auto P = traj::sampleEqualArcLength(fit.curve, static_cast<std::size_t>(count));
  std::vector<cv::Point2d> out(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) out[i] = {P[i].x(), P[i].y()};
  return out;
}

double medianDepth3x3(const pcl::PointCloud<pcl::PointXYZ>& cloud, double u, double v) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!cloud.isOrganized() || !std::isfinite(u) || !std::isfinite(v)) return nan;
  const long cu = std::lround(u), cv_ = std::lround(v);
  const long W = static_cast<long>(cloud.width), H = static_cast<long>(cloud.height);
  std::array<double, 9> z{};
  int n = 0;
  for (long y = cv_ - 1; y <= cv_ + 1; ++y)
    for (long x = cu - 1; x <= cu + 1; ++x) {
      if (x < 0 || y < 0 || x >= W || y >= H) continue;
      const float d = cloud.at(static_cast<int>(x), static_cast<int>(y)).z;
      if (std::isfinite(d) && d > 0) z[n++] = d;
    }
  if (n == 0) return nan;
  std::sort(z.begin(), z.begin() + n);
  return n % 2 ? z[n / 2] : 0.5 * (z[n / 2 - 1] + z[n / 2]);
}

WeldSkeleton extractWeldSkeleton(const cv::Mat& mask, const Frame* frame, const WeldSkeletonOptions& o,
                                 const std::string& source) {
  checkMask(mask, source);
  if (o.samples < 2) throwInput(source, "weld skeleton: samples must be at least 2, got " + std::to_string(o.samples));
  if (frame) {
    if (static_cast<int>(frame->points.width) != mask.cols || static_cast<int>(frame->points.height) != mask.rows)
      throwInput(source, "the frame's organised cloud is " + std::to_string(frame->points.width) + " x " +
                             std::to_string(frame->points.height) + ", the mask " + std::to_string(mask.cols) + " x " +
                             std::to_string(mask.rows));
    frame->intrinsics.validate(source);
  }
  WeldSkeleton out;
  auto t = std::chrono::steady_clock::now();
  // Thinning on the mask's bounding box with a one-pixel empty border.
  const cv::Rect box = cv::boundingRect(mask);
  const std::string refusal = "the mask has no skeleton longer than " + formatNumber(o.min_path_px) + " px";
  if (box.empty()) throwInput(source, refusal + " (no foreground)");
  cv::Mat padded = cv::Mat::zeros(box.height + 2, box.width + 2, CV_8UC1);
  cv::compare(mask(box), 0, padded(cv::Rect(1, 1, box.width, box.height)), cv::CMP_GT);
  const cv::Mat skeleton = zhangSuenThinningSparse(padded, source);
  out.skeleton_px = static_cast<std::size_t>(cv::countNonZero(skeleton));
  out.timing_ms["thinning"] = lapMs(t);

  const cv::Point offset = box.tl() - cv::Point(1, 1);
  out.path = skeletonMainPath(skeleton, &out.path_length_px);
  for (auto& p : out.path) p += offset;
  out.timing_ms["main_path"] = lapMs(t);
  if (out.path.size() < 2 || out.path_length_px < o.min_path_px || !(out.path_length_px > 0))
    throwInput(source, refusal + " (its main path is " + formatNumber(out.path_length_px) + " px)");

  std::vector<cv::Point2d> path(out.path.begin(), out.path.end());
  out.samples = smoothPath(path, o.samples, o.method);
  out.timing_ms["smoothing"] = lapMs(t);

  if (frame) {
    out.points.reserve(out.samples.size());
    for (std::size_t i = 0; i < out.samples.size(); ++i) {
      const auto& s = out.samples[i];
      const double z = medianDepth3x3(frame->points, s.x, s.y);
      if (!std::isfinite(z)) {
        ++out.no_depth;
        continue;
      }
      out.points.push_back(frame->intrinsics.backProject(s.x, s.y, z));
      out.point_sample.push_back(i);
    }
    out.timing_ms["lifting"] = lapMs(t);
  }
  return out;
}

}  // namespace wb::vision
