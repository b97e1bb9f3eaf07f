#include "algorithms/inspection/weld_profile.h"
#include "algorithms/core/robust_stats.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace wb {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Least squares of the hinge y = a0 + [x < b] (c1 (b - x) + c2 (b - x)^2)
// for any toe b in O(log n): the normal equations need only sums of x^k
// (k <= 4) and x^k y (k <= 2) over the points below b, kept as prefix sums of
// the points sorted by x (x relative to the window's centre, for accuracy).
class Hinge {
 public:
  explicit Hinge(const std::vector<Eigen::Vector2d>& pts) {
    std::vector<Eigen::Vector2d> s = pts;
    std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
    x0_ = s.empty() ? 0 : 0.5 * (s.front().x() + s.back().x());
    xs_.resize(s.size());
    pre_.assign(s.size() + 1, Sums{});
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double x = s[i].x() - x0_, y = s[i].y(), x2 = x * x;
      xs_[i] = s[i].x();
      Sums t = pre_[i];
      t.n += 1, t.x += x, t.x2 += x2, t.x3 += x2 * x, t.x4 += x2 * x2;
      t.y += y, t.xy += x * y, t.x2y += x2 * y, t.yy += y * y;
      pre_[i + 1] = t;
    }
  }
  std::size_t size() const { return xs_.size(); }
  // Sum of squared residuals for the toe at b (inf when the bead or the plate
  // side has too few points to pin its part of the model).
  double sse(double b, Eigen::Vector3d& coef) const {
    const std::size_t k = std::size_t(std::lower_bound(xs_.begin(), xs_.end(), b) - xs_.begin());
    const std::size_t inside = k, outside = xs_.size() - k;
    if (inside < 3 || outside < 2) return kInf;
    const Sums& in = pre_[k];
    const Sums& all = pre_.back();
    const double c = b - x0_, c2 = c * c, c3 = c2 * c, c4 = c2 * c2;
    // Moments of u = c - x over the points inside the toe.
    const double u1 = in.n * c - in.x;
    const double u2 = in.n * c2 - 2 * c * in.x + in.x2;
    const double u3 = in.n * c3 - 3 * c2 * in.x + 3 * c * in.x2 - in.x3;
    const double u4 = in.n * c4 - 4 * c3 * in.x + 6 * c2 * in.x2 - 4 * c * in.x3 + in.x4;
    const double uy = c * in.y - in.xy, u2y = c2 * in.y - 2 * c * in.xy + in.x2y;
    Eigen::Matrix3d ata;
    ata << all.n, u1, u2, u1, u2, u3, u2, u3, u4;
    const Eigen::Vector3d aty(all.y, uy, u2y);
    Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
    if (ldlt.info() != Eigen::Success) return kInf;
    coef = ldlt.solve(aty);
    if (!coef.allFinite()) return kInf;
    return std::max(0.0, all.yy - 2 * coef.dot(aty) + coef.dot(ata * coef));
  }

 private:
  struct Sums {
    double n = 0, x = 0, x2 = 0, x3 = 0, x4 = 0, y = 0, xy = 0, x2y = 0, yy = 0;
  };
  double x0_ = 0;
  std::vector<double> xs_;
  std::vector<Sums> pre_;
};

// The best toe in [lo, hi]: a grid, then golden-section search around the
// best grid point (the SSE is continuous in b and smooth between the points).
double bestToe(const Hinge& h, double lo, double hi, Eigen::Vector3d& coef, double& sse) {
  const int steps = 96;
  double best_b = lo, best = kInf;
  Eigen::Vector3d c;
  for (int k = 0; k <= steps; ++k) {
    const double b = lo + (hi - lo) * k / steps;
    const double e = h.sse(b, c);
    if (e < best) best = e, best_b = b;
  }
  if (!std::isfinite(best)) {
    sse = kInf;
    return best_b;
  }
  const double step = (hi - lo) / steps;
  double a = std::max(lo, best_b - step), d = std::min(hi, best_b + step);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = d - g * (d - a), x2 = a + g * (d - a);
  double f1 = h.sse(x1, c), f2 = h.sse(x2, c);
  for (int it = 0; it < 40 && d - a > 1e-6; ++it) {
    if (f1 < f2) {
      d = x2, x2 = x1, f2 = f1;
      x1 = d - g * (d - a);
      f1 = h.sse(x1, c);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + g * (d - a);
      f2 = h.sse(x2, c);
    }
  }
  double b = 0.5 * (a + d);
  double e = h.sse(b, c);
  if (!(e <= best)) {  // the grid point was better (flat or noisy SSE)
    b = best_b;
    e = h.sse(b, c);
  }
  coef = c;
  sse = e;
  return b;
}

}  // namespace

