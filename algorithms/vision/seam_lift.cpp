#include "algorithms/vision/seam_lift.h"
#include "algorithms/core/stopwatch.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "algorithms/core/error.h"

namespace wb::vision {
namespace {

using Eigen::Vector3d;

// Least-squares line b = m a + c over samples [i0, i1) from prefix sums.
struct Sums {
  std::vector<double> a, b, aa, ab, bb;
  void line(int i0, int i1, double& m, double& c, double& sse) const {
    const double n = i1 - i0, sa = a[i1] - a[i0], sb = b[i1] - b[i0];
    const double saa = aa[i1] - aa[i0], sab = ab[i1] - ab[i0], sbb = bb[i1] - bb[i0];
    const double den = n * saa - sa * sa;
    m = den > 1e-12 ? (n * sab - sa * sb) / den : 0;
    c = (sb - m * sa) / n;
    sse = sbb - 2 * m * sab - 2 * c * sb + m * m * saa + 2 * m * c * sa + n * c * c;
  }
};

}  // namespace

const StageDecl& monoSeamDecl() {
  static const StageDecl d = [] {
    StageDecl s;
    s.type = "mono_seam";
    s.label = QT_TRANSLATE_NOOP("wb::Params", "Seam from one frame");
    s.help = QT_TRANSLATE_NOOP(
        "wb::Params", "Edges, edge chains and lifting to 3-D through the organised cloud (seed 001 §4.1-4.2).");
    s.params.push_back(Param::choice("method", {"default", "paper001"})
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
                           .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Default"),
                                          QT_TRANSLATE_NOOP("wb::Params", "Deepest pixel")})
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "default: the seam point where two lines fitted to the depth "
                                                   "profile meet; paper001: the deepest pixel of the profile.")));
    s.params.push_back(
        Param::real("sigma_px")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Smoothing"))
            .unit("px")
            .range(0, 20)
            .byDefault(1.0)
            .help(QT_TRANSLATE_NOOP("wb::Params", "Standard deviation of the Gaussian smoothing (0 = none).")));
    s.params.push_back(Param::real("low_gradient")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Lower gradient threshold"))
                           .range(0, 1e5)
                           .byDefault(10)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Hysteresis lower threshold on the Sobel magnitude "
                                                   "(seed 001: 10).")));
    s.params.push_back(Param::real("high_gradient")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Upper gradient threshold"))
                           .range(0, 1e5)
                           .byDefault(20)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "Hysteresis upper threshold (seed 001: 20).")));
    s.params.push_back(Param::integer("link_dx_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Link distance x"))
                           .unit("px")
                           .range(1, 10)
                           .byDefault(2)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Largest column difference of linked edge pixels "
                                                   "(seed 001: 2).")));
    s.params.push_back(Param::integer("link_dy_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Link distance y"))
                           .unit("px")
                           .range(1, 10)
                           .byDefault(2)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Largest row difference of linked edge pixels "
                                                   "(seed 001: 2).")));
    s.params.push_back(Param::real("link_angle_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Link angle"))
                           .unit("deg")
                           .range(0, 180, Bound::Exclusive)
                           .byDefault(60)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Gradient directions of linked pixels differ by less "
                                                   "(seed 001: 60).")));
    s.params.push_back(Param::integer("min_chain_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Shortest chain"))
                           .unit("px")
                           .range(1, 1000000)
                           .byDefault(30)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "Chains with fewer pixels are noise.")));
    s.params.push_back(Param::integer("segment_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Profile length"))
                           .unit("px")
                           .range(8, 1000)
                           .byDefault(30)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Length of the segment across each edge pixel along "
                                                   "which the depth profile is read.")));
    s.params.push_back(Param::real("max_step_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Largest depth step"))
                           .unit("mm")
                           .range(0, 1000, Bound::Exclusive)
                           .byDefault(2)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A larger jump between neighbouring profile points is a "
                                                   "silhouette, not a seam.")));
    s.params.push_back(Param::real("min_groove_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Smallest groove turn"))
                           .unit("deg")
                           .range(0, 180)
                           .byDefault(10)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "The two faces of a groove turn by at least this.")));
    s.params.push_back(Param::real("min_face_angle_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Smallest face angle"))
                           .unit("deg")
                           .range(0, 90)
                           .byDefault(15)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Each face of a groove makes at least this angle with "
                                                   "the viewing rays.")));
    s.params.push_back(Param::real("min_seam_fraction")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Seam chain share"))
                           .range(0, 1)
                           .byDefault(0.3)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A seam chain has at least this share of its pixels on a "
                                                   "groove.")));
    s.params.push_back(Param::integer("max_interpolated_px")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Longest interpolation"))
                           .unit("px")
                           .range(0, 100000)
                           .byDefault(20)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Longest run of chain pixels without a seam point "
                                                   "that is interpolated along the chain.")));
    s.params.push_back(Param::real("max_deviation_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Largest deviation"))
                           .unit("mm")
                           .range(0, 1000, Bound::Exclusive)
                           .byDefault(0.5)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A seam point farther than this from the median of its "
                                                   "neighbours along the chain (15 px either side) is "
                                                   "dropped.")));
    s.params.push_back(Param::real("max_gap_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Largest gap"))
                           .unit("mm")
                           .range(0, 1e6, Bound::Exclusive)
                           .byDefault(6)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Only the longest run of seam points without a gap over "
                                                   "this is fitted.")));
    s.params.push_back(
        Param::real("spacing_mm")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Output spacing"))
            .unit("mm")
            .range(0.01, 1000)
            .byDefault(1)
            .help(QT_TRANSLATE_NOOP("wb::Params", "Distance between the output points along the curve.")));
    return s;
  }();
  return d;
}

