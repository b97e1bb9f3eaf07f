#include "calibration/ucs/ucs_calibration.h"
#include "algorithms/core/json_output.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"

namespace wb::ucs {

namespace params {
const ParamDecl& blocks() {
  static const ParamDecl d =
      Param::integer("blocks")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Blocks"))
          .range(0, 100)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Number of blocks expected in the scan; 0 = as many as are found (at "
                                  "least 3)."));
  return d;
}
const ParamDecl& halfAngle() {
  static const ParamDecl d =
      Param::real("half_angle_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Fixed half-angle"))
          .unit("deg")
          .range(0, 89)
          .step(0.5)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params", "The cones' machined half-angle, held fixed in the fit; 0 = fitted."));
  return d;
}
const ParamDecl& zRule() {
  static const ParamDecl d =
      Param::choice("z_rule", {"vendor", "paper"})
          .label(QT_TRANSLATE_NOOP("wb::Params", "Z rule"))
          .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Vendor (KUKA, Fanuc, Yaskawa)"),
                         QT_TRANSLATE_NOOP("wb::Params", "Z flipped (Z = (PC−PA) × (PB−PA))")})
          .choiceHelp({QT_TRANSLATE_NOOP("wb::Params",
                                         "Origin PA, X towards PB, Z = (PB−PA) × (PC−PA), Y = Z × X: "
                                         "the robot's three-point user frame."),
                       QT_TRANSLATE_NOOP("wb::Params",
                                         "Z = (PC−PA) × (PB−PA), as seed 003 writes it: the vendor "
                                         "frame turned 180° about X (Z and Y flipped).")})
          .byDefault("vendor")
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "vendor: Z = (PB-PA) x (PC-PA) as KUKA, Fanuc and Yaskawa teach a user frame; paper: "
                                  "Z = (PC-PA) x (PB-PA) as seed 003 writes it (Z and Y flipped)."));
  return d;
}
const ParamDecl& fitPoints() {
  static const ParamDecl d =
      Param::integer("fit_points")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Fitted taught points"))
          .range(0, 1000)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Taught points used in the camera fit: 0 = all; n = the first n (at least "
                                  "3), the others are checkpoints."));
  return d;
}
}  // namespace params

const StageDecl& ucsDecl() {
  static const StageDecl d{
      "ucs",
      QT_TRANSLATE_NOOP("wb::Params", "Cone-block user frame"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "Finds the cone calibration blocks, fits each cone's apex and builds the three-point user "
                        "frame; with taught points, the camera's pose in the robot base."),
      {
          params::blocks(),
          Param::real("block_diameter_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Block diameter"))
              .unit("mm")
              .range(0, 2000)
              .step(1)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Diameter of the blocks; 0 = measured from the round clusters.")),
          Param::real("plane_distance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Table band"))
              .unit("mm")
              .range(0, 50, Bound::Exclusive)
              .step(0.1)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Points this close to the table plane are removed with it.")),
          Param::real("cluster_tolerance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Cluster gap"))
              .unit("mm")
              .range(0, 100)
              .step(0.1)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Points closer than this belong to the same block; 0 = 4.5 x the surfaces' "
                                      "point spacing.")),
          Param::integer("min_points")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum points"))
              .range(10, 1e9)
              .step(10)
              .byDefault(200)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Clusters with fewer points are not blocks.")),
          params::halfAngle(),
          Param::real("noise_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Sensor noise"))
              .unit("mm")
              .range(0, 10)
              .step(0.01)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "The scanner's noise (1 sigma) that scales the robust loss; 0 = estimated "
                                      "from each cone's residuals.")),
          Param::real("loss_scale")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Robust loss scale"))
              .range(0, 100, Bound::Exclusive)
              .step(0.5)
              .byDefault(2.0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Residuals beyond this many noise sigmas count linearly (Huber loss).")),
          Param::real("trim_tip_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Tip trim"))
              .unit("mm")
              .range(0, 100)
              .step(0.1)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Points closer than this to the apex (along the surface) are not "
                                      "fitted.")),
          Param::real("trim_rim_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Rim trim"))
              .unit("mm")
              .range(0, 100)
              .step(0.1)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Points closer than this to the cone's rim (along the surface) are not "
                                      "fitted.")),
          Param::real("ransac_distance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "RANSAC band"))
              .unit("mm")
              .range(0, 20, Bound::Exclusive)
              .step(0.05)
              .byDefault(0.5)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Inlier band of the RANSAC start.")),
          Param::integer("ransac_iterations")
              .label(QT_TRANSLATE_NOOP("wb::Params", "RANSAC iterations"))
              .range(1, 1e6)
              .step(100)
              .byDefault(1000)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Upper limit on the cone hypotheses per block (fewer when the cone is "
                                      "clear).")),
          params::zRule(),
          Param::choice("frame_fit", {"least_squares", "three_point"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Camera fit"))
              .byDefault("least_squares")
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "least_squares: rigid fit over the taught points; three_point: the paper's composition "
                  "of the two three-point frames (PA, PB, PC only).")),
          params::fitPoints(),
          Param::real("match_tolerance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Match tolerance"))
              .unit("mm")
              .range(0, 100, Bound::Exclusive)
              .step(0.1)
              .byDefault(2.0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Largest RMS side-length difference of the taught and the fitted "
                                      "triangle, and largest distance of a further taught point from its "
                                      "apex.")),
          Param::integer("seed")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Random seed"))
              .range(0, 2147483647)
              .byDefault(1)
              .help(
                  QT_TRANSLATE_NOOP("wb::Params", "Seed of the RANSAC sampling; the same seed gives the same result.")),
      }};
  return d;
}

