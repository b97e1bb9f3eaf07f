#include "algorithms/planning/seam_matcher.h"
#include "algorithms/core/json_output.h"
#include "algorithms/core/robust_stats.h"
#include "algorithms/core/stopwatch.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"

namespace wb {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Model polylines are cut into segments no longer than this, so that the
// nearest vertex (kd-tree) is next to the nearest segment.
constexpr double kModelSegmentMm = 0.5;
// Points in the observation's arc-length signature (the global start).
constexpr int kSignatureSamples = 48;
// Offsets tried along a model per direction (the global start), then refined.
constexpr int kStartOffsets = 160;
// ICP from each start on at most this many points, then on all from the best.
constexpr std::size_t kStartSubsample = 250;
constexpr int kStartIterations = 20;
// A scale floor for the Tukey weights: below this the residuals are
// quantisation, not noise.
constexpr double kMinScaleMm = 0.002;
constexpr double kTukeyC = 4.685;
// Models whose subsample score is within this of the best are refined on
// every point (near-duplicates are); the others keep the subsample's.
constexpr double kRefineFactor = 3;
constexpr double kRefineFloor = 0.01;

json matrixJson(const Isometry3d& t) { return matrix4Json(t.matrix()); }

pcl::PointCloud<pcl::PointXYZ>::Ptr toCloud(const std::vector<Vector3d>& pts) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  c->reserve(pts.size());
  for (const auto& p : pts) c->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return c;
}

// A model seam as the matcher walks it: vertices no more than
// kModelSegmentMm apart, their arc length, a kd-tree over them.
struct ModelCurve {
  std::vector<Vector3d> v;
  std::vector<double> s;  // arc length at each vertex; s[n] = length when closed
  bool closed = false;
  double length = 0;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree{false};

  explicit ModelCurve(const SeamModel& m) : closed(m.closed) {
    const auto& p = m.points;
    const std::size_t n = p.size();
    const std::size_t segs = closed ? n : n - 1;
    for (std::size_t i = 0; i < segs; ++i) {
      const Vector3d a = p[i], b = p[(i + 1) % n];
      const int cuts = std::max(1, int(std::ceil((b - a).norm() / kModelSegmentMm)));
      for (int k = 0; k < cuts; ++k) v.push_back(a + (b - a) * (double(k) / cuts));
    }
    if (!closed) v.push_back(p.back());
    s.assign(v.size() + (closed ? 1 : 0), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i) s[i] = s[i - 1] + (v[i % v.size()] - v[i - 1]).norm();
    length = s.back();
    tree.setInputCloud(toCloud(v));
  }
  std::size_t segments() const { return closed ? v.size() : v.size() - 1; }
  const Vector3d& a(std::size_t j) const { return v[j]; }
  const Vector3d& b(std::size_t j) const { return v[(j + 1) % v.size()]; }

  // The point at arc length t (wrapped when closed, clamped when open).
  Vector3d at(double t) const {
    if (closed) {
      t = std::fmod(t, length);
      if (t < 0) t += length;
    } else {
      t = std::clamp(t, 0.0, length);
    }
    const std::size_t j = segmentAt(t);
    const double span = s[j + 1] - s[j];
    return span > 0 ? a(j) + (b(j) - a(j)) * ((t - s[j]) / span) : a(j);
  }
  std::size_t segmentAt(double t) const {
    if (closed) {
      t = std::fmod(t, length);
      if (t < 0) t += length;
    }
    const auto it = std::upper_bound(s.begin(), s.end(), t);
    const std::ptrdiff_t j = std::distance(s.begin(), it) - 1;
    return std::size_t(std::clamp<std::ptrdiff_t>(j, 0, std::ptrdiff_t(segments()) - 1));
  }
};

// The foot of x on segment j: squared distance, the foot, and whether it lies
// beyond an open model's end.
struct Foot {
  std::size_t seg = 0;
  double d2 = 0;
  double u = 0;  // 0..1 along the segment
  Vector3d f = Vector3d::Zero(), t = Vector3d::UnitX();
  bool beyond = false;
};

Foot footOn(const ModelCurve& m, std::size_t j, const Vector3d& x) {
  Foot out;
  out.seg = j;
  const Vector3d a = m.a(j), d = m.b(j) - a;
  const double len2 = d.squaredNorm();
  double u = len2 > 0 ? (x - a).dot(d) / len2 : 0;
  if (!m.closed) out.beyond = (j == 0 && u < 0) || (j + 1 == m.segments() && u > 1);
  u = std::clamp(u, 0.0, 1.0);
  out.u = u;
  out.f = a + u * d;
  out.t = len2 > 0 ? Vector3d(d / std::sqrt(len2)) : Vector3d::UnitX();
  out.d2 = (x - out.f).squaredNorm();
  return out;
}

// From segment `j`, steps along the curve while the distance falls.
Foot walkFoot(const ModelCurve& m, std::size_t j, const Vector3d& x) {
  const std::size_t n = m.segments();
  Foot best = footOn(m, j, x);
  for (int dir : {1, -1}) {
    for (std::size_t step = 0; step < n; ++step) {
      std::size_t k;
      if (m.closed) {
        k = (best.seg + n + std::size_t(dir)) % n;
      } else {
        if ((dir < 0 && best.seg == 0) || (dir > 0 && best.seg + 1 >= n)) break;
        k = best.seg + std::size_t(dir);
      }
      const Foot f = footOn(m, k, x);
      if (f.d2 >= best.d2 - 1e-15) break;
      best = f;
    }
  }
  return best;
}

