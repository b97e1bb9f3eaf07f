// The production record (issue 22): checksums, the JSON flattened into rows,
// jobs, the watched folder's idea of a complete scan, and the results store on
// SQLite and on a real PostgreSQL server (started here, never skipped), the
// same records read back from both, and a server stopped mid-batch.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "algorithms/core/error.h"
#include "production/job.h"
#include "production/result_flattening.h"
#include "production/results_store.h"
#include "production/scan_folder.h"
#include "production/sha256.h"
#include "production/sqlite_store.h"
#include "tests/unit/production/pg_server.h"

namespace {

namespace fs = std::filesystem;
using namespace wb::production;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("wb_prod_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path_ / name) << text; }

 private:
  fs::path path_;
};

// One server for the whole run; each test gets its own database on it.
wb::test::PgServer& server() {
  static wb::test::PgServer s;
  return s;
}

std::string freshPgDatabase() {
  static int n = 0;
  const std::string name = "t" + std::to_string(::getpid()) + "_" + std::to_string(++n);
  server().psql("CREATE DATABASE " + name);
  const std::string url = server().url();
  return url.substr(0, url.rfind('/') + 1) + name;
}

TEST(Sha256, KnownDigests) {
  // FIPS 180-2 appendix B examples and the empty string.
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 pieces;  // the same bytes fed in uneven pieces across the 64-byte blocks
  const std::string text(1000, 'a');
  for (std::size_t i = 0; i < text.size(); i += 7) pieces.update(text.substr(i, 7));
  EXPECT_EQ(pieces.hexDigest(), sha256Hex(text));
  TempDir dir;
  dir.write("f.txt", "abc");
  std::uint64_t size = 0;
  EXPECT_EQ(sha256File(dir / "f.txt", &size), sha256Hex("abc"));
  EXPECT_EQ(size, 3u);
  EXPECT_THROW(sha256File(dir / "missing.pcd"), wb::InputError);
}

TEST(ResultFlattening, NumbersSlicesWeldsAndVerdicts) {
  const auto j = nlohmann::json::parse(R"({
    "throat_mm": 4.5, "file": "a.pcd", "valid": true, "rib_plane": [0, 0, 1, -2],
    "summary": {"throat_mm": {"mean": 4.5}},
    "slices": [{"s_mm": 0, "throat_mm": 4.4, "root": [1, 2, 3]}, {"s_mm": 1, "valid": false}],
    "crossings": [{"gap_mm": 0.5}, {"gap_mm": 1.5}],
    "iso5817": {"standard": "ISO 5817:2014", "level": "C", "verdict": "fail",
                "levels": {"C": {"verdict": "fail", "reasons": ["throat too small", "convexity"]}}},
    "aws_d1_1": {"verdict": "pass", "reason": "every check within its limits"}
  })");
  InspectionRecord r;
  addCommandResult(r, j);
  auto has = [&](const std::string& q, const std::string& w, double v) {
    for (const auto& m : r.measurements)
      if (m.quantity == q && m.weld == w) return m.value == v;
    return false;
  };
  EXPECT_TRUE(has("throat_mm", "", 4.5));
  EXPECT_TRUE(has("rib_plane[3]", "", -2));
  EXPECT_TRUE(has("summary.throat_mm.mean", "", 4.5));
  EXPECT_TRUE(has("crossings[].gap_mm", "0", 0.5));
  EXPECT_TRUE(has("crossings[].gap_mm", "1", 1.5));
  EXPECT_EQ(r.measurements.size(), 1u + 4u + 1u + 2u);  // no strings, no booleans, nothing of the slices
  ASSERT_EQ(r.slices.size(), 5u);                       // s_mm, throat_mm, root[0..2]
  for (const auto& s : r.slices) {
    ASSERT_EQ(s.values.size(), 2u) << s.quantity;
    if (s.quantity == "slices[].s_mm") {
      EXPECT_EQ(s.values[1], 1);
    }
    if (s.quantity == "slices[].throat_mm") {
      EXPECT_EQ(s.values[0], 4.4);
      EXPECT_TRUE(std::isnan(s.values[1]));  // the second slice did not report it
    }
    if (s.quantity == "slices[].root[2]") {
      EXPECT_EQ(s.values[0], 3);
    }
  }
  ASSERT_EQ(r.verdicts.size(), 2u);
  EXPECT_EQ(r.verdict, "fail");
  for (const auto& v : r.verdicts)
    if (v.source == "iso5817") {
      EXPECT_EQ(v.standard, "ISO 5817:2014");
      EXPECT_EQ(v.level, "C");
      EXPECT_EQ(v.reasons, (std::vector<std::string>{"throat too small", "convexity"}));
    } else {
      EXPECT_EQ(v.source, "aws_d1_1");
      EXPECT_EQ(v.reasons, std::vector<std::string>{"every check within its limits"});
    }
  InspectionRecord none;
  addCommandResult(none, nlohmann::json::parse(R"({"points": 10})"));
  EXPECT_EQ(none.verdict, "measured");
}

