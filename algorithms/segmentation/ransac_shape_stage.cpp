#include "algorithms/segmentation/ransac_shape_stage.h"

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "algorithms/filters/stage_support.h"
#include "algorithms/segmentation/cone_geometry.h"
#include "algorithms/segmentation/ransac_params.h"
#include "algorithms/segmentation/ransac_rng.h"

namespace wb {

namespace {

constexpr double kPi = 3.14159265358979323846;

int minimalSample(ShapeKind k) {
  switch (k) {
    case ShapeKind::Line:
      return 2;
    case ShapeKind::Circle:
      return 3;
    case ShapeKind::Sphere:
      return 4;
    case ShapeKind::Cylinder:
      return 2;
    case ShapeKind::Cone:
      return 3;
  }
  return 2;
}

// Points needed for a determined fit (the stage's "needs at least N points"):
// the model's parameter count where the minimal sample also uses normals.
std::size_t minimalPoints(ShapeKind k) {
  return k == ShapeKind::Cylinder ? 5 : k == ShapeKind::Cone ? 6 : std::size_t(minimalSample(k));
}

bool hasRadius(ShapeKind k) { return k != ShapeKind::Line && k != ShapeKind::Cone; }
bool needsNormals(ShapeKind k) { return k == ShapeKind::Cylinder || k == ShapeKind::Cone; }

// A model in float, relative to the working origin, for the scoring loops.
struct Local {
  Eigen::Vector3f c = Eigen::Vector3f::Zero(), a = Eigen::Vector3f::UnitZ();
  float r = 0;
  float cos_half = 1, sin_half = 0;  // cone
};

inline float distanceOf(ShapeKind k, const Local& m, const Eigen::Vector3f& p) {
  const Eigen::Vector3f w = p - m.c;
  switch (k) {
    case ShapeKind::Line:
      return w.cross(m.a).norm();
    case ShapeKind::Cylinder:
      return w.cross(m.a).norm() - m.r;
    case ShapeKind::Sphere:
      return w.norm() - m.r;
    case ShapeKind::Circle: {
      const float h = w.dot(m.a);
      const float rho = (w - h * m.a).norm();
      return std::sqrt(h * h + (rho - m.r) * (rho - m.r));
    }
    case ShapeKind::Cone: {
      float d = 0, slant = 0;
      coneDistanceSlant<float>(w, m.a, m.cos_half, m.sin_half, d, slant);
      return d;
    }
  }
  return 0;
}

Local toLocal(const ShapeModel& s) {
  const double half = s.half_angle_deg * kPi / 180.0;
  return {s.centre.cast<float>(), s.axis.cast<float>(), float(s.radius), float(std::cos(half)), float(std::sin(half))};
}

Cone coneOf(const ShapeModel& m) { return {m.centre, m.axis, m.half_angle_deg}; }

// Minimal-sample solvers; false for a degenerate sample.
bool solveLine(const Eigen::Vector3d* p, ShapeModel& m) {
  const Eigen::Vector3d d = p[1] - p[0];
  if (!(d.norm() > 1e-9)) return false;
  m.centre = p[0];
  m.axis = d.normalized();
  return true;
}

bool solveCircle(const Eigen::Vector3d* p, ShapeModel& m) {
  const Eigen::Vector3d a = p[0] - p[2], b = p[1] - p[2], axb = a.cross(b);
  const double s = axb.squaredNorm();
  if (!(s > 1e-12 * a.squaredNorm() * b.squaredNorm()) || s == 0) return false;
  m.centre = p[2] + (a.squaredNorm() * b - b.squaredNorm() * a).cross(axb) / (2 * s);
  m.axis = axb.normalized();
  m.radius = (p[0] - m.centre).norm();
  return std::isfinite(m.radius);
}

bool solveSphere(const Eigen::Vector3d* p, ShapeModel& m) {
  Eigen::Matrix3d A;
  Eigen::Vector3d rhs;
  double scale = 1;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = p[i + 1] - p[0];
    A.row(i) = 2 * e.transpose();
    rhs[i] = e.squaredNorm();  // centre relative to p[0]
    scale *= 2 * e.norm();
  }
  const double det = A.determinant();
  if (!(std::fabs(det) > 1e-9 * scale) || scale == 0) return false;  // coplanar sample
  const Eigen::Vector3d c = A.partialPivLu().solve(rhs);
  m.centre = p[0] + c;
  m.radius = c.norm();
  return m.centre.allFinite() && std::isfinite(m.radius);
}

bool solveCylinder(const Eigen::Vector3d* p, const Eigen::Vector3d* n, ShapeModel& m) {
  Eigen::Vector3d a = n[0].cross(n[1]);
  // Nearly parallel normals (the same side of the bar, or a plane) give a
  // poorly defined axis: below 3 degrees apart the sample is dropped.
  if (!(a.norm() > 0.05)) return false;
  a.normalize();
  Eigen::Vector3d q[2], d[2];
  for (int i = 0; i < 2; ++i) {
    q[i] = p[i] - p[i].dot(a) * a;
    d[i] = (n[i] - n[i].dot(a) * a).normalized();
  }
  // q0 + s d0 = q1 + t d1, in the plane normal to a.
  Eigen::Matrix<double, 3, 2> M;
  M.col(0) = d[0];
  M.col(1) = -d[1];
  const Eigen::Vector2d st = (M.transpose() * M).ldlt().solve(M.transpose() * (q[1] - q[0]));
  const Eigen::Vector3d c = 0.5 * (q[0] + st[0] * d[0] + q[1] + st[1] * d[1]);
  const double r0 = (q[0] - c).norm(), r1 = (q[1] - c).norm();
  m.centre = c;
  m.axis = a;
  m.radius = 0.5 * (r0 + r1);
  return m.centre.allFinite() && std::isfinite(m.radius) && std::fabs(r0 - r1) <= 0.1 * m.radius + 1e-9;
}

bool solveCone(const Eigen::Vector3d* p, const Eigen::Vector3d* n, ShapeModel& m) {
  Cone c;
  if (!coneFromOrientedTriple(p, n, c)) return false;
  m.centre = c.apex;
  m.axis = c.axis;
  m.half_angle_deg = c.half_angle_deg;
  return m.centre.allFinite() && m.axis.allFinite() && std::isfinite(m.half_angle_deg);
}

// Levenberg-Marquardt on a few parameters with a numeric Jacobian; the
// models have 4 to 6 parameters and the refinement runs on at most a few
// thousand points, so forward differences are cheap and simple.
template <typename Residuals>
void levenbergMarquardt(Eigen::VectorXd& x, Residuals&& residuals, int iterations) {
  Eigen::VectorXd r = residuals(x);
  double cost = r.squaredNorm(), lambda = 1e-3;
  const int np = int(x.size());
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd J(r.size(), np);
    for (int j = 0; j < np; ++j) {
      Eigen::VectorXd xh = x;
      const double h = 1e-6 * std::max(1.0, std::fabs(x[j]));
      xh[j] += h;
      J.col(j) = (residuals(xh) - r) / h;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      if (!step.allFinite()) break;
      const Eigen::VectorXd xn = x + step;
      const Eigen::VectorXd rn = residuals(xn);
      const double cn = rn.squaredNorm();
      if (std::isfinite(cn) && cn < cost) {
        const bool small = cost - cn < 1e-12 * cost;
        x = xn, r = rn, cost = cn, lambda = std::max(lambda * 0.3, 1e-9), improved = true;
        if (small) return;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) return;
  }
}

// Two unit vectors orthogonal to a and to each other.
void basisOf(const Eigen::Vector3d& a, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  u = a.unitOrthogonal();
  v = a.cross(u);
}

// Least-squares refit of `m` to the points (double, relative to the origin).
bool refit(ShapeKind kind, const std::vector<Eigen::Vector3d>& pts, ShapeModel& m) {
  const std::size_t n = pts.size();
  if (n < minimalPoints(kind)) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= double(n);
  if (kind == ShapeKind::Line || kind == ShapeKind::Circle) {
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov / double(n));
    if (es.info() != Eigen::Success) return false;
    if (kind == ShapeKind::Line) {
      Eigen::Vector3d d = es.eigenvectors().col(2);
      if (d.dot(m.axis) < 0) d = -d;
      m.centre = mean;
      m.axis = d.normalized();
      return m.axis.allFinite();
    }
    // Circle: start from the PCA plane and the current centre in it.
    Eigen::Vector3d nrm = es.eigenvectors().col(0);
    if (nrm.dot(m.axis) < 0) nrm = -nrm;
    m.axis = nrm.normalized();
    m.centre -= (m.centre - mean).dot(m.axis) * m.axis;
  }
  Eigen::Vector3d u, v;
  basisOf(m.axis, u, v);
  const ShapeModel start = m;
  // Axis tilt (q0, q1), centre shift across the axis (q2, q3) and, but for
  // the cylinder (whose axis point may slide along it), along it (q4).
  auto model = [&](const Eigen::VectorXd& q, Eigen::Vector3d& c, Eigen::Vector3d& a) {
    a = (start.axis + q[0] * u + q[1] * v).normalized();
    c = start.centre + q[2] * u + q[3] * v;
    if (kind != ShapeKind::Cylinder) c += q[4] * start.axis;
  };
  Eigen::VectorXd x;
  if (kind == ShapeKind::Sphere) {
    x.resize(4);
    x << m.centre, m.radius;
    levenbergMarquardt(
        x,
        [&](const Eigen::VectorXd& q) {
          Eigen::VectorXd r(n);
          const Eigen::Vector3d c = q.head<3>();
          for (std::size_t i = 0; i < n; ++i) r[Eigen::Index(i)] = (pts[i] - c).norm() - q[3];
          return r;
        },
        15);
    m.centre = x.head<3>();
    m.radius = std::fabs(x[3]);
  } else if (kind == ShapeKind::Cylinder) {
    // Axis tilt (2), axis shift normal to it (2), radius.
    x = Eigen::VectorXd::Zero(5);
    x[4] = m.radius;
    levenbergMarquardt(
        x,
        [&](const Eigen::VectorXd& q) {
          Eigen::Vector3d c, a;
          model(q, c, a);
          Eigen::VectorXd r(n);
          for (std::size_t i = 0; i < n; ++i) r[Eigen::Index(i)] = (pts[i] - c).cross(a).norm() - q[4];
          return r;
        },
        15);
    model(x, m.centre, m.axis);
    m.radius = std::fabs(x[4]);
  } else if (kind == ShapeKind::Cone) {
    // Axis tilt (2), apex shift (3), half-angle change (radians); residual:
    // the exact orthogonal distance (cone_geometry.h).
    x = Eigen::VectorXd::Zero(6);
    const double half0 = m.half_angle_deg * kPi / 180.0;
    levenbergMarquardt(
        x,
        [&](const Eigen::VectorXd& q) {
          Eigen::Vector3d c, a;
          model(q, c, a);
          const double cs = std::cos(half0 + q[5]), sn = std::sin(half0 + q[5]);
          Eigen::VectorXd r(n);
          double slant = 0;
          for (std::size_t i = 0; i < n; ++i)
            coneDistanceSlant<double>(pts[i] - c, a, cs, sn, r[Eigen::Index(i)], slant);
          return r;
        },
        15);
    model(x, m.centre, m.axis);
    m.half_angle_deg = (half0 + x[5]) * 180.0 / kPi;
  } else {  // circle: normal tilt (2), centre shift (3), radius; residuals out of the plane and in it
    x = Eigen::VectorXd::Zero(6);
    x[5] = m.radius;
    levenbergMarquardt(
        x,
        [&](const Eigen::VectorXd& q) {
          Eigen::Vector3d c, a;
          model(q, c, a);
          Eigen::VectorXd r(2 * n);
          for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector3d w = pts[i] - c;
            const double h = w.dot(a);
            r[Eigen::Index(2 * i)] = h;
            r[Eigen::Index(2 * i + 1)] = (w - h * a).norm() - q[5];
          }
          return r;
        },
        15);
    model(x, m.centre, m.axis);
    m.radius = std::fabs(x[5]);
  }
  return m.centre.allFinite() && m.axis.allFinite() && std::isfinite(m.radius);
}