// The globally nearest foot: the kd-tree's nearest vertex, then a walk.
Foot nearestFoot(const ModelCurve& m, const Vector3d& x) {
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  m.tree.nearestKSearch(pcl::PointXYZ(float(x.x()), float(x.y()), float(x.z())), 1, idx, d2);
  const std::size_t i = std::size_t(idx[0]);
  const std::size_t j = m.closed ? i : std::min(i, m.segments() - 1);
  Foot best = walkFoot(m, j, x);
  if (i > 0 || m.closed) {
    const Foot other = walkFoot(m, m.closed ? (i + m.segments() - 1) % m.segments() : i - 1, x);
    if (other.d2 < best.d2) best = other;
  }
  return best;
}

// The observation, cleaned and parametrised by arc length (default, step 1).
struct Observation {
  std::vector<Vector3d> kept;     // in order
  std::vector<std::size_t> from;  // kept[i] is input point from[i]
  std::vector<double> u;          // arc length of each kept point along the smoothed seam
  double length = 0;
  std::vector<Vector3d> signature;  // kSignatureSamples points at equal arc length
  std::vector<double> signature_u;
  double straightness = 0;  // second / first singular value of the kept points
};

Observation observe(const std::vector<Vector3d>& in, bool clean) {
  Observation o;
  const std::size_t n = in.size();
  std::vector<double> dev(n, 0.0);
  if (clean && n >= 7) {
    const int w = 5;
    std::vector<double> xs, ys, zs;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t lo = i >= std::size_t(w) ? i - w : 0, hi = std::min(n - 1, i + w);
      xs.clear();
      ys.clear();
      zs.clear();
      for (std::size_t k = lo; k <= hi; ++k) {
        if (k == i) continue;
        xs.push_back(in[k].x());
        ys.push_back(in[k].y());
        zs.push_back(in[k].z());
      }
      dev[i] = (in[i] - Vector3d(upperMedian(xs), upperMedian(ys), upperMedian(zs))).norm();
    }
    const double thr = std::max(6 * upperMedian(dev), 0.1);
    for (std::size_t i = 0; i < n; ++i)
      if (dev[i] <= thr) {
        o.kept.push_back(in[i]);
        o.from.push_back(i);
      }
  }
  if (o.kept.size() < 3) {
    o.kept = in;
    o.from.resize(n);
    std::iota(o.from.begin(), o.from.end(), 0);
  }
  // Arc length along block means (the noise would lengthen a raw polyline).
  const std::size_t m = o.kept.size();
  const std::size_t block = std::max<std::size_t>(1, m / 100);
  std::vector<Vector3d> means;
  std::vector<double> mean_index;
  for (std::size_t b = 0; b < m; b += block) {
    const std::size_t e = std::min(m, b + block);
    Vector3d s = Vector3d::Zero();
    for (std::size_t k = b; k < e; ++k) s += o.kept[k];
    means.push_back(s / double(e - b));
    mean_index.push_back(0.5 * double(b + e - 1));
  }
  std::vector<double> ms(means.size(), 0.0);
  for (std::size_t k = 1; k < means.size(); ++k) ms[k] = ms[k - 1] + (means[k] - means[k - 1]).norm();
  o.length = ms.back();
  o.u.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double fi = double(i);
    const auto it = std::upper_bound(mean_index.begin(), mean_index.end(), fi);
    if (it == mean_index.begin()) {
      o.u[i] = 0;
    } else if (it == mean_index.end()) {
      o.u[i] = o.length;
    } else {
      const std::size_t k = std::size_t(std::distance(mean_index.begin(), it));
      const double f = (fi - mean_index[k - 1]) / (mean_index[k] - mean_index[k - 1]);
      o.u[i] = ms[k - 1] + f * (ms[k] - ms[k - 1]);
    }
  }
  for (int k = 0; k < kSignatureSamples; ++k) {
    const double t = o.length * k / (kSignatureSamples - 1);
    const auto it = std::upper_bound(ms.begin(), ms.end(), t);
    std::size_t j = std::size_t(std::distance(ms.begin(), it));
    j = std::clamp<std::size_t>(j, 1, means.size() - 1 + (means.size() == 1));
    Vector3d p = means.back();
    if (means.size() > 1) {
      const double span = ms[j] - ms[j - 1];
      p = span > 0 ? Vector3d(means[j - 1] + (means[j] - means[j - 1]) * ((t - ms[j - 1]) / span)) : means[j];
    }
    o.signature.push_back(p);
    o.signature_u.push_back(t);
  }
  Vector3d c = Vector3d::Zero();
  for (const auto& p : o.kept) c += p;
  c /= double(m);
  Matrix3d cov = Matrix3d::Zero();
  for (const auto& p : o.kept) cov += (p - c) * (p - c).transpose();
  const Eigen::JacobiSVD<Matrix3d> svd(cov);
  const auto sv = svd.singularValues();
  o.straightness = sv(0) > 0 ? std::sqrt(sv(1) / sv(0)) : 0;
  return o;
}

