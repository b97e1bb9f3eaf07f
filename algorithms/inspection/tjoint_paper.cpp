// Seed 002's T-joint pipeline as published, kept for comparison with the
// default method (tjoint_inspection.cpp). Its fixed pass-through ranges
// assume the paper's frame: the weld along x, the base across y, z up.
#include <pcl/features/fpfh_omp.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/core/stopwatch.h"
#include "algorithms/features/cloud_spacing.h"
#include "algorithms/features/normals_stage.h"
#include "algorithms/filters/voxel_grid_stage.h"
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/segmentation/ransac_plane_stage.h"
#include "algorithms/segmentation/region_growing_stage.h"

namespace wb {

namespace tjoint_params {
const ParamDecl& paperSliceStep() {
  static const ParamDecl d =
      Param::real("paper_slice_step_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Slice positions"))
          .unit("mm")
          .range(0.01, 1000)
          .byDefault(1.0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Distance between the positions along the weld where the paper's thin slices are "
                                  "taken (it measures at several locations and averages)."));
  return d;
}
}  // namespace tjoint_params

const StageDecl& tjointPaperDecl() {
  static const StageDecl d{
      "tjoint_paper",
      QT_TRANSLATE_NOOP("wb::Params", "T-joint inspection, region growing and FPFH"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "Seed 002's pipeline with its published values: pass-through, 1 mm voxel grid, region "
                        "growing, FPFH weld line, RANSAC planes, thin slices with farthest-point endpoints."),
      {
          Param::matrix4("pose")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Scan to method frame"))
              .unit("mm")
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Rigid transform (4x4, row-major) from the scan into the paper's frame (weld "
                                      "along x, base towards +y, z up) applied before the pass-through; results are "
                                      "given back in the scan frame.")),
          Param::real("pass_x_min")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Pass-through x min"))
              .unit("mm")
              .range(-1e6, 1e6)
              .byDefault(-90)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Lower x limit of the paper's pass-through (Sect. 3.1).")),
          Param::real("pass_x_max")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Pass-through x max"))
              .unit("mm")
              .range(-1e6, 1e6)
              .byDefault(90)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Upper x limit of the pass-through.")),
          Param::real("pass_y_min")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Pass-through y min"))
              .unit("mm")
              .range(-1e6, 1e6)
              .byDefault(-5)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Lower y limit of the pass-through.")),
          Param::real("pass_y_max")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Pass-through y max"))
              .unit("mm")
              .range(-1e6, 1e6)
              .byDefault(15)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Upper y limit of the pass-through.")),
          Param::real("pass_z_min")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Pass-through z min"))
              .unit("mm")
              .range(-1e6, 1e6)
              .byDefault(-5)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Lower z limit of the pass-through.")),
          Param::real("pass_z_max")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Pass-through z max"))
              .unit("mm")
              .range(-1e6, 1e6)
              .byDefault(33)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Upper z limit of the pass-through.")),
          Param::real("voxel_leaf_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Voxel size"))
              .unit("mm")
              .range(0.01, 100)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Voxel grid edge before region growing.")),
          Param::integer("rg_neighbours")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Region growing neighbours"))
              .range(3, 1000)
              .byDefault(30)
              .help(QT_TRANSLATE_NOOP("wb::Params", "N_neighbor of the region growing.")),
          Param::real("rg_smoothness_deg")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Region growing smoothness"))
              .unit("deg")
              .range(0.01, 180)
              .byDefault(3.0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "H_smooth of the region growing.")),
          Param::real("rg_curvature")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Region growing curvature"))
              .range(0, 1e6)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Z_curvature of the region growing.")),
          Param::integer("rg_min_size")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Region growing minimum size"))
              .range(1, 1e9)
              .byDefault(50)
              .help(QT_TRANSLATE_NOOP("wb::Params", "S_number: smallest region kept.")),
          Param::integer("fpfh_normal_neighbours")
              .label(QT_TRANSLATE_NOOP("wb::Params", "FPFH normal neighbours"))
              .range(3, 1000)
              .byDefault(100)
              .help(QT_TRANSLATE_NOOP("wb::Params", "N1: neighbours of the normals the FPFH uses.")),
          Param::real("fpfh_radius_factor")
              .label(QT_TRANSLATE_NOOP("wb::Params", "FPFH radius factor"))
              .range(0.1, 1000)
              .byDefault(10)
              .help(QT_TRANSLATE_NOOP("wb::Params", "FPFH search radius r = factor x d1 (Eq. 3).")),
          Param::integer("fpfh_bin")
              .label(QT_TRANSLATE_NOOP("wb::Params", "FPFH bin"))
              .range(0, 32)
              .byDefault(16)
              .help(QT_TRANSLATE_NOOP("wb::Params", "The FPFH bin that separates weld-line points.")),
          Param::real("fpfh_threshold")
              .label(QT_TRANSLATE_NOOP("wb::Params", "FPFH threshold"))
              .range(0, 100)
              .byDefault(50)
              .help(QT_TRANSLATE_NOOP("wb::Params", "beta: a point whose bin value is below it is on the weld line.")),
          Param::real("ransac_distance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "RANSAC distance"))
              .unit("mm")
              .range(1e-6, 100)
              .byDefault(0.01)
              .help(QT_TRANSLATE_NOOP("wb::Params", "T_dis of the plates' RANSAC planes.")),
          Param::integer("ransac_iterations")
              .label(QT_TRANSLATE_NOOP("wb::Params", "RANSAC iterations"))
              .range(1, 1e7)
              .byDefault(10000)
              .help(QT_TRANSLATE_NOOP("wb::Params", "m_iter of the plates' RANSAC planes.")),
          Param::real("slice_factor")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Slice thickness factor"))
              .range(0.001, 1000)
              .byDefault(0.1)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Slice thickness delta = factor x d1 (Eq. 5).")),
          tjoint_params::paperSliceStep(),
      }};
  return d;
}