namespace {

std::string mm(double v) { return formatNumber(std::round(v * 1000) / 1000); }
std::string where(const Eigen::Vector3d& p) {
  return "(" + formatNumber(std::round(p.x() * 10) / 10) + ", " + formatNumber(std::round(p.y() * 10) / 10) + ", " +
         formatNumber(std::round(p.z() * 10) / 10) + ")";
}
nlohmann::json jvec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json jmat(const Eigen::Isometry3d& t) { return matrix4Json(t.matrix()); }
double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// PA, PB, PC from the camera side alone (see the header): the triple with
// the largest triangle, PA -> PB its longest side, counter-clockwise seen
// from the openings. Returns the order of all cones.
std::vector<int> orderByLayout(const std::vector<Eigen::Vector3d>& apex, const Eigen::Vector3d& up) {
  const int n = int(apex.size());
  int bi = 0, bj = 1, bk = 2;
  double best = -1;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const double a = (apex[j] - apex[i]).cross(apex[k] - apex[i]).norm();
        if (a > best) {
          best = a;
          bi = i;
          bj = j;
          bk = k;
        }
      }
  int t[3] = {bi, bj, bk};
  // Longest side first: rotate so that t[0] - t[1] is it.
  const double s01 = (apex[t[1]] - apex[t[0]]).norm(), s12 = (apex[t[2]] - apex[t[1]]).norm(),
               s20 = (apex[t[0]] - apex[t[2]]).norm();
  if (s12 >= s01 && s12 >= s20)
    std::rotate(t, t + 1, t + 3);
  else if (s20 >= s01 && s20 >= s12)
    std::rotate(t, t + 2, t + 3);
  const Eigen::Vector3d z = (apex[t[1]] - apex[t[0]]).cross(apex[t[2]] - apex[t[0]]);
  if (z.dot(up) < 0) std::swap(t[0], t[1]);
  std::vector<int> order = {t[0], t[1], t[2]};
  std::vector<int> rest;
  for (int i = 0; i < n; ++i)
    if (i != t[0] && i != t[1] && i != t[2]) rest.push_back(i);
  std::sort(rest.begin(), rest.end(),
            [&](int a, int b) { return (apex[a] - apex[t[0]]).norm() < (apex[b] - apex[t[0]]).norm(); });
  order.insert(order.end(), rest.begin(), rest.end());
  return order;
}

}  // namespace

