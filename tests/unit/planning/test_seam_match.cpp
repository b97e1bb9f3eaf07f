// Seam matching (issue 18): the SVD step against a hand-made rotation, the
// determinant fix on a reflected input, Dist by hand, the model library's
// reading and refusals, and the matcher's choices on small cases.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "algorithms/core/error.h"
#include "algorithms/planning/seam_matcher.h"
#include "tests/unit/planning/seam_match_test_util.h"

namespace wb {
namespace {

using Eigen::Vector3d;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RigidTransformSvd, RecoversAHandMadeRotation) {
  // R = Rz(30 deg) Rx(10 deg), t = (1, 2, 3): to_i = R from_i + t exactly.
  const double a = 30 * test::kPi / 180, b = 10 * test::kPi / 180;
  Eigen::Matrix3d Rz, Rx;
  Rz << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  Rx << 1, 0, 0, 0, std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b);
  const Eigen::Matrix3d R = Rz * Rx;
  const Vector3d t(1, 2, 3);
  const std::vector<Vector3d> from = {{0, 0, 0}, {10, 0, 0}, {0, 5, 0}, {0, 0, 7}, {3, -4, 2}};
  std::vector<Vector3d> to;
  for (const auto& p : from) to.push_back(R * p + t);
  bool reflected = true;
  const Eigen::Isometry3d T = rigidTransformSvd(from, to, nullptr, &reflected);
  EXPECT_FALSE(reflected);
  EXPECT_LT((T.linear() - R).norm(), 1e-12);
  EXPECT_LT((T.translation() - t).norm(), 1e-12);
}

TEST(RigidTransformSvd, DeterminantFixOnAReflectedInput) {
  // A planar set mirrored in x (x -> -x): the unconstrained optimum is the
  // reflection diag(-1, 1, 1); the nearest rotation, turning the plane over
  // about y, diag(-1, 1, -1), fits it exactly because the set is planar.
  const std::vector<Vector3d> from = {{1, 0, 0}, {4, 1, 0}, {2, 5, 0}, {-3, 2, 0}};
  std::vector<Vector3d> to;
  for (const auto& p : from) to.emplace_back(-p.x(), p.y(), p.z());
  bool reflected = false;
  const Eigen::Isometry3d T = rigidTransformSvd(from, to, nullptr, &reflected);
  EXPECT_TRUE(reflected);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_LT((T.linear() - Eigen::Vector3d(-1, 1, -1).asDiagonal().toDenseMatrix()).norm(), 1e-12);
  for (std::size_t i = 0; i < from.size(); ++i) EXPECT_LT((T * from[i] - to[i]).norm(), 1e-12);
}

TEST(SeamDist, ByHandOnThreePoints) {
  const std::vector<Vector3d> model = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<Vector3d> observed = {{0, 1, 0}, {1, 0, 2}, {2.5, 0, 0}};
  // Nearest model points: (0,0,0) at 1, (1,0,0) at 2, (2,0,0) at 0.5: (1 + 4 + 0.25) / 3.
  EXPECT_NEAR(seamDist(model, observed), 5.25 / 3, 1e-12);
}

TEST(SeamModelLibrary, ReadsPointsBSplinesAndPoses) {
  const std::string text = R"({"version": 1, "units": "mm", "models": [
    {"name": "line", "points": [[0, 0, 0], [10, 0, 0], [10, 0, 0], [20, 0, 0]], "speed_mm_s": 6},
    {"name": "curve", "bspline": {"degree": 2, "control_points": [[0, 0, 0], [10, 10, 0], [20, 0, 0]]},
     "approach": [0, 0, -2]},
    {"name": "taught", "points": [[0, 0, 0], [5, 0, 0]], "poses": [{"p": [0, 0, 5], "q": [0, 1, 0, 0]},
                                                                  {"p": [5, 0, 5], "q": [0, 1, 0, 0], "v": 4}]}]})";
  const SeamModelLibrary lib = parseSeamModelLibrary(text, "lib.json");
  ASSERT_EQ(lib.models.size(), 3u);
  EXPECT_EQ(lib.models[0].points.size(), 3u);  // the repeated point dropped
  EXPECT_DOUBLE_EQ(lib.models[0].length(), 20);
  EXPECT_DOUBLE_EQ(lib.models[0].speed_mm_s, 6);
  // A quadratic B-spline on those control points: from (0,0,0) to (20,0,0) through its top at (10, 5, 0).
  const auto& c = lib.models[1].points;
  EXPECT_LT((c.front() - Vector3d(0, 0, 0)).norm(), 1e-9);
  EXPECT_LT((c.back() - Vector3d(20, 0, 0)).norm(), 1e-9);
  double top = 0;
  for (const auto& p : c) top = std::max(top, p.y());
  EXPECT_NEAR(top, 5, 0.01);
  EXPECT_LT((lib.models[1].approach - Vector3d(0, 0, -1)).norm(), 1e-12);
  // Without poses: tool Z along the approach, X along the seam.
  const auto poses = seamModelPoses(lib.models[0]);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_LT((poses[1].q * Vector3d::UnitZ() - Vector3d(0, 0, -1)).norm(), 1e-9);
  EXPECT_LT((poses[1].q * Vector3d::UnitX() - Vector3d(1, 0, 0)).norm(), 1e-9);
  EXPECT_EQ(seamModelPoses(lib.models[2]).size(), 2u);
  EXPECT_DOUBLE_EQ(seamModelPoses(lib.models[2])[1].v, 4);
  // Written and read back, the same seams.
  const SeamModelLibrary again = parseSeamModelLibrary(seamModelLibraryToJson(lib).dump(), "again.json");
  ASSERT_EQ(again.models.size(), 3u);
  EXPECT_EQ(again.models[1].points.size(), c.size());
}

