#include "algorithms/planning/cylinder_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "algorithms/core/math_constants.h"
#include "algorithms/geometry/circle_model.h"
#include "algorithms/geometry/ransac.h"

namespace wb {
namespace {

// Two unit vectors completing d (unit) to an orthonormal basis.
void basisAround(const Eigen::Vector3d& d, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d a = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = d.cross(a).normalized();
  v = d.cross(u);
}

// An even stride through n items giving at most `max` of them.
std::vector<int> strideSample(std::size_t n, std::size_t max) {
  std::vector<int> out;
  if (n == 0) return out;
  const double step = n > max ? double(n) / double(max) : 1.0;
  for (double k = 0; k < double(n) && out.size() < max; k += step) out.push_back(int(k));
  return out;
}

// The values at fractions f and 1 - f of the sorted order (no full sort).
std::pair<double, double> trimmedRange(std::vector<double> v, double f) {
  const std::size_t n = v.size(), a = std::size_t(f * n), b = n - 1 - a;
  std::nth_element(v.begin(), v.begin() + a, v.end());
  const double lo = v[a];
  std::nth_element(v.begin(), v.begin() + b, v.end());
  return {lo, v[b]};
}

}  // namespace

CylinderFit fitCylinder(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& hint,
                        const CylinderFitOptions& o) {
  CylinderFit out;
  const std::size_t n = points.size();
  if (n < 10) return out;
  const bool fixed = o.radius > 0;
  Eigen::Vector3d d0 = hint.normalized();
  Eigen::Vector3d u, v;
  basisAround(d0, u, v);

  const bool use_view = o.view.norm() > 0.5;
  auto nearSide = [&](const Eigen::Vector3d& x, const CylinderModel& c) {
    if (!use_view) return true;
    const Eigen::Vector3d w = x - c.point, up = (o.view - o.view.dot(c.direction) * c.direction).normalized();
    return (w - w.dot(c.direction) * c.direction).dot(up) >= -0.2 * c.radius;
  };

  // 0. The bar may be tilted against the hint (a smeared cross-section
  // would fit a wrong circle): the median cross-section position of slices
  // along the hint moves with the axis; Theil-Sen slopes of it (robust to
  // the slices where a crossing bar or a support adds points) tilt the hint.
  {
    std::vector<double> al(n);
    for (std::size_t i = 0; i < n; ++i) al[i] = points[i].dot(d0);
    const auto [lo, hi] = trimmedRange(al, 0.01);
    const int K = 12;
    std::vector<std::vector<double>> su(K), sv(K);
    for (std::size_t i = 0; i < n; ++i) {
      const int k = int((al[i] - lo) / (hi - lo + 1e-12) * K);
      if (k < 0 || k >= K) continue;
      su[k].push_back(points[i].dot(u));
      sv[k].push_back(points[i].dot(v));
    }
    std::vector<double> ts, mu, mv;
    auto median = [](std::vector<double>& x) {
      std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
      return x[x.size() / 2];
    };
    for (int k = 0; k < K; ++k) {
      if (su[k].size() < 20) continue;
      ts.push_back(lo + (k + 0.5) * (hi - lo) / K);
      mu.push_back(median(su[k]));
      mv.push_back(median(sv[k]));
    }
    if (ts.size() >= 4) {
      std::vector<double> slope_u, slope_v;
      for (std::size_t i = 0; i < ts.size(); ++i)
        for (std::size_t j = i + 1; j < ts.size(); ++j) {
          slope_u.push_back((mu[j] - mu[i]) / (ts[j] - ts[i]));
          slope_v.push_back((mv[j] - mv[i]) / (ts[j] - ts[i]));
        }
      const double a = median(slope_u), b = median(slope_v);
      if (std::abs(a) < 0.5 && std::abs(b) < 0.5) {
        d0 = (d0 + a * u + b * v).normalized();
        basisAround(d0, u, v);
      }
    }
  }

  // 1. Robust starts: circles through random points of the cross-section of
  // a part of the bar (what tilt is left smears a part less than the
  // whole), each refined by least squares on all points; the start that
  // ends with the most points on the cylinder wins. Several parts, because
  // a crossing bar or a support may crowd any one of them.
  std::vector<double> along(n);
  for (std::size_t i = 0; i < n; ++i) along[i] = points[i].dot(d0);
  // Not a structured binding: clang 14 (the fuzz build) refuses to capture
  // one in a lambda before C++20.
  const std::pair<double, double> a_range = trimmedRange(along, 0.01);
  const double a_lo = a_range.first, a_hi = a_range.second;
  auto part = [&](double f0, double f1) {
    std::vector<int> idx;
    const double lo = a_lo + f0 * (a_hi - a_lo), hi = a_lo + f1 * (a_hi - a_lo);
    for (std::size_t i = 0; i < n; ++i)
      if (along[i] >= lo && along[i] <= hi) idx.push_back(int(i));
    return idx;
  };
  const std::vector<int> fitset = strideSample(n, std::size_t(std::max(100, o.max_points)));
  // A fixed band (not one growing with the radius): a wrong, larger circle
  // then cannot hold a bar's whole visible arc.
  const double band0 = 2 * o.tolerance_mm;
  std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 7);