namespace {

using Clock = std::chrono::steady_clock;
[[noreturn]] void fail(const Cloud& cloud, const std::string& problem) {
  throwInput(cloud.source.empty() ? std::string("scan") : cloud.source, "tjoint (paper method): " + problem);
}

double pointLineDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& m, const Eigen::Vector3d& u) {
  return (p - m).cross(u).norm() / u.norm();
}

}  // namespace

namespace {

TJointResult paperInFrame(const Cloud& cloud, const nlohmann::json& p, Progress& progress) {
  const auto t_start = Clock::now();
  TJointResult res;
  res.method = "paper";
  res.measures_face = false;
  // The paper states neither (null in the JSON, a dash in the report).
  res.angle_uncertainty_deg = std::nan("");
  res.noise_mm = std::nan("");
  res.source = cloud.source;
  res.points_in = cloud.size();
  const auto& pts = *cloud.points;

  // ---- pass-through (Sect. 3.1) ----
  auto t0 = Clock::now();
  progress.setStep("pass-through");
  const float x0 = float(p["pass_x_min"].get<double>()), x1 = float(p["pass_x_max"].get<double>());
  const float y0 = float(p["pass_y_min"].get<double>()), y1 = float(p["pass_y_max"].get<double>());
  const float z0 = float(p["pass_z_min"].get<double>()), z1 = float(p["pass_z_max"].get<double>());
  Indices kept;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& q = pts[i];
    if (q.x >= x0 && q.x <= x1 && q.y >= y0 && q.y <= y1 && q.z >= z0 && q.z <= z1) kept.push_back(int(i));
  }
  if (kept.size() < 200)
    fail(cloud, "the pass-through ranges (x " + formatNumber(x0) + ".." + formatNumber(x1) + ", y " + formatNumber(y0) +
                    ".." + formatNumber(y1) + ", z " + formatNumber(z0) + ".." + formatNumber(z1) + " mm) keep " +
                    std::to_string(kept.size()) + " points; the method needs the scan in the paper's frame");
  const std::shared_ptr<Cloud> roi = cloud.subset(kept);
  res.timing_ms.emplace_back("pass_through", msSince(t0));

  // ---- d1 (Eqs. 1-2) and the voxel grid ----
  t0 = Clock::now();
  const double d1 = meanNeighbourSpacing(*roi);
  res.spacing_mm = d1;
  res.timing_ms.emplace_back("spacing_d1", msSince(t0));
  t0 = Clock::now();
  progress.setStep("voxel grid");
  const std::shared_ptr<Cloud> vox = voxelGridFast(InputPoints(*roi), p["voxel_leaf_mm"].get<double>(), 0, progress);
  res.timing_ms.emplace_back("voxel_grid", msSince(t0));

