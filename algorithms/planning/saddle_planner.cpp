#include "algorithms/planning/saddle_planner.h"
#include "algorithms/core/stopwatch.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/geometry/cylinder_model.h"
#include "algorithms/planning/fillet_seam_planner.h"
#include "algorithms/planning/torch_frame.h"
#include "algorithms/planning/trajectory/bspline.h"
#include "algorithms/planning/trajectory/saddle_curve.h"
#include "algorithms/planning/trajectory/squad.h"
#include "algorithms/segmentation/ransac_plane_stage.h"
#include "algorithms/segmentation/ransac_shape_stage.h"

namespace wb {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using nlohmann::json;

namespace {

const StageDecl& cylinderDecl() {
  static const RansacShapeStage stage(ShapeKind::Cylinder);
  return stage.decl();
}

}  // namespace

const StageDecl& saddlePlannerDecl() {
  static const StageDecl d = [] {
    StageDecl s{"saddle",
                QT_TRANSLATE_NOOP("wb::Params", "Pipe intersection"),
                QT_TRANSLATE_NOOP("wb::Params",
                                  "Both pipes fitted, the intersection curve, the seam and the torch path round it."),
                {}};
    s.params.push_back(
        Param::choice("method", {"default", "paper001"})
            .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
            .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Default (any kind, local normals corrected)"),
                           QT_TRANSLATE_NOOP("wb::Params", "Orthogonal pipes, plane normals (for comparison)")})
            .byDefault("default")
            .help(QT_TRANSLATE_NOOP("wb::Params",
                                    "default: the general intersection curve of any kind, torch normals from the local "
                                    "points corrected by the pipes' curvature; paper001: seed 001's Eqs. 4-7 "
                                    "(orthogonal pipes only) and the local points' plane normals.")));
    // The cylinder search, as the ransac_cylinder stage declares it.
    s.params.push_back(Param::from(cylinderDecl().at("distance_mm")).byDefault(0.5));
    for (const char* k : {"max_iterations", "seed", "min_radius_mm"}) s.params.push_back(cylinderDecl().at(k));
    // Pipes welded in a cell are at most a few hundred millimetres across; a
    // wider cylinder is a strip of a pipe or a flat face fitting as well.
    s.params.push_back(Param::from(cylinderDecl().at("max_radius_mm")).byDefault(300));
    s.params.push_back(cylinderDecl().at("normal_neighbours"));
    s.params.push_back(Param::real("angle_tolerance_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Orthogonal within"))
                           .unit("deg")
                           .range(0, 45)
                           .step(0.1)
                           .byDefault(PipeKindTolerances{}.angle_tolerance_deg)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Axes this close to 90 deg make an orthogonal intersection, "
                                                   "further an oblique one.")));
    s.params.push_back(
        Param::real("offset_tolerance_mm")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Offset from"))
            .unit("mm")
            .range(0, 100)
            .step(0.1)
            .byDefault(PipeKindTolerances{}.offset_tolerance_mm)
            .help(QT_TRANSLATE_NOOP("wb::Params", "Axes further apart than this make an offset intersection.")));
    s.params.push_back(Param::real("seam_band_mm")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Seam band"))
                           .unit("mm")
                           .range(0.5, 50)
                           .step(0.5)
                           .byDefault(3)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Points within this distance of the model curve, on each pipe, "
                                                   "place the observed seam and its normals.")));
    s.params.push_back(
        Param::real("sample_spacing_mm")
            .label(QT_TRANSLATE_NOOP("wb::Params", "Seam sampling"))
            .unit("mm")
            .range(0.1, 20)
            .step(0.1)
            .byDefault(1)
            .help(QT_TRANSLATE_NOOP("wb::Params", "Spacing of the model curve's samples where the seam is observed.")));
    s.params.push_back(Param::from(traj::bsplineFitDecl().at("control_points"))
                           .byDefault(48)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Control points of the closed cubic B-spline through the seam "
                                                   "(seed 001: 10 for an open seam).")));
    s.params.push_back(Param::integer("interpolated_poses")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Interpolated poses"))
                           .range(0, 100)
                           .byDefault(10)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Poses between neighbouring key frames: B-spline positions, Squad "
                                                   "orientations (seed 001 §5: 10).")));
    s.params.push_back(Param::real("max_step_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Largest torch step"))
                           .unit("deg")
                           .range(0.01, 10)
                           .step(0.05)
                           .byDefault(0.2)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Key frames are added until the torch axis turns by no more than "
                                                   "this between neighbouring poses (seed 001 §5.1: 0.2).")));
    s.params.push_back(Param::real("overlap_deg")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Overlap"))
                           .unit("deg")
                           .range(0, 90)
                           .step(1)
                           .byDefault(10)
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The closed weld runs on past its start by this angle round the "
                                                   "branch.")));
    // The torch, as the fillet seam declares it (first surface: the main pipe).
    for (const char* k : {"standoff_mm", "travel_angle_deg", "speed_mm_s"}) s.params.push_back(filletSeamDecl().at(k));
    s.params.push_back(Param::from(filletSeamDecl().at("work_angle_deg"))
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "Angle of the torch from the main pipe towards the branch; 0 = on "
                                                   "the bisector of the two surfaces.")));
    return s;
  }();
  return d;
}

