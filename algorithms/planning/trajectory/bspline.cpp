#include "algorithms/planning/trajectory/bspline.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "algorithms/core/error.h"

namespace wb::traj {

using Eigen::Vector3d;

namespace {

// 5-point Gauss-Legendre on [-1, 1].
constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};

double speedIntegral(const BSpline& c, double a, double b) {
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double s = 0;
  for (int k = 0; k < 5; ++k) s += kGaussW[k] * c.derivative(m + h * kGaussX[k]).norm();
  return s * h;
}

}  // namespace

BSpline::BSpline(std::vector<Vector3d> control, int degree, bool closed)
    : control_(std::move(control)), degree_(degree), closed_(closed) {
  const int n = int(control_.size()), p = degree_;
  if (closed_) {
    // Periodic uniform knots: u_i = (i - p) / n, the curve on [u_p, u_{n+p}] = [0, 1].
    for (int i = 0; i <= n + 2 * p; ++i) knots_.push_back(double(i - p) / n);
  } else {
    // Clamped uniform knots.
    for (int i = 0; i <= p; ++i) knots_.push_back(0);
    for (int i = 1; i < n - p; ++i) knots_.push_back(double(i) / (n - p));
    for (int i = 0; i <= p; ++i) knots_.push_back(1);
  }
}

double BSpline::span(double t, int& k) const {
  const int n = int(control_.size()), p = degree_;
  if (closed_) {
    t -= std::floor(t);
    k = p + std::min(n - 1, int(t * n));
  } else {
    t = std::clamp(t, 0.0, 1.0);
    const int spans = n - p;
    k = p + std::min(spans - 1, int(t * spans));
  }
  return t;
}

// The NURBS Book, A2.3 (DersBasisFuns), up to `order` derivatives.
static void dersBasis(const std::vector<double>& U, int k, double t, int p, int order,
                      std::vector<std::vector<double>>& ders) {
  std::vector<std::vector<double>> ndu(p + 1, std::vector<double>(p + 1, 0.0));
  std::vector<double> left(p + 1), right(p + 1);
  ndu[0][0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - U[k + 1 - j];
    right[j] = U[k + j] - t;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double tmp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    ndu[j][j] = saved;
  }
  ders.assign(order + 1, std::vector<double>(p + 1, 0.0));
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  std::vector<std::vector<double>> a(2, std::vector<double>(p + 1, 0.0));
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1;
    for (int kk = 1; kk <= order; ++kk) {
      double d = 0;
      const int rk = r - kk, pk = p - kk;
      if (r >= kk) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk, j2 = (r - 1 <= pk) ? kk - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][kk] = -a[s1][kk - 1] / ndu[pk + 1][r];
        d += a[s2][kk] * ndu[r][pk];
      }
      ders[kk][r] = d;
      std::swap(s1, s2);
    }
  }
  double f = p;
  for (int kk = 1; kk <= order; ++kk) {
    for (int j = 0; j <= p; ++j) ders[kk][j] *= f;
    f *= (p - kk);
  }
}

void BSpline::basis(double t, int& first, std::vector<double>& values) const {
  int k;
  t = span(t, k);
  std::vector<std::vector<double>> d;
  dersBasis(knots_, k, t, degree_, 0, d);
  values = d[0];
  first = k - degree_;
}

Vector3d BSpline::eval(double t) const {
  int first;
  std::vector<double> b;
  basis(t, first, b);
  Vector3d s = Vector3d::Zero();
  for (int j = 0; j <= degree_; ++j) s += b[j] * control_[controlIndex(first + j)];
  return s;
}

Vector3d BSpline::derivative(double t, int order) const {
  int k;
  t = span(t, k);
  std::vector<std::vector<double>> d;
  dersBasis(knots_, k, t, degree_, std::min(order, degree_), d);
  if (order > degree_) return Vector3d::Zero();
  Vector3d s = Vector3d::Zero();
  for (int j = 0; j <= degree_; ++j) s += d[order][j] * control_[controlIndex(k - degree_ + j)];
  return s;
}