namespace {

// Validates the parameters, finds the blocks and fits their cones; at least
// `min_blocks` must be found.
std::vector<UcsCone> findAndFit(const UcsInput& in, std::size_t min_blocks, UcsResult& r, Progress& progress) {
  if (!in.scan) throw std::logic_error("calibrateUcs: no scan");
  const Cloud& scan = *in.scan;
  r.params = validateParams(ucsDecl(), in.params.is_null() ? nlohmann::json::object() : in.params, "ucs");
  const auto& p = r.params;
  parseZRule(p["z_rule"].get<std::string>(), "ucs");
  const int expected = p["blocks"].get<int>();

  // ---- blocks ----
  const auto t0 = std::chrono::steady_clock::now();
  BlockFinderOptions bo;
  bo.plane_distance_mm = p["plane_distance_mm"].get<double>();
  bo.cluster_tolerance_mm = p["cluster_tolerance_mm"].get<double>();
  bo.min_points = p["min_points"].get<int>();
  bo.block_diameter_mm = p["block_diameter_mm"].get<double>();
  bo.seed = p["seed"].get<std::uint64_t>();
  SubProgress find_progress(progress, 0.0, 0.4);
  r.search = in.recipe ? findBlocksWithRecipe(in.scan, *in.recipe, in.recipe_source, bo, find_progress)
                       : findBlocks(scan, bo, find_progress);
  const auto t1 = std::chrono::steady_clock::now();
  r.find_ms = ms(t0, t1);
  const std::size_t found = r.search.blocks.size();
  const std::string ignored = r.search.ignored.empty() ? std::string()
                                                       : "; " + std::to_string(r.search.ignored.size()) +
                                                             " other cluster(s) ignored, e.g. " +
                                                             r.search.ignored[0]["reason"].get<std::string>();
  if (found < min_blocks)
    throwInput(scan.source, "found " + std::to_string(found) + " cone block" + (found == 1 ? "" : "s") +
                                (min_blocks == 3 ? ", at least 3 are needed for a user frame"
                                                 : ", at least " + std::to_string(min_blocks) + " are needed") +
                                " (a block missing from the view, or merged with the table?)" + ignored);
  if (expected > 0 && int(found) != expected)
    throwInput(scan.source,
               "found " + std::to_string(found) + " cone blocks, expected " + std::to_string(expected) + ignored);

  // ---- cones ----
  ConeFitOptions co;
  co.ransac_distance_mm = p["ransac_distance_mm"].get<double>();
  co.ransac_iterations = p["ransac_iterations"].get<int>();
  co.seed = bo.seed;
  co.noise_mm = p["noise_mm"].get<double>();
  co.loss_scale = p["loss_scale"].get<double>();
  co.fixed_half_angle_deg = p["half_angle_deg"].get<double>();
  co.trim_tip_mm = p["trim_tip_mm"].get<double>();
  co.trim_rim_mm = p["trim_rim_mm"].get<double>();
  // Blocks stand on the table: their axes are near its normal.
  if (r.search.table_plane) co.axis_hint = r.search.table_plane->head<3>();
  std::vector<UcsCone> cones;
  for (std::size_t b = 0; b < found; ++b) {
    progress.checkCancelled();
    progress.setStep("cone " + std::to_string(b + 1));
    progress.setProgress(0.4 + 0.55 * double(b) / double(found));
    const BlockCluster& block = r.search.blocks[b];
    Points3d pts;
    pts.reserve(block.indices.size());
    for (int i : block.indices) pts.push_back((*scan.points)[i].getVector3fMap().cast<double>());
    co.source = scan.source + ": block at " + where(block.centroid);
    UcsCone c;
    c.fit = fitCone(pts, co);
    for (int& i : c.fit.inliers) i = block.indices[std::size_t(i)];
    c.block = block;
    cones.push_back(std::move(c));
  }
  r.fit_ms = ms(t1, std::chrono::steady_clock::now());
  // A cone that fits far worse than the others is not trusted (a fit on the
  // wrong surface, a damaged block): refused rather than used.
  if (cones.size() >= 3) {
    std::vector<double> rms;
    for (const auto& c : cones) rms.push_back(c.fit.rms_mm);
    std::nth_element(rms.begin(), rms.begin() + rms.size() / 2, rms.end());
    const double median_rms = rms[rms.size() / 2];
    for (const auto& c : cones)
      if (c.fit.rms_mm > 5 * median_rms && c.fit.rms_mm > 0.1)
        throwInput(scan.source, "the cone of the block at " + where(c.block.centroid) + " fits poorly: RMS " +
                                    mm(c.fit.rms_mm) + " mm against a median of " + mm(median_rms) +
                                    " mm over the blocks (a damaged or dirty block, or something in its cone?)");
  }
  return cones;
}

// The residual of a taught point against its cone through base_T_camera,
// in the base and in the user frame's axes.
UcsResidual residualOf(const UcsResult& r, const TaughtPoint& t, const UcsCone& cone, bool checkpoint) {
  UcsResidual e;
  e.label = t.name;
  e.taught_line = t.line;
  e.checkpoint = checkpoint;
  e.camera_in_base = r.base_T_camera * cone.fit.cone.apex;
  e.taught = t.position;
  e.error_base_mm = e.camera_in_base - e.taught;
  const Eigen::Isometry3d ucs_T_base = r.base_T_ucs.inverse();
  e.camera_ucs = ucs_T_base * e.camera_in_base;
  e.robot_ucs = ucs_T_base * e.taught;
  e.error_ucs_mm = e.camera_ucs - e.robot_ucs;
  e.distance_mm = e.error_base_mm.norm();
  return e;
}

}  // namespace