ToeFit fitHinge(const std::vector<Eigen::Vector2d>& all, double x_lo, double x_hi, double b_lo, double b_hi,
                double sigma) {
  ToeFit r;
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : all)
    if (p.x() >= x_lo && p.x() <= x_hi) pts.push_back(p);
  const double floor_sigma = std::max(sigma, 1e-4);
  Eigen::Vector3d coef = Eigen::Vector3d::Zero();
  double sse = kInf, b = b_lo;
  for (int round = 0; round < 3; ++round) {
    if (pts.size() < 8) {
      r.problem = "too few points around the toe (" + std::to_string(pts.size()) + ")";
      return r;
    }
    const Hinge hinge(pts);
    b = bestToe(hinge, b_lo, b_hi, coef, sse);
    if (!std::isfinite(sse)) {
      r.problem = "the points around the toe do not pin a plate line and a bead face";
      return r;
    }
    // Trim residuals beyond 4 robust sigmas (outliers along the viewing rays).
    std::vector<double> res(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double u = std::max(b - pts[i].x(), 0.0);
      res[i] = pts[i].y() - (coef[0] + coef[1] * u + coef[2] * u * u);
    }
    std::vector<double> absres(res.size());
    for (std::size_t i = 0; i < res.size(); ++i) absres[i] = std::abs(res[i]);
    const double scale = std::max(floor_sigma, 1.4826 * upperMedian(absres));
    std::vector<Eigen::Vector2d> kept;
    kept.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (absres[i] <= 4 * scale) kept.push_back(pts[i]);
    if (kept.size() == pts.size()) break;
    pts.swap(kept);
  }
  r.toe_mm = b;
  r.plate_offset_mm = coef[0];
  r.slope = coef[1];
  r.contact_deg = std::atan(coef[1]) * kRadToDeg;
  r.rms_mm = std::sqrt(sse / double(pts.size()));
  r.used = int(pts.size());
  if (!(coef[1] > 0)) {
    r.problem = "the profile does not rise from the plate at the toe";
    return r;
  }
  r.ok = true;
  return r;
}