  // ---- region growing (Sect. 3.2): the two largest regions are the plates ----
  t0 = Clock::now();
  progress.setStep("region growing");
  RegionGrowingStage rg;
  const nlohmann::json rgp = validateParams(rg.decl(),
                                            {{"neighbours", p["rg_neighbours"]},
                                             {"smoothness_deg", p["rg_smoothness_deg"]},
                                             {"curvature", p["rg_curvature"]},
                                             {"min_size", p["rg_min_size"]}},
                                            cloud.source);
  if (vox->size() < std::size_t(p["rg_neighbours"].get<int>()))
    fail(cloud, "the voxel grid leaves " + std::to_string(vox->size()) + " points, too few for region growing");
  const StageResult regions = rg.run(InputPoints(*vox), rgp, progress);
  std::vector<Indices> region(2);
  for (std::size_t k = 0; k < regions.labels.size(); ++k)
    if (regions.labels[k] == 0 || regions.labels[k] == 1) region[std::size_t(regions.labels[k])].push_back(int(k));
  if (region[0].size() < 3 || region[1].size() < 3)
    fail(cloud, "region growing found fewer than two regions (the rib and the base plate)");
  res.timing_ms.emplace_back("region_growing", msSince(t0));

  // ---- RANSAC planes (Sect. 4.1) ----
  t0 = Clock::now();
  progress.setStep("RANSAC planes");
  PlaneFitOptions fo;
  fo.distance_mm = p["ransac_distance_mm"].get<double>();
  fo.max_iterations = p["ransac_iterations"].get<int>();
  PlaneFit fits[2] = {fitPlanePcl(InputPoints(*vox, &region[0]), fo, progress),
                      fitPlanePcl(InputPoints(*vox, &region[1]), fo, progress)};
  // The paper's frame has z up: the base is the plate whose normal is nearer z.
  const int base = std::abs(fits[0].plane[2]) >= std::abs(fits[1].plane[2]) ? 0 : 1, rib = 1 - base;
  Eigen::Vector4d base_pl = fits[base].plane, rib_pl = fits[rib].plane;
  base_pl /= base_pl.head<3>().norm();
  rib_pl /= rib_pl.head<3>().norm();
  if (base_pl[2] < 0) base_pl = -base_pl;
  // Eq. 4 gives the welding angle when the rib normal points away from the
  // weld side: orient it so that the base region lies behind it.
  Eigen::Vector3d base_centroid = Eigen::Vector3d::Zero();
  for (int i : region[std::size_t(base)])
    base_centroid += (*vox->points)[std::size_t(i)].getVector3fMap().cast<double>();
  base_centroid /= double(region[std::size_t(base)].size());
  if (rib_pl.head<3>().dot(base_centroid) + rib_pl[3] > 0) rib_pl = -rib_pl;
  const Eigen::Vector3d n1 = rib_pl.head<3>(), n2 = base_pl.head<3>();
  res.angle_deg = std::acos(std::clamp(n1.dot(n2) / (n1.norm() * n2.norm()), -1.0, 1.0)) * 180 / M_PI;  // Eq. 4
  // Reported with the default method's convention: normals into the weld corner.
  res.base_plane = base_pl;
  res.rib_plane = -rib_pl;
  res.timing_ms.emplace_back("ransac", msSince(t0));

  // ---- FPFH weld-line points (Sect. 3.2) on the pass-through points ----
  t0 = Clock::now();
  progress.setStep("FPFH");
  NormalsOptions no;
  no.k = p["fpfh_normal_neighbours"].get<int>();
  no.use_pcl = true;
  const NormalsResult nr = estimateNormals(InputPoints(*roi), no, progress);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  normals->resize(roi->size());
  for (std::size_t i = 0; i < roi->size(); ++i) {
    (*normals)[i].getNormalVector3fMap() = nr.normals[i];
    (*normals)[i].curvature = nr.curvature[i];
  }
  progress.checkCancelled();
  pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh;
  fpfh.setInputCloud(roi->points);
  fpfh.setInputNormals(normals);
  fpfh.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  const double radius = p["fpfh_radius_factor"].get<double>() * d1;
  fpfh.setRadiusSearch(radius);
  pcl::PointCloud<pcl::FPFHSignature33> features;
  fpfh.compute(features);
  progress.checkCancelled();
  const int bin = p["fpfh_bin"].get<int>();
  const float beta = float(p["fpfh_threshold"].get<double>());
  std::vector<Eigen::Vector3d> weld;
  for (std::size_t i = 0; i < features.size(); ++i)
    if (std::isfinite(features[i].histogram[bin]) && features[i].histogram[bin] < beta)
      weld.push_back((*roi->points)[i].getVector3fMap().cast<double>());
  res.diagnostics["d1_mm"] = d1;
  res.diagnostics["fpfh_radius_mm"] = radius;
  res.diagnostics["pass_through_points"] = roi->size();
  res.diagnostics["voxel_points"] = vox->size();
  res.diagnostics["regions"] = {region[0].size(), region[1].size()};
  res.diagnostics["weld_line_points"] = weld.size();
  res.timing_ms.emplace_back("fpfh", msSince(t0));
  if (weld.size() < 10) fail(cloud, "FPFH found " + std::to_string(weld.size()) + " weld-line points");