// A start: the observation placed on the model with the arc position of its
// first point and its direction.
struct Start {
  Isometry3d T = Isometry3d::Identity();
  double offset = 0;
  int dir = 1;
  double rms = 0;
};

double signatureFit(const ModelCurve& model, const Observation& o, double offset, int dir, Isometry3d& T) {
  std::vector<Vector3d> to(o.signature.size());
  for (std::size_t k = 0; k < to.size(); ++k) to[k] = model.at(offset + dir * o.signature_u[k]);
  T = rigidTransformSvd(o.signature, to);
  double e = 0;
  for (std::size_t k = 0; k < to.size(); ++k) e += (T * o.signature[k] - to[k]).squaredNorm();
  return std::sqrt(e / double(to.size()));
}

// `approach` (the model's mean tool Z, zero for none) seen from the camera
// at the origin of the observed frame: a placement that points it at the
// camera shows the seam from behind the part. A planar seam's mirror image
// is the same seam turned over, so without this a stretch of an S fits its
// mirrored stretch as well as its own.
bool seenFromFront(const Isometry3d& model_T_observed, const Vector3d& approach, const Vector3d& view) {
  if (approach.squaredNorm() < 1e-12 || view.squaredNorm() < 1e-12) return true;
  return (model_T_observed.linear().transpose() * approach).dot(view) > 0;
}

std::vector<Start> globalStarts(const ModelCurve& model, const Observation& o, int wanted, const Vector3d& approach,
                                const Vector3d& view) {
  std::vector<Start> all;
  double lo = 0, hi = 0;
  if (model.closed) {
    hi = model.length;
  } else {
    lo = std::min(0.0, model.length - o.length);
    hi = std::max(0.0, model.length - o.length);
  }
  const int steps =
      model.closed ? kStartOffsets : std::max(1, int(std::ceil(kStartOffsets * (hi - lo) / model.length)));
  const double step = steps > 0 ? (hi - lo) / steps : 0;
  for (int dir : {1, -1}) {
    for (int k = 0; k <= steps - (model.closed ? 1 : 0); ++k) {
      Start s;
      s.dir = dir;
      // Reversed, the first point sits at the far end of the covered stretch.
      s.offset = lo + k * step + (dir < 0 ? o.length : 0);
      s.rms = signatureFit(model, o, s.offset, dir, s.T);
      all.push_back(s);
    }
  }
  std::sort(all.begin(), all.end(), [](const Start& a, const Start& b) { return a.rms < b.rms; });
  std::vector<Start> chosen;
  const double separation = std::max(2 * step, 0.1 * o.length);
  for (const auto& s : all) {
    bool near = false;
    for (const auto& c : chosen) {
      double d = std::abs(s.offset - c.offset);
      if (model.closed) d = std::min(d, model.length - d);
      near = near || (c.dir == s.dir && d < separation);
    }
    if (near || !seenFromFront(s.T, approach, view)) continue;
    // Refine the offset by halving steps about it.
    Start r = s;
    for (double h = step / 2; h > 0.05; h /= 2)
      for (double sign : {-1.0, 1.0}) {
        Start t = r;
        t.offset += sign * h;
        t.rms = signatureFit(model, o, t.offset, t.dir, t.T);
        if (t.rms < r.rms) r = t;
      }
    chosen.push_back(r);
    if (int(chosen.size()) >= wanted) break;
  }
  return chosen;
}

struct IcpOutcome {
  Isometry3d T = Isometry3d::Identity();
  int iterations = 0;
  std::vector<Foot> feet;
};

