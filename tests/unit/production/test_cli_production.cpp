// weldbench-cli run-job and watch end to end (issue 22), the real binary as a
// station runs it: what the command reports is what is recorded; a half-copied
// scan is not read; a watch killed (SIGKILL) in the middle of a batch and
// restarted loses and duplicates nothing; SIGTERM stops it cleanly; on
// PostgreSQL (a server started here) a server stopped mid-batch loses nothing,
// and two watches on one server at once record each inspection once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "production/sha256.h"
#include "production/sqlite_store.h"
#include "tests/cli/cli_runner.h"
#include "tests/unit/production/pg_server.h"

namespace {

namespace fs = std::filesystem;
using namespace wb::production;
using namespace std::chrono_literals;

class ProductionCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wb_cli_prod_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "in");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  wb::test::CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir_, args); }

  // A small text cloud, different for each seed.
  static std::string cloudText(int seed, int points = 300) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 50);
    std::string s;
    char line[96];
    for (int i = 0; i < points; ++i) {
      std::snprintf(line, sizeof line, "%.3f %.3f %.3f\n", u(rng), u(rng), u(rng) / 10);
      s += line;
    }
    return s;
  }

  // Starts weldbench-cli with `args` in the background, stdout to `out`.
  pid_t spawn(const std::vector<std::string>& args, const std::string& out) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::FILE* f = std::freopen(out.c_str(), "w", stdout);
      (void)f;
      std::freopen((out + ".err").c_str(), "w", stderr);
      std::vector<char*> argv = {const_cast<char*>(WB_CLI)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(WB_CLI, argv.data());
      ::_exit(127);
    }
    return pid;
  }
  // The exit code, or -signal.
  static int wait(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  std::vector<std::string> scansIn(const std::string& folder) const {
    std::vector<std::string> out;
    if (!fs::exists(dir_ / folder)) return out;
    for (const auto& e : fs::directory_iterator(dir_ / folder))
      if (e.path().extension() == ".xyz" || e.path().extension() == ".pcd") out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  template <class Pred>
  static bool waitFor(Pred pred, std::chrono::seconds limit = 120s) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (!pred()) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(50ms);
    }
    return true;
  }

  fs::path dir_;
};

TEST_F(ProductionCli, RunJobRecordsWhatTheCommandReports) {
  for (int seed : {1, 2})
    ASSERT_EQ(cli("simulate tjoint --seed " + std::to_string(seed) + " -o " +
                  p("in/P" + std::to_string(seed) + ".pcd") + " --truth " + p("truth.json") + " --json /dev/null")
                  .code,
              0);
  write("job.json", R"({"version": 1, "command": "tjoint", "options": {"level": "B"}, "part_type": "bracket",
                        "station": "cell-3"})");
  const auto r = cli("run-job " + p("job.json") + " " + p("in/P1.pcd") + " " + p("in/P2.pcd") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["recorded"], 2);
  ASSERT_EQ(summary["scans"].size(), 2u);
  SqliteStore store(p("results.sqlite"));
  ASSERT_EQ(store.inspectionCount(), 2u);
  for (const auto& s : summary["scans"]) {
    const auto rec = store.inspection(s["id"]);
    ASSERT_TRUE(rec);
    // The report the command wrote, read independently of the record.
    const std::string report_json = p("reports/" + fs::path(s["scan"].get<std::string>()).stem().string() + "-" +
                                      s["id"].get<std::string>().substr(0, 12) + ".json");
    ASSERT_TRUE(fs::exists(report_json)) << report_json;
    const auto reported = nlohmann::json::parse(wb::test::slurp(report_json));
    EXPECT_EQ(rec->verdict, reported["iso5817"]["verdict"]);
    EXPECT_EQ(rec->part_id, fs::path(s["scan"].get<std::string>()).stem().string());
    EXPECT_EQ(rec->scan_sha256, sha256File(s["scan"]));
    EXPECT_EQ(rec->station, "cell-3");
    EXPECT_EQ(rec->command, "tjoint");
    EXPECT_TRUE(fs::exists(rec->report_path)) << rec->report_path;  // the HTML report
    std::map<std::string, double> m;
    for (const auto& x : rec->measurements) m[x.quantity] = x.value;
    EXPECT_EQ(m.at("throat_mm"), reported["throat_mm"].get<double>());
    EXPECT_EQ(m.at("leg_height_mm"), reported["leg_height_mm"].get<double>());
    EXPECT_EQ(m.at("iso5817.checks[0].levels.B.worst"),
              reported["iso5817"]["checks"][0]["levels"]["B"]["worst"].get<double>());
    bool found = false;
    for (const auto& x : rec->slices)
      if (x.quantity == "slices[].throat_mm") {
        found = true;
        ASSERT_EQ(x.values.size(), reported["slices"].size());
        for (std::size_t i = 0; i < x.values.size(); ++i)
          if (reported["slices"][i]["throat_mm"].is_number()) {
            EXPECT_EQ(x.values[i], reported["slices"][i]["throat_mm"].get<double>()) << i;
          }
      }
    EXPECT_TRUE(found);
    bool iso = false;
    for (const auto& v : rec->verdicts)
      if (v.source == "iso5817") {
        iso = true;
        EXPECT_EQ(v.level, "B");
        EXPECT_EQ(v.reasons, reported["iso5817"]["levels"]["B"]["reasons"].get<std::vector<std::string>>());
      }
    EXPECT_TRUE(iso);
  }
  // Again: nothing inspected twice.
  const auto again = cli("run-job " + p("job.json") + " " + p("in/P1.pcd") + " --json -");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["already_recorded"], 1);
  EXPECT_EQ(store.inspectionCount(), 2u);
}

