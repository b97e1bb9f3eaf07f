// weldbench-cli run-job and watch: a production job on scans or on a watched
// folder, each inspection recorded in the results database (issue 22).
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/core/param_flags.h"
#include "app/cli/commands.h"
#include "production/job.h"
#include "production/result_flattening.h"
#include "production/results_store.h"
#include "production/scan_folder.h"
#include "production/sha256.h"

#ifndef WB_VERSION
#define WB_VERSION "unknown"
#endif

namespace wb::cli {

namespace {

namespace fs = std::filesystem;
using namespace wb::production;

struct ScanOutcome {
  std::string scan, id, part_id, verdict, outcome, report, error, moved_to;
  double ms = 0;

  nlohmann::json toJson() const {
    nlohmann::json j = {{"scan", scan}, {"id", id}, {"part_id", part_id}, {"verdict", verdict}, {"outcome", outcome}};
    if (!report.empty()) j["report"] = report;
    if (!error.empty()) j["error"] = error;
    if (!moved_to.empty()) j["moved_to"] = moved_to;
    j["ms"] = ms;
    return j;
  }
};

const char* outcomeName(RecordOutcome o) {
  switch (o) {
    case RecordOutcome::Recorded:
      return "recorded";
    case RecordOutcome::AlreadyRecorded:
      return "already_recorded";
    case RecordOutcome::Spooled:
      return "spooled";
  }
  return "";
}

const Command& commandNamed(const std::string& name) {
  for (const auto& c : commandTable())
    if (name == c.name) return c;
  throw std::logic_error("no command " + name);
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// Runs the job's command on one scan in this process, as `weldbench-cli COMMAND SCAN OPTIONS --json FILE` would,
// and records what it reported. A scan the command refuses is recorded with the verdict "error" and its reason;
// a refusal that is the job's (an unknown option, a bad recipe) is thrown as InputError naming the job.
// With `attempts_path` (watch), a scan whose inspection was begun `max_attempts` times without finishing (the
// process killed or crashed in it each time) is refused, not inspected again: a scan that crashes the command
// must not stop the line.
ScanOutcome inspectScan(const Job& job, ResultsStore& store, const std::string& scan, const nlohmann::json& sidecar,
                        const std::string& attempts_path = "", int max_attempts = 0) {
  const auto t0 = std::chrono::steady_clock::now();
  ScanOutcome out;
  out.scan = scan;
  InspectionRecord r;
  r.part_type = job.part_type;
  r.station = job.station;
  r.job = job.name;
  r.command = job.command;
  r.recipe_hash = job.recipe_hash;
  r.software_version = std::string("weldbench ") + WB_VERSION;
  r.scan_path = fs::absolute(scan).lexically_normal().string();
  std::uint64_t bytes = 0;
  r.scan_sha256 = sha256File(scan, &bytes);  // a scan that cannot be read has no id: the caller's problem
  r.scan_bytes = std::int64_t(bytes);
  r.id = inspectionId(job, r.scan_sha256);
  out.id = r.id;
  auto done = [&](const std::string& outcome) {
    out.outcome = outcome;
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  if (const auto verdict = store.recordedVerdict(r.id)) {
    out.verdict = *verdict;
    if (const auto rec = store.inspection(r.id)) {
      out.part_id = rec->part_id;
      out.report = rec->report_path;
      if (*verdict == "error" && !rec->verdicts.empty() && !rec->verdicts[0].reasons.empty())
        out.error = rec->verdicts[0].reasons[0];
    }
    return done("already_recorded");
  }
  if (!attempts_path.empty()) {
    int n = 0;
    {
      std::ifstream in(attempts_path);
      in >> n;
    }
    if (n >= max_attempts)
      throwInput(scan, "not inspected: " + std::to_string(n) +
                           " earlier attempts did not finish (the watch was stopped or crashed during each); move it "
                           "back into the folder to try again");
    std::ofstream(attempts_path) << n + 1 << "\n";
  }

  std::string error;
  nlohmann::json result;
  try {
    r.part_id = partIdOf(job, scan, sidecar);
    Args args;
    args.command = job.command;
    args.positional = {scan};
    for (const auto& [k, v] : job.options) args.options[k] = v;
    const std::string base = fs::path(scan).stem().string() + "-" + r.id.substr(0, 12);
    const fs::path reports = job.reports.empty() ? fs::path() : fs::path(job.reports);
    std::string json_path;
    bool json_is_report = false;
    for (const auto& f : job.report_formats) {
      if (f == "json") {
        json_path = (reports / (base + ".json")).string();
        json_is_report = true;
      } else if (f == "html") {
        args.options["report"] = (reports / (base + ".html")).string();
      } else if (f == "csv") {
        args.options["csv"] = (reports / (base + ".csv")).string();
      } else if (f == "plan") {
        args.options["plan"] = (reports / (base + ".plan.json")).string();
      }
    }
    if (json_path.empty())
      json_path = (fs::temp_directory_path() /
                   ("weldbench-" + std::to_string(::getpid()) + "-" + r.id.substr(0, 12) + ".result.json"))
                      .string();
    args.options["json"] = json_path;
    const int code = commandNamed(job.command).run(args);
    if (code != kExitOk) throw std::runtime_error(job.command + " exited with " + std::to_string(code));
    result = parseJson(readFile(json_path), json_path);
    if (!json_is_report) fs::remove(json_path);
    r.report_path = args.has("report") ? args.get("report") : json_is_report ? json_path : "";
  } catch (const InputError& e) {
    // The job's problem: an option refused (the command names itself) or an input file of the job refused (a
    // recipe that does not parse), the same for every scan; except a recipe stage that left none of this scan's
    // points, which is this scan's.
    const std::string msg = e.what();
    bool jobs = startsWith(msg, job.command + ":");
    for (const auto& [k, v] : job.options)
      if (fs::is_regular_file(v) && startsWith(msg, v + ":") && msg.find(") left no points") == std::string::npos)
        jobs = true;
    if (jobs) throwInput(job.path, "options: " + msg);
    error = msg;
  } catch (const std::exception& e) {
    error = scan + ": internal error: " + e.what();
  }
  r.inspected_at = utcNow();
  if (error.empty()) {
    addCommandResult(r, result);
  } else {
    if (r.part_id.empty()) r.part_id = fs::path(scan).stem().string();
    r.verdict = "error";
    r.verdicts.push_back({"error", "", "", "error", {error}});
    out.error = error;
  }
  out.part_id = r.part_id;
  out.verdict = r.verdict;
  out.report = r.report_path;
  return done(outcomeName(store.record(r)));
}

struct Tally {
  nlohmann::json scans = nlohmann::json::array();
  std::size_t recorded = 0, already = 0, spooled = 0, failed = 0;
  void add(const ScanOutcome& o) {
    scans.push_back(o.toJson());
    recorded += o.outcome == "recorded";
    already += o.outcome == "already_recorded";
    spooled += o.outcome == "spooled";
    failed += o.verdict == "error";
  }
  nlohmann::json summary(const Job& job, ResultsStore& store, double ms) const {
    const std::size_t pending = store.flushSpool();
    nlohmann::json j = {{"job", job.path},
                        {"command", job.command},
                        {"part_type", job.part_type},
                        {"station", job.station},
                        {"database", store.describe()},
                        {"scans", scans},
                        {"processed", scans.size()},
                        {"recorded", recorded},
                        {"already_recorded", already},
                        {"spooled", spooled},
                        {"failed", failed},
                        {"spool_pending", pending},
                        {"total_ms", ms}};
    if (!store.problem().empty()) j["database_problem"] = store.problem();
    return j;
  }
};

void makeReportsFolder(const Job& job) {
  if (job.reports.empty()) return;
  std::error_code ec;
  fs::create_directories(job.reports, ec);
  if (ec) throwInput(job.path, "\"reports\": cannot create " + job.reports + " (" + ec.message() + ")");
}

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onStopSignal(int) { g_stop = 1; }

}  // namespace

std::string helpRunJob() {
  return "usage: weldbench-cli run-job JOB.json SCAN... [--json FILE|-]\n\n"
         "Runs the job's command on each scan in turn, as `weldbench-cli COMMAND SCAN OPTIONS` would, writes its\n"
         "reports into the job's reports folder (NAME-ID.json, .html, ...) and records the inspection in the job's\n"
         "database (SQLite file or PostgreSQL). The inspection id is a hash of the job and the scan's bytes: a scan\n"
         "already recorded by the same job is not inspected again. A scan the command refuses is recorded with\n"
         "the verdict \"error\" and its reason; the exit code is then 2.\n"
         "JSON keys: job, command, part_type, station, database, scans (each scan, id, part_id, verdict, outcome\n"
         "recorded|already_recorded|spooled, report, error, ms), processed, recorded, already_recorded, spooled,\n"
         "failed, spool_pending, total_ms.\n"
         "The job file's format is in README.md (Production jobs).\n";
}

int runRunJob(const Args& args) {
  args.checkKnownOptions({});
  const std::string job_path = args.requirePositional(0, "JOB.json");
  if (args.positional.size() < 2) throwInput("run-job", "missing SCAN (see weldbench-cli run-job --help)");
  checkOutputs(args);
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = loadJob(job_path);
  makeReportsFolder(job);
  auto store = openResultsStore(job.database, job.spool, job.durability);
  Tally tally;
  std::vector<std::string> errors;
  for (std::size_t i = 1; i < args.positional.size(); ++i) {
    const std::string& scan = args.positional[i];
    ScanOutcome o;
    try {
      o = inspectScan(job, *store, scan, sidecarJson(scan));
    } catch (const InputError& e) {
      if (startsWith(e.what(), job.path + ":")) throw;  // the job's problem: nothing more to do
      o.scan = scan;                                    // unreadable: no checksum, so no record
      o.verdict = "error";
      o.outcome = "not_recorded";
      o.error = e.what();
    }
    if (o.verdict == "error") errors.push_back(o.error);
    tally.add(o);
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  emitJson(args, tally.summary(job, *store, ms));
  for (const auto& e : errors) std::cerr << "weldbench-cli run-job: " << e << "\n";
  return errors.empty() ? kExitOk : kExitBadInput;
}

std::string helpWatch() {
  return "usage: weldbench-cli watch JOB.json --folder IN/ [--settle-s S] [--poll-s S] [--once] [--max-files N]\n"
         "       [--max-attempts N]\n"
         "       [--json FILE|-]\n\n"
         "Watches IN/ for scans (the job's scan_extensions; hidden files ignored). A scan is complete when a\n"
         "sidecar NAME.json or NAME.done lies beside it, or when its size and modification time have not changed\n"
         "for the settle time; then it is inspected as run-job does, recorded, and moved with its sidecars to\n"
         "IN/done/ (or IN/failed/ with NAME.reason.txt). The part id is the sidecar JSON's part_id, else from the\n"
         "file name (the job's part_id_pattern). A scan already recorded (a watch stopped between the record and\n"
         "the move) is only moved. SIGINT or SIGTERM: the scan in hand is finished, then the watch exits 0.\n\n"
         "options:\n"
         "  --folder <dir>                 the folder to watch (required)\n"
         "  --settle-s <number>            seconds without change that make a scan complete (default: the job's\n"
         "                                 settle_s, else 2)\n"
         "  --poll-s <number>              seconds between looks at the folder (default 0.5)\n"
         "  --once                         process the scans there now (once complete), then exit\n"
         "  --max-files <n>                exit after this many scans\n"
         "  --max-attempts <n>             a scan whose inspection was begun this often without finishing (the\n"
         "                                 watch killed or crashed during it) goes to failed/ unrecorded (default 3)\n"
         "JSON keys (at exit): as run-job's, each scan with moved_to.\n";
}

int runWatch(const Args& args) {
  args.checkKnownOptions({"folder", "settle_s", "poll_s", "once", "max_files", "max_attempts"});
  const std::string job_path = args.requirePositional(0, "JOB.json");
  args.checkPositionalCount(1);
  if (!args.has("folder")) throwInput("watch", "missing --folder IN/ (see weldbench-cli watch --help)");
  const std::string folder = args.get("folder");
  if (!fs::is_directory(folder)) throwInput(folder, "--folder: not a folder");
  auto number = [&](const std::string& key, double fallback, double lo, double hi) {
    if (!args.has(key)) return fallback;
    const std::string text = args.get(key);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !(v >= lo && v <= hi))
      throwInput("watch", flagName(key) + " '" + text + "' must be a number in [" + formatNumber(lo) + ", " +
                              formatNumber(hi) + "]");
    return v;
  };
  const bool once = args.flag("once");
  const double poll_s = number("poll_s", 0.5, 0.01, 60);
  const std::size_t max_files = std::size_t(number("max_files", 0, 0, 1e9));
  const int max_attempts = int(number("max_attempts", 3, 1, 1000));
  checkOutputs(args);
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = loadJob(job_path);
  const double settle_s = number("settle_s", job.settle_s, 0, 3600);
  makeReportsFolder(job);
  auto store = openResultsStore(job.database, job.spool, job.durability);
  const std::string done = (fs::path(folder) / "done").string(), failed = (fs::path(folder) / "failed").string();

  // A stop request finishes the scan in hand: no half-recorded inspection, no scan left half-moved.
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  ScanFolder watched(folder, job.scan_extensions, settle_s);
  Tally tally;
  auto last_flush = std::chrono::steady_clock::now();
  while (!g_stop) {
    const auto complete = watched.completeScans(std::chrono::steady_clock::now());
    for (const auto& scan : complete) {
      if (g_stop || (max_files && tally.scans.size() >= max_files)) break;
      ScanOutcome o;
      const std::string attempts =
          (fs::path(folder) / ("." + fs::path(scan).filename().string() + ".attempts")).string();
      try {
        o = inspectScan(job, *store, scan, sidecarJson(scan), attempts, max_attempts);
      } catch (const InputError& e) {
        if (startsWith(e.what(), job.path + ":")) throw;
        o.scan = scan;  // unreadable, a bad sidecar, too many attempts: moved aside with the reason, not recorded
        o.verdict = "error";
        o.outcome = "not_recorded";
        o.error = e.what();
      }
      o.moved_to = o.verdict == "error" ? moveScan(scan, failed, o.error) : moveScan(scan, done);
      std::error_code ec;
      fs::remove(attempts, ec);
      watched.forget(scan);
      tally.add(o);
    }
    if (max_files && tally.scans.size() >= max_files) break;
    if (once && watched.pending() == 0) break;
    if (std::chrono::steady_clock::now() - last_flush > std::chrono::seconds(5)) {
      store->flushSpool();
      last_flush = std::chrono::steady_clock::now();
    }
    for (double slept = 0; slept < poll_s && !g_stop; slept += 0.05)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  emitJson(args, tally.summary(job, *store, ms));
  return kExitOk;
}

}  // namespace wb::cli