void edgeChainOptionsFrom(const nlohmann::json& p, EdgeOptions& edges, ChainOptions& chains) {
  edges.sigma_px = p["sigma_px"].get<double>();
  edges.low_gradient = p["low_gradient"].get<double>();
  edges.high_gradient = p["high_gradient"].get<double>();
  chains.link_dx_px = p["link_dx_px"].get<int>();
  chains.link_dy_px = p["link_dy_px"].get<int>();
  chains.link_angle_deg = p["link_angle_deg"].get<double>();
  chains.min_length_px = p["min_chain_px"].get<int>();
}

SeamOptions seamOptionsFrom(const nlohmann::json& p, const nlohmann::json& fitValidated) {
  SeamOptions o;
  o.method = p["method"].get<std::string>() == "paper001" ? SeamMethod::Paper001 : SeamMethod::Default;
  edgeChainOptionsFrom(p, o.edges, o.chains);
  o.segment_px = p["segment_px"].get<int>();
  o.max_step_mm = p["max_step_mm"].get<double>();
  o.min_groove_deg = p["min_groove_deg"].get<double>();
  o.min_face_angle_deg = p["min_face_angle_deg"].get<double>();
  o.min_seam_fraction = p["min_seam_fraction"].get<double>();
  o.max_interpolated_px = p["max_interpolated_px"].get<int>();
  o.max_deviation_mm = p["max_deviation_mm"].get<double>();
  o.max_gap_mm = p["max_gap_mm"].get<double>();
  o.spacing_mm = p["spacing_mm"].get<double>();
  o.fit = traj::bsplineFitOptionsFrom(fitValidated);
  return o;
}