TEST_F(ProductionCli, AMeshJobRecordsEachCrossingAsAWeldAndWritesThePlan) {
  ASSERT_EQ(
      cli("simulate mesh --seed 1 -o " + p("in/M1.pcd") + " --truth " + p("truth.json") + " --json /dev/null").code, 0);
  write("job.json", R"({"command": "mesh", "part_type": "mesh", "station": "s",
                        "reports": {"folder": "out", "formats": ["json", "plan"]}})");
  const auto r = cli("run-job " + p("job.json") + " " + p("in/M1.pcd") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto scan = nlohmann::json::parse(r.out)["scans"][0];
  const std::string base = p("out/M1-" + scan["id"].get<std::string>().substr(0, 12));
  ASSERT_TRUE(fs::exists(base + ".plan.json"));
  const auto reported = nlohmann::json::parse(wb::test::slurp(base + ".json"));
  ASSERT_FALSE(reported["crossings"].empty());
  SqliteStore store(p("results.sqlite"));
  const auto rec = store.inspection(scan["id"]);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->verdict, "measured");  // mesh grades nothing
  std::map<std::string, double> gaps;
  for (const auto& m : rec->measurements)
    if (m.quantity == "crossings[].gap_mm") gaps[m.weld] = m.value;
  ASSERT_EQ(gaps.size(), reported["crossings"].size());
  for (std::size_t i = 0; i < gaps.size(); ++i)
    EXPECT_EQ(gaps.at(std::to_string(i)), reported["crossings"][i]["gap_mm"].get<double>()) << i;
  SeriesQuery q;
  q.part_type = "mesh";
  q.quantity = "crossings[].gap_mm";
  q.weld = "1";
  const auto series = store.series(q);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].value, reported["crossings"][1]["gap_mm"].get<double>());
}