UcsResult calibrateUcs(const UcsInput& in, Progress& progress) {
  // The taught points are checked before the long work on the scan.
  Eigen::Isometry3d robot_frame = Eigen::Isometry3d::Identity();
  if (!in.taught.empty()) {
    const nlohmann::json p =
        validateParams(ucsDecl(), in.params.is_null() ? nlohmann::json::object() : in.params, "ucs");
    const auto& taught = in.taught;
    const std::string& ts = in.taught_source;
    if (taught.size() < 3)
      throwInput(ts, std::to_string(taught.size()) + " taught point" + (taught.size() == 1 ? "" : "s") +
                         ", at least 3 (PA, PB, PC) are needed");
    const int fit_points = p["fit_points"].get<int>();
    if (fit_points == 1 || fit_points == 2)
      throwInput("ucs",
                 "fit_points = " + std::to_string(fit_points) + ": a rigid fit needs at least 3 points (0 = all)");
    if (fit_points > int(taught.size()))
      throwInput(ts, "fit_points = " + std::to_string(fit_points) + " but the file has only " +
                         std::to_string(taught.size()) + " taught points");
    robot_frame =
        threePointFrame(taught[0].position, taught[1].position, taught[2].position,
                        parseZRule(p["z_rule"].get<std::string>(), "ucs"), ts + ": the taught points PA, PB, PC");
  }
  UcsResult r;
  std::vector<UcsCone> cones = findAndFit(in, 3, r, progress);
  const Cloud& scan = *in.scan;
  const auto& p = r.params;
  const ZRule z_rule = parseZRule(p["z_rule"].get<std::string>(), "ucs");
  const bool three_point = p["frame_fit"].get<std::string>() == "three_point";
  const double tol = p["match_tolerance_mm"].get<double>();

  std::vector<Eigen::Vector3d> apex;
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (const auto& c : cones) {
    apex.push_back(c.fit.cone.apex);
    up += c.fit.cone.axis;
  }
  up.normalize();

  // ---- labels and frames ----
  std::vector<int> order;
  if (in.taught.empty()) {
    order = orderByLayout(apex, up);
    for (std::size_t k = 0; k < order.size(); ++k) cones[std::size_t(order[k])].label = defaultPointName(k);
  } else {
    const auto& taught = in.taught;
    const std::string& ts = in.taught_source;
    r.base_T_ucs = robot_frame;
    r.match = matchTriangle(apex, {taught[0].position, taught[1].position, taught[2].position}, tol, ts);
    std::vector<int> of_taught(taught.size(), -1);
    std::vector<bool> used(apex.size(), false);
    for (int k = 0; k < 3; ++k) {
      of_taught[std::size_t(k)] = r.match.index[std::size_t(k)];
      used[std::size_t(r.match.index[std::size_t(k)])] = true;
    }
    // Further taught points: the nearest apex once PA, PB, PC place the camera.
    const Eigen::Isometry3d provisional = rigidFit(
        {apex[std::size_t(r.match.index[0])], apex[std::size_t(r.match.index[1])], apex[std::size_t(r.match.index[2])]},
        {taught[0].position, taught[1].position, taught[2].position}, ts);
    for (std::size_t t = 3; t < taught.size(); ++t) {
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < apex.size(); ++a) {
        if (used[a]) continue;
        const double d = (provisional * apex[a] - taught[t].position).norm();
        if (d < best_d) {
          best_d = d;
          best = int(a);
        }
      }
      if (best < 0 || best_d > tol)
        throwInput(ts, "line " + std::to_string(taught[t].line) + ": taught point " + std::to_string(t + 1) + " (" +
                           taught[t].name + ") has no fitted cone within " + mm(tol) + " mm" +
                           (best < 0 ? std::string(" (every cone is taken)")
                                     : " (the nearest is " + mm(best_d) + " mm away)") +
                           ": a block missing from the scan, or the points out of order?");
      of_taught[t] = best;
      used[std::size_t(best)] = true;
    }
    for (std::size_t t = 0; t < taught.size(); ++t) {
      order.push_back(of_taught[t]);
      cones[std::size_t(of_taught[t])].label = taught[t].name;
      cones[std::size_t(of_taught[t])].taught = int(t);
    }
    for (std::size_t a = 0; a < apex.size(); ++a)
      if (!used[a]) order.push_back(int(a));
  }
  {
    std::vector<UcsCone> sorted;
    for (int i : order) sorted.push_back(std::move(cones[std::size_t(i)]));
    cones = std::move(sorted);
  }
  const Eigen::Vector3d pa = cones[0].fit.cone.apex, pb = cones[1].fit.cone.apex, pc = cones[2].fit.cone.apex;
  r.camera_T_ucs = threePointFrame(pa, pb, pc, z_rule, scan.source + ": the apexes PA, PB, PC");

  if (!in.taught.empty()) {
    const auto& taught = in.taught;
    const int fit_points = p["fit_points"].get<int>();
    const std::size_t fitted = fit_points == 0 ? taught.size() : std::size_t(fit_points);
    if (three_point) {
      r.base_T_camera = r.base_T_ucs * r.camera_T_ucs.inverse();
    } else {
      std::vector<Eigen::Vector3d> a, b;
      for (std::size_t t = 0; t < fitted; ++t) {
        a.push_back(cones[t].fit.cone.apex);
        b.push_back(taught[t].position);
      }
      r.base_T_camera = rigidFit(a, b, in.taught_source);
    }
    r.has_robot = true;
    for (std::size_t t = 0; t < taught.size(); ++t)
      r.residuals.push_back(residualOf(r, taught[t], cones[t], t >= fitted || (three_point && t >= 3)));
    if (r.match.rms_side_error_mm > 0.5)
      r.warnings.push_back("the taught and the fitted triangles differ by " + mm(r.match.rms_side_error_mm) +
                           " mm RMS in their sides: check the tool (TCP) and the touches");
  }

  // ---- warnings ----
  const double flat = triangleFlatness(pa, pb, pc);
  if (flat < kFlatnessWarning)
    r.warnings.push_back("the apexes PA, PB, PC are nearly in a line (smallest height " +
                         formatNumber(std::round(flat * 1000) / 10) +
                         " % of the longest side): the frame's Y and Z are poorly defined; spread the blocks out");
  if (r.camera_T_ucs.linear().col(2).dot(up) < 0)
    r.warnings.push_back(std::string("the user frame's Z points away from the cone openings (into the table): ") +
                         (z_rule == ZRule::Paper ? "the paper's Z rule with PA, PB, PC counter-clockwise"
                                                 : "PA, PB, PC run clockwise seen from above"));
  std::vector<double> rms;
  for (const auto& c : cones) rms.push_back(c.fit.rms_mm);
  std::nth_element(rms.begin(), rms.begin() + rms.size() / 2, rms.end());
  const double median_rms = rms[rms.size() / 2];
  for (const auto& c : cones) {
    const std::string name = c.label.empty() ? "at " + where(c.fit.cone.apex) : c.label;
    if (c.fit.rms_mm > 2 * median_rms && c.fit.rms_mm > 0.02)
      r.warnings.push_back("the cone " + name + " fits poorly: RMS " + mm(c.fit.rms_mm) + " mm against a median of " +
                           mm(median_rms) + " mm (a damaged or dirty block?)");
    if (c.fit.apex_std_mm.maxCoeff() > 0.05)
      r.warnings.push_back("the apex of " + name + " is uncertain: standard deviation up to " +
                           mm(c.fit.apex_std_mm.maxCoeff()) + " mm");
  }
  r.cones = std::move(cones);
  progress.setProgress(1.0);
  return r;
}

