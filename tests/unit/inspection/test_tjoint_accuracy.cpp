// The issue's accuracy table against the simulator's exact truth: welding
// angle within 0.05 deg, h and b within 0.1 mm, throat within 0.1 mm,
// convexity within 0.15 mm, per-slice legs within 0.15 mm RMS, for noise
// 0.02-0.05 mm, 1 % outliers, with and without a fixture table 2 mm below the
// base, angles 83-92 deg, unequal and varying legs, and random camera frames;
// and (issue 20) a narrow base plate lying on a table that holds more points
// than it, at gaps 0, 2 and 25 mm, with thin and thick plates, clamps,
// weld spatter, tack welds on the rib's far side and a second part beside.
// The paper's pipeline runs on the same scans; its error is printed, not
// bounded (it need not meet ours).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "algorithms/core/error.h"
#include "algorithms/core/params.h"
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/simulation/scan_simulator.h"

namespace {

struct Case {
  const char* name;
  nlohmann::json options;        // simulator options (seed, shape, noise, ...)
  bool table_dominates = false;  // the table holds more points than the base plate (checked)
};

// Test scans are modest (spacing 0.25-0.3 mm) so that the suite stays fast.
std::vector<Case> cases() {
  auto base = [](int seed) {
    return nlohmann::json{{"seed", seed}, {"spacing_mm", 0.25}, {"outlier_fraction", 0.01}, {"noise_mm", 0.03}};
  };
  std::vector<Case> c;
  {
    auto o = base(6001);
    c.push_back({"square 6/6", o});
  }
  {
    auto o = base(6002);
    o.update({{"angle_deg", 83.0}, {"noise_mm", 0.05}, {"convexity_mm", 0.6}});
    c.push_back({"83 deg, noise 0.05", o});
  }
  {
    auto o = base(6003);
    o.update({{"angle_deg", 92.0}, {"leg_height_mm", 5.0}, {"leg_width_mm", 7.5}, {"table_gap_mm", 2.0}});
    c.push_back({"92 deg, legs 5/7.5, table 2 mm", o});
  }
  {
    auto o = base(6004);
    o.update({{"angle_deg", 87.5},
              {"leg_height_mm", 7.0},
              {"leg_width_mm", 5.0},
              {"convexity_mm", 0.9},
              {"noise_mm", 0.02},
              {"table_gap_mm", 2.0}});
    c.push_back({"87.5 deg, legs 7/5, convex 0.9, table 2 mm", o});
  }
  {
    auto o = base(6005);
    o.update({{"leg_height_mm", 5.0}, {"leg_height_end_mm", 8.0}, {"leg_width_mm", 6.5}, {"leg_width_end_mm", 4.5}});
    c.push_back({"legs varying 5-8 / 6.5-4.5", o});
  }
  {
    auto o = base(6006);
    o.update({{"angle_deg", 86.3}, {"leg_height_mm", 6.0}, {"leg_width_mm", 7.0}, {"random_pose", true}});
    c.push_back({"86.3 deg, legs 6/7, random frame", o});
  }
  {
    auto o = base(6007);
    o.update({{"angle_deg", 91.0},
              {"leg_height_mm", 5.0},
              {"leg_width_mm", 5.0},
              {"convexity_mm", -0.3},
              {"noise_mm", 0.05},
              {"table_gap_mm", 2.0},
              {"random_pose", true}});
    c.push_back({"91 deg, concave, table 2 mm, random frame", o});
  }
  {
    auto o = base(6008);
    o.update({{"angle_deg", 84.0},
              {"leg_height_mm", 8.0},
              {"leg_width_mm", 6.0},
              {"leg_height_end_mm", 6.0},
              {"convexity_mm", 1.0},
              {"spacing_mm", 0.3},
              {"random_pose", true}});
    c.push_back({"84 deg, varying h 8-6, convex 1.0, random frame", o});
  }
  {
    auto o = base(6009);
    o.update({{"convexity_mm", 1.8}, {"noise_mm", 0.04}, {"table_gap_mm", 2.0}});
    c.push_back({"strongly convex 1.8, table 2 mm", o});
  }
  // Issue 20 §1: the base plate lies on a fixture table (a plane parallel to
  // its top, one plate thickness plus the gap below it) that reaches beyond
  // the plate on every side and holds more points than the plate: a narrow
  // base plate in a wide field of view. Thin, standard and thick plates.
  auto onTable = [&](int seed, double gap, double thickness) {
    auto o = base(seed);
    o.update({{"base_width_mm", 40.0},
              {"fov_width_mm", 250.0},
              {"fov_height_mm", 250.0},
              {"spacing_mm", 0.3},
              {"table_gap_mm", gap},
              {"base_thickness_mm", thickness}});
    return o;
  };
  c.push_back({"on a table, gap 0", onTable(6010, 0, 8), true});
  c.push_back({"on a table, gap 2", onTable(6011, 2, 8), true});
  c.push_back({"on a table, gap 25", onTable(6012, 25, 8), true});
  c.push_back({"thin 2 mm plate on a table, gap 0", onTable(6013, 0, 2), true});
  c.push_back({"thick 20 mm plate on a table, gap 0", onTable(6014, 0, 20), true});
  {
    auto o = onTable(6015, 2, 5);
    o.update({{"angle_deg", 88.0}, {"leg_height_mm", 5.0}, {"leg_width_mm", 6.5}, {"random_pose", true}});
    c.push_back({"88 deg, 5 mm plate on a table, gap 2, random frame", o, true});
  }
  // Clutter: clamp pads on the base plate's edge, weld spatter beside the bead.
  {
    auto o = base(6016);
    o.update({{"clamps", 3}, {"fov_width_mm", 250.0}, {"fov_height_mm", 250.0}, {"spacing_mm", 0.3}});
    c.push_back({"3 clamps, on a table, gap 0", o});
  }
  {
    auto o = base(6017);
    o.update({{"clamps", 3},
              {"spatter", 300},
              {"fov_width_mm", 250.0},
              {"fov_height_mm", 250.0},
              {"spacing_mm", 0.3},
              {"table_gap_mm", 2.0}});
    c.push_back({"3 clamps, 300 spatter balls, on a table, gap 2", o});
  }
  {
    auto o = onTable(6018, 25, 8);
    o["spatter"] = 200;
    c.push_back({"200 spatter balls, on a table, gap 25", o, true});
  }
  {
    auto o = base(6019);
    o.update({{"spatter", 500}, {"angle_deg", 86.0}, {"table_gap_mm", 2.0}, {"random_pose", true}});
    c.push_back({"500 spatter balls, 86 deg, table 2 mm, random frame", o});
  }
  // A second part: a thicker plate beside the base plate, on the same table.
  {
    auto o = onTable(6021, 0, 8);
    o.update({{"second_part", true}, {"tacks", 3}});
    c.push_back({"a second plate beside (3 tacks on the rib's far side), on a table, gap 0", o, true});
  }
  {
    auto o = base(6022);
    o.update({{"second_part", true},
              {"spatter", 200},
              {"clamps", 2},
              {"fov_width_mm", 250.0},
              {"fov_height_mm", 250.0},
              {"spacing_mm", 0.3},
              {"table_gap_mm", 2.0},
              {"random_pose", true}});
    c.push_back({"a second plate, 2 clamps, 200 spatter, table 2 mm, random frame", o});
  }
  return c;
}

Eigen::Vector3d v3(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// The truth's per-slice leg at the position of `root` along its joint line.
struct TruthLine {
  Eigen::Vector3d p, d;
  std::vector<double> s, h, b, a;
  explicit TruthLine(const nlohmann::json& t) {
    p = v3(t["joint_line"]["point"]);
    d = v3(t["joint_line"]["direction"]).normalized();
    for (const auto& sl : t["slices"]) {
      s.push_back(sl["s_mm"].get<double>());
      h.push_back(sl["leg_height_mm"].get<double>());
      b.push_back(sl["leg_width_mm"].get<double>());
      a.push_back(sl["throat_mm"].get<double>());
    }
  }
  double at(const std::vector<double>& v, const Eigen::Vector3d& root) const {
    const double x = std::clamp((root - p).dot(d), s.front(), s.back());
    std::size_t k = 1;
    while (k + 1 < s.size() && s[k] < x) ++k;
    const double f = (x - s[k - 1]) / (s[k] - s[k - 1]);
    return v[k - 1] + f * (v[k] - v[k - 1]);
  }
};

double planeAngleDeg(const Eigen::Vector4d& a, const nlohmann::json& t) {
  const Eigen::Vector3d n = v3(t);
  return std::acos(std::clamp(a.head<3>().normalized().dot(n.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

struct Errors {
  double angle = NAN, h = NAN, b = NAN, throat = NAN, convexity = NAN, h_rms = NAN, b_rms = NAN;
};

Errors errorsOf(const wb::TJointResult& r, const nlohmann::json& truth) {
  Errors e;
  const TruthLine line(truth);
  e.angle = r.angle_deg - truth["angle_deg"].get<double>();
  // The means over the measured stretch of weld against the truth over the same stretch.
  double th = 0, tb = 0, ta = 0, sh = 0, sb = 0;
  int n = 0;
  for (const auto& s : r.slices) {
    if (!s.valid) continue;
    const double h = line.at(line.h, s.root), b = line.at(line.b, s.root);
    th += h, tb += b, ta += line.at(line.a, s.root);
    sh += (s.leg_height_mm - h) * (s.leg_height_mm - h);
    sb += (s.leg_width_mm - b) * (s.leg_width_mm - b);
    ++n;
  }
  if (n == 0) return e;
  e.h = r.summary.at("leg_height_mm").mean - th / n;
  e.b = r.summary.at("leg_width_mm").mean - tb / n;
  e.throat = r.summary.at("throat_mm").mean - ta / n;
  if (r.summary.count("convexity_mm"))
    e.convexity = r.summary.at("convexity_mm").mean - truth["convexity_mm"].get<double>();
  e.h_rms = std::sqrt(sh / n);
  e.b_rms = std::sqrt(sb / n);
  return e;
}

void printRow(const char* who, const Errors& e) {
  std::printf("    %-8s angle %+8.4f  h %+7.3f  b %+7.3f  throat %+7.3f  convexity %+7.3f  rms h %.3f b %.3f\n", who,
              e.angle, e.h, e.b, e.throat, e.convexity, e.h_rms, e.b_rms);
}

class Accuracy : public ::testing::TestWithParam<int> {};

TEST_P(Accuracy, MeetsTheIssueBoundsAndReportsThePaper) {
  const Case c = cases()[std::size_t(GetParam())];
  const wb::SimulatedScan scan = wb::simulate("tjoint", c.options);
  const nlohmann::json& t = scan.truth;
  if (c.table_dominates) {
    // The scene is the one the issue describes: more table than plate in view.
    const auto& names = t["labels"];
    std::size_t table = 0, plate = 0;
    for (int l : scan.labels) {
      if (l < 0) continue;
      table += names[std::size_t(l)] == "table";
      plate += names[std::size_t(l)] == "base_plate";
    }
    ASSERT_GT(table, plate) << c.name;
    const Eigen::Vector4d tp(t["table_plane"][0], t["table_plane"][1], t["table_plane"][2], t["table_plane"][3]);
    const Eigen::Vector4d bp(t["base_plane"][0], t["base_plane"][1], t["base_plane"][2], t["base_plane"][3]);
    ASSERT_GT(tp.head<3>().dot(bp.head<3>()), 1 - 1e-12) << "the table is parallel to the base plate";
    ASSERT_NEAR(tp(3) - bp(3), t["base_thickness_mm"].get<double>() + c.options["table_gap_mm"].get<double>(), 1e-9);
  }
  const auto params = wb::validateParams(wb::tjointDecl(), nlohmann::json::object(), "test");
  const wb::TJointResult r = wb::inspectTJoint(*scan.cloud, params);
  const Errors e = errorsOf(r, t);
  std::printf("  %s (seed %d, %zu points): truth angle %.2f h %.3f b %.3f throat %.3f convexity %.2f\n", c.name,
              c.options["seed"].get<int>(), scan.cloud->size(), t["angle_deg"].get<double>(),
              t["leg_height_mm"].get<double>(), t["leg_width_mm"].get<double>(), t["throat_mm"].get<double>(),
              t["convexity_mm"].get<double>());
  printRow("ours", e);
  std::printf("    ours     timing:");
  for (const auto& [step, ms] : r.timing_ms) std::printf(" %s %.0f", step.c_str(), ms);
  std::printf(" ms\n");
  EXPECT_LT(std::abs(e.angle), 0.05) << c.name;
  EXPECT_LT(std::abs(e.h), 0.1) << c.name;
  EXPECT_LT(std::abs(e.b), 0.1) << c.name;
  EXPECT_LT(std::abs(e.throat), 0.1) << c.name;
  EXPECT_LT(std::abs(e.convexity), 0.15) << c.name;
  EXPECT_LE(e.h_rms, 0.15) << c.name;
  EXPECT_LE(e.b_rms, 0.15) << c.name;
  // The geometry the numbers rest on.
  EXPECT_LT(planeAngleDeg(r.base_plane, t["base_plane"]), 0.05);
  EXPECT_LT(planeAngleDeg(r.rib_plane, t["rib_plane"]), 0.05);
  const Eigen::Vector3d tp = v3(t["joint_line"]["point"]), td = v3(t["joint_line"]["direction"]);
  EXPECT_GT(r.joint_direction.dot(td), std::cos(0.05 * M_PI / 180));
  EXPECT_LT((r.joint_point - tp).cross(td).norm(), 0.05) << "root line offset";
  EXPECT_NEAR((r.joint_point - tp).dot(td), 0.0, 1.0) << "weld start";
  EXPECT_NEAR(r.weld_length_mm, t["weld_length_mm"].get<double>(), 2.0);
  // Slices cover the whole weld and nearly all are measured.
  int valid = 0;
  for (const auto& s : r.slices) valid += s.valid;
  EXPECT_GE(valid, int(0.97 * r.slices.size()));

  // The paper's pipeline on the same scan, as published (its pass-through
  // ranges assume its frame, so on a random camera frame it has nothing).
  // The simulator's part frame has the weld along y and the weld side at +x;
  // the paper's has the weld along x and the base towards +y.
  // Its pass-through keeps 30 mm of weld here (x -15..15 instead of the
  // paper's -90..90) so that its FPFH stays quick in a unit test; the
  // benchmark runs it on the whole weld.
  nlohmann::json paper_options = {{"pass_x_min", -15.0}, {"pass_x_max", 15.0}};
  if (!c.options.value("random_pose", false))
    paper_options["pose"] = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const auto pp = wb::validateParams(wb::tjointPaperDecl(), paper_options, "test");
  try {
    const wb::TJointResult pr = wb::inspectTJointPaper(*scan.cloud, pp);
    printRow("paper", errorsOf(pr, t));
  } catch (const wb::InputError& err) {
    std::printf("    paper    no result: %s\n", err.what());
  }
}

INSTANTIATE_TEST_SUITE_P(Issue6, Accuracy, ::testing::Range(0, int(cases().size())));

// Every slice's legs follow a leg size that varies along the weld.
TEST(Accuracy, VaryingLegsFollowedSliceBySlice) {
  const auto c = cases()[4];
  const wb::SimulatedScan scan = wb::simulate("tjoint", c.options);
  const TruthLine line(scan.truth);
  const auto r = wb::inspectTJoint(*scan.cloud, wb::validateParams(wb::tjointDecl(), nlohmann::json::object(), "test"));
  double worst = 0;
  for (const auto& s : r.slices) {
    if (!s.valid) continue;
    worst = std::max(worst, std::abs(s.leg_height_mm - line.at(line.h, s.root)));
    worst = std::max(worst, std::abs(s.leg_width_mm - line.at(line.b, s.root)));
  }
  EXPECT_LT(worst, 0.3) << "largest single-slice leg error";
  // The ends differ by the programmed 3 mm (h) and 2 mm (b).
  const auto& first = r.slices.front();
  const auto& last = r.slices.back();
  EXPECT_NEAR(last.leg_height_mm - first.leg_height_mm, line.at(line.h, last.root) - line.at(line.h, first.root), 0.2);
  EXPECT_NEAR(last.leg_width_mm - first.leg_width_mm, line.at(line.b, last.root) - line.at(line.b, first.root), 0.2);
}

// A clamp pad in front of the joint hides the bead's middle (its shadow
// from the camera covers the root there): the weld runs on behind it, so the
// whole weld is measured, the hidden slices left unmeasured (issue 20 §1).
TEST(Accuracy, AClampHidingTheBeadDoesNotEndTheWeld) {
  const nlohmann::json o = {{"seed", 6020},          {"spacing_mm", 0.3},     {"outlier_fraction", 0.01},
                            {"noise_mm", 0.03},      {"base_width_mm", 71.0}, {"clamps", 1},
                            {"fov_width_mm", 250.0}, {"fov_height_mm", 250.0}};
  const wb::SimulatedScan scan = wb::simulate("tjoint", o);
  const nlohmann::json& t = scan.truth;
  const auto r = wb::inspectTJoint(*scan.cloud, wb::validateParams(wb::tjointDecl(), nlohmann::json::object(), "test"));
  EXPECT_NEAR(r.weld_length_mm, t["weld_length_mm"].get<double>(), 2.0);
  const Eigen::Vector3d tp = v3(t["joint_line"]["point"]), td = v3(t["joint_line"]["direction"]);
  EXPECT_NEAR((r.joint_point - tp).dot(td), 0.0, 1.0) << "weld start";
  // The clamp (20 mm long, centred on the weld) hides some slices; the rest are measured.
  int valid = 0, hidden = 0;
  for (const auto& sl : r.slices) {
    if (sl.valid) {
      ++valid;
      continue;
    }
    ++hidden;
    EXPECT_LT(std::abs((sl.root - tp).dot(td) - 0.5 * t["weld_length_mm"].get<double>()), 15.0) << sl.problem;
  }
  EXPECT_GT(hidden, 5);
  EXPECT_GE(valid, int(r.slices.size()) - 25);
  const Errors e = errorsOf(r, t);
  printRow("ours", e);
  EXPECT_LT(std::abs(e.angle), 0.05);
  EXPECT_LT(std::abs(e.h), 0.1);
  EXPECT_LT(std::abs(e.b), 0.1);
  EXPECT_LE(e.h_rms, 0.15);
  EXPECT_LE(e.b_rms, 0.15);
}

}  // namespace