namespace {

using Clock = std::chrono::steady_clock;
geometry::CylinderModel cylinderOf(const PipeAxis& p) {
  geometry::CylinderModel m;
  m.point = p.point;
  m.direction = p.axis;
  m.radius = p.radius_mm;
  return m;
}

PipeAxis pipeOf(const geometry::CylinderModel& m) { return {m.point, m.direction.normalized(), m.radius}; }

Vector3d across(const Vector3d& v, const Vector3d& axis) { return v - v.dot(axis) * axis; }

// Fraction along a pipe's points (between their 2nd and 98th percentiles
// along its axis: a few stray points far along the infinite cylinder must not
// stretch it) where the other axis' common perpendicular meets the axis:
// about 0.5 for the main pipe, at or beyond an end for the branch.
double footFraction(const ShapeModel& m, const std::vector<double>& t_along, const ShapeModel& other) {
  const Vector3d a = m.axis, b = other.axis, d = other.centre - m.centre;
  const double ab = a.dot(b), den = std::max(1e-12, 1 - ab * ab);
  const double u = (a.dot(d) - ab * b.dot(d)) / den;
  std::vector<double> t = t_along;
  if (t.size() < 10) return 0.5;
  const auto at = [&](double f) {
    auto it = t.begin() + std::ptrdiff_t(f * double(t.size() - 1));
    std::nth_element(t.begin(), it, t.end());
    return *it;
  };
  const double lo = at(0.02), hi = at(0.98);
  return (u - lo) / std::max(1e-9, hi - lo);
}

struct Groups {
  std::vector<Vector3d> main, branch;
};

// Points (every `stride`-th) on each surface within `tol`, nearer their own
// surface, away from the band where the two meet.
Groups splitByPipe(const Cloud& cloud, const geometry::CylinderModel& main, const geometry::CylinderModel& branch,
                   double tol_main, double tol_branch, double seam_gap, std::size_t stride) {
  Groups g;
  const double tol = std::max(tol_main, tol_branch);  // the ends' trim
  const auto& pts = cloud.points->points;
  for (std::size_t i = 0; i < pts.size(); i += stride) {
    const Vector3d x = pts[i].getVector3fMap().cast<double>();
    const double dm = main.distance(x), db = branch.distance(x);
    if (std::abs(dm) < seam_gap && std::abs(db) < seam_gap) continue;
    if (std::abs(dm) <= tol_main && std::abs(dm) < std::abs(db) && db > 0)
      g.main.push_back(x);
    else if (std::abs(db) <= tol_branch && std::abs(db) < std::abs(dm) && dm > 0)
      g.branch.push_back(x);
  }
  // An open pipe's end: the rim of its end face (or of a cap) lies within the
  // band of the wall and would pull the radius in; the last few tolerances
  // along the axis are left out at both ends.
  auto trimEnds = [&](std::vector<Vector3d>& pts, const geometry::CylinderModel& m) {
    if (pts.size() < 100) return;
    std::vector<double> t(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) t[i] = (pts[i] - m.point).dot(m.direction);
    // The 1st and 99th percentiles: stray points near the infinite cylinder
    // far beyond an end must not move it past the rim.
    std::vector<double> sorted = t;
    const std::size_t k = sorted.size() / 100;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(k), sorted.end());
    const double lo = sorted[k];
    std::nth_element(sorted.begin(), sorted.end() - 1 - std::ptrdiff_t(k), sorted.end());
    const double hi = sorted[sorted.size() - 1 - k];
    std::size_t w = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (t[i] > lo + 3 * tol && t[i] < hi - 3 * tol) pts[w++] = pts[i];
    pts.resize(w);
  };
  trimEnds(g.main, main);
  trimEnds(g.branch, branch);
  return g;
}

