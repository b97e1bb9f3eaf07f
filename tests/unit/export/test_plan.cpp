// The plan format (DESIGN §4): parsing, the refusals with their JSON paths,
// and the atomic writer.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "algorithms/core/error.h"
#include "algorithms/planning/plan.h"

namespace {

using nlohmann::json;

json goodPlan() {
  return {
      {"units", "mm"},
      {"frame", {{"name", "table"}, {"base_T_frame", json::parse("[[0,-1,0,1000],[1,0,0,0],[0,0,1,200],[0,0,0,1]]")}}},
      {"tool", {{"name", "torch"}, {"flange_T_tcp", json::parse("[[1,0,0,0],[0,1,0,0],[0,0,1,300],[0,0,0,1]]")}}},
      {"welds",
       {{{"id", "w1"},
         {"process", "arc"},
         {"poses", {{{"p", {100, 0, 0}}, {"q", {0, 1, 0, 0}}}, {{"p", {200, 0, 0}}, {"q", {0, 1, 0, 0}}}}},
         {"speed_mm_s", 8.5},
         {"layer", 2},
         {"bead", 3}},
        {{"id", 7}, {"process", "spot"}, {"poses", {{{"p", {100, 50, 0}}, {"q", {0, 2e-4, 0, 0.99999998}}}}}}}}};
}

std::string error(const json& plan) {
  try {
    wb::parsePlan(plan.dump(), "plan.json");
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Plan, ParsesEveryField) {
  const wb::Plan p = wb::parsePlan(goodPlan().dump(), "plan.json");
  EXPECT_EQ(p.source, "plan.json");
  EXPECT_EQ(p.frame_name, "table");
  EXPECT_EQ(p.tool_name, "torch");
  EXPECT_TRUE((p.base_T_frame * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1000, 1, 200)));
  EXPECT_EQ(p.flange_T_tcp.translation(), Eigen::Vector3d(0, 0, 300));
  ASSERT_EQ(p.welds.size(), 2u);
  EXPECT_EQ(p.welds[0].id, "w1");
  EXPECT_EQ(p.welds[0].process, wb::WeldProcess::Arc);
  EXPECT_EQ(p.welds[0].poses.size(), 2u);
  EXPECT_EQ(p.welds[0].speed_mm_s, 8.5);
  EXPECT_EQ(p.welds[0].layer, 2);
  EXPECT_EQ(p.welds[0].bead, 3);
  EXPECT_EQ(p.welds[1].id, "7");
  EXPECT_EQ(p.welds[1].process, wb::WeldProcess::Spot);
  EXPECT_EQ(p.welds[1].layer, 1);  // default
  // A quaternion within 0.001 of unit length is normalised.
  EXPECT_NEAR(p.welds[1].poses[0].q.norm(), 1.0, 1e-15);
  // Torch down: q = [0,1,0,0] is 180° about X, so the tool Z points along -Z.
  const Eigen::Isometry3d t = p.welds[0].poses[0].frame_T_tcp();
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_EQ(t.translation(), Eigen::Vector3d(100, 0, 0));
}

TEST(Plan, RefusesBadPlansWithTheFileAndTheJsonPath) {
  EXPECT_EQ(error(json::parse("[1]")),
            "plan.json: a plan must be a JSON object with \"frame\", \"tool\" and \"welds\"");
  {
    json p = goodPlan();
    p["welds"] = json::array();
    EXPECT_EQ(error(p), "plan.json: welds: the plan has no welds");
  }
  {
    json p = goodPlan();
    p["welds"].push_back(p["welds"][0]);
    p["welds"][2]["id"] = "w3";
    p["welds"][2]["poses"][0]["q"] = {0, 0, 0, 0};
    EXPECT_EQ(error(p), "plan.json: welds[2].poses[0].q: zero quaternion");
  }
  {
    json p = goodPlan();
    p["welds"][0]["poses"].erase(1);
    EXPECT_EQ(error(p), "plan.json: welds[0].poses: an arc weld needs at least 2 poses (start and end), got 1");
  }
  {
    json p = goodPlan();
    p["welds"][1]["process"] = "laser";
    EXPECT_EQ(error(p), "plan.json: welds[1].process: unknown process 'laser' (expected spot or arc)");
  }
  {
    json p = goodPlan();
    p["welds"][1]["poses"].push_back(p["welds"][1]["poses"][0]);
    EXPECT_EQ(error(p), "plan.json: welds[1].poses: a spot weld has exactly 1 pose, got 2 (make one weld per spot)");
  }
  {
    json p = goodPlan();
    p["welds"][0]["poses"][1]["q"] = {0, 2, 0, 0};
    EXPECT_EQ(error(p), "plan.json: welds[0].poses[1].q: quaternion is not unit length (norm 2; expected 1 ± 0.001)");
  }
  {
    json p = goodPlan();
    p["welds"][0].erase("speed_mm_s");
    EXPECT_EQ(error(p), "plan.json: welds[0]: missing \"speed_mm_s\" (the welding travel speed of an arc weld, mm/s)");
  }
  {
    json p = goodPlan();
    p["welds"][0]["speed_mm_s"] = -1;
    EXPECT_EQ(error(p), "plan.json: welds[0].speed_mm_s: -1 must be > 0");
  }
  {
    json p = goodPlan();
    p["welds"][1]["id"] = "w1";
    EXPECT_EQ(error(p), "plan.json: welds[1].id: duplicate id 'w1' (also welds[0])");
  }
  {
    json p = goodPlan();
    p.erase("tool");
    EXPECT_NE(error(p).find("plan.json: missing \"tool\""), std::string::npos);
  }
  {
    json p = goodPlan();
    p["frame"]["base_T_frame"][0][0] = 2;
    EXPECT_NE(error(p).find("plan.json: frame.base_T_frame: the rotation part is not a rotation"), std::string::npos);
  }
  {
    json p = goodPlan();
    p["units"] = "m";
    EXPECT_EQ(error(p), "plan.json: units: 'm' is not supported (plans are in mm)");
  }
  {
    json p = goodPlan();
    p["welds"][0]["poses"][0]["p"] = {1, "2", 3};
    EXPECT_EQ(error(p), "plan.json: welds[0].poses[0].p[1]: expected a number, got \"2\"");
  }
  {
    json p = goodPlan();
    p["welds"][0]["poses"][0]["p"][2] = 2e5;
    EXPECT_EQ(error(p), "plan.json: welds[0].poses[0].p[2]: 200000 mm is beyond 100 m (units must be mm)");
  }
  {
    json p = goodPlan();
    p["welds"][0]["speed"] = 8;
    EXPECT_NE(error(p).find("plan.json: welds[0].speed: unknown key (expected one of id, process, poses"),
              std::string::npos);
  }
  {
    json p = goodPlan();
    p["welds"][0]["layer"] = 1.5;
    EXPECT_EQ(error(p), "plan.json: welds[0].layer: expected a whole number, got 1.5");
  }
  // JSON has no NaN, but an overflowing literal reads as infinity.
  std::string text = goodPlan().dump();
  text.replace(text.find("8.5"), 3, "1e999");
  try {
    wb::parsePlan(text, "plan.json");
    ADD_FAILURE() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan.json"), std::string::npos);
  }
  EXPECT_NE(error(json("not a plan")).find("a plan must be a JSON object"), std::string::npos);
  try {
    wb::parsePlan("{\"welds\": [", "broken.json");
    ADD_FAILURE();
  } catch (const wb::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("broken.json: not valid JSON", 0), 0u);
  }
}

