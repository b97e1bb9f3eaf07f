// The Production records chart's redraw (issue 22: the SPC page over 100,000
// records responsive, <= 100 ms to redraw): ControlChart painting a series of
// n points with limits and 1 % of them flagged into a 1100 x 400 image, the
// page's size, with Qt's raster engine (offscreen platform, no window). The
// peer is the plain path of every point joined, which the chart replaces with
// each pixel column's extent once there are more points than columns.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <cmath>
#include <random>

#include "widgets/charts/control_chart.h"

namespace {

wb::ControlChartModel model(std::size_t n) {
  std::mt19937 rng(22);
  std::normal_distribution<double> noise(0, 0.03);
  wb::ControlChartModel m;
  for (std::size_t i = 0; i < n; ++i) {
    m.values.push_back(4.24 + noise(rng) - (i > n / 2 ? 0.3 * double(i - n / 2) / double(n) : 0));
    m.rules.push_back(i % 100 == 99 ? QStringLiteral("nelson_2") : QString());
  }
  m.center = 4.24;
  m.lower = 4.15;
  m.upper = 4.33;
  m.lsl = 3.48;
  m.usl = 6.04;
  m.baseline_end = n / 5;
  m.title = QStringLiteral("throat_mm");
  return m;
}

void BM_ControlChartRedraw(benchmark::State& state) {
  wb::ControlChart chart;
  chart.resize(1100, 400);
  chart.setModel(model(std::size_t(state.range(0))));
  QImage image(chart.size(), QImage::Format_ARGB32_Premultiplied);
  for (auto _ : state) {
    chart.render(&image);
    benchmark::DoNotOptimize(image.bits());
  }
  state.counters["points"] = double(state.range(0));
}
BENCHMARK(BM_ControlChartRedraw)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Every point joined by one path, antialiased: what a plain line chart does.
void BM_PlainPolylineRedraw(benchmark::State& state) {
  const wb::ControlChartModel m = model(std::size_t(state.range(0)));
  QImage image(1100, 400, QImage::Format_ARGB32_Premultiplied);
  for (auto _ : state) {
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    QPainterPath path;
    for (std::size_t i = 0; i < m.values.size(); ++i) {
      const QPointF q(40 + 1000.0 * double(i) / double(m.values.size() - 1), 380 - (m.values[i] - 3.4) * 120);
      i == 0 ? path.moveTo(q) : path.lineTo(q);
    }
    p.drawPath(path);
    benchmark::DoNotOptimize(image.bits());
  }
}
BENCHMARK(BM_PlainPolylineRedraw)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
