// Loading a 2.6 M-point binary PCD: our reader against pcl::io::loadPCDFile
// and against just reading the file's bytes (the floor), in one process
// (DESIGN §6 target: within 2x of reading the bytes). Run with tests/bench/run.
#include <benchmark/benchmark.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "algorithms/io/cloud_io.h"
#include "algorithms/simulation/scan_simulator.h"

namespace {

// A simulated T-joint of about 2.6 M points, written once per run.
const std::string& scanPath() {
  static const std::string path = [] {
    const std::string p = "/tmp/wb_bench_io_" + std::to_string(::getpid()) + ".pcd";
    const auto scan = wb::simulate("tjoint", {{"seed", 1}, {"spacing_mm", 0.09}});
    wb::writePcd(*scan.cloud, p, wb::PcdEncoding::Binary);
    std::atexit([] { std::remove(scanPath().c_str()); });
    return p;
  }();
  return path;
}

void BM_LoadPcd_ReadBytes(benchmark::State& state) {
  const std::string& p = scanPath();
  for (auto _ : state) {
    std::ifstream in(p, std::ios::binary | std::ios::ate);
    std::vector<char> buf(static_cast<std::size_t>(in.tellg()));
    in.seekg(0);
    in.read(buf.data(), std::streamsize(buf.size()));
    benchmark::DoNotOptimize(buf.data());
  }
}

void BM_LoadPcd_Ours(benchmark::State& state) {
  const std::string& p = scanPath();
  std::size_t n = 0;
  for (auto _ : state) {
    auto c = wb::readCloud(p);
    n = c->size();
    benchmark::DoNotOptimize(c->points->data());
  }
  state.counters["points"] = double(n);
}

void BM_LoadPcd_Pcl(benchmark::State& state) {
  const std::string& p = scanPath();
  std::size_t n = 0;
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZ> c;
    pcl::io::loadPCDFile(p, c);
    n = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["points"] = double(n);
}

// An organised 640 x 480 scan with holes (binary_compressed, PCL's test data):
// ours keeps each point's pixel, PCL's keeps the NaNs in the grid.
const std::string kOrganised = std::string(WB_SHARED_DATASETS) + "/pcl/table_scene_mug_stereo_textured.pcd";

void BM_LoadOrganisedPcd_Ours(benchmark::State& state) {
  std::size_t n = 0;
  for (auto _ : state) {
    auto c = wb::readCloud(kOrganised);
    n = c->size();
    benchmark::DoNotOptimize(c->points->data());
  }
  state.counters["points"] = double(n);
}

void BM_LoadOrganisedPcd_Pcl(benchmark::State& state) {
  std::size_t n = 0;
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZ> c;
    pcl::io::loadPCDFile(kOrganised, c);
    n = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["points"] = double(n);
}

}  // namespace

BENCHMARK(BM_LoadPcd_ReadBytes)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_LoadPcd_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_LoadPcd_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_LoadOrganisedPcd_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_LoadOrganisedPcd_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
