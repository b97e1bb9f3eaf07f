// Recording 1,000 inspections (issue 22: <= 2 s into SQLite, <= 5 s into
// PostgreSQL), beside the inspection's own time. Each record is a real
// T-joint result (a simulated scan inspected and graded: ~320 measurements
// and 22 slice series of ~150 slices), given 1,000 distinct ids. normal:0 is
// Durability::Full (SQLite synchronous=FULL, PostgreSQL synchronous_commit=on:
// one wait for the disk per inspection), normal:1 Durability::Normal.
// PostgreSQL is a server started here with its default fsync=on
// (tests/unit/production/pg_server.h). One iteration = 1,000 inspections, each
// its own transaction.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "algorithms/core/params.h"
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/inspection/tjoint_report.h"
#include "algorithms/inspection/weld_standards.h"
#include "algorithms/simulation/scan_simulator.h"
#include "production/result_flattening.h"
#include "production/results_store.h"
#include "production/sha256.h"
#include "tests/unit/production/pg_server.h"

namespace {

namespace fs = std::filesystem;
using namespace wb::production;

const wb::SimulatedScan& scan() {
  static const wb::SimulatedScan s = wb::simulate("tjoint", {{"seed", 1}});
  return s;
}

const wb::TJointResult& inspected() {
  static const wb::TJointResult r =
      wb::inspectTJoint(*scan().cloud, wb::validateParams(wb::tjointDecl(), nlohmann::json::object(), "bench"));
  return r;
}

const InspectionRecord& templateRecord() {
  static const InspectionRecord r = [] {
    InspectionRecord x;
    x.part_type = "bracket";
    x.station = "cell-1";
    x.job = "job.json";
    x.command = "tjoint";
    x.recipe_hash = sha256Hex("recipe");
    x.software_version = "weldbench bench";
    x.scan_path = "/in/done/P.pcd";
    x.scan_sha256 = sha256Hex("scan");
    x.report_path = "/reports/P.html";
    addCommandResult(x, wb::tjointToJson(inspected(), wb::gradeTJoint(inspected(), wb::GradingOptions{})));
    return x;
  }();
  return r;
}

void recordThousand(benchmark::State& state, ResultsStore& store) {
  static int batch = 0;
  InspectionRecord r = templateRecord();
  for (auto _ : state) {
    ++batch;
    for (int i = 0; i < 1000; ++i) {
      r.id = sha256Hex(std::to_string(batch) + "/" + std::to_string(i));
      r.part_id = "P" + std::to_string(i);
      r.inspected_at = utcNow();
      if (store.record(r) != RecordOutcome::Recorded) state.SkipWithError("not recorded");
    }
  }
  state.counters["measurements"] = double(r.measurements.size());
  state.counters["slice_series"] = double(r.slices.size());
}

void BM_TJointInspection(benchmark::State& state) {
  const auto params = wb::validateParams(wb::tjointDecl(), nlohmann::json::object(), "bench");
  for (auto _ : state) benchmark::DoNotOptimize(wb::inspectTJoint(*scan().cloud, params));
  state.counters["points"] = double(scan().cloud->size());
}
BENCHMARK(BM_TJointInspection)->Unit(benchmark::kMillisecond)->Iterations(5);

// Argument 0: Durability::Full, 1: Durability::Normal.
Durability durabilityOf(const benchmark::State& state) {
  return state.range(0) ? Durability::Normal : Durability::Full;
}

void BM_Record1000Sqlite(benchmark::State& state) {
  templateRecord();
  const fs::path dir = fs::temp_directory_path() / ("bench_production_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    auto store = openResultsStore((dir / "results.sqlite").string(), "", durabilityOf(state));
    recordThousand(state, *store);
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_Record1000Sqlite)->ArgName("normal")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Record1000Postgres(benchmark::State& state) {
  templateRecord();
  wb::test::PgServer server(true);
  const fs::path dir = fs::temp_directory_path() / ("bench_production_pg_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    auto store = openResultsStore(server.url(), (dir / "spool.sqlite").string(), durabilityOf(state));
    recordThousand(state, *store);
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_Record1000Postgres)->ArgName("normal")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
