#include "algorithms/planning/vgroove_planner.h"
#include "algorithms/core/stopwatch.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "algorithms/geometry/line_model.h"
#include "algorithms/geometry/ransac.h"
#include "algorithms/geometry/ransac_rng.h"
#include "algorithms/planning/fillet_seam_planner.h"
#include "algorithms/planning/torch_frame.h"
#include "algorithms/planning/trajectory/bspline.h"
#include "algorithms/segmentation/ransac_plane_stage.h"

namespace wb {

using Eigen::Vector2d;
using Eigen::Vector3d;
using nlohmann::json;

namespace {

const StageDecl& planeDecl() {
  static const RansacPlaneStage stage;
  return stage.decl();
}

}  // namespace

const StageDecl& vgroovePlannerDecl() {
  static const StageDecl d = [] {
    StageDecl s{"vgroove",
                QT_TRANSLATE_NOOP("wb::Params", "Groove planning"),
                QT_TRANSLATE_NOOP("wb::Params",
                                  "The groove's sections, its feature points Pt1-Pt4 and a multi-layer, multi-bead "
                                  "torch path with the travel speed following the groove's area."),
                {}};
    s.params.push_back(
        Param::choice("method", {"default", "paper003"})
            .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
            .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Default (robust line fits, ray-projected ends)"),
                           QT_TRANSLATE_NOOP("wb::Params", "Improved RANSAC and polynomials (for comparison)")})
            .byDefault("default")
            .help(QT_TRANSLATE_NOOP(
                "wb::Params",
                "default: B-spline centreline re-centred on the sections, robust fits of the "
                "four lines (the bevels from a RANSAC start), the bevels' ends on the points moved along their rays, "
                "cross-validated smoothing, the layout per section; paper003: seed 003's cubic "
                "centreline, improved RANSAC, 7th-order polynomials and the affine-mapped "
                "planar model.")));
    s.params.push_back(
        Param::from(planeDecl().at("distance_mm"))
            .byDefault(0.3)
            .help(QT_TRANSLATE_NOOP("wb::Params", "Points this close to the plates' top plane are its inliers.")));
    for (const char* k : {"max_iterations", "seed"}) s.params.push_back(planeDecl().at(k));
    s.params.push_back(
        Param::real("section_spacing_mm")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Section spacing"))
            .unit("mm")
            .range(0.2, 100)
            .step(0.5)
            .byDefault(2)
            .help(QT_TRANSLATE_NOOP("wb::Params", "Arc length between neighbouring cutting planes (seed 003: 2).")));
    s.params.push_back(Param::real("slab_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Section slab"))
                           .unit("mm")
                           .range(0.05, 20)
                           .step(0.1)
                           .byDefault(2)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Thickness of the slab of points around each cutting plane that "
                                                   "makes its profile (at most the section spacing uses each point "
                                                   "once).")));
    s.params.push_back(Param::real("min_opening_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Opening at least"))
                           .unit("deg")
                           .range(0, 180)
                           .step(1)
                           .byDefault(40)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A section whose bevels open less than this is rejected (seed "
                                                   "003: 45 - 5).")));
    s.params.push_back(Param::real("max_opening_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Opening at most"))
                           .unit("deg")
                           .range(0, 180)
                           .step(1)
                           .byDefault(70)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A section whose bevels open more than this is rejected (seed "
                                                   "003: 45 + 5).")));
    s.params.push_back(Param::real("min_depth_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Depth at least"))
                           .unit("mm")
                           .range(0, 500)
                           .step(0.5)
                           .byDefault(3)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "A shallower section is rejected (seed 003: 8); points deeper "
                                                   "than the largest depth are not the groove's.")));
    s.params.push_back(Param::real("max_depth_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Depth at most"))
                           .unit("mm")
                           .range(0.1, 500)
                           .step(0.5)
                           .byDefault(30)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "A deeper section is rejected (seed 003: 12).")));
    s.params.push_back(
        Param::real("max_width_mm")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Width at most"))
            .unit("mm")
            .range(0.5, 1000)
            .step(1)
            .byDefault(60)
            .help(QT_TRANSLATE_NOOP("wb::Params", "A section wider than this at the top (Pt1 to Pt4) is rejected.")));
    s.params.push_back(Param::integer("smoothing_window")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Smoothing window"))
                           .range(0, 200)
                           .byDefault(0)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Sections each side in the local regression that smooths the "
                                                   "feature points along the seam; 0 = chosen by cross-validation "
                                                   "(default method only).")));
    s.params.push_back(Param::real("bead_area_mm2")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Standard bead area"))
                           .unit("mm2")
                           .range(0, 10000, Bound::Exclusive)
                           .step(0.5)
                           .byDefault(13)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Cross-section of one bead at the standard speed (seed 003: 13.0 "
                                                   "mm2 at 200 A, 22 V, 6.0 mm/s); sets the number of beads.")));
    s.params.push_back(Param::integer("layers")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Layers"))
                           .range(0, 50)
                           .byDefault(0)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Layers of beads; 0 = from the groove's area (layer k holding about "
                                                   "k beads).")));
    s.params.push_back(Param::text("beads_per_layer")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Beads per layer"))
                           .byDefault(std::string())
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The layout, root first, e.g. 1,2,3 (seed 003: 3 layers, 6 passes); "
                                                   "empty = from the area and the layers.")));
    s.params.push_back(Param::real("torch_angle_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Torch angle"))
                           .unit("deg")
                           .range(-60, 60)
                           .step(1)
                           .byDefault(10)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Rotation of the torch about the seam from each bead's axis (seed "
                                                   "003: alpha = 10).")));
    s.params.push_back(filletSeamDecl().at("travel_angle_deg"));
    s.params.push_back(
        Param::from(filletSeamDecl().at("speed_mm_s"))
            .byDefault(6)
            .help(QT_TRANSLATE_NOOP("wb::Params", "Travel speed of a standard bead (seed 003: 6.0 mm/s).")));
    s.params.push_back(Param::real("speed_threshold")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Compensate beyond"))
                           .range(0, 1)
                           .step(0.01)
                           .byDefault(0.05)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The speed changes where a bead's area departs from the standard "
                                                   "one by more than this fraction.")));
    s.params.push_back(Param::real("min_speed_mm_s")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Slowest"))
                           .unit("mm/s")
                           .range(0.1, 1000)
                           .step(0.5)
                           .byDefault(2)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "The process' slowest travel speed.")));
    s.params.push_back(Param::real("max_speed_mm_s")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Fastest"))
                           .unit("mm/s")
                           .range(0.1, 1000)
                           .step(0.5)
                           .byDefault(15)
                           .help(QT_TRANSLATE_NOOP("wb::Params", "The process' fastest travel speed.")));
    s.constraints = {
        {"min_opening_deg", "max_opening_deg"}, {"min_depth_mm", "max_depth_mm"}, {"min_speed_mm_s", "max_speed_mm_s"}};
    return s;
  }();
  return d;
}

json vgroovePaperPreset() {
  return {{"method", "paper003"},       {"bead_area_mm2", 13.0},   {"speed_mm_s", 6.0},
          {"beads_per_layer", "1,2,3"}, {"torch_angle_deg", 10.0}, {"section_spacing_mm", 2.0},
          {"min_opening_deg", 40.0},    {"max_opening_deg", 50.0}, {"min_depth_mm", 8.0},
          {"max_depth_mm", 12.0}};
}

// ---- smoothing along the seam -------------------------------------------------------------------------------------

namespace {

// The local quadratic at s[i] from the samples within h each side (tricube
// weights), leaving out `skip` (or none: -1). False when too few.
bool localQuadratic(const std::vector<double>& s, const std::vector<double>& y, const std::vector<bool>& mask,
                    std::size_t i, int h, long skip, double& out) {
  const std::size_t n = s.size();
  const std::size_t lo = i >= std::size_t(h) ? i - std::size_t(h) : 0, hi = std::min(n - 1, i + std::size_t(h));
  // The window's half-width in arc length, one step beyond the farthest.
  const double step = n > 1 ? (s.back() - s.front()) / double(n - 1) : 1.0;
  const double bw = (h + 1) * step;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t j = lo; j <= hi; ++j) {
    if (!mask[j] || long(j) == skip) continue;
    const double x = (s[j] - s[i]) / bw;
    const double a = 1 - std::pow(std::abs(x), 3);
    const double w = a * a * a;
    if (w <= 0) continue;
    const Eigen::Vector3d f(1, x, x * x);
    M += w * f * f.transpose();
    b += w * y[j] * f;
    ++count;
  }
  if (count < 3) {
    if (count == 0) return false;
    out = b(0) / M(0, 0);  // too few for a quadratic: their weighted mean
    return true;
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(M);
  if (ldlt.info() != Eigen::Success || std::abs(M.determinant()) < 1e-12) {
    out = b(0) / M(0, 0);
    return true;
  }
  out = ldlt.solve(b)(0);
  return true;
}

}  // namespace