TEST(SeamModelLibrary, RefusalsNameTheModelAndTheProblem) {
  auto bad = [](const std::string& text) { return errorOf([&] { parseSeamModelLibrary(text, "lib.json"); }); };
  EXPECT_NE(bad(R"({"models": []})").find("lib.json: models: the library has no models"), std::string::npos);
  EXPECT_NE(bad(R"({"models": [{"name": "A"}]})").find("models[0] \"A\": give the seam as"), std::string::npos);
  EXPECT_NE(bad(R"({"models": [{"name": "B", "points": [[1, 2, 3]]}]})").find("models[0] \"B\": points: fewer than 2"),
            std::string::npos);
  EXPECT_NE(
      bad(R"({"models": [{"name": "C", "points": [[0,0,0],[1,0,0]]}, {"name": "C", "points": [[0,0,0],[1,0,0]]}]})")
          .find("models[1] \"C\": the name is used twice"),
      std::string::npos);
  EXPECT_NE(bad(R"({"models": [{"name": "D", "points": [[0,0,0],[1,0,"x"]]}]})").find("models[0] \"D\": points[1][2]"),
            std::string::npos);
  EXPECT_NE(bad(R"({"models": [{"name": "E", "points": [[0,0,0],[1,0,0]], "approach": [0,0,0]}]})")
                .find("\"E\": approach: zero vector"),
            std::string::npos);
  EXPECT_NE(bad(R"({"models": [{"name": "F", "bspline": {"degree": 3, "control_points": [[0,0,0],[1,0,0]]}}]})")
                .find("needs at least 4"),
            std::string::npos);
  EXPECT_NE(bad("[1, 2").find("lib.json: not valid JSON"), std::string::npos);
}

TEST(SeamModelLibrary, AFolderOfFilesNamesUniqueAcrossThem) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wb_models_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.json") << R"({"models": [{"name": "A", "points": [[0,0,0],[1,0,0]]}]})";
  std::ofstream(dir / "b.json") << R"({"name": "B", "points": [[0,0,0],[0,1,0]]})";  // a file holding one model
  std::ofstream(dir / "notes.txt") << "not a model";
  const SeamModelLibrary lib = loadSeamModelLibrary(dir.string());
  ASSERT_EQ(lib.models.size(), 2u);
  EXPECT_EQ(lib.models[0].name, "A");
  EXPECT_EQ(lib.models[1].name, "B");
  std::ofstream(dir / "c.json") << R"({"models": [{"name": "A", "points": [[0,0,0],[2,0,0]]}]})";
  const std::string e = errorOf([&] { loadSeamModelLibrary(dir.string()); });
  EXPECT_NE(e.find("c.json: models[0] \"A\": the name is used twice"), std::string::npos) << e;
  EXPECT_NE(e.find("a.json"), std::string::npos) << e;
  fs::remove_all(dir);
  EXPECT_NE(errorOf([&] { loadSeamModelLibrary(dir.string()); }).find("cannot open"), std::string::npos);
}