// A pose's own speed "v" (DESIGN §4.1): read when given, 0 when not; refused
// unless a finite number > 0, with the pose's JSON path.
TEST(Plan, PoseSpeedIsReadAndCheckedWithItsPath) {
  json plan = goodPlan();
  plan["welds"][0]["poses"][1]["v"] = 6.0;
  const wb::Plan p = wb::parsePlan(plan.dump(), "plan.json");
  EXPECT_EQ(p.welds[0].poses[0].v, 0);  // not given: the weld's speed_mm_s applies
  EXPECT_EQ(p.welds[0].poses[1].v, 6.0);
  EXPECT_EQ(p.welds[0].speed_mm_s, 8.5);  // the weld's own speed is kept
  EXPECT_EQ(p.welds[1].poses[0].v, 0);
  EXPECT_EQ(wb::parsePlan(goodPlan().dump(), "plan.json").welds[0].poses[1].v, 0);

  const std::string at = "plan.json: welds[0].poses[1].v: ";
  const std::string hint = " must be > 0 (mm/s; leave \"v\" out for the weld's speed)";
  plan["welds"][0]["poses"][1]["v"] = 0;
  EXPECT_EQ(error(plan), at + "0" + hint);
  plan["welds"][0]["poses"][1]["v"] = -5.2;
  EXPECT_EQ(error(plan), at + "-5.2" + hint);
  plan["welds"][0]["poses"][1]["v"] = "6";
  EXPECT_EQ(error(plan), at + "expected a number, got \"6\"");
  plan["welds"][0]["poses"][1]["v"] = true;
  EXPECT_EQ(error(plan), at + "expected a number, got true");
  // JSON has no NaN: nlohmann writes a NaN as null, and a literal NaN is not JSON.
  plan["welds"][0]["poses"][1]["v"] = std::nan("");
  EXPECT_EQ(error(plan), at + "expected a number, got null");
  plan["welds"][0]["poses"][1]["v"] = 7.25;
  std::string text = plan.dump();
  const std::string nanText = std::string(text).replace(text.find("7.25"), 4, "NaN");
  try {
    wb::parsePlan(nanText, "plan.json");
    ADD_FAILURE() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("plan.json: not valid JSON", 0), 0u) << e.what();
  }
  // Nor is an infinity: an overflowing literal is refused by the JSON reader.
  text.replace(text.find("7.25"), 4, "1e999");
  try {
    wb::parsePlan(text, "plan.json");
    ADD_FAILURE() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("plan.json: not valid JSON", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("1e999"), std::string::npos) << e.what();
  }
  // Other keys of a pose are still refused.
  plan = goodPlan();
  plan["welds"][0]["poses"][1]["speed"] = 6.0;
  EXPECT_EQ(error(plan), "plan.json: welds[0].poses[1].speed: unknown key (expected one of p, q, v)");
}