// Least squares with the points beyond 3 robust sigmas (1.4826 MAD of the
// residuals) left out, twice: mixed pixels at a pipe's silhouette and stray
// points in the band would bias a plain fit. Returns the RMS of those kept.
double trimmedRefit(const std::vector<Vector3d>& pts, geometry::CylinderModel& m) {
  double rms = geometry::refitCylinder(pts, m, false);
  std::vector<Vector3d> kept;
  std::vector<double> res(pts.size());
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < pts.size(); ++i) res[i] = m.distance(pts[i]);
    std::vector<double> a(res.size());
    for (std::size_t i = 0; i < res.size(); ++i) a[i] = std::abs(res[i]);
    std::nth_element(a.begin(), a.begin() + std::ptrdiff_t(a.size() / 2), a.end());
    const double sigma = 1.4826 * a[a.size() / 2];
    kept.clear();
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (std::abs(res[i]) <= 3 * sigma) kept.push_back(pts[i]);
    if (kept.size() < 50) break;
    rms = geometry::refitCylinder(kept, m, false);
  }
  return rms;
}

struct SideStats {
  bool ok = false;
  double offset = 0;  // median signed distance to the own surface
  Vector3d normal;    // the points' plane normal (outward)
  Vector3d centroid;
};

SideStats sideStats(std::vector<Vector3d>& pts, std::vector<double>& dist, const Vector3d& outward) {
  SideStats s;
  if (pts.size() < 6) return s;
  std::nth_element(dist.begin(), dist.begin() + dist.size() / 2, dist.end());
  s.offset = dist[dist.size() / 2];
  Vector3d c = Vector3d::Zero();
  for (const auto& p : pts) c += p;
  c /= double(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  // A patch a sample wide and a band long: the plane is defined when its two
  // larger spreads are both well above the smallest.
  if (!(es.eigenvalues()(1) > 4 * es.eigenvalues()(0))) return s;
  s.normal = es.eigenvectors().col(0);
  if (s.normal.dot(outward) < 0) s.normal = -s.normal;
  s.centroid = c;
  s.ok = true;
  return s;
}

// The torch axis at a seam point from the two normals and the travel.
bool torchAt(const Vector3d& t, const Vector3d& n_main, const Vector3d& n_branch, double work_rad, double travel_rad,
             Vector3d& axis) {
  SeamCorner c;
  if (!seamCorner(t, n_main, n_branch, c)) return false;
  double w = 0;
  if (!workAngle(c, work_rad, w)) return false;
  axis = torchAxis(c, t, w, travel_rad);
  return true;
}

double angleBetweenDeg(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

}  // namespace

SaddleResult planSaddle(const Cloud& cloud, const json& params, const std::vector<Vector3d>& seam,
                        const std::string& source, Progress& progress) {
  const json p = validateParams(saddlePlannerDecl(), params.is_null() ? json::object() : params, "saddle");
  const auto t_all = Clock::now();
  SaddleResult r;
  r.method = p["method"].get<std::string>();
  const bool paper = r.method == "paper001";
  const double tol = p["distance_mm"].get<double>();

  // ---- 1. both pipes ----
  progress.setStep("pipes");
  auto t0 = Clock::now();
  ShapeFitOptions so;
  so.distance_mm = tol;
  so.max_iterations = p["max_iterations"].get<int>();
  so.seed = std::uint64_t(p["seed"].get<long long>());
  so.min_radius_mm = p["min_radius_mm"].get<double>();
  so.max_radius_mm = p["max_radius_mm"].get<double>();
  so.normal_neighbours = p["normal_neighbours"].get<int>();
  // A third model in a row: a table or a wall seen as a wide cylinder can come
  // before the second pipe; the pair that intersects is taken.
  so.max_models = 4;
  // The table (or a wall) first: a dominant flat plane is left out, else a
  // strip of it fits a wide cylinder as well as a pipe does. Flat means its
  // inliers hug it (a pipe's strip spreads across the whole band).
  PlaneFitOptions po;
  po.distance_mm = 3 * tol;
  po.seed = so.seed;
  SubProgress plane_progress(progress, 0.0, 0.1);
  const PlaneFit plane = fitPlaneFast(InputPoints(cloud), po, plane_progress);
  // The search runs on at most kSearchPoints of the other points (an even
  // stride): the refinement below uses the whole scan, and the pipes' models
  // are found as well on a tenth of a dense scan.
  constexpr std::size_t kSearchPoints = 250000;
  const bool drop_plane = plane.inliers >= cloud.size() / 20 && plane.rms_mm < 0.4 * po.distance_mm;
  const std::size_t kept = cloud.size() - (drop_plane ? plane.inliers : 0);
  const std::size_t search_stride = std::max<std::size_t>(1, kept / kSearchPoints);
  Indices rest;
  rest.reserve(kept / search_stride + 1);
  {
    const auto& pts = cloud.points->points;
    std::size_t n = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (drop_plane && std::abs(plane.plane.head<3>().dot(pts[i].getVector3fMap().cast<double>()) + plane.plane(3)) <=
                            po.distance_mm)
        continue;
      if (n++ % search_stride == 0) rest.push_back(int(i));
    }
  }
  if (drop_plane) r.timing_ms["plane_removed_points"] = plane.inliers;
  r.timing_ms["plane"] = msSince(t0);
  SubProgress fit_progress(progress, 0.1, 0.6);
  so.min_inliers = std::max<std::size_t>(200, rest.size() / 200);
  const ShapeFits fits = fitShapes(ShapeKind::Cylinder, InputPoints(cloud, &rest), so, fit_progress);
  // The pair that makes a saddle: the axes close enough for the smaller
  // pipe to meet the larger, and one pipe ending at the other (the axes'
  // common perpendicular meets its axis beyond its points, the other pipe's
  // within them). Of such pairs, the strongest model's with the most points. A strip of a
  // pipe seen as a wide cylinder meets it in the middle of both.
  const std::size_t n_in = rest.size();
  const std::size_t pair_stride = std::max<std::size_t>(1, n_in / 200000);
  std::vector<std::vector<double>> t_along(fits.fits.size());
  for (std::size_t k = 0; k < n_in; k += pair_stride) {
    const int l = fits.labels[k];
    if (l < 0) continue;
    const ShapeModel& m = fits.fits[std::size_t(l)].model;
    t_along[std::size_t(l)].push_back(
        (cloud.points->points[std::size_t(rest[k])].getVector3fMap().cast<double>() - m.centre).dot(m.axis));
  }
  int main_i = -1, branch_i = -1, larger_branch_main = -1, larger_branch = -1;
  std::size_t best = 0;
  bool parallel = false;
  for (std::size_t i = 0; i < fits.fits.size(); ++i)
    for (std::size_t j = 0; j < fits.fits.size(); ++j) {
      if (i == j) continue;
      const ShapeModel &m = fits.fits[i].model, &b = fits.fits[j].model;  // m main, b branch
      const Vector3d n = m.axis.cross(b.axis);
      if (n.norm() < std::sin(2 * kDegToRad)) {
        parallel = true;
        continue;
      }
      const double gap = std::abs((b.centre - m.centre).dot(n.normalized()));
      if (gap + std::min(m.radius, b.radius) > 1.05 * std::max(m.radius, b.radius)) continue;
      const double fb = footFraction(b, t_along[j], m), fm = footFraction(m, t_along[i], b);
      // A branch starts at the main pipe's surface: its points all lie on one
      // side of the main axis, so the foot is beyond them.
      const bool ends = (fb < 0 || fb > 1) && fm > 0.1 && fm < 0.9;
      if (!ends) continue;
      const std::size_t inl = fits.fits[i].inliers + fits.fits[j].inliers;
      if (b.radius > 1.02 * m.radius) {
        if (larger_branch < 0) larger_branch_main = int(i), larger_branch = int(j);
        continue;
      }
      // The strongest model is a pipe (of the scan's largest surfaces left):
      // the pairs with it come first.
      const std::size_t score = inl + (i == 0 || j == 0 ? rest.size() : 0);
      if (score > best) best = score, main_i = int(i), branch_i = int(j);
    }
  if (main_i < 0) {
    if (larger_branch >= 0)
      throwInput(source, "the pipe that ends (radius " +
                             formatNumber(fits.fits[std::size_t(larger_branch)].model.radius) +
                             " mm) is larger than the pipe it meets (radius " +
                             formatNumber(fits.fits[std::size_t(larger_branch_main)].model.radius) +
                             " mm): a saddle curve exists only where the branch is the smaller or equal pipe");
    if (fits.fits.size() < 2)
      throwInput(source, "only one pipe found in the scan (a cylinder of radius " +
                             formatNumber(fits.fits.front().model.radius) + " mm); a saddle needs two");
    throwInput(source, parallel ? "the cylinders found have parallel axes: no pipe intersection in the scan"
                                : "no two of the cylinders found meet as a branch on a main pipe: no pipe "
                                  "intersection in the scan");
  }
  r.timing_ms["ransac"] = msSince(t0);
  t0 = Clock::now();
  const ShapeFit& main_f = fits.fits[std::size_t(main_i)];
  const ShapeFit& branch_f = fits.fits[std::size_t(branch_i)];
  geometry::CylinderModel main_m, branch_m;
  main_m.point = main_f.model.centre;
  main_m.direction = main_f.model.axis;
  main_m.radius = main_f.model.radius;
  branch_m.point = branch_f.model.centre;
  branch_m.direction = branch_f.model.axis;
  branch_m.radius = branch_f.model.radius;

  // Joint refinement: points to the nearer surface, the seam band left out.
  const std::size_t stride = std::max<std::size_t>(1, cloud.size() / 150000);
  Groups groups;
  for (int round = 0; round < 3; ++round) {
    groups = splitByPipe(cloud, main_m, branch_m, round == 0 ? tol : std::min(tol, 4 * std::max(0.01, r.main.rms_mm)),
                         round == 0 ? tol : std::min(tol, 4 * std::max(0.01, r.branch.rms_mm)), 2 * tol, stride);
    if (groups.main.size() < 50 || groups.branch.size() < 50)
      throwInput(source, "too few points on one of the pipes (" + std::to_string(groups.main.size()) + " and " +
                             std::to_string(groups.branch.size()) + ") to fit both");
    r.main.rms_mm = trimmedRefit(groups.main, main_m);
    r.branch.rms_mm = trimmedRefit(groups.branch, branch_m);
  }
  r.main.inliers = groups.main.size() * stride;
  r.branch.inliers = groups.branch.size() * stride;
  Vector3d branch_centroid = Vector3d::Zero();
  for (const auto& x : groups.branch) branch_centroid += x;
  branch_centroid /= double(groups.branch.size());
  r.curve = PipeIntersection(pipeOf(main_m), pipeOf(branch_m), branch_centroid, source);
  r.main.pipe = r.curve.main();
  r.branch.pipe = r.curve.branch();
  PipeKindTolerances kt;
  kt.angle_tolerance_deg = p["angle_tolerance_deg"].get<double>();
  kt.offset_tolerance_mm = p["offset_tolerance_mm"].get<double>();
  r.kind = r.curve.kind(kt);
  if (paper && r.kind != PipeKind::Orthogonal)
    throwInput(source, std::string("method paper001 models orthogonal intersections only (seed 001 Eqs. 4-7); this "
                                   "one is ") +
                           pipeKindName(r.kind) + " (axis angle " + formatNumber(r.curve.axisAngleDeg()) +
                           " deg, offset " + formatNumber(r.curve.offsetMm()) + " mm): use method default");
  r.timing_ms["refine"] = msSince(t0);
  progress.setProgress(0.7);
  progress.checkCancelled();

  // ---- 2. the model curve at equal arc length ----
  t0 = Clock::now();
  const PipeIntersection& curve = r.curve;
  traj::SaddleModel paper_model{curve.branch().radius_mm, curve.main().radius_mm};
  const Eigen::Isometry3d frame_T_paper = curve.frameTPaper();
  auto modelPoint = [&](double phi) {
    return paper ? Vector3d(frame_T_paper * traj::saddlePoint(paper_model, phi)) : curve.point(phi);
  };
  r.length_mm = curve.length();
  const int samples = std::max(36, int(std::ceil(r.length_mm / p["sample_spacing_mm"].get<double>())));
  r.sample_angles = curve.equalArcLengthAngles(samples);
  const std::vector<double>& phis = r.sample_angles;
  r.model_samples.resize(samples);
  for (int i = 0; i < samples; ++i) r.model_samples[i] = modelPoint(phis[i]);

  // ---- 3. the observed seam and the local normals ----
  const double band = p["seam_band_mm"].get<double>();
  const geometry::CylinderModel main_fit = cylinderOf(curve.main()), branch_fit = cylinderOf(curve.branch());
  std::vector<std::vector<Vector3d>> side_pts[2];
  std::vector<std::vector<double>> side_dist[2];
  for (int s = 0; s < 2; ++s) side_pts[s].assign(samples, {}), side_dist[s].assign(samples, {});
  const double own_tol = std::max(3 * std::max(r.main.rms_mm, r.branch.rms_mm), 0.05);
  for (const auto& q : cloud.points->points) {
    const Vector3d x = q.getVector3fMap().cast<double>();
    const double dm = main_fit.distance(x), db = branch_fit.distance(x);
    if (std::abs(dm) > band || std::abs(db) > band) continue;
    int side;
    if (std::abs(dm) <= own_tol && db > own_tol)
      side = 0;
    else if (std::abs(db) <= own_tol && dm > own_tol)
      side = 1;
    else
      continue;
    const double a = curve.angleAround(x);
    std::size_t k = std::size_t(std::lower_bound(phis.begin(), phis.end(), a) - phis.begin());
    if (k == phis.size() || (k > 0 && a - phis[k - 1] < phis[k] - a)) k = k == 0 ? 0 : k - 1;
    if (k >= phis.size()) k = 0;
    side_pts[side][k].push_back(x);
    side_dist[side][k].push_back(side == 0 ? dm : db);
  }
  std::vector<Vector3d> n_main(samples), n_branch(samples), tangents(samples);
  constexpr std::size_t kMinSide = 10;
  const int max_half = int(std::ceil(3.0 / p["sample_spacing_mm"].get<double>()));
  r.observed = r.model_samples;
  r.seen.assign(samples, false);
  double sq = 0;
  int seen = 0;
  for (int i = 0; i < samples; ++i) {
    const double phi = phis[i];
    tangents[i] = curve.tangent(phi);
    n_main[i] = curve.mainNormal(phi);
    n_branch[i] = curve.branchNormal(phi);
    if (!seam.empty()) continue;
    // A bin one sample wide holds few points on a coarse scan: the
    // neighbouring bins join until each side has kMinSide points (at most
    // 3 mm either way along the seam).
    std::vector<Vector3d> pool[2];
    std::vector<double> pool_d[2];
    for (int w = 0; w <= max_half; ++w) {
      for (const int k : {i - w, i + w}) {
        if (w == 0 && k != i) continue;
        const std::size_t b = std::size_t((k % samples + samples) % samples);
        for (int sd = 0; sd < 2; ++sd) {
          pool[sd].insert(pool[sd].end(), side_pts[sd][b].begin(), side_pts[sd][b].end());
          pool_d[sd].insert(pool_d[sd].end(), side_dist[sd][b].begin(), side_dist[sd][b].end());
        }
        if (w == 0) break;
      }
      if (pool[0].size() >= kMinSide && pool[1].size() >= kMinSide) break;
    }
    if (pool[0].size() < kMinSide || pool[1].size() < kMinSide) continue;
    SideStats st[2] = {sideStats(pool[0], pool_d[0], n_main[i]), sideStats(pool[1], pool_d[1], n_branch[i])};
    if (!st[0].ok || !st[1].ok) continue;
    // The seam moves where the two locally offset surfaces meet (across the tangent).
    Eigen::Matrix<double, 2, 3> N;
    N.row(0) = n_main[i].transpose();
    N.row(1) = n_branch[i].transpose();
    const Eigen::Vector2d delta(st[0].offset, st[1].offset);
    // Where the pipes nearly touch (an offset branch as wide as the main pipe
    // allows) the two surfaces are too alike to place the seam across them.
    if (angleBetweenDeg(n_main[i], n_branch[i]) < 10) continue;
    const Vector3d d = N.transpose() * (N * N.transpose()).ldlt().solve(delta);
    if (d.norm() > 0.5 * band) continue;
    r.observed[i] = r.model_samples[i] + d;
    r.seen[i] = true;
    sq += d.squaredNorm();
    ++seen;
    if (paper) {
      n_main[i] = st[0].normal;
      n_branch[i] = st[1].normal;
    } else {
      // The local normal, carried from the patch's centre to the seam by the model's curvature.
      const Vector3d nm_c = across(st[0].centroid - curve.main().point, curve.main().axis).normalized();
      const Vector3d nb_c = across(st[1].centroid - curve.branch().point, curve.branch().axis).normalized();
      // A patch that tilts by more than kMaxTiltDeg from its pipe is not that
      // pipe's surface alone (a few of the other's points, spatter): the model's normal stays.
      constexpr double kMaxTiltDeg = 5;
      if (angleBetweenDeg(nm_c, st[0].normal) < kMaxTiltDeg)
        n_main[i] = Quaterniond::FromTwoVectors(nm_c, st[0].normal) * n_main[i];
      if (angleBetweenDeg(nb_c, st[1].normal) < kMaxTiltDeg)
        n_branch[i] = Quaterniond::FromTwoVectors(nb_c, st[1].normal) * n_branch[i];
    }
  }
  if (!seam.empty()) {
    // The seam from the images: each sample moves to the seam's nearest point within the band.
    std::vector<double> seam_phi(seam.size());
    for (std::size_t j = 0; j < seam.size(); ++j) seam_phi[j] = curve.closestAngle(seam[j]);
    for (std::size_t j = 0; j < seam.size(); ++j) {
      const Vector3d m = curve.point(seam_phi[j]);
      const double dist = (seam[j] - m).norm();
      if (dist > band) continue;
      sq += dist * dist;
      ++seen;
      std::size_t k = std::size_t(std::lower_bound(phis.begin(), phis.end(), seam_phi[j]) - phis.begin()) % phis.size();
      r.observed[k] = r.model_samples[k] + across(seam[j] - m, tangents[k]);
      r.seen[k] = true;
    }
  }
  r.seen_fraction = double(std::count(r.seen.begin(), r.seen.end(), true)) / samples;
  if (seen == 0 || r.seen_fraction < 0.05)
    throwInput(source, seam.empty() ? "no seam near the model curve: the scan shows both pipes within " +
                                          formatNumber(band) + " mm of their intersection at " + std::to_string(seen) +
                                          " of " + std::to_string(samples) + " places"
                                    : "no point of the given seam lies within " + formatNumber(band) +
                                          " mm of the pipes' intersection curve");
  r.seam_rms_mm = std::sqrt(sq / seen);
  if (r.seen_fraction < 0.5)
    r.warnings.push_back("the camera saw the seam on " + formatNumber(std::round(100 * r.seen_fraction)) +
                         " % of the curve; the rest follows the fitted pipes");
  r.timing_ms["seam"] = msSince(t0);
  progress.setProgress(0.85);
  progress.checkCancelled();

  // ---- 4. the torch path ----
  t0 = Clock::now();
  traj::BSplineFitOptions bo;
  bo.closed = true;
  bo.control_points = std::min(p["control_points"].get<int>(), samples / 2);
  bo.degree = 3;
  const traj::BSplineFit fit = traj::fitBSpline(r.observed, bo, source);
  const double work = p["work_angle_deg"].get<double>() * kDegToRad;
  const double travel = p["travel_angle_deg"].get<double>() * kDegToRad;
  const double standoff = p["standoff_mm"].get<double>();
  const int per = p["interpolated_poses"].get<int>();
  const double max_step = p["max_step_deg"].get<double>();
  // Normals at an angle: linear between the neighbouring samples.
  auto normalsAt = [&](double phi, Vector3d& nm, Vector3d& nb) {
    std::size_t k = std::size_t(std::upper_bound(phis.begin(), phis.end(), phi) - phis.begin());
    const std::size_t lo = (k + samples - 1) % samples, hi = k % samples;
    double span = phis[hi] - phis[lo];
    if (span <= 0) span += 2 * kPi;
    double f = phi - phis[lo];
    if (f < 0) f += 2 * kPi;
    f = std::clamp(f / span, 0.0, 1.0);
    nm = ((1 - f) * n_main[lo] + f * n_main[hi]).normalized();
    nb = ((1 - f) * n_branch[lo] + f * n_branch[hi]).normalized();
  };
  std::vector<Vector3d> key_pts, key_axes;
  std::vector<double> key_t, key_phi;
  std::vector<Quaterniond> key_q;
  int keys = std::max(24, int(std::ceil(r.length_mm / 5.0)));
  std::vector<Quaterniond> q_all;
  for (int attempt = 0; attempt < 8; ++attempt) {
    key_pts = traj::sampleEqualArcLength(fit.curve, std::size_t(keys), &key_t);
    key_axes.assign(keys, Vector3d::Zero());
    key_q.assign(keys, Quaterniond::Identity());
    key_phi.assign(keys, 0);
    for (int k = 0; k < keys; ++k) {
      const double phi = curve.closestAngle(key_pts[k]);
      key_phi[k] = phi;
      Vector3d nm, nb;
      normalsAt(phi, nm, nb);
      const Vector3d t = fit.curve.derivative(key_t[k]).normalized();
      if (!torchAt(t, nm, nb, work, travel, key_axes[k]))
        throwInput(source, "work_angle_deg = " + formatNumber(p["work_angle_deg"].get<double>()) +
                               " lies outside the opening between the pipes at " + formatNumber(phi * kRadToDeg) +
                               " deg round the branch");
      key_q[k] = toolOrientation(key_axes[k], t);
    }
    // The step that counts is between the interpolated poses (Squad does not
    // spread a key interval's turn evenly).
    q_all = traj::squadInterpolate(key_q, per, /*closed=*/true);
    double worst = 0;
    for (std::size_t k = 0; k < q_all.size(); ++k)
      worst = std::max(
          worst, angleBetweenDeg(q_all[k] * Vector3d::UnitZ(), q_all[(k + 1) % q_all.size()] * Vector3d::UnitZ()));
    if (worst <= max_step) break;
    keys = int(std::ceil(keys * std::min(4.0, 1.1 * worst / max_step)));
  }
  std::vector<SaddlePose> loop;
  loop.reserve(q_all.size());
  for (int k = 0; k < keys; ++k) {
    const double ta = key_t[k];
    double tb = key_t[(k + 1) % keys];
    if (tb <= ta) tb += 1.0;
    for (int j = 0; j <= per; ++j) {
      SaddlePose sp;
      const double h = double(j) / (per + 1);
      double t = ta + h * (tb - ta);
      if (t >= 1) t -= 1;
      sp.seam = fit.curve.eval(t);
      sp.pose.q = q_all[std::size_t(k) * (per + 1) + j];
      sp.axis = -(sp.pose.q * Vector3d::UnitZ());
      sp.pose.p = sp.seam + standoff * sp.axis;
      sp.key = j == 0;
      loop.push_back(sp);
    }
  }
  // Once round from the first key, then on past it by the overlap.
  const std::size_t extra = std::size_t(std::lround(p["overlap_deg"].get<double>() / 360.0 * double(loop.size())));
  r.poses = loop;
  r.loop_poses = loop.size();
  for (std::size_t k = 0; k <= extra && k < loop.size(); ++k) r.poses.push_back(loop[k]);

  // The torch must stay outside both pipes along its body (30 mm up the axis).
  double pos_sq = 0, att_sq = 0;
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    SaddlePose& sp = r.poses[i];
    sp.phi = curve.closestAngle(sp.seam);
    for (double s = 1; s <= 30; s += 1) {
      const Vector3d x = sp.seam + s * sp.axis;
      if (main_fit.distance(x) < 0 || branch_fit.distance(x) < 0)
        throwInput(source, "the torch would reach inside a pipe at " + formatNumber(sp.phi * kRadToDeg) +
                               " deg round the branch: change work_angle_deg or travel_angle_deg");
    }
    if (i + 1 < r.poses.size())
      r.max_step_deg = std::max(r.max_step_deg, angleBetweenDeg(sp.axis, r.poses[i + 1].axis));
    // Seed 001 Eqs. 15-16 against the model curve and its own torch axis.
    const Vector3d m = curve.point(sp.phi);
    pos_sq += (sp.seam - m).squaredNorm();
    Vector3d model_axis;
    if (torchAt(curve.tangent(sp.phi), curve.mainNormal(sp.phi), curve.branchNormal(sp.phi), work, travel,
                model_axis)) {
      const double e = angleBetweenDeg(sp.axis, model_axis) * kDegToRad;
      att_sq += e * e;
      r.attitude_max_rad = std::max(r.attitude_max_rad, e);
    }
  }
  r.position_rms_mm = std::sqrt(pos_sq / double(r.poses.size()));
  r.attitude_rms_rad = std::sqrt(att_sq / double(r.poses.size()));
  if (r.max_step_deg > max_step * 1.0001)
    r.warnings.push_back("the torch axis turns by up to " + formatNumber(r.max_step_deg) +
                         " deg between neighbouring poses, more than max_step_deg = " + formatNumber(max_step));
  r.timing_ms["path"] = msSince(t0);
  r.timing_ms["total"] = msSince(t_all);
  progress.setProgress(1.0);
  return r;
}