// Unit normal of the k nearest neighbours of point `i` (PCA); zero when degenerate.
Eigen::Vector3d pcaNormal(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                          int i, int k, std::vector<int>& nb, std::vector<float>& d2) {
  if (tree.nearestKSearch(cloud[std::size_t(i)], k, nb, d2) < 3) return Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int j : nb) mean += cloud[std::size_t(j)].getVector3fMap().cast<double>();
  mean /= double(nb.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int j : nb) {
    const Eigen::Vector3d w = cloud[std::size_t(j)].getVector3fMap().cast<double>() - mean;
    cov += w * w.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success || !(es.eigenvalues()(1) > 0)) return Eigen::Vector3d::Zero();
  return es.eigenvectors().col(0).normalized();
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct Fitter {
  ShapeKind kind;
  const InputPoints& input;
  const ShapeFitOptions& opt;
  Progress& progress;
  const std::string stage;
  Eigen::Vector3d origin;          // working coordinates are relative to it (float accuracy far from 0)
  std::vector<Eigen::Vector3f> P;  // every input point, relative to origin
  std::unique_ptr<pcl::KdTreeFLANN<pcl::PointXYZ>> tree;  // cylinder, cone without cloud normals
  RansacRng rng;
  // Why hypotheses were rejected, for the message when none is left.
  std::size_t degenerate = 0, out_of_range = 0, no_normal = 0;
  // Cone: the centre and radius of the scoring subset. A cone whose apex
  // lies far beyond its points is nearly a plane or a cylinder there (a wide
  // cone with a distant apex fits a flat ring within any band), so its apex
  // must lie within twice this radius of the centre.
  Eigen::Vector3d subset_centre = Eigen::Vector3d::Zero();
  double subset_reach = 0;

  Fitter(ShapeKind k, const InputPoints& in, const ShapeFitOptions& o, Progress& p)
      : kind(k), input(in), opt(o), progress(p), stage(shapeStageType(k)), rng(o.seed) {
    const auto& pts = *in.cloud().points;
    origin = pts[std::size_t(in[0])].getVector3fMap().cast<double>();
    P.resize(in.size());
    const Eigen::Vector3f o3 = origin.cast<float>();
    for (std::size_t j = 0; j < in.size(); ++j) P[j] = pts[std::size_t(in[j])].getVector3fMap() - o3;
  }

  Eigen::Vector3d normalAt(std::size_t j, std::vector<int>& nb, std::vector<float>& d2) {
    const Cloud& cloud = input.cloud();
    const int i = input[j];
    if (cloud.hasNormals()) return cloud.normals[std::size_t(i)].cast<double>().normalized();
    if (!tree) {
      tree = std::make_unique<pcl::KdTreeFLANN<pcl::PointXYZ>>(false);
      tree->setInputCloud(cloud.points, stage_support::borrowIndices(input));
    }
    return pcaNormal(*tree, *cloud.points, i, std::max(opt.normal_neighbours, 3), nb, d2);
  }

  bool radiusOk(const ShapeModel& m) const {
    if (kind == ShapeKind::Cone)
      return m.half_angle_deg >= opt.min_half_angle_deg && m.half_angle_deg <= opt.max_half_angle_deg &&
             (m.centre - subset_centre).norm() <= 2 * subset_reach;
    return !hasRadius(kind) || (m.radius >= opt.min_radius_mm && m.radius <= opt.max_radius_mm);
  }

  [[noreturn]] void fail() const {
    const Cloud& cloud = input.cloud();
    if (kind == ShapeKind::Cone) {
      const std::string range = "a half-angle in [" + fmt(opt.min_half_angle_deg) + ", " + fmt(opt.max_half_angle_deg) +
                                "] deg and its apex near the points";
      if (out_of_range > 0 && degenerate == 0 && no_normal == 0)
        throwInput(cloud.source, stage + ": no cone with " + range + " fits the input points");
      if (out_of_range > 0)
        throwInput(cloud.source, stage + ": no cone with " + range + " was found in " +
                                     std::to_string(opt.max_iterations) + " iterations");
      throwInput(cloud.source, stage +
                                   ": the points' normals do not meet in an apex (a plane, a cylinder, a line or "
                                   "too few neighbours); no cone can be found");
    }
    if (out_of_range > 0 && degenerate == 0 && no_normal == 0)
      throwInput(cloud.source, stage + ": no " + shapeName(kind) + " with a radius in [" + fmt(opt.min_radius_mm) +
                                   ", " + fmt(opt.max_radius_mm) + "] mm fits the input points");
    if (out_of_range > 0)
      throwInput(cloud.source, stage + ": no " + shapeName(kind) + " with a radius in [" + fmt(opt.min_radius_mm) +
                                   ", " + fmt(opt.max_radius_mm) + "] mm was found in " +
                                   std::to_string(opt.max_iterations) + " iterations");
    switch (kind) {
      case ShapeKind::Line:
        throwInput(cloud.source, stage + ": the input points all coincide; no line can be fitted through them");
      case ShapeKind::Circle:
        throwInput(cloud.source,
                   stage + ": the input points are collinear or coincident; no circle can be fitted through them");
      case ShapeKind::Sphere:
        throwInput(cloud.source, stage +
                                     ": the input points are coplanar or collinear; no sphere can be fitted "
                                     "through them");
      case ShapeKind::Cylinder:
        throwInput(cloud.source, stage +
                                     ": the points' normals are parallel or undefined (a plane, a line or too few "
                                     "neighbours); no cylinder axis can be found");
      case ShapeKind::Cone:
        break;  // above
    }
    throwInput(cloud.source, stage + ": no model found");
  }

  // One model from the points at `active` (positions into P).
  ShapeFit fitOne(const std::vector<std::uint32_t>& active) {
    const std::size_t na = active.size();
    const float t = float(opt.distance_mm);
    const int k = minimalSample(kind);
    const std::size_t m = std::min<std::size_t>(na, std::size_t(std::max(opt.sample_size, k)));
    std::vector<std::uint32_t> subset(m);
    for (std::size_t s = 0; s < m; ++s) subset[s] = active[m == na ? s : rng.below(std::uint32_t(na))];
    std::vector<Eigen::Vector3d> subsetNormals;
    if (needsNormals(kind)) {
      subsetNormals.resize(m);
      std::vector<int> nb;
      std::vector<float> d2;
      for (std::size_t s = 0; s < m; ++s) {
        if ((s & 255) == 0) progress.checkCancelled();
        subsetNormals[s] = normalAt(subset[s], nb, d2);
      }
    }
    if (kind == ShapeKind::Cone) {
      subset_centre.setZero();
      for (std::uint32_t j : subset) subset_centre += P[j].cast<double>();
      subset_centre /= double(m);
      subset_reach = 0;
      for (std::uint32_t j : subset)
        subset_reach = std::max(subset_reach, (P[j].cast<double>() - subset_centre).norm());
    }

    struct Candidate {
      ShapeModel model;
      std::size_t score = 0;
    };
    const std::size_t keep = std::size_t(std::max(opt.candidates, 1));
    std::vector<Candidate> best;
    const double log_fail = std::log(1.0 - std::clamp(opt.confidence, 0.5, 0.999999));
    long long needed = opt.max_iterations;
    int it = 0;
    for (; it < needed; ++it) {
      if ((it & 63) == 0) progress.checkCancelled();
      std::uint32_t pick[4];
      bool distinct = true;
      for (int q = 0; q < k; ++q) {
        pick[q] = rng.below(std::uint32_t(m));
        for (int e = 0; e < q; ++e) distinct = distinct && pick[e] != pick[q];
      }
      if (!distinct) continue;
      Eigen::Vector3d p[4], nrm[3];
      for (int q = 0; q < k; ++q) p[q] = P[subset[pick[q]]].cast<double>();
      ShapeModel model;
      model.kind = kind;
      bool ok = false;
      switch (kind) {
        case ShapeKind::Line:
          ok = solveLine(p, model);
          break;
        case ShapeKind::Circle:
          ok = solveCircle(p, model);
          break;
        case ShapeKind::Sphere:
          ok = solveSphere(p, model);
          break;
        case ShapeKind::Cylinder:
          nrm[0] = subsetNormals[pick[0]], nrm[1] = subsetNormals[pick[1]];
          if (nrm[0].isZero() || nrm[1].isZero()) {
            ++no_normal;
            continue;
          }
          ok = solveCylinder(p, nrm, model);
          break;
        case ShapeKind::Cone:
          for (int q = 0; q < 3; ++q) nrm[q] = subsetNormals[pick[q]];
          if (nrm[0].isZero() || nrm[1].isZero() || nrm[2].isZero()) {
            ++no_normal;
            continue;
          }
          ok = solveCone(p, nrm, model);
          break;
      }
      if (!ok) {
        ++degenerate;
        continue;
      }
      if (!radiusOk(model)) {
        ++out_of_range;
        continue;
      }
      const Local lm = toLocal(model);
      std::size_t score = 0;
      for (std::size_t s = 0; s < m; ++s) score += std::fabs(distanceOf(kind, lm, P[subset[s]])) <= t;
      if (best.size() == keep && score <= best.back().score) continue;
      auto pos = std::find_if(best.begin(), best.end(), [&](const Candidate& c) { return c.score < score; });
      const bool new_best = pos == best.begin();
      best.insert(pos, Candidate{model, score});
      if (best.size() > keep) best.pop_back();
      if (new_best) {
        const double w = double(score) / double(m);
        const double p_good = std::pow(w, k);
        if (p_good >= 1.0)
          needed = std::min<long long>(needed, it + 1);
        else if (p_good > 0)
          needed = std::min<long long>(opt.max_iterations, (long long)std::ceil(log_fail / std::log1p(-p_good)));
      }
    }
    if (best.empty()) fail();

    // Re-score the best few on every active point.
    std::size_t bestScore = 0;
    ShapeModel model = best.front().model;
    for (const auto& c : best) {
      const Local lm = toLocal(c.model);
      std::size_t score = 0;
      for (std::uint32_t j : active) score += std::fabs(distanceOf(kind, lm, P[j])) <= t;
      if (score > bestScore) bestScore = score, model = c.model;
    }
    progress.checkCancelled();

    // Refine on the inliers (at most ~20000, an even stride, for the LM
    // rounds); each refit can admit new inliers.
    std::vector<Eigen::Vector3d> in;
    for (int r = 0; r < opt.refine_iterations; ++r) {
      const Local lm = toLocal(model);
      in.clear();
      for (std::uint32_t j : active)
        if (std::fabs(distanceOf(kind, lm, P[j])) <= t) in.push_back(P[j].cast<double>());
      if (in.size() > 20000) {
        const std::size_t stride = (in.size() + 19999) / 20000;
        std::size_t w = 0;
        for (std::size_t q = 0; q < in.size(); q += stride) in[w++] = in[q];
        in.resize(w);
      }
      ShapeModel refined = model;
      if (!refit(kind, in, refined) || !radiusOk(refined)) break;
      model = refined;
      progress.checkCancelled();
    }

    ShapeFit fit;
    fit.iterations = it;
    const Local lm = toLocal(model);
    double sq = 0;
    double tmin = 1e300, tmax = -1e300;
    for (std::uint32_t j : active) {
      const float d = distanceOf(kind, lm, P[j]);
      if (std::fabs(d) > t) continue;
      ++fit.inliers;
      sq += double(d) * d;
      const double along = (P[j].cast<double>() - model.centre).dot(model.axis);
      tmin = std::min(tmin, along), tmax = std::max(tmax, along);
    }
    fit.rms_mm = fit.inliers ? std::sqrt(sq / double(fit.inliers)) : 0.0;
    if ((kind == ShapeKind::Line || kind == ShapeKind::Cylinder) && fit.inliers > 0) {
      // The axis point at the middle of the inliers, so that start/end are symmetric.
      const double mid = 0.5 * (tmin + tmax);
      model.centre += mid * model.axis;
      fit.t_min = tmin - mid, fit.t_max = tmax - mid;
    } else if (kind == ShapeKind::Cone && fit.inliers > 0) {
      fit.t_min = tmin, fit.t_max = tmax;  // from the apex
    }
    model.centre += origin;
    fit.model = model;
    return fit;
  }
};

}  // namespace

