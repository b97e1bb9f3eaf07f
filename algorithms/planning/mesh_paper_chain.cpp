// Seed 000's steel-mesh chain (Geng et al. 2021, §3-4), kept for comparison
// with the default method. Each step as the paper describes it, with PCL's
// classes where the paper used them:
//   3.1 pass-through (x in (-10, 140) in the paper's camera frame),
//   3.2 RANSAC plane, threshold 6, keep the outliers (the background removed),
//   3.3 RANSAC lines, threshold 10, one after the other: each line's inliers
//       are one bar's cloud,
//   4.1 radius outlier removal per bar (2.5 mm, 12 neighbours),
//   4.2 SVD line per bar (through the centroid, along the first singular vector),
//   4.3 common perpendicular MN of the two lines (Eqs. 5-8),
//   4.4 gap D_FN = D_MN - d_up (Eq. 10), P at l_P = (d_up + D_FN/2)/D_MN
//       from M (Eq. 11), E1, F1, G1, H1 (Eqs. 12-17).
// What the paper leaves open and we chose: which bars are upper (the family
// whose lines lie on the camera's side at the crossings), the end of the
// line clustering (a line with under a fifth of the first line's inliers, or
// under min_bar_points), and that a pair crosses only within the lines'
// extents (their outermost points, as the paper's A, B, C, D).
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/core/stopwatch.h"
#include "algorithms/filters/pass_through_stage.h"
#include "algorithms/filters/radius_outlier_stage.h"
#include "algorithms/planning/mesh_planner_internal.h"
#include "algorithms/segmentation/ransac_plane_stage.h"