ToeFit fitSteepToe(const std::vector<Eigen::Vector2d>& pts, double toe, double plate, double sigma, double radius) {
  ToeFit r;
  const Eigen::Vector2d t0(toe, plate);
  // Above the plate's noise and clear of it: a steep face is 0.1 mm up
  // within about 0.12 mm of its toe, a noisy plate point rarely is.
  const double lift = std::max(3 * std::max(sigma, 1e-4), 0.1);
  // The face near the toe: above the plate's noise, within `radius` of the toe.
  std::vector<Eigen::Vector2d> face;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pts)
    if (p.y() - plate > lift && (p - t0).norm() < radius) face.push_back(p), c += p;
  if (face.size() < 8) {
    r.problem = "too few points on the face near the toe";
    return r;
  }
  c /= double(face.size());
  // Frame along the secant from the toe to the face's centroid: there the
  // face is a shallow curve v(u) = q0 + q1 u + q2 u^2.
  const Eigen::Vector2d d = (c - t0).normalized(), e(-d.y(), d.x());
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  double sse = 0;
  for (int round = 0; round < 3; ++round) {
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atv = Eigen::Vector3d::Zero();
    for (const auto& p : face) {
      const double u = (p - t0).dot(d), v = (p - t0).dot(e);
      const Eigen::Vector3d f(1, u, u * u);
      ata += f * f.transpose();
      atv += f * v;
    }
    Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
    q = ldlt.solve(atv);
    if (ldlt.info() != Eigen::Success || !q.allFinite()) {
      r.problem = "the face near the toe is degenerate";
      return r;
    }
    std::vector<double> absres;
    sse = 0;
    for (const auto& p : face) {
      const double u = (p - t0).dot(d), e_v = (p - t0).dot(e) - (q[0] + q[1] * u + q[2] * u * u);
      absres.push_back(std::abs(e_v));
      sse += e_v * e_v;
    }
    const double scale = std::max(std::max(sigma, 1e-4), 1.4826 * upperMedian(absres));
    std::vector<Eigen::Vector2d> kept;
    for (std::size_t i = 0; i < face.size(); ++i)
      if (absres[i] <= 4 * scale) kept.push_back(face[i]);
    if (kept.size() == face.size() || kept.size() < 8) break;
    face.swap(kept);
  }
  // Where the curve meets the plate line y = plate: u d.y + v(u) e.y = 0.
  const double A = q[2] * e.y(), B = d.y() + q[1] * e.y(), C = q[0] * e.y();
  double u = std::nan("");
  if (std::abs(A) < 1e-12) {
    if (std::abs(B) > 1e-12) u = -C / B;
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double r1 = (-B + std::sqrt(disc)) / (2 * A), r2 = (-B - std::sqrt(disc)) / (2 * A);
      u = std::abs(r1) < std::abs(r2) ? r1 : r2;
    }
  }
  if (!std::isfinite(u) || std::abs(u) > radius) {
    r.problem = "the face near the toe does not reach the plate";
    return r;
  }
  const double v = q[0] + q[1] * u + q[2] * u * u;
  const Eigen::Vector2d at = t0 + u * d + v * e;
  Eigen::Vector2d tangent = d + (q[1] + 2 * q[2] * u) * e;
  if (tangent.y() < 0) tangent = -tangent;  // up the face
  r.toe_mm = at.x();
  r.contact_deg = std::atan2(tangent.y(), -tangent.x()) * kRadToDeg;
  r.slope = std::tan(std::min(r.contact_deg, 89.99) / kRadToDeg);
  r.plate_offset_mm = plate;
  r.rms_mm = std::sqrt(sse / double(face.size()));
  r.used = int(face.size());
  r.ok = true;
  return r;
}

ToeFit findToe(const std::vector<Eigen::Vector2d>& all, double sigma, const ToeOptions& opt) {
  ToeFit r;
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(all.size());
  for (const auto& p : all)
    if (p.x() > 0 && p.x() <= opt.x_max_mm) pts.push_back(p);
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x() > b.x(); });
  if (pts.size() < std::size_t(2 * opt.min_points)) {
    r.problem = "too few points near the plate (" + std::to_string(pts.size()) + ")";
    return r;
  }
  // Walk from the far end of the plate towards the root: the toe is the first
  // point that departs by more than k sigma and is followed (within
  // sustain_mm towards the root) by mostly departing points.
  const double thr = opt.k_sigma * std::max(sigma, 1e-4);
  const std::size_t n = pts.size();
  std::vector<int> dep_prefix(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) dep_prefix[i + 1] = dep_prefix[i] + (pts[i].y() > thr ? 1 : 0);
  // A departure followed, nearer the root, by plate again (sustain_mm of
  // mostly plate points) is an island on the plate (spatter, a tack, an
  // outlier cluster), not the toe: the bead stays off the plate up to the root.
  std::vector<std::size_t> window_end(n);
  {
    std::size_t end = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (end < i) end = i;
      while (end < n && pts[end].x() >= pts[i].x() - opt.sustain_mm) ++end;
      window_end[i] = end;
    }
  }
  std::vector<char> plate_after(n + 1, 0);  // a plate window starts at some k >= i
  for (std::size_t i = n; i-- > 0;) {
    const int count = int(window_end[i] - i), departing = dep_prefix[window_end[i]] - dep_prefix[i];
    const bool plate_window =
        pts[i].y() <= thr && count >= opt.min_points && departing <= (1 - opt.min_fraction) * count;
    plate_after[i] = plate_after[i + 1] || plate_window;
  }
  std::ptrdiff_t found = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (pts[i].y() <= thr) continue;
    const int count = int(window_end[i] - i), departing = dep_prefix[window_end[i]] - dep_prefix[i];
    if (count >= opt.min_points && departing >= opt.min_fraction * count && !plate_after[window_end[i]]) {
      found = std::ptrdiff_t(i);
      break;
    }
  }
  if (found < 0) {
    r.problem = "the profile never leaves the plate (no bead)";
    return r;
  }
  // Plate points must be seen beyond the toe, or the toe is not in view.
  int plate_beyond = 0;
  for (std::ptrdiff_t i = 0; i < found; ++i) plate_beyond += std::abs(pts[i].y()) <= thr ? 1 : 0;
  if (plate_beyond < opt.min_points) {
    r.problem = "no plate points beyond the bead (the toe is out of view)";
    return r;
  }
  const double coarse = pts[std::size_t(found)].x();
  const double w_in = opt.window_in_mm > 0 ? opt.window_in_mm : std::clamp(0.35 * coarse, 0.4, 1.5);
  const double w_out = opt.window_out_mm;
  r = fitHinge(pts, coarse - w_in, coarse + w_out, std::max(1e-3, coarse - 0.5 * w_in), coarse + 0.8 * w_out, sigma);
  r.coarse_mm = coarse;
  // A steep face (a convex bead) is no function of the distance along the
  // plate near the toe: refit it in a frame turned along the face.
  // (Beyond about 60 deg the hinge's toe drifts outwards: +0.07 mm at 84 deg.)
  if (r.ok && r.contact_deg > 60) {
    const ToeFit steep = fitSteepToe(pts, r.toe_mm, r.plate_offset_mm, sigma, std::max(w_in, 0.8));
    // The hinge is close at these angles: a far-off refit is a bad one.
    if (steep.ok && std::abs(steep.toe_mm - r.toe_mm) < 0.4 && steep.contact_deg > r.contact_deg - 10) {
      r.toe_mm = steep.toe_mm;
      r.contact_deg = steep.contact_deg;
      r.slope = steep.slope;
      r.rms_mm = steep.rms_mm;
      r.used = steep.used;
    }
  }
  return r;
}