UcsResult checkUcs(const UcsInput& in, const SavedUcs& saved, const std::string& saved_source, Progress& progress) {
  if (!saved.has_robot)
    throwInput(saved_source, "has no base_T_camera: it is a camera-only result; calibrate with taught points first");
  if (in.taught.empty()) throwInput("ucs", "a check needs the taught points of the checkpoint blocks (--robot)");
  UcsResult r;
  std::vector<UcsCone> cones = findAndFit(in, 1, r, progress);
  const double tol = r.params["match_tolerance_mm"].get<double>();
  r.check = true;
  r.has_robot = true;
  r.camera_T_ucs = saved.camera_T_ucs;
  r.base_T_ucs = saved.base_T_ucs;
  r.base_T_camera = saved.base_T_camera;
  // Each taught point names the cone nearest to it through the saved calibration.
  std::vector<bool> used(cones.size(), false);
  std::vector<UcsCone> ordered;
  for (std::size_t t = 0; t < in.taught.size(); ++t) {
    const auto& tp = in.taught[t];
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < cones.size(); ++a) {
      if (used[a]) continue;
      const double d = (r.base_T_camera * cones[a].fit.cone.apex - tp.position).norm();
      if (d < best_d) {
        best_d = d;
        best = int(a);
      }
    }
    if (best < 0 || best_d > tol)
      throwInput(
          in.taught_source,
          "line " + std::to_string(tp.line) + ": taught point " + std::to_string(t + 1) + " (" + tp.name +
              ") has no fitted cone within " + mm(tol) + " mm" +
              (best < 0 ? std::string(" (every cone is taken)") : " (the nearest is " + mm(best_d) + " mm away)") +
              " through " + saved_source + ": the camera or the frame moved, or a block is missing from the scan?");
    used[std::size_t(best)] = true;
    UcsCone c = std::move(cones[std::size_t(best)]);
    c.label = tp.name;
    c.taught = int(t);
    r.residuals.push_back(residualOf(r, tp, c, true));
    ordered.push_back(std::move(c));
  }
  for (std::size_t a = 0; a < cones.size(); ++a)
    if (!used[a]) ordered.push_back(std::move(cones[a]));
  r.cones = std::move(ordered);
  progress.setProgress(1.0);
  return r;
}

