#include "algorithms/planning/bead_layout.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wb {

using Eigen::Vector2d;

namespace {

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double signedArea(const std::vector<Vector2d>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * s;
}

// The parameter t in [0, 1] where a t^2 + b t reaches `target` (the area of a
// band or piece grows from 0 at t = 0 to a + b at t = 1), in the form that
// stays accurate when b is small (no root gap: the band starts at a point).
double solveQuadraticArea(double a, double b, double target) {
  if (target <= 0) return 0;
  const double disc = std::max(0.0, b * b + 4 * a * target);
  const double den = b + std::sqrt(disc);
  if (den <= 0) return 1;
  return std::clamp(2 * target / den, 0.0, 1.0);
}

// t where the area of poly(t), a quadratic in t with poly(0) of zero area,
// reaches `target`.
template <typename Poly>
double cutFor(Poly&& poly, double target) {
  const double half = std::abs(signedArea(poly(0.5))), whole = std::abs(signedArea(poly(1.0)));
  return solveQuadraticArea(2 * whole - 4 * half, 4 * half - whole, target);
}

bool parallel(const Vector2d& a, const Vector2d& b) {
  const double na = a.norm(), nb = b.norm();
  if (na < 1e-9 || nb < 1e-9) return false;
  return std::abs(cross(a, b)) / (na * nb) < std::sin(2.0 * M_PI / 180) && a.dot(b) > 0;
}

}  // namespace

double polygonArea(const std::vector<Vector2d>& polygon) { return std::abs(signedArea(polygon)); }

Vector2d polygonCentroid(const std::vector<Vector2d>& p) {
  double a = 0;
  Vector2d c = Vector2d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector2d& u = p[i];
    const Vector2d& v = p[(i + 1) % p.size()];
    const double w = cross(u, v);
    a += w;
    c += w * (u + v);
  }
  if (std::abs(a) < 1e-15) {  // degenerate: the mean of the corners
    Vector2d m = Vector2d::Zero();
    for (const auto& u : p) m += u;
    return p.empty() ? m : m / double(p.size());
  }
  return c / (3 * a);
}

std::vector<int> beadsPerLayer(double area_mm2, double bead_area_mm2, int layers) {
  if (!(bead_area_mm2 > 0)) throw std::invalid_argument("the bead area must be > 0");
  if (layers < 0) throw std::invalid_argument("the number of layers must be >= 0");
  int n = std::max(1, int(std::lround(std::max(0.0, area_mm2) / bead_area_mm2)));
  const int N = layers > 0 ? layers : std::max(1, int(std::lround((std::sqrt(8.0 * n + 1) - 1) / 2)));
  n = std::max(n, N);
  // Layer k holds about k beads' share: cumulative rounding of n k / W.
  const double W = 0.5 * N * (N + 1);
  std::vector<int> counts(std::size_t(N), 0);
  double cum = 0;
  long prev = 0;
  for (int k = 1; k <= N; ++k) {
    cum += k;
    const long upto = std::lround(n * cum / W);
    counts[std::size_t(k - 1)] = int(upto - prev);
    prev = upto;
  }
  // At least one a layer, taken from the fullest layer above.
  for (int k = 0; k < N; ++k) {
    while (counts[std::size_t(k)] < 1) {
      auto most = std::max_element(counts.begin() + k, counts.end());
      if (*most <= 1) break;
      --*most;
      ++counts[std::size_t(k)];
    }
  }
  return counts;
}

