// The GUI benchmark of issue 3, under Xvfb (Mesa's software renderer, as CI
// and most test machines have): on a 2.6 M-point simulated T-joint in the
// real CloudView and Workbench,
//  - the frame time at rest (the whole cloud) and while the camera moves (the
//    fixed interaction sample drawn instead),
//  - a preview's recolouring, split: the stage's mask to one byte a point (the
//    worker's part), the bytes to colours in VTK's colour array for the whole
//    cloud (CloudView's part, what the issue calls recolouring), and then a
//    frame of the interaction sample,
//  - the cluster and distance previews the same way (one byte a point
//    through a class table), beside the former path they replaced (3 bytes
//    of RGB a point made on the worker and copied into VTK's arrays),
//  - the frame time against the number of points drawn (fixed cost and cost
//    per point on this renderer, to size the interaction sample),
//  - a pass-through preview through the Workbench: the stage's compute time on
//    the worker and the latency from the change to the recoloured view (which
//    includes the debounce of Workbench::kPreviewDelayMs).
// Prints a table of medians. Run: xvfb-run -a -s "-screen 0 1600x1000x24" build/release/tests/bench/gui_frames
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/gui_setup.h"
#include "app/gui/workbench.h"
#include "widgets/charts/cluster_table.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_colours.h"
#include "widgets/view/cloud_view.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? -1 : v[v.size() / 2];
}