double ShapeModel::distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d w = p - centre;
  switch (kind) {
    case ShapeKind::Line:
      return w.cross(axis).norm();
    case ShapeKind::Cylinder:
      return w.cross(axis).norm() - radius;
    case ShapeKind::Sphere:
      return w.norm() - radius;
    case ShapeKind::Circle: {
      const double h = w.dot(axis), rho = (w - h * axis).norm();
      return std::sqrt(h * h + (rho - radius) * (rho - radius));
    }
    case ShapeKind::Cone:
      return coneCoordinates(coneOf(*this), p).distance_mm;
  }
  return 0;
}

const char* shapeStageType(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Line:
      return "ransac_line";
    case ShapeKind::Circle:
      return "ransac_circle";
    case ShapeKind::Sphere:
      return "ransac_sphere";
    case ShapeKind::Cylinder:
      return "ransac_cylinder";
    case ShapeKind::Cone:
      return "ransac_cone";
  }
  return "ransac_line";
}

const char* shapeName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Line:
      return "line";
    case ShapeKind::Circle:
      return "circle";
    case ShapeKind::Sphere:
      return "sphere";
    case ShapeKind::Cylinder:
      return "cylinder";
    case ShapeKind::Cone:
      return "cone";
  }
  return "line";
}

nlohmann::json ShapeFit::toJson() const {
  using stage_support::toJson;
  nlohmann::json j = {{"type", shapeName(model.kind)}, {"inliers", inliers}, {"rms_mm", rms_mm}};
  switch (model.kind) {
    case ShapeKind::Line:
    case ShapeKind::Cylinder:
      j["point"] = toJson(model.centre);
      j["direction"] = toJson(model.axis);
      j["start"] = toJson(model.centre + t_min * model.axis);
      j["end"] = toJson(model.centre + t_max * model.axis);
      j["length_mm"] = t_max - t_min;
      if (model.kind == ShapeKind::Cylinder) j["radius_mm"] = model.radius;
      break;
    case ShapeKind::Circle:
      j["centre"] = toJson(model.centre);
      j["normal"] = toJson(model.axis);
      j["radius_mm"] = model.radius;
      break;
    case ShapeKind::Sphere:
      j["centre"] = toJson(model.centre);
      j["radius_mm"] = model.radius;
      break;
    case ShapeKind::Cone:
      j["apex"] = toJson(model.centre);
      j["axis"] = toJson(model.axis);
      j["half_angle_deg"] = model.half_angle_deg;
      j["height_mm"] = t_max;
      break;
  }
  return j;
}