int crossValidatedWindow(const std::vector<double>& s, const std::array<std::vector<double>, 2>& values,
                         const std::vector<bool>& mask) {
  const std::size_t n = s.size();
  double best = std::numeric_limits<double>::infinity();
  int h = 2;
  for (int cand : {2, 3, 4, 6, 8, 12, 16, 24}) {
    if (std::size_t(2 * cand + 1) > n + 4) break;
    double err = 0;
    int used = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!mask[i]) continue;
      for (const auto& v : values) {
        double f = 0;
        if (!localQuadratic(s, v, mask, i, cand, long(i), f)) continue;
        err += (f - v[i]) * (f - v[i]);
        ++used;
      }
    }
    if (used > 0 && err / used < best) {
      best = err / used;
      h = cand;
    }
  }
  return h;
}

std::vector<double> smoothLocalQuadratic(const std::vector<double>& s, const std::vector<double>& values,
                                         const std::vector<bool>& mask, int half_window, int* chosen) {
  const std::size_t n = s.size();
  const int h = half_window > 0 ? half_window : crossValidatedWindow(s, {values, values}, mask);
  if (chosen) *chosen = h;
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double f = values[i];
    if (!localQuadratic(s, values, mask, i, h, -1, f) && !mask[i]) f = 0;
    out[i] = f;
  }
  return out;
}

std::vector<double> smoothPolynomial(const std::vector<double>& s, const std::vector<double>& values,
                                     const std::vector<bool>& mask, int degree) {
  const std::size_t n = s.size();
  std::vector<std::size_t> use;
  for (std::size_t i = 0; i < n; ++i)
    if (mask[i]) use.push_back(i);
  if (use.empty()) return values;
  const int deg = std::min<int>(degree, int(use.size()) - 1);
  const double a = s.front(), b = s.back(), mid = 0.5 * (a + b), half = std::max(1e-9, 0.5 * (b - a));
  auto row = [&](double x) {
    Eigen::RowVectorXd r(deg + 1);
    const double t = (x - mid) / half;
    double p = 1;
    for (int k = 0; k <= deg; ++k, p *= t) r(k) = p;
    return r;
  };
  Eigen::MatrixXd V(Eigen::Index(use.size()), deg + 1);
  Eigen::VectorXd y(Eigen::Index(use.size()));
  for (std::size_t q = 0; q < use.size(); ++q) {
    V.row(Eigen::Index(q)) = row(s[use[q]]);
    y(Eigen::Index(q)) = values[use[q]];
  }
  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(y);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = row(s[i]).dot(c);
  return out;
}

// ---- the planner ----------------------------------------------------------------------------------------------------