namespace wb::mesh_detail {

using Eigen::Vector3d;
using nlohmann::json;

namespace {

struct PaperLine {
  Vector3d centroid, direction;
  double t_min = 0, t_max = 0;  // outermost points along the line (the paper's endpoints)
  std::size_t points = 0;
  double rms_mm = 0;
  int family = 0;
  int id = -1;
};

PaperLine svdLine(const Cloud& cloud, const Indices& idx) {
  PaperLine l;
  Vector3d c = Vector3d::Zero();
  for (int i : idx) c += (*cloud.points)[i].getVector3fMap().cast<double>();
  c /= double(idx.size());
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();  // A^T A of Eq. 2; its eigenvectors are V of Eq. 3
  for (int i : idx) {
    const Vector3d w = (*cloud.points)[i].getVector3fMap().cast<double>() - c;
    AtA += w * w.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(AtA);
  l.centroid = c;
  l.direction = es.eigenvectors().col(2).normalized();
  l.t_min = 1e300;
  l.t_max = -1e300;
  double ss = 0;
  for (int i : idx) {
    const Vector3d w = (*cloud.points)[i].getVector3fMap().cast<double>() - c;
    const double t = w.dot(l.direction);
    l.t_min = std::min(l.t_min, t);
    l.t_max = std::max(l.t_max, t);
    ss += (w - t * l.direction).squaredNorm();
  }
  l.points = idx.size();
  l.rms_mm = std::sqrt(ss / double(idx.size()));
  return l;
}

}  // namespace

MeshResult planMeshPaper(const Cloud& cloud, const json& p, Progress& progress) {
  MeshResult r;
  r.method = "paper";
  const std::string src = cloud.source.empty() ? std::string("scan") : cloud.source;
  const double d_up = p["upper_diameter_mm"].get<double>(), d_low = p["lower_diameter_mm"].get<double>();
  if (d_up <= 0 || d_low <= 0)
    throwInput(src,
               "mesh --method paper needs the measured bar diameters (--upper-diameter-mm and "
               "--lower-diameter-mm): its gap is D_MN - d_up");
  const std::size_t min_points = p["min_bar_points"].get<std::size_t>();

  // 3.1 pass-through.
  progress.setStep("pass-through");
  auto t0 = std::chrono::steady_clock::now();
  PassThroughStage pass;
  meshPlannerDecl();  // declares the groups' members (p was validated against it already)
  const MeshPaperGroups& groups = meshPaperGroups();
  const json pass_params = validateParams(pass.decl(), groups.pass.values(p), "mesh --method paper");
  const Indices passed = pass.run(InputPoints(cloud), pass_params, progress).kept;
  r.diagnostics["ms_pass_through"] = msSince(t0);
  r.diagnostics["points_pass_through"] = passed.size();
  if (passed.size() < min_points)
    throwInput(src, "mesh: no bars found: the pass-through " + pass_params["field"].get<std::string>() + " in [" +
                        formatNumber(pass_params["min"].get<double>()) + ", " +
                        formatNumber(pass_params["max"].get<double>()) + "] leaves " + std::to_string(passed.size()) +
                        " points");

  // 3.2 background plane removal.
  progress.setStep("background plane");
  t0 = std::chrono::steady_clock::now();
  RansacPlaneStage ransac;
  json plane_given = groups.plane.values(p);
  plane_given["keep"] = "outliers";
  plane_given["method"] = "pcl";
  const json plane_params = validateParams(ransac.decl(), plane_given, "mesh --method paper");
  const StageResult plane = ransac.run(InputPoints(cloud, &passed), plane_params, progress);
  Indices remaining = plane.kept;
  Eigen::Vector4d pl;
  for (int k = 0; k < 4; ++k) pl(k) = plane.model["plane"][k].get<double>();
  // The bars are on the side of the plane where most of the kept points are.
  std::size_t above = 0;
  for (int i : remaining) above += pl.head<3>().dot((*cloud.points)[i].getVector3fMap().cast<double>()) + pl(3) > 0;
  if (2 * above < remaining.size()) pl = -pl;
  r.background_plane = pl;
  r.up = pl.head<3>().normalized();
  r.diagnostics["ms_plane"] = msSince(t0);
  r.diagnostics["points_above_plane"] = remaining.size();
  if (remaining.size() < min_points)
    throwInput(
        src, "mesh: no bars found: only " + std::to_string(remaining.size()) + " points are off the background plane");

  // 3.3 line clustering.
  progress.setStep("RANSAC line clustering");
  t0 = std::chrono::steady_clock::now();
  std::vector<Indices> clusters;
  std::size_t first = 0;
  while (remaining.size() >= min_points && clusters.size() < 20) {
    progress.checkCancelled();
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_LINE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(p["paper_line_distance_mm"].get<double>());
    seg.setMaxIterations(p["paper_line_iterations"].get<int>());
    seg.setInputCloud(cloud.points);
    seg.setIndices(std::make_shared<Indices>(remaining));
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    seg.segment(inliers, coefficients);
    const std::size_t n = inliers.indices.size();
    if (n < min_points || (first > 0 && 5 * n < first)) break;
    if (first == 0) first = n;
    Indices cluster(inliers.indices.begin(), inliers.indices.end());
    std::sort(cluster.begin(), cluster.end());
    Indices rest;
    rest.reserve(remaining.size() - cluster.size());
    std::set_difference(remaining.begin(), remaining.end(), cluster.begin(), cluster.end(), std::back_inserter(rest));
    remaining.swap(rest);
    clusters.push_back(std::move(cluster));
  }
  r.diagnostics["ms_line_clustering"] = msSince(t0);
  r.diagnostics["clusters"] = clusters.size();

  // 4.1-4.2 radius outlier removal and an SVD line per bar.
  progress.setStep("radius outlier removal and SVD lines");
  t0 = std::chrono::steady_clock::now();
  RadiusOutlierStage radius;
  json radius_given = groups.radius.values(p);
  radius_given["method"] = "pcl";
  const json radius_params = validateParams(radius.decl(), radius_given, "mesh --method paper");
  std::vector<PaperLine> lines;
  for (const auto& c : clusters) {
    const Indices kept = radius.run(InputPoints(cloud, &c), radius_params, progress).kept;
    if (kept.size() < min_points) continue;
    lines.push_back(svdLine(cloud, kept));
  }
  r.diagnostics["ms_radius_svd"] = msSince(t0);
  if (lines.empty()) throwInput(src, "mesh: no bars found: no line cluster survives the radius outlier removal");

  // Two directions: the first line's, and the others more than 45 deg from it.
  for (auto& l : lines) l.family = std::abs(l.direction.dot(lines.front().direction)) > std::cos(M_PI / 4) ? 0 : 1;
  const auto second = std::count_if(lines.begin(), lines.end(), [](const PaperLine& l) { return l.family == 1; });
  if (second == 0)
    throwInput(src, "mesh: the bars are all parallel (" + std::to_string(lines.size()) +
                        " lines in one direction): no crossing to weld");

  // 4.3 common perpendiculars; the family on the camera's side is upper.
  struct Pair {
    int a, b;
    double ta, tb;
  };
  std::vector<Pair> pairs;
  double vote = 0;
  for (int a = 0; a < int(lines.size()); ++a)
    for (int b = 0; b < int(lines.size()); ++b) {
      if (lines[a].family != 0 || lines[b].family != 1) continue;
      double ta, tb;
      if (!commonPerpendicular(lines[a].centroid, lines[a].direction, lines[b].centroid, lines[b].direction, ta, tb))
        continue;
      if (ta < lines[a].t_min || ta > lines[a].t_max || tb < lines[b].t_min || tb > lines[b].t_max) continue;
      pairs.push_back({a, b, ta, tb});
      const Vector3d M = lines[a].centroid + ta * lines[a].direction, N = lines[b].centroid + tb * lines[b].direction;
      vote += (M - N).dot(r.up) > 0 ? 1 : -1;
    }
  if (pairs.empty()) throwInput(src, "mesh: the lines found do not cross within their extents: no crossing to weld");
  const int upper_family = vote >= 0 ? 0 : 1;

  int next_id = 0;
  for (int pass_layer = 0; pass_layer < 2; ++pass_layer)
    for (auto& l : lines) {
      const bool is_upper = l.family == upper_family;
      if (is_upper != (pass_layer == 0)) continue;
      l.id = next_id++;
      MeshBar b;
      b.id = l.id;
      b.layer = is_upper ? "upper" : "lower";
      b.point = l.centroid + 0.5 * (l.t_min + l.t_max) * l.direction;
      b.direction = l.direction;
      b.diameter_mm = is_upper ? d_up : d_low;
      b.length_mm = l.t_max - l.t_min;
      b.points = l.points;
      b.rms_mm = l.rms_mm;
      r.bars.push_back(b);
    }
  // Directions as reported (the weld points depend on their signs); ids stay.
  orderAndNumberBars(r);
  std::vector<Vector3d> dirs(r.bars.size());
  std::vector<int> new_id(lines.size());
  for (std::size_t k = 0; k < lines.size(); ++k)
    for (const auto& b : r.bars)
      if ((b.point - (lines[k].centroid + 0.5 * (lines[k].t_min + lines[k].t_max) * lines[k].direction)).norm() < 1e-9)
        new_id[k] = b.id, dirs[b.id] = b.direction;

  // 4.4 gap and welding points.
  const MeshWeldOptions wo = meshWeldOptions(p);
  for (const auto& pr : pairs) {
    const bool a_upper = lines[pr.a].family == upper_family;
    const PaperLine& up = a_upper ? lines[pr.a] : lines[pr.b];
    const PaperLine& low = a_upper ? lines[pr.b] : lines[pr.a];
    const double tu = a_upper ? pr.ta : pr.tb, tl = a_upper ? pr.tb : pr.ta;
    MeshCrossing c;
    c.upper = new_id[&up - lines.data()];
    c.lower = new_id[&low - lines.data()];
    c.M = up.centroid + tu * up.direction;
    c.N = low.centroid + tl * low.direction;
    const double d_mn = (c.M - c.N).norm();                                // Eq. 9
    c.gap_mm = d_mn - d_up;                                                // Eq. 10
    const double l_p = d_mn > 1e-12 ? (d_up + 0.5 * c.gap_mm) / d_mn : 0;  // Eq. 11
    c.passes = wo.arc_passes;
    meshWeldPoints(c, dirs[c.upper], dirs[c.lower], 0.5 * d_up, 0.5 * d_low, c.M + l_p * (c.N - c.M),
                   wo.spot_max_gap_mm, wo.large_gap_mm, wo.large_gap_passes);
    r.crossings.push_back(c);
  }
  std::sort(r.crossings.begin(), r.crossings.end(), [](const MeshCrossing& a, const MeshCrossing& b) {
    return a.upper != b.upper ? a.upper < b.upper : a.lower < b.lower;
  });
  return r;
}

}  // namespace wb::mesh_detail