ShapeFits fitShapes(ShapeKind kind, const InputPoints& input, const ShapeFitOptions& opt, Progress& progress) {
  const std::string stage = shapeStageType(kind);
  stage_support::requirePoints(input, stage, minimalPoints(kind));
  if (input.size() >= (std::size_t(1) << 31))
    throwInput(input.cloud().source, stage + ": more than 2^31 input points are not supported");
  if (hasRadius(kind) && opt.min_radius_mm > opt.max_radius_mm)
    throwInput(input.cloud().source, stage + ": min_radius_mm " + fmt(opt.min_radius_mm) +
                                         " is greater than max_radius_mm " + fmt(opt.max_radius_mm));
  if (kind == ShapeKind::Cone && opt.min_half_angle_deg > opt.max_half_angle_deg)
    throwInput(input.cloud().source, stage + ": min_half_angle_deg " + fmt(opt.min_half_angle_deg) +
                                         " is greater than max_half_angle_deg " + fmt(opt.max_half_angle_deg));
  progress.setStep(stage);
  Fitter fitter(kind, input, opt, progress);
  const std::size_t n = input.size();
  ShapeFits out;
  out.labels.assign(n, -1);
  std::vector<std::uint32_t> active(n);
  for (std::size_t j = 0; j < n; ++j) active[j] = std::uint32_t(j);
  const int models = std::max(opt.max_models, 1);
  for (int q = 0; q < models; ++q) {
    if (q > 0 && active.size() < std::max(opt.min_inliers, minimalPoints(kind))) break;
    ShapeFit fit;
    if (q == 0) {
      fit = fitter.fitOne(active);
    } else {
      try {
        fit = fitter.fitOne(active);
      } catch (const InputError&) {
        break;  // the rest holds no further model
      }
      if (fit.inliers < std::max<std::size_t>(opt.min_inliers, 1)) break;
    }
    // Take this model's inliers out of the active points.
    const ShapeModel& m = fit.model;
    std::vector<std::uint32_t> rest;
    rest.reserve(active.size() - std::min(active.size(), fit.inliers));
    for (std::uint32_t j : active) {
      const Eigen::Vector3d p = fitter.P[j].cast<double>() + fitter.origin;
      if (std::fabs(m.distance(p)) <= opt.distance_mm)
        out.labels[j] = q;
      else
        rest.push_back(j);
    }
    active.swap(rest);
    out.fits.push_back(fit);
    progress.setProgress(double(q + 1) / double(models));
  }
  // Distances: to a point's own model, or to the nearest one.
  out.distance.resize(n);
  std::vector<Local> local;
  for (const auto& f : out.fits) {
    ShapeModel m = f.model;
    m.centre -= fitter.origin;
    local.push_back(toLocal(m));
  }
  for (std::size_t j = 0; j < n; ++j) {
    if ((j & 0xFFFF) == 0) progress.checkCancelled();
    const int l = out.labels[j];
    if (l >= 0) {
      out.distance[j] = distanceOf(kind, local[std::size_t(l)], fitter.P[j]);
      continue;
    }
    float bestD = 0, bestAbs = 1e30f;
    for (const auto& lm : local) {
      const float d = distanceOf(kind, lm, fitter.P[j]);
      if (std::fabs(d) < bestAbs) bestAbs = std::fabs(d), bestD = d;
    }
    out.distance[j] = bestD;
  }
  return out;
}