double BSpline::length() const {
  const int spans = closed_ ? int(control_.size()) : int(control_.size()) - degree_;
  double s = 0;
  for (int i = 0; i < spans; ++i)
    for (int sub = 0; sub < 4; ++sub) {
      const double a = (i + sub / 4.0) / spans, b = (i + (sub + 1) / 4.0) / spans;
      s += speedIntegral(*this, a, b);
    }
  return s;
}

double BSpline::closestParameter(const Vector3d& x) const {
  const int spans = closed_ ? int(control_.size()) : int(control_.size()) - degree_;
  const int samples = 20 * spans;
  double best_t = 0, best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= samples; ++i) {
    const double t = double(i) / samples;
    const double d = (eval(t) - x).squaredNorm();
    if (d < best) best = d, best_t = t;
  }
  double t = best_t;
  for (int it = 0; it < 8; ++it) {
    const Vector3d c = eval(t) - x, d1 = derivative(t, 1), d2 = derivative(t, 2);
    const double f = d1.dot(c), fp = d2.dot(c) + d1.squaredNorm();
    if (!(fp > 0)) break;
    double nt = t - f / fp;
    if (!closed_) nt = std::clamp(nt, 0.0, 1.0);
    if (std::abs(nt - t) < 1e-12) break;
    t = nt;
  }
  return closed_ ? t - std::floor(t) : t;
}

const StageDecl& bsplineFitDecl() {
  static const StageDecl d{
      "bspline_fit",
      QT_TRANSLATE_NOOP("wb::Params", "B-spline fit"),
      QT_TRANSLATE_NOOP("wb::Params", "Least-squares B-spline through noisy seam points (seed 001, seed 004)."),
      {
          Param::integer("control_points")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Control points"))
              .range(2, 1000)
              .byDefault(10)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Number of control points (seed 001: 10).")),
          Param::integer("degree")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Degree"))
              .range(1, 5)
              .byDefault(3)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Polynomial degree of the spans (3 = cubic).")),
          Param::boolean("closed")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Closed"))
              .byDefault(false)
              .help(QT_TRANSLATE_NOOP("wb::Params", "A closed loop (a pipe saddle) instead of an open seam.")),
          Param::integer("parameter_iterations")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Parameter corrections"))
              .range(0, 50)
              .byDefault(5)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "Times the points' curve parameters are moved to their nearest curve points and the "
                  "control points solved again.")),
      }};
  return d;
}

BSplineFitOptions bsplineFitOptionsFrom(const nlohmann::json& p) {
  BSplineFitOptions o;
  o.control_points = p["control_points"].get<int>();
  o.degree = p["degree"].get<int>();
  o.closed = p["closed"].get<bool>();
  o.parameter_iterations = p["parameter_iterations"].get<int>();
  return o;
}