BeadLayout layoutBeads(const GrooveQuad& q, const std::vector<int>& beads_per_layer) {
  if (beads_per_layer.empty()) throw std::invalid_argument("no layers");
  for (int c : beads_per_layer)
    if (c < 1) throw std::invalid_argument("a layer without beads");
  const std::vector<Vector2d> poly{q[0], q[1], q[2], q[3]};
  const double S = signedArea(poly);
  if (!(S > 1e-9)) throw std::invalid_argument("the section has no area (or Pt1..Pt4 are not in order)");
  for (std::size_t i = 0; i < 4; ++i) {
    const Vector2d e0 = poly[(i + 1) % 4] - poly[i], e1 = poly[(i + 2) % 4] - poly[(i + 1) % 4];
    if (cross(e0, e1) < -1e-9 * (1 + e0.squaredNorm() + e1.squaredNorm()))
      throw std::invalid_argument("the section is not convex");
  }
  const Vector2d up = (0.5 * (q[0] + q[3]) - 0.5 * (q[1] + q[2])).normalized();
  auto L = [&](double t) -> Vector2d { return q[1] + t * (q[0] - q[1]); };
  auto R = [&](double t) -> Vector2d { return q[2] + t * (q[3] - q[2]); };

  BeadLayout out;
  out.beads_per_layer = beads_per_layer;
  out.area_mm2 = S;
  int n = 0;
  for (int c : beads_per_layer) n += c;
  double tau0 = 0;
  int below = 0;
  for (std::size_t k = 0; k < beads_per_layer.size(); ++k) {
    const int c = beads_per_layer[k];
    below += c;
    const double tau1 = k + 1 == beads_per_layer.size() ? 1.0
                                                        : cutFor(
                                                              [&](double t) {
                                                                return std::vector<Vector2d>{q[1], q[2], R(t), L(t)};
                                                              },
                                                              S * below / n);
    const Vector2d L0 = L(tau0), R0 = R(tau0), L1 = L(tau1), R1 = R(tau1);
    const double band = polygonArea({L0, R0, R1, L1});
    auto B = [&](double s) -> Vector2d { return L0 + s * (R0 - L0); };
    auto T = [&](double s) -> Vector2d { return L1 + s * (R1 - L1); };
    double s0 = 0;
    for (int j = 1; j <= c; ++j) {
      const double s1 = j == c ? 1.0
                               : cutFor(
                                     [&](double s) {
                                       return std::vector<Vector2d>{L0, B(s), T(s), L1};
                                     },
                                     band * j / c);
      Bead b;
      b.layer = int(k) + 1;
      b.bead = j;
      b.corner = {B(s0), B(s1), T(s1), T(s0)};
      const std::vector<Vector2d> piece{b.corner[0], b.corner[1], b.corner[2], b.corner[3]};
      b.area_mm2 = polygonArea(piece);
      b.centre = polygonCentroid(piece);
      b.parallelogram = parallel(b.corner[1] - b.corner[0], b.corner[2] - b.corner[3]) &&
                        parallel(b.corner[3] - b.corner[0], b.corner[2] - b.corner[1]);
      if (b.parallelogram) {
        const Vector2d d1 = b.corner[2] - b.corner[0], d2 = b.corner[3] - b.corner[1];
        const Vector2d d = d1.norm() >= d2.norm() ? d1 : d2;
        Vector2d a(-d.y(), d.x());
        a.normalize();
        b.axis = a.dot(up) >= 0 ? a : Vector2d(-a);
      } else {
        const Vector2d m = 0.5 * (b.corner[2] + b.corner[3]) - 0.5 * (b.corner[0] + b.corner[1]);
        b.axis = m.norm() > 1e-9 ? Vector2d(m.normalized()) : up;
      }
      out.beads.push_back(b);
      s0 = s1;
    }
    tau0 = tau1;
  }
  return out;
}

bool fitAffineMap(const std::vector<Vector2d>& from, const std::vector<Eigen::Vector3d>& to, AffineMap2To3& out,
                  double* rms) {
  const std::size_t n = from.size();
  if (n < 3 || to.size() != n) return false;
  Eigen::MatrixXd M(n, 3);
  Eigen::MatrixXd X(n, 3);
  for (std::size_t i = 0; i < n; ++i) {
    M.row(Eigen::Index(i)) << from[i].x(), from[i].y(), 1.0;
    X.row(Eigen::Index(i)) = to[i].transpose();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M);
  qr.setThreshold(1e-10);
  if (qr.rank() < 3) return false;
  const Eigen::MatrixXd P = qr.solve(X);  // 3 x 3: rows a_x, a_y, b
  out.A.col(0) = P.row(0).transpose();
  out.A.col(1) = P.row(1).transpose();
  out.b = P.row(2).transpose();
  if (rms) *rms = std::sqrt((M * P - X).squaredNorm() / double(n));
  return true;
}

double compensatedSpeed(double v_standard, double area_standard, double area_actual, double threshold, double v_min,
                        double v_max, bool* clamped) {
  double v = v_standard;
  if (area_actual > 0 && std::abs(area_actual - area_standard) > threshold * area_standard)
    v = v_standard * area_standard / area_actual;
  const double c = std::clamp(v, v_min, v_max);
  if (clamped) *clamped = c != v;
  return c;
}

}  // namespace wb