void send(wb::CloudView& view, QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons buttons) {
  QMouseEvent event(type, at, view.mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(&view, &event);
}

}  // namespace

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  const wb::SimulatedScan scan = wb::simulate("tjoint", {{"seed", 1}, {"spacing_mm", 0.09}});

  wb::CloudView view;
  view.resize(1280, 800);
  QUndoStack undo;
  wb::Document document;
  wb::Workbench bench(&view, &undo, &document, nullptr, false);
  view.show();
  QApplication::processEvents();
  bench.setScan(scan.cloud, QStringLiteral("bench"));
  QSignalSpy finished(&bench, &wb::Workbench::previewFinished);
  while (bench.previewBusy()) finished.wait(5000);
  view.setViewDirection(wb::CloudView::Direction::Isometric);

  QElapsedTimer timer;
  std::vector<double> rest, moving, recolour, recolourFull, compute, latency, maskToClasses, classesToColours,
      recolourClasses;
  // A frame at rest: the camera turned a little each time, so that VTK and
  // Qt really draw the whole cloud again (not the last image). The first
  // preview left the sample shown (the switch back waits for the event
  // loop): renderToImage switches to the whole cloud first.
  view.renderToImage();
  const bool restWhole = !view.isShowingSample();
  const wb::CameraState start = view.camera();
  for (int k = 0; k < 5; ++k) {
    wb::CameraState turned = start;
    turned.position[0] += 0.01 * (k + 1) * (start.position[2] - start.focalPoint[2]);
    timer.start();
    view.setCamera(turned);
    view.grabFramebuffer();  // the widget draws when painted: grabbing forces the frame
    rest.push_back(timer.nsecsElapsed() / 1e6);
  }
  view.setCamera(start);
  const QPoint centre(view.width() / 2, view.height() / 2);
  send(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  for (int k = 1; k <= 10; ++k) {
    timer.start();
    send(view, QEvent::MouseMove, centre + QPoint(6 * k, 2 * k), Qt::NoButton, Qt::LeftButton);
    const QImage frame = view.grabFramebuffer();
    moving.push_back(timer.nsecsElapsed() / 1e6);
    if (k == 10 && !qEnvironmentVariableIsEmpty("WB_BENCH_SCREENSHOTS"))
      frame.save(qEnvironmentVariable("WB_BENCH_SCREENSHOTS") + QStringLiteral("/moving_sample.png"));
  }
  const bool sampled = view.isShowingSample();
  send(view, QEvent::MouseButtonRelease, centre + QPoint(60, 20), Qt::LeftButton, Qt::NoButton);
  std::vector<std::uint8_t> rgb(3 * view.pointCount());
  for (int k = 0; k < 5; ++k) {
    std::fill(rgb.begin(), rgb.end(), std::uint8_t(40 * k + 50));
    timer.start();
    view.setPointColours(rgb);  // drawn on the interaction sample at once
    view.grabFramebuffer();
    recolour.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    view.renderToImage();  // the whole cloud, as a moment later
    recolourFull.push_back(timer.nsecsElapsed() / 1e6);
  }
  // The mask path of a preview, on a pass-through's result (z < 10 mm kept).
  wb::Indices kept;
  for (std::size_t i = 0; i < scan.cloud->size(); ++i)
    if ((*scan.cloud->points)[i].z < 10.f) kept.push_back(int(i));
  wb::ClassColours mask;
  mask.rgb[0] = wb::Rgb8{110, 110, 110};
  mask.base[1] = true;
  const std::vector<std::uint8_t> height =
      wb::heightColours(*scan.cloud, wb::robustHeightRange(*scan.cloud, wb::Indices()));
  std::vector<std::uint8_t> out(3 * view.pointCount(), 1);  // touched once, as VTK's array is
  for (int k = 0; k < 5; ++k) {
    timer.start();
    std::vector<std::uint8_t> classes(view.pointCount(), 0);
    for (int i : kept) classes[std::size_t(i)] = 1;
    maskToClasses.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    wb::colourByClass(classes.data(), classes.size(), mask, height.data(), out.data());
    classesToColours.push_back(timer.nsecsElapsed() / 1e6);
    if (k % 2) std::fill(classes.begin(), classes.end(), std::uint8_t(0));  // all grey: a frame that differs
    timer.start();
    view.setPointClasses(classes, mask, height);  // both arrays, then a frame of the sample
    const QImage frame = view.grabFramebuffer();
    recolourClasses.push_back(timer.nsecsElapsed() / 1e6);
    if (k == 0 && !qEnvironmentVariableIsEmpty("WB_BENCH_SCREENSHOTS"))
      frame.save(qEnvironmentVariable("WB_BENCH_SCREENSHOTS") + QStringLiteral("/mask_preview_on_sample.png"));
  }
  view.renderToImage();

  const QString shotsDir = qEnvironmentVariable("WB_BENCH_SCREENSHOTS");
  // Cluster and distance previews. Labels by construction (5 mm slabs in x,
  // every 20th point unassigned: the cost does not depend on the values);
  // distances from the real RANSAC plane preview of the scan.
  const auto& pts = *scan.cloud->points;
  const std::size_t n = pts.size();
  std::vector<int> labels(n);
  for (std::size_t i = 0; i < n; ++i) labels[i] = i % 20 == 0 ? -1 : int(std::floor((pts[i].x + 200.f) / 5.f));
  const wb::Stage* ransac = wb::builtinStages().find("ransac_plane");
  const nlohmann::json ransacParams = wb::validateParams(ransac->decl(), nlohmann::json::object(), "bench");
  const std::vector<float> distances =
      ransac->preview(wb::InputPoints(*scan.cloud), ransacParams, wb::Progress::none()).scalar;
  const double t = ransacParams["distance_mm"].get<double>(), lo = -3 * t, hi = 3 * t;
  const wb::ClassColours clusterTable = wb::clusterClassColours(wb::Rgb8{110, 110, 110});
  std::vector<double> clusterRgb, clusterBytes, distanceRgb, distanceBytes, rgbCopy, clusterColouring,
      distanceColouring, clusterView, distanceView;
  for (int k = 0; k < 5; ++k) {
    // The former worker paths (Workbench::startPreview before the class path), fresh buffers as each preview had.
    timer.start();
    std::vector<std::uint8_t> c(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const QColor colour = labels[i] < 0 ? QColor(110, 110, 110) : wb::clusterColour(labels[i]);
      c[3 * i] = std::uint8_t(colour.red());
      c[3 * i + 1] = std::uint8_t(colour.green());
      c[3 * i + 2] = std::uint8_t(colour.blue());
    }
    clusterRgb.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    std::vector<std::uint8_t> d(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const wb::Rgb8 rgb = wb::heightColour(float((distances[i] - lo) / (hi - lo)));
      d[3 * i] = rgb.r;
      d[3 * i + 1] = rgb.g;
      d[3 * i + 2] = rgb.b;
    }
    distanceRgb.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    std::memcpy(out.data(), d.data(), out.size());  // what setPointColours copies for the whole cloud
    rgbCopy.push_back(timer.nsecsElapsed() / 1e6);

    // The class path: one byte a point on the worker, the table in the view.
    timer.start();
    const std::vector<std::uint8_t> clusterClasses = wb::clusterClasses(labels);
    clusterBytes.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    const std::vector<std::uint8_t> distanceClasses = wb::binClasses(distances, lo, hi);
    distanceBytes.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    wb::colourByClass(clusterClasses.data(), n, clusterTable, nullptr, out.data());
    clusterColouring.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    wb::colourByClass(distanceClasses.data(), n, wb::heightBinColours(), nullptr, out.data());
    distanceColouring.push_back(timer.nsecsElapsed() / 1e6);
    timer.start();
    view.setPointClasses(clusterClasses, clusterTable, {});
    QImage frame = view.grabFramebuffer();
    clusterView.push_back(timer.nsecsElapsed() / 1e6);
    if (k == 0 && !shotsDir.isEmpty()) frame.save(shotsDir + QStringLiteral("/cluster_preview_on_sample.png"));
    timer.start();
    view.setPointClasses(distanceClasses, wb::heightBinColours(), {});
    frame = view.grabFramebuffer();
    distanceView.push_back(timer.nsecsElapsed() / 1e6);
    if (k == 0 && !shotsDir.isEmpty()) frame.save(shotsDir + QStringLiteral("/distance_preview_on_sample.png"));
  }
  view.renderToImage();

  // Frames against points drawn: subsets of the scan shown whole (at rest).
  std::vector<std::pair<std::size_t, double>> bySize;
  // With WB_BENCH_SCREENSHOTS=DIR, each is also saved there in the pass-through's
  // colours (z < 10 mm kept), to see how a preview reads on that many points.
  const QString shots = qEnvironmentVariable("WB_BENCH_SCREENSHOTS");
  for (std::size_t size :
       {std::size_t(10000), std::size_t(25000), std::size_t(60000), std::size_t(250000), std::size_t(1000000)}) {
    wb::Indices every;
    for (std::size_t i = 0; i < size; ++i) every.push_back(int(i * (scan.cloud->size() / size)));
    wb::CloudView small;
    small.resize(1280, 800);
    small.show();
    small.setCloud(wb::CloudPtr(scan.cloud->subset(every)));
    small.grabFramebuffer();  // the first frame uploads the points
    const wb::CameraState at = small.camera();
    std::vector<double> frames;
    for (int k = 0; k < 9; ++k) {
      wb::CameraState turned = at;
      turned.position[0] += 0.01 * (k + 1) * (at.position[2] - at.focalPoint[2]);
      timer.start();
      small.setCamera(turned);
      small.grabFramebuffer();
      frames.push_back(timer.nsecsElapsed() / 1e6);
    }
    bySize.emplace_back(size, median(frames));
    if (!shots.isEmpty()) {
      std::vector<std::uint8_t> keptMask(size, 0), baseRgb(3 * size);
      for (std::size_t k = 0; k < size; ++k) {
        const std::size_t i = std::size_t(every[k]);
        keptMask[k] = (*scan.cloud->points)[i].z < 10.f ? 1 : 0;
        std::copy_n(height.begin() + 3 * std::ptrdiff_t(i), 3, baseRgb.begin() + 3 * std::ptrdiff_t(k));
      }
      small.setPointClasses(keptMask, mask, baseRgb);
      small.setCamera(at);
      small.renderToImage().save(QStringLiteral("%1/points_%2.png").arg(shots).arg(size));
    }
  }

  bench.selectStage("pass_through");
  wb::StagePanel* panel = bench.currentPanel();
  panel->setValue("field", "z");
  while (bench.previewBusy()) finished.wait(5000);
  for (int k = 0; k < 5; ++k) {
    finished.clear();
    timer.start();
    panel->setValue("max", 5.0 + 5.0 * k);
    while (finished.isEmpty() || bench.previewBusy()) finished.wait(10000);
    latency.push_back(timer.nsecsElapsed() / 1e6);
    compute.push_back(bench.lastPreviewMs());
  }

  std::printf("GUI benchmark: %zu points, %zu-point interaction sample, view 1280x800 (medians)\n", view.pointCount(),
              view.sampleSize());
  std::printf("| what | ms |\n| --- | --- |\n");
  std::printf("| frame at rest (whole cloud%s) | %.1f |\n", restWhole ? "" : " NOT shown", median(rest));
  std::printf("| frame while the camera moves (sample%s) | %.1f |\n", sampled ? "" : " NOT shown", median(moving));
  std::printf("| recolour a preview: RGB to VTK (setPointColours) and a frame of the sample | %.1f |\n",
              median(recolour));
  std::printf("| mask preview, kept indices to one byte a point (worker, %zu kept) | %.1f |\n", kept.size(),
              median(maskToClasses));
  std::printf("| mask preview recolouring: bytes to colours for the whole cloud (colourByClass) | %.1f |\n",
              median(classesToColours));
  std::printf("| mask preview: setPointClasses (whole cloud and sample) and a frame of the sample | %.1f |\n",
              median(recolourClasses));
  std::printf("| cluster preview, worker: labels to RGB, 3 bytes a point (former) | %.1f |\n", median(clusterRgb));
  std::printf("| cluster preview, worker: labels to one byte a point (clusterClasses) | %.1f |\n",
              median(clusterBytes));
  std::printf("| distance preview, worker: distances to RGB through heightColour (former) | %.1f |\n",
              median(distanceRgb));
  std::printf("| distance preview, worker: distances to one byte a point (binClasses) | %.1f |\n",
              median(distanceBytes));
  std::printf("| former recolouring: the RGB copied into a colour array for the whole cloud (memcpy) | %.1f |\n",
              median(rgbCopy));
  std::printf("| cluster preview recolouring: bytes to colours for the whole cloud (colourByClass) | %.1f |\n",
              median(clusterColouring));
  std::printf("| distance preview recolouring: bytes to colours for the whole cloud (colourByClass) | %.1f |\n",
              median(distanceColouring));
  std::printf("| cluster preview: setPointClasses (whole cloud and sample) and a frame of the sample | %.1f |\n",
              median(clusterView));
  std::printf("| distance preview: setPointClasses (whole cloud and sample) and a frame of the sample | %.1f |\n",
              median(distanceView));
  std::printf("| the whole cloud in the new colours, once the previews stop | %.1f |\n", median(recolourFull));
  for (const auto& [size, ms] : bySize) std::printf("| frame of a %zu-point cloud drawn whole | %.1f |\n", size, ms);
  std::printf("| pass-through preview, stage compute on the worker | %.1f |\n", median(compute));
  std::printf("| pass-through preview, change to recoloured view (incl. %d ms debounce) | %.1f |\n",
              wb::Workbench::kPreviewDelayMs, median(latency));
  return sampled && median(compute) >= 0 ? 0 : 1;
}