namespace {

using Clock = std::chrono::steady_clock;
double cross2(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double percentile(std::vector<double> v, double f) {
  if (v.empty()) return 0;
  auto it = v.begin() + std::ptrdiff_t(std::clamp(f, 0.0, 1.0) * double(v.size() - 1));
  std::nth_element(v.begin(), it, v.end());
  return *it;
}

// 32 bytes: a metre of groove holds a million of them, and fresh memory
// costs here (CONTRIBUTING: page faults).
struct ProfilePoint {
  Vector2d p;         // x across (left negative), z up from the top surface
  Eigen::Vector2f r;  // the viewing ray's direction in the section (unit-ish)
  float along = 0;    // distance from the cutting plane, along the travel
};

struct Line2 {
  Vector2d point = Vector2d::Zero(), dir = Vector2d::UnitX();
  double distance(const Vector2d& q) const { return std::abs(cross2(q - point, dir)); }
};

// The total-least-squares line of the points (false when fewer than two).
bool fitLine2(const std::vector<Vector2d>& pts, Line2& out) {
  if (pts.size() < 2) return false;
  Vector2d m = Vector2d::Zero();
  for (const auto& q : pts) m += q;
  m /= double(pts.size());
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const auto& q : pts) C += (q - m) * (q - m).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  Vector2d d = es.eigenvectors().col(1);
  if (d.dot(out.dir) < 0) d = -d;
  out.point = m;
  out.dir = d.normalized();
  return true;
}

// A robust fit: TLS, then the points beyond 3 robust sigmas (at least
// `floor`) left out, three rounds.
bool robustLine2(const std::vector<Vector2d>& pts, double floor, Line2& out, std::vector<Vector2d>* inliers = nullptr) {
  if (!fitLine2(pts, out)) return false;
  std::vector<Vector2d> keep = pts;
  for (int round = 0; round < 3; ++round) {
    std::vector<double> res(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) res[i] = out.distance(pts[i]);
    const double mad = 1.4826 * percentile(res, 0.5);
    const double tol = std::max(3 * mad, floor);
    keep.clear();
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (res[i] <= tol) keep.push_back(pts[i]);
    if (keep.size() < 2 || !fitLine2(keep, out)) return false;
  }
  if (inliers) *inliers = std::move(keep);
  return true;
}

bool intersect(const Line2& a, const Line2& b, Vector2d& x) {
  const double den = cross2(a.dir, b.dir);
  if (std::abs(den) < 1e-9) return false;
  const double t = cross2(b.point - a.point, b.dir) / den;
  x = a.point + t * a.dir;
  return true;
}

// A line through most of the points within `band`, by the one RANSAC
// engine: both samples of a hypothesis from one of `clusters` runs of the
// points sorted by x (1: anywhere), iterations scaled to the points. The
// model is the best hypothesis that `accept` takes; `inliers` its points
// within band.
template <typename Accept>
bool ransacLine2(const std::vector<Vector2d>& sorted_by_x, double band, std::uint64_t seed, std::size_t clusters,
                 Line2& out, std::vector<Vector2d>* inliers, Accept&& accept) {
  const std::size_t n = sorted_by_x.size(), K = std::max<std::size_t>(1, clusters);
  if (n < 2) return false;
  geometry::RansacRng rng(seed);
  geometry::RansacOptions o;
  o.sampleSize = 2;
  o.maxIterations = int(std::clamp<std::size_t>(n / 5, 100, 1000));
  o.confidence = 0.999;
  geometry::Ransac<Line2> engine(o);
  auto search = engine.search(
      rng, n,
      [&](geometry::RansacRng& g, auto&& emit) {
        const std::size_t c = geometry::drawIndex(g, K);
        const std::size_t lo = c * n / K, hi = std::max(lo + 2, (c + 1) * n / K);
        const std::size_t a = lo + geometry::drawIndex(g, hi - lo), b = lo + geometry::drawIndex(g, hi - lo);
        if (a == b || a >= n || b >= n) return;
        const Vector2d d = sorted_by_x[b] - sorted_by_x[a];
        if (d.norm() < 1e-6) return;
        Line2 l;
        l.point = sorted_by_x[a];
        l.dir = d.normalized();
        if (accept(l)) emit(l);
      },
      [&](const Line2& l, double) {
        geometry::RansacScore sc;
        for (const auto& q : sorted_by_x)
          if (l.distance(q) < band) ++sc.inliers;
        sc.value = double(sc.inliers);
        return sc;
      });
  if (search.empty()) return false;
  const Vector2d keep_dir = out.dir;
  out = search.best.front().model;
  if (out.dir.dot(keep_dir) < 0) out.dir = -out.dir;
  if (inliers) {
    inliers->clear();
    for (const auto& q : sorted_by_x)
      if (out.distance(q) < band) inliers->push_back(q);
  }
  return !inliers || inliers->size() >= 2;
}

struct SectionFit {
  bool ok = false;
  std::string reason;
  std::array<Line2, 4> lines;  // left top, left bevel, right bevel, right top
  std::array<Vector2d, 4> pt;
};

struct Rules {
  double min_open = 40, max_open = 70, min_depth = 3, max_depth = 30, max_width = 60;
  double slab = 2;  // the profiles' slab (mm), for the coverage check
};

// The bevel's lower end: along `bevel` (its direction pointing down), the
// last of the points' positions before a long break, each moved along its
// viewing ray onto the line, plus the expected gap beyond the last pixel
// (`along_ray`); else the extreme inlier projected square onto the line.
Vector2d bevelEnd(const Line2& bevel, const std::vector<ProfilePoint>& pts, double tol, bool along_ray) {
  Vector2d down = bevel.dir;
  if (down.y() > 0) down = -down;
  // The band: three robust sigmas of the residuals of the points near the
  // line (a root face below the end leaves the line at a slant and soon
  // falls outside it).
  double sigma = 0.01;
  {
    std::vector<double> res;
    for (const auto& q : pts)
      if (bevel.distance(q.p) <= tol) res.push_back(bevel.distance(q.p));
    if (res.size() >= 10) {
      sigma = std::max(0.01, 1.4826 * percentile(res, 0.5));
      tol = std::min(tol, std::max(0.03, 3 * sigma));
    }
  }
  // A root face seen below the end runs straight down from it: its points
  // lie on the gap's far side of the bevel's extension (for the left bevel,
  // falling to the right, on its left), their residual growing with the
  // depth. A point beyond 1.5 sigma on that side is not the bevel's; cast
  // along its ray it would land far down the extension.
  const double face_side = down.x() > 0 ? -1.0 : 1.0;  // sign of cross2(down, p - point) on the root face
  std::vector<double> mu;
  for (const auto& q : pts) {
    if (bevel.distance(q.p) > tol) continue;
    if (along_ray && face_side * cross2(down, q.p - bevel.point) > 1.5 * sigma) continue;
    double m = (q.p - bevel.point).dot(down);
    if (along_ray) {
      // q.p + l r = point + m down  =>  solve for m.
      const Vector2d r = q.r.cast<double>();
      const double den = cross2(r, down);
      if (std::abs(den) > 0.2 * r.norm()) m = cross2(r, q.p - bevel.point) / den;
    }
    mu.push_back(m);
  }
  if (mu.empty()) return bevel.point;
  std::sort(mu.begin(), mu.end());
  if (!along_ray) return bevel.point + mu.back() * down;  // the extreme inlier
  // The bevel's own points run on from its middle (mu = 0) without a long
  // break; points beyond one (a table seen through the gap, a root face) are
  // not its.
  {
    std::vector<double> gaps;
    for (std::size_t i = 1; i < mu.size(); ++i) gaps.push_back(mu[i] - mu[i - 1]);
    const double max_gap = std::max(2.5, 10 * percentile(gaps, 0.5));
    auto it = std::lower_bound(mu.begin(), mu.end(), 0.0);
    while (it != mu.end() && std::next(it) != mu.end() && *std::next(it) - *it <= max_gap) ++it;
    if (it != mu.end()) mu.erase(std::next(it), mu.end());
  }
  // The last point on the bevel, and the expected gap beyond it: points at a
  // density rho (per mm) along the bevel leave 1 / (2 rho) before the end when
  // they sit on a regular grid and 1 / rho when they are scattered; a scan's
  // pixels thinned by its dropout lie between, 0.75 / rho.
  const double window = 2.0;
  std::size_t in_window = 0;
  for (double m : mu)
    if (m >= mu.back() - window) ++in_window;
  const double half_step = in_window > 1 ? 0.75 * window / double(in_window - 1) : 0.0;
  return bevel.point + (mu.back() + half_step) * down;
}

void finishFeatures(SectionFit& f, const std::vector<ProfilePoint>& pts, double tol, bool along_ray,
                    const Rules& rules) {
  Vector2d p1, p4, x;
  if (!intersect(f.lines[0], f.lines[1], p1) || !intersect(f.lines[3], f.lines[2], p4)) {
    f.reason = "the top lines are parallel to the bevels";
    return;
  }
  // The ends from each bevel's points on its own side.
  std::vector<ProfilePoint> left, right;
  const double mid = 0.5 * (p1.x() + p4.x());
  for (const auto& q : pts) (q.p.x() < mid ? left : right).push_back(q);
  Vector2d p2 = bevelEnd(f.lines[1], left, tol, along_ray), p3 = bevelEnd(f.lines[2], right, tol, along_ray);
  // Bevels that meet before their ends (no root gap): their meeting point.
  if (intersect(f.lines[1], f.lines[2], x) && (p3.x() - p2.x() < 0.25 || x.y() > std::max(p2.y(), p3.y()))) {
    p2 = x;
    p3 = x;
  }
  f.pt = {p1, p2, p3, p4};
  if (!(p1.x() < p2.x() && p2.x() <= p3.x() + 1e-9 && p3.x() < p4.x())) {
    f.reason = "the feature points are out of order (no V-groove here)";
    return;
  }
  Vector2d up_l = f.lines[1].dir, up_r = f.lines[2].dir;
  if (up_l.y() < 0) up_l = -up_l;
  if (up_r.y() < 0) up_r = -up_r;
  const double open = std::acos(std::clamp(up_l.dot(up_r), -1.0, 1.0)) * 180 / M_PI;
  const Vector2d top_dir = (p4 - p1).normalized();
  const double depth = std::abs(cross2(0.5 * (p2 + p3) - p1, top_dir));
  const double width = (p4 - p1).norm();
  std::ostringstream why;
  if (open < rules.min_open || open > rules.max_open)
    why << "opening angle " << formatNumber(std::round(open * 10) / 10) << " deg outside "
        << formatNumber(rules.min_open) << "-" << formatNumber(rules.max_open) << " deg";
  else if (depth < rules.min_depth || depth > rules.max_depth)
    why << "depth " << formatNumber(std::round(depth * 100) / 100) << " mm outside " << formatNumber(rules.min_depth)
        << "-" << formatNumber(rules.max_depth) << " mm";
  else if (width > rules.max_width)
    why << "top width " << formatNumber(std::round(width * 100) / 100) << " mm above " << formatNumber(rules.max_width)
        << " mm";
  f.reason = why.str();
  f.ok = f.reason.empty();
}

// Ours: the points split by the opening in the top surface, a robust fit
// of each plate's top and of each bevel from a RANSAC start.
SectionFit fitSectionDefault(const std::vector<ProfilePoint>& pts, double sigma, const Rules& rules,
                             std::uint64_t seed) {
  SectionFit f;
  const double zt = std::max(0.3, 4 * sigma), floor = std::max(0.05, 2.5 * sigma);
  std::vector<double> gx;
  for (const auto& q : pts)
    if (q.p.y() < -zt) gx.push_back(q.p.x());
  if (gx.size() < 20) {
    f.reason = "too few points below the top surface (" + std::to_string(gx.size()) + ")";
    return f;
  }
  // The groove's opening: the widest break in the top surface's points that
  // holds the centreline (x = 0) or lies nearest to it; stray returns below
  // the surface do not move it.
  double xl = 0, xr = 0;
  {
    std::vector<double> tx;
    for (const auto& q : pts)
      if (std::abs(q.p.y()) <= zt) tx.push_back(q.p.x());
    std::sort(tx.begin(), tx.end());
    double best = -1;
    for (std::size_t i = 1; i < tx.size(); ++i) {
      const double a = tx[i - 1], b = tx[i], w = b - a;
      if (w < 0.5) continue;
      const double off = a > 0 ? a : (b < 0 ? -b : 0.0);  // distance of the break from x = 0
      const double score = w - off;
      if (score > best) {
        best = score;
        xl = a;
        xr = b;
      }
    }
    if (best < 0) {
      f.reason = "no opening in the top surface";
      return f;
    }
  }
  const double mid = 0.5 * (xl + xr);
  std::vector<Vector2d> c[4];
  for (const auto& q : pts) {
    const double x = q.p.x(), z = q.p.y();
    if (z >= -zt && z <= zt) {
      if (x < xl - 0.3 && x > xl - 8) c[0].push_back(q.p);
      if (x > xr + 0.3 && x < xr + 8) c[3].push_back(q.p);
    } else if (z < -zt - 0.3 && x >= xl && x <= xr) {
      c[x < mid ? 1 : 2].push_back(q.p);
    }
  }
  for (int k = 0; k < 4; ++k) {
    if (c[k].size() < 5) {
      static const char* names[] = {"left plate's top", "left bevel", "right bevel", "right plate's top"};
      f.reason = std::string("too few points on the ") + names[k] + " (" + std::to_string(c[k].size()) + ")";
      return f;
    }
  }
  // The plates' tops: robust least squares on their own points. The bevels:
  // a RANSAC start (a stray cluster inside the opening must not pull the
  // line), then robust least squares on the start's band.
  f.lines[0].dir = f.lines[3].dir = Vector2d::UnitX();
  for (int k : {0, 3})
    if (!robustLine2(c[k], floor, f.lines[k])) {
      f.reason = "a plate's top could not be fitted";
      return f;
    }
  for (int k : {1, 2}) {
    std::sort(c[k].begin(), c[k].end(), [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x(); });
    std::vector<Vector2d> band;
    // Only a line that falls the way this bevel does (the other bevel's
    // points, denser when the camera sees it better, must not win).
    auto falls = [k](const Line2& l) {
      const Vector2d down = l.dir.y() < 0 ? l.dir : Vector2d(-l.dir);
      return (k == 1) == (down.x() > 0) && std::abs(down.y()) >= 0.2;
    };
    if (!ransacLine2(c[k], 2 * floor, seed + std::uint64_t(k), 1, f.lines[k], &band, falls) ||
        !robustLine2(band, floor, f.lines[k])) {
      f.reason = std::string("the ") + (k == 1 ? "left" : "right") + " bevel could not be fitted";
      return f;
    }
    // The refit too: the left bevel falls to the right, the right one to the left.
    if (!falls(f.lines[k])) {
      f.reason = std::string("the ") + (k == 1 ? "left" : "right") + " bevel slopes the wrong way";
      return f;
    }
  }
  // Where the scan ends (the image's border crosses the groove) a slab holds
  // only part of a bevel: the lowest quarter of each bevel's points must
  // span half the slab along the travel, else its end would be short.
  for (int k : {1, 2}) {
    const Line2& l = f.lines[std::size_t(k)];
    const Vector2d down = l.dir.y() < 0 ? l.dir : Vector2d(-l.dir);
    std::vector<std::pair<double, double>> m;  // position down the bevel, along the travel
    for (const auto& q : pts)
      if (l.distance(q.p) < 2 * floor && q.p.y() < -zt && q.p.x() >= xl && q.p.x() <= xr && (k == 1) == (q.p.x() < mid))
        m.emplace_back((q.p - l.point).dot(down), q.along);
    if (m.size() < 8) continue;
    std::sort(m.begin(), m.end());
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = m.size() * 3 / 4; i < m.size(); ++i) {
      lo = std::min(lo, m[i].second);
      hi = std::max(hi, m[i].second);
    }
    if (hi - lo < 0.5 * rules.slab) {
      f.reason = "the section runs out of the scan (its " + std::string(k == 1 ? "left" : "right") +
                 " bevel's lower end is seen over " + formatNumber(std::round((hi - lo) * 100) / 100) + " of " +
                 formatNumber(rules.slab) + " mm)";
      return f;
    }
  }
  finishFeatures(f, pts, 4 * floor, true, rules);
  return f;
}

