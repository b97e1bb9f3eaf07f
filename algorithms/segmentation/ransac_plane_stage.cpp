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
#include "algorithms/segmentation/ransac_params.h"
#include "algorithms/segmentation/ransac_rng.h"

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

struct Moments {
  double count = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();  // sum of p p^T (upper triangle used)
  double sq_dist = 0;                               // sum of squared distances to the scoring plane
};

// Moments of the inliers of `pl` (relative to c0).
Moments inlierMoments(const InputPoints& input, const Eigen::Vector3f& c0, const LocalPlane& pl, float t,
                      Progress& progress) {
  const std::size_t n = input.size();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<Moments> partial(chunks);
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
    Moments& m = partial[c];
    m.count = cnt;
    m.sum = Eigen::Vector3d(sx, sy, sz);
    m.outer << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
    m.sq_dist = sd;
  });
  Moments total;
  for (const auto& m : partial) {
    total.count += m.count;
    total.sum += m.sum;
    total.outer += m.outer;
    total.sq_dist += m.sq_dist;
  }
  return total;
}

// Least-squares plane (PCA) of the moments; false when degenerate.
bool planeOfMoments(const Moments& m, LocalPlane& out) {
  if (m.count < 3) return false;
  const Eigen::Vector3d mean = m.sum / m.count;
  const Eigen::Matrix3d cov = m.outer / m.count - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return false;
  const Eigen::Vector3d nrm = es.eigenvectors().col(0);  // smallest eigenvalue first
  if (!nrm.allFinite() || es.eigenvalues()(1) <= 0) return false;
  out.n = nrm.normalized().cast<float>();
  out.d = float(-nrm.normalized().dot(mean));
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
  RansacRng rng(opt.seed);

  // The fixed scoring subset, as structure-of-arrays relative to its first
  // point so that float arithmetic stays accurate far from the origin.
  const std::size_t m = std::min<std::size_t>(n, std::size_t(std::max(opt.sample_size, 3)));
  std::vector<float> sx(m), sy(m), sz(m);
  const Eigen::Vector3f c0 = pts[input[m == n ? 0 : rng.below(std::uint32_t(n))]].getVector3fMap();
  for (std::size_t s = 0; s < m; ++s) {
    const auto& p = pts[input[m == n ? s : rng.below(std::uint32_t(n))]];
    sx[s] = p.x - c0.x();
    sy[s] = p.y - c0.y();
    sz[s] = p.z - c0.z();
  }

  struct Candidate {
    LocalPlane plane;
    std::size_t score = 0;
  };
  const std::size_t keep = std::size_t(std::max(opt.candidates, 1));
  std::vector<Candidate> best;  // descending score
  const double log_fail = std::log(1.0 - std::clamp(opt.confidence, 0.5, 0.999999));
  long long needed = opt.max_iterations;
  int it = 0;
  for (; it < needed; ++it) {
    if ((it & 255) == 0) progress.checkCancelled();
    const std::uint32_t a = rng.below(std::uint32_t(m));
    std::uint32_t b = rng.below(std::uint32_t(m)), c = rng.below(std::uint32_t(m));
    if (a == b || a == c || b == c) continue;
    const Eigen::Vector3d pa(sx[a], sy[a], sz[a]), pb(sx[b], sy[b], sz[b]), pc(sx[c], sy[c], sz[c]);
    const Eigen::Vector3d u = pb - pa, v = pc - pa;
    const Eigen::Vector3d nrm = u.cross(v);
    const double len = nrm.norm();
    if (!(len > 1e-9 * u.norm() * v.norm()) || len == 0) continue;  // collinear sample
    LocalPlane pl;
    pl.n = (nrm / len).cast<float>();
    pl.d = float(-(nrm / len).dot(pa));
    std::size_t score = 0;
    const float a0 = pl.n.x(), a1 = pl.n.y(), a2 = pl.n.z(), a3 = pl.d;
    for (std::size_t s = 0; s < m; ++s) score += std::fabs(a0 * sx[s] + a1 * sy[s] + a2 * sz[s] + a3) <= t;
    if (best.size() == keep && score <= best.back().score) continue;
    auto pos = std::find_if(best.begin(), best.end(), [&](const Candidate& q) { return q.score < score; });
    const bool new_best = pos == best.begin();
    best.insert(pos, Candidate{pl, score});
    if (best.size() > keep) best.pop_back();
    if (new_best) {
      // Standard RANSAC bound: iterations for `confidence` of one all-inlier sample.
      const double w = double(score) / double(m);
      const double p_good = w * w * w;
      if (p_good >= 1.0)
        needed = std::min<long long>(needed, it + 1);
      else if (p_good > 0)
        needed = std::min<long long>(opt.max_iterations, (long long)std::ceil(log_fail / std::log1p(-p_good)));
    }
  }
  if (best.empty()) throwDegenerate(cloud);
  progress.setProgress(0.3);

  // Re-score the best few on every point.
  std::vector<LocalPlane> planes;
  for (const auto& c : best) planes.push_back(c.plane);
  const std::vector<std::size_t> full = countInliers(input, c0, planes, t, progress);
  const std::size_t pick = std::size_t(std::max_element(full.begin(), full.end()) - full.begin());
  LocalPlane plane = planes[pick];
  progress.setProgress(0.5);

  // Least-squares refinement on all inliers; each refit can admit new inliers.
  Moments mom;
  for (int r = 0; r < opt.refine_iterations; ++r) {
    mom = inlierMoments(input, c0, plane, t, progress);
    LocalPlane refined;
    if (!planeOfMoments(mom, refined)) break;
    if (refined.n.dot(plane.n) < 0) refined.n = -refined.n, refined.d = -refined.d;
    const bool settled = (refined.n - plane.n).norm() < 1e-7f && std::fabs(refined.d - plane.d) < 1e-6f;
    plane = refined;
    if (settled) break;
  }
  // Inliers and their RMS for the final plane.
  mom = inlierMoments(input, c0, plane, t, progress);
  PlaneFit fit;
  fit.plane = toCloudPlane(plane, c0, opt.viewpoint);
  fit.inliers = std::size_t(mom.count);
  fit.rms_mm = mom.count > 0 ? std::sqrt(mom.sq_dist / mom.count) : 0.0;
  fit.iterations = it;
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
  const Moments mom = inlierMoments(input, c0, pl, float(opt.distance_mm), progress);
  PlaneFit fit;
  fit.plane = toCloudPlane(pl, c0, opt.viewpoint);
  fit.inliers = std::size_t(mom.count);
  fit.rms_mm = mom.count > 0 ? std::sqrt(mom.sq_dist / mom.count) : 0.0;
  fit.iterations = opt.max_iterations;  // PCL does not report how many it drew
  return fit;
}

StageResult RansacPlaneStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  requirePoints(input, "ransac_plane", 3);
  if (input.size() >= (std::size_t(1) << 31))
    throwInput(cloud.source, "ransac_plane: more than 2^31 input points are not supported");
  PlaneFitOptions opt;
  opt.distance_mm = params["distance_mm"].get<double>();
  opt.max_iterations = params["max_iterations"].get<int>();
  opt.seed = params["seed"].get<std::uint64_t>();
  opt.viewpoint = vec3(params["viewpoint"]);
  const bool use_pcl = params["method"] == "pcl";
  const int max_models = params["max_models"].get<int>();
  const std::size_t min_inliers = std::max<std::size_t>(params["min_inliers"].get<std::size_t>(), 3);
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
  for (int q = 0; q < max_models; ++q) {
    PlaneFit fit;
    if (q == 0) {
      fit = fitOn(input);
    } else {
      if (active.size() < min_inliers) break;
      try {
        fit = fitOn(InputPoints(cloud, &active));
      } catch (const InputError&) {
        break;  // the rest holds no further plane
      }
      if (fit.inliers < min_inliers) break;
    }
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
  }
  r.scalar_name = "distance_mm";
  const bool keep_inliers = params["keep"] == "inliers";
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