TEST_F(ProductionCli, ARecipeThatDoesNotParseIsTheJobsProblemOneThatLeavesNoPointsTheScans) {
  ASSERT_EQ(
      cli("simulate tjoint --seed 1 -o " + p("in/P1.pcd") + " --truth " + p("truth.json") + " --json /dev/null").code,
      0);
  write("bad_recipe.json", R"({"version": 1, "stages": [{"type": "no_such_stage"}]})");
  write("job.json", R"({"command": "tjoint", "options": {"recipe": "bad_recipe.json"}, "part_type": "p",
                        "station": "s"})");
  auto r = cli("run-job " + p("job.json") + " " + p("in/P1.pcd"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("weldbench-cli run-job: " + p("job.json") + ": options: " + p("bad_recipe.json"), 0), 0u)
      << r.err;
  EXPECT_EQ(SqliteStore(p("results.sqlite")).inspectionCount(), 0u);
  // Nothing of this scan lies between z = 1000 and 2000 mm: the scan fails, the watch goes on.
  write("empty_recipe.json",
        R"({"version": 1, "stages": [{"type": "pass_through", "field": "z", "min": 1000, "max": 2000}]})");
  write("job.json", R"({"command": "tjoint", "options": {"recipe": "empty_recipe.json"}, "part_type": "p",
                        "station": "s"})");
  r = cli("watch " + p("job.json") + " --folder " + p("in") + " --once --settle-s 0 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(scansIn("in/failed"), std::vector<std::string>{"P1.pcd"});
  const std::string reason = wb::test::slurp(p("in/failed/P1.reason.txt"));
  EXPECT_NE(reason.find("left no points"), std::string::npos) << reason;
  SqliteStore store(p("results.sqlite"));
  ASSERT_EQ(store.inspectionCount(), 1u);
  EXPECT_EQ(store.inspection(store.inspectionIds()[0])->verdict, "error");
}

