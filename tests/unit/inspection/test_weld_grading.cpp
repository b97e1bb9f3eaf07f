// ISO 5817 and AWS D1.1 grading on hand-made slices just inside and just
// outside each limit (limits worked out by hand from the issue's table).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "algorithms/core/error.h"
#include "algorithms/inspection/weld_standards.h"

namespace {

// A weld of `n` slices every 1 mm whose every value is well inside every
// limit; `edit` changes the slices under test.
wb::TJointResult weld(int n, const std::function<void(wb::TJointSlice&, int)>& edit = {}) {
  wb::TJointResult r;
  r.weld_length_mm = n;
  for (int k = 0; k < n; ++k) {
    wb::TJointSlice s;
    s.s_mm = 0.5 + k;
    s.valid = true;
    s.leg_height_mm = s.leg_width_mm = 6;
    s.throat_mm = 4.24;
    s.convexity_mm = 0.5;
    s.face_width_mm = 8.49;
    s.toe_angle_base_deg = s.toe_angle_rib_deg = 125;
    s.asymmetry_mm = 0;
    if (edit) edit(s, k);
    r.slices.push_back(s);
  }
  wb::summarise(r);
  return r;
}

std::string verdict(const wb::Grade& g, const std::string& level) {
  return g.summary["levels"][level]["verdict"].get<std::string>();
}

wb::Grade iso(const wb::TJointResult& r, double a = 0, const std::string& level = "") {
  wb::GradingOptions o;
  o.nominal_throat_mm = a;
  return wb::gradeWeld(r, wb::iso5817FilletTable(), o, level);
}

// Verdicts for B, C, D as one string, e.g. "fpp" = B fails, C and D pass.
std::string bcd(const wb::Grade& g) {
  std::string s;
  for (const char* l : {"B", "C", "D"}) s += verdict(g, l) == "pass" ? 'p' : 'f';
  return s;
}

TEST(Iso5817, ExcessiveConvexity503) {
  // Face width b = 10 mm: limits 1 + 0.10 b = 2.0 (B), 1 + 0.15 b = 2.5 (C), 1 + 0.25 b = 3.5 (D).
  auto conv = [](double c, double w = 10) {
    return iso(weld(20, [&](wb::TJointSlice& s, int k) {
      if (k == 7) s.convexity_mm = c, s.face_width_mm = w;
    }));
  };
  EXPECT_EQ(bcd(conv(1.99)), "ppp");
  EXPECT_EQ(bcd(conv(2.01)), "fpp");
  EXPECT_EQ(bcd(conv(2.49)), "fpp");
  EXPECT_EQ(bcd(conv(2.51)), "ffp");
  EXPECT_EQ(bcd(conv(3.49)), "ffp");
  EXPECT_EQ(bcd(conv(3.51)), "fff");
  // The caps: face width 30 mm gives 4.0 / 5.5 / 8.5, capped at 3 / 4 / 5.
  EXPECT_EQ(bcd(conv(2.99, 30)), "ppp");
  EXPECT_EQ(bcd(conv(3.01, 30)), "fpp");
  EXPECT_EQ(bcd(conv(4.01, 30)), "ffp");
  EXPECT_EQ(bcd(conv(5.01, 30)), "fff");
  // The failing slice and the reason are named.
  const wb::Grade g = conv(2.2);
  EXPECT_EQ(g.slices[7]["B"]["verdict"], "fail");
  EXPECT_EQ(g.slices[6]["B"]["verdict"], "pass");
  const std::string reason = g.summary["levels"]["B"]["reasons"][0].get<std::string>();
  EXPECT_NE(reason.find("503"), std::string::npos) << reason;
  EXPECT_NE(reason.find("1 of 20 slices"), std::string::npos) << reason;
}

TEST(Iso5817, ThroatTooLarge5214) {
  // a = 5: excess limits 1 + 0.15 a = 1.75 (B), 1 + 0.2 a = 2.0 (C), D unlimited.
  auto throat = [](double t) {
    return iso(weld(10,
                    [&](wb::TJointSlice& s, int k) {
                      s.throat_mm = 5.0;  // the nominal, so that only slice 3 departs
                      if (k == 3) s.throat_mm = t;
                    }),
               5.0);
  };
  EXPECT_EQ(bcd(throat(6.74)), "ppp");
  EXPECT_EQ(bcd(throat(6.76)), "fpp");
  EXPECT_EQ(bcd(throat(6.99)), "fpp");
  EXPECT_EQ(bcd(throat(7.01)), "ffp");
  EXPECT_EQ(bcd(throat(20.0)), "ffp");
}

TEST(Iso5817, ThroatTooSmall5213WithShortImperfections) {
  // a = 10: B not permitted; C 0.3 + 0.1 a = 1.3 capped at 1.0; D 1.3 (cap 2). Short: 25 mm per 100 mm
  // (deficits within the 0.1 mm tolerance are not imperfections).
  auto thin = [](double deficit, int slices) {
    return iso(weld(100,
                    [&](wb::TJointSlice& s, int k) {
                      s.throat_mm = 10.0;
                      if (k < slices) s.throat_mm = 10.0 - deficit;
                    }),
               10.0);
  };
  EXPECT_EQ(bcd(thin(0.0, 0)), "ppp");
  // Not permitted at B: anything beyond the measurement tolerance (0.1 mm by default).
  EXPECT_EQ(bcd(thin(0.09, 1)), "ppp");
  EXPECT_EQ(bcd(thin(0.11, 1)), "fpp");
  EXPECT_EQ(bcd(thin(0.99, 5)), "fpp");
  EXPECT_EQ(bcd(thin(1.01, 5)), "ffp");
  EXPECT_EQ(bcd(thin(1.29, 5)), "ffp");
  EXPECT_EQ(bcd(thin(1.31, 5)), "fff");
  // Within the limit but longer than 25 mm in 100 mm: no longer short.
  EXPECT_EQ(bcd(thin(0.5, 25)), "fpp");
  EXPECT_EQ(bcd(thin(0.5, 26)), "fff");
  const wb::Grade g = thin(0.5, 26);
  const std::string reason = g.summary["levels"]["C"]["reasons"][0].get<std::string>();
  EXPECT_NE(reason.find("short imperfections total 26"), std::string::npos) << reason;
}

TEST(Iso5817, Asymmetry512) {
  // a = 5: 1.5 + 0.15 a = 2.25 (B), 2 + 0.15 a = 2.75 (C), 2 + 0.2 a = 3.0 (D).
  auto asym = [](double d, double a) {
    return iso(weld(10,
                    [&](wb::TJointSlice& s, int k) {
                      s.throat_mm = 5;
                      if (k == 2) s.asymmetry_mm = d;
                    }),
               a);
  };
  EXPECT_EQ(bcd(asym(2.24, 5)), "ppp");
  EXPECT_EQ(bcd(asym(2.26, 5)), "fpp");
  EXPECT_EQ(bcd(asym(2.74, 5)), "fpp");
  EXPECT_EQ(bcd(asym(2.76, 5)), "ffp");
  EXPECT_EQ(bcd(asym(2.99, 5)), "ffp");
  EXPECT_EQ(bcd(asym(3.01, 5)), "fff");
  // No nominal throat: the measured throat (5 mm here) stands in for a.
  EXPECT_EQ(bcd(asym(2.26, 0)), "fpp");
}

TEST(Iso5817, IncorrectToe505) {
  auto toe = [](double alpha) {
    return iso(weld(10, [&](wb::TJointSlice& s, int k) {
      if (k == 9) s.toe_angle_rib_deg = alpha;
    }));
  };
  EXPECT_EQ(bcd(toe(110.1)), "ppp");
  EXPECT_EQ(bcd(toe(109.9)), "fpp");
  EXPECT_EQ(bcd(toe(100.1)), "fpp");
  EXPECT_EQ(bcd(toe(99.9)), "ffp");
  EXPECT_EQ(bcd(toe(90.1)), "ffp");
  EXPECT_EQ(bcd(toe(89.9)), "fff");
}

TEST(Iso5817, WithoutNominalThroatTheThroatChecksAreSkippedAndSaid) {
  const wb::Grade g = iso(weld(10), 0, "C");
  EXPECT_EQ(g.summary["verdict"], "pass");
  EXPECT_EQ(g.summary["level"], "C");
  bool said = false;
  for (const auto& n : g.summary["levels"]["C"]["notes"])
    said |= n.get<std::string>().find("5213") != std::string::npos &&
            n.get<std::string>().find("not checked") != std::string::npos;
  EXPECT_TRUE(said) << g.summary.dump(1);
}

TEST(Iso5817, UnmeasuredSlicesAreNotGradedButCounted) {
  const wb::Grade g = iso(weld(10, [](wb::TJointSlice& s, int k) {
    if (k == 4) s.valid = false, s.convexity_mm = 99;
  }));
  EXPECT_EQ(bcd(g), "ppp");
  EXPECT_EQ(g.slices[4]["B"]["verdict"], "not measured");
  const std::string note = g.summary["levels"]["B"]["notes"].back().get<std::string>();
  EXPECT_NE(note.find("1 of 10 slices could not be measured"), std::string::npos) << note;
}

TEST(AwsD11, ConvexityByFaceWidth) {
  auto aws = [](double c, double w) {
    const wb::TJointResult r = weld(10, [&](wb::TJointSlice& s, int k) {
      if (k == 0) s.convexity_mm = c, s.face_width_mm = w;
    });
    return verdict(wb::gradeWeld(r, wb::awsD11FilletTable(), {}), "statically loaded");
  };
  EXPECT_EQ(aws(1.99, 8.0), "pass");  // W <= 8 mm: 2 mm
  EXPECT_EQ(aws(2.01, 8.0), "fail");
  EXPECT_EQ(aws(2.99, 8.1), "pass");  // 8 < W < 25 mm: 3 mm
  EXPECT_EQ(aws(3.01, 24.9), "fail");
  EXPECT_EQ(aws(4.99, 25.0), "pass");  // W >= 25 mm: 5 mm
  EXPECT_EQ(aws(5.01, 30.0), "fail");
}

TEST(AwsD11, UndersizeByNominalLeg) {
  // L = 6 mm: U = 2.5 mm, over at most 10 % of the weld.
  auto under = [](double smaller_leg, int slices) {
    const wb::TJointResult r = weld(100, [&](wb::TJointSlice& s, int k) {
      if (k < slices) s.leg_width_mm = smaller_leg;
    });
    wb::GradingOptions o;
    o.nominal_leg_mm = 6;
    return verdict(wb::gradeWeld(r, wb::awsD11FilletTable(), o), "statically loaded");
  };
  EXPECT_EQ(under(3.51, 5), "pass");
  EXPECT_EQ(under(3.49, 1), "fail");
  EXPECT_EQ(under(5.0, 10), "pass");
  EXPECT_EQ(under(5.0, 11), "fail");
}

TEST(LimitTables, BadTablesAreRejectedWithTheEntryNamed) {
  EXPECT_THROW(wb::parseLimitTable("{", "t.json"), wb::InputError);
  try {
    wb::parseLimitTable(R"({"standard": "X", "levels": ["B"], "checks": [{"id": "1", "name": "n",
        "quantity": "sparkle_mm", "compare": "le", "limits": {"B": {"const": 1}}}]})",
                        "t.json");
    FAIL() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json: checks[0].quantity: unknown quantity"), std::string::npos)
        << e.what();
  }
  try {
    wb::parseLimitTable(R"({"standard": "X", "levels": ["B", "C"], "checks": [{"id": "1", "name": "n",
        "quantity": "convexity_mm", "compare": "le", "limits": {"B": {"const": 1}}}]})",
                        "t.json");
    FAIL() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no limit for level C"), std::string::npos) << e.what();
  }
  // The shipped tables parse and hold the issue's checks.
  EXPECT_EQ(wb::iso5817FilletTable().data["checks"].size(), 5u);
  EXPECT_EQ(wb::awsD11FilletTable().data["checks"].size(), 2u);
}