TEST(Plan, PoseSpeedIsWrittenOnlyWhenGiven) {
  json in = goodPlan();
  in["welds"][0]["poses"][1]["v"] = 5.2;
  const json out = wb::planToJson(wb::parsePlan(in.dump(), "plan.json"));
  EXPECT_FALSE(out["welds"][0]["poses"][0].contains("v"));
  EXPECT_EQ(out["welds"][0]["poses"][1]["v"], 5.2);
  EXPECT_FALSE(out["welds"][1]["poses"][0].contains("v"));
  const wb::Plan back = wb::parsePlan(out.dump(), "again.json");
  EXPECT_EQ(back.welds[0].poses[0].v, 0);
  EXPECT_EQ(back.welds[0].poses[1].v, 5.2);
  // A plan without "v" writes no "v" anywhere.
  EXPECT_EQ(wb::planToJson(wb::parsePlan(goodPlan().dump(), "plan.json")).dump().find("\"v\""), std::string::npos);
}

TEST(Plan, WriterRoundTripsAndLeavesNoTemporaryFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("wb_plan_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "plan.json").string();
  const wb::Plan a = wb::parsePlan(goodPlan().dump(), "plan.json");
  wb::savePlan(a, path);
  const wb::Plan b = wb::loadPlan(path);
  ASSERT_EQ(b.welds.size(), a.welds.size());
  EXPECT_TRUE(b.base_T_frame.isApprox(a.base_T_frame, 1e-15));
  EXPECT_TRUE(b.flange_T_tcp.isApprox(a.flange_T_tcp, 1e-15));
  for (std::size_t i = 0; i < a.welds.size(); ++i) {
    EXPECT_EQ(b.welds[i].id, a.welds[i].id);
    EXPECT_EQ(b.welds[i].process, a.welds[i].process);
    EXPECT_EQ(b.welds[i].speed_mm_s, a.welds[i].speed_mm_s);
    ASSERT_EQ(b.welds[i].poses.size(), a.welds[i].poses.size());
    for (std::size_t k = 0; k < a.welds[i].poses.size(); ++k) {
      EXPECT_EQ(b.welds[i].poses[k].p, a.welds[i].poses[k].p);
      EXPECT_TRUE(b.welds[i].poses[k].q.coeffs().isApprox(a.welds[i].poses[k].q.coeffs(), 1e-15));
    }
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  try {
    wb::loadPlan((dir / "missing.json").string());
    ADD_FAILURE();
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json: cannot open file"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