// Seed 003 §2.2.2: the parent material's line and the two bevels by the
// improved RANSAC, in a row.
SectionFit fitSectionPaper(const std::vector<ProfilePoint>& pts, double sigma, const Rules& rules, std::uint64_t seed) {
  SectionFit f;
  std::vector<Vector2d> rest;
  for (const auto& q : pts) rest.push_back(q.p);
  std::sort(rest.begin(), rest.end(), [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x(); });
  const double t0 = std::max(0.1, 2 * sigma);
  struct Found {
    Line2 line;
    std::vector<Vector2d> inliers;
  };
  std::vector<Found> found;
  for (int q = 0; q < 3; ++q) {
    if (rest.size() < 10) break;
    // Centroid clusters: the points in 8 runs along x; both samples of a
    // hypothesis from one run (a line's points are neighbours).
    Line2 best;
    if (!ransacLine2(rest, t0, seed * 4 + std::uint64_t(q), 8, best, nullptr, [](const Line2&) { return true; })) break;
    // The dynamic threshold: 3 robust sigmas of the inliers' residuals.
    std::vector<double> res;
    for (const auto& p : rest)
      if (best.distance(p) < 3 * t0) res.push_back(best.distance(p));
    const double t = std::clamp(3 * 1.4826 * percentile(res, 0.5), 0.5 * t0, 2 * t0);
    Found fd;
    std::vector<Vector2d> left;
    for (const auto& p : rest) (best.distance(p) < t ? fd.inliers : left).push_back(p);
    if (fd.inliers.size() < 5) break;
    fitLine2(fd.inliers, best);
    fd.line = best;
    found.push_back(fd);
    rest = std::move(left);
  }
  if (found.size() < 3) {
    f.reason = "fewer than three lines in the section";
    return f;
  }
  // Roles: the flattest is the parent material's surface (both plates' tops,
  // one line), the next two the bevels, left and right by their inliers'
  // mean x.
  std::sort(found.begin(), found.begin() + 3,
            [](const Found& a, const Found& b) { return std::abs(a.line.dir.y()) < std::abs(b.line.dir.y()); });
  auto meanX = [](const Found& fd) {
    double s = 0;
    for (const auto& p : fd.inliers) s += p.x();
    return s / double(fd.inliers.size());
  };
  const bool bev_lr = meanX(found[1]) < meanX(found[2]);
  f.lines[0] = f.lines[3] = found[0].line;
  f.lines[1] = found[bev_lr ? 1 : 2].line;
  f.lines[2] = found[bev_lr ? 2 : 1].line;
  std::vector<ProfilePoint> bevel_pts;
  for (int k : {1, 2})
    for (const auto& p : found[std::size_t(k)].inliers) bevel_pts.push_back({p, Eigen::Vector2f(0, 1), 0.0f});
  finishFeatures(f, bevel_pts, 1e9, false, rules);
  return f;
}

// The centreline: 2-D points (u along, v across) on the top surface.
struct Centreline {
  std::vector<Vector2d> dense;  // every ~0.1 mm
  std::vector<double> s;        // arc length at each
  double length() const { return s.empty() ? 0 : s.back(); }
  // The point and unit tangent at arc length t.
  void at(double t, Vector2d& p, Vector2d& tan) const {
    const std::size_t n = dense.size();
    auto it = std::lower_bound(s.begin(), s.end(), t);
    std::size_t j = std::size_t(std::clamp<std::ptrdiff_t>(it - s.begin(), 1, std::ptrdiff_t(n - 1)));
    const double f = std::clamp((t - s[j - 1]) / std::max(1e-12, s[j] - s[j - 1]), 0.0, 1.0);
    p = dense[j - 1] + f * (dense[j] - dense[j - 1]);
    const std::size_t a = j >= 6 ? j - 6 : 0, b = std::min(n - 1, j + 5);
    tan = (dense[b] - dense[a]).normalized();
  }
};

Centreline centrelineFrom(const std::vector<Vector2d>& pts, bool paper, const std::string& source) {
  // Chord-length parameters on [0, 1].
  std::vector<double> u(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) u[i] = u[i - 1] + (pts[i] - pts[i - 1]).norm();
  const double total = std::max(1e-9, u.back());
  for (auto& x : u) x /= total;
  std::function<Vector2d(double)> curve;
  if (paper) {
    // Seed 003 §2.2.1: min sum |P(u_i) - X_i|^2 + lambda int_0^1 |P''(u)|^2 du,
    // P a cubic, lambda = 0.1.
    Eigen::MatrixXd V(Eigen::Index(pts.size()), 4);
    Eigen::MatrixXd X(Eigen::Index(pts.size()), 2);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      V.row(Eigen::Index(i)) << 1, u[i], u[i] * u[i], u[i] * u[i] * u[i];
      X.row(Eigen::Index(i)) = pts[i].transpose();
    }
    Eigen::Matrix4d R = Eigen::Matrix4d::Zero();  // int (2 a2 + 6 a3 u)^2 du
    R(2, 2) = 4;
    R(2, 3) = R(3, 2) = 6;
    R(3, 3) = 12;
    const Eigen::MatrixXd C = (V.transpose() * V + 0.1 * R).ldlt().solve(V.transpose() * X);
    curve = [C](double t) {
      const Eigen::RowVector4d r(1, t, t * t, t * t * t);
      return Vector2d((r * C).transpose());
    };
  } else {
    std::vector<Vector3d> p3;
    for (const auto& q : pts) p3.emplace_back(q.x(), q.y(), 0);
    traj::BSplineFitOptions o;
    o.control_points = std::clamp(int(total / 15), 4, 400);
    o.control_points = std::min<int>(o.control_points, int(pts.size()) - 1);
    const traj::BSplineFit fit = traj::fitBSpline(p3, o, source);
    const traj::BSpline sp = fit.curve;
    curve = [sp](double t) {
      const Vector3d q = sp.eval(t);
      return Vector2d(q.x(), q.y());
    };
  }
  Centreline c;
  const int m = std::max(100, int(total / 0.1));
  for (int k = 0; k <= m; ++k) {
    c.dense.push_back(curve(double(k) / m));
    c.s.push_back(k == 0 ? 0.0 : c.s.back() + (c.dense.back() - c.dense[c.dense.size() - 2]).norm());
  }
  return c;
}

}  // namespace

namespace {

std::vector<int> parseBeadsPerLayer(const std::string& text) {
  std::vector<int> out;
  if (text.empty()) return out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0;
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    const std::string t = b == std::string::npos ? std::string() : item.substr(b, e - b + 1);
    if (!parseNumberText(t, v) || v < 1 || v > 100 || v != std::floor(v))
      throwInput("vgroove", "beads_per_layer \"" + text + "\": \"" + t +
                                "\" is not a whole number of beads from 1 to 100 (give e.g. 1,2,3, root first)");
    out.push_back(int(v));
  }
  return out;
}

struct Frame2 {
  Vector3d o, e1, across0, n;
  double d0 = 0;
  Vector3d at(const Vector2d& uv) const { return o + uv.x() * e1 + uv.y() * across0; }
  Vector3d dir(const Vector2d& t) const { return t.x() * e1 + t.y() * across0; }
};

struct Cut {
  double s = 0;
  Vector2d c, t;  // centre and unit tangent, (u, v)
};

// A section's Pt1..Pt4 (2-D, its frame set) and what follows from them:
// the 3-D points, area, opening angle, depth, top width, root gap.
void setSectionPoints(GrooveSection& g, const GrooveQuad& qd) {
  g.profile_pt = qd;
  for (std::size_t f = 0; f < 4; ++f) g.pt[f] = g.centre + qd[f].x() * g.across + qd[f].y() * g.up;
  g.area_mm2 = polygonArea({qd[0], qd[1], qd[2], qd[3]});
  const Vector2d ul = qd[0] - qd[1], ur = qd[3] - qd[2];
  g.groove_angle_deg = std::acos(std::clamp(ul.normalized().dot(ur.normalized()), -1.0, 1.0)) * 180 / M_PI;
  const Vector2d top = (qd[3] - qd[0]).normalized();
  g.depth_mm = std::abs(cross2(0.5 * (qd[1] + qd[2]) - qd[0], top));
  g.top_width_mm = (qd[3] - qd[0]).norm();
  g.root_gap_mm = (qd[2] - qd[1]).norm();
}

}  // namespace

