// The steel-mesh planner against the simulator's truth (issue 7): gaps on
// both sides of 2 mm, two pairs of bar diameters, part and camera frames;
// the paper's chain on the same scenes with its error beside ours; bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>

#include "algorithms/core/error.h"
#include "algorithms/export/exporter.h"
#include "algorithms/planning/mesh_planner.h"
#include "algorithms/planning/plan.h"
#include "mesh_test_util.h"

using namespace wbtest;
using nlohmann::json;
using wb::MeshResult;

namespace {

// The scenes are simulated once for the whole file.
const wb::SimulatedScan& scene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<wb::SimulatedScan>> cache;
  auto& slot = cache[name];
  if (!slot) {
    const json o = name == "A" ? sceneA() : name == "B" ? sceneB() : sceneC();
    slot = std::make_unique<wb::SimulatedScan>(meshScene(o, "scene" + name + ".pcd"));
  }
  return *slot;
}

std::string inputErrorOf(const wb::Cloud& cloud, const json& params) {
  try {
    wb::planMesh(cloud, params);
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}

// A copy of the scene's cloud with only the points sampled from these surfaces.
std::shared_ptr<wb::Cloud> onlySurfaces(const wb::SimulatedScan& s, const std::vector<std::string>& keep) {
  std::vector<int> wanted;
  for (std::size_t k = 0; k < s.truth["labels"].size(); ++k)
    for (const auto& name : keep)
      if (s.truth["labels"][k] == name) wanted.push_back(int(k));
  wb::Indices idx;
  for (std::size_t i = 0; i < s.cloud->size(); ++i)
    if (std::find(wanted.begin(), wanted.end(), s.labels[i]) != wanted.end()) idx.push_back(int(i));
  auto c = s.cloud->subset(idx);
  c->source = "cropped.pcd";
  return c;
}

void expectMatchesTruth(const std::string& name, const json& params, double max_gap_err) {
  SCOPED_TRACE("scene " + name + " " + params.dump());
  const auto& s = scene(name);
  const MeshResult r = wb::planMesh(*s.cloud, params);
  ASSERT_EQ(r.bars.size(), 4u);
  ASSERT_EQ(r.crossings.size(), 4u);
  // Bars: layer, diameter and axis against the truth's.
  for (const auto& tb : s.truth["bars"]) {
    const Eigen::Vector3d tp = v3(tb["point"]), td = v3(tb["direction"]);
    const wb::MeshBar* best = nullptr;
    double bd = 1e300;
    for (const auto& b : r.bars) {
      const Eigen::Vector3d w = tp - b.point;
      const double d = (w - w.dot(b.direction) * b.direction).norm();
      if (d < bd) bd = d, best = &b;
    }
    ASSERT_NE(best, nullptr);
    EXPECT_LT(bd, 0.1) << "truth bar " << tb["id"];
    EXPECT_EQ(best->layer, tb["layer"].get<std::string>());
    EXPECT_LT(std::acos(std::min(1.0, std::abs(best->direction.dot(td)))) * 180 / M_PI, 0.1);
    EXPECT_NEAR(best->diameter_mm, tb["diameter_mm"].get<double>(), 0.1);
  }
  // The conventions of mesh_planner.h: upper first, (d_u x d_l) . up > 0.
  EXPECT_EQ(r.bars[0].layer, "upper");
  EXPECT_EQ(r.bars[1].layer, "upper");
  EXPECT_GT(r.bars[0].direction.cross(r.bars[2].direction).dot(r.up), 0);
  // Up points to the camera: from the mesh towards the viewpoint.
  const Eigen::Vector3d view = v3(s.truth["viewpoint"]);
  EXPECT_GT((view - r.bars[0].point).normalized().dot(r.up), 0.9);
  for (const auto& c : r.crossings) {
    const CrossingErrors e = crossingErrors(r, c, s.truth);
    EXPECT_LT(std::abs(e.gap), max_gap_err) << "gap " << c.gap_mm;
    EXPECT_TRUE(e.process_right) << "gap " << c.gap_mm;
    EXPECT_LT(e.P, 0.3);
    EXPECT_LT(e.E1, 0.3);
    EXPECT_LT(e.F1, 0.3);
    EXPECT_LT(e.G1, 0.3);
    EXPECT_LT(e.H1, 0.3);
    // The path: E1 for a spot weld; H1 -> E1 -> G1 (and back past 3 mm) for arc.
    if (c.process == wb::WeldProcess::Spot) {
      ASSERT_EQ(c.path.size(), 1u);
      EXPECT_EQ(c.path[0], c.E1);
    } else {
      const std::size_t n = c.gap_mm > 3 ? 5 : 3;
      ASSERT_EQ(c.path.size(), n) << c.gap_mm;
      EXPECT_EQ(c.path[0], c.H1);
      EXPECT_EQ(c.path[1], c.E1);
      EXPECT_EQ(c.path[2], c.G1);
      if (n == 5) {
        EXPECT_EQ(c.path[4], c.H1);
      }
    }
  }
}

}  // namespace