  auto attempt = [&](const std::vector<int>& chunk, CylinderModel& m) -> bool {
    if (chunk.size() < 50) return false;
    std::vector<int> sample;
    for (int k : strideSample(chunk.size(), 1200)) sample.push_back(chunk[k]);
    std::vector<Eigen::Vector2d> q(sample.size());
    for (std::size_t k = 0; k < sample.size(); ++k) q[k] = {points[sample[k]].dot(u), points[sample[k]].dot(v)};
    Eigen::Vector2d up2(o.view.dot(u), o.view.dot(v));
    const bool up2_ok = use_view && up2.norm() > 0.5;
    if (up2_ok) up2.normalize();
    struct Circle2 {
      Eigen::Vector2d c;
      double r;
    };
    geometry::RansacOptions ro;
    ro.maxIterations = o.ransac_hypotheses;
    ro.confidence = 0;  // a fixed number of hypotheses
    ro.sampleSize = fixed ? 2 : 3;
    const auto search = geometry::Ransac<Circle2>(ro).search(
        rng, q.size(),
        [&](std::mt19937_64& r, auto&& emit) {
          std::uint32_t i[3];
          geometry::drawSample(r, q.size(), fixed ? 2 : 3, i);
          if (fixed) {
            Eigen::Vector2d c[2];
            if (!geometry::circlesFromChord2(q[i[0]], q[i[1]], o.radius, 0.2 * o.radius, c)) return;
            emit(Circle2{c[0], o.radius});
            emit(Circle2{c[1], o.radius});
          } else {
            Circle2 c;
            if (!geometry::circleFromPoints2(q[i[0]], q[i[1]], q[i[2]], c.c, c.r)) return;
            if (c.r < o.min_radius || c.r > o.max_radius) return;
            emit(c);
          }
        },
        [&](const Circle2& c, double) {
          // MSAC: a truncated quadratic rewards the circle the points hug, not
          // one that merely passes through a thick band of them.
          double score = 0;
          std::size_t count = 0;
          for (const auto& p : q) {
            const double e = (p - c.c).norm() - c.r;
            if (std::abs(e) < band0 && (!up2_ok || (p - c.c).dot(up2) >= -0.2 * c.r))
              score += band0 * band0 - e * e, ++count;
          }
          return geometry::RansacScore{score, count};
        });
    const std::size_t best_count = search.empty() ? 0 : search.best[0].score.inliers;
    if (best_count < 10) return false;
    const Eigen::Vector2d best_c = search.best[0].model.c;
    const double best_r = search.best[0].model.r;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int k : sample) mean += points[k];
    mean /= double(sample.size());
    m.direction = d0;
    m.point = best_c.x() * u + best_c.y() * v + mean.dot(d0) * d0;
    m.radius = best_r;
    // 2. Least-squares rounds on a narrowing band, over the whole bar.
    const double bands[] = {band0, 1.5 * o.tolerance_mm, o.tolerance_mm, o.tolerance_mm};
    std::vector<Eigen::Vector3d> sel;
    for (double band : bands) {
      sel.clear();
      for (int k : fitset)
        if (std::abs(m.distance(points[k])) <= band && nearSide(points[k], m)) sel.push_back(points[k]);
      if (sel.size() < 10) return false;
      geometry::refitCylinder(sel, m, fixed);
      if (!fixed && (m.radius < o.min_radius || m.radius > o.max_radius)) return false;
    }
    return true;
  };
  // The start whose cylinder the points hug wins (MSAC score, as above):
  // counting points within the band alone can tie a wrong, larger cylinder
  // that shares the bar's top and picks up a support's edge.
  CylinderModel m;
  double best_score = 0;
  std::size_t best_support = 0;
  const double tol2 = o.tolerance_mm * o.tolerance_mm;
  for (const auto& [f0, f1] : std::vector<std::pair<double, double>>{{0.3, 0.7}, {0.0, 0.4}, {0.6, 1.0}, {0.0, 1.0}}) {
    CylinderModel c;
    if (!attempt(part(f0, f1), c)) continue;
    double score = 0, ss = 0;
    std::size_t support = 0;
    for (int k : fitset) {
      const double e = c.distance(points[k]);
      if (e * e <= tol2 && nearSide(points[k], c)) score += tol2 - e * e, ss += e * e, ++support;
    }
    if (score > best_score) best_score = score, best_support = support, m = c;
    // A start whose cylinder holds most of the points tightly (RMS well
    // inside the band) needs no other.
    if (support > fitset.size() / 2 && std::sqrt(ss / double(std::max<std::size_t>(1, support))) < 0.3 * o.tolerance_mm)
      break;
  }
  if (best_support < 10) return out;

  // 3. Inliers among all points, extent along the axis and angular coverage.
  Eigen::Vector3d a, b;
  basisAround(m.direction, a, b);
  std::vector<double> ts;
  std::vector<int> bins(36, 0);
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = m.distance(points[i]);
    if (std::abs(e) > o.tolerance_mm || !nearSide(points[i], m)) continue;
    out.inliers.push_back(int(i));
    ss += e * e;
    const Eigen::Vector3d w = points[i] - m.point;
    ts.push_back(w.dot(m.direction));
    const double ang = std::atan2(w.dot(b), w.dot(a)) * 180 / kPi + 180;
    bins[std::min(35, int(ang / 10))]++;
  }
  if (out.inliers.size() < 10) return out;
  out.rms_mm = std::sqrt(ss / double(out.inliers.size()));
  // A bin counts when it holds a share of the points, not a few strays.
  const std::size_t need = std::max<std::size_t>(5, out.inliers.size() / 100);
  out.arc_span_deg =
      10.0 * double(std::count_if(bins.begin(), bins.end(), [&](int c) { return std::size_t(c) >= need; }));
  const auto [t0, t1] = trimmedRange(ts, 0.005);
  // A bar's points run along its whole length (but where crossing bars hide
  // it); pieces of other bars that happen to fit a cylinder do not.
  {
    const double bin = std::max(0.5, m.radius);
    const int nb = std::max(1, int((t1 - t0) / bin));
    std::vector<int> occ(std::size_t(nb), 0);
    for (double t : ts)
      if (t >= t0 && t <= t1) occ[std::min(nb - 1, int((t - t0) / bin))]++;
    out.coverage = double(std::count_if(occ.begin(), occ.end(), [](int c) { return c >= 3; })) / nb;
  }
  m.point += 0.5 * (t0 + t1) * m.direction;
  if (m.direction.dot(d0) < 0) m.direction = -m.direction;
  out.t_min = -0.5 * (t1 - t0);
  out.t_max = 0.5 * (t1 - t0);
  out.model = m;
  out.ok = true;
  return out;
}

}  // namespace wb
