// The whole UCS chain against the simulator's truth: camera_T_ucs, taught
// points matched by their triangle, base_T_camera over a 300 x 200 x 150 mm
// work volume with 0.05 mm touch noise, exactness without noise,
// checkpoints, the paper's recipe, and the degenerate scenes (a block
// missing, two blocks merged, collinear apexes) with their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/recipe/recipe.h"
#include "calibration/ucs/ucs_calibration.h"
#include "ucs_test_util.h"

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using wb::ucs::TaughtPoint;

using wb::kPi;

struct Scene {
  wb::SimulatedScan scan;
  std::vector<Vector3d> apex;  // truth, scan frame
};

Scene simulateScene(const nlohmann::json& params) {
  Scene s{wb::simulate("cones", params), {}};
  s.scan.cloud->source = "sim.pcd";
  s.apex = wbtest::truthApexes(s.scan.truth);
  return s;
}

// The default small scene: its layout's longest side runs from the
// simulator's PA to PB and PA, PB, PC are counter-clockwise, so the
// camera-side labelling rule names the blocks as the truth does.
const Scene& sceneA() {
  static const Scene s = simulateScene(wbtest::smallConeScene(21, 0.05));
  return s;
}

// Blocks spread over the 300 x 200 mm table area, as a cell would use them.
// The camera's roll is random, so the field of view is a square that holds
// the area at any roll.
nlohmann::json wideScene(std::uint64_t seed, double noise_mm, int count = 3) {
  return {{"seed", seed},
          {"noise_mm", noise_mm},
          {"outlier_fraction", noise_mm > 0 ? 0.01 : 0.0},
          {"spacing_mm", 0.3},
          {"fov_width_mm", 330},
          {"fov_height_mm", 330},
          {"block_radius_mm", 16},
          {"block_height_mm", 25},
          {"cone_depth_mm", 12},
          {"count", count},
          {"positions", count == 3 ? "-95,-60;100,-50;5,70" : "-95,-60;100,-50;5,70;-75,45"},
          {"random_pose", true}};
}

// A user frame on the robot's table, chosen by hand: the robot's base_T_ucs.
Isometry3d chosenBaseTUcs() {
  Isometry3d t = Isometry3d::Identity();
  t.linear() =
      (Eigen::AngleAxisd(35 * kPi / 180, Vector3d::UnitZ()) * Eigen::AngleAxisd(1.5 * kPi / 180, Vector3d::UnitY()) *
       Eigen::AngleAxisd(-0.8 * kPi / 180, Vector3d::UnitX()))
          .toRotationMatrix();
  t.translation() = Vector3d(820, -240, 415);
  return t;
}

// Taught points from truth: the chosen base_T_ucs applied to the truth
// apexes in the truth UCS, plus touch noise (per coordinate, 1 sigma).
std::vector<TaughtPoint> teach(const Scene& s, const std::vector<int>& order, double noise_mm, std::uint64_t seed) {
  const Isometry3d base_T_camera = chosenBaseTUcs() * wbtest::pose(s.scan.truth["camera_T_ucs"]).inverse();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, noise_mm > 0 ? noise_mm : 1);
  std::vector<TaughtPoint> out;
  for (int i : order) {
    TaughtPoint t;
    t.name = wb::ucs::defaultPointName(out.size());
    t.line = out.size() + 2;
    t.position = base_T_camera * s.apex[std::size_t(i)];
    if (noise_mm > 0) t.position += Vector3d(n(rng), n(rng), n(rng));
    out.push_back(t);
  }
  return out;
}

// Largest error of base_T_camera over the corners of the work volume (the
// error of a rigid map is largest at a corner of a box): x in [-150, 150],
// y in [-100, 100], z in [0, 150] mm in the part frame (the table's blocks
// area), taken into the scan frame by the truth's camera_T_part.
double workVolumeError(const Scene& s, const Isometry3d& base_T_camera) {
  const Isometry3d truth = chosenBaseTUcs() * wbtest::pose(s.scan.truth["camera_T_ucs"]).inverse();
  const Isometry3d camera_T_part = wbtest::pose(s.scan.truth["camera_T_part"]);
  double worst = 0;
  for (double x : {-150.0, 150.0})
    for (double y : {-100.0, 100.0})
      for (double z : {0.0, 150.0}) {
        const Vector3d p = camera_T_part * Vector3d(x, y, z);
        worst = std::max(worst, (base_T_camera * p - truth * p).norm());
      }
  return worst;
}