TEST(Job, ReadsResolvesAndHashes) {
  TempDir dir;
  dir.write("recipe.json", R"({"version": 1, "stages": []})");
  dir.write("job.json", R"({"version": 1, "command": "tjoint", "options": {"recipe": "recipe.json", "level": "B",
    "nominal-throat-mm": 4}, "part_type": "bracket", "station": "cell-1", "part_id_pattern": "^(P\\d+)_"})");
  const Job a = loadJob(dir / "job.json");
  EXPECT_EQ(a.command, "tjoint");
  EXPECT_EQ(a.database, dir / "results.sqlite");  // beside the job
  EXPECT_EQ(a.reports, dir / "reports");
  EXPECT_EQ(a.report_formats, (std::vector<std::string>{"json", "html"}));
  ASSERT_EQ(a.options.size(), 3u);
  bool recipe = false;
  for (const auto& [k, v] : a.options) {
    if (k == "recipe") recipe = v == dir / "recipe.json";
    if (k == "nominal_throat_mm") {
      EXPECT_EQ(v, "4");
    }
  }
  EXPECT_TRUE(recipe);
  EXPECT_EQ(partIdOf(a, "/in/P17_left.pcd", nullptr), "P17");
  EXPECT_EQ(partIdOf(a, "/in/P17_left.pcd", nlohmann::json{{"part_id", "SN-9"}}), "SN-9");
  EXPECT_THROW(partIdOf(a, "/in/other.pcd", nullptr), wb::InputError);

  // The id changes with the recipe's bytes, the station and the scan; not with the job's other keys.
  const std::string id = inspectionId(a, "abc");
  EXPECT_EQ(id, inspectionId(loadJob(dir / "job.json"), "abc"));
  EXPECT_NE(id, inspectionId(a, "abd"));
  dir.write("recipe.json", R"({"version": 1, "stages": [ ]})");
  EXPECT_NE(id, inspectionId(loadJob(dir / "job.json"), "abc"));
}