// Point-to-curve ICP (default, step 3) on the points `idx` of the
// observation, feet initialised from the start's arc-length placement.
IcpOutcome icpToCurve(const ModelCurve& model, const Observation& o, const std::vector<std::size_t>& idx,
                      const Start& start, double pair_mm, int max_iterations, double tol_mm, bool global_check) {
  IcpOutcome out;
  out.T = start.T;
  out.feet.resize(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k)
    out.feet[k].seg = model.segmentAt(start.offset + start.dir * o.u[idx[k]]);
  std::vector<Vector3d> c(idx.size());
  std::vector<double> r(idx.size());
  bool checked = !global_check;
  for (int it = 0; it < max_iterations; ++it) {
    Vector3d mean = Vector3d::Zero();
    for (std::size_t k = 0; k < idx.size(); ++k) {
      c[k] = out.T * o.kept[idx[k]];
      mean += c[k];
      out.feet[k] = walkFoot(model, out.feet[k].seg, c[k]);
      r[k] = std::sqrt(out.feet[k].d2);
    }
    mean /= double(idx.size());
    std::vector<double> used;
    for (std::size_t k = 0; k < idx.size(); ++k)
      if (!out.feet[k].beyond && r[k] <= pair_mm) used.push_back(r[k]);
    if (used.size() < 6) break;
    const double scale = std::max(1.4826 * upperMedian(used), kMinScaleMm);
    const double cut = kTukeyC * scale;
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    double extent = 0;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const Foot& f = out.feet[k];
      if (f.beyond || r[k] > pair_mm || r[k] >= cut) continue;
      const double q = r[k] / cut, w = (1 - q * q) * (1 - q * q);
      const Matrix3d P = Matrix3d::Identity() - f.t * f.t.transpose();
      const Vector3d x = c[k] - mean;
      extent = std::max(extent, x.norm());
      Eigen::Matrix<double, 3, 6> J;
      Matrix3d skew;
      skew << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
      J.leftCols<3>() = -P * skew;
      J.rightCols<3>() = P;
      const Vector3d e = P * (c[k] - f.f);
      H += w * J.transpose() * J;
      g += w * J.transpose() * e;
    }
    H.diagonal().array() += 1e-9 * (H.trace() + 1);
    const Eigen::Matrix<double, 6, 1> delta = -H.ldlt().solve(g);
    const Vector3d w = delta.head<3>(), dt = delta.tail<3>();
    Isometry3d step = Isometry3d::Identity();
    if (w.norm() > 0) step.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    step.translation() = mean + dt - step.linear() * mean;
    out.T = step * out.T;
    out.iterations = it + 1;
    if (w.norm() * extent + dt.norm() < tol_mm) {
      if (checked) break;
      // Converged on walked feet: the global nearest may lie elsewhere.
      checked = true;
      for (std::size_t k = 0; k < idx.size(); ++k) {
        const Foot g2 = nearestFoot(model, out.T * o.kept[idx[k]]);
        if (g2.d2 < out.feet[k].d2 - 1e-12) out.feet[k] = g2;
      }
    }
  }
  for (std::size_t k = 0; k < idx.size(); ++k) out.feet[k] = walkFoot(model, out.feet[k].seg, out.T * o.kept[idx[k]]);
  return out;
}

// Seed 004 Eqs. 16-25 (paper004): model points to their nearest observed point.
IcpOutcome icpPaper(const std::vector<Vector3d>& model_pts, const std::vector<Vector3d>& observed, double pair_mm,
                    int max_iterations, double tol_mm) {
  IcpOutcome out;
  Vector3d cm = Vector3d::Zero(), co = Vector3d::Zero();
  for (const auto& p : model_pts) cm += p;
  for (const auto& p : observed) co += p;
  out.T.translation() = cm / double(model_pts.size()) - co / double(observed.size());
  pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);
  tree.setInputCloud(toCloud(observed));
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < max_iterations; ++it) {
    const Isometry3d inv = out.T.inverse();
    std::vector<Vector3d> from, to;
    for (const auto& w : model_pts) {
      const Vector3d q = inv * w;
      tree.nearestKSearch(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())), 1, idx, d2);
      if (std::sqrt(double(d2[0])) > pair_mm) continue;  // s_ij = 0
      from.push_back(observed[std::size_t(idx[0])]);
      to.push_back(w);
    }
    if (from.size() < 3) break;
    out.T = rigidTransformSvd(from, to);
    out.iterations = it + 1;
    double e = 0;
    for (std::size_t k = 0; k < from.size(); ++k) e += (out.T * from[k] - to[k]).squaredNorm();
    e /= double(from.size());
    if (e < tol_mm * tol_mm || previous - e < 1e-10) break;
    previous = e;
  }
  return out;
}

// The share of a model's length that feet cover, in 1 mm bins.
class Coverage {
 public:
  explicit Coverage(const ModelCurve& model)
      : model_(model), hit_(std::max<std::size_t>(1, std::size_t(std::ceil(model.length))), 0) {}
  void mark(const Foot& f) {
    const double arc = model_.s[f.seg] + f.u * (model_.s[f.seg + 1] - model_.s[f.seg]);
    hit_[std::min(hit_.size() - 1, std::size_t(arc / model_.length * double(hit_.size())))] = 1;
  }
  double fraction() const { return double(std::count(hit_.begin(), hit_.end(), 1)) / double(hit_.size()); }

 private:
  const ModelCurve& model_;
  std::vector<char> hit_;
};

// The score of a placement against the model, over every observed point.
// `feet` (optional) are the feet of the observation's kept points under T,
// from the ICP that found it; the others are searched.
void scorePlacement(const ModelCurve& model, const std::vector<Vector3d>& observed, const Isometry3d& T,
                    double inlier_mm, bool paper, SeamModelScore& s, std::vector<double>* residuals,
                    const Observation* o = nullptr, const std::vector<Foot>* feet = nullptr) {
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  double sum = 0, trunc = 0, in_sum = 0;
  std::size_t inliers = 0;
  Coverage covered(model);
  if (residuals) residuals->assign(observed.size(), 0.0);
  std::vector<const Foot*> given(observed.size(), nullptr);
  if (o && feet)
    for (std::size_t k = 0; k < feet->size(); ++k) given[o->from[k]] = &(*feet)[k];
  for (std::size_t i = 0; i < observed.size(); ++i) {
    double d = 0;
    if (paper) {
      const Vector3d x = T * observed[i];
      model.tree.nearestKSearch(pcl::PointXYZ(float(x.x()), float(x.y()), float(x.z())), 1, idx, d2);
      d = (model.v[std::size_t(idx[0])] - x).norm();
    } else {
      const Foot f = given[i] ? *given[i] : nearestFoot(model, T * observed[i]);
      d = std::sqrt(f.d2);
      if (d <= inlier_mm && !f.beyond) {
        covered.mark(f);
      }
    }
    if (residuals) (*residuals)[i] = d;
    sum += d * d;
    trunc += std::min(d * d, inlier_mm * inlier_mm);
    if (d <= inlier_mm) {
      ++inliers;
      in_sum += d * d;
    }
  }
  const double n = double(observed.size());
  s.dist_mm2 = sum / n;
  s.score = paper ? s.dist_mm2 : trunc / n;
  s.inliers = inliers;
  s.inlier_fraction = double(inliers) / n;
  s.rms_mm = inliers ? std::sqrt(in_sum / double(inliers)) : 0;
  s.coverage = paper ? 0 : covered.fraction();
  s.refined = true;
}