  // ---- the intersection line (Eq. 8) and the slices (Eqs. 5, 10, 11) ----
  t0 = Clock::now();
  progress.setStep("slices");
  const Eigen::Vector3d u = n1.cross(n2);  // Eq. 8 (not normalised, as Eqs. 10-11 divide by |u|)
  if (u.norm() < 1e-6) fail(cloud, "the two plates' planes are parallel");
  const Eigen::Vector3d uh = u.normalized();
  // Eq. 9 sets x = 0, which needs the weld to cross x = 0; the same line's
  // point nearest the weld-line points works in any frame.
  Eigen::Vector3d wc = Eigen::Vector3d::Zero();
  for (const auto& q : weld) wc += q;
  wc /= double(weld.size());
  Eigen::Matrix3d M;
  M.row(0) = n1.transpose();
  M.row(1) = n2.transpose();
  M.row(2) = uh.transpose();
  const Eigen::Vector3d line_m = M.inverse() * Eigen::Vector3d(-rib_pl[3], -base_pl[3], uh.dot(wc));
  double s_lo = 1e300, s_hi = -1e300;
  for (const auto& q : weld) {
    const double s = (q - line_m).dot(uh);
    s_lo = std::min(s_lo, s);
    s_hi = std::max(s_hi, s);
  }
  res.joint_point = line_m + s_lo * uh;
  // Our convention for the direction: base normal x rib normal (into the corner).
  res.joint_direction = res.base_plane.head<3>().cross(res.rib_plane.head<3>()).normalized();
  if (res.joint_direction.dot(uh) < 0) {
    res.joint_point = line_m + s_hi * uh;
  }
  res.weld_length_mm = s_hi - s_lo;
  const double delta = p["slice_factor"].get<double>() * d1;
  const double step = p["paper_slice_step_mm"].get<double>();
  const int count = std::max(1, int(std::floor(res.weld_length_mm / step)));
  const double first = 0.5 * (res.weld_length_mm - (count - 1) * step);
  // A slab of thickness delta (a few hundredths of a mm) at an arbitrary
  // position usually holds no point at all; the paper's slices show a full
  // contour, i.e. they pass through the scan's points. So each slab is
  // centred on the weld-line point nearest its nominal position.
  std::vector<double> ws(weld.size());
  for (std::size_t i = 0; i < weld.size(); ++i) ws[i] = (weld[i] - res.joint_point).dot(res.joint_direction);
  std::vector<std::size_t> order(weld.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ws[a] < ws[b]; });
  std::vector<double> sorted_s(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted_s[i] = ws[order[i]];
  std::vector<std::vector<Eigen::Vector3d>> contour(static_cast<std::size_t>(count));
  std::vector<double> centre(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double nominal = first + k * step;
    auto it = std::lower_bound(sorted_s.begin(), sorted_s.end(), nominal);
    if (it == sorted_s.end() || (it != sorted_s.begin() && nominal - *(it - 1) < *it - nominal)) --it;
    const double c = *it;
    centre[std::size_t(k)] = c;
    for (auto j = std::lower_bound(sorted_s.begin(), sorted_s.end(), c - 0.5 * delta);
         j != sorted_s.end() && *j <= c + 0.5 * delta; ++j)
      contour[std::size_t(k)].push_back(weld[order[std::size_t(j - sorted_s.begin())]]);
  }
  const Eigen::Vector3d base_n = res.base_plane.head<3>(), rib_n = res.rib_plane.head<3>();
  const Eigen::Vector3d e_base = (rib_n - rib_n.dot(base_n) * base_n).normalized();
  for (int k = 0; k < count; ++k) {
    TJointSlice sl;
    sl.s_mm = centre[std::size_t(k)];
    sl.root = res.joint_point + sl.s_mm * res.joint_direction;
    const auto& c = contour[std::size_t(k)];
    sl.points = int(c.size());
    for (const auto& q : c) {
      const Eigen::Vector3d r = q - sl.root;
      sl.profile.emplace_back(float(r.dot(e_base)), float(r.dot(base_n)));
    }
    if (c.size() < 2) {
      sl.problem = "fewer than two weld-line points in the slice of thickness " + formatNumber(delta) + " mm";
      res.slices.push_back(std::move(sl));
      continue;
    }
    // Farthest-point endpoints (Sect. 4.2), from the first point of the slice.
    auto farthest = [&](const Eigen::Vector3d& from) {
      std::size_t best = 0;
      double bd = -1;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const double dd = (c[i] - from).squaredNorm();
        if (dd > bd) bd = dd, best = i;
      }
      return c[best];
    };
    const Eigen::Vector3d pd = farthest(c[0]);
    const Eigen::Vector3d qd = farthest(pd);
    // The endpoint nearer the rib plane is the toe on the rib (h, Eq. 10).
    const bool pd_on_rib = std::abs(rib_n.dot(pd) + res.rib_plane[3]) < std::abs(rib_n.dot(qd) + res.rib_plane[3]);
    const Eigen::Vector3d toe_rib = pd_on_rib ? pd : qd, toe_base = pd_on_rib ? qd : pd;
    sl.leg_height_mm = pointLineDistance(toe_rib, line_m, u);  // Eq. 10
    sl.leg_width_mm = pointLineDistance(toe_base, line_m, u);  // Eq. 11
    sl.toe_rib = toe_rib;
    sl.toe_base = toe_base;
    // Not in the paper: the throat from its endpoints, for the comparison.
    const Eigen::Vector3d a = (toe_base - sl.root) - (toe_base - sl.root).dot(uh) * uh;
    const Eigen::Vector3d b = (toe_rib - sl.root) - (toe_rib - sl.root).dot(uh) * uh;
    sl.face_width_mm = (b - a).norm();
    sl.throat_mm = sl.face_width_mm > 0 ? a.cross(b).norm() / sl.face_width_mm : 0;
    sl.asymmetry_mm = std::abs(sl.leg_height_mm - sl.leg_width_mm);
    sl.valid = true;
    res.slices.push_back(std::move(sl));
  }
  summarise(res);
  // The paper measures no face: drop what summarise derived from zeros.
  for (const char* k : {"convexity_mm", "toe_angle_base_deg", "toe_angle_rib_deg", "toe_angle_min_deg", "area_mm2"})
    res.summary.erase(k);
  int valid = 0;
  for (const auto& s : res.slices) valid += s.valid;
  res.diagnostics["slices_valid"] = valid;
  res.diagnostics["slice_thickness_mm"] = delta;
  res.timing_ms.emplace_back("slices", msSince(t0));
  res.timing_ms.emplace_back("total", msSince(t_start));
  if (valid == 0) fail(cloud, "no slice of thickness " + formatNumber(delta) + " mm holds two weld-line points");
  return res;
}

}  // namespace