const StageDecl& RansacShapeStage::decl() const {
  auto make = [](ShapeKind kind) {
    StageDecl d;
    d.type = shapeStageType(kind);
    switch (kind) {
      case ShapeKind::Line:
        d.label = QT_TRANSLATE_NOOP("wb::Params", "RANSAC line");
        d.help = QT_TRANSLATE_NOOP("wb::Params",
                                   "Finds straight lines (a bar seen as a line, an edge) and keeps their points or "
                                   "the other points.");
        break;
      case ShapeKind::Circle:
        d.label = QT_TRANSLATE_NOOP("wb::Params", "RANSAC circle");
        d.help = QT_TRANSLATE_NOOP("wb::Params",
                                   "Finds circles in 3D (a hole's rim, a pipe's cut edge) and keeps their points or "
                                   "the other points.");
        break;
      case ShapeKind::Sphere:
        d.label = QT_TRANSLATE_NOOP("wb::Params", "RANSAC sphere");
        d.help = QT_TRANSLATE_NOOP("wb::Params",
                                   "Finds spheres (calibration balls) and keeps their points or the other points.");
        break;
      case ShapeKind::Cylinder:
        d.label = QT_TRANSLATE_NOOP("wb::Params", "RANSAC cylinder");
        d.help = QT_TRANSLATE_NOOP("wb::Params",
                                   "Finds cylinders (round bars, pipes) from points and their normals and keeps "
                                   "their points or the other points.");
        break;
      case ShapeKind::Cone:
        d.label = QT_TRANSLATE_NOOP("wb::Params", "RANSAC cone");
        d.help = QT_TRANSLATE_NOOP("wb::Params",
                                   "Finds cones (calibration blocks' cones, nozzles, countersinks) from points and "
                                   "their normals and keeps their points or the other points.");
        break;
    }
    d.params = ransacParams(kind == ShapeKind::Line ? 10.0 : 1.0);
    if (hasRadius(kind)) {
      d.params.push_back(Param::real("min_radius_mm")
                             .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum radius"))
                             .unit("mm")
                             .range(0, 1e5)
                             .step(0.5)
                             .byDefault(0.0)
                             .help(QT_TRANSLATE_NOOP("wb::Params", "Models with a smaller radius are rejected.")));
      d.params.push_back(Param::real("max_radius_mm")
                             .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum radius"))
                             .unit("mm")
                             .range(0, 1e5, Bound::Exclusive)
                             .step(1)
                             .byDefault(1000.0)
                             .help(QT_TRANSLATE_NOOP("wb::Params", "Models with a larger radius are rejected.")));
    }
    if (hasRadius(kind)) d.constraints.push_back({"min_radius_mm", "max_radius_mm"});
    if (kind == ShapeKind::Cone) {
      d.constraints.push_back({"min_half_angle_deg", "max_half_angle_deg"});
      d.params.push_back(Param::real("min_half_angle_deg")
                             .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum half-angle"))
                             .unit("deg")
                             .range(0.5, 89.5)
                             .step(1)
                             .byDefault(5.0)
                             .help(QT_TRANSLATE_NOOP("wb::Params",
                                                     "Cones with a smaller half-angle are rejected (near 0 a cone is a "
                                                     "cylinder).")));
      d.params.push_back(Param::real("max_half_angle_deg")
                             .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum half-angle"))
                             .unit("deg")
                             .range(0.5, 89.5)
                             .step(1)
                             .byDefault(80.0)
                             .help(QT_TRANSLATE_NOOP("wb::Params",
                                                     "Cones with a larger half-angle are rejected (near 90 a cone is a "
                                                     "plane).")));
    }
    if (needsNormals(kind))
      d.params.push_back(
          Param::integer("normal_neighbours")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Normal neighbours"))
              .range(3, 1000)
              .byDefault(20)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Neighbours for the normals of the sampled points when the cloud has "
                                      "no normals.")));
    return d;
  };
  static const StageDecl line = make(ShapeKind::Line), circle = make(ShapeKind::Circle),
                         sphere = make(ShapeKind::Sphere), cylinder = make(ShapeKind::Cylinder),
                         cone = make(ShapeKind::Cone);
  switch (kind_) {
    case ShapeKind::Line:
      return line;
    case ShapeKind::Circle:
      return circle;
    case ShapeKind::Sphere:
      return sphere;
    case ShapeKind::Cylinder:
      return cylinder;
    case ShapeKind::Cone:
      return cone;
  }
  return line;
}

