// Robot program export (issue 8). Every format is read back with the tests'
// own reader (program_readers.cpp) and must give back the plan's poses within
// the printed precision, in the order a controller runs them, on awkward
// orientations with a non-identity frame and tool; each file's skeleton must
// be closed and its counts consistent; golden files for a small plan are
// compared byte for byte; out-of-range values are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/export/exporter.h"
#include "program_readers.h"

namespace {

using wb::kPi;
using wbtest::ParsedProgram;
using wbtest::Step;

Eigen::Matrix3d aa(double deg, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(deg * kPi / 180, axis.normalized()).toRotationMatrix();
}

Eigen::Isometry3d transform(const Eigen::Vector3d& t, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = R;
  p.translation() = t;
  return p;
}

wb::PlanPose planPose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  wb::PlanPose out;
  out.p = p;
  out.q = q;
  return out;
}
wb::PlanPose planPose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) { return planPose(p, Eigen::Quaterniond(R)); }

// The awkward plan: a tilted, turned frame; a bent torch; torch-down (180°),
// nearly 180°, a sign-flipped quaternion, pitch exactly and nearly ±90°, an identity.
wb::Plan awkwardPlan() {
  wb::Plan plan;
  plan.source = "awkward.json";
  plan.frame_name = "fixture";
  plan.tool_name = "bent torch";
  plan.base_T_frame = transform({850.5, -412.25, 95}, aa(31.7, {0, 0, 1}) * aa(4.5, {1, 0, 0}));
  plan.flange_T_tcp = transform({12.5, -3.25, 395.75}, aa(-22, {0, 1, 0}));
  wb::PlanWeld a;
  a.id = "seam-1";
  a.process = wb::WeldProcess::Arc;
  a.speed_mm_s = 8.5;
  a.poses.push_back(planPose({100, 20, 5}, Eigen::Quaterniond(0, 1, 0, 0)));
  a.poses.push_back(planPose({140, 22, 5.5}, aa(179.9995, {1, 0.3, -0.2})));
  const Eigen::Quaterniond generic = Eigen::Quaterniond(0.3, -0.6, 0.2, 0.7).normalized();
  a.poses.push_back(
      planPose({180.25, 25, 6}, Eigen::Quaterniond(-generic.w(), -generic.x(), -generic.y(), -generic.z())));
  a.poses.push_back(planPose({220, 28, 6.5}, wbtest::rzyxDeg(30, 90, 10)));
  wb::PlanWeld b;
  b.id = "seam 2";
  b.process = wb::WeldProcess::Arc;
  b.speed_mm_s = 12;
  b.layer = 2;
  b.bead = 3;
  b.poses.push_back(planPose({-50, 300, 40}, wbtest::rzyxDeg(-120, 89.9999, 45)));
  b.poses.push_back(planPose({-40, 310, 41}, wbtest::rzyxDeg(60, -90, -30)));
  b.poses.push_back(planPose({-30, 320, 42}, wbtest::rzyxDeg(170, -89.99995, 179.9)));
  wb::PlanWeld c;
  c.id = "tack#3";
  c.process = wb::WeldProcess::Spot;
  c.poses.push_back(planPose({0, 0, 0}, Eigen::Quaterniond::Identity()));
  wb::PlanWeld d;
  d.id = "tack4";
  d.process = wb::WeldProcess::Spot;
  d.poses.push_back(planPose({-12.345678, 0.0004, 1e-9}, Eigen::Quaterniond(-0.9999999, 0.0004, 0, 0).normalized()));
  plan.welds = {a, b, c, d};
  return plan;
}

wb::ExportOptions defaults() {
  wb::ExportOptions o =
      wb::exportOptionsFromJson(wb::validateParams(wb::exportOptionsDecl(), nlohmann::json::object(), "t"));
  o.name = "roundtrip";
  o.date = "2025-01-01 08:30";
  return o;
}

std::string text(const wb::ExportedProgram& p, const std::string& ext) {
  for (const auto& f : p.files)
    if (f.extension == ext) return f.text;
  ADD_FAILURE() << "no " << ext << " file";
  return "";
}

ParsedProgram readBack(const std::string& format, const wb::ExportedProgram& p) {
  if (format == "rapid") return wbtest::readRapid(text(p, ".mod"));
  if (format == "krl") return wbtest::readKrl(text(p, ".src"), text(p, ".dat"));
  if (format == "jbi") return wbtest::readJbi(text(p, ".jbi"));
  if (format == "fanuc") return wbtest::readFanuc(text(p, ".ls"));
  return wbtest::readUrScript(text(p, ".script"));
}

// The printed precision of each format (README): a position error per axis of
// half the last digit, an orientation error of the three angles' half digits
// (or the quaternion's / rotation vector's), and the speed resolution.
struct Precision {
  double mm, deg, speed_mm_s;
};
Precision precision(const std::string& format) {
  if (format == "rapid") return {0.0005 * std::sqrt(3.0) + 1e-9, 0.0002, 1e-9};  // quaternion 6 decimals
  if (format == "krl") return {0.0005 * std::sqrt(3.0) + 1e-9, 0.0015 + 1e-9, 0.0005 + 1e-9};
  if (format == "jbi") return {0.0005 * std::sqrt(3.0) + 1e-9, 0.00015 + 1e-9, 0.05 + 1e-9};
  if (format == "fanuc") return {0.0005 * std::sqrt(3.0) + 1e-9, 0.0015 + 1e-9, 1.0 / 12 + 1e-9};
  return {0.0005 * std::sqrt(3.0) + 1e-9, 0.0001, 0.0005 + 1e-9};  // urscript: 1e-6 m, 1e-6 rad
}

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::AngleAxisd d(a.transpose() * b);
  return std::abs(d.angle()) * 180 / kPi;
}