namespace {
json jv(const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json pipeJson(const SaddlePipeFit& f) {
  return {{"point", jv(f.pipe.point)},
          {"axis", jv(f.pipe.axis)},
          {"radius_mm", f.pipe.radius_mm},
          {"inliers", f.inliers},
          {"rms_mm", f.rms_mm}};
}
}  // namespace

json saddleResultToJson(const SaddleResult& r) {
  json j;
  j["method"] = r.method;
  j["pipes"] = json::array({pipeJson(r.main), pipeJson(r.branch)});
  j["pipes"][0]["role"] = "main";
  j["pipes"][1]["role"] = "branch";
  j["kind"] = pipeKindName(r.kind);
  j["axis_angle_deg"] = r.curve.axisAngleDeg();
  j["offset_mm"] = r.curve.offsetMm();
  j["curve_length_mm"] = r.length_mm;
  j["seam_rms_mm"] = r.seam_rms_mm;
  j["seen_fraction"] = r.seen_fraction;
  j["poses"] = r.poses.size();
  j["key_frames"] = std::count_if(r.poses.begin(), r.poses.end(), [](const SaddlePose& s) { return s.key; });
  j["max_step_deg"] = r.max_step_deg;
  j["position_rms_mm"] = r.position_rms_mm;
  j["attitude_rms_rad"] = r.attitude_rms_rad;
  j["attitude_max_rad"] = r.attitude_max_rad;
  j["warnings"] = r.warnings;
  j["timing_ms"] = r.timing_ms;
  return j;
}

Plan saddlePlan(const SaddleResult& r, const json& params, const PlanFrame& frame) {
  const json p = validateParams(saddlePlannerDecl(), params.is_null() ? json::object() : params, "saddle");
  Plan plan;
  plan.frame_name = kCameraFrameName;
  plan.tool_name = "torch";
  PlanWeld w;
  w.id = "saddle_1";
  w.process = WeldProcess::Arc;
  w.speed_mm_s = p["speed_mm_s"].get<double>();
  for (const auto& sp : r.poses) w.poses.push_back(sp.pose);
  plan.welds.push_back(std::move(w));
  return placePlan(plan, frame);
}

}  // namespace wb