TJointResult inspectTJointPaper(const Cloud& cloud, const nlohmann::json& p, Progress& progress) {
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = p["pose"][r][c].get<double>();
  if (T.isIdentity(1e-12)) return paperInFrame(cloud, p, progress);
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T.topRightCorner<3, 1>();
  if (!(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0 || T.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
    throwInput(cloud.source, "tjoint (paper method): pose is not a rigid transform");
  const auto t0 = Clock::now();
  Cloud moved;
  moved.source = cloud.source;
  moved.points->resize(cloud.size());
  const Eigen::Matrix3f Rf = R.cast<float>();
  const Eigen::Vector3f tf = t.cast<float>();
  for (std::size_t i = 0; i < cloud.size(); ++i)
    (*moved.points)[i].getVector3fMap() = Rf * (*cloud.points)[i].getVector3fMap() + tf;
  const double move_ms = msSince(t0);
  TJointResult r = paperInFrame(moved, p, progress);
  // Back to the scan frame: p_scan = R^T (p_paper - t).
  auto point = [&](const Eigen::Vector3d& q) { return Eigen::Vector3d(R.transpose() * (q - t)); };
  auto plane = [&](const Eigen::Vector4d& pl) {
    const Eigen::Vector3d n = R.transpose() * pl.head<3>();
    return Eigen::Vector4d(n.x(), n.y(), n.z(), pl[3] + pl.head<3>().dot(t));
  };
  r.base_plane = plane(r.base_plane);
  r.rib_plane = plane(r.rib_plane);
  r.joint_point = point(r.joint_point);
  r.joint_direction = R.transpose() * r.joint_direction;
  for (auto& s : r.slices) {
    s.root = point(s.root);
    s.toe_rib = point(s.toe_rib);
    s.toe_base = point(s.toe_base);
  }
  r.timing_ms.insert(r.timing_ms.begin(), {"to_paper_frame", move_ms});
  r.timing_ms.back().second += move_ms;
  return r;
}

}  // namespace wb