TEST(MeshPlanner, SceneAFittedDiameters) { expectMatchesTruth("A", json::object(), 0.1); }
TEST(MeshPlanner, SceneAGivenDiameters) {
  expectMatchesTruth("A", {{"upper_diameter_mm", 10}, {"lower_diameter_mm", 12}}, 0.1);
}
TEST(MeshPlanner, SceneBFittedDiametersCameraFrame) { expectMatchesTruth("B", json::object(), 0.1); }
TEST(MeshPlanner, SceneBGivenDiametersCameraFrame) {
  expectMatchesTruth("B", {{"upper_diameter_mm", 8}, {"lower_diameter_mm", 14}}, 0.1);
}

TEST(MeshPlanner, PartFrameDirectionsAndPointsEqualTheTruths) {
  // In the part frame the simulator's upper bars run along +x and its lower
  // ones along +y, the signs our conventions choose: E1..H1 compare directly.
  const auto& s = scene("A");
  const MeshResult r = wb::planMesh(*s.cloud, json::object());
  ASSERT_EQ(r.crossings.size(), 4u);
  for (const auto& c : r.crossings) {
    const json& t = nearestTruthCrossing(s.truth, c.P);
    EXPECT_LT((c.E1 - v3(t["E1"])).norm(), 0.3);
    EXPECT_LT((c.F1 - v3(t["F1"])).norm(), 0.3);
    EXPECT_LT((c.G1 - v3(t["G1"])).norm(), 0.3);
    EXPECT_LT((c.H1 - v3(t["H1"])).norm(), 0.3);
    EXPECT_LT((c.M - v3(t["M"])).norm(), 0.3);
    EXPECT_LT((c.N - v3(t["N"])).norm(), 0.3);
  }
  const json j = wb::meshResultToJson(r);
  for (const char* k : {"bars", "crossings"}) ASSERT_TRUE(j.contains(k)) << k;
  for (const char* k : {"id", "layer", "point", "direction", "diameter_mm"}) EXPECT_TRUE(j["bars"][0].contains(k)) << k;
  for (const char* k : {"upper", "lower", "gap_mm", "process", "P", "E1", "F1", "G1", "H1"})
    EXPECT_TRUE(j["crossings"][0].contains(k)) << k;
}

TEST(MeshPlanner, WithoutATableTheMeshPlaneIsUsed) {
  json o = sceneA();
  o["background"] = false;
  o["table_gap_mm"] = 0;  // no support blocks either
  const auto s = meshScene(o, "no_table.pcd");
  const MeshResult r = wb::planMesh(*s.cloud, json::object());
  EXPECT_FALSE(r.background_plane.has_value());
  ASSERT_EQ(r.crossings.size(), 4u);
  for (const auto& c : r.crossings) {
    const CrossingErrors e = crossingErrors(r, c, s.truth);
    EXPECT_LT(std::abs(e.gap), 0.1);
    EXPECT_LT(e.P, 0.3);
  }
}

