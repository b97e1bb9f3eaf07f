#include "algorithms/segmentation/ransac_plane_stage.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "algorithms/filters/stage_support.h"
#include "algorithms/geometry/plane_model.h"
#include "algorithms/geometry/ransac.h"
#include "algorithms/segmentation/ransac_params.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wb {

const StageDecl& RansacPlaneStage::decl() const {
  static const StageDecl d = [] {
    StageDecl s;
    s.type = "ransac_plane";
    s.label = QT_TRANSLATE_NOOP("wb::Params", "RANSAC plane");
    s.help = QT_TRANSLATE_NOOP("wb::Params", "Finds the dominant plane and keeps its inliers or the other points.");
    s.params = ransacParams(1.0);
    s.params.push_back(
        Param::choice("method", {"fast", "pcl"})
            .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
            .help(QT_TRANSLATE_NOOP("wb::Params",
                                    "fast: subset scoring, early stop and least-squares refinement; "
                                    "pcl: pcl::SACSegmentation as the papers use it (for comparison).")));
    s.params.push_back(Param::vector3("viewpoint")
                           .label(QT_TRANSLATE_NOOP("wb::Params", "Viewpoint"))
                           .unit("mm")
                           .range(-1e6, 1e6)
                           .step(1)
                           .byDefault({0.0, 0.0, 0.0})
                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                   "The plane's normal points towards this side (the camera), so "
                                                   "distances are signed.")));
    return s;
  }();
  return d;
}

namespace {

// Full passes over the input run in fixed chunks whose partial results are
// combined in chunk order, so the answer does not depend on the thread count.
constexpr std::size_t kChunk = 1u << 16;

template <typename Body>
void forChunks(std::size_t n, Progress& progress, Body&& body) {
  const std::ptrdiff_t chunks = std::ptrdiff_t((n + kChunk - 1) / kChunk);
  progress.checkCancelled();
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t c = 0; c < chunks; ++c)
    body(std::size_t(c), std::size_t(c) * kChunk, std::min(n, (c + 1) * kChunk));
  progress.checkCancelled();
}

// Calls f(j, x, y, z) for input positions [begin, end), coordinates relative to c0.
template <typename F>
inline void visit(const InputPoints& input, const Eigen::Vector3f& c0, std::size_t begin, std::size_t end, F&& f) {
  const auto& pts = *input.cloud().points;
  const Indices* idx = input.indices();
  if (idx) {
    for (std::size_t j = begin; j < end; ++j) {
      const auto& p = pts[(*idx)[j]];
      f(j, p.x - c0.x(), p.y - c0.y(), p.z - c0.z());
    }
  } else {
    for (std::size_t j = begin; j < end; ++j) {
      const auto& p = pts[j];
      f(j, p.x - c0.x(), p.y - c0.y(), p.z - c0.z());
    }
  }
}

// Plane (n, d) in coordinates relative to c0.
struct LocalPlane {
  Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
  float d = 0;
};

// Inliers of each of several planes in one pass over all points.
std::vector<std::size_t> countInliers(const InputPoints& input, const Eigen::Vector3f& c0,
                                      const std::vector<LocalPlane>& planes, float t, Progress& progress) {
  const std::size_t n = input.size(), np = planes.size();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::size_t> partial(chunks * np, 0);
  forChunks(n, progress, [&](std::size_t c, std::size_t b, std::size_t e) {
    for (std::size_t q = 0; q < np; ++q) {
      const LocalPlane& pl = planes[q];
      std::size_t cnt = 0;
      visit(input, c0, b, e, [&](std::size_t, float x, float y, float z) {
        cnt += std::fabs(pl.n.x() * x + pl.n.y() * y + pl.n.z() * z + pl.d) <= t;
      });
      partial[c * np + q] = cnt;
    }
  });
  std::vector<std::size_t> total(np, 0);
  for (std::size_t c = 0; c < chunks; ++c)
    for (std::size_t q = 0; q < np; ++q) total[q] += partial[c * np + q];
  return total;
}

using geometry::PlaneMoments;