TEST_F(ProductionCli, RunJobBadInput) {
  write("in/a.xyz", cloudText(1));
  write("bad.json", R"({"command": "info", "part_type": "p", "station": "s", "reprots": "r"})");
  auto r = cli("run-job " + p("bad.json") + " " + p("in/a.xyz"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(p("bad.json") + ": unknown key \"reprots\""), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(p("results.sqlite")));
  // An option the command does not know: the job's problem, named by the job, nothing recorded.
  write("opt.json", R"({"command": "info", "part_type": "p", "station": "s", "options": {"leaf-mm": 2}})");
  r = cli("run-job " + p("opt.json") + " " + p("in/a.xyz"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.find("weldbench-cli run-job: " + p("opt.json") + ": options: info: unknown option --leaf-mm"), 0u)
      << r.err;
  EXPECT_EQ(SqliteStore(p("results.sqlite")).inspectionCount(), 0u);
  // A scan the command refuses: recorded as an error with its reason, exit 2, the other scans inspected.
  write("in/broken.xyz", "not a cloud\n");
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s"})");
  r = cli("run-job " + p("job.json") + " " + p("in/broken.xyz") + " " + p("in/a.xyz") + " --json " + p("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(p("in/broken.xyz")), std::string::npos) << r.err;
  const auto summary = nlohmann::json::parse(wb::test::slurp(p("out.json")));
  EXPECT_EQ(summary["failed"], 1);
  EXPECT_EQ(summary["recorded"], 2);
  SqliteStore store(p("results.sqlite"));
  const auto rec = store.inspection(summary["scans"][0]["id"]);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->verdict, "error");
  ASSERT_EQ(rec->verdicts.size(), 1u);
  EXPECT_EQ(rec->verdicts[0].reasons.at(0).rfind(p("in/broken.xyz"), 0), 0u);
  EXPECT_EQ(store.inspection(summary["scans"][1]["id"])->verdict, "measured");
}

TEST_F(ProductionCli, WatchDoesNotReadAHalfCopiedScan) {
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s", "reports": false})");
  const std::string full = cloudText(7, 3000);
  { std::ofstream(dir_ / "in/P7.xyz") << full.substr(0, full.size() / 3); }
  const pid_t pid = spawn({"watch", p("job.json"), "--folder", p("in"), "--settle-s", "3", "--poll-s", "0.05",
                           "--max-files", "1", "--json", p("watch.json")},
                          p("watch.out"));
  // The copier stalls several times, each time for well under the settle time (3 s).
  for (int piece = 1; piece < 5; ++piece) {
    std::this_thread::sleep_for(600ms);
    std::ofstream(dir_ / "in/P7.xyz", std::ios::app) << full.substr(full.size() / 3 + (piece - 1) * (full.size() / 6),
                                                                    piece == 4 ? std::string::npos : full.size() / 6);
    EXPECT_TRUE(scansIn("in/done").empty() && scansIn("in/failed").empty()) << "read at piece " << piece;
  }
  ASSERT_EQ(wait(pid), 0) << wb::test::slurp(p("watch.out.err"));
  ASSERT_EQ(scansIn("in/done"), std::vector<std::string>{"P7.xyz"});
  EXPECT_EQ(wb::test::slurp(p("in/done/P7.xyz")), full);
  SqliteStore store(p("results.sqlite"));
  ASSERT_EQ(store.inspectionCount(), 1u);
  const auto rec = store.inspection(store.inspectionIds()[0]);
  EXPECT_EQ(rec->scan_sha256, sha256Hex(full));  // the whole scan, not a part of it
  EXPECT_EQ(rec->verdict, "measured");
  std::map<std::string, double> m;
  for (const auto& x : rec->measurements) m[x.quantity] = x.value;
  EXPECT_EQ(m.at("points"), 3000);
}

TEST_F(ProductionCli, WatchTakesThePartIdFromTheSidecarAndMovesFailures) {
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s", "part_id_pattern": "^(\\w+?)_"})");
  write("in/A1_top.xyz", cloudText(1));
  write("in/A2_top.xyz", cloudText(2));
  write("in/A2_top.json", R"({"part_id": "SN-0002"})");
  write("in/bad_top.xyz", "1 2\n");
  const auto r = cli("watch " + p("job.json") + " --folder " + p("in") + " --once --settle-s 0.2 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(scansIn("in"), std::vector<std::string>{});
  EXPECT_EQ(scansIn("in/done"), (std::vector<std::string>{"A1_top.xyz", "A2_top.xyz"}));
  EXPECT_TRUE(fs::exists(p("in/done/A2_top.json")));
  EXPECT_EQ(scansIn("in/failed"), std::vector<std::string>{"bad_top.xyz"});
  EXPECT_NE(wb::test::slurp(p("in/failed/bad_top.reason.txt")).find("bad_top.xyz"), std::string::npos);
  std::set<std::string> parts;
  SqliteStore store(p("results.sqlite"));
  for (const auto& id : store.inspectionIds()) parts.insert(store.inspection(id)->part_id);
  EXPECT_EQ(parts, (std::set<std::string>{"A1", "SN-0002", "bad"}));
}

TEST_F(ProductionCli, AScanAlreadyRecordedIsOnlyMoved) {
  // What a watch killed between the record and the move leaves: the record, and the scan still in IN/.
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s"})");
  write("in/P1.xyz", cloudText(1));
  ASSERT_EQ(cli("run-job " + p("job.json") + " " + p("in/P1.xyz")).code, 0);
  const auto reports = std::distance(fs::directory_iterator(p("reports")), fs::directory_iterator());
  fs::remove_all(p("reports"));
  const auto r = cli("watch " + p("job.json") + " --folder " + p("in") + " --once --settle-s 0 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["already_recorded"], 1);
  EXPECT_EQ(j["recorded"], 0);
  EXPECT_EQ(reports, 1);
  EXPECT_TRUE(fs::is_empty(p("reports")));  // not inspected again: no report written
  EXPECT_EQ(scansIn("in/done"), std::vector<std::string>{"P1.xyz"});
  EXPECT_EQ(SqliteStore(p("results.sqlite")).inspectionCount(), 1u);
}

TEST_F(ProductionCli, AWatchKilledMidBatchAndRestartedLosesAndDuplicatesNothing) {
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s"})");
  const int n = 30;
  std::set<std::string> checksums;
  for (int i = 0; i < n; ++i) {
    const std::string text = cloudText(100 + i, 20000);
    write("in/S" + std::to_string(100 + i) + ".xyz", text);
    checksums.insert(sha256Hex(text));
  }
  std::mt19937 rng(5);
  int kills = 0, mid_batch = 0;
  for (int round = 0; round < 60 && !scansIn("in").empty(); ++round) {
    const std::size_t before = scansIn("in/done").size();
    const pid_t pid = spawn(
        {"watch", p("job.json"), "--folder", p("in"), "--settle-s", "0", "--poll-s", "0.05", "--max-attempts", "1000"},
        p("watch.out"));
    // Killed at a random moment once it has moved a scan (however slowly it started): inside the next
    // inspection, its record, its move.
    EXPECT_TRUE(waitFor([&] { return scansIn("in/done").size() > before || scansIn("in").empty(); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 60)(rng)));
    ::kill(pid, SIGKILL);
    EXPECT_EQ(wait(pid), -SIGKILL);
    ++kills;
    mid_batch += scansIn("in/done").size() > before && !scansIn("in").empty();
  }
  ASSERT_GE(mid_batch, 3) << "fewer than 3 of " << kills << " kills fell in the middle of the batch";
  const auto r = cli("watch " + p("job.json") + " --folder " + p("in") + " --once --settle-s 0 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(scansIn("in").empty());
  EXPECT_TRUE(scansIn("in/failed").empty());
  const auto done = scansIn("in/done");
  EXPECT_EQ(done.size(), std::size_t(n));  // each once: no "S100-1.xyz"
  SqliteStore store(p("results.sqlite"));
  EXPECT_EQ(store.inspectionCount(), std::size_t(n));
  std::set<std::string> recorded;
  for (const auto& id : store.inspectionIds()) recorded.insert(store.inspection(id)->scan_sha256);
  EXPECT_EQ(recorded, checksums);
  for (const auto& name : done) EXPECT_TRUE(checksums.count(sha256File(p("in/done/" + name)))) << name;
}

TEST_F(ProductionCli, AScanWhoseInspectionNeverFinishesIsSetAsideUnrecorded) {
  // What three watches that died inside P1's inspection (a crash in the command) leave: the attempt count.
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s"})");
  write("in/P1.xyz", cloudText(1));
  write("in/.P1.xyz.attempts", "3\n");
  write("in/P2.xyz", cloudText(2));
  write("in/.P2.xyz.attempts", "2\n");  // under the limit: inspected
  const auto r = cli("watch " + p("job.json") + " --folder " + p("in") + " --once --settle-s 0 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(scansIn("in/failed"), std::vector<std::string>{"P1.xyz"});
  EXPECT_NE(wb::test::slurp(p("in/failed/P1.reason.txt")).find("3 earlier attempts did not finish"), std::string::npos);
  EXPECT_EQ(scansIn("in/done"), std::vector<std::string>{"P2.xyz"});
  EXPECT_FALSE(fs::exists(p("in/.P1.xyz.attempts")));
  EXPECT_FALSE(fs::exists(p("in/.P2.xyz.attempts")));
  SqliteStore store(p("results.sqlite"));
  ASSERT_EQ(store.inspectionCount(), 1u);  // P2 only: P1 was not inspected, so it has no record
  EXPECT_EQ(store.inspection(store.inspectionIds()[0])->scan_sha256, sha256Hex(cloudText(2)));
}

TEST_F(ProductionCli, WatchStopsCleanlyOnSigterm) {
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s"})");
  write("in/P1.xyz", cloudText(1));
  const pid_t pid =
      spawn({"watch", p("job.json"), "--folder", p("in"), "--settle-s", "0", "--json", p("w.json")}, p("watch.out"));
  ASSERT_TRUE(waitFor([&] { return !scansIn("in/done").empty(); }));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait(pid), 0);
  const auto j = nlohmann::json::parse(wb::test::slurp(p("w.json")));
  EXPECT_EQ(j["processed"], 1);
  EXPECT_EQ(j["recorded"], 1);
}