// The paper's chain on the same scenes (A: 10/12 mm, C: 8/14 mm), its error
// reported next to ours. Its SVD lines sit below the bars' tops, so its gap
// is biased high wherever the two diameters differ (seed 000 table 5: +0.49
// to +0.75 mm on its own scans) and its P lies off the gap's centre.
TEST(MeshPlanner, PaperChainErrorNextToOurs) {
  for (const std::string name : {"A", "C"}) {
    const auto& s = scene(name);
    const MeshResult ours = wb::planMesh(*s.cloud, json::object());
    const MeshResult paper = wb::planMesh(*s.cloud, paperOptions(s.truth));
    ASSERT_EQ(paper.crossings.size(), 4u) << name;
    ASSERT_EQ(ours.crossings.size(), 4u) << name;
    double ours_gap = 0, paper_gap = 0, ours_p = 0, paper_p = 0, paper_signed = 0;
    for (const auto& c : ours.crossings) {
      const auto e = crossingErrors(ours, c, s.truth);
      ours_gap = std::max(ours_gap, std::abs(e.gap));
      ours_p = std::max(ours_p, e.P);
    }
    for (const auto& c : paper.crossings) {
      const auto e = crossingErrors(paper, c, s.truth);
      paper_gap = std::max(paper_gap, std::abs(e.gap));
      paper_p = std::max(paper_p, e.P);
      paper_signed += e.gap / 4;
    }
    std::printf(
        "scene %s (%s / %s mm, noise 0.1 mm, seed %d): largest gap error ours %.3f mm, paper %.3f mm "
        "(mean signed %+.3f); largest P error ours %.3f mm, paper %.3f mm\n",
        name.c_str(), s.truth["upper_diameter_mm"].dump().c_str(), s.truth["lower_diameter_mm"].dump().c_str(),
        s.truth["options"]["seed"].get<int>(), ours_gap, paper_gap, paper_signed, ours_p, paper_p);
    ::testing::Test::RecordProperty("scene" + name + "_gap_error_ours_mm", std::to_string(ours_gap));
    ::testing::Test::RecordProperty("scene" + name + "_gap_error_paper_mm", std::to_string(paper_gap));
    EXPECT_LT(ours_gap, 0.1) << name;
    EXPECT_LT(ours_gap, paper_gap) << name;
    EXPECT_LT(ours_p, paper_p) << name;
    EXPECT_GT(paper_signed, 0) << name << ": the paper's gap should come out too large";
    // Its bars and layers are right nonetheless.
    EXPECT_EQ(paper.bars.size(), 4u);
    for (const auto& c : paper.crossings) EXPECT_EQ(barById(paper, c.upper).layer, "upper");
  }
}

// A T-joint's plates and edges fit as "bars" that cross 50+ mm apart: the
// planner must refuse the scan, not plan welds on it (issue 20).
TEST(MeshPlanner, RefusesAScanThatIsNotAMesh) {
  const wb::SimulatedScan tj = wb::simulate("tjoint", json{{"seed", 1}});
  try {
    const wb::MeshResult r = wb::planMesh(*tj.cloud, json::object());
    FAIL() << "planned " << r.crossings.size() << " crossings on a T-joint";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a steel mesh"), std::string::npos) << e.what();
  }
}