TEST(Job, ErrorsNameTheFileAndTheKey) {
  TempDir dir;
  auto message = [&](const std::string& text) -> std::string {
    dir.write("bad.json", text);
    try {
      loadJob(dir / "bad.json");
    } catch (const wb::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string base = R"("command": "tjoint", "part_type": "p", "station": "s")";
  EXPECT_NE(message("{" + base + R"(, "databse": "x"})").find("unknown key \"databse\""), std::string::npos);
  EXPECT_NE(message(R"({"part_type": "p", "station": "s"})").find("missing \"command\""), std::string::npos);
  EXPECT_NE(message(R"({"command": "handeye", "part_type": "p", "station": "s"})").find("\"command\""),
            std::string::npos);
  EXPECT_NE(message("{" + base + R"(, "options": {"recipe": "none.json"}})").find("\"options.recipe\": no file"),
            std::string::npos);
  EXPECT_NE(message("{" + base + R"(, "options": {"json": "x.json"}})").find("\"options.json\""), std::string::npos);
  EXPECT_NE(message("{" + base + R"(, "reports": {"formats": ["pdf"]}})").find("\"reports.formats\""),
            std::string::npos);
  EXPECT_NE(message("{" + base + R"(, "settle_s": -1})").find("\"settle_s\""), std::string::npos);
  EXPECT_NE(message("{" + base + R"(, "part_id_pattern": "(("})").find("\"part_id_pattern\""), std::string::npos);
  EXPECT_EQ(message("{" + base).rfind(dir / "bad.json", 0), 0u);  // a JSON syntax error names the file
}

TEST(ScanFolder, AHalfCopiedScanIsNotCompleteUntilItStopsChanging) {
  TempDir dir;
  ScanFolder folder(dir / "", {".pcd"}, 2.0);
  const auto t0 = ScanFolder::Clock::now();
  using std::chrono::milliseconds;
  dir.write("a.pcd", "# half");
  dir.write(".b.pcd", "hidden: a copier's temporary");
  dir.write("c.tmp", "not a scan");
  EXPECT_TRUE(folder.completeScans(t0).empty());
  EXPECT_EQ(folder.pending(), 1u);
  EXPECT_TRUE(folder.completeScans(t0 + milliseconds(1500)).empty());
  std::ofstream(dir / "a.pcd", std::ios::app) << " and the rest";  // still growing: the settle time starts again
  EXPECT_TRUE(folder.completeScans(t0 + milliseconds(2500)).empty());
  EXPECT_TRUE(folder.completeScans(t0 + milliseconds(4000)).empty());
  EXPECT_EQ(folder.completeScans(t0 + milliseconds(4600)), std::vector<std::string>{dir / "a.pcd"});
  // A sidecar makes a scan complete at once.
  dir.write("d.pcd", "x");
  dir.write("d.done", "");
  const auto c = folder.completeScans(t0 + milliseconds(4700));
  EXPECT_EQ(c, (std::vector<std::string>{dir / "a.pcd", dir / "d.pcd"}));
}

TEST(ScanFolder, MovesTheScanWithItsSidecarsAndTheReason) {
  TempDir dir;
  fs::create_directories(dir / "in");
  dir.write("in/P1.pcd", "scan");
  dir.write("in/P1.json", R"({"part_id": "SN-1"})");
  EXPECT_EQ(sidecarJson(dir / "in/P1.pcd")["part_id"], "SN-1");
  EXPECT_EQ(moveScan(dir / "in/P1.pcd", dir / "in/failed", "P1.pcd: bad"), dir / "in/failed/P1.pcd");
  EXPECT_TRUE(fs::exists(dir / "in/failed/P1.json"));
  EXPECT_FALSE(fs::exists(dir / "in/P1.json"));
  std::ifstream reason(dir / "in/failed/P1.reason.txt");
  std::string line;
  std::getline(reason, line);
  EXPECT_EQ(line, "P1.pcd: bad");
  dir.write("in/P1.pcd", "again");  // the same name once more: kept beside the first
  EXPECT_EQ(moveScan(dir / "in/P1.pcd", dir / "in/failed"), dir / "in/failed/P1-1.pcd");
}

InspectionRecord sampleRecord(int i, const std::string& station = "cell-1") {
  InspectionRecord r;
  r.id = sha256Hex("inspection " + std::to_string(i));
  r.part_type = "bracket";
  r.part_id = "P" + std::to_string(i);
  char t[64];
  std::snprintf(t, sizeof t, "2026-12-25T10:%02d:%02d.%03dZ", i / 60 % 60, i % 60, i % 1000);
  r.inspected_at = t;
  r.station = station;
  r.job = "job.json";
  r.command = "tjoint";
  r.recipe_hash = sha256Hex("recipe");
  r.software_version = "weldbench 0.1.0";
  r.scan_path = "/in/done/P" + std::to_string(i) + ".pcd";
  r.scan_sha256 = sha256Hex("scan " + std::to_string(i));
  r.scan_bytes = 1000 + i;
  r.report_path = "/reports/P" + std::to_string(i) + ".html";
  // Values that a round trip through text would change if it were not exact.
  nlohmann::json j = {{"throat_mm", 4.0 + i * 0.1 + 1e-13},
                      {"leg_height_mm", 1.0 / 3.0},
                      {"iso5817",
                       {{"standard", "ISO 5817:2014"},
                        {"level", "C"},
                        {"verdict", i % 3 ? "pass" : "fail"},
                        {"levels", {{"C", {{"reasons", {"a \"quoted\" reason, with a comma", "back\\slash"}}}}}}}},
                      {"crossings", {{{"gap_mm", 0.5}}, {{"gap_mm", 2.5e-300}}}},
                      {"slices", {{{"throat_mm", 4.1}, {"root", {1, 2, 3}}}, {{"s_mm", 1}}}}};
  addCommandResult(r, j);
  return r;
}

// The order a store reads rows back in: by quantity, then weld (bytewise).
InspectionRecord sorted(InspectionRecord r) {
  std::sort(r.measurements.begin(), r.measurements.end(), [](const Measurement& a, const Measurement& b) {
    return std::tie(a.quantity, a.weld) < std::tie(b.quantity, b.weld);
  });
  std::sort(r.slices.begin(), r.slices.end(), [](const SliceSeries& a, const SliceSeries& b) {
    return std::tie(a.quantity, a.weld) < std::tie(b.quantity, b.weld);
  });
  return r;
}

enum class Backend { Sqlite, Postgres };

class StoreTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    target_ = GetParam() == Backend::Sqlite ? dir_ / "results.sqlite" : freshPgDatabase();
    store_ = openResultsStore(target_, dir_ / "spool.sqlite");
  }
  TempDir dir_;
  std::string target_;
  std::unique_ptr<ResultsStore> store_;
};

TEST_P(StoreTest, RecordsReadBackAsWritten) {
  EXPECT_EQ(store_->schemaVersion(), kSchemaVersion);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(store_->record(sampleRecord(i)), RecordOutcome::Recorded);
  for (int i = 0; i < 5; ++i) {
    const auto back = store_->inspection(sampleRecord(i).id);
    ASSERT_TRUE(back);
    EXPECT_TRUE(*back == sorted(sampleRecord(i))) << i;
  }
  EXPECT_FALSE(store_->inspection(sha256Hex("nothing")));
  EXPECT_EQ(store_->recordedVerdict(sampleRecord(0).id), std::optional<std::string>("fail"));
  EXPECT_EQ(store_->recordedVerdict(sampleRecord(1).id), std::optional<std::string>("pass"));
  EXPECT_FALSE(store_->recordedVerdict(sha256Hex("nothing")));
  // Recorded once: the same id again writes nothing, even with other contents.
  InspectionRecord again = sampleRecord(2);
  again.part_id = "changed";
  EXPECT_EQ(store_->record(again), RecordOutcome::AlreadyRecorded);
  EXPECT_EQ(store_->inspection(again.id)->part_id, "P2");
  EXPECT_EQ(store_->inspectionIds().size(), 5u);
  // Reopened: the schema is not applied twice.
  store_.reset();
  store_ = openResultsStore(target_, dir_ / "spool.sqlite");
  EXPECT_EQ(store_->inspectionIds().size(), 5u);
  EXPECT_EQ(store_->schemaVersion(), kSchemaVersion);
}

TEST_P(StoreTest, SeriesOfOneQuantityInTimeOrderWithFilters) {
  for (int i : {3, 1, 4, 0, 2}) store_->record(sampleRecord(i, i % 2 ? "cell-2" : "cell-1"));
  SeriesQuery q;
  q.part_type = "bracket";
  q.quantity = "throat_mm";
  const auto all = store_->series(q);
  ASSERT_EQ(all.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(all[i].part_id, "P" + std::to_string(i));  // by inspection time, not by the order recorded
    EXPECT_EQ(all[i].value, 4.0 + i * 0.1 + 1e-13);
    EXPECT_EQ(all[i].inspection_id, sampleRecord(i).id);
    EXPECT_EQ(all[i].inspected_at, sampleRecord(i).inspected_at);
    EXPECT_EQ(all[i].slice, -1);
  }
  q.station = "cell-2";
  ASSERT_EQ(store_->series(q).size(), 2u);
  EXPECT_EQ(store_->series(q)[1].part_id, "P3");
  q.station.reset();
  q.verdict = "fail";  // i % 3 == 0: P0 and P3
  ASSERT_EQ(store_->series(q).size(), 2u);
  q.verdict.reset();
  q.from = sampleRecord(1).inspected_at;
  q.to = sampleRecord(3).inspected_at;
  const auto window = store_->series(q);
  ASSERT_EQ(window.size(), 2u);  // from inclusive, to exclusive
  EXPECT_EQ(window[0].part_id, "P1");
  EXPECT_EQ(window[1].part_id, "P2");
  q = SeriesQuery{};
  q.part_type = "bracket";
  q.quantity = "crossings[].gap_mm";
  q.weld = "1";
  const auto weld = store_->series(q);
  ASSERT_EQ(weld.size(), 5u);
  EXPECT_EQ(weld[0].value, 2.5e-300);
  q.weld.reset();
  q.quantity = "slices[].throat_mm";  // one point a slice that reported it
  const auto slices = store_->series(q);
  ASSERT_EQ(slices.size(), 5u);
  EXPECT_EQ(slices[0].slice, 0);
  EXPECT_EQ(slices[0].value, 4.1);
  q.part_type = "other";
  EXPECT_TRUE(store_->series(q).empty());
}

TEST_P(StoreTest, QuantitiesOfThePartTypesLatestInspection) {
  store_->record(sampleRecord(1));
  InspectionRecord later = sampleRecord(2);
  later.measurements.push_back({"extra_mm", "", 1.0});
  store_->record(later);
  const auto q = store_->quantities("bracket");
  // By hand from sampleRecord's JSON: throat, leg height and two gaps (one quantity) outside the slices, 5 slice
  // series (s_mm, throat_mm, root[0..2]), and the later one's extra_mm.
  const std::vector<std::string> expected = {"crossings[].gap_mm", "extra_mm",         "leg_height_mm",
                                             "throat_mm",          "slices[].root[0]", "slices[].root[1]",
                                             "slices[].root[2]",   "slices[].s_mm",    "slices[].throat_mm"};
  EXPECT_EQ(q, expected);
  EXPECT_TRUE(store_->quantities("other").empty());
}

INSTANTIATE_TEST_SUITE_P(Backends, StoreTest, ::testing::Values(Backend::Sqlite, Backend::Postgres),
                         [](const auto& info) { return info.param == Backend::Sqlite ? "Sqlite" : "Postgres"; });

TEST(ResultsStores, SqliteAndPostgresReadBackTheSameRecords) {
  TempDir dir;
  auto sqlite = openResultsStore(dir / "a.sqlite");
  auto pg = openResultsStore(freshPgDatabase(), dir / "spool.sqlite");
  for (int i = 0; i < 20; ++i) {
    sqlite->record(sampleRecord(i));
    pg->record(sampleRecord(i));
  }
  ASSERT_EQ(sqlite->inspectionIds(), pg->inspectionIds());
  for (const auto& id : sqlite->inspectionIds()) EXPECT_TRUE(*sqlite->inspection(id) == *pg->inspection(id)) << id;
  SeriesQuery q;
  q.part_type = "bracket";
  q.quantity = "slices[].root[1]";
  EXPECT_EQ(sqlite->series(q).size(), 20u);
  EXPECT_TRUE(sqlite->series(q) == pg->series(q));
}

TEST(ResultsStores, ANewerSchemaIsRefusedNamingTheFile) {
  TempDir dir;
  { SqliteStore s(dir / "r.sqlite"); }
  {
    // A database written by a later WeldBench.
    SqliteStore s(dir / "r.sqlite");
    s.record(sampleRecord(1));
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "r.sqlite").c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, "INSERT INTO schema_version VALUES (99, 'x')", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  try {
    SqliteStore s(dir / "r.sqlite");
    FAIL() << "opened";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "r.sqlite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
  }
}

TEST(PostgresStore, AServerStoppedMidBatchLosesNothingAndDuplicatesNothing) {
  TempDir dir;
  const std::string url = freshPgDatabase();
  auto store = openResultsStore(url, dir / "spool.sqlite");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(store->record(sampleRecord(i)), RecordOutcome::Recorded);
  server().stop();  // the connection open in `store` is cut
  for (int i = 3; i < 6; ++i) EXPECT_EQ(store->record(sampleRecord(i)), RecordOutcome::Spooled);
  EXPECT_EQ(store->recordedVerdict(sampleRecord(4).id), std::optional<std::string>("pass"));  // from the spool
  EXPECT_EQ(store->record(sampleRecord(4)), RecordOutcome::AlreadyRecorded);
  EXPECT_NE(store->problem(), "");
  EXPECT_EQ(store->flushSpool(), 3u);  // still away
  server().start();
  for (int i = 6; i < 9; ++i) EXPECT_EQ(store->record(sampleRecord(i)), RecordOutcome::Recorded);
  EXPECT_EQ(store->flushSpool(), 0u);
  EXPECT_EQ(store->problem(), "");
  // What the server holds, counted by the server itself.
  EXPECT_EQ(server().psql("SELECT count(*), count(DISTINCT id) FROM inspections", url), "9|9");
  EXPECT_EQ(server().psql("SELECT count(*) FROM measurements", url),
            std::to_string(9 * sampleRecord(0).measurements.size()));
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(*store->inspection(sampleRecord(i).id) == sorted(sampleRecord(i))) << i;
  SqliteStore spool(dir / "spool.sqlite");
  EXPECT_EQ(spool.inspectionCount(), 0u);
}

TEST(PostgresStore, ASpoolSentTwiceIsKeptOnce) {
  // A station killed after the server committed a spooled record but before the spool forgot it.
  TempDir dir;
  const std::string url = freshPgDatabase();
  {
    SqliteStore spool(dir / "spool.sqlite");
    for (int i = 0; i < 4; ++i) spool.record(sampleRecord(i));
  }
  {
    auto store = openResultsStore(url, dir / "other-spool.sqlite");
    store->record(sampleRecord(0));
    store->record(sampleRecord(1));
  }
  auto store = openResultsStore(url, dir / "spool.sqlite");  // sends the spool on opening
  EXPECT_EQ(store->flushSpool(), 0u);
  EXPECT_EQ(server().psql("SELECT count(*), count(DISTINCT id) FROM inspections", url), "4|4");
}

TEST(PostgresStore, UnreachableAtStartSpoolsAndSendsLater) {
  TempDir dir;
  const std::string url = freshPgDatabase();
  server().stop();
  {
    auto store = openResultsStore(url, dir / "spool.sqlite");
    EXPECT_EQ(store->record(sampleRecord(1)), RecordOutcome::Spooled);
    EXPECT_EQ(store->record(sampleRecord(2)), RecordOutcome::Spooled);
  }
  server().start();
  auto store = openResultsStore(url, dir / "spool.sqlite");
  EXPECT_EQ(store->flushSpool(), 0u);
  EXPECT_EQ(store->inspectionIds().size(), 2u);
  EXPECT_TRUE(*store->inspection(sampleRecord(2).id) == sorted(sampleRecord(2)));
}

}  // namespace