BSplineFit fitBSpline(const std::vector<Vector3d>& X, const BSplineFitOptions& o, const std::string& source) {
  const int n = o.control_points, p = o.degree;
  if (p < 1) throwInput(source, "B-spline fit: degree must be at least 1, got " + std::to_string(p));
  if (n < p + 1 || (o.closed && n < p))
    throwInput(source, "B-spline fit: " + std::to_string(n) + " control points are too few for degree " +
                           std::to_string(p) + " (need at least " + std::to_string(p + 1) + ")");
  if (X.size() < std::size_t(n) + 1)
    throwInput(source, "B-spline fit: " + std::to_string(X.size()) + " points cannot fix " + std::to_string(n) +
                           " control points (need more points than control points)");
  for (std::size_t i = 0; i < X.size(); ++i)
    if (!X[i].allFinite()) throwInput(source, "B-spline fit: point " + std::to_string(i) + " is not finite");

  // Chord-length parameters.
  std::vector<double> t(X.size(), 0.0);
  double total = 0;
  for (std::size_t i = 1; i < X.size(); ++i) t[i] = total += (X[i] - X[i - 1]).norm();
  if (o.closed) total += (X.front() - X.back()).norm();
  if (!(total > 0)) throwInput(source, "B-spline fit: all points coincide");
  for (auto& v : t) v /= total;

  BSplineFit fit;
  // The control points only fix the knots and the basis; a placeholder set
  // gives the basis functions.
  BSpline shape(std::vector<Vector3d>(std::size_t(n), Vector3d::Zero()), p, o.closed);
  auto solve = [&]() {
    // Normal equations A^T A Q = A^T X (seed 004 Eq. 14); A is sparse and
    // banded, its Gram matrix small (n x n), so it is accumulated densely.
    Eigen::MatrixXd AtA = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd AtX = Eigen::MatrixXd::Zero(n, 3);
    std::vector<double> b;
    int first;
    for (std::size_t i = 0; i < X.size(); ++i) {
      shape.basis(t[i], first, b);
      for (int a = 0; a <= p; ++a) {
        const int ia = shape.controlIndex(first + a);
        AtX.row(ia) += b[a] * X[i].transpose();
        for (int c = 0; c <= p; ++c) AtA(ia, shape.controlIndex(first + c)) += b[a] * b[c];
      }
    }
    // A tiny ridge keeps spans without points solvable (they stay put between neighbours).
    const double ridge = 1e-10 * AtA.trace() / n;
    for (int k = 0; k < n; ++k) AtA(k, k) += ridge;
    const Eigen::MatrixXd Q = AtA.ldlt().solve(AtX);
    std::vector<Vector3d> ctrl(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) ctrl[k] = Q.row(k).transpose();
    fit.curve = BSpline(std::move(ctrl), p, o.closed);
  };
  solve();
  for (int it = 0; it < o.parameter_iterations; ++it) {
    // Eq. 13's distance is to the curve: move each t to its point's foot
    // (Newton from the current t), then solve for Q again.
    for (std::size_t i = 0; i < X.size(); ++i) {
      double ti = t[i];
      for (int k = 0; k < 4; ++k) {
        const Vector3d c = fit.curve.eval(ti) - X[i], d1 = fit.curve.derivative(ti, 1),
                       d2 = fit.curve.derivative(ti, 2);
        const double f = d1.dot(c), fp = d2.dot(c) + d1.squaredNorm();
        if (!(fp > 0)) break;
        ti -= f / fp;
        if (!o.closed) ti = std::clamp(ti, 0.0, 1.0);
      }
      t[i] = o.closed ? ti - std::floor(ti) : ti;
    }
    solve();
  }
  fit.parameters = t;
  double ss = 0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    const double d = (fit.curve.eval(t[i]) - X[i]).norm();
    ss += d * d;
    fit.max_mm = std::max(fit.max_mm, d);
  }
  fit.rms_mm = std::sqrt(ss / double(X.size()));
  return fit;
}