TEST_F(ProductionCli, WatchOnPostgresLosesNothingWhenTheServerStopsMidBatch) {
  wb::test::PgServer server;
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s", "database": ")" + server.url() + "\"}");
  const pid_t pid = spawn({"watch", p("job.json"), "--folder", p("in"), "--settle-s", "0", "--poll-s", "0.05",
                           "--max-files", "9", "--json", p("w.json")},
                          p("watch.out"));
  std::set<std::string> checksums;
  auto drop = [&](int from) {
    for (int i = from; i < from + 3; ++i) {
      const std::string text = cloudText(i);
      checksums.insert(sha256Hex(text));
      write("in/.tmp", text);
      fs::rename(p("in/.tmp"), p("in/S" + std::to_string(i) + ".xyz"));  // as a copier that renames when done
    }
    EXPECT_TRUE(waitFor([&] { return scansIn("in/done").size() == std::size_t(from + 3); }))
        << wb::test::slurp(p("watch.out.err"));
  };
  drop(0);
  EXPECT_EQ(server.psql("SELECT count(*) FROM inspections"), "3");
  server.stop();
  drop(3);  // recorded in the spool
  EXPECT_EQ(SqliteStore(p("job.spool.sqlite")).inspectionCount(), 3u);
  server.start();
  drop(6);
  ASSERT_EQ(wait(pid), 0) << wb::test::slurp(p("watch.out.err"));
  const auto j = nlohmann::json::parse(wb::test::slurp(p("w.json")));
  EXPECT_EQ(j["spooled"], 3);
  EXPECT_EQ(j["spool_pending"], 0);
  EXPECT_EQ(server.psql("SELECT count(*), count(DISTINCT id), count(DISTINCT scan_sha256) FROM inspections"), "9|9|9");
  std::set<std::string> recorded;
  std::stringstream rows(server.psql("SELECT scan_sha256 FROM inspections"));
  for (std::string line; std::getline(rows, line);) recorded.insert(line);
  EXPECT_EQ(recorded, checksums);
  EXPECT_EQ(SqliteStore(p("job.spool.sqlite")).inspectionCount(), 0u);
}