// The same from the subsample's feet alone (a model left unrefined); the
// points dropped before the start (`removed` of `observed`) count as misses,
// as they do in scorePlacement.
void scoreSubsample(const ModelCurve& model, const std::vector<Foot>& feet, std::size_t observed, std::size_t removed,
                    double inlier_mm, SeamModelScore& s) {
  double sum = 0, trunc = 0, in_sum = 0;
  std::size_t in = 0;
  Coverage covered(model);
  for (const Foot& f : feet) {
    sum += f.d2;
    trunc += std::min(f.d2, inlier_mm * inlier_mm);
    if (f.d2 <= inlier_mm * inlier_mm) {
      ++in;
      in_sum += f.d2;
      if (!f.beyond) {
        covered.mark(f);
      }
    }
  }
  const double n = double(std::max<std::size_t>(1, feet.size()));
  const double kept = double(observed - removed) / double(observed);
  s.dist_mm2 = std::numeric_limits<double>::quiet_NaN();  // the dropped points' distances are not known
  s.score = kept * trunc / n + (1 - kept) * inlier_mm * inlier_mm;
  s.inlier_fraction = kept * double(in) / n;
  s.inliers = std::size_t(std::lround(s.inlier_fraction * double(observed)));
  s.rms_mm = in ? std::sqrt(in_sum / double(in)) : 0;
  s.coverage = covered.fraction();
  s.refined = false;
}

// The largest distance between the model's path under two placements: the
// model's points moved by observed_T_model of `a`, from the curve moved by `b`.
double placementGap(const ModelCurve& model, const Isometry3d& a_model_T_observed,
                    const Isometry3d& b_model_T_observed) {
  const Isometry3d b_a = b_model_T_observed * a_model_T_observed.inverse();
  double gap = 0;
  const std::size_t step = std::max<std::size_t>(1, model.v.size() / 64);
  for (std::size_t i = 0; i < model.v.size(); i += step)
    gap = std::max(gap, std::sqrt(nearestFoot(model, b_a * model.v[i]).d2));
  return gap;
}

}  // namespace

const StageDecl& seamMatcherDecl() {
  static const StageDecl d = [] {
    StageDecl s{"match",
                QT_TRANSLATE_NOOP("wb::Params", "Match to CAD"),
                QT_TRANSLATE_NOOP("wb::Params",
                                  "Finds which model seam of the library an observed seam is, where the part lies, "
                                  "and moves the model's complete path onto it."),
                {}};
    s.params.push_back(
        Param::choice("method", {"default", "paper004"})
            .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
            .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Point-to-curve ICP from a global start (robust)"),
                           QT_TRANSLATE_NOOP("wb::Params", "Point-to-point ICP, model to observation (comparison)")})
            .byDefault("default")
            .help(QT_TRANSLATE_NOOP(
                "wb::Params",
                "default: the observation slid along each model's arc length for a start, then ICP on the "
                "distance to the model curve with robust weights, scored by the truncated distance; paper004: "
                "the ICP of Gao et al. (seed 004 §3.5), nearest points from the model to the observation, "
                "scored by its Dist (Eq. 26).")));
    s.params.push_back(Param::real("pair_distance_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Pair distance"))
                           .unit("mm")
                           .range(0, 1000, Bound::Exclusive)
                           .logScale(0.1, 1000)
                           .byDefault(10.0)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Pairs of points farther apart than this are left out of an ICP "
                                                   "step (seed 004's threshold on d_i).")));
    s.params.push_back(Param::real("inlier_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Inlier distance"))
                           .unit("mm")
                           .range(0, 100, Bound::Exclusive)
                           .logScale(0.01, 100)
                           .byDefault(1.0)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "An observed point this close to the matched model is an inlier; "
                                                   "farther ones count as this distance in the score.")));
    s.params.push_back(Param::integer("max_iterations")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Iterations"))
                           .range(1, 10000)
                           .step(10)
                           .byDefault(50)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "The most ICP iterations per model.")));
    s.params.push_back(Param::real("tolerance_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Tolerance"))
                           .unit("mm")
                           .range(0, 10, Bound::Exclusive)
                           .logScale(1e-5, 1)
                           .byDefault(0.0001)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "ICP stops when a step moves no point farther than this (paper004: "
                                                   "when the pairs' RMS error falls below it).")));
    s.params.push_back(Param::integer("starts")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Starts"))
                           .range(1, 20)
                           .step(1)
                           .byDefault(3)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The best placements along each model's length that ICP starts "
                                                   "from (default method).")));
    s.params.push_back(Param::boolean("view_check")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Seen from the front"))
                           .byDefault(true)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Leave out placements that would have the camera see the seam "
                                                   "from behind the part (the model's torch approach pointing at the "
                                                   "camera); turn off when the observed seam is not in a camera "
                                                   "frame.")));
    s.params.push_back(Param::real("ambiguity_margin")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Ambiguity margin"))
                           .range(0, 10)
                           .step(0.05)
                           .byDefault(0.25)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A second model whose score is within this fraction of the best "
                                                   "one's is reported as an ambiguous match.")));
    return s;
  }();
  return d;
}