bool liftEdgePixel(const Frame& frame, cv::Point p, double direction_deg, const SeamOptions& options, Vector3d& seam) {
  const double rad = direction_deg * M_PI / 180;
  const double gx = std::cos(rad), gy = std::sin(rad);
  const int half = options.segment_px / 2;
  const auto& cloud = frame.points;
  std::vector<Vector3d> P;
  P.reserve(2 * half + 1);
  for (int t = -half; t <= half; ++t) {
    const int u = static_cast<int>(std::lround(p.x + t * gx)), v = static_cast<int>(std::lround(p.y + t * gy));
    if (u < 0 || v < 0 || u >= static_cast<int>(cloud.width) || v >= static_cast<int>(cloud.height)) continue;
    const auto& q = cloud.at(u, v);
    if (!std::isfinite(q.z)) continue;
    const Vector3d x(q.x, q.y, q.z);
    if (!P.empty() && (x - P.back()).norm() > options.max_step_mm) return false;
    if (!P.empty() && x == P.back()) continue;  // the same pixel twice on a steep segment
    P.push_back(x);
  }
  const int n = static_cast<int>(P.size());
  constexpr int kSide = 3;  // samples a face needs at least
  if (n < 2 * kSide + 1) return false;
  // Profile coordinates: a along the chord, b away from the camera across it.
  const Vector3d u = (P.back() - P.front()).normalized();
  Vector3d w = (0.5 * (P.front() + P.back())).normalized();
  w = (w - w.dot(u) * u).normalized();
  Sums s;
  for (auto* v : {&s.a, &s.b, &s.aa, &s.ab, &s.bb}) v->assign(n + 1, 0.0);
  std::vector<double> a(n), b(n);
  for (int i = 0; i < n; ++i) {
    a[i] = (P[i] - P.front()).dot(u);
    b[i] = (P[i] - P.front()).dot(w);
    s.a[i + 1] = s.a[i] + a[i];
    s.b[i + 1] = s.b[i] + b[i];
    s.aa[i + 1] = s.aa[i] + a[i] * a[i];
    s.ab[i + 1] = s.ab[i] + a[i] * b[i];
    s.bb[i + 1] = s.bb[i] + b[i] * b[i];
  }
  double best = 1e300, m1 = 0, c1 = 0, m2 = 0, c2 = 0;
  for (int k = kSide; k <= n - kSide; ++k) {
    double ma, ca, ea, mb, cb, eb;
    s.line(0, k, ma, ca, ea);
    s.line(k, n, mb, cb, eb);
    if (ea + eb < best) best = ea + eb, m1 = ma, c1 = ca, m2 = mb, c2 = cb;
  }
  const double turn = std::abs(std::atan(m1) - std::atan(m2)) * 180 / M_PI;
  if (turn < options.min_groove_deg) return false;
  // A face seen nearly along the rays (the side of a pipe) has too few, noisy points to place the corner.
  const double steepest = 1 / std::tan(options.min_face_angle_deg * M_PI / 180);
  if (std::abs(m1) > steepest || std::abs(m2) > steepest) return false;
  const double ac = (c2 - c1) / (m1 - m2), bc = m1 * ac + c1;
  // A groove: the faces meet inside the segment, beyond the chord, the near face falling and the far one rising.
  if (!(ac > a.front() && ac < a.back()) || bc <= 0 || m1 <= m2) return false;
  if (options.method == SeamMethod::Default) {
    seam = P.front() + ac * u + bc * w;
  } else {
    const int deepest = static_cast<int>(std::max_element(b.begin(), b.end()) - b.begin());
    seam = P[deepest];
  }
  return true;
}

SeamEdges findSeamEdges(const cv::Mat& image, const EdgeOptions& edges, const ChainOptions& chains,
                        const SeamEdges* previous) {
  SeamEdges out;
  auto t = std::chrono::steady_clock::now();
  const cv::Rect whole(0, 0, image.cols, image.rows);
  out.crop = whole;
  ChainOptions chainOptions = chains;
  if (!chains.roi.empty()) {
    const cv::Rect inside = chains.roi & whole;
    if (inside.empty()) {  // an ROI wholly outside the image: no edges, no chains
      out.crop = cv::Rect();
      return out;
    }
    const int margin = static_cast<int>(std::ceil(4 * edges.sigma_px)) + 3;
    out.crop = cv::Rect(chains.roi.x - margin, chains.roi.y - margin, chains.roi.width + 2 * margin,
                        chains.roi.height + 2 * margin) &
               whole;
    chainOptions.roi = inside - out.crop.tl();
  }
  if (out.crop.empty()) return out;  // an empty image
  out.sigma_px = edges.sigma_px;
  out.reused_gradients = previous && previous->crop == out.crop && previous->sigma_px == edges.sigma_px &&
                         previous->map.magnitude.size() == out.crop.size();
  out.map = edgesFromGradients(out.reused_gradients ? previous->map : edgeGradients(image(out.crop), edges.sigma_px),
                               edges.low_gradient, edges.high_gradient);
  out.edges_ms = lapMs(t);
  out.chains = linkEdgeChains(out.map.edges, out.map.direction_deg, chainOptions);
  for (EdgeChain& c : out.chains)
    for (cv::Point& p : c.pixels) p += out.crop.tl();
  out.chains_ms = lapMs(t);
  return out;
}