wb::ucs::UcsResult run(const Scene& s, const std::vector<TaughtPoint>& taught = {},
                       const nlohmann::json& params = nlohmann::json::object()) {
  wb::ucs::UcsInput in;
  in.scan = s.scan.cloud;
  in.params = params;
  in.taught = taught;
  in.taught_source = "taught.csv";
  return wb::ucs::calibrateUcs(in);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180 / kPi;
}

TEST(UcsCalibration, CameraFrameMatchesTheTruth) {
  const Scene& s = sceneA();
  const Isometry3d truth = wbtest::pose(s.scan.truth["camera_T_ucs"]);
  const auto r = run(s);
  ASSERT_EQ(r.cones.size(), 3u);
  EXPECT_EQ(r.cones[0].label, "PA");
  EXPECT_EQ(r.cones[2].label, "PC");
  for (int k = 0; k < 3; ++k) EXPECT_LT((r.cones[std::size_t(k)].fit.cone.apex - s.apex[std::size_t(k)]).norm(), 0.05);
  EXPECT_LT((r.camera_T_ucs.translation() - truth.translation()).norm(), 0.05);
  EXPECT_LT(angleDeg(r.camera_T_ucs.linear(), truth.linear()), 0.02);
  EXPECT_FALSE(r.has_robot);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];

  // The paper's rule: the same origin and X, Z and Y reversed.
  const auto paper = run(s, {}, {{"z_rule", "paper"}});
  EXPECT_LT((paper.camera_T_ucs.linear().col(0) - truth.linear().col(0)).norm(), 1e-3);
  EXPECT_LT((paper.camera_T_ucs.linear().col(1) + truth.linear().col(1)).norm(), 1e-3);
  EXPECT_LT((paper.camera_T_ucs.linear().col(2) + truth.linear().col(2)).norm(), 1e-3);
  ASSERT_FALSE(paper.warnings.empty());  // its Z points into the table
  EXPECT_NE(paper.warnings[0].find("Z points away from the cone openings"), std::string::npos);

  // The JSON contract (DESIGN §4) and reading the frames back.
  const auto j = wb::ucs::ucsResultToJson(r);
  for (const char* k : {"cones", "camera_T_ucs"}) EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"apex", "axis", "half_angle_deg", "rms_mm", "points", "apex_std_mm"})
    EXPECT_TRUE(j["cones"][0].contains(k)) << k;
  EXPECT_FALSE(j.contains("base_T_camera"));
  const auto saved = wb::ucs::parseUcsResult(nlohmann::json::parse(j.dump()), "saved.json");
  EXPECT_LT((saved.camera_T_ucs.matrix() - r.camera_T_ucs.matrix()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(UcsCalibration, TaughtPointsNameTheBlocksByTheirTriangle) {
  const Scene& s = sceneA();
  // The technician calls the simulator's PC "PA", its PA "PB", its PB "PC".
  const std::vector<int> order = {2, 0, 1};
  const auto r = run(s, teach(s, order, 0.05, 3));
  ASSERT_TRUE(r.has_robot);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(r.cones[std::size_t(k)].label, wb::ucs::defaultPointName(std::size_t(k)));
    EXPECT_LT((r.cones[std::size_t(k)].fit.cone.apex - s.apex[std::size_t(order[std::size_t(k)])]).norm(), 0.05);
  }
  // camera_T_ucs follows the taught names; base_T_ucs is the taught frame.
  const Isometry3d want = wb::ucs::threePointFrame(s.apex[2], s.apex[0], s.apex[1], wb::ucs::ZRule::Vendor, "t");
  EXPECT_LT((r.camera_T_ucs.translation() - want.translation()).norm(), 0.05);
  EXPECT_LT(angleDeg(r.camera_T_ucs.linear(), want.linear()), 0.05);
  ASSERT_EQ(r.residuals.size(), 3u);
  for (const auto& e : r.residuals) EXPECT_LT(e.distance_mm, 0.3);
  const auto j = wb::ucs::ucsResultToJson(r);
  for (const char* k : {"base_T_ucs", "base_T_camera", "residuals_mm", "frame"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["residuals_mm"].size(), 3u);
}

TEST(UcsCalibration, BaseTCameraMapsTheWorkVolumeWithinThreeTenthsOfAMillimetre) {
  const Scene s = simulateScene(wideScene(8, 0.05));
  double worst_lsq = 0, worst_three = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto taught = teach(s, {0, 1, 2}, 0.05, seed);
    const auto r = run(s, taught);
    const auto r3 = run(s, taught, {{"frame_fit", "three_point"}});
    worst_lsq = std::max(worst_lsq, workVolumeError(s, r.base_T_camera));
    worst_three = std::max(worst_three, workVolumeError(s, r3.base_T_camera));
    // base_T_ucs is the taught frame, close to the chosen one.
    EXPECT_LT((r.base_T_ucs.translation() - chosenBaseTUcs().translation()).norm(), 0.3);
  }
  std::printf(
      "work volume 300 x 200 x 150 mm, touch noise 0.05 mm, 5 seeds: worst %.3f mm (least squares), "
      "%.3f mm (three-point composition)\n",
      worst_lsq, worst_three);
  EXPECT_LT(worst_lsq, 0.3);
  EXPECT_LT(worst_three, 0.3);
}

TEST(UcsCalibration, NoiseFreeScanAndTouchesAreExact) {
  const Scene s = simulateScene(wideScene(9, 0.0));
  const auto r = run(s, teach(s, {0, 1, 2}, 0, 1));
  for (int k = 0; k < 3; ++k) EXPECT_LT((r.cones[std::size_t(k)].fit.cone.apex - s.apex[std::size_t(k)]).norm(), 1e-3);
  EXPECT_LT(workVolumeError(s, r.base_T_camera), 2e-3);
  EXPECT_LT((r.base_T_ucs.matrix() - chosenBaseTUcs().matrix()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(UcsCalibration, CheckpointsReportTheErrorPerUcsAxis) {
  const Scene s = simulateScene(wideScene(10, 0.05, 4));
  auto taught = teach(s, {0, 1, 2, 3}, 0, 1);
  // The fourth block touched 1 mm off along the user frame's X: the camera
  // sees it 1 mm short of the robot (camera - robot = -1 mm in X).
  taught[3].position += chosenBaseTUcs().linear() * Vector3d(1, 0, 0);
  const auto r = run(s, taught, {{"fit_points", 3}});
  ASSERT_EQ(r.residuals.size(), 4u);
  EXPECT_FALSE(r.residuals[2].checkpoint);
  ASSERT_TRUE(r.residuals[3].checkpoint);
  EXPECT_NEAR(r.residuals[3].error_ucs_mm.x(), -1, 0.05);
  EXPECT_NEAR(r.residuals[3].error_ucs_mm.y(), 0, 0.05);
  EXPECT_NEAR(r.residuals[3].error_ucs_mm.z(), 0, 0.05);
  const auto j = wb::ucs::ucsResultToJson(r);
  ASSERT_TRUE(j.contains("checkpoints"));
  EXPECT_NEAR(j["checkpoints"]["mean_abs_error_mm"][0].get<double>(), 1, 0.05);
  // The frame for planning: frame_T_camera takes a fitted apex to the
  // robot's user-frame coordinates of its touch.
  const Isometry3d frame_T_camera = wbtest::pose(j["frame"]["frame_T_camera"]);
  const Vector3d in_ucs = chosenBaseTUcs().inverse() * taught[1].position;
  EXPECT_LT((frame_T_camera * r.cones[1].fit.cone.apex - in_ucs).norm(), 0.05);
  // All four in the fit: the displaced touch pulls the residuals up.
  const auto all = run(s, taught);
  EXPECT_FALSE(all.residuals[3].checkpoint);
  EXPECT_GT(all.residuals[3].distance_mm, 0.5);
}

TEST(UcsCalibration, CheckingASavedCalibrationOnBlocksPlacedElsewhere) {
  // Calibrate, save, then move the blocks (same camera: the simulator's
  // camera depends on the seed, not on the positions) and touch them again.
  const Scene s = simulateScene(wideScene(8, 0.05));
  const auto calib = run(s, teach(s, {0, 1, 2}, 0.05, 1));
  const auto saved = wb::ucs::parseUcsResult(wb::ucs::ucsResultToJson(calib), "calib.json");
  nlohmann::json moved = wideScene(8, 0.05);
  moved["positions"] = "-40,30;70,-45;85,55";
  const Scene m = simulateScene(moved);
  ASSERT_EQ(m.scan.truth["camera_T_part"], s.scan.truth["camera_T_part"]);
  // The same chosen base_T_ucs and camera: taught = truth base_T_camera · apex.
  const Isometry3d base_T_camera = chosenBaseTUcs() * wbtest::pose(s.scan.truth["camera_T_ucs"]).inverse();
  std::vector<TaughtPoint> taught;
  for (int k : {2, 0}) {  // two of the three, in another order
    TaughtPoint t;
    t.name = "check " + std::to_string(k);
    t.line = taught.size() + 2;
    t.position = base_T_camera * m.apex[std::size_t(k)];
    taught.push_back(t);
  }
  wb::ucs::UcsInput in;
  in.scan = m.scan.cloud;
  in.taught = taught;
  in.taught_source = "check.csv";
  const auto r = wb::ucs::checkUcs(in, saved, "calib.json");
  ASSERT_EQ(r.residuals.size(), 2u);
  for (const auto& e : r.residuals) {
    EXPECT_TRUE(e.checkpoint);
    EXPECT_LT(e.distance_mm, 0.3) << e.label;
  }
  EXPECT_EQ(r.cones[0].label, "check 2");
  EXPECT_LT((r.cones[0].fit.cone.apex - m.apex[2]).norm(), 0.05);
  const auto j = wb::ucs::ucsResultToJson(r);
  EXPECT_EQ(j["mode"], "check");
  EXPECT_EQ(j["checkpoints"]["points"].size(), 2u);
  // The camera moved by 5 mm: the check says so, naming the files.
  in.taught[0].position += Vector3d(5, 0, 0);
  const std::string msg = errorOf([&] { wb::ucs::checkUcs(in, saved, "calib.json"); });
  const std::string head =
      "check.csv: line 2: taught point 1 (check 2) has no fitted cone within 2 mm (the nearest is ";
  ASSERT_EQ(msg.find(head), 0u) << msg;
  EXPECT_NEAR(std::stod(msg.substr(head.size())), 5.0, 0.3) << msg;
  EXPECT_NE(msg.find("through calib.json"), std::string::npos) << msg;
}

TEST(UcsCalibration, ThePapersRecipeFindsTheBlocks) {
  const Scene& s = sceneA();
  wb::ucs::UcsInput in;
  in.scan = s.scan.cloud;
  in.recipe_source = std::string(WB_SOURCE_DIR) + "/resources/presets/seed003_cone_blocks.json";
  in.recipe = wb::loadRecipe(in.recipe_source, wb::builtinStages());
  const auto r = wb::ucs::calibrateUcs(in);
  ASSERT_EQ(r.cones.size(), 3u);
  EXPECT_FALSE(r.search.recipe_stages.empty());
  for (int k = 0; k < 3; ++k) EXPECT_LT((r.cones[std::size_t(k)].fit.cone.apex - s.apex[std::size_t(k)]).norm(), 0.05);
}

// Removes a block: every point within its radius + 2 mm of its axis.
std::shared_ptr<wb::Cloud> withoutBlock(const Scene& s, int block) {
  auto cloud = std::make_shared<wb::Cloud>(*s.scan.cloud);
  cloud->points.reset(new pcl::PointCloud<pcl::PointXYZ>(*s.scan.cloud->points));
  const auto& c = s.scan.truth["cones"][std::size_t(block)];
  const Vector3d a = wbtest::vec(c["apex"]), u = wbtest::vec(c["axis"]);
  const double r = c["radius_mm"].get<double>() + 2;
  pcl::PointCloud<pcl::PointXYZ> kept;
  for (const auto& p : *cloud->points) {
    const Vector3d w = p.getVector3fMap().cast<double>() - a;
    if ((w - w.dot(u) * u).norm() > r) kept.push_back(p);
  }
  *cloud->points = kept;
  return cloud;
}

TEST(UcsDegenerate, ABlockMissing) {
  const Scene& s = sceneA();
  wb::ucs::UcsInput in;
  in.scan = withoutBlock(s, 1);
  const std::string msg = errorOf([&] { wb::ucs::calibrateUcs(in); });
  EXPECT_NE(msg.find("sim.pcd: found 2 cone blocks, at least 3 are needed for a user frame"), std::string::npos) << msg;
  // Three found where four are expected.
  in.scan = s.scan.cloud;
  in.params = {{"blocks", 4}};
  const std::string four = errorOf([&] { wb::ucs::calibrateUcs(in); });
  EXPECT_NE(four.find("sim.pcd: found 3 cone blocks, expected 4"), std::string::npos) << four;
  // A fourth taught point with no block under it.
  in.params = nlohmann::json::object();
  auto taught = teach(s, {0, 1, 2}, 0, 1);
  taught.push_back(taught[0]);
  taught[3].position += Vector3d(60, 40, 0);
  taught[3].name = "P4";
  taught[3].line = 5;
  in.taught = taught;
  in.taught_source = "taught.csv";
  const std::string extra = errorOf([&] { wb::ucs::calibrateUcs(in); });
  EXPECT_NE(extra.find("taught.csv: line 5: taught point 4 (P4) has no fitted cone within 2 mm (every cone is "
                       "taken): a block missing from the scan"),
            std::string::npos)
      << extra;
}

TEST(UcsDegenerate, TwoBlocksMergedInOneCluster) {
  // Blocks 0 and 1 of 16 mm radius with centres 33 mm apart: a 1 mm gap,
  // bridged by a 2 mm cluster gap.
  nlohmann::json p = wbtest::smallConeScene(5, 0.05);
  p["positions"] = "-40,-25;-7,-25;5,35";
  const Scene s = simulateScene(p);
  const std::string msg = errorOf([&] { run(s, {}, {{"cluster_tolerance_mm", 2.0}}); });
  EXPECT_NE(msg.find("two blocks touching, merged into one cluster"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cluster_tolerance_mm, now 2"), std::string::npos) << msg;
}

TEST(UcsDegenerate, CollinearApexes) {
  // Four blocks, the last three in a line; the first is taken away.
  nlohmann::json p = wbtest::smallConeScene(6, 0.05);
  p["count"] = 4;
  p["positions"] = "0,70;-60,0;60,3;0,1";
  const Scene s = simulateScene(p);
  wb::ucs::UcsInput in;
  in.scan = withoutBlock(s, 0);
  const std::string msg = errorOf([&] { wb::ucs::calibrateUcs(in); });
  EXPECT_NE(msg.find("sim.pcd: the apexes PA, PB, PC: the three points are nearly in a line"), std::string::npos)
      << msg;
  // Taught points in a line are refused by name too.
  std::vector<TaughtPoint> line(3);
  for (int k = 0; k < 3; ++k) line[std::size_t(k)].position = Vector3d(100.0 * k, 0.5 * k * k, 0);
  in.scan = s.scan.cloud;
  in.taught = line;
  in.taught_source = "taught.csv";
  const std::string taught = errorOf([&] { wb::ucs::calibrateUcs(in); });
  EXPECT_NE(taught.find("taught.csv: the taught points PA, PB, PC: the three points are nearly in a line"),
            std::string::npos)
      << taught;
}

TEST(UcsDegenerate, BadParametersAreInputErrors) {
  const Scene& s = sceneA();
  const std::string msg = errorOf([&] { run(s, {}, {{"z_rule", "sideways"}}); });
  EXPECT_NE(msg.find("z_rule"), std::string::npos) << msg;
  const std::string fp = errorOf([&] { run(s, teach(s, {0, 1, 2}, 0, 1), {{"fit_points", 2}}); });
  EXPECT_NE(fp.find("fit_points = 2: a rigid fit needs at least 3 points"), std::string::npos) << fp;
}

}  // namespace
