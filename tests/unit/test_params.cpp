#include <gtest/gtest.h>

#include <limits>

#include "algorithms/core/error.h"
#include "algorithms/core/param_flags.h"
#include "algorithms/core/params.h"

using wb::Bound;
using wb::Param;
using wb::ParamDecl;
using wb::ParamType;

namespace {
wb::StageDecl sampleDecl() {
  return {"voxel_grid",
          "Voxel grid",
          "",
          {Param::real("leaf_mm").label("Leaf").unit("mm").range(0, 100, Bound::Exclusive).step(0.1).byDefault(1.0),
           Param::integer("k").label("K").range(1, 1000).byDefault(50),
           Param::choice("keep", {"inliers", "outliers"}).label("Keep").byDefault("inliers"),
           Param::vector3("min").label("Min").unit("mm").range(-10, 10).byDefault(nlohmann::json::array({0, 0, 0}))}};
}
std::string messageOf(const nlohmann::json& given) {
  try {
    wb::validateParams(sampleDecl(), given, "r.json");
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Params, DefaultsFillMissingKeys) {
  auto p = wb::validateParams(sampleDecl(), {{"type", "voxel_grid"}}, "r.json");
  EXPECT_DOUBLE_EQ(p["leaf_mm"].get<double>(), 1.0);
  EXPECT_EQ(p["k"].get<int>(), 50);
  EXPECT_EQ(p["keep"], "inliers");
  EXPECT_FALSE(p.contains("type"));
}

TEST(Params, OutOfRangeNamesFileKeyValueAndRange) {
  const auto m = messageOf({{"leaf_mm", -1}});
  EXPECT_EQ(m, "r.json: stage 'voxel_grid': key 'leaf_mm' = -1 is out of range (0, 100] mm");
  EXPECT_NE(messageOf({{"leaf_mm", 0}}).find("out of range"), std::string::npos);  // exclusive lower bound
  EXPECT_EQ(messageOf({{"leaf_mm", 100}}), "");                                    // inclusive upper bound
}

TEST(Params, UnknownKeyListsKnownKeys) {
  const auto m = messageOf({{"leaf", 1}});
  EXPECT_NE(m.find("unknown key 'leaf'"), std::string::npos);
  EXPECT_NE(m.find("leaf_mm, k, keep, min"), std::string::npos);
}

TEST(Params, TypesAreChecked) {
  EXPECT_NE(messageOf({{"k", 2.5}}).find("is not an integer"), std::string::npos);
  EXPECT_NE(messageOf({{"leaf_mm", "big"}}).find("is not a number"), std::string::npos);
  EXPECT_NE(messageOf({{"keep", "both"}}).find("one of inliers, outliers"), std::string::npos);
  EXPECT_NE(messageOf({{"min", {1, 2}}}).find("array of 3 numbers"), std::string::npos);
  EXPECT_NE(messageOf({{"min", {1, 2, 11}}}).find("component 11 is out of range"), std::string::npos);
}

TEST(Params, ParseText) {
  const auto d = sampleDecl();
  EXPECT_DOUBLE_EQ(wb::parseParamText(d.params[0], "2.5", "cli").get<double>(), 2.5);
  EXPECT_EQ(wb::parseParamText(d.params[3], "1,2,3", "cli"), nlohmann::json::array({1.0, 2.0, 3.0}));
  EXPECT_THROW(wb::parseParamText(d.params[0], "2.5mm", "cli"), wb::InputError);
  EXPECT_THROW(wb::parseParamText(d.params[3], "1,2", "cli"), wb::InputError);
}

std::string textMessage(const ParamDecl& p, const std::string& text) {
  try {
    wb::parseParamText(p, text, "cli");
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}

// Issue 20 §5: the command line reads numbers as the cloud files do: no hex, and an underflowing value is read
// (as strtod gives it), not called "not a number".
TEST(Params, ParseTextReadsNumbersAsFilesDo) {
  const auto d = sampleDecl();
  EXPECT_EQ(textMessage(d.params[0], "0x10"), "cli: --leaf-mm '0x10' is not a number");
  EXPECT_EQ(textMessage(d.params[0], "0X1p4"), "cli: --leaf-mm '0X1p4' is not a number");
  EXPECT_EQ(textMessage(d.params[3], "1,0x2,3"), "cli: --min '1,0x2,3' is not a number");
  EXPECT_EQ(textMessage(d.params[0], " 2"), "cli: --leaf-mm ' 2' is not a number");
  EXPECT_EQ(wb::parseParamText(d.params[0], "1e-400", "cli").get<double>(), 0.0);
  const double denormal = wb::parseParamText(d.params[0], "1e-310", "cli").get<double>();
  EXPECT_GT(denormal, 0.0);
  EXPECT_LT(denormal, std::numeric_limits<double>::min());
  EXPECT_EQ(wb::parseParamText(d.params[0], "+2.5", "cli").get<double>(), 2.5);
  EXPECT_EQ(wb::parseParamText(d.params[3], "1, 2 ,3", "cli"), nlohmann::json::array({1.0, 2.0, 3.0}));
  // The underflow is then a value like any other: out of (0, 100] as 0.
  try {
    wb::validateFlags(sampleDecl(), {{"leaf_mm", wb::parseParamText(d.params[0], "1e-400", "cli")}}, "cli");
    ADD_FAILURE() << "0 accepted in (0, 100]";
  } catch (const wb::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cli: --leaf-mm = 0 is out of range (0, 100] mm");
  }
}

// Issue 20 §5: values given as flags are named as the user types them; a recipe's keep their JSON keys.
TEST(Params, ValidateFlagsNamesTheFlag) {
  auto flagMessage = [](const wb::StageDecl& decl, const nlohmann::json& given) {
    try {
      wb::validateFlags(decl, given, "tjoint");
    } catch (const wb::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(flagMessage(sampleDecl(), {{"leaf_mm", -1}}), "tjoint: --leaf-mm = -1 is out of range (0, 100] mm");
  EXPECT_EQ(flagMessage(sampleDecl(), {{"k", 2.5}}), "tjoint: --k = 2.5 is not an integer");
  EXPECT_EQ(flagMessage(sampleDecl(), {{"min", {1, 2, 11}}}),
            "tjoint: --min component 11 is out of range [-10, 10] mm");
  EXPECT_EQ(flagMessage(sampleDecl(), {{"no_such_key", 1}}), "tjoint: unknown option --no-such-key");
  wb::StageDecl pair = {
      "pair", "", "", {Param::real("min_radius_mm").byDefault(1), Param::real("max_radius_mm").byDefault(2)}};
  pair.constraints.push_back({"min_radius_mm", "max_radius_mm"});
  EXPECT_EQ(flagMessage(pair, {{"min_radius_mm", 3}}), "tjoint: --min-radius-mm 3 is greater than --max-radius-mm 2");
  EXPECT_EQ(wb::validateFlags(sampleDecl(), {{"leaf_mm", 2}}, "cli"),
            wb::validateParams(sampleDecl(), {{"leaf_mm", 2}}, "cli"));
  EXPECT_EQ(messageOf({{"leaf_mm", -1}}), "r.json: stage 'voxel_grid': key 'leaf_mm' = -1 is out of range (0, 100] mm");
  EXPECT_EQ(wb::flagName("slice_step_mm"), "--slice-step-mm");
}

TEST(Params, DescribeRange) {
  const auto d = sampleDecl();
  EXPECT_EQ(d.params[0].describeRange(), "(0, 100] mm");
  EXPECT_EQ(d.params[1].describeRange(), "[1, 1000]");
  EXPECT_EQ(d.params[2].describeRange(), "one of inliers, outliers");
}

// ---- the builder, roles, constraints, field units, groups, typed options ----

TEST(ParamBuilder, SetsEveryFieldItNames) {
  const ParamDecl d = wb::Param::real("distance_mm")
                          .label("Distance")
                          .unit("mm")
                          .range(0, 1000, wb::Bound::Exclusive)
                          .step(0.1)
                          .byDefault(1.0)
                          .help("Inlier distance.")
                          .role(wb::ParamRole::InlierThreshold);
  EXPECT_EQ(d.key, "distance_mm");
  EXPECT_STREQ(d.label, "Distance");
  EXPECT_EQ(d.unit, "mm");
  EXPECT_EQ(d.type, ParamType::Real);
  EXPECT_EQ(d.min, 0);
  EXPECT_EQ(d.max, 1000);
  EXPECT_TRUE(d.min_exclusive);
  EXPECT_EQ(d.step, 0.1);
  EXPECT_EQ(d.default_value, 1.0);
  EXPECT_STREQ(d.help, "Inlier distance.");
  EXPECT_EQ(d.role, wb::ParamRole::InlierThreshold);
  EXPECT_EQ(d.describeRange(), "(0, 1000] mm");
  // A choice defaults to its first value, an integer steps by one.
  const ParamDecl c = wb::Param::choice("keep", {"inliers", "outliers"});
  EXPECT_EQ(c.default_value, "inliers");
  EXPECT_EQ(wb::ParamDecl(wb::Param::integer("k")).step, 1);
}

TEST(ParamBuilder, LogScaleNeedsAPositiveSpan) {
  const ParamDecl d = wb::Param::real("distance_mm").range(0, 1000, wb::Bound::Exclusive).logScale(0.01, 100);
  EXPECT_TRUE(d.isLogScale());
  EXPECT_EQ(d.log_lo, 0.01);
  EXPECT_EQ(d.log_hi, 100);
  EXPECT_FALSE(wb::ParamDecl(wb::Param::real("x")).isLogScale());
  // A log scale cannot start at zero (the pass-through's limits are linear) or run backwards.
  EXPECT_THROW(wb::Param::real("x").logScale(0, 100), std::logic_error);
  EXPECT_THROW(wb::Param::real("x").logScale(10, 1), std::logic_error);
  // A copy into a group keeps it.
  EXPECT_TRUE(wb::ParamDecl(wb::Param::from(d).key("paper_distance_mm")).isLogScale());
}

namespace {
wb::StageDecl rangeDecl() {
  return {
      "cut",
      "Cut",
      "",
      {wb::Param::text("field").role(wb::ParamRole::RangeField).byDefault("z"),
       wb::Param::real("lo").role(wb::ParamRole::RangeMin).unit("mm").unitFrom("field").range(-100, 100).byDefault(-1),
       wb::Param::real("hi").role(wb::ParamRole::RangeMax).unit("mm").unitFrom("field").range(-100, 100).byDefault(1),
       wb::Param::vector3("box_lo").range(-10, 10).byDefault({0, 0, 0}),
       wb::Param::vector3("box_hi").range(-10, 10).byDefault({1, 1, 1})},
      {{"lo", "hi"}, {"box_lo", "box_hi"}}};
}
std::string rangeMessage(const nlohmann::json& given) {
  try {
    wb::validateParams(rangeDecl(), given, "r.json");
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParamConstraints, LesserAboveGreaterIsRefusedBeforeAnyRun) {
  EXPECT_EQ(rangeMessage({{"lo", 5}, {"hi", 2}}), "r.json: stage 'cut': lo 5 is greater than hi 2");
  EXPECT_EQ(rangeMessage({{"lo", 2}, {"hi", 2}}), "");  // equal is a valid (empty-width) range
  EXPECT_EQ(rangeMessage({{"box_lo", {0, 5, 0}}, {"box_hi", {3, 3, 3}}}),
            "r.json: stage 'cut': box_lo [0, 5, 0] is greater than box_hi [3, 3, 3] in y (5 > 3)");
}

TEST(ParamRoles, FindByRole) {
  const auto d = rangeDecl();
  ASSERT_TRUE(d.findRole(wb::ParamRole::RangeMin));
  EXPECT_EQ(d.findRole(wb::ParamRole::RangeMin)->key, "lo");
  EXPECT_EQ(d.findRole(wb::ParamRole::RangeField)->key, "field");
  EXPECT_EQ(d.findRole(wb::ParamRole::BoxPose), nullptr);
  EXPECT_THROW(d.at("nope"), std::logic_error);
}

TEST(ParamUnits, FollowTheFieldTheRangeCuts) {
  const auto d = rangeDecl();
  EXPECT_EQ(d.at("lo").unitIn({{"field", "z"}}), "mm");
  EXPECT_EQ(d.at("lo").unitIn({{"field", "intensity"}}), "");
  // The message gives the range in the field's unit: none for intensity.
  EXPECT_EQ(rangeMessage({{"field", "intensity"}, {"lo", -500}}),
            "r.json: stage 'cut': key 'lo' = -500 is out of range [-100, 100]");
  EXPECT_EQ(rangeMessage({{"field", "x"}, {"lo", -500}}),
            "r.json: stage 'cut': key 'lo' = -500 is out of range [-100, 100] mm");
}

TEST(ParamGroups, MembersKeepTheInnerRangeAndHandBackInnerKeys) {
  static const wb::StageDecl inner = rangeDecl();
  wb::ParamGroup g(inner);
  const wb::StageDecl outer{"outer",
                            "",
                            "",
                            {g.take("field", "paper_field").byDefault("x"), g.take("lo", "paper_lo").byDefault(-10),
                             g.take("hi", "paper_hi").byDefault(40)}};
  EXPECT_EQ(outer.at("paper_lo").min, -100);  // the inner declaration's range
  EXPECT_EQ(outer.at("paper_lo").unit_from, "paper_field");
  const auto p = wb::validateParams(outer, {{"paper_hi", 50}}, "r.json");
  EXPECT_EQ(g.values(p), (nlohmann::json{{"field", "x"}, {"lo", -10.0}, {"hi", 50.0}}));
  EXPECT_THROW(g.take("nope", "paper_nope"), std::logic_error);
}

namespace {
struct FitOptions {
  double distance_mm = 2.5;
  int iterations = 100;
  std::string keep = "outliers";
};
}  // namespace

TEST(OptionsDecl, DefaultsComeFromTheStructAndReadFillsIt) {
  wb::OptionsDecl<FitOptions> o;
  o.bind(&FitOptions::distance_mm, wb::Param::real("distance_mm").range(0, 10))
      .bind(&FitOptions::iterations, wb::Param::integer("iterations").range(1, 1000))
      .bind(&FitOptions::keep, wb::Param::choice("keep", {"inliers", "outliers"}).byDefault("outliers"));
  ASSERT_EQ(o.params().size(), 3u);
  EXPECT_EQ(o.params()[0].default_value, 2.5);
  EXPECT_EQ(o.params()[1].default_value, 100);
  const wb::StageDecl decl{"fit", "", "", o.params()};
  const FitOptions f = o.read(wb::validateParams(decl, {{"iterations", 7}, {"keep", "inliers"}}, "r.json"));
  EXPECT_EQ(f.distance_mm, 2.5);
  EXPECT_EQ(f.iterations, 7);
  EXPECT_EQ(f.keep, "inliers");
}