VGrooveResult planVGroove(const Cloud& cloud, const json& params, const std::string& source, Progress& progress,
                          bool keep_profiles) {
  const auto t_all = Clock::now();
  const json p = validateParams(vgroovePlannerDecl(), params.is_null() ? json::object() : params, "vgroove");
  VGrooveResult r;
  r.method = p["method"].get<std::string>();
  const bool paper = r.method == "paper003";
  const Rules rules{p["min_opening_deg"].get<double>(), p["max_opening_deg"].get<double>(),
                    p["min_depth_mm"].get<double>(),    p["max_depth_mm"].get<double>(),
                    p["max_width_mm"].get<double>(),    p["slab_mm"].get<double>()};
  const std::vector<int> given_layout = parseBeadsPerLayer(p["beads_per_layer"].get<std::string>());
  const int layers = p["layers"].get<int>();
  if (!given_layout.empty() && layers > 0 && std::size_t(layers) != given_layout.size())
    throwInput("vgroove", "beads_per_layer \"" + p["beads_per_layer"].get<std::string>() + "\" has " +
                              std::to_string(given_layout.size()) + " layers but layers is " + std::to_string(layers));
  const double spacing = p["section_spacing_mm"].get<double>(), slab = p["slab_mm"].get<double>();
  if (cloud.size() < 100) throwInput(source, "too few points for a groove (" + std::to_string(cloud.size()) + ")");
  const auto& pts = cloud.points->points;

  // 1. The plates' top surface.
  auto t0 = Clock::now();
  progress.setStep("top surface");
  PlaneFitOptions po;
  po.distance_mm = p["distance_mm"].get<double>();
  po.max_iterations = p["max_iterations"].get<int>();
  po.seed = p["seed"].get<std::uint64_t>();
  SubProgress plane_progress(progress, 0.0, 0.15);
  const PlaneFit plane = fitPlaneFast(InputPoints(cloud), po, plane_progress);
  if (plane.inliers < std::max<std::size_t>(100, cloud.size() / 20))
    throwInput(source, "no plates' top surface: the largest plane holds " + std::to_string(plane.inliers) + " of " +
                           std::to_string(cloud.size()) + " points");
  r.top_plane = plane.plane;
  Frame2 F;
  F.n = plane.plane.head<3>().normalized();
  F.d0 = plane.plane(3);
  const double sigma = std::max(0.005, plane.rms_mm);
  const double zt = std::max(0.3, 4 * sigma), deepest = rules.max_depth + 1;
  {
    Vector3d m = Vector3d::Zero();
    for (const auto& q : pts) m += q.getVector3fMap().cast<double>();
    m /= double(pts.size());
    F.o = m - (F.n.dot(m) + F.d0) * F.n;
  }
  // A table (or fixture) parallel to the plates and below them, seen beside
  // them or through the root gap, is not the groove: its plane is left out.
  Eigen::Vector4d table = Eigen::Vector4d::Zero();
  double table_tol = 0;
  Indices below;  // the points below the top surface, within the deepest groove
  {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double h = F.n.dot(pts[i].getVector3fMap().cast<double>()) + F.d0;
      if (h < -zt && h > -deepest) below.push_back(int(i));
    }
    if (below.size() > 1000) {
      SubProgress table_progress(progress, 0.15, 0.2);
      const PlaneFit tp = fitPlaneFast(InputPoints(cloud, &below), po, table_progress);
      const bool parallel = std::abs(tp.plane.head<3>().normalized().dot(F.n)) > std::cos(5.0 * M_PI / 180);
      if (parallel && tp.inliers > std::max<std::size_t>(1000, below.size() / 10)) {
        table = tp.plane;
        table_tol = std::max(3 * tp.rms_mm, po.distance_mm);
      }
    }
  }
  // Nothing of the groove lies on or below the table.
  double floor_h = -deepest;
  if (table_tol > 0) {
    const Vector3d tn = table.head<3>().normalized();
    const Vector3d on_table = -table(3) / table.head<3>().norm() * tn;
    floor_h = std::max(floor_h, F.n.dot(on_table) + F.d0 + table_tol + 3 * sigma);
  }
  auto onTable = [&](const Vector3d& x) {
    return table_tol > 0 && std::abs(table.head<3>().dot(x) + table(3)) <= table_tol;
  };
  r.timing_ms["plane"] = msSince(t0);

  // 2. The groove's points and its principal direction.
  t0 = Clock::now();
  progress.setStep("centreline");
  const Vector3d b1 = F.n.unitOrthogonal(), b2 = F.n.cross(b1);
  std::vector<Vector2d> gp;
  for (const int i : below) {
    const Vector3d x = pts[std::size_t(i)].getVector3fMap().cast<double>();
    if (!onTable(x)) gp.emplace_back((x - F.o).dot(b1), (x - F.o).dot(b2));
  }
  // Stray returns below the surface (outliers over the plates, beyond their
  // ends) sit alone; the groove's points are dense: kept are those whose
  // 1 mm cell and its eight neighbours hold at least ten.
  if (!gp.empty()) {
    double a0 = gp[0].x(), a1 = a0, c0 = gp[0].y(), c1 = c0;
    for (const auto& q : gp) {
      a0 = std::min(a0, q.x());
      a1 = std::max(a1, q.x());
      c0 = std::min(c0, q.y());
      c1 = std::max(c1, q.y());
    }
    const std::size_t na = std::size_t(a1 - a0) + 3, nc = std::size_t(c1 - c0) + 3;
    std::vector<Vector2d> dense;
    if (na * nc <= (std::size_t(1) << 26)) {  // a dense grid of 1 mm cells (at most 256 MB of counts)
      std::vector<std::uint16_t> cells(na * nc, 0);
      auto cell = [&](const Vector2d& q) { return (std::size_t(q.x() - a0) + 1) * nc + std::size_t(q.y() - c0) + 1; };
      for (const auto& q : gp) {
        auto& c = cells[cell(q)];
        if (c < 65535) ++c;
      }
      for (const auto& q : gp) {
        const std::size_t k = cell(q);
        int count = 0;
        for (const std::size_t row : {k - nc, k, k + nc}) count += cells[row - 1] + cells[row] + cells[row + 1];
        if (count >= 10) dense.push_back(q);
      }
    } else {
      dense = gp;  // strays spread over metres: too sparse to matter
    }
    gp = std::move(dense);
  }
  r.groove_points = gp.size();
  if (gp.size() < 200)
    throwInput(source, "no groove below the top surface: " + std::to_string(gp.size()) + " points lie " +
                           formatNumber(std::round(zt * 100) / 100) + " to " + formatNumber(deepest) + " mm below it");
  // Per 2 mm along the groove's principal direction, the median across of
  // its points; twice: the second time only with the points near the first
  // centreline (stray returns below the surface, far from the groove, tilt
  // the principal direction).
  std::vector<Vector2d> centre_pts;
  std::vector<Vector3d> top_sample;
  for (std::size_t i = 0; i < pts.size(); i += 7) {
    const Vector3d x = pts[i].getVector3fMap().cast<double>();
    if (std::abs(F.n.dot(x) + F.d0) <= po.distance_mm) top_sample.push_back(x);
  }
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      // Keep the points within half the largest width of the first pass' centre.
      std::vector<Vector2d> near;
      for (const auto& q : gp) {
        const Vector3d x = F.o + q.x() * b1 + q.y() * b2;
        const double u = (x - F.o).dot(F.e1), v = (x - F.o).dot(F.across0);
        auto it = std::lower_bound(centre_pts.begin(), centre_pts.end(), u,
                                   [](const Vector2d& c, double uu) { return c.x() < uu; });
        if (it == centre_pts.end() || (it == centre_pts.begin() && u < it->x() - 2)) continue;
        if (std::abs(v - it->y()) <= 0.5 * rules.max_width) near.push_back(q);
      }
      if (near.size() >= 200) gp = std::move(near);
    }
    Line2 principal;  // the points' principal direction: their total-least-squares line
    fitLine2(gp, principal);
    const Vector2d e = principal.dir;
    F.e1 = (e.x() * b1 + e.y() * b2).normalized();
    Eigen::Index big = 0;
    F.e1.cwiseAbs().maxCoeff(&big);
    if (F.e1(big) < 0) F.e1 = -F.e1;  // the weld runs the way its largest component is positive
    F.across0 = F.e1.cross(F.n);

    std::vector<Vector2d> uv(gp.size());
    std::vector<double> us(gp.size());
    for (std::size_t i = 0; i < gp.size(); ++i) {
      const Vector3d x = F.o + gp[i].x() * b1 + gp[i].y() * b2;
      uv[i] = Vector2d((x - F.o).dot(F.e1), (x - F.o).dot(F.across0));
      us[i] = uv[i].x();
    }
    // The groove ends where the plates do: the top surface's extent along it.
    std::vector<double> top_u;
    for (const auto& x : top_sample) top_u.push_back((x - F.o).dot(F.e1));
    const double ulo = std::max(percentile(us, 0.002), percentile(top_u, 0.001)),
                 uhi = std::min(percentile(us, 0.998), percentile(top_u, 0.999));
    const double bin = 2.0;
    const std::size_t nb = std::size_t(std::max(1.0, std::ceil((uhi - ulo) / bin)));
    std::vector<std::vector<double>> vs(nb);
    std::vector<double> usum(nb, 0.0);
    for (const auto& q : uv) {
      if (q.x() < ulo || q.x() > uhi) continue;
      const std::size_t k = std::min(nb - 1, std::size_t((q.x() - ulo) / bin));
      vs[k].push_back(q.y());
      usum[k] += q.x();
    }
    // Bins with a quarter of the usual count or fewer are the groove's
    // broken ends (or strays); a bin's centre far from its neighbours' median
    // is a stray cluster.
    std::vector<double> counts;
    for (const auto& v : vs) counts.push_back(double(v.size()));
    const double usual = percentile(counts, 0.5);
    std::vector<Vector2d> cand;
    for (std::size_t k = 0; k < nb; ++k)
      if (vs[k].size() >= 10 && double(vs[k].size()) > 0.25 * usual)
        cand.emplace_back(usum[k] / double(vs[k].size()), percentile(vs[k], 0.5));
    centre_pts.clear();
    for (std::size_t k = 0; k < cand.size(); ++k) {
      std::vector<double> nv;
      for (std::size_t j = k >= 3 ? k - 3 : 0; j < std::min(cand.size(), k + 4); ++j) nv.push_back(cand[j].y());
      if (std::abs(cand[k].y() - percentile(nv, 0.5)) <= 2.0) centre_pts.push_back(cand[k]);
    }
    if (centre_pts.size() < 5) break;
  }
  if (centre_pts.size() < 5)
    throwInput(source, "the groove is too short: its points span " + std::to_string(centre_pts.size() * 2) + " mm");
  r.timing_ms["centreline"] = msSince(t0);

  // The points a profile may take, gathered once: not the table, not far
  // above or below the top surface, and within a margin of the groove's
  // observed width of the first centreline (most of a scan is the plates'
  // top far from the groove).
  struct Candidate {
    float u, v, h;
    std::uint32_t index;  // into the cloud (the viewing ray)
  };
  std::vector<Candidate> cand;
  double lateral = 0.5 * rules.max_width + 8;
  t0 = Clock::now();
  {
    // The first centreline every 0.5 mm of u, for a lookup per point.
    const double cu0 = centre_pts.front().x(), cdu = 0.5;
    std::vector<double> cv;
    for (double u = cu0; u <= centre_pts.back().x() + cdu; u += cdu) {
      auto it = std::lower_bound(centre_pts.begin(), centre_pts.end(), u,
                                 [](const Vector2d& c, double uu) { return c.x() < uu; });
      if (it == centre_pts.begin()) {
        cv.push_back(it->y());
      } else if (it == centre_pts.end()) {
        cv.push_back(centre_pts.back().y());
      } else {
        const Vector2d& a = *std::prev(it);
        const Vector2d& b = *it;
        cv.push_back(a.y() + (u - a.x()) / std::max(1e-9, b.x() - a.x()) * (b.y() - a.y()));
      }
    }
    auto centreAt = [&](double u) {
      const double f = std::clamp((u - cu0) / cdu, 0.0, double(cv.size() - 1));
      return cv[std::size_t(f + 0.5)];
    };
    std::vector<double> off;
    for (const auto& q : gp) {
      const Vector3d x = F.o + q.x() * b1 + q.y() * b2;
      const double u = (x - F.o).dot(F.e1), v = (x - F.o).dot(F.across0);
      off.push_back(std::abs(v - centreAt(u)));
    }
    // The top lines need 8 mm of plate beside the edges and 2 mm more for a
    // slanted cut; the candidates 2 mm more for the second centreline's move.
    lateral = std::min(lateral, percentile(off, 0.99) + 8 + 2);
    const double keep = lateral + 2;
    cand.reserve(pts.size() / 8);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vector3d x = pts[i].getVector3fMap().cast<double>();
      const double h = F.n.dot(x) + F.d0;
      if (h > 2 * zt || h < floor_h || (h < -zt && onTable(x))) continue;
      const Vector3d w = x - F.o;
      const double u = w.dot(F.e1), v = w.dot(F.across0);
      if (std::abs(v - centreAt(u)) > keep) continue;
      cand.push_back({float(u), float(v), float(h), std::uint32_t(i)});
    }
  }
  r.timing_ms["candidates"] = msSince(t0);

  const int rounds = paper ? 1 : 2;
  std::vector<Cut> cuts;
  std::vector<std::vector<ProfilePoint>> profiles;
  std::vector<std::int32_t> sec_of;  // each candidate's section, -1 for none
  std::vector<SectionFit> fits;
  double t_sections = 0, t_features = 0, t_smooth = 0;
  std::vector<std::array<Vector2d, 4>> smoothed;
  std::vector<bool> measured;
  for (int round = 0; round < rounds; ++round) {
    progress.checkCancelled();
    const Centreline cl = centrelineFrom(centre_pts, paper, source);
    for (std::size_t j = 1; j < cl.dense.size(); ++j)
      if (cl.dense[j].x() <= cl.dense[j - 1].x())
        throwInput(source, "the groove turns back on itself (more than 90 deg from its principal direction)");
    // 3. Sections at equal arc length, centred on the centreline's length.
    t0 = Clock::now();
    progress.setStep("sections");
    const double L = cl.length();
    // No cut within half a slab (and 0.5 mm) of the groove's ends: its slab
    // would hang over the plates' end.
    const double margin = 0.5 * slab + 0.5;
    if (L <= 2 * margin) throwInput(source, "the groove is too short: " + formatNumber(L) + " mm");
    const std::size_t K = std::size_t(std::floor((L - 2 * margin) / spacing)) + 1;
    const double s_first = 0.5 * (L - double(K - 1) * spacing);
    cuts.assign(K, Cut{});
    for (std::size_t k = 0; k < K; ++k) {
      cuts[k].s = s_first + double(k) * spacing;
      cl.at(cuts[k].s, cuts[k].c, cuts[k].t);
    }
    // u -> arc length, centre and tangent, every 0.1 mm of u (the centreline
    // is a graph over u).
    const double u0 = cl.dense.front().x(), u1 = cl.dense.back().x(), du = 0.1;
    const std::size_t nu = std::size_t((u1 - u0) / du) + 2;
    std::vector<double> s_of_u(nu);
    std::vector<Vector2d> c_of_u(nu), t_of_u(nu);
    for (std::size_t i = 0, j = 1; i < nu; ++i) {
      const double u = u0 + double(i) * du;
      while (j + 1 < cl.dense.size() && cl.dense[j].x() < u) ++j;
      const double f = std::clamp((u - cl.dense[j - 1].x()) / (cl.dense[j].x() - cl.dense[j - 1].x()), 0.0, 1.0);
      s_of_u[i] = cl.s[j - 1] + f * (cl.s[j] - cl.s[j - 1]);
      cl.at(s_of_u[i], c_of_u[i], t_of_u[i]);
    }
    // The arc length of a point's foot on the centreline: from its u, two
    // corrections along the local tangent (a point beside a curved groove
    // lies across from a centre point at another u).
    auto footArc = [&](const Vector2d& uv, double& s_out) {
      double u = uv.x();
      for (int it = 0; it < 3; ++it) {
        const double fi = (u - u0) / du;
        if (fi < 0 || fi > double(nu - 1)) return false;
        const std::size_t i = std::size_t(fi + 0.5);
        const double along = (uv - c_of_u[i]).dot(t_of_u[i]);
        s_out = s_of_u[i] + along;
        if (std::abs(along) < 0.05) return true;
        u += along * t_of_u[i].x();
      }
      return true;
    };
    // A camera-frame scan has its viewpoint at the origin; else the rays are
    // taken along the top surface's normal (a camera above the groove).
    const bool camera_frame = F.d0 > 20;
    // Two passes: each candidate's section first (counted, so that every
    // profile is allocated once), then the profiles.
    std::vector<std::size_t> count(K, 0);
    sec_of.assign(cand.size(), -1);
    for (std::size_t i = 0; i < cand.size(); ++i) {
      const Candidate& cp = cand[i];
      const Vector2d uv(cp.u, cp.v);
      double s_est = 0;
      if (!footArc(uv, s_est)) continue;
      const long k0 = std::lround((s_est - s_first) / spacing);
      for (long k = k0 - 1; k <= k0 + 1; ++k) {
        if (k < 0 || k >= long(K)) continue;
        const Cut& c = cuts[std::size_t(k)];
        const Vector2d rel = uv - c.c;
        if (std::abs(rel.dot(c.t)) > 0.5 * slab) continue;
        if (std::abs(rel.dot(Vector2d(-c.t.y(), c.t.x()))) > lateral) continue;
        sec_of[i] = std::int32_t(k);
        ++count[std::size_t(k)];
        break;
      }
    }
    profiles.resize(K);
    for (std::size_t k = 0; k < K; ++k) {
      profiles[k].clear();
      profiles[k].reserve(count[k]);
    }
    for (std::size_t i = 0; i < cand.size(); ++i) {
      if (sec_of[i] < 0) continue;
      const Candidate& cp = cand[i];
      const Cut& c = cuts[std::size_t(sec_of[i])];
      const Vector2d rel = Vector2d(cp.u, cp.v) - c.c;
      const double xa = rel.dot(Vector2d(-c.t.y(), c.t.x()));
      Eigen::Vector2f ray(0, 1);
      if (camera_frame) {
        const Vector3d rd = -pts[cp.index].getVector3fMap().cast<double>().normalized();  // towards the camera
        const Vector3d across = F.dir(c.t).cross(F.n);
        ray = Eigen::Vector2f(float(rd.dot(across)), float(rd.dot(F.n)));
      }
      profiles[std::size_t(sec_of[i])].push_back({Vector2d(xa, cp.h), ray, float(rel.dot(c.t))});
    }
    t_sections += msSince(t0);

    // 4. Features per section.
    t0 = Clock::now();
    progress.setStep("groove features");
    fits.assign(K, SectionFit{});
    for (std::size_t k = 0; k < K; ++k) {
      if ((k & 15) == 0) {
        progress.checkCancelled();
        progress.setProgress(0.15 + 0.6 * (double(round) + double(k) / double(K)) / rounds);
      }
      fits[k] = paper ? fitSectionPaper(profiles[k], sigma, rules, p["seed"].get<std::uint64_t>() + k)
                      : fitSectionDefault(profiles[k], sigma, rules, p["seed"].get<std::uint64_t>() + k);
    }
    t_features += msSince(t0);

    // Rejected sections at the ends are dropped; inside, filled.
    // So are sections at the ends with fewer points than most: the scan's
    // edge crosses their slab (a bevel's lower end there would be short).
    std::vector<double> counts;
    for (const auto& pr : profiles) counts.push_back(double(pr.size()));
    const double usual = percentile(counts, 0.5);
    auto partial = [&](std::size_t k) { return double(profiles[k].size()) < 0.8 * usual; };
    std::size_t first = 0, last = K;
    while (first < K && (!fits[first].ok || partial(first))) ++first;
    while (last > first && (!fits[last - 1].ok || partial(last - 1))) --last;
    std::size_t ok = 0;
    for (std::size_t k = first; k < last; ++k) ok += fits[k].ok;
    if (ok < 3 || ok * 2 < K) {
      // The commonest reason (told by its words before the first number),
      // with its first section's numbers.
      std::map<std::string, std::pair<int, std::string>> kinds;
      for (const auto& f : fits) {
        if (f.ok) continue;
        auto& e = kinds[f.reason.substr(0, f.reason.find_first_of("0123456789("))];
        if (e.first++ == 0) e.second = f.reason;
      }
      const auto most = std::max_element(kinds.begin(), kinds.end(),
                                         [](const auto& a, const auto& b) { return a.second.first < b.second.first; });
      throwInput(source, "no groove within the rules: " + std::to_string(K - ok) + " of " + std::to_string(K) +
                             " sections rejected, " + std::to_string(most->second.first) + " because " +
                             most->second.second);
    }
    // In place (the profiles move, not copy: they are most of the memory).
    auto keepRange = [first, last](auto& v) {
      v.erase(v.begin() + std::ptrdiff_t(last), v.end());
      v.erase(v.begin(), v.begin() + std::ptrdiff_t(first));
    };
    keepRange(cuts);
    keepRange(profiles);
    keepRange(fits);

    // 5. Smoothing along the seam.
    t0 = Clock::now();
    const std::size_t n = cuts.size();
    std::vector<double> s(n);
    measured.assign(n, false);
    for (std::size_t k = 0; k < n; ++k) {
      s[k] = cuts[k].s;
      measured[k] = fits[k].ok;
    }
    smoothed.assign(n, {});
    // Each feature point's window chosen by cross-validation on its own
    // (the top edges are sharp, the bevels' ends scatter more), one for its
    // two coordinates: the one whose leave-one-out error summed over both is
    // least.
    const int given_window = p["smoothing_window"].get<int>();
    std::array<int, 4> windows{given_window, given_window, given_window, given_window};
    for (int f = 0; f < 4; ++f) {
      std::array<std::vector<double>, 2> v;
      for (int c = 0; c < 2; ++c) {
        v[std::size_t(c)].resize(n);
        for (std::size_t k = 0; k < n; ++k) v[std::size_t(c)][k] = fits[k].pt[std::size_t(f)](c);
      }
      if (paper) {
        for (int c = 0; c < 2; ++c) {
          const std::vector<double> out = smoothPolynomial(s, v[std::size_t(c)], measured, 7);
          for (std::size_t k = 0; k < n; ++k) smoothed[k][std::size_t(f)](c) = out[k];
        }
        continue;
      }
      // Robust: a section whose point lies far from its neighbours' curve (a
      // bevel end lost in a stray cluster) is left out of this feature's fit
      // and smoothed again (Cleveland's robustness step, as a hard cut).
      std::vector<bool> use = measured;
      for (int pass = 0; pass < 2; ++pass) {
        if (given_window == 0) windows[std::size_t(f)] = crossValidatedWindow(s, v, use);
        std::array<std::vector<double>, 2> out;
        for (int c = 0; c < 2; ++c)
          out[std::size_t(c)] = smoothLocalQuadratic(s, v[std::size_t(c)], use, windows[std::size_t(f)]);
        for (std::size_t k = 0; k < n; ++k)
          for (int c = 0; c < 2; ++c) smoothed[k][std::size_t(f)](c) = out[std::size_t(c)][k];
        if (pass == 1) break;
        std::vector<double> res;
        for (std::size_t k = 0; k < n; ++k)
          if (use[k]) res.push_back((fits[k].pt[std::size_t(f)] - smoothed[k][std::size_t(f)]).norm());
        const double cut = std::max(0.15, 4 * 1.4826 * percentile(res, 0.5));
        for (std::size_t k = 0; k < n; ++k)
          if (use[k] && (fits[k].pt[std::size_t(f)] - smoothed[k][std::size_t(f)]).norm() > cut) use[k] = false;
      }
    }
    r.smoothing_window = paper ? 0 : *std::max_element(windows.begin(), windows.end());
    t_smooth += msSince(t0);

    // The default re-centres the centreline on the sections' top edges.
    if (round + 1 < rounds) {
      std::vector<Vector2d> moved;
      for (std::size_t k = 0; k < n; ++k) {
        const double xm = 0.5 * (smoothed[k][0].x() + smoothed[k][3].x());
        moved.push_back(cuts[k].c + xm * Vector2d(-cuts[k].t.y(), cuts[k].t.x()));
      }
      // Beyond the sections kept (the ends dropped as rejected or partial)
      // the moved centreline runs on straight along its end tangent to the
      // first one's extent, so that the groove keeps its length (the first
      // centreline's own points there would kink it).
      if (moved.size() >= 2) {
        const double u_lo = centre_pts.front().x(), u_hi = centre_pts.back().x();
        std::vector<Vector2d> head;
        const Vector2d d0 = (moved[0] - moved[1]).normalized();
        for (Vector2d q = moved[0] + 2 * d0; d0.x() < 0 && q.x() > u_lo; q += 2 * d0) head.push_back(q);
        std::reverse(head.begin(), head.end());
        const Vector2d d1 = (moved[moved.size() - 1] - moved[moved.size() - 2]).normalized();
        std::vector<Vector2d> tail;
        for (Vector2d q = moved.back() + 2 * d1; d1.x() > 0 && q.x() < u_hi; q += 2 * d1) tail.push_back(q);
        head.insert(head.end(), moved.begin(), moved.end());
        head.insert(head.end(), tail.begin(), tail.end());
        moved = std::move(head);
      }
      centre_pts = std::move(moved);
    }
  }
  r.timing_ms["sections"] = t_sections;
  r.timing_ms["features"] = t_features;
  r.timing_ms["smoothing"] = t_smooth;

  // The sections' results.
  t0 = Clock::now();
  const std::size_t n = cuts.size();
  r.length_mm = n > 1 ? cuts.back().s - cuts.front().s : 0;
  r.sections.resize(n);
  std::vector<double> areas;
  for (std::size_t k = 0; k < n; ++k) {
    GrooveSection& g = r.sections[k];
    const Cut& c = cuts[k];
    g.s_mm = c.s - cuts.front().s;
    g.centre = F.at(c.c);
    g.tangent = F.dir(c.t).normalized();
    g.across = g.tangent.cross(F.n).normalized();
    g.up = F.n;
    g.status = measured[k] ? SectionStatus::Measured : SectionStatus::Filled;
    g.reason = fits[k].reason;
    g.points = profiles[k].size();
    // Without a root gap the two smoothed bottom points may cross by a hair
    // (or stay a hair apart): closer than 0.1 mm they are one point.
    if (smoothed[k][2].x() < smoothed[k][1].x() + 0.1)
      smoothed[k][1] = smoothed[k][2] = 0.5 * (smoothed[k][1] + smoothed[k][2]);
    for (std::size_t f = 0; f < 4; ++f) {
      g.line_point[f] = fits[k].lines[f].point;
      g.line_direction[f] = fits[k].lines[f].dir;
    }
    setSectionPoints(g, smoothed[k]);
    if (keep_profiles)
      for (const auto& q : profiles[k]) g.profile.push_back(q.p);
    r.rejected += !measured[k];
    r.centreline.push_back(g.centre);
    areas.push_back(g.area_mm2);
  }
  if (r.rejected > 0)
    r.warnings.push_back(std::to_string(r.rejected) + " of " + std::to_string(n) +
                         " sections outside the rules, their features filled from their neighbours");

  // 6. Beads.
  progress.setStep("beads");
  const double a0 = p["bead_area_mm2"].get<double>();
  const double median_area = percentile(areas, 0.5);
  r.beads_per_layer = given_layout.empty() ? beadsPerLayer(median_area, a0, layers) : given_layout;
  int nbeads = 0;
  for (int c : r.beads_per_layer) nbeads += c;
  std::size_t median_k = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (std::abs(areas[k] - median_area) < std::abs(areas[median_k] - median_area)) median_k = k;
  // A section whose smoothed points make no layout (not convex: a bad
  // fill) takes its nearest neighbour's section and is marked filled.
  auto layoutOf = [&](std::size_t k) {
    for (std::size_t d = 0; d < n; ++d)
      for (const std::size_t j : {k - d, k + d}) {
        if (j >= n) continue;
        try {
          BeadLayout l = layoutBeads(r.sections[j].profile_pt, r.beads_per_layer);
          if (j != k) {
            GrooveSection& g = r.sections[k];
            setSectionPoints(g, r.sections[j].profile_pt);  // its area, angle and depth follow the points taken
            if (g.status == SectionStatus::Measured) ++r.rejected;
            g.status = SectionStatus::Filled;
            g.reason = "no bead layout (its points are not convex): the neighbouring section's taken";
          }
          return l;
        } catch (const std::invalid_argument&) {
        }
      }
    throwInput(source, "no section of the groove makes a bead layout (Pt1..Pt4 never convex)");
  };
  r.model = layoutOf(median_k);
  const double v0 = p["speed_mm_s"].get<double>(), thr = p["speed_threshold"].get<double>();
  const double vmin = p["min_speed_mm_s"].get<double>(), vmax = p["max_speed_mm_s"].get<double>();
  const double alpha = p["torch_angle_deg"].get<double>() * M_PI / 180;
  const double tau = p["travel_angle_deg"].get<double>() * M_PI / 180;
  for (const Bead& b : r.model.beads) {
    GrooveBead gb;
    gb.layer = b.layer;
    gb.bead = b.bead;
    gb.speed_min_mm_s = std::numeric_limits<double>::infinity();
    gb.speed_max_mm_s = 0;
    r.beads.push_back(gb);
  }
  std::size_t clamped_sections = 0;
  std::vector<Vector2d> model_pts(r.model.beads.empty() ? 0 : 4);
  for (int f = 0; f < 4; ++f) model_pts[std::size_t(f)] = r.sections[median_k].profile_pt[std::size_t(f)];
  for (std::size_t k = 0; k < n; ++k) {
    GrooveSection& g = r.sections[k];
    AffineMap2To3 map;
    BeadLayout own;
    const BeadLayout* lay = &r.model;
    if (paper) {
      std::vector<Vector3d> to(g.pt.begin(), g.pt.end());
      if (!fitAffineMap(model_pts, to, map))
        throwInput(source, "section at s = " + formatNumber(g.s_mm) + " mm: the planar model does not map onto it");
    } else {
      own = layoutOf(k);
      lay = &own;
      map.A.col(0) = g.across;
      map.A.col(1) = g.up;
      map.b = g.centre;
    }
    g.bead_area_mm2 = g.area_mm2 / nbeads;
    bool clamped = false;
    g.speed_mm_s = compensatedSpeed(v0, a0, g.bead_area_mm2, thr, vmin, vmax, &clamped);
    clamped_sections += clamped;
    for (std::size_t i = 0; i < lay->beads.size(); ++i) {
      const Bead& b = lay->beads[i];
      GroovePose gp2;
      gp2.section = k;
      const Vector3d t = g.tangent;
      Vector3d a = map.direction(b.axis);
      a = (a - a.dot(t) * t).normalized();
      a = Eigen::AngleAxisd(alpha, t) * a;
      a = (std::cos(tau) * a - std::sin(tau) * t).normalized();
      gp2.axis = a;
      gp2.pose.p = map.point(b.centre);
      gp2.pose.q = toolOrientation(a, t);
      gp2.speed_mm_s = g.speed_mm_s;
      GrooveBead& gb = r.beads[i];
      gb.poses.push_back(gp2);
      gb.speed_min_mm_s = std::min(gb.speed_min_mm_s, g.speed_mm_s);
      gb.speed_max_mm_s = std::max(gb.speed_max_mm_s, g.speed_mm_s);
    }
  }
  if (clamped_sections > 0)
    r.warnings.push_back(std::to_string(clamped_sections) + " sections need a speed outside " + formatNumber(vmin) +
                         "-" + formatNumber(vmax) + " mm/s (clamped): their beads will be over- or under-filled");
  const double layout_bead = median_area / nbeads;
  if (std::abs(layout_bead - a0) > 0.25 * a0)
    r.warnings.push_back("the layout's beads (" + formatNumber(std::round(layout_bead * 10) / 10) +
                         " mm2 at the median section) depart from the standard " + formatNumber(a0) +
                         " mm2 by more than 25 %: the speed compensation does most of the work");
  r.timing_ms["beads"] = msSince(t0);
  r.timing_ms["total"] = msSince(t_all);
  progress.setProgress(1.0);
  return r;
}