json seamMatcherPaperPreset() { return {{"method", "paper004"}}; }

Isometry3d rigidTransformSvd(const std::vector<Vector3d>& from, const std::vector<Vector3d>& to,
                             const std::vector<double>* weights, bool* reflected) {
  if (reflected) *reflected = false;
  const std::size_t n = std::min(from.size(), to.size());
  double wsum = 0;
  std::size_t used = 0;
  Vector3d cf = Vector3d::Zero(), ct = Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights ? (*weights)[i] : 1.0;
    if (!(w > 0)) continue;
    cf += w * from[i];
    ct += w * to[i];
    wsum += w;
    ++used;
  }
  if (used < 3) return Isometry3d::Identity();
  cf /= wsum;
  ct /= wsum;
  Matrix3d H = Matrix3d::Zero();  // Eq. 23: the covariance of the centred sets (Eqs. 21-22)
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights ? (*weights)[i] : 1.0;
    if (w > 0) H += w * (from[i] - cf) * (to[i] - ct).transpose();
  }
  const Eigen::JacobiSVD<Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Matrix3d U = svd.matrixU(), V = svd.matrixV();
  Matrix3d D = Matrix3d::Identity();
  if ((V * U.transpose()).determinant() < 0) {  // a reflection fits better: the nearest rotation instead
    D(2, 2) = -1;
    if (reflected) *reflected = true;
  }
  Isometry3d T = Isometry3d::Identity();
  T.linear() = V * D * U.transpose();
  T.translation() = ct - T.linear() * cf;  // Eq. 25
  return T;
}

double seamDist(const std::vector<Vector3d>& model, const std::vector<Vector3d>& observed) {
  if (model.empty() || observed.empty()) return 0;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);
  tree.setInputCloud(toCloud(model));
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  double sum = 0;
  for (const auto& c : observed) {
    tree.nearestKSearch(pcl::PointXYZ(float(c.x()), float(c.y()), float(c.z())), 1, idx, d2);
    sum += (model[std::size_t(idx[0])] - c).squaredNorm();
  }
  return sum / double(observed.size());
}