// Moments of the inliers of `pl` (relative to c0).
PlaneMoments inlierMoments(const InputPoints& input, const Eigen::Vector3f& c0, const LocalPlane& pl, float t,
                           Progress& progress) {
  const std::size_t n = input.size();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<PlaneMoments> partial(chunks);
  forChunks(n, progress, [&](std::size_t c, std::size_t b, std::size_t e) {
    // Per-chunk sums in double: 2^16 points of |coordinate| < 1e6 mm lose nothing that matters.
    double cnt = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0, sd = 0;
    visit(input, c0, b, e, [&](std::size_t, float x, float y, float z) {
      const float dist = pl.n.x() * x + pl.n.y() * y + pl.n.z() * z + pl.d;
      if (std::fabs(dist) > t) return;
      const double X = x, Y = y, Z = z;
      cnt += 1;
      sx += X, sy += Y, sz += Z;
      sxx += X * X, sxy += X * Y, sxz += X * Z, syy += Y * Y, syz += Y * Z, szz += Z * Z;
      sd += double(dist) * dist;
    });
    PlaneMoments& m = partial[c];
    m.count = cnt;
    m.sum = Eigen::Vector3d(sx, sy, sz);
    m.outer << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
    m.sqDist = sd;
  });
  PlaneMoments total;
  for (const auto& m : partial) total.merge(m);
  return total;
}

// Least-squares plane (PCA) of the moments; false when degenerate.
bool planeOfMoments(const PlaneMoments& m, LocalPlane& out) {
  geometry::PlaneModel pl;
  if (!geometry::planeFromMoments(m, pl)) return false;
  out.n = pl.n.cast<float>();
  out.d = float(pl.d);
  return true;
}

// Plane in cloud coordinates, oriented with the viewpoint on the positive side.
Eigen::Vector4d toCloudPlane(const LocalPlane& pl, const Eigen::Vector3f& c0, const Eigen::Vector3d& viewpoint) {
  const Eigen::Vector3d nrm = pl.n.cast<double>().normalized();
  double d = double(pl.d) - nrm.dot(c0.cast<double>());
  Eigen::Vector4d plane(nrm.x(), nrm.y(), nrm.z(), d);
  if (nrm.dot(viewpoint) + d < 0) plane = -plane;
  return plane;
}

[[noreturn]] void throwDegenerate(const Cloud& cloud) {
  throwInput(cloud.source,
             "ransac_plane: the input points are collinear or coincident; no plane can be fitted through them");
}

}  // namespace

PlaneFit fitPlaneFast(const InputPoints& input, const PlaneFitOptions& opt, Progress& progress) {
  const Cloud& cloud = input.cloud();
  const std::size_t n = input.size();
  const auto& pts = *cloud.points;
  const float t = static_cast<float>(opt.distance_mm);
  geometry::RansacRng rng(opt.seed);

  // The fixed scoring subset, as structure-of-arrays relative to its first
  // point so that float arithmetic stays accurate far from the origin.
  const std::size_t m = std::min<std::size_t>(n, std::size_t(std::max(opt.sample_size, 3)));
  std::vector<float> sx(m), sy(m), sz(m);
  const Eigen::Vector3f c0 = pts[input[m == n ? 0 : geometry::drawIndex(rng, n)]].getVector3fMap();
  const std::vector<std::uint32_t> subset = geometry::drawSubset(rng, n, m);
  for (std::size_t s = 0; s < m; ++s) {
    const auto& p = pts[input[subset[s]]];
    sx[s] = p.x - c0.x();
    sy[s] = p.y - c0.y();
    sz[s] = p.z - c0.z();
  }

  geometry::RansacOptions ro;
  ro.maxIterations = opt.max_iterations;
  ro.confidence = opt.confidence;
  ro.sampleSize = 3;
  ro.candidates = opt.candidates;
  const auto search = geometry::Ransac<LocalPlane>(ro).search(
      rng, m,
      [&](geometry::RansacRng& r, auto&& emit) {
        std::uint32_t i[3];
        if (!geometry::drawSample(r, m, 3, i)) return;
        const Eigen::Vector3d pa(sx[i[0]], sy[i[0]], sz[i[0]]), pb(sx[i[1]], sy[i[1]], sz[i[1]]),
            pc(sx[i[2]], sy[i[2]], sz[i[2]]);
        geometry::PlaneModel pl;
        if (!geometry::planeFromPoints(pa, pb, pc, pl)) return;  // collinear sample
        emit(LocalPlane{pl.n.cast<float>(), float(pl.d)});
      },
      [&](const LocalPlane& pl, double) {
        std::size_t score = 0;
        const float a0 = pl.n.x(), a1 = pl.n.y(), a2 = pl.n.z(), a3 = pl.d;
        for (std::size_t s = 0; s < m; ++s) score += std::fabs(a0 * sx[s] + a1 * sy[s] + a2 * sz[s] + a3) <= t;
        return geometry::RansacScore{double(score), score};
      },
      progress);
  if (search.empty()) throwDegenerate(cloud);
  progress.setProgress(0.3);

  // Re-score the best few on every point.
  std::vector<LocalPlane> planes;
  for (const auto& c : search.best) planes.push_back(c.model);
  LocalPlane plane = planes[geometry::bestOf(countInliers(input, c0, planes, t, progress))];
  progress.setProgress(0.5);

  // Least-squares refinement on all inliers; each refit can admit new inliers.
  PlaneMoments mom;
  geometry::refine(plane, opt.refine_iterations, [&](const LocalPlane& current, LocalPlane& refined) {
    mom = inlierMoments(input, c0, current, t, progress);
    if (!planeOfMoments(mom, refined)) return geometry::RefitStep::Stop;
    if (refined.n.dot(current.n) < 0) refined.n = -refined.n, refined.d = -refined.d;
    const bool settled = (refined.n - current.n).norm() < 1e-7f && std::fabs(refined.d - current.d) < 1e-6f;
    return settled ? geometry::RefitStep::Converged : geometry::RefitStep::Continue;
  });
  // Inliers and their RMS for the final plane.
  mom = inlierMoments(input, c0, plane, t, progress);
  PlaneFit fit;
  fit.plane = toCloudPlane(plane, c0, opt.viewpoint);
  fit.inliers = std::size_t(mom.count);
  fit.rms_mm = mom.count > 0 ? std::sqrt(mom.sqDist / mom.count) : 0.0;
  fit.iterations = search.iterations;
  progress.setProgress(0.9);
  return fit;
}