double throatOf(const Eigen::Vector2d& root, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = a - root, v = b - root, c = b - a;
  const double len = c.norm();
  if (len <= 0) return u.norm();
  return std::abs(u.x() * v.y() - u.y() * v.x()) / len;
}

FaceFit fitFace(const std::vector<Eigen::Vector2d>& all, const Eigen::Vector2d& root, const Eigen::Vector2d& toe_a,
                const Eigen::Vector2d& toe_b, double sigma) {
  FaceFit r;
  const double len = (toe_b - toe_a).norm();
  if (!(len > 0)) {
    r.problem = "the toes coincide";
    return r;
  }
  const Eigen::Vector2d d = (toe_b - toe_a) / len;
  Eigen::Vector2d nrm(-d.y(), d.x());
  if (nrm.dot(toe_a - root) < 0) nrm = -nrm;
  struct Sample {
    double xi, eta;
  };
  std::vector<Sample> s;
  for (const auto& p : all) {
    const double xi = (p - toe_a).dot(d) / len;
    if (xi <= 0 || xi >= 1) continue;
    s.push_back({xi, (p - toe_a).dot(nrm)});
  }
  auto basis = [](double xi) {
    const double w = xi * (1 - xi), t = 2 * xi - 1;
    return Eigen::Vector3d(w, w * t, w * t * t);
  };
  const double floor_sigma = std::max(sigma, 1e-4);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double sse = 0;
  for (int round = 0; round < 4; ++round) {
    int thirds[3] = {0, 0, 0};
    for (const auto& q : s) thirds[std::min(2, int(q.xi * 3))] += 1;
    if (s.size() < 12 || thirds[0] < 3 || thirds[1] < 3 || thirds[2] < 3) {
      r.problem = "too few points on the bead face between the toes (" + std::to_string(s.size()) + ")";
      return r;
    }
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d aty = Eigen::Vector3d::Zero();
    for (const auto& q : s) {
      const Eigen::Vector3d f = basis(q.xi);
      ata += f * f.transpose();
      aty += f * q.eta;
    }
    Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
    c = ldlt.solve(aty);
    if (ldlt.info() != Eigen::Success || !c.allFinite()) {
      r.problem = "the bead face fit is degenerate";
      return r;
    }
    std::vector<double> absres(s.size());
    sse = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double e = s[i].eta - basis(s[i].xi).dot(c);
      absres[i] = std::abs(e);
      sse += e * e;
    }
    const double scale = std::max(floor_sigma, 1.4826 * upperMedian(absres));
    std::vector<Sample> kept;
    kept.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i)
      if (absres[i] <= 4 * scale) kept.push_back(s[i]);
    if (kept.size() == s.size()) break;
    s.swap(kept);
  }
  double hi = -kInf, lo = kInf;
  for (int k = 0; k <= 400; ++k) {
    const double e = basis(k / 400.0).dot(c);
    hi = std::max(hi, e);
    lo = std::min(lo, e);
  }
  r.convexity_mm = hi >= -lo ? hi : lo;
  // Integrals over [0, 1] of xi(1-xi), xi(1-xi)(2xi-1), xi(1-xi)(2xi-1)^2.
  r.segment_area_mm2 = len * (c[0] / 6.0 + c[2] / 30.0);
  r.rms_mm = std::sqrt(sse / double(s.size()));
  r.used = int(s.size());
  for (int k = 0; k < 3; ++k) r.c[k] = c[k];
  for (int k = 0; k <= 32; ++k) {
    const double xi = k / 32.0;
    r.curve.push_back(toe_a + xi * len * d + basis(xi).dot(c) * nrm);
  }
  r.ok = true;
  return r;
}