SeamMatchResult matchSeam(const std::vector<Vector3d>& observed_in, const SeamModelLibrary& library, const json& params,
                          const std::string& source, Progress& progress) {
  const auto t0 = Clock::now();
  const json p = validateParams(seamMatcherDecl(), params.is_null() ? json::object() : params, "match");
  SeamMatchResult r;
  r.method = p["method"].get<std::string>();
  const bool paper = r.method == "paper004";
  const double pair_mm = p["pair_distance_mm"].get<double>(), inlier_mm = p["inlier_mm"].get<double>();
  const double tol = p["tolerance_mm"].get<double>(), margin = p["ambiguity_margin"].get<double>();
  const int max_it = p["max_iterations"].get<int>(), starts = p["starts"].get<int>();
  const bool view_check = p["view_check"].get<bool>();
  if (library.models.empty())
    throwInput(library.source.empty() ? "models" : library.source, "the library has no models");
  std::vector<Vector3d> observed;
  for (const auto& q : observed_in)
    if (q.allFinite()) observed.push_back(q);
  if (observed.size() < 3)
    throwInput(source, "an observed seam needs at least 3 points, got " + std::to_string(observed.size()));
  r.observed_points = observed.size();

  const Observation o = observe(observed, !paper);
  if (!(o.length > 0)) throwInput(source, "the observed seam has no length (all its points coincide)");
  r.outliers_removed = observed.size() - o.kept.size();
  Vector3d view = Vector3d::Zero();  // from the camera (the origin) to the seam
  for (const auto& q : o.kept) view += q;
  if (view.norm() > 0) view.normalize();
  std::vector<std::size_t> all(o.kept.size()), sub;
  std::iota(all.begin(), all.end(), 0);
  const std::size_t stride = std::max<std::size_t>(1, o.kept.size() / kStartSubsample);
  for (std::size_t i = 0; i < o.kept.size(); i += stride) sub.push_back(i);

  // Per model: the global starts and ICP on the subsample (default), or the
  // paper's ICP on every point.
  struct Candidate {
    std::unique_ptr<ModelCurve> curve;
    IcpOutcome sub;  // the best start's ICP on the subsample
    Start start;
    double sub_score = std::numeric_limits<double>::infinity();
    std::vector<std::pair<Isometry3d, double>> tried;  // every start's placement and score
    int spent = 0;
  };
  std::vector<Candidate> cands(library.models.size());
  const double tau2 = inlier_mm * inlier_mm;
  for (std::size_t mi = 0; mi < library.models.size(); ++mi) {
    progress.checkCancelled();
    progress.setProgress(0.8 * double(mi) / double(library.models.size()));
    Candidate& c = cands[mi];
    c.curve = std::make_unique<ModelCurve>(library.models[mi]);
    SeamModelScore s;
    s.name = library.models[mi].name;
    if (paper) {
      const IcpOutcome icp = icpPaper(c.curve->v, observed, pair_mm, max_it, tol);
      s.model_T_observed = icp.T;
      s.iterations = icp.iterations;
      scorePlacement(*c.curve, observed, s.model_T_observed, inlier_mm, true, s, nullptr);
      r.scores.push_back(s);
      continue;
    }
    // The model's mean approach; none when its torch turns every way.
    Vector3d approach = Vector3d::Zero();
    if (view_check) {
      const std::vector<PlanPose> poses = seamModelPoses(library.models[mi]);
      for (const PlanPose& q : poses) approach += q.q * Vector3d::UnitZ();
      approach = approach.norm() > 0.3 * double(poses.size()) ? Vector3d(approach.normalized()) : Vector3d::Zero();
    }
    for (const Start& st : globalStarts(*c.curve, o, starts, approach, view)) {
      IcpOutcome icp = icpToCurve(*c.curve, o, sub, st, pair_mm, kStartIterations, tol * 10, false);
      c.spent += icp.iterations;
      double sc = 0;
      for (const Foot& f : icp.feet) sc += std::min(f.d2, tau2);
      sc /= double(sub.size());
      c.tried.emplace_back(icp.T, sc);
      if (sc < c.sub_score) {
        c.sub_score = sc;
        c.sub = std::move(icp);
        c.start = st;
      }
    }
    r.scores.push_back(s);
  }
  if (!paper) {
    // Every point for the models near the best; the others keep the
    // subsample's placement and score.
    double best_sub = std::numeric_limits<double>::infinity();
    for (const auto& c : cands) best_sub = std::min(best_sub, c.sub_score);
    for (std::size_t mi = 0; mi < cands.size(); ++mi) {
      progress.checkCancelled();
      Candidate& c = cands[mi];
      SeamModelScore& s = r.scores[mi];
      if (c.sub.feet.empty()) {  // no start seen from the front: every point a miss
        s.score = tau2;
        s.dist_mm2 = std::numeric_limits<double>::infinity();
        s.refined = false;
        continue;
      }
      if (c.sub_score > kRefineFactor * best_sub + kRefineFloor * tau2) {
        s.model_T_observed = c.sub.T;
        s.iterations = c.spent;
        scoreSubsample(*c.curve, c.sub.feet, observed.size(), r.outliers_removed, inlier_mm, s);
        continue;
      }
      // The feet start where the best start's arc positions put them (ICP
      // on the subsample moved it little), then walk.
      Start from = c.start;
      from.T = c.sub.T;
      const IcpOutcome full = icpToCurve(*c.curve, o, all, from, pair_mm, max_it, tol, true);
      s.model_T_observed = full.T;
      s.iterations = c.spent + full.iterations;
      scorePlacement(*c.curve, observed, full.T, inlier_mm, false, s, nullptr, &o, &full.feet);
    }
  }
  progress.setProgress(0.9);

  std::vector<std::size_t> order(r.scores.size());
  std::iota(order.begin(), order.end(), 0);
  // A model placed on the subsample only was far from the best: never chosen.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (r.scores[a].refined != r.scores[b].refined) return r.scores[a].refined;
    return r.scores[a].score < r.scores[b].score ||
           (r.scores[a].score == r.scores[b].score && r.scores[a].inliers > r.scores[b].inliers);
  });
  r.chosen = int(order[0]);
  const SeamModelScore& best = r.scores[order[0]];
  r.model = best.name;
  r.model_T_observed = best.model_T_observed;
  r.rms_mm = best.rms_mm;
  r.inliers = best.inliers;
  r.iterations = best.iterations;
  if (order.size() > 1 && r.scores[order[1]].refined) {
    const SeamModelScore& second = r.scores[order[1]];
    if (second.score <= best.score * (1 + margin) + 1e-12)
      r.warnings.push_back("ambiguous match: " + best.name + " (score " + formatNumber(best.score) + " mm2) and " +
                           second.name + " (score " + formatNumber(second.score) + " mm2) are within " +
                           formatNumber(100 * margin) + " % of each other");
  }
  if (!paper && o.straightness < 0.01)
    r.warnings.push_back(
        "the observed seam is straight: the part's rotation about it is not determined by it, so the path's torch "
        "frames may be turned about the seam");
  if (best.inlier_fraction < 0.5)
    r.warnings.push_back("only " + formatNumber(std::round(100 * best.inlier_fraction)) +
                         " % of the observed points lie within " + formatNumber(inlier_mm) + " mm of " + best.name);

  const SeamModel& chosen = library.models[std::size_t(r.chosen)];
  const ModelCurve& model = *cands[std::size_t(r.chosen)].curve;
  if (!paper) {
    // Another placement of the same model that fits as well but puts the
    // path elsewhere: a symmetric stretch (a lobe of an S) says too little.
    const Candidate& c = cands[std::size_t(r.chosen)];
    bool moved = false, symmetric = false;
    for (const auto& [T, score] : c.tried) {
      if (score > c.sub_score * (1 + margin) + 1e-12) continue;
      const double gap = placementGap(model, r.model_T_observed, T);
      if (gap > inlier_mm && !moved) {
        moved = true;
        r.warnings.push_back("ambiguous placement of " + r.model + ": another placement fits as well (score " +
                             formatNumber(score) + " against " + formatNumber(c.sub_score) +
                             " mm2 on the subsample) but moves the path by up to " + formatNumber(gap) +
                             " mm; observe more of the seam");
      } else if (gap <= inlier_mm && !symmetric) {
        // The same curve, but each model point elsewhere on it: a symmetric
        // seam (an S, a saddle), welded from another start or the other way.
        double shift = 0;
        const Isometry3d other = T * r.model_T_observed.inverse();
        for (std::size_t i = 0; i < model.v.size(); i += std::max<std::size_t>(1, model.v.size() / 64))
          shift = std::max(shift, (other * model.v[i] - model.v[i]).norm());
        if (shift > inlier_mm) {
          symmetric = true;
          r.warnings.push_back("symmetric seam: " + r.model + " fits as well turned onto itself (each point moved " +
                               "up to " + formatNumber(shift) +
                               " mm along it), so the path may start at another point or run the other way; the "
                               "part beyond the seam decides which");
        }
      }
    }
  }
  SeamModelScore again;
  scorePlacement(model, observed, r.model_T_observed, inlier_mm, paper, again, &r.residuals_mm);
  if (observed.size() != observed_in.size()) {  // residuals in the input's order, NaN for dropped points
    std::vector<double> full(observed_in.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0, k = 0; i < observed_in.size(); ++i)
      if (observed_in[i].allFinite()) full[i] = r.residuals_mm[k++];
    r.residuals_mm = std::move(full);
  }
  const Isometry3d observed_T_model = r.model_T_observed.inverse();
  for (PlanPose q : seamModelPoses(chosen)) {
    q.p = observed_T_model * q.p;
    q.q = Eigen::Quaterniond(observed_T_model.linear() * q.q.toRotationMatrix()).normalized();
    r.path.push_back(q);
  }
  for (const auto& q : chosen.points) r.model_curve.push_back(observed_T_model * q);
  r.timing_ms = msSince(t0);
  return r;
}

