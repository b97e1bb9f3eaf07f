// weldbench-cli spc on a results database written through the store (label
// "cli"): the chart of a series worked out by hand, the filters, the CSV, and
// bad inputs each an exit 2 with one line and no output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "production/sqlite_store.h"
#include "tests/cli/cli_runner.h"

namespace fs = std::filesystem;
using namespace wb::production;

namespace {

class SpcCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wb_spc_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  wb::test::CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir_, args); }

  // Inspections of `part_type` at `station`, one a minute from 06:00, with the throat values given.
  void record(SqliteStore& store, const std::string& part_type, const std::string& station,
              const std::vector<double>& throat, int minute0 = 0) {
    for (std::size_t i = 0; i < throat.size(); ++i) {
      InspectionRecord r;
      const int m = minute0 + int(i);
      char at[32];
      std::snprintf(at, sizeof at, "2026-12-24T%02d:%02d:00.000Z", 6 + m / 60, m % 60);
      r.id = part_type + station + std::to_string(m);
      r.part_type = part_type;
      r.part_id = "P" + std::to_string(m);
      r.inspected_at = at;
      r.station = station;
      r.job = "job.json";
      r.command = "tjoint";
      r.verdict = "pass";
      r.measurements = {{"throat_mm", "", throat[i]}, {"angle_deg", "", 90.0}};
      ASSERT_EQ(store.record(r), RecordOutcome::Recorded);
    }
  }
  void expectBadInput(const wb::test::CliRun& r, const std::string& mention) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  fs::path dir_;
};

// x = 10 12 11 13 12 14 11 12 (test_spc.cpp's series): mean 11.875, MR-bar 12/7, sigma (12/7)/1.128.
const std::vector<double> kThroat = {10, 12, 11, 13, 12, 14, 11, 12};

TEST_F(SpcCli, IndividualsChartOfARecordedSeries) {
  {
    SqliteStore store(p("records.sqlite"));
    record(store, "T6", "cell-1", kThroat);
    record(store, "T6", "cell-2", {50, 60, 70}, 100);  // another station: filtered out below
    record(store, "T8", "cell-1", {1, 2, 3}, 200);     // another part type
  }
  {
    // What the page offers to chart.
    SqliteStore store(p("records.sqlite"));
    EXPECT_EQ(store.partTypes(), (std::vector<std::string>{"T6", "T8"}));
    EXPECT_EQ(store.stationsOf("T6"), (std::vector<std::string>{"cell-1", "cell-2"}));
    EXPECT_EQ(store.ResultsStore::stationsOf("T6"), store.stationsOf("T6"));  // the generic way agrees
    EXPECT_EQ(store.ResultsStore::partTypes(), store.partTypes());
  }
  const auto r = cli("spc " + p("records.sqlite") +
                     " --part-type T6 --quantity throat_mm --station cell-1 --lsl 8 --usl 16 --csv " + p("points.csv") +
                     " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double sigma = (12.0 / 7.0) / 1.128;
  EXPECT_EQ(j["points"], 8);
  EXPECT_EQ(j["chart_type"], "individuals");
  EXPECT_NEAR(j["control_limits"]["center"].get<double>(), 11.875, 1e-9);
  EXPECT_NEAR(j["control_limits"]["upper"].get<double>(), 11.875 + 3 * sigma, 1e-9);
  EXPECT_NEAR(j["moving_range_limits"]["upper"].get<double>(), 3.267 * 12.0 / 7.0, 1e-9);
  EXPECT_NEAR(j["capability"]["cpk"].get<double>(), 3.875 / (3 * sigma), 1e-9);
  EXPECT_EQ(j["part_type"], "T6");
  EXPECT_TRUE(j["violations"].empty());
  std::ifstream csv(p("points.csv"));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header, "point,value,inspection_id,part_id,inspected_at,station,rules");
  EXPECT_EQ(first, "1,10,T6cell-10,P0,2026-12-24T06:00:00.000Z,cell-1,");
}

TEST_F(SpcCli, DriftIsFlaggedAtItsInspection) {
  // A baseline of 12 points repeating 10.1 10.2 9.9 9.8 (mean 10; moving ranges six of 0.1 and five of 0.3,
  // MR-bar 2.1/11, sigma 0.16925), then 10 points at 9.5: 2.95 sigma below, inside 3 sigma. Western Electric 2
  // (2 of 3 beyond 2 sigma) completes at point 14 (1-based; point 12 is 9.8, inside 2 sigma).
  std::vector<double> x;
  const double pattern[4] = {10.1, 10.2, 9.9, 9.8};
  for (int i = 0; i < 12; ++i) x.push_back(pattern[i % 4]);
  for (int i = 0; i < 10; ++i) x.push_back(9.5);
  {
    SqliteStore store(p("records.sqlite"));
    record(store, "T6", "cell-1", x);
  }
  const auto r = cli("spc " + p("records.sqlite") +
                     " --part-type T6 --quantity throat_mm --baseline-count 12 --rule-set western_electric --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["sigma_within"].get<double>(), (2.1 / 11) / 1.128, 1e-9);
  ASSERT_FALSE(j["violations"].empty());
  EXPECT_EQ(j["violations"][0]["rule"], "western_electric_2");
  EXPECT_EQ(j["violations"][0]["point"], 14);
  EXPECT_EQ(j["violations"][0]["part_id"], "P13");
  EXPECT_EQ(j["baseline_points"], nlohmann::json({1, 12}));
}

TEST_F(SpcCli, BadInputsAreOneLine) {
  {
    SqliteStore store(p("records.sqlite"));
    record(store, "T6", "cell-1", kThroat);
  }
  const std::string db = p("records.sqlite");
  expectBadInput(cli("spc " + p("missing.sqlite") + " --part-type T6 --quantity throat_mm"), "missing.sqlite");
  expectBadInput(cli("spc " + db + " --quantity throat_mm"), "--part-type");
  expectBadInput(cli("spc " + db + " --part-type T9 --quantity throat_mm"), "no recorded values");
  expectBadInput(cli("spc " + db + " --part-type T6 --quantity throat_mm --lsl x"), "lsl");
  expectBadInput(cli("spc " + db + " --part-type T6 --quantity angle_deg"), "the same");  // no spread
  expectBadInput(cli("spc " + db + " --part-type T6 --quantity throat_mm --chart xbar_r --subgroup-size 5"), "too few");
  expectBadInput(cli("spc " + db + " --part-type T6 --quantity throat_mm --csv " + p("x.csv") + " --baseline-first 20"),
                 "baseline");
  EXPECT_FALSE(fs::exists(p("x.csv")));
  expectBadInput(cli("spc " + db + " --part-type T6 --quantity throat_mm --frobnicate 1"), "frobnicate");
}

}  // namespace