// Specification limits for SPC's capability, read off the tables by hand.
TEST(SpecLimits, ThroatAboutTheNominalAtEachLevel) {
  wb::GradingOptions o;
  o.nominal_throat_mm = 5;
  // C: deficit min(0.3 + 0.1 x 5, 1.0) = 0.8, excess min(1 + 0.2 x 5, 4) = 2.0.
  auto c = wb::specLimits(wb::iso5817FilletTable(), "throat_mm", "C", o);
  ASSERT_TRUE(c.lower && c.upper);
  EXPECT_NEAR(*c.lower, 4.2, 1e-12);
  EXPECT_NEAR(*c.upper, 7.0, 1e-12);
  EXPECT_EQ(c.sources.size(), 2u);
  // B: a deficit is not permitted (the tolerance, 0.1), excess min(1 + 0.15 x 5, 3) = 1.75.
  auto b = wb::specLimits(wb::iso5817FilletTable(), "throat_mm", "B", o);
  EXPECT_NEAR(*b.lower, 4.9, 1e-12);
  EXPECT_NEAR(*b.upper, 6.75, 1e-12);
  // D: the excess is unlimited.
  auto d = wb::specLimits(wb::iso5817FilletTable(), "throat_mm", "D", o);
  EXPECT_NEAR(*d.lower, 4.2, 1e-12);
  EXPECT_FALSE(d.upper.has_value());
  // Without a nominal there is nothing to measure the throat against.
  auto none = wb::specLimits(wb::iso5817FilletTable(), "throat_mm", "C", {});
  EXPECT_FALSE(none.lower || none.upper);
  EXPECT_EQ(none.notes.size(), 2u);
}

TEST(SpecLimits, DirectChecksAndSliceBasedOnes) {
  auto toe = wb::specLimits(wb::iso5817FilletTable(), "toe_angle_min_deg", "C", {});
  EXPECT_NEAR(*toe.lower, 100.0, 1e-12);
  EXPECT_FALSE(toe.upper.has_value());
  // Convexity's limit grows with each slice's face width: no one value.
  auto cv = wb::specLimits(wb::iso5817FilletTable(), "convexity_mm", "C", {});
  EXPECT_FALSE(cv.lower || cv.upper);
  ASSERT_EQ(cv.notes.size(), 1u);
  EXPECT_NE(cv.notes[0].find("face_width_mm"), std::string::npos);
  // AWS D1.1 undersize for a 6 mm leg: the step "under 8 mm" allows 2.5.
  wb::GradingOptions o;
  o.nominal_leg_mm = 6;
  auto leg = wb::specLimits(wb::awsD11FilletTable(), "leg_height_mm", "statically loaded", o);
  EXPECT_NEAR(*leg.lower, 3.5, 1e-12);
  EXPECT_THROW(wb::specLimits(wb::iso5817FilletTable(), "throat_mm", "A", o), wb::InputError);
}

}  // namespace