StageResult RansacShapeStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  ShapeFitOptions opt;
  opt.distance_mm = params["distance_mm"].get<double>();
  opt.max_iterations = params["max_iterations"].get<int>();
  opt.seed = params["seed"].get<std::uint64_t>();
  opt.max_models = params["max_models"].get<int>();
  opt.min_inliers = params["min_inliers"].get<std::size_t>();
  if (hasRadius(kind_)) {
    opt.min_radius_mm = params["min_radius_mm"].get<double>();
    opt.max_radius_mm = params["max_radius_mm"].get<double>();
  }
  if (kind_ == ShapeKind::Cone) {
    opt.min_half_angle_deg = params["min_half_angle_deg"].get<double>();
    opt.max_half_angle_deg = params["max_half_angle_deg"].get<double>();
  }
  if (needsNormals(kind_)) opt.normal_neighbours = params["normal_neighbours"].get<int>();
  ShapeFits fits = fitShapes(kind_, input, opt, progress);

  StageResult r;
  const std::size_t n = input.size();
  const bool keep_inliers = params["keep"] == "inliers";
  std::size_t inliers = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const bool in = fits.labels[j] >= 0;
    inliers += in;
    if (in == keep_inliers) r.kept.push_back(input[j]);
  }
  r.scalar = std::move(fits.distance);
  r.scalar_name = "distance_mm";
  if (opt.max_models > 1) r.labels = std::move(fits.labels);
  nlohmann::json models = nlohmann::json::array();
  int iterations = 0;
  for (const auto& f : fits.fits) {
    models.push_back(f.toJson());
    iterations += f.iterations;
  }
  r.model = {{"models", models}, {"inliers", inliers}};
  r.diagnostics = {{"iterations", iterations}, {"outliers", n - inliers}, {"models", fits.fits.size()}};
  return r;
}

}  // namespace wb