namespace {
json jv(const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
}  // namespace

json vgrooveResultToJson(const VGrooveResult& r) {
  json j;
  j["method"] = r.method;
  json secs = json::array();
  for (const auto& g : r.sections) {
    json s = {{"s_mm", g.s_mm},
              {"centre", jv(g.centre)},
              {"direction", jv(g.tangent)},
              {"area_mm2", g.area_mm2},
              {"groove_angle_deg", g.groove_angle_deg},
              {"depth_mm", g.depth_mm},
              {"top_width_mm", g.top_width_mm},
              {"root_gap_mm", g.root_gap_mm},
              {"bead_area_mm2", g.bead_area_mm2},
              {"speed_mm_s", g.speed_mm_s},
              {"points", g.points},
              {"status", g.status == SectionStatus::Measured ? "measured" : "filled"}};
    for (int f = 0; f < 4; ++f) s["Pt" + std::to_string(f + 1)] = jv(g.pt[std::size_t(f)]);
    if (!g.reason.empty()) s["reason"] = g.reason;
    secs.push_back(std::move(s));
  }
  j["sections"] = std::move(secs);
  json layers = json::array();
  std::size_t poses = 0;
  for (std::size_t l = 0; l < r.beads_per_layer.size(); ++l) {
    json beads = json::array();
    for (const auto& b : r.beads) {
      if (b.layer != int(l) + 1) continue;
      beads.push_back({{"bead", b.bead},
                       {"poses", b.poses.size()},
                       {"speed_mm_s", {{"min", b.speed_min_mm_s}, {"max", b.speed_max_mm_s}}}});
      poses += b.poses.size();
    }
    layers.push_back({{"layer", l + 1}, {"beads", std::move(beads)}});
  }
  j["layers"] = std::move(layers);
  j["beads"] = r.beads.size();
  j["beads_per_layer"] = r.beads_per_layer;
  j["poses"] = poses;
  j["rejected_sections"] = r.rejected;
  j["length_mm"] = r.length_mm;
  j["groove_points"] = r.groove_points;
  j["smoothing_window"] = r.smoothing_window;
  j["top_plane"] = json::array({r.top_plane(0), r.top_plane(1), r.top_plane(2), r.top_plane(3)});
  j["warnings"] = r.warnings;
  j["timing_ms"] = r.timing_ms;
  return j;
}

Plan vgroovePlan(const VGrooveResult& r, const json& params, const PlanFrame& frame) {
  const json p = validateParams(vgroovePlannerDecl(), params.is_null() ? json::object() : params, "vgroove");
  Plan plan;
  plan.frame_name = kCameraFrameName;
  plan.tool_name = "torch";
  const double v0 = p["speed_mm_s"].get<double>();
  for (const auto& b : r.beads) {
    PlanWeld w;
    w.id = "L" + std::to_string(b.layer) + "B" + std::to_string(b.bead);
    w.process = WeldProcess::Arc;
    w.speed_mm_s = v0;
    w.layer = b.layer;
    w.bead = b.bead;
    for (const auto& gp : b.poses) {
      PlanPose q = gp.pose;
      if (std::abs(gp.speed_mm_s - v0) > 1e-9) q.v = gp.speed_mm_s;
      w.poses.push_back(q);
    }
    plan.welds.push_back(std::move(w));
  }
  return placePlan(plan, frame);
}

}  // namespace wb