std::vector<std::size_t> orderAlongCurve(const std::vector<Vector3d>& pts, double h) {
  const std::size_t N = pts.size();
  std::vector<std::size_t> order(N);
  for (std::size_t i = 0; i < N; ++i) order[i] = i;
  if (N < 3) return order;
  Vector3d lo = pts[0], hi = pts[0];
  for (const auto& x : pts) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double extent = (hi - lo).norm();
  if (!(extent > 0)) return order;
  if (h <= 0) h = extent / 50;

  // Nodes: centroids of the occupied cells of a grid of size h.
  struct Key {
    long long x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return std::size_t(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
  };
  std::unordered_map<Key, int, KeyHash> cell_of;
  std::vector<Vector3d> node_sum;
  std::vector<int> node_count, node_of(N);
  for (std::size_t i = 0; i < N; ++i) {
    const Vector3d c = (pts[i] - lo) / h;
    const Key k{(long long)std::floor(c.x()), (long long)std::floor(c.y()), (long long)std::floor(c.z())};
    auto it = cell_of.find(k);
    if (it == cell_of.end()) {
      it = cell_of.emplace(k, int(node_sum.size())).first;
      node_sum.push_back(Vector3d::Zero());
      node_count.push_back(0);
    }
    node_sum[it->second] += pts[i];
    node_count[it->second]++;
    node_of[i] = it->second;
  }
  const int M = int(node_sum.size());
  std::vector<Vector3d> node(M);
  for (int k = 0; k < M; ++k) node[k] = node_sum[k] / node_count[k];

  // Prim's minimum spanning tree on the complete graph of the nodes.
  std::vector<double> dist(M, std::numeric_limits<double>::infinity());
  std::vector<int> parent(M, -1);
  std::vector<char> in(M, 0);
  std::vector<std::vector<std::pair<int, double>>> adj(M);
  dist[0] = 0;
  for (int it = 0; it < M; ++it) {
    int u = -1;
    for (int k = 0; k < M; ++k)
      if (!in[k] && (u < 0 || dist[k] < dist[u])) u = k;
    in[u] = 1;
    if (parent[u] >= 0) {
      adj[u].push_back({parent[u], dist[u]});
      adj[parent[u]].push_back({u, dist[u]});
    }
    for (int k = 0; k < M; ++k) {
      if (in[k]) continue;
      const double d = (node[k] - node[u]).norm();
      if (d < dist[k]) dist[k] = d, parent[k] = u;
    }
  }
  // Its longest path (the tree's diameter): farthest from any node, then farthest from that.
  auto farthest = [&](int from, std::vector<int>& prev) {
    std::vector<double> d(M, -1);
    prev.assign(M, -1);
    std::vector<int> stack = {from};
    d[from] = 0;
    int best = from;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      if (d[u] > d[best]) best = u;
      for (const auto& [v, w] : adj[u])
        if (d[v] < 0) d[v] = d[u] + w, prev[v] = u, stack.push_back(v);
    }
    return best;
  };
  std::vector<int> prev;
  const int a = farthest(0, prev);
  const int b = farthest(a, prev);
  std::vector<int> path;
  for (int v = b; v >= 0; v = prev[v]) path.push_back(v);
  // Arc length position of each path node, and a tangent to order points within a node.
  const int L = int(path.size());
  std::vector<double> s(L, 0);
  for (int k = 1; k < L; ++k) s[k] = s[k - 1] + (node[path[k]] - node[path[k - 1]]).norm();
  std::vector<int> pos_of_node(M, -1);
  for (int k = 0; k < L; ++k) pos_of_node[path[k]] = k;

  std::vector<double> key(N);
  for (std::size_t i = 0; i < N; ++i) {
    int k = pos_of_node[node_of[i]];
    if (k < 0) {  // a node off the path (a twig): its nearest path node
      double best = std::numeric_limits<double>::infinity();
      for (int q = 0; q < L; ++q) {
        const double d = (node[path[q]] - pts[i]).squaredNorm();
        if (d < best) best = d, k = q;
      }
    }
    const Vector3d tan =
        L > 1 ? (node[path[std::min(L - 1, k + 1)]] - node[path[std::max(0, k - 1)]]).normalized() : Vector3d::Zero();
    key[i] = s[k] + (pts[i] - node[path[k]]).dot(tan);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return key[x] < key[y]; });
  return order;
}

std::vector<Vector3d> sampleEqualArcLength(const BSpline& c, std::size_t count, std::vector<double>* params) {
  std::vector<Vector3d> out;
  if (params) params->clear();
  if (count == 0) return out;
  const int spans = c.closed() ? int(c.control().size()) : int(c.control().size()) - c.degree();
  const int cells = std::max(1, spans) * 32;
  std::vector<double> S(cells + 1, 0.0);
  for (int i = 0; i < cells; ++i) S[i + 1] = S[i] + speedIntegral(c, double(i) / cells, double(i + 1) / cells);
  const double total = S.back();
  const std::size_t steps = c.closed() ? count : (count > 1 ? count - 1 : 1);
  for (std::size_t k = 0; k < count; ++k) {
    const double target = total * double(k) / double(steps);
    int i = int(std::upper_bound(S.begin(), S.end(), target) - S.begin()) - 1;
    i = std::clamp(i, 0, cells - 1);
    const double a = double(i) / cells;
    double t = a + (S[i + 1] > S[i] ? (target - S[i]) / (S[i + 1] - S[i]) : 0) / cells;
    for (int it = 0; it < 3; ++it) {  // Newton on the arc length from the cell's start
      const double speed = c.derivative(t).norm();
      if (!(speed > 0)) break;
      t -= (S[i] + speedIntegral(c, a, t) - target) / speed;
      t = std::clamp(t, 0.0, 1.0);
    }
    out.push_back(c.eval(t));
    if (params) params->push_back(t);
  }
  return out;
}

}  // namespace wb::traj