PlaneFit fitPlanePcl(const InputPoints& input, const PlaneFitOptions& opt, Progress& progress) {
  const Cloud& cloud = input.cloud();
  progress.checkCancelled();
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(opt.distance_mm);
  seg.setMaxIterations(opt.max_iterations);
  seg.setInputCloud(cloud.points);
  if (auto idx = stage_support::borrowIndices(input)) seg.setIndices(idx);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  progress.checkCancelled();
  if (coefficients.values.size() != 4 || inliers.indices.size() < 3) throwDegenerate(cloud);
  LocalPlane pl;
  Eigen::Vector3d nrm(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  if (!(nrm.norm() > 0)) throwDegenerate(cloud);
  const double d = coefficients.values[3] / nrm.norm();
  nrm.normalize();
  // Same inlier statistics as the fast path, from the plane PCL returned.
  const Eigen::Vector3f c0 = (*cloud.points)[input[0]].getVector3fMap();
  pl.n = nrm.cast<float>();
  pl.d = float(d + nrm.dot(c0.cast<double>()));
  const PlaneMoments mom = inlierMoments(input, c0, pl, float(opt.distance_mm), progress);
  PlaneFit fit;
  fit.plane = toCloudPlane(pl, c0, opt.viewpoint);
  fit.inliers = std::size_t(mom.count);
  fit.rms_mm = mom.count > 0 ? std::sqrt(mom.sqDist / mom.count) : 0.0;
  fit.iterations = opt.max_iterations;  // PCL does not report how many it drew
  return fit;
}

StageResult RansacPlaneStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  requirePoints(input, "ransac_plane", 3);
  if (input.size() >= (std::size_t(1) << 31))
    throwInput(cloud.source, "ransac_plane: more than 2^31 input points are not supported");
  const RansacParams shared = readRansacParams(params);
  PlaneFitOptions opt;
  opt.distance_mm = shared.distance_mm;
  opt.max_iterations = shared.max_iterations;
  opt.seed = std::uint64_t(shared.seed);
  opt.viewpoint = vec3(params["viewpoint"]);
  const bool use_pcl = params["method"] == "pcl";
  const int max_models = shared.max_models;
  const std::size_t min_inliers = std::max<std::size_t>(std::size_t(shared.min_inliers), 3);
  auto fitOn = [&](const InputPoints& points) {
    return use_pcl ? fitPlanePcl(points, opt, progress) : fitPlaneFast(points, opt, progress);
  };

  // Planes one after another, each fitted to the points the earlier ones
  // left (a table, then the faces of the part on it). A point
  // belongs to the first plane it lies within distance_mm of; its scalar is
  // the signed distance to that plane, or to the nearest one when it
  // belongs to none. One plane is the first round alone.
  StageResult r;
  const std::size_t n = input.size();
  const Eigen::Vector3f c0 = (*cloud.points)[input[0]].getVector3fMap();
  const float t = float(opt.distance_mm);
  // Labels and the second distance array only when there can be several
  // planes: for one, membership is |scalar| <= t (no 4 bytes a point more to
  // fault in and walk, which would double the stage's time on a 2.6 M scan).
  const bool several = max_models > 1;
  std::vector<int> labels(several ? n : 0, -1);
  std::vector<float> d(several ? n : 0);
  std::vector<PlaneFit> fits;
  std::vector<std::size_t> counts;
  Indices active;  // cloud indices of the points no plane has taken yet (from the second round)
  r.scalar.resize(n);
  int iterations = 0;
  geometry::fitInRow(max_models, [&](int q) {
    if (q > 0 && active.size() < min_inliers) return false;
    const PlaneFit fit = q == 0 ? fitOn(input) : fitOn(InputPoints(cloud, &active));
    if (q > 0 && fit.inliers < min_inliers) return false;
    iterations += fit.iterations;
    // Signed distances of every input point to this plane (the first
    // plane's straight into the scalar: one plane costs one pass).
    std::vector<float>& dq = q == 0 ? r.scalar : d;
    const Eigen::Vector3f nf = fit.plane.head<3>().cast<float>();
    const float df = float(fit.plane[3] + fit.plane.head<3>().dot(c0.cast<double>()));
    forChunks(n, progress, [&](std::size_t, std::size_t b, std::size_t e) {
      visit(input, c0, b, e,
            [&](std::size_t j, float x, float y, float z) { dq[j] = nf.x() * x + nf.y() * y + nf.z() * z + df; });
    });
    std::size_t count = 0;  // counted here so that it matches the mask exactly
    if (several) {
      active.clear();
      for (std::size_t j = 0; j < n; ++j) {
        if (labels[j] < 0 && std::fabs(dq[j]) <= t) labels[j] = q, ++count;
        if (labels[j] < 0) active.push_back(input[j]);
        if (q > 0 && (labels[j] == q || (labels[j] < 0 && std::fabs(d[j]) < std::fabs(r.scalar[j]))))
          r.scalar[j] = d[j];
      }
    }
    fits.push_back(fit);
    counts.push_back(count);
    progress.setProgress(double(q + 1) / double(max_models));
    return true;
  });
  r.scalar_name = "distance_mm";
  const bool keep_inliers = shared.keep == "inliers";
  std::size_t inliers = 0;
  if (!several) r.kept.reserve(keep_inliers ? fits[0].inliers : n - std::min(n, fits[0].inliers));
  for (std::size_t j = 0; j < n; ++j) {
    const bool in = several ? labels[j] >= 0 : std::fabs(r.scalar[j]) <= t;
    inliers += in;
    if (in == keep_inliers) r.kept.push_back(input[j]);
  }
  auto planeJson = [](const PlaneFit& f) { return nlohmann::json{f.plane[0], f.plane[1], f.plane[2], f.plane[3]}; };
  // "plane" and "rms_mm" are the first (dominant) plane's; "inliers" counts
  // the mask's inliers (every plane's). With several, "planes" lists each.
  r.model = {{"plane", planeJson(fits[0])}, {"inliers", inliers}, {"rms_mm", fits[0].rms_mm}};
  r.diagnostics = {{"method", use_pcl ? "pcl" : "fast"}, {"iterations", iterations}, {"outliers", n - inliers}};
  if (several) {
    nlohmann::json planes = nlohmann::json::array();
    for (std::size_t q = 0; q < fits.size(); ++q)
      planes.push_back({{"plane", planeJson(fits[q])}, {"inliers", counts[q]}, {"rms_mm", fits[q].rms_mm}});
    r.model["planes"] = planes;
    r.diagnostics["models"] = fits.size();
    r.labels = std::move(labels);
  }
  return r;
}

}  // namespace wb