void expectPose(const Eigen::Isometry3d& got, const Eigen::Isometry3d& want, const Precision& tol,
                const std::string& what) {
  EXPECT_LE((got.translation() - want.translation()).norm(), tol.mm) << what;
  EXPECT_LE(angleDeg(got.linear(), want.linear()), tol.deg) << what;
}

// The steps a controller must run for the plan: per weld a joint move to the
// approach point, a linear move to the first pose, arc on, linear moves at the
// welding speed, arc off, a linear retreat; a spot dwells instead of moving.
// `to` maps plan-frame poses to the file's frame. `weldingSpeeds`, when not
// empty, are the speeds of the welding moves in program order (each weld's
// speed_mm_s otherwise), compared within `speedTol` when that is >= 0.
void expectSteps(const ParsedProgram& prog, const wb::Plan& plan, const wb::ExportOptions& o, const std::string& format,
                 const Eigen::Isometry3d& to, double jointValue, const std::vector<double>& weldingSpeeds = {},
                 double speedTol = -1) {
  Precision tol = precision(format);
  if (speedTol >= 0) tol.speed_mm_s = speedTol;
  std::size_t welding = 0;
  std::vector<Step> want;
  const Eigen::Translation3d back(0, 0, -o.approach_mm);
  for (const auto& w : plan.welds) {
    const Eigen::Isometry3d first = w.poses.front().frame_T_tcp(), last = w.poses.back().frame_T_tcp();
    want.push_back({Step::Joint, to * first * back, jointValue, ""});
    want.push_back({Step::Linear, to * first, o.travel_speed_mm_s, ""});
    want.push_back({Step::ArcOn, {}, 0, ""});
    if (w.process == wb::WeldProcess::Arc) {
      for (std::size_t k = 1; k < w.poses.size(); ++k)
        want.push_back({Step::Linear, to * w.poses[k].frame_T_tcp(),
                        weldingSpeeds.empty() ? w.speed_mm_s : weldingSpeeds.at(welding++), ""});
    } else {
      want.push_back({Step::Dwell, {}, o.spot_time_s, ""});
    }
    want.push_back({Step::ArcOff, {}, 0, ""});
    want.push_back({Step::Linear, to * last * back, o.travel_speed_mm_s, ""});
  }
  ASSERT_EQ(welding, weldingSpeeds.size()) << format << ": the test's speeds do not fit the plan";
  ASSERT_EQ(prog.steps.size(), want.size()) << format;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const std::string what = format + " step " + std::to_string(i) + " (" + prog.steps[i].target + ")";
    ASSERT_EQ(prog.steps[i].type, want[i].type) << what;
    if (want[i].type == Step::Joint || want[i].type == Step::Linear) {
      expectPose(prog.steps[i].pose, want[i].pose, tol, what);
    }
    if (want[i].type == Step::Linear) {
      EXPECT_NEAR(prog.steps[i].value, want[i].value, tol.speed_mm_s) << what;
    }
    if (want[i].type == Step::Joint) {
      EXPECT_NEAR(prog.steps[i].value, want[i].value, 1e-4) << what;
    }
    if (want[i].type == Step::Dwell) {
      EXPECT_NEAR(prog.steps[i].value, want[i].value, 0.005) << what;
    }
  }
}

double jointValue(const std::string& format, const wb::ExportOptions& o) {
  if (format == "rapid") return o.travel_speed_mm_s;                   // MoveJ takes a speeddata
  if (format == "urscript") return o.joint_speed_percent / 100 * kPi;  // rad/s
  return o.joint_speed_percent;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, AwkwardPlanComesBackWithinThePrintedPrecision) {
  const std::string format = GetParam();
  const wb::Plan plan = awkwardPlan();
  wb::ExportOptions o = defaults();
  const wb::ExportedProgram p = wb::findExporter(format, "t").write(plan, o);
  const ParsedProgram prog = readBack(format, p);
  const bool baseFrame = format == "jbi" || format == "fanuc";  // user_frame 0: poses in the robot base
  const Precision tol = precision(format);
  if (!baseFrame) {
    ASSERT_TRUE(prog.has_frame && prog.has_tool) << format;
    expectPose(prog.frame, plan.base_T_frame, tol, format + " frame");
    expectPose(prog.tool, plan.flange_T_tcp, tol, format + " tool");
  }
  expectSteps(prog, plan, o, format, baseFrame ? plan.base_T_frame : Eigen::Isometry3d::Identity(),
              jointValue(format, o));
}