TEST_F(ProductionCli, TwoWatchesOnOnePostgresRecordEachInspectionOnce) {
  wb::test::PgServer server;
  // Two folders of one station given the same scans (a scan delivered twice): one record each.
  write("job.json", R"({"command": "info", "part_type": "p", "station": "s", "database": ")" + server.url() + "\"}");
  fs::create_directories(dir_ / "in2");
  const int n = 20;
  for (int i = 0; i < n; ++i) {
    write("in/S" + std::to_string(i) + ".xyz", cloudText(i, 1000));
    write("in2/S" + std::to_string(i) + ".xyz", cloudText(i, 1000));
  }
  const pid_t a = spawn(
      {"watch", p("job.json"), "--folder", p("in"), "--once", "--settle-s", "0", "--json", p("a.json")}, p("a.out"));
  const pid_t b = spawn(
      {"watch", p("job.json"), "--folder", p("in2"), "--once", "--settle-s", "0", "--json", p("b.json")}, p("b.out"));
  EXPECT_EQ(wait(a), 0) << wb::test::slurp(p("a.out.err"));
  EXPECT_EQ(wait(b), 0) << wb::test::slurp(p("b.out.err"));
  EXPECT_EQ(scansIn("in/done").size(), std::size_t(n));
  EXPECT_EQ(scansIn("in2/done").size(), std::size_t(n));
  const auto ja = nlohmann::json::parse(wb::test::slurp(p("a.json")));
  const auto jb = nlohmann::json::parse(wb::test::slurp(p("b.json")));
  EXPECT_EQ(ja["recorded"].get<int>() + jb["recorded"].get<int>(), n);
  EXPECT_EQ(ja["already_recorded"].get<int>() + jb["already_recorded"].get<int>(), n);
  EXPECT_EQ(server.psql("SELECT count(*), count(DISTINCT id) FROM inspections"),
            std::to_string(n) + "|" + std::to_string(n));
  EXPECT_EQ(server.psql("SELECT count(DISTINCT inspection) FROM measurements"), std::to_string(n));
}

}  // namespace