TEST(SeamModelLibrary, FromAPlanTheSeamBelowTheWireTip) {
  Plan plan;
  plan.source = "plan.json";
  PlanWeld w;
  w.id = "1";
  w.speed_mm_s = 7;
  PlanPose a, b;
  a.p = Vector3d(0, 0, 10);
  b.p = Vector3d(30, 0, 10);
  a.q = b.q = Eigen::Quaterniond(0, 1, 0, 0);  // 180 deg about x: tool Z = -z, towards the work below
  w.poses = {a, b};
  plan.welds = {w};
  const SeamModel m = seamModelFromPlan(plan, "taught", 10);
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_LT((m.points[0] - Vector3d(0, 0, 0)).norm(), 1e-12);
  EXPECT_LT((m.points[1] - Vector3d(30, 0, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(m.speed_mm_s, 7);
  plan.welds[0].process = WeldProcess::Spot;
  EXPECT_NE(errorOf([&] { seamModelFromPlan(plan, "x", 0); }).find("no arc weld"), std::string::npos);
}

TEST(SeamMatcher, RefusesTooFewPointsAndAnEmptyLibrary) {
  const SeamModelLibrary lib = test::testLibrary();
  EXPECT_NE(errorOf([&] {
              matchSeam({{0, 0, 0}, {1, 0, 0}}, lib, nullptr, "obs.csv", Progress::none());
            }).find("obs.csv: an observed seam needs at least 3 points, got 2"),
            std::string::npos);
  SeamModelLibrary empty;
  empty.source = "none.json";
  EXPECT_NE(errorOf([&] {
              matchSeam({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}}, empty, nullptr, "obs.csv", Progress::none());
            }).find("none.json"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              matchSeam({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, lib, nullptr, "obs.csv", Progress::none());
            }).find("no length"),
            std::string::npos);
}

TEST(SeamMatcher, NearDuplicatesAndTheCompletePath) {
  // 60 % of the A = 12 S moved by 20 deg and 50 mm: A = 10 and 14 are in the library too.
  const SeamModelLibrary lib = test::testLibrary();
  const SeamModel& truth = *lib.find("S150-A12");
  const test::Observed o = test::observe(truth, 0.1, 0.6, 1200, 20, 50, 0.05, 0.05, 11);
  const SeamMatchResult r = matchSeam(o.points, lib, nullptr, "observed", Progress::none());
  EXPECT_EQ(r.model, "S150-A12");
  ASSERT_EQ(r.scores.size(), lib.models.size());
  EXPECT_EQ(r.path.size(), truth.points.size());  // every pose of the model, also where nobody looked
  EXPECT_LT(test::pathError(truth, r.model_T_observed.inverse(), o.observed_T_model).rms, 0.05);
  // The outliers thrown 2-20 mm off are not inliers; the rest are.
  std::size_t outliers = 0, flagged = 0;
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    outliers += o.outlier[i];
    flagged += o.outlier[i] && r.residuals_mm[i] > 1.0;
  }
  EXPECT_GT(outliers, 30u);
  EXPECT_GE(flagged, outliers * 95 / 100);
  EXPECT_GE(r.inliers, o.points.size() - outliers - 5);
}

TEST(SeamMatcher, PaperMethodInItsRegimeAndOutsideIt) {
  // Seed 004's ICP from the centroids converges for a small motion of a whole seam ...
  const SeamModelLibrary lib = test::testLibrary();
  const SeamModel& truth = *lib.find("saddle-R50-r25");
  // The whole saddle turned by 3 deg and moved by 2 mm, in the model's own frame.
  test::Observed small;
  small.observed_T_model =
      Eigen::Translation3d(2, -1, 1) * Eigen::AngleAxisd(3 * test::kPi / 180, Vector3d(1, 2, 3).normalized());
  for (const auto& q : truth.points) small.points.push_back(small.observed_T_model * q);
  const SeamMatchResult r = matchSeam(small.points, lib, seamMatcherPaperPreset(), "observed", Progress::none());
  EXPECT_EQ(r.method, "paper004");
  EXPECT_EQ(r.model, "saddle-R50-r25");
  // Point-to-point pairs between two samplings (0.5 and 0.4 mm apart) leave
  // a few tenths of a millimetre even without noise: the default's point-to-curve does not.
  EXPECT_LT(test::pathError(truth, r.model_T_observed.inverse(), small.observed_T_model).rms, 0.5);
  const SeamMatchResult ours = matchSeam(small.points, lib, {{"view_check", false}}, "observed", Progress::none());
  EXPECT_LT(test::pathError(truth, ours.model_T_observed.inverse(), small.observed_T_model).rms, 0.01);
  // ... the default also from a pose far from any start.
  const test::Observed far = test::observe(truth, 0.2, 0.4, 800, 20, 50, 0.05, 0.05, 5);
  const SeamMatchResult d = matchSeam(far.points, lib, nullptr, "observed", Progress::none());
  EXPECT_EQ(d.model, "saddle-R50-r25");
  EXPECT_LT(test::pathError(truth, d.model_T_observed.inverse(), far.observed_T_model).rms, 0.1);
}

TEST(SeamMatcher, ASymmetricStretchIsReportedAmbiguous) {
  // A lobe of the S centred on its crest, seen with the view check off: the
  // lobe turned over (mirror image) fits as well and moves the rest of the path.
  const SeamModelLibrary lib = test::testLibrary();
  const SeamModel& truth = *lib.find("S150-A12");
  const test::Observed o = test::observe(truth, 0.1, 0.3, 600, 10, 20, 0.05, 0, 9);
  const SeamMatchResult r =
      matchSeam(o.points, lib, {{"view_check", false}, {"starts", 6}}, "observed", Progress::none());
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("ambiguous placement") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace wb