nlohmann::json ucsResultToJson(const UcsResult& r) {
  nlohmann::json j;
  nlohmann::json cones = nlohmann::json::array();
  for (const auto& c : r.cones) {
    const auto& f = c.fit;
    cones.push_back({{"label", c.label},
                     {"apex", jvec(f.cone.apex)},
                     {"axis", jvec(f.cone.axis)},
                     {"half_angle_deg", f.cone.half_angle_deg},
                     {"rms_mm", f.rms_mm},
                     {"points", f.points},
                     {"apex_std_mm", jvec(f.apex_std_mm)},
                     {"axis_std_deg", f.axis_std_deg},
                     {"half_angle_std_deg", f.half_angle_std_deg},
                     {"noise_mm", f.noise_mm},
                     {"slant_mm", {f.slant_min_mm, f.slant_max_mm}},
                     {"ransac_inliers", f.ransac_inliers},
                     {"cluster_points", c.block.indices.size()},
                     {"cluster_centroid", jvec(c.block.centroid)},
                     {"footprint_mm", {c.block.length_mm, c.block.width_mm}},
                     {"taught", c.taught >= 0 ? nlohmann::json(c.taught) : nlohmann::json(nullptr)}});
  }
  j["cones"] = cones;
  j["mode"] = r.check ? "check" : "calibrate";
  j["camera_T_ucs"] = jmat(r.camera_T_ucs);
  if (r.cones.size() >= 3) {
    const auto sides = triangleSides(r.cones[0].fit.cone.apex, r.cones[1].fit.cone.apex, r.cones[2].fit.cone.apex);
    j["triangle_sides_mm"] = {sides[0], sides[1], sides[2]};
  }
  j["z_rule"] = r.params["z_rule"];
  if (r.has_robot) {
    j["base_T_ucs"] = jmat(r.base_T_ucs);
    j["base_T_camera"] = jmat(r.base_T_camera);
    if (!r.check) j["frame_fit"] = r.params["frame_fit"];
    nlohmann::json res_mm = nlohmann::json::array(), res = nlohmann::json::array(), checks = nlohmann::json::array();
    double ss = 0, sum_abs[3] = {0, 0, 0}, sum_d = 0, max_d = 0;
    std::size_t fitted = 0, nchecks = 0;
    for (const auto& e : r.residuals) {
      res_mm.push_back(e.distance_mm);
      const nlohmann::json row = {{"label", e.label},
                                  {"line", e.taught_line},
                                  {"role", e.checkpoint ? "checkpoint" : "fit"},
                                  {"taught", jvec(e.taught)},
                                  {"camera_in_base", jvec(e.camera_in_base)},
                                  {"error_mm", jvec(e.error_base_mm)},
                                  {"camera_ucs", jvec(e.camera_ucs)},
                                  {"robot_ucs", jvec(e.robot_ucs)},
                                  {"error_ucs_mm", jvec(e.error_ucs_mm)},
                                  {"distance_mm", e.distance_mm}};
      res.push_back(row);
      if (e.checkpoint) {
        checks.push_back(row);
        for (int k = 0; k < 3; ++k) sum_abs[k] += std::abs(e.error_ucs_mm(k));
        sum_d += e.distance_mm;
        max_d = std::max(max_d, e.distance_mm);
        ++nchecks;
      } else {
        ss += e.distance_mm * e.distance_mm;
        ++fitted;
      }
    }
    j["residuals_mm"] = res_mm;
    j["residuals"] = res;
    j["rms_residual_mm"] = fitted ? std::sqrt(ss / double(fitted)) : 0.0;
    if (nchecks)
      j["checkpoints"] = {{"points", checks},
                          {"mean_abs_error_mm",
                           {sum_abs[0] / double(nchecks), sum_abs[1] / double(nchecks), sum_abs[2] / double(nchecks)}},
                          {"mean_distance_mm", sum_d / double(nchecks)},
                          {"max_distance_mm", max_d}};
    if (!r.check)
      j["match"] = {{"rms_side_error_mm", r.match.rms_side_error_mm},
                    {"next_rms_side_error_mm", std::isfinite(r.match.next_rms_side_error_mm)
                                                   ? nlohmann::json(r.match.next_rms_side_error_mm)
                                                   : nlohmann::json(nullptr)}};
    j["frame"] = {{"name", "ucs"},
                  {"base_T_frame", jmat(r.base_T_ucs)},
                  {"frame_T_camera", jmat(r.base_T_ucs.inverse() * r.base_T_camera)}};
  } else {
    j["frame"] = {{"name", "ucs"}, {"camera_T_frame", jmat(r.camera_T_ucs)}};
  }
  const auto& s = r.search;
  nlohmann::json blocks = {{"found", s.blocks.size()},
                           {"clusters", s.clusters},
                           {"spacing_mm", s.spacing_mm},
                           {"cluster_tolerance_mm", s.cluster_tolerance_mm},
                           {"block_diameter_mm", s.block_diameter_mm},
                           {"ignored", s.ignored}};
  if (s.table_plane) {
    const auto& t = *s.table_plane;
    blocks["table_plane"] = {t(0), t(1), t(2), t(3)};
  }
  j["blocks"] = blocks;
  j["warnings"] = r.warnings;
  j["params"] = r.params;
  j["timing_ms"] = {{"find_blocks", r.find_ms}, {"fit_cones", r.fit_ms}};
  return j;
}

SavedUcs parseUcsResult(const nlohmann::json& j, const std::string& source) {
  auto pose = [&](const char* key) {
    if (!j.contains(key)) throwInput(source, std::string("missing key '") + key + "'");
    const auto& m = j[key];
    std::vector<double> v;
    if (m.is_array() && m.size() == 4)
      for (const auto& row : m)
        if (row.is_array() && row.size() == 4)
          for (const auto& x : row)
            if (x.is_number()) v.push_back(x.get<double>());
    if (v.size() != 16) throwInput(source, std::string(key) + ": expected a 4x4 row-major array of numbers");
    return poseFromValues(v, PoseConvention::Matrix, source + ": " + key);
  };
  if (!j.is_object()) throwInput(source, "expected a JSON object (a weldbench-cli ucs result)");
  SavedUcs s;
  s.camera_T_ucs = pose("camera_T_ucs");
  if (j.contains("base_T_camera")) {
    s.has_robot = true;
    s.base_T_ucs = pose("base_T_ucs");
    s.base_T_camera = pose("base_T_camera");
  }
  return s;
}

}  // namespace wb::ucs
