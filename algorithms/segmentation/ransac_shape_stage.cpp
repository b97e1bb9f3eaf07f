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

#include "algorithms/core/math_constants.h"
#include "algorithms/filters/stage_support.h"
#include "algorithms/geometry/circle_model.h"
#include "algorithms/geometry/cone_model.h"
#include "algorithms/geometry/cylinder_model.h"
#include "algorithms/geometry/line_model.h"
#include "algorithms/geometry/ransac.h"
#include "algorithms/geometry/sphere_model.h"
#include "algorithms/segmentation/ransac_params.h"

namespace wb {

namespace {

using geometry::Cone;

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
      return geometry::lineDistance<float>(w, m.a);
    case ShapeKind::Cylinder:
      return geometry::cylinderDistance<float>(w, m.a, m.r);
    case ShapeKind::Sphere:
      return geometry::sphereDistance<float>(w, m.r);
    case ShapeKind::Circle:
      return geometry::circleDistance<float>(w, m.a, m.r);
    case ShapeKind::Cone: {
      float d = 0, slant = 0;
      geometry::coneDistanceSlant<float>(w, m.a, m.cos_half, m.sin_half, d, slant);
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

// The geometry models (algorithms/geometry) of a ShapeModel and back.
geometry::LineModel lineOf(const ShapeModel& m) { return {m.centre, m.axis}; }
geometry::CircleModel circleOf(const ShapeModel& m) { return {m.centre, m.axis, m.radius}; }
geometry::SphereModel sphereOf(const ShapeModel& m) { return {m.centre, m.radius}; }
geometry::CylinderModel cylinderOf(const ShapeModel& m) { return {m.centre, m.axis, m.radius}; }
void assign(const geometry::LineModel& l, ShapeModel& m) { m.centre = l.point, m.axis = l.direction; }
void assign(const geometry::CircleModel& c, ShapeModel& m) {
  m.centre = c.centre, m.axis = c.normal, m.radius = c.radius;
}
void assign(const geometry::SphereModel& s, ShapeModel& m) { m.centre = s.centre, m.radius = s.radius; }
void assign(const geometry::CylinderModel& c, ShapeModel& m) {
  m.centre = c.point, m.axis = c.direction, m.radius = c.radius;
}
void assign(const Cone& c, ShapeModel& m) { m.centre = c.apex, m.axis = c.axis, m.half_angle_deg = c.half_angle_deg; }

// The minimal-sample solver of `kind` (normals for cylinders and cones);
// false for a degenerate sample.
bool solve(ShapeKind kind, const Eigen::Vector3d* p, const Eigen::Vector3d* n, ShapeModel& m) {
  bool ok = false;
  switch (kind) {
    case ShapeKind::Line: {
      geometry::LineModel l;
      ok = geometry::lineFromPoints(p[0], p[1], l);
      assign(l, m);
      break;
    }
    case ShapeKind::Circle: {
      geometry::CircleModel c;
      ok = geometry::circleFromPoints(p, c);
      assign(c, m);
      break;
    }
    case ShapeKind::Sphere: {
      geometry::SphereModel s;
      ok = geometry::sphereFromPoints(p, s);
      assign(s, m);
      break;
    }
    case ShapeKind::Cylinder: {
      geometry::CylinderModel c;
      ok = geometry::cylinderFromOrientedPair(p, n, c);
      assign(c, m);
      break;
    }
    case ShapeKind::Cone: {
      Cone c;
      ok = geometry::coneFromOrientedTriple(p, n, c);
      assign(c, m);
      ok = ok && m.centre.allFinite() && m.axis.allFinite() && std::isfinite(m.half_angle_deg);
      break;
    }
  }
  return ok;
}

// Least-squares refit of `m` to the points (double, relative to the origin).
bool refit(ShapeKind kind, const std::vector<Eigen::Vector3d>& pts, ShapeModel& m) {
  if (pts.size() < minimalPoints(kind)) return false;
  bool ok = false;
  switch (kind) {
    case ShapeKind::Line: {
      geometry::LineModel l = lineOf(m);
      ok = geometry::refitLine(pts, l);
      assign(l, m);
      break;
    }
    case ShapeKind::Circle: {
      geometry::CircleModel c = circleOf(m);
      ok = geometry::refitCircle(pts, c);
      assign(c, m);
      break;
    }
    case ShapeKind::Sphere: {
      geometry::SphereModel s = sphereOf(m);
      ok = geometry::refitSphere(pts, s);
      assign(s, m);
      break;
    }
    case ShapeKind::Cylinder: {
      geometry::CylinderModel c = cylinderOf(m);
      geometry::refitCylinder(pts, c, false);
      c.radius = std::fabs(c.radius);
      assign(c, m);
      ok = true;
      break;
    }
    case ShapeKind::Cone: {
      Cone c = coneOf(m);
      ok = geometry::refitCone(pts, c);
      assign(c, m);
      break;
    }
  }
  return ok && m.centre.allFinite() && m.axis.allFinite() && std::isfinite(m.radius);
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
  geometry::RansacRng rng;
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
    std::vector<std::uint32_t> subset = geometry::drawSubset(rng, na, m);
    for (auto& j : subset) j = active[j];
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

    geometry::RansacOptions ro;
    ro.maxIterations = opt.max_iterations;
    ro.confidence = opt.confidence;
    ro.sampleSize = k;
    ro.candidates = opt.candidates;
    ro.cancelMask = 63;
    const auto search = geometry::Ransac<ShapeModel>(ro).search(
        rng, m,
        [&](geometry::RansacRng& r, auto&& emit) {
          std::uint32_t pick[4];
          if (!geometry::drawSample(r, m, k, pick)) return;
          Eigen::Vector3d p[4], nrm[3];
          for (int q = 0; q < k; ++q) p[q] = P[subset[pick[q]]].cast<double>();
          if (needsNormals(kind)) {
            for (int q = 0; q < k; ++q) {
              nrm[q] = subsetNormals[pick[q]];
              if (nrm[q].isZero()) {
                ++no_normal;
                return;
              }
            }
          }
          ShapeModel model;
          model.kind = kind;
          if (!solve(kind, p, nrm, model)) {
            ++degenerate;
            return;
          }
          if (!radiusOk(model)) {
            ++out_of_range;
            return;
          }
          emit(model);
        },
        [&](const ShapeModel& model, double) {
          const Local lm = toLocal(model);
          std::size_t score = 0;
          for (std::size_t s = 0; s < m; ++s) score += std::fabs(distanceOf(kind, lm, P[subset[s]])) <= t;
          return geometry::RansacScore{double(score), score};
        },
        progress);
    if (search.empty()) fail();
    const int it = search.iterations;

    // Re-score the best few on every active point.
    std::vector<std::size_t> full;
    for (const auto& c : search.best) {
      const Local lm = toLocal(c.model);
      std::size_t score = 0;
      for (std::uint32_t j : active) score += std::fabs(distanceOf(kind, lm, P[j])) <= t;
      full.push_back(score);
    }
    ShapeModel model = search.best[geometry::bestOf(full)].model;
    progress.checkCancelled();

    // Refine on the inliers (at most ~20000, an even stride, for the LM
    // rounds); each refit can admit new inliers.
    std::vector<Eigen::Vector3d> in;
    geometry::refine(model, opt.refine_iterations, [&](const ShapeModel& current, ShapeModel& refined) {
      const Local lm = toLocal(current);
      in.clear();
      for (std::uint32_t j : active)
        if (std::fabs(distanceOf(kind, lm, P[j])) <= t) in.push_back(P[j].cast<double>());
      if (in.size() > 20000) {
        const std::size_t stride = (in.size() + 19999) / 20000;
        std::size_t w = 0;
        for (std::size_t q = 0; q < in.size(); q += stride) in[w++] = in[q];
        in.resize(w);
      }
      if (!refit(kind, in, refined) || !radiusOk(refined)) return geometry::RefitStep::Stop;
      progress.checkCancelled();
      return geometry::RefitStep::Continue;
    });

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
  switch (kind) {
    case ShapeKind::Line:
      return lineOf(*this).distance(p);
    case ShapeKind::Cylinder:
      return cylinderOf(*this).distance(p);
    case ShapeKind::Sphere:
      return sphereOf(*this).distance(p);
    case ShapeKind::Circle:
      return circleOf(*this).distance(p);
    case ShapeKind::Cone:
      return coneOf(*this).distance(p);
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
  geometry::fitInRow(models, [&](int q) {
    if (q > 0 && active.size() < std::max(opt.min_inliers, minimalPoints(kind))) return false;
    const ShapeFit fit = fitter.fitOne(active);
    if (q > 0 && fit.inliers < std::max<std::size_t>(opt.min_inliers, 1)) return false;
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
    return true;
  });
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
    const ShapeFitOptions kApi;  // the defaults fitShapes' callers get, shared where the stage agrees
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
                             .byDefault(kApi.min_radius_mm)
                             .help(QT_TRANSLATE_NOOP("wb::Params", "Models with a smaller radius are rejected.")));
      d.params.push_back(Param::real("max_radius_mm")
                             .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum radius"))
                             .unit("mm")
                             .range(0, 1e5, Bound::Exclusive)
                             .step(1)
                             .byDefault(1000.0)  // tighter than the API's 1e6: a stage in a recipe rejects absurd radii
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
                             .byDefault(kApi.min_half_angle_deg)
                             .help(QT_TRANSLATE_NOOP("wb::Params",
                                                     "Cones with a smaller half-angle are rejected (near 0 a cone is a "
                                                     "cylinder).")));
      d.params.push_back(Param::real("max_half_angle_deg")
                             .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum half-angle"))
                             .unit("deg")
                             .range(0.5, 89.5)
                             .step(1)
                             .byDefault(kApi.max_half_angle_deg)
                             .help(QT_TRANSLATE_NOOP("wb::Params",
                                                     "Cones with a larger half-angle are rejected (near 90 a cone is a "
                                                     "plane).")));
    }
    if (needsNormals(kind))
      d.params.push_back(
          Param::integer("normal_neighbours")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Normal neighbours"))
              .range(3, 1000)
              .byDefault(kApi.normal_neighbours)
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
  const RansacParams shared = readRansacParams(params);
  ShapeFitOptions opt;
  opt.distance_mm = shared.distance_mm;
  opt.max_iterations = shared.max_iterations;
  opt.seed = std::uint64_t(shared.seed);
  opt.max_models = shared.max_models;
  opt.min_inliers = std::size_t(shared.min_inliers);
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
  const bool keep_inliers = shared.keep == "inliers";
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