MonoSeam findMonoSeam(const Frame& frame, const SeamOptions& options, const std::string& source, Progress& progress) {
  MonoSeam out;
  SeamEdges found = findSeamEdges(frame.image, options.edges, options.chains);
  auto t = std::chrono::steady_clock::now();
  out.timing_ms["edges"] = found.edges_ms;
  out.timing_ms["chains"] = found.chains_ms;
  std::vector<EdgeChain> chains = std::move(found.chains);
  out.candidate_chains = chains.size();
  progress.setProgress(0.2);
  progress.checkCancelled();
  if (chains.empty())
    throwInput(source, "no edge chain of at least " + std::to_string(options.chains.min_length_px) +
                           " px in the region of interest");

  std::size_t done = 0;
  for (EdgeChain& chain : chains) {
    progress.setProgress(0.2 + 0.6 * double(done++) / double(chains.size()));
    progress.checkCancelled();
    const std::size_t n = chain.length();
    std::vector<Vector3d> pts(n);
    std::vector<char> ok(n, 0);
    std::size_t lifted = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (liftEdgePixel(frame, chain.pixels[i], chain.direction_deg[i], options, pts[i])) ok[i] = 1, ++lifted;
    if (lifted < options.min_seam_fraction * static_cast<double>(n) || lifted < 2) {
      out.rejected_groove_px.push_back(lifted);
      out.rejected_chains.push_back(std::move(chain));
      continue;
    }
    // A point far from the median of its lifted neighbours along the chain is a false groove (the
    // chain running onto another feature); interpolating from it would spread the error.
    constexpr int kWindow = 15;
    std::vector<char> keep(ok);
    std::vector<double> xs, ys, zs;
    for (std::size_t i = 0; i < n; ++i) {
      if (!ok[i]) continue;
      xs.clear(), ys.clear(), zs.clear();
      const std::size_t j0 = i > kWindow ? i - kWindow : 0, j1 = std::min(n, i + kWindow + 1);
      for (std::size_t j = j0; j < j1; ++j)
        if (ok[j]) xs.push_back(pts[j].x()), ys.push_back(pts[j].y()), zs.push_back(pts[j].z());
      if (xs.size() < 3) {  // isolated: nothing to check it against
        keep[i] = 0, --lifted, ++out.rejected;
        continue;
      }
      auto median = [](std::vector<double>& v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
      };
      const Vector3d m(median(xs), median(ys), median(zs));
      if ((pts[i] - m).norm() > options.max_deviation_mm) keep[i] = 0, --lifted, ++out.rejected;
    }
    ok = std::move(keep);
    // Interpolate short runs between lifted pixels, by their index along the chain.
    std::ptrdiff_t last = -1;
    for (std::size_t i = 0; i < n; ++i) {
      if (!ok[i]) continue;
      const auto gap = static_cast<std::ptrdiff_t>(i) - last - 1;
      if (last >= 0 && gap > 0 && gap <= options.max_interpolated_px)
        for (auto j = last + 1; j < static_cast<std::ptrdiff_t>(i); ++j) {
          const double f = double(j - last) / double(i - last);
          out.lifted.push_back((1 - f) * pts[last] + f * pts[i]);
          ++out.interpolated;
        }
      out.lifted.push_back(pts[i]);
      last = static_cast<std::ptrdiff_t>(i);
    }
    out.chains.push_back(std::move(chain));
  }
  out.timing_ms["lift"] = lapMs(t);
  if (out.chains.empty())
    throwInput(source, "no seam in the region of interest: none of its " + std::to_string(out.candidate_chains) +
                           " edge chains lies on a groove of the depth map");

  std::vector<Vector3d> ordered;
  {
    // The longest run without a gap over max_gap_mm: across a gap the spline would only guess.
    std::vector<Vector3d> all;
    for (std::size_t i : traj::orderAlongCurve(out.lifted)) all.push_back(out.lifted[i]);
    std::size_t best0 = 0, best1 = 0;
    for (std::size_t i0 = 0, i = 1; i <= all.size(); ++i)
      if (i == all.size() || (all[i] - all[i - 1]).norm() > options.max_gap_mm) {
        if (i - i0 > best1 - best0) best0 = i0, best1 = i;
        i0 = i;
      }
    ordered.assign(all.begin() + static_cast<std::ptrdiff_t>(best0), all.begin() + static_cast<std::ptrdiff_t>(best1));
    out.rejected += all.size() - ordered.size();
  }
  progress.setProgress(0.85);
  progress.checkCancelled();
  out.fit = traj::fitBSpline(ordered, options.fit, source);
  out.fitted = ordered;
  if (options.method == SeamMethod::Default) {
    const double limit = std::max(3 * out.fit.rms_mm, 0.1);
    std::vector<Vector3d> kept;
    for (std::size_t i = 0; i < ordered.size(); ++i)  // the fit's parameters are the points' feet on the curve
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
  progress.setProgress(1.0);
  return out;
}

}  // namespace wb::vision