// Strips of a T-joint's plates can also cross at a bridgeable gap (here a
// 100 deg joint welded on both sides in a camera frame: three "bars", one
// "spot weld"); they still hold only a few per cent of what stands above the
// background, where a mesh's bars hold most of it (issue 20 §1).
TEST(MeshPlanner, RefusesATJointWhoseStripsCrossCloseTogether) {
  const wb::SimulatedScan tj = wb::simulate(
      "tjoint",
      json{{"seed", 6}, {"spacing_mm", 0.3}, {"random_pose", true}, {"angle_deg", 100.0}, {"both_sides", true}});
  try {
    const wb::MeshResult r = wb::planMesh(*tj.cloud, json::object());
    FAIL() << "planned " << r.crossings.size() << " crossings on a T-joint";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a steel mesh"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
}

TEST(MeshPlanner, WeldPointsByHand) {
  // Upper bar along x, lower along y, r_u = 5, r_l = 6, P = (0, 0, 10).
  wb::MeshCrossing c;
  c.gap_mm = 3.5;
  c.passes = 1;
  wb::meshWeldPoints(c, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 5, 6, Eigen::Vector3d(0, 0, 10), 2, 3, 2);
  EXPECT_EQ(c.E1, Eigen::Vector3d(0, 5, 10));
  EXPECT_EQ(c.F1, Eigen::Vector3d(6, 0, 10));
  EXPECT_EQ(c.G1, Eigen::Vector3d(6, 5, 10));
  EXPECT_EQ(c.H1, Eigen::Vector3d(-6, 5, 10));
  EXPECT_EQ(c.process, wb::WeldProcess::Arc);
  EXPECT_EQ(c.passes, 2);  // over the 3 mm large gap
  ASSERT_EQ(c.path.size(), 5u);
  EXPECT_EQ(c.path[0], c.H1);
  EXPECT_EQ(c.path[2], c.G1);
  EXPECT_EQ(c.path[4], c.H1);
  c.gap_mm = 1.99;
  wb::meshWeldPoints(c, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 5, 6, Eigen::Vector3d(0, 0, 10), 2, 3, 2);
  EXPECT_EQ(c.process, wb::WeldProcess::Spot);
  ASSERT_EQ(c.path.size(), 1u);
  EXPECT_EQ(c.path[0], c.E1);
  c.gap_mm = 2.5;
  c.passes = 1;
  wb::meshWeldPoints(c, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 5, 6, Eigen::Vector3d(0, 0, 10), 2, 3, 2);
  EXPECT_EQ(c.process, wb::WeldProcess::Arc);
  EXPECT_EQ(c.path.size(), 3u);
}

TEST(MeshPlanner, ThresholdAndPassesAreConfigurable) {
  const auto& s = scene("A");  // gaps 1.2, 2.6, 3.4, 0.8
  const MeshResult r = wb::planMesh(*s.cloud, {{"spot_max_gap_mm", 3.0}, {"large_gap_mm", 10}, {"arc_passes", 3}});
  int spots = 0;
  for (const auto& c : r.crossings) {
    if (c.process == wb::WeldProcess::Spot) {
      ++spots;
      EXPECT_LT(c.gap_mm, 3.0);
    } else {
      EXPECT_EQ(c.passes, 3);
      EXPECT_EQ(c.path.size(), 7u);  // H1, then (E1, G1|H1) three times
    }
  }
  EXPECT_EQ(spots, 3);
}

TEST(MeshPlanner, PlanHasOneWeldPerCrossingAndTheTorchFromAbove) {
  const auto& s = scene("A");
  const MeshResult r = wb::planMesh(*s.cloud, json::object());
  Eigen::Isometry3d base_T_scan = Eigen::Isometry3d::Identity();
  base_T_scan.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  base_T_scan.translation() = Eigen::Vector3d(100, -50, 700);
  wb::PlanFrame frame;
  frame.name = "base";
  frame.frame_T_camera = base_T_scan;
  const wb::Plan plan = wb::meshPlan(r, {{"torch_tilt_deg", 30}, {"arc_speed_mm_s", 7}}, frame);
  EXPECT_EQ(plan.frame_name, "base");
  ASSERT_EQ(plan.welds.size(), r.crossings.size());
  for (std::size_t k = 0; k < plan.welds.size(); ++k) {
    const auto& w = plan.welds[k];
    const auto& c = r.crossings[k];
    EXPECT_EQ(w.process, c.process);
    ASSERT_EQ(w.poses.size(), c.path.size());
    for (std::size_t i = 0; i < w.poses.size(); ++i) EXPECT_LT((w.poses[i].p - base_T_scan * c.path[i]).norm(), 1e-9);
    if (c.process == wb::WeldProcess::Arc) {
      EXPECT_EQ(w.speed_mm_s, 7);
    }
    // Tool Z points down (against up) tilted 30 deg; tool X runs along the upper bar.
    const Eigen::Matrix3d R = base_T_scan.linear().transpose() * w.poses[0].q.toRotationMatrix();
    EXPECT_NEAR(R.col(2).dot(-r.up), std::cos(30 * M_PI / 180), 1e-9);
    EXPECT_NEAR(std::abs(R.col(0).dot(barById(r, c.upper).direction)), 1, 0.01);
    // Tilted away from the upper bar, towards E1's side (+d_lower).
    EXPECT_GT(-R.col(2).dot(barById(r, c.lower).direction), 0.4);
  }
  // The plan round-trips through its parser and an exporter takes it.
  const wb::Plan back = wb::parsePlan(wb::planToJson(plan).dump(), "mesh_plan.json");
  EXPECT_EQ(back.welds.size(), plan.welds.size());
  EXPECT_NO_THROW(
      wb::findExporter("rapid", "test")
          .write(back, wb::exportOptionsFromJson(wb::validateParams(wb::exportOptionsDecl(), json::object(), "t"))));
}

// ---- bad input ----------------------------------------------------------------------------------------------------

TEST(MeshPlannerBadInput, NoBars) {
  const auto& s = scene("A");
  const auto table = onlySurfaces(s, {"table", "support"});
  const std::string m = inputErrorOf(*table, json::object());
  EXPECT_NE(m.find("cropped.pcd"), std::string::npos) << m;
  EXPECT_NE(m.find("no bars found"), std::string::npos) << m;
  wb::Cloud few;
  few.source = "few.pcd";
  for (int i = 0; i < 50; ++i) few.points->push_back(pcl::PointXYZ(float(i), 0, 0));
  EXPECT_NE(inputErrorOf(few, json::object()).find("no bars found"), std::string::npos);
  EXPECT_NE(inputErrorOf(*table, paperOptions(s.truth)).find("no bars found"), std::string::npos);
}

TEST(MeshPlannerBadInput, OnlyOneLayer) {
  const auto& s = scene("A");
  const auto lower = onlySurfaces(s, {"table", "support", "lower_bar"});
  const std::string m = inputErrorOf(*lower, json::object());
  EXPECT_NE(m.find("cropped.pcd"), std::string::npos) << m;
  EXPECT_NE(m.find("only one layer"), std::string::npos) << m;
  EXPECT_NE(m.find("no crossing"), std::string::npos) << m;
  const auto upper = onlySurfaces(s, {"table", "upper_bar"});
  EXPECT_NE(inputErrorOf(*upper, json::object()).find("no crossing"), std::string::npos);
}

TEST(MeshPlannerBadInput, ParallelBarsHaveNoCrossing) {
  // The lower bars, and a copy of them 20 mm higher and 20 mm across: two
  // layers, but parallel.
  const auto& s = scene("A");
  auto c = onlySurfaces(s, {"table", "lower_bar"});
  const std::size_t n = c->size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = (*c->points)[i];
    if (q.z > 1) c->points->push_back(pcl::PointXYZ(q.x + 20, q.y, q.z + 20));
  }
  const std::string m = inputErrorOf(*c, json::object());
  EXPECT_NE(m.find("parallel"), std::string::npos) << m;
  EXPECT_NE(m.find("no crossing"), std::string::npos) << m;
}

TEST(MeshPlannerBadInput, PaperMethodNeedsTheDiameters) {
  const auto& s = scene("A");
  const std::string m = inputErrorOf(*s.cloud, {{"method", "paper"}});
  EXPECT_NE(m.find("sceneA.pcd"), std::string::npos) << m;
  EXPECT_NE(m.find("--upper-diameter-mm"), std::string::npos) << m;
}

TEST(MeshPlannerBadInput, BadParameterValues) {
  const auto& s = scene("A");
  EXPECT_NE(inputErrorOf(*s.cloud, {{"method", "magic"}}).find("method"), std::string::npos);
  EXPECT_NE(inputErrorOf(*s.cloud, {{"upper_diameter_mm", -1}}).find("upper_diameter_mm"), std::string::npos);
  EXPECT_NE(inputErrorOf(*s.cloud, {{"no_such_key", 1}}).find("no_such_key"), std::string::npos);
}