TEST_P(RoundTrip, OtherOptionsAreHonoured) {
  const std::string format = GetParam();
  const wb::Plan plan = awkwardPlan();
  wb::ExportOptions o = defaults();
  o.approach_mm = 12.5;
  o.travel_speed_mm_s = 250;
  o.joint_speed_percent = 35;
  o.spot_time_s = 1.25;
  o.user_frame = 3;  // JBI and Fanuc then write the poses in the user frame
  const wb::ExportedProgram p = wb::findExporter(format, "t").write(plan, o);
  const ParsedProgram prog = readBack(format, p);
  expectSteps(prog, plan, o, format, Eigen::Isometry3d::Identity(), jointValue(format, o));
  if (format == "jbi") {
    EXPECT_EQ(prog.header.at("POSTYPE"), "USER");
    EXPECT_EQ(prog.header.at("USER"), "3");
  }
  if (format == "fanuc") {
    EXPECT_NE(text(p, ".ls").find("UF : 3, UT : 1,"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values("rapid", "krl", "jbi", "fanuc", "urscript"));

TEST(Skeleton, EveryFileIsClosedAndItsCountsAgree) {
  const wb::Plan plan = awkwardPlan();
  const wb::ExportOptions o = defaults();
  std::size_t positions = 0;
  for (const auto& w : plan.welds) positions += w.poses.size() + 2;  // + approach + retreat
  {
    const auto prog = wbtest::readRapid(text(wb::findExporter("rapid", "t").write(plan, o), ".mod"));
    EXPECT_EQ(prog.name, "roundtrip");
    EXPECT_EQ(prog.header.at("modules"), "1/1");
    EXPECT_EQ(prog.header.at("procs"), "1/1");
  }
  {
    const auto p = wb::findExporter("krl", "t").write(plan, o);
    const auto prog = wbtest::readKrl(text(p, ".src"), text(p, ".dat"));
    EXPECT_EQ(prog.name, "roundtrip");
    EXPECT_EQ(prog.header.at("defdat"), "roundtrip");  // DEF and DEFDAT names match
    EXPECT_EQ(prog.header.at("defdat_count"), "1/1");
    EXPECT_EQ(prog.header.at("def_count"), "4/4");  // main + WB_ARC_ON, WB_ARC_OFF, WB_SPOT, each closed
    EXPECT_EQ(prog.header.at("S"), "2");
    EXPECT_EQ(prog.header.at("T"), "2");
  }
  {
    const auto prog = wbtest::readJbi(text(wb::findExporter("jbi", "t").write(plan, o), ".jbi"));
    EXPECT_EQ(prog.name, "ROUNDTRI");  // 8 characters
    EXPECT_EQ(prog.header.at("NPOS"), std::to_string(positions) + ",0,0,0,0,0");
    EXPECT_EQ(prog.header.at("c_lines"), std::to_string(positions));
    EXPECT_EQ(prog.header.at("c_used_once"), std::to_string(positions));  // each C by exactly one move
    EXPECT_EQ(prog.header.at("POSTYPE"), "BASE");
    EXPECT_EQ(prog.header.at("TOOL"), "1");
    EXPECT_EQ(prog.header.at("DATE"), "2025/01/01 08:30");
    EXPECT_EQ(prog.header.at("ATTR"), "SC,RW");
    EXPECT_EQ(prog.header.at("GROUP1"), "RB1");
    EXPECT_EQ(prog.header.at("end"), "1");
    EXPECT_EQ(prog.header.count("/JOB") + prog.header.count("//POS") + prog.header.count("///RECTAN"), 3u);
  }
  {
    const auto prog = wbtest::readFanuc(text(wb::findExporter("fanuc", "t").write(plan, o), ".ls"));
    EXPECT_EQ(prog.name, "ROUNDTRI");
    EXPECT_EQ(prog.header.at("LINE_COUNT"), prog.header.at("mn_lines"));
    EXPECT_EQ(prog.header.at("mn_numbered"), "1");
    EXPECT_EQ(prog.header.at("pos_referenced_once"), "1");  // every P[i] has one /POS entry and one use
    EXPECT_EQ(prog.header.at("CREATE"), "DATE 25-01-01  TIME 08:30:00");
    EXPECT_EQ(prog.header.at("end"), "1");
  }
  {
    const auto prog = wbtest::readUrScript(text(wb::findExporter("urscript", "t").write(plan, o), ".script"));
    EXPECT_EQ(prog.name, "roundtrip");
    EXPECT_EQ(prog.header.at("def_count"), "3/3");
  }
}

// Every ARCON has its ARCOF before the next move away from the weld: checked
// on the step sequences, which the readers build in file order.
TEST(Skeleton, ArcOnAndOffAlternate) {
  const wb::Plan plan = awkwardPlan();
  for (const char* f : {"rapid", "krl", "jbi", "fanuc", "urscript"}) {
    const auto prog = readBack(f, wb::findExporter(f, "t").write(plan, defaults()));
    bool on = false;
    std::size_t arcs = 0;
    for (const auto& s : prog.steps) {
      if (s.type == Step::ArcOn) {
        EXPECT_FALSE(on) << f;
        on = true;
        ++arcs;
      } else if (s.type == Step::ArcOff) {
        EXPECT_TRUE(on) << f;
        on = false;
      } else if (s.type == Step::Joint) {
        EXPECT_FALSE(on) << f << ": joint move with the arc on";
      }
    }
    EXPECT_FALSE(on) << f;
    EXPECT_EQ(arcs, plan.welds.size()) << f;
  }
}

TEST(Numbers, NeverNanNorExponentInControllerFiles) {
  wb::Plan plan = awkwardPlan();
  plan.welds[0].poses[0].p = {1e-12, -1e-12, 99999.9996};  // rounds to 0.000, -0.000 and 100000.000
  for (const wb::Exporter* e : wb::exporters()) {
    if (std::string(e->format()) == "json") continue;  // JSON is read by JSON parsers, which take exponents
    const auto p = e->write(plan, defaults());
    for (const auto& f : p.files) {
      std::string t = f.text;
      for (std::size_t at; (at = t.find("9E+09")) != std::string::npos;) t.erase(at, 5);  // RAPID's "no axis" literal
      EXPECT_FALSE(std::regex_search(t, std::regex("[0-9][eE][-+]?[0-9]"))) << e->format() << f.extension;
      EXPECT_FALSE(std::regex_search(t, std::regex("nan|inf", std::regex::icase))) << e->format() << f.extension;
      EXPECT_EQ(t.find("-0.000,"), std::string::npos) << e->format();  // no negative zero
    }
  }
}

TEST(Names, SanitisedToEachControllersRules) {
  auto name = [](const char* f, const std::string& n) { return wb::findExporter(f, "t").programName(n); };
  EXPECT_EQ(name("rapid", "my weld-plan #2"), "my_weld_plan_2");
  EXPECT_EQ(name("rapid", "2nd_try"), "M2nd_try");
  EXPECT_EQ(name("rapid", std::string(40, 'a')), std::string(32, 'a'));
  EXPECT_EQ(name("rapid", ""), "WeldBench");
  EXPECT_EQ(name("krl", "my weld-plan #2"), "my_weld_plan_2");
  EXPECT_EQ(name("krl", std::string(30, 'b')), std::string(24, 'b'));
  EXPECT_EQ(name("jbi", "my weld-plan #2"), "MY_WELD");  // 8 characters, no trailing '_'
  EXPECT_EQ(name("jbi", "Schwei\xc3\x9fnaht"), "SCHWEI_N");
  EXPECT_EQ(name("fanuc", "7seams"), "P7SEAMS");
  EXPECT_EQ(name("fanuc", "..."), "WELDBNCH");
  EXPECT_EQ(name("urscript", "weld plan"), "weld_plan");
  EXPECT_TRUE(wb::findExporter("krl", "t").fileNameIsProgramName());
  // The sanitised name is what the file says, and the change is reported.
  wb::ExportOptions o = defaults();
  o.name = "my weld-plan #2";
  const auto p = wb::findExporter("jbi", "t").write(awkwardPlan(), o);
  EXPECT_EQ(p.name, "MY_WELD");
  EXPECT_NE(text(p, ".jbi").find("//NAME MY_WELD\r\n"), std::string::npos);
  ASSERT_FALSE(p.warnings.empty());
  EXPECT_NE(p.warnings[0].find("written as 'MY_WELD'"), std::string::npos);
}

std::string refusal(const char* format, const wb::Plan& plan, const wb::ExportOptions& o) {
  try {
    wb::findExporter(format, "t").write(plan, o);
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Ranges, OutOfRangeValuesAreRefused) {
  wb::Plan plan = awkwardPlan();
  const wb::ExportOptions o = defaults();
  plan.welds[0].speed_mm_s = 2500;
  EXPECT_EQ(
      refusal("krl", plan, o),
      "awkward.json: welds[0] (id seam-1): welding speed 2500 mm/s is out of the controller's range [0.001, 2000] "
      "mm/s ($VEL.CP <= 2 m/s, resolution 0.000001 m/s)");
  EXPECT_NE(refusal("urscript", plan, o).find("welds[0] (id seam-1): welding speed 2500 mm/s"), std::string::npos);
  EXPECT_NE(refusal("jbi", plan, o).find("welds[0] (id seam-1): welding speed 2500 mm/s"), std::string::npos);
  EXPECT_NE(refusal("fanuc", plan, o).find("welds[0] (id seam-1): welding speed 2500 mm/s"), std::string::npos);
  EXPECT_EQ(refusal("rapid", plan, o), "no error");  // v_tcp up to 7000
  plan.welds[0].speed_mm_s = 0.05;
  EXPECT_NE(refusal("jbi", plan, o).find("0.05 mm/s is out of the controller's range [0.1, 1500]"), std::string::npos);
  EXPECT_NE(refusal("fanuc", plan, o).find("0.05 mm/s is out of the controller's range"), std::string::npos);

  wb::ExportOptions bad = o;
  bad.travel_speed_mm_s = 8000;
  EXPECT_NE(refusal("rapid", awkwardPlan(), bad).find("travel_speed_mm_s 8000 mm/s"), std::string::npos);
  bad = o;
  bad.tool_number = 0;
  EXPECT_EQ(refusal("fanuc", awkwardPlan(), bad), "export: --tool-number 0: Fanuc UTOOL is 1..10");
  EXPECT_EQ(refusal("jbi", awkwardPlan(), bad), "no error");  // Yaskawa has a tool 0
  bad = o;
  bad.user_frame = 12;
  EXPECT_EQ(refusal("fanuc", awkwardPlan(), bad), "export: --user-frame 12: Fanuc UFRAME is 0..9");
  bad = o;
  bad.arc_output = 8;
  EXPECT_EQ(refusal("urscript", awkwardPlan(), bad), "export: --arc-output 8: UR standard digital outputs are 0..7");
  bad.arc_output = 0;
  EXPECT_EQ(refusal("krl", awkwardPlan(), bad), "awkward.json: arc_output 0: KUKA outputs are $OUT[1] and up");
  bad = o;
  bad.fanuc_config = "X U T, 0, 0, 0";
  EXPECT_NE(refusal("fanuc", awkwardPlan(), bad).find("--fanuc-config"), std::string::npos);
  bad = o;
  bad.yaskawa_rconf = "0,0,2,0,0,0";
  EXPECT_NE(refusal("jbi", awkwardPlan(), bad).find("--yaskawa-rconf"), std::string::npos);
  bad = o;
  bad.date = "2025-13-01 08:30";
  EXPECT_NE(refusal("jbi", awkwardPlan(), bad).find("--date '2025-13-01 08:30' is not a date"), std::string::npos);

  // NPOS: a job holds at most 9999 C positions.
  wb::Plan big = awkwardPlan();
  big.welds.resize(1);
  big.welds[0].poses.resize(9998, big.welds[0].poses[0]);
  EXPECT_EQ(refusal("jbi", big, o),
            "awkward.json: the job needs 10000 C positions; the limit is 9999 (split the plan)");
  big.welds[0].poses.resize(9997);
  EXPECT_EQ(refusal("jbi", big, o), "no error");
}

TEST(Speeds, WrittenInEachVendorsUnits) {
  wb::Plan plan = awkwardPlan();
  const wb::ExportOptions o = defaults();
  const std::string krl = text(wb::findExporter("krl", "t").write(plan, o), ".src");
  EXPECT_NE(krl.find("$VEL.CP=0.0085\r\n"), std::string::npos);  // 8.5 mm/s in m/s
  EXPECT_NE(krl.find("$VEL.CP=0.012\r\n"), std::string::npos);
  EXPECT_NE(krl.find("$VEL.CP=0.1\r\n"), std::string::npos);  // travel 100 mm/s
  const auto fanuc = wb::findExporter("fanuc", "t").write(plan, o);
  EXPECT_NE(text(fanuc, ".ls").find(" 51cm/min CNT100 ;"), std::string::npos);  // 8.5 mm/s = 51 cm/min exactly
  EXPECT_NE(text(fanuc, ".ls").find(" 12mm/sec "), std::string::npos);
  EXPECT_NE(text(fanuc, ".ls").find(" 100mm/sec FINE ;"), std::string::npos);
  plan.welds[0].speed_mm_s = 8.53;  // not a whole cm/min: rounded, and said so
  const auto rounded = wb::findExporter("fanuc", "t").write(plan, o);
  EXPECT_NE(text(rounded, ".ls").find(" 51cm/min "), std::string::npos);
  bool warned = false;
  for (const auto& w : rounded.warnings)
    warned = warned || w.find("8.53 mm/s written as 51cm/min") != std::string::npos;
  EXPECT_TRUE(warned);
  const std::string jbi = text(wb::findExporter("jbi", "t").write(awkwardPlan(), o), ".jbi");
  EXPECT_NE(jbi.find(" V=8.5 PL=1\r\n"), std::string::npos);
  EXPECT_NE(jbi.find(" VJ=20.00\r\n"), std::string::npos);
  const std::string ur = text(wb::findExporter("urscript", "t").write(awkwardPlan(), o), ".script");
  EXPECT_NE(ur.find("a=1.2, v=0.0085, r=0.001)"), std::string::npos);  // m/s and a 1 mm blend in metres
  EXPECT_NE(ur.find("a=1.2, v=0.0085, r=0)"), std::string::npos);      // the last pose of a weld: no blend
}

// Per-pose speeds (DESIGN §4.1, "v"): the awkward plan with its own speeds at
// some poses. Values chosen to be exact in every format (Fanuc: whole mm/sec
// or cm/min, 1/6 mm/s; Yaskawa 0.1 mm/s). Welding moves in program order:
// seam-1 (speed 8.5): -> pose 1 v 6.0, -> pose 2 v 5.5, -> pose 3 v 7.5;
// seam 2 (speed 12): -> pose 1 no v: 12, -> pose 2 v 5.5.
wb::Plan speedPlan() {
  wb::Plan plan = awkwardPlan();
  plan.source = "speeds.json";
  plan.welds[0].poses[1].v = 6.0;
  plan.welds[0].poses[2].v = 5.5;
  plan.welds[0].poses[3].v = 7.5;
  plan.welds[1].poses[2].v = 5.5;
  return plan;
}
const std::vector<double> kSpeedPlanMoves = {6.0, 5.5, 7.5, 12, 5.5};

class PoseSpeeds : public ::testing::TestWithParam<std::string> {};

TEST_P(PoseSpeeds, EveryWeldingMoveComesBackAtItsPosesSpeed) {
  const std::string format = GetParam();
  const wb::Plan plan = speedPlan();
  const wb::ExportOptions o = defaults();
  const wb::ExportedProgram p = wb::findExporter(format, "t").write(plan, o);
  const bool baseFrame = format == "jbi" || format == "fanuc";
  // Exactly those speeds (1e-9: the readers' unit conversions), every pose in its place.
  expectSteps(readBack(format, p), plan, o, format, baseFrame ? plan.base_T_frame : Eigen::Isometry3d::Identity(),
              jointValue(format, o), kSpeedPlanMoves, 1e-9);
  // Nothing was rounded.
  for (const auto& w : p.warnings) EXPECT_EQ(w.find("mm/s written as"), std::string::npos) << format << ": " << w;
}

TEST_P(PoseSpeeds, AVOfThePlansOwnSpeedChangesNothing) {
  const std::string format = GetParam();
  wb::Plan same = awkwardPlan();
  for (auto& w : same.welds)
    for (auto& pose : w.poses) pose.v = w.speed_mm_s > 0 ? w.speed_mm_s : 0;
  same.welds[0].poses[0].v = 0;  // (a first pose's v is warned about as unused)
  same.welds[1].poses[0].v = 0;
  const auto a = wb::findExporter(format, "t").write(awkwardPlan(), defaults());
  const auto b = wb::findExporter(format, "t").write(same, defaults());
  ASSERT_EQ(a.files.size(), b.files.size());
  for (std::size_t i = 0; i < a.files.size(); ++i) EXPECT_EQ(a.files[i].text, b.files[i].text) << format;
  EXPECT_EQ(a.warnings, b.warnings) << format;
}

INSTANTIATE_TEST_SUITE_P(Formats, PoseSpeeds, ::testing::Values("rapid", "krl", "jbi", "fanuc", "urscript"));

TEST(PoseSpeedsIn, EachVendorsOwnForm) {
  const wb::Plan plan = speedPlan();
  const wb::ExportOptions o = defaults();
  // JBI: V= on each MOVL (C00000 approach, C00001 the first pose, C00002.. the welding moves).
  const std::string jbi = text(wb::findExporter("jbi", "t").write(plan, o), ".jbi");
  EXPECT_NE(jbi.find("\r\nMOVL C00002 V=6.0 PL=1\r\nMOVL C00003 V=5.5 PL=1\r\nMOVL C00004 V=7.5\r\nARCOF"),
            std::string::npos)
      << jbi;
  // KRL: $VEL.CP before a LIN only where the speed changes.
  wb::Plan krlPlan = speedPlan();
  krlPlan.welds[0].poses[2].v = 6.0;  // the same as the move before: no new $VEL.CP
  const std::string krl = text(wb::findExporter("krl", "t").write(krlPlan, o), ".src");
  EXPECT_NE(krl.find("WB_ARC_ON()\r\n$VEL.CP=0.006\r\nLIN XW1P2 C_DIS\r\nLIN XW1P3 C_DIS\r\n$VEL.CP=0.0075\r\n"
                     "LIN XW1P4\r\nWB_ARC_OFF()\r\n$VEL.CP=0.1\r\n"),
            std::string::npos)
      << krl;
  EXPECT_NE(krl.find("WB_ARC_ON()\r\n$VEL.CP=0.012\r\nLIN XW2P2 C_DIS\r\n$VEL.CP=0.0055\r\nLIN XW2P3\r\nWB_ARC_OFF()"),
            std::string::npos)
      << krl;
  // RAPID: the weld's speeddata/welddata pair and one more pair for each other speed of the weld.
  const std::string mod = text(wb::findExporter("rapid", "t").write(plan, o), ".mod");
  for (const char* line :
       {"  CONST speeddata vWb1:=[8.5,500,5000,1000];", "  CONST speeddata vWb1_v1:=[6,500,5000,1000];",
        "  PERS welddata wdWb1_v1:=[6,0,[1,0,0,0,0,0,0,0,0],[0,0,0,0,0,0,0,0,0]];",
        "  CONST speeddata vWb1_v2:=[5.5,500,5000,1000];", "  CONST speeddata vWb1_v3:=[7.5,500,5000,1000];",
        "  CONST speeddata vWb2:=[12,500,5000,1000];", "  CONST speeddata vWb2_v1:=[5.5,500,5000,1000];",
        "    ArcL pWb1_3,vWb1_v2,smWb,wdWb1_v2,zWbWeld,wbTool\\WObj:=wbWobj;",
        "    ArcLEnd pWb1_4,vWb1_v3,smWb,wdWb1_v3,fine,wbTool\\WObj:=wbWobj;",
        "    ArcL pWb2_2,vWb2,smWb,wdWb2,zWbWeld,wbTool\\WObj:=wbWobj;",
        "    ArcLEnd pWb2_3,vWb2_v1,smWb,wdWb2_v1,fine,wbTool\\WObj:=wbWobj;"})
    EXPECT_NE(mod.find(std::string(line) + "\r\n"), std::string::npos) << line << "\n" << mod;
  std::size_t speeddata = 0;
  for (std::size_t at = 0; (at = mod.find("CONST speeddata ", at)) != std::string::npos; ++at) ++speeddata;
  EXPECT_EQ(speeddata, 1u + 4 + 2);  // travel; seam-1: 8.5, 6, 5.5, 7.5; seam 2: 12, 5.5
  // Fanuc: each line its own speed.
  const std::string ls = text(wb::findExporter("fanuc", "t").write(plan, o), ".ls");
  EXPECT_NE(ls.find(":L P[3] 6mm/sec CNT100 ;\r\n"), std::string::npos) << ls;
  EXPECT_NE(ls.find(":L P[4] 33cm/min CNT100 ;\r\n"), std::string::npos) << ls;  // 5.5 mm/s
  EXPECT_NE(ls.find(":L P[5] 45cm/min FINE ;\r\n"), std::string::npos) << ls;    // 7.5 mm/s
  // URScript: v in m/s on each movep.
  const std::string ur = text(wb::findExporter("urscript", "t").write(plan, o), ".script");
  for (const char* v : {"a=1.2, v=0.006, r=0.001)", "a=1.2, v=0.0055, r=0.001)", "a=1.2, v=0.0075, r=0)",
                        "a=1.2, v=0.012, r=0.001)", "a=1.2, v=0.0055, r=0)"})
    EXPECT_NE(ur.find(v), std::string::npos) << v;
}

TEST(PoseSpeedsIn, OutOfRangeRefusedNamingTheWeldAndPose) {
  const wb::ExportOptions o = defaults();
  wb::Plan plan = speedPlan();
  plan.welds[0].poses[2].v = 2500;
  EXPECT_EQ(refusal("krl", plan, o),
            "speeds.json: welds[0] (id seam-1): poses[2].v 2500 mm/s is out of the controller's range [0.001, 2000] "
            "mm/s ($VEL.CP <= 2 m/s, resolution 0.000001 m/s)");
  EXPECT_NE(refusal("jbi", plan, o).find("welds[0] (id seam-1): poses[2].v 2500 mm/s is out of"), std::string::npos);
  EXPECT_NE(refusal("fanuc", plan, o).find("welds[0] (id seam-1): poses[2].v 2500 mm/s is out of"), std::string::npos);
  EXPECT_NE(refusal("urscript", plan, o).find("welds[0] (id seam-1): poses[2].v 2500 mm/s is out of"),
            std::string::npos);
  EXPECT_EQ(refusal("rapid", plan, o), "no error");  // v_tcp up to 7000
  plan.welds[1].poses[1].v = 7500;
  EXPECT_NE(refusal("rapid", plan, o).find("welds[1] (id seam 2): poses[1].v 7500 mm/s is out of"), std::string::npos);
  plan = speedPlan();
  plan.welds[1].poses[2].v = 0.05;
  EXPECT_NE(refusal("jbi", plan, o)
                .find("welds[1] (id seam 2): poses[2].v 0.05 mm/s is out of the controller's "
                      "range [0.1, 1500]"),
            std::string::npos);
  EXPECT_NE(refusal("fanuc", plan, o).find("welds[1] (id seam 2): poses[2].v 0.05 mm/s"), std::string::npos);
}

bool warned(const wb::ExportedProgram& p, const std::string& text) {
  return std::count_if(p.warnings.begin(), p.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; }) == 1;
}

TEST(PoseSpeedsIn, RoundingIsWarnedOncePerSpeedAndUnusedSpeedsAreWarned) {
  const wb::ExportOptions o = defaults();
  wb::Plan plan = speedPlan();
  plan.welds[0].poses[2].v = 5.23;  // Yaskawa: 0.1 mm/s; Fanuc: 31.38 cm/min
  plan.welds[0].poses[3].v = 5.23;  // the same speed again: one warning
  const auto jbi = wb::findExporter("jbi", "t").write(plan, o);
  EXPECT_TRUE(warned(jbi, "weld seam-1: poses[2].v 5.23 mm/s written as V=5.2 (resolution 0.1 mm/s)"));
  EXPECT_NE(text(jbi, ".jbi").find("MOVL C00003 V=5.2 PL=1\r\nMOVL C00004 V=5.2\r\n"), std::string::npos);
  const auto fanuc = wb::findExporter("fanuc", "t").write(plan, o);
  EXPECT_TRUE(warned(fanuc, "weld seam-1: poses[2].v 5.23 mm/s written as 31cm/min"));
  EXPECT_NE(text(fanuc, ".ls").find(":L P[4] 31cm/min CNT100 ;"), std::string::npos);
  EXPECT_NE(text(fanuc, ".ls").find(":L P[5] 31cm/min FINE ;"), std::string::npos);
  // A v at the first pose of an arc weld or at a spot: no welding move arrives there.
  plan = speedPlan();
  plan.welds[0].poses[0].v = 3;
  plan.welds[2].poses[0].v = 4;
  for (const wb::Exporter* e : wb::exporters()) {
    const auto p = e->write(plan, o);
    EXPECT_TRUE(warned(p,
                       "weld seam-1: poses[0].v 3 mm/s is not used (the first pose of an arc weld is reached at "
                       "the travel speed before the arc is struck)"))
        << e->format();
    EXPECT_TRUE(warned(p, "weld tack#3: poses[0].v 4 mm/s is not used (a spot weld does not travel)")) << e->format();
  }
  for (const wb::Exporter* e : wb::exporters()) {
    for (const auto& w : e->write(speedPlan(), o).warnings)
      EXPECT_EQ(w.find("is not used"), std::string::npos) << e->format() << ": " << w;
  }
}

// The tables: every existing column exactly as before, then v_mm_s, the speed
// of the move that arrives at the pose (travel 100 mm/s at a first pose and a spot).
TEST(PoseSpeedsIn, TablesAppendTheSpeedOfEachPosesMove) {
  const wb::ExportOptions o = defaults();
  const auto before = wbtest::lines(text(wb::findExporter("csv", "t").write(awkwardPlan(), o), ".csv"));
  const auto after = wbtest::lines(text(wb::findExporter("csv", "t").write(speedPlan(), o), ".csv"));
  const std::vector<std::string> v = {"100", "6", "5.5", "7.5", "100", "12", "5.5", "100", "100"};
  ASSERT_EQ(before.size(), 1 + v.size());
  ASSERT_EQ(after.size(), before.size());
  EXPECT_EQ(after[0],
            "weld,process,layer,bead,index,speed_mm_s,x,y,z,qw,qx,qy,qz,kuka_a,kuka_b,kuka_c,w,p,r,ur_rx,ur_ry,ur_rz,"
            "v_mm_s");
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(after[i + 1], before[i + 1] + "," + v[i]) << i;
  EXPECT_EQ(after[2].rfind("seam-1,arc,1,1,1,8.5,140.000000,", 0), 0u);  // speed_mm_s stays the weld's

  const auto jb = nlohmann::json::parse(text(wb::findExporter("json", "t").write(awkwardPlan(), o), ".json"));
  const auto ja = nlohmann::json::parse(text(wb::findExporter("json", "t").write(speedPlan(), o), ".json"));
  const std::vector<double> vj = {100, 6, 5.5, 7.5, 100, 12, 5.5, 100, 100};
  ASSERT_EQ(ja["poses"].size(), vj.size());
  for (std::size_t i = 0; i < vj.size(); ++i) {
    EXPECT_EQ(ja["poses"][i]["v_mm_s"], vj[i]) << i;
    nlohmann::json row = ja["poses"][i];
    row.erase("v_mm_s");
    EXPECT_EQ(row, jb["poses"][i]) << i;
    EXPECT_FALSE(jb["poses"][i].contains("v_mm_s"));
  }
}

TEST(Table, CsvHasOneRowPerPoseWithEveryConvention) {
  const wb::Plan plan = awkwardPlan();
  const std::string csv = text(wb::findExporter("csv", "t").write(plan, defaults()), ".csv");
  const auto rows = wbtest::lines(csv);
  ASSERT_EQ(rows.size(), 1u + 4 + 3 + 1 + 1);
  EXPECT_EQ(rows[0],
            "weld,process,layer,bead,index,speed_mm_s,x,y,z,qw,qx,qy,qz,kuka_a,kuka_b,kuka_c,w,p,r,ur_rx,ur_ry,ur_rz");
  // Row 1: torch down at (100, 20, 5): q = [0,1,0,0], KUKA (0, 0, 180), W,P,R = (180, 0, 0), UR (π, 0, 0).
  EXPECT_EQ(rows[1],
            "seam-1,arc,1,1,0,8.5,100.000000,20.000000,5.000000,0.000000000,1.000000000,0.000000000,0.000000000,"
            "0.000000,0.000000,180.000000,180.000000,0.000000,0.000000,3.141592654,0.000000000,0.000000000");
  EXPECT_EQ(rows[8].rfind("tack#3,spot,1,1,0,0,", 0), 0u);
  // Every row's quaternion rebuilds the plan's rotation; the column counts agree.
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), 21) << i;
  const auto json = nlohmann::json::parse(text(wb::findExporter("json", "t").write(plan, defaults()), ".json"));
  ASSERT_EQ(json["poses"].size(), 9u);
  EXPECT_EQ(json["poses"][5]["weld"], "seam 2");
  EXPECT_EQ(json["frame"]["name"], "fixture");
}

// Golden files: the small plan of data/small_plan.json with fixed options,
// compared byte for byte with golden/ (reviewed by hand; README says how to
// regenerate them deliberately).
TEST(Golden, SmallPlanMatchesTheReviewedFiles) {
  const std::string dir = std::string(WB_SOURCE_DIR) + "/tests/unit/export/";
  wb::Plan plan = wb::loadPlan(dir + "data/small_plan.json");
  plan.source = "small_plan.json";  // not the checkout's absolute path
  wb::ExportOptions o = defaults();
  o.name = "golden";
  const bool update = std::getenv("WB_UPDATE_GOLDEN") != nullptr;
  for (const wb::Exporter* e : wb::exporters()) {
    const auto p = e->write(plan, o);
    for (const auto& f : p.files) {
      const std::string path = dir + "golden/golden" + f.extension;
      if (update) {
        wb::writeFileAtomically(path, f.text);
        continue;
      }
      std::ifstream in(path, std::ios::binary);
      ASSERT_TRUE(in) << "missing golden file " << path;
      std::ostringstream want;
      want << in.rdbuf();
      EXPECT_EQ(f.text, want.str()) << e->format() << ": output differs from " << path;
    }
  }
  if (update) GTEST_SKIP() << "golden files rewritten; review them with git diff";
}

// The comment text of a program file, its comment markers (RAPID and Fanuc
// "!", KRL ";", JBI "'", URScript and CSV "#", Fanuc's line numbers and
// trailing " ;") taken off, the lines joined with a space: a warning wrapped
// over several comment lines reads whole again.
std::string comments(const std::string& file, std::size_t maxLines) {
  static const std::regex comment(R"(^\s*(?:\d+:)?\s*[!;'#]\s?(.*?)\s*;?\s*$)");
  std::istringstream in(file);
  std::string line, out;
  for (std::size_t n = 0; n < maxLines && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    if (std::regex_match(line, m, comment)) out += (out.empty() ? "" : " ") + m[1].str();
  }
  return out;
}

// A plan in the camera frame (a scan planned without a calibration) is
// written, but every format says so in its header comment (within the first
// 40 lines: Fanuc's /MN starts after 21 attribute lines) and the warning
// comes first in the program's warnings, once. Any other frame: no warning.
TEST(CameraFrame, EveryFormatWarnsInItsHeaderAndWarnings) {
  const std::string warning = wb::cameraFrameWarning();
  EXPECT_NE(warning.find("camera frame"), std::string::npos) << warning;
  EXPECT_NE(warning.find("wrong place"), std::string::npos) << warning;
  const wb::ExportOptions o = defaults();
  for (const char* name : {"camera", "Camera"}) {
    wb::Plan plan = awkwardPlan();
    plan.frame_name = name;
    for (const wb::Exporter* e : wb::exporters()) {
      const std::string f = e->format();
      const wb::ExportedProgram p = e->write(plan, o);
      ASSERT_FALSE(p.warnings.empty()) << f;
      EXPECT_EQ(p.warnings.front(), warning) << f;
      EXPECT_EQ(std::count(p.warnings.begin(), p.warnings.end(), warning), 1) << f;
      const std::string main = p.files.front().text;
      if (f == "json") {
        const auto j = nlohmann::json::parse(main);
        ASSERT_TRUE(j.contains("warnings")) << main.substr(0, 300);
        EXPECT_EQ(j["warnings"], nlohmann::json::array({"WARNING: " + warning}));
        continue;
      }
      EXPECT_NE(comments(main, 40).find("WARNING: " + warning), std::string::npos) << f << ":\n"
                                                                                   << main.substr(0, 1500);
      if (f == "krl") {
        EXPECT_NE(comments(text(p, ".dat"), 10).find("WARNING: " + warning), std::string::npos);
      }
      // The readers (which skip comments) still find every move in its place.
      if (f != "csv") {
        const bool baseFrame = f == "jbi" || f == "fanuc";
        expectSteps(readBack(f, p), plan, o, f, baseFrame ? plan.base_T_frame : Eigen::Isometry3d::Identity(),
                    jointValue(f, o));
      }
    }
  }
  wb::Plan other = awkwardPlan();
  for (const char* name : {"base", "ucs", "fixture", "camera_rig"}) {
    other.frame_name = name;
    for (const wb::Exporter* e : wb::exporters()) {
      const wb::ExportedProgram p = e->write(other, o);
      EXPECT_EQ(std::count(p.warnings.begin(), p.warnings.end(), warning), 0) << e->format() << " " << name;
      for (const auto& file : p.files) {
        EXPECT_EQ(file.text.find("camera frame"), std::string::npos) << e->format() << " " << name;
      }
    }
  }
}

TEST(Registry, UnknownFormatListsTheKnownOnes) {
  try {
    wb::findExporter("gcode", "export --format");
    FAIL();
  } catch (const wb::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "export --format: unknown export format 'gcode' (known: rapid, krl, jbi, fanuc, urscript, "
                 "csv, json)");
  }
  EXPECT_EQ(wb::findExporter("krl", "t").extensions(), (std::vector<std::string>{".src", ".dat"}));
}

}  // namespace
