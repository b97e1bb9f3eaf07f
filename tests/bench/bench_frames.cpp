// Rendering a 5 MP frame (2592 x 1944, a common 5 MP sensor) of the pipe
// intersection and of the S-shaped narrow seam: ray cast with shadows,
// shading, texture, seam band, noise (issue 14: at most 2 s).
#include <benchmark/benchmark.h>

#include "algorithms/simulation/frame_simulator.h"

namespace {

nlohmann::json fiveMegapixels(nlohmann::json p) {
  // spacing 0.085 mm: 2592 x 1944 pixels over 220.32 x 165.24 mm.
  p["spacing_mm"] = 0.085;
  p["fov_width_mm"] = 2592 * 0.085;
  p["fov_height_mm"] = 1944 * 0.085;
  return p;
}

void renderFrame(benchmark::State& state, const char* shape, const nlohmann::json& params) {
  const nlohmann::json p = fiveMegapixels(params);
  for (auto _ : state) {
    auto f = wb::simulateFrame(shape, p);
    benchmark::DoNotOptimize(f.frame.image.data);
    state.counters["pixels"] = static_cast<double>(f.frame.image.total());
  }
}

void BM_RenderPipeFrame5MP(benchmark::State& state) { renderFrame(state, "pipe", {{"seed", 1}}); }
void BM_RenderPipeFrame5MPNoShadows(benchmark::State& state) {
  renderFrame(state, "pipe", {{"seed", 1}, {"shadows", false}});
}
void BM_RenderNarrowSeamFrame5MP(benchmark::State& state) {
  renderFrame(state, "narrow-seam", {{"seed", 1}, {"path", "s_curve"}});
}

}  // namespace

BENCHMARK(BM_RenderPipeFrame5MP)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_RenderPipeFrame5MPNoShadows)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_RenderNarrowSeamFrame5MP)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_MAIN();