ProfileMetrics measureProfile(const std::vector<Eigen::Vector2d>& pts, double angle_deg, double sigma_base,
                              double sigma_rib, const ProfileOptions& opt) {
  ProfileMetrics m;
  const double th = angle_deg / kRadToDeg;
  const Eigen::Vector2d rib_dir(std::cos(th), std::sin(th)), rib_nrm(std::sin(th), -std::cos(th));
  // Each point to the nearer plate's own frame (distance along it from the
  // root, height above it): the bisector of the corner splits them.
  std::vector<Eigen::Vector2d> on_base, on_rib;
  on_base.reserve(pts.size());
  on_rib.reserve(pts.size());
  for (const auto& p : pts) {
    const double yb = p.y(), yr = p.dot(rib_nrm);
    if (yb <= yr)
      on_base.emplace_back(p.x(), yb);
    else
      on_rib.emplace_back(p.dot(rib_dir), yr);
  }
  m.base_fit = findToe(on_base, sigma_base, opt.toe);
  if (!m.base_fit.ok) {
    m.problem = "toe on the base: " + m.base_fit.problem;
    return m;
  }
  m.rib_fit = findToe(on_rib, sigma_rib, opt.toe);
  if (!m.rib_fit.ok) {
    m.problem = "toe on the rib: " + m.rib_fit.problem;
    return m;
  }
  m.leg_width_mm = m.base_fit.toe_mm;
  m.leg_height_mm = m.rib_fit.toe_mm;
  m.toe_base = Eigen::Vector2d(m.leg_width_mm, 0);
  m.toe_rib = m.leg_height_mm * rib_dir;
  m.throat_mm = throatOf(Eigen::Vector2d::Zero(), m.toe_base, m.toe_rib);
  m.face_width_mm = (m.toe_rib - m.toe_base).norm();
  m.asymmetry_mm = std::abs(m.leg_height_mm - m.leg_width_mm);
  m.toe_angle_base_deg = 180.0 - m.base_fit.contact_deg;
  m.toe_angle_rib_deg = 180.0 - m.rib_fit.contact_deg;
  m.face = fitFace(pts, Eigen::Vector2d::Zero(), m.toe_base, m.toe_rib, 0.5 * (sigma_base + sigma_rib));
  if (!m.face.ok) {
    m.problem = "bead face: " + m.face.problem;
    return m;
  }
  m.convexity_mm = m.face.convexity_mm;
  m.bead_rms_mm = m.face.rms_mm;
  m.area_mm2 = 0.5 * m.leg_width_mm * m.leg_height_mm * std::sin(th) + m.face.segment_area_mm2;
  m.ok = true;
  return m;
}

}  // namespace wb