json seamMatchResultToJson(const SeamMatchResult& r) {
  json scores = json::array();
  for (const auto& s : r.scores)
    scores.push_back({{"name", s.name},
                      {"score", s.score},
                      {"dist_mm2", std::isfinite(s.dist_mm2) ? json(s.dist_mm2) : json(nullptr)},
                      {"rms_mm", s.rms_mm},
                      {"inliers", s.inliers},
                      {"inlier_fraction", s.inlier_fraction},
                      {"coverage", s.coverage},
                      {"iterations", s.iterations},
                      {"refined", s.refined},
                      {"model_T_observed", matrixJson(s.model_T_observed)}});
  json residuals = json::array();
  for (double d : r.residuals_mm) residuals.push_back(std::isfinite(d) ? json(d) : json(nullptr));
  return {{"method", r.method},
          {"model", r.model},
          {"scores", scores},
          {"model_T_observed", matrixJson(r.model_T_observed)},
          {"observed_T_model", matrixJson(r.model_T_observed.inverse())},
          {"rms_mm", r.rms_mm},
          {"iterations", r.iterations},
          {"inliers", r.inliers},
          {"observed_points", r.observed_points},
          {"outliers_removed", r.outliers_removed},
          {"inlier_fraction", r.chosen >= 0 ? r.scores[std::size_t(r.chosen)].inlier_fraction : 0.0},
          {"coverage", r.chosen >= 0 ? r.scores[std::size_t(r.chosen)].coverage : 0.0},
          {"poses", r.path.size()},
          {"residuals_mm", residuals},
          {"warnings", r.warnings},
          {"timing_ms", r.timing_ms}};
}

Plan seamMatchPlan(const SeamMatchResult& r, const SeamModelLibrary& library, const PlanFrame& frame) {
  if (r.chosen < 0) throwInput("match", "no model was matched");
  const SeamModel& m = library.models[std::size_t(r.chosen)];
  Plan plan;
  plan.frame_name = kCameraFrameName;
  PlanWeld w;
  w.id = m.name;
  w.process = m.process;
  w.speed_mm_s = m.process == WeldProcess::Arc ? m.speed_mm_s : 0;
  w.poses = r.path;
  if (m.process == WeldProcess::Spot) {
    for (const auto& q : r.path) {  // a spot model: one spot weld a pose
      PlanWeld spot = w;
      spot.id = m.name + "-" + std::to_string(plan.welds.size() + 1);
      spot.poses = {q};
      plan.welds.push_back(spot);
    }
  } else {
    plan.welds.push_back(w);
  }
  return placePlan(plan, frame);
}

}  // namespace wb
