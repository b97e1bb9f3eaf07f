// Edges and edge chains on a 5 MP rendered frame (DESIGN §6: edges and chains <= 60 ms on one core), beside
// cv::Canny on the same smoothed image and thresholds.
#include <benchmark/benchmark.h>

#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/vision/edge_chains.h"
#include "algorithms/vision/edges.h"

namespace {

// The pipe frame with 0.0984 mm pixels: 2236 x 2236 = 5.0 MP.
const cv::Mat& image() {
  static const cv::Mat im = wb::simulateFrame("pipe", {{"seed", 1}, {"spacing_mm", 0.0984}}).frame.image;
  return im;
}

void BM_EdgesOurs(benchmark::State& state) {
  const wb::vision::EdgeOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(wb::vision::detectEdges(image(), o));
  state.counters["megapixels"] = image().total() / 1e6;
}

void BM_EdgesCanny(benchmark::State& state) {
  const wb::vision::EdgeOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(wb::vision::cannyEdges(image(), o));
}

void BM_EdgesAndChains(benchmark::State& state) {
  const wb::vision::EdgeOptions o;
  const wb::vision::ChainOptions c;
  std::size_t chains = 0;
  for (auto _ : state) {
    const auto map = wb::vision::detectEdges(image(), o);
    chains = wb::vision::linkEdgeChains(map.edges, map.direction_deg, c).size();
  }
  state.counters["chains"] = static_cast<double>(chains);
}

}  // namespace

BENCHMARK(BM_EdgesOurs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EdgesCanny)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EdgesAndChains)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
