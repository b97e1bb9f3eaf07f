// The workbench's models in the real MainWindow under Xvfb: on a simulated
// steel mesh (seed 000's scene: two upper and two lower bars over a table),
// the table removed by a RANSAC plane, then four RANSAC lines in a row and a
// RANSAC cylinder, checked against the simulator's truth through the values
// the panel shows; a RANSAC cone on one simulated cone block, likewise; the model overlay in the rendered pixels; the
// distance colour bar's range; and the cluster table of Euclidean clustering on five separated plates of known sizes,
// with a row clicked to highlight a cluster.
#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "algorithms/core/params.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "tests/gui/view_projection.h"
#include "widgets/charts/cluster_table.h"
#include "widgets/charts/colour_bar.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/model_overlay.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;
const QString kModel = QString::fromLatin1(wb::Workbench::kModelOverlay);

QLabel* counts(MainWindow& w) { return w.findChild<QLabel*>(QStringLiteral("previewCounts")); }
QLabel* modelValues(MainWindow& w) { return w.findChild<QLabel*>(QStringLiteral("modelValues")); }

Eigen::Vector3d v3(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}
double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::fabs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}
double lineDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  return (q - p).cross(d.normalized()).norm();
}
Eigen::Vector3d vecOf(const QString& text) {  // "(1.0, -2.5, 3)"
  const QStringList parts = QString(text).remove(QLatin1Char('(')).remove(QLatin1Char(')')).split(QLatin1Char(','));
  return Eigen::Vector3d(parts.value(0).toDouble(), parts.value(1).toDouble(), parts.value(2).toDouble());
}

// Pixels near white (the model overlay's colour, which the distance, cluster
// and removed colours never produce: they are saturated or mid grey).
int whitePixels(const QImage& source) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      n += std::min({qRed(p), qGreen(p), qBlue(p)}) > 225;
    }
  return n;
}

// Where `p` appears in `image` (what view.renderToImage() gave).
QPoint imagePoint(const wb::CloudView& view, const QImage& image, const Eigen::Vector3d& p) {
  return wb::test::projectToView(view, p, image.width(), image.height()).toPoint();
}

// The point pixels within `radius` of `at`: how many are saturated (points
// in a preview colour, not the grey-blue background or grey points), and how
// many of those are within `tol` of `expected` in every channel.
struct PixelsAround {
  int saturated = 0, matching = 0;
};
PixelsAround pixelsAround(const QImage& source, QPoint at, const QColor& expected, int radius = 10, int tol = 10) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  PixelsAround n;
  for (int y = at.y() - radius; y <= at.y() + radius; ++y)
    for (int x = at.x() - radius; x <= at.x() + radius; ++x) {
      if (!image.rect().contains(x, y)) continue;
      const QRgb p = image.pixel(x, y);
      if (std::max({qRed(p), qGreen(p), qBlue(p)}) - std::min({qRed(p), qGreen(p), qBlue(p)}) < 60) continue;
      ++n.saturated;
      n.matching += std::abs(qRed(p) - expected.red()) <= tol && std::abs(qGreen(p) - expected.green()) <= tol &&
                    std::abs(qBlue(p) - expected.blue()) <= tol;
    }
  return n;
}
QString describe(const PixelsAround& n) {
  return QStringLiteral("%1 of %2 saturated pixels").arg(n.matching).arg(n.saturated);
}
QColor mapColour(double t) {
  const wb::Rgb8 c = wb::heightColour(float(t));
  return QColor(c.r, c.g, c.b);
}

// Types `value` into a spin box as a person would: select all, type, Enter.
void typeInto(QWidget* editor, int value) {
  auto* spin = qobject_cast<QSpinBox*>(editor);
  QVERIFY(spin);
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, QString::number(value));
  QTest::keyClick(spin, Qt::Key_Return);
}

// The five plates of the clustering scene: 1 mm grids 20 mm deep in y,
// 30, 25, 20, 15 and 10 mm wide in x, 20 mm apart; plus 7 lone points.
struct Plate {
  int nx;
  float x0;
};
const Plate kPlates[] = {{30, 0}, {25, 50}, {20, 95}, {15, 135}, {10, 170}};
constexpr int kPlateNy = 20;

}  // namespace

class WorkbenchModelsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));

    // Seed 000's mesh at 0.5 mm spacing (about 135 k points).
    const wb::SimulatedScan scan = wb::simulate("mesh", {{"spacing_mm", 0.5}, {"seed", 3}});
    truth_ = scan.truth;
    QCOMPARE(int(truth_["bars"].size()), 4);
    mesh_ = dir_.filePath(QStringLiteral("mesh.pcd"));
    wb::writePcd(*scan.cloud, mesh_.toStdString());

    auto plates = std::make_shared<wb::Cloud>();
    for (const Plate& p : kPlates)
      for (int j = 0; j < kPlateNy; ++j)
        for (int i = 0; i < p.nx; ++i) plates->points->push_back(pcl::PointXYZ(p.x0 + float(i), float(j), 0));
    for (int k = 0; k < 7; ++k) plates->points->push_back(pcl::PointXYZ(10.0f * float(k), 60.0f, 5.0f));
    plates->points->width = std::uint32_t(plates->points->size());
    plates->points->height = 1;
    plates_ = dir_.filePath(QStringLiteral("plates.pcd"));
    wb::writePcd(*plates, plates_.toStdString());

    // One cone block of a simulated cone scan (0.03 mm noise), cut out as a
    // crop box around it would: the cone and the top face's ring.
    const wb::SimulatedScan cones = wb::simulate("cones", {{"seed", 4}, {"spacing_mm", 0.4}});
    coneTruth_ = cones.truth["cones"][0];
    const Eigen::Vector3d apex = v3(coneTruth_["apex"]), axis = v3(coneTruth_["axis"]);
    const double reach = coneTruth_["radius_mm"].get<double>() - 1, depth = coneTruth_["depth_mm"].get<double>();
    auto block = std::make_shared<wb::Cloud>();
    for (const auto& q : *cones.cloud->points) {
      const Eigen::Vector3d w = q.getVector3fMap().cast<double>() - apex;
      const double h = w.dot(axis);
      if (h >= -2 && h <= depth + 2 && (w - h * axis).norm() <= reach) block->points->push_back(q);
    }
    block->points->width = std::uint32_t(block->points->size());
    block->points->height = 1;
    cone_ = dir_.filePath(QStringLiteral("cone_block.pcd"));
    wb::writePcd(*block, cone_.toStdString());

    window_ = std::make_unique<MainWindow>();
    window_->setShowErrorDialogs(false);
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanupTestCase() { window_.reset(); }

  // The overlay's geometry from a result, against a plane grid made by hand:
  // the patch spans the inliers (x 0..100, y 0..50 at z = 0; the percentile
  // trim moves an edge by at most one 1 mm grid step), the far point is not in it.
  void planePatchSpansItsInliers() {
    auto cloud = std::make_shared<wb::Cloud>();
    for (int j = 0; j <= 50; ++j)
      for (int i = 0; i <= 100; ++i) cloud->points->push_back(pcl::PointXYZ(float(i), float(j), 0));
    cloud->points->push_back(pcl::PointXYZ(500, 500, 300));
    const wb::Stage* stage = wb::builtinStages().find("ransac_plane");
    const nlohmann::json params = wb::validateParams(stage->decl(), {{"distance_mm", 0.5}}, "test");
    const wb::StageResult r = stage->run(wb::InputPoints(*cloud), params, wb::Progress::none());
    const wb::Overlay o = wb::modelOverlay(*cloud, r, params["distance_mm"].get<double>());
    QCOMPARE(int(o.patches.size()), 1);
    Eigen::Vector3d lo = o.patches[0].corners[0], hi = lo;
    for (const auto& c : o.patches[0].corners) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
    QVERIFY2(std::fabs(lo.x()) <= 1.0 && std::fabs(hi.x() - 100) <= 1.0, qPrintable(QString::number(hi.x())));
    QVERIFY2(std::fabs(lo.y()) <= 1.0 && std::fabs(hi.y() - 50) <= 1.0, qPrintable(QString::number(hi.y())));
    QVERIFY(std::fabs(lo.z()) < 1e-3 && std::fabs(hi.z()) < 1e-3);
    QCOMPARE(o.patches[0].colour, wb::modelOverlayColour());
  }

  // Two planes in a row (a 101 x 51 grid at z = 0 and a 51 x 31 one at
  // x = 120, 1 mm steps): one patch over each grid and a line per plane.
  void twoPlanePatchesAndValues() {
    auto cloud = std::make_shared<wb::Cloud>();
    for (int j = 0; j <= 50; ++j)
      for (int i = 0; i <= 100; ++i) cloud->points->push_back(pcl::PointXYZ(float(i), float(j), 0));
    for (int k = 0; k <= 30; ++k)
      for (int j = 0; j <= 50; ++j) cloud->points->push_back(pcl::PointXYZ(120, float(j), float(10 + k)));
    const wb::Stage* stage = wb::builtinStages().find("ransac_plane");
    const nlohmann::json params = wb::validateParams(stage->decl(), {{"distance_mm", 0.5}, {"max_models", 2}}, "test");
    const wb::StageResult r = stage->run(wb::InputPoints(*cloud), params, wb::Progress::none());
    const wb::Overlay o = wb::modelOverlay(*cloud, r, params["distance_mm"].get<double>());
    QCOMPARE(int(o.patches.size()), 2);
    // The larger grid first; each patch within one 1 mm step of its grid.
    const Eigen::Vector3d expectLo[2] = {{0, 0, 0}, {120, 0, 10}}, expectHi[2] = {{100, 50, 0}, {120, 50, 40}};
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector3d lo = o.patches[std::size_t(k)].corners[0], hi = lo;
      for (const auto& c : o.patches[std::size_t(k)].corners) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
      QVERIFY2((lo - expectLo[k]).cwiseAbs().maxCoeff() <= 1.0 && (hi - expectHi[k]).cwiseAbs().maxCoeff() <= 1.0,
               qPrintable(QStringLiteral("patch %1").arg(k)));
    }
    const QStringList lines = wb::describeModels(r.model).split(QLatin1Char('\n'));
    QCOMPARE(lines.size(), 2);
    QVERIFY2(lines[0].startsWith(QStringLiteral("Plane 1: ")) && lines[0].contains(QStringLiteral("5151 inliers")),
             qPrintable(lines[0]));
    QVERIFY2(lines[1].startsWith(QStringLiteral("Plane 2: ")) && lines[1].contains(QStringLiteral("1581 inliers")),
             qPrintable(lines[1]));
  }

  // RANSAC sphere on two points: the stage's message in the status line, no model drawn.
  void sphereOnTwoPointsSaysWhy() {
    auto two = std::make_shared<wb::Cloud>();
    two->points->push_back(pcl::PointXYZ(0, 0, 0));
    two->points->push_back(pcl::PointXYZ(1, 0, 0));
    two->points->width = 2;
    two->points->height = 1;
    const QString path = dir_.filePath(QStringLiteral("two.pcd"));
    wb::writePcd(*two, path.toStdString());
    open(path);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_sphere"));
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && bench->currentPanel()->statusText().contains(QStringLiteral(
                                                          "ransac_sphere: needs at least 4 points, the input has 2")),
                             kTimeoutMs);
    QVERIFY(!window_->view()->overlayNames().contains(kModel));
    QVERIFY(!bench->colourBar()->isVisible());
  }

  // Seed 000: RANSAC plane threshold 6 keeping the outliers removes the table,
  // then RANSAC line threshold 10 four times in a row finds the four bars.
  void fourBarsAsLinesInARow() {
    open(mesh_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_plane"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("distance_mm", 6.0);
    panel->setValue("keep", "outliers");
    waitForPreview(panel);
    QVERIFY(bench->apply());
    QCOMPARE(int(bench->layers().size()), 2);

    QVERIFY(bench->selectStage("ransac_line"));
    panel = bench->currentPanel();
    QCOMPARE(panel->params()["distance_mm"].get<double>(), 10.0);  // seed 000's line threshold is the default
    typeInto(panel->editor("max_models"), 4);
    QCOMPARE(panel->params()["max_models"].get<int>(), 4);
    waitForPreview(panel);
    QCOMPARE(counts(*window_)->property("models").toULongLong(), qulonglong(4));

    // The four lines shown, each along a different bar of the truth and inside it.
    const QStringList lines = modelValues(*window_)->text().split(QLatin1Char('\n'));
    QCOMPARE(lines.size(), 4);
    const QRegularExpression re(QStringLiteral(
        R"(^Line (\d): direction (\([^)]*\)), through (\([^)]*\)), length ([0-9.]+) mm, ([0-9,]+) inliers)"));
    std::vector<bool> matched(4, false);
    qulonglong inliers = 0;
    for (const QString& line : lines) {
      const auto m = re.match(line);
      QVERIFY2(m.hasMatch(), qPrintable(line));
      const Eigen::Vector3d d = vecOf(m.captured(2)), p = vecOf(m.captured(3));
      int which = -1;
      for (const auto& bar : truth_["bars"]) {
        const double r = 0.5 * bar["diameter_mm"].get<double>();
        if (angleDeg(d, v3(bar["direction"])) < 1.0 && lineDistance(p, v3(bar["point"]), v3(bar["direction"])) < r)
          which = bar["id"].get<int>();
      }
      QVERIFY2(which >= 0, qPrintable(line));
      QVERIFY2(!matched[std::size_t(which)], qPrintable(line));
      matched[std::size_t(which)] = true;
      // The segment spans the bar's visible length (the simulator's length, +-10 %).
      const double length = truth_["bars"][which]["length_mm"].get<double>();
      QVERIFY2(std::fabs(m.captured(4).toDouble() - length) < 0.1 * length, qPrintable(line));
      inliers += m.captured(5).remove(QLatin1Char(',')).toULongLong();
    }
    QCOMPARE(inliers, counts(*window_)->property("inliers").toULongLong());

    // Several models: cluster colours and the table, no colour bar; the lines drawn in white.
    wb::ClusterTable* table = bench->clusterTable();
    QVERIFY(table->isVisible());
    QCOMPARE(table->rowCount(), 4);
    QVERIFY(!bench->colourBar()->isVisible());
    QVERIFY(window_->view()->overlayNames().contains(kModel));
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    const int withLines = whitePixels(window_->view()->renderToImage());
    window_->view()->setOverlayVisible(kModel, false);
    const int withoutLines = whitePixels(window_->view()->renderToImage());
    window_->view()->setOverlayVisible(kModel, true);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_ransac_lines.png"));
    QVERIFY2(withLines > withoutLines + 300, qPrintable(QStringLiteral("%1 vs %2").arg(withLines).arg(withoutLines)));

    // One model: distances through the colour map, unsigned for a line: 0 .. 3 t = 30 mm.
    typeInto(panel->editor("max_models"), 1);
    waitForPreview(panel);
    QVERIFY(bench->colourBar()->isVisible());
    QVERIFY(!table->isVisible());
    QCOMPARE(bench->colourBar()->rangeText(), QStringLiteral("0.0 … 30.0 mm"));
  }

  void cylinderOnABar() {
    wb::Workbench* bench = window_->workbench();
    QCOMPARE(int(bench->layers().size()), 2);  // the mesh without its table
    QVERIFY(bench->selectStage("ransac_cylinder"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("distance_mm", 0.5);
    panel->setValue("min_radius_mm", 3.0);
    panel->setValue("max_radius_mm", 10.0);
    panel->setValue("max_models", 1);
    waitForPreview(panel);
    const QString text = modelValues(*window_)->text();
    const auto m =
        QRegularExpression(QStringLiteral(R"(^Cylinder 1: radius ([0-9.]+) mm, axis (\([^)]*\)), through (\([^)]*\)))"))
            .match(text);
    QVERIFY2(m.hasMatch(), qPrintable(text));
    const double radius = m.captured(1).toDouble();
    const Eigen::Vector3d axis = vecOf(m.captured(2)), point = vecOf(m.captured(3));
    // One of the truth's bars: radius within 0.1 mm, axis within 1 degree and 0.3 mm.
    bool found = false;
    for (const auto& bar : truth_["bars"])
      found = found || (std::fabs(radius - 0.5 * bar["diameter_mm"].get<double>()) < 0.1 &&
                        angleDeg(axis, v3(bar["direction"])) < 1.0 &&
                        lineDistance(point, v3(bar["point"]), v3(bar["direction"])) < 0.3);
    QVERIFY2(found, qPrintable(text));

    // Signed distances (outside positive) over -3 t .. 3 t.
    QVERIFY(bench->colourBar()->isVisible());
    QCOMPARE(bench->colourBar()->rangeText(), QStringLiteral("-1.50 … 1.50 mm"));
    QVERIFY(window_->view()->overlayNames().contains(kModel));
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    const int withCylinder = whitePixels(window_->view()->renderToImage());
    window_->view()->setOverlayVisible(kModel, false);
    const int without = whitePixels(window_->view()->renderToImage());
    window_->view()->setOverlayVisible(kModel, true);
    QVERIFY2(withCylinder > without + 300, qPrintable(QStringLiteral("%1 vs %2").arg(withCylinder).arg(without)));
    // The stage panel scrolls: bring the colour bar and the fitted values into view for the screenshot.
    if (auto* scroll = bench->findChild<QScrollArea*>(QStringLiteral("stageScroll"))) {
      QCoreApplication::processEvents();  // the panel's new height (the values shown) reaches the scroll bar
      scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
    }
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_ransac_cylinder.png"));

    // Another stage: the model, its colour bar and its values go.
    QVERIFY(bench->selectStage("voxel_grid"));
    QVERIFY(!window_->view()->overlayNames().contains(kModel));
    QVERIFY(!bench->colourBar()->isVisible());
    QVERIFY(!modelValues(*window_)->isVisible());
  }

  // RANSAC cone on the block: the apex, axis and half-angle shown match the
  // truth within 3 sigma of the noise (0.09 mm; atan(0.09 / 12 mm opening
  // radius) = 0.43 deg), signed distances, the cone drawn in white.
  void coneOnABlock() {
    open(cone_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_cone"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("distance_mm", 0.15);
    waitForPreview(panel);
    const QString text = modelValues(*window_)->text();
    const auto m =
        QRegularExpression(
            QStringLiteral(
                R"(^Cone 1: half-angle ([0-9.]+)°, apex (\([^)]*\)), axis (\([^)]*\)), height ([0-9.]+) mm)"))
            .match(text);
    QVERIFY2(m.hasMatch(), qPrintable(text));
    QVERIFY2(std::fabs(m.captured(1).toDouble() - coneTruth_["half_angle_deg"].get<double>()) < 0.43, qPrintable(text));
    QVERIFY2((vecOf(m.captured(2)) - v3(coneTruth_["apex"])).norm() < 0.09, qPrintable(text));
    const Eigen::Vector3d axis = vecOf(m.captured(3));
    QVERIFY2(axis.dot(v3(coneTruth_["axis"])) > 0 && angleDeg(axis, v3(coneTruth_["axis"])) < 0.43, qPrintable(text));
    QVERIFY2(std::fabs(m.captured(4).toDouble() - coneTruth_["depth_mm"].get<double>()) < 0.5, qPrintable(text));

    QVERIFY(bench->colourBar()->isVisible());
    QCOMPARE(bench->colourBar()->rangeText(), QStringLiteral("-0.450 … 0.450 mm"));
    QVERIFY(window_->view()->overlayNames().contains(kModel));
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    // The cone is a lit, translucent surface (white only where it faces the
    // light): count the pixels it changes rather than the white ones.
    const QImage withCone = window_->view()->renderToImage().convertToFormat(QImage::Format_RGB32);
    window_->view()->setOverlayVisible(kModel, false);
    const QImage without = window_->view()->renderToImage().convertToFormat(QImage::Format_RGB32);
    window_->view()->setOverlayVisible(kModel, true);
    QCOMPARE(withCone.size(), without.size());
    int changed = 0;
    for (int y = 0; y < withCone.height(); ++y)
      for (int x = 0; x < withCone.width(); ++x) {
        const QRgb a = withCone.pixel(x, y), b = without.pixel(x, y);
        changed += std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                             std::abs(qBlue(a) - qBlue(b))}) > 40;
      }
    if (auto* scroll = bench->findChild<QScrollArea*>(QStringLiteral("stageScroll"))) {
      QCoreApplication::processEvents();  // the panel's new height (the values shown) reaches the scroll bar
      scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
    }
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_ransac_cone.png"));
    // The cone's opening (12 mm radius) spans a large part of the view: tens of thousands of pixels.
    QVERIFY2(changed > 20000, qPrintable(QString::number(changed)));
  }

  // The distance preview's colours: a 101 x 101 plate at z = 0 (1 mm grid,
  // the fitted plane), and beside it three 10 x 10 mm patches (0.5 mm grid)
  // at z = +1.5, -1.5 and +6 mm; threshold t = 1 mm, so the colour map spans
  // -3 .. 3 mm and the signed distances d = +-z (the sign of the fitted
  // normal's z) map to t = (d + 3) / 6: the plate 0.5, the patches 0.25 or
  // 0.75, and the far one an end of the map. The patches sit apart in y so
  // that no tilted plane through two of them holds more points than the
  // plate. The colour bar shows the same colour at the same distances.
  void distancePreviewColours() {
    auto cloud = std::make_shared<wb::Cloud>();
    for (int j = 0; j <= 100; ++j)
      for (int i = 0; i <= 100; ++i) cloud->points->push_back(pcl::PointXYZ(float(i), float(j), 0));
    struct Patch {
      double x0, y0, z;
    };
    const Patch patches[] = {{110, 20, 1.5}, {110, 70, -1.5}, {45, 110, 6.0}};
    for (const Patch& p : patches)
      for (int j = 0; j <= 20; ++j)
        for (int i = 0; i <= 20; ++i)
          cloud->points->push_back(pcl::PointXYZ(float(p.x0 + 0.5 * i), float(p.y0 + 0.5 * j), float(p.z)));
    cloud->points->width = std::uint32_t(cloud->points->size());
    cloud->points->height = 1;
    const QString path = dir_.filePath(QStringLiteral("plate_and_patches.pcd"));
    wb::writePcd(*cloud, path.toStdString());
    open(path);

    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_plane"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("distance_mm", 1.0);
    panel->setValue("max_models", 1);
    panel->setValue("keep", "inliers");
    waitForPreview(panel);
    QCOMPARE(counts(*window_)->property("inliers").toULongLong(), qulonglong(101 * 101));
    QVERIFY(bench->colourBar()->isVisible());
    QCOMPARE(bench->colourBar()->rangeText(), QStringLiteral("-3.00 … 3.00 mm"));
    const auto m =
        QRegularExpression(QStringLiteral(R"(^Plane: normal (\([^)]*\)))")).match(modelValues(*window_)->text());
    QVERIFY2(m.hasMatch(), qPrintable(modelValues(*window_)->text()));
    const Eigen::Vector3d normal = vecOf(m.captured(1));
    QVERIFY2(std::fabs(std::fabs(normal.z()) - 1) < 1e-3, qPrintable(m.captured(1)));
    const double sign = normal.z() > 0 ? 1 : -1;

    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    wb::CloudView* view = window_->view();
    view->setOverlayVisible(kModel, false);  // the plane's patch would tint the plate
    const QImage image = view->renderToImage();
    view->setOverlayVisible(kModel, true);
    const QImage bar = bench->colourBar()->grab().toImage();
    const int lineH = bench->colourBar()->fontMetrics().height(), margin = 6;  // ColourBar's layout
    auto barPixel = [&](double d) {
      const int x = margin + int(std::lround((d + 3) / 6 * (bar.width() - 2 * margin - 1)));
      return bar.pixelColor(x, lineH + 2 + lineH / 2);
    };
    struct Spot {
      Eigen::Vector3d at;
      double d;
    };
    std::vector<Spot> spots = {{Eigen::Vector3d(50, 50, 0), 0.0}};
    for (const Patch& p : patches) spots.push_back({Eigen::Vector3d(p.x0 + 5, p.y0 + 5, p.z), sign * p.z});
    for (const Spot& s : spots) {
      const double t = std::clamp((s.d + 3) / 6, 0.0, 1.0);
      const QColor expected = mapColour(t);
      // Quantised into 256 bins: at most half a bin (1/512 of the map, 1 colour level) off.
      const PixelsAround n = pixelsAround(image, imagePoint(*view, image, s.at), expected, 10, 3);
      QVERIFY2(n.matching >= 10 && n.matching >= 0.9 * n.saturated,
               qPrintable(QStringLiteral("d = %1 mm (%2): %3").arg(s.d).arg(expected.name(), describe(n))));
      if (t > 0 && t < 1) {
        const QColor b = barPixel(s.d);
        QVERIFY2(std::abs(b.red() - expected.red()) <= 6 && std::abs(b.green() - expected.green()) <= 6 &&
                     std::abs(b.blue() - expected.blue()) <= 6,
                 qPrintable(QStringLiteral("bar at %1 mm: %2, map %3").arg(s.d).arg(b.name(), expected.name())));
      }
    }
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_distance_colours.png"));
  }

  void clusterTableOfSeparatedPlates() {
    open(plates_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("euclidean_clusters"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("tolerance_mm", 2.0);
    panel->setValue("min_size", 100);
    waitForPreview(panel);
    QCOMPARE(counts(*window_)->property("clusters").toULongLong(), qulonglong(5));
    wb::ClusterTable* table = bench->clusterTable();
    QVERIFY(table->isVisible());
    QCOMPARE(table->rowCount(), 5);
    // Ids by size descending: the plates in the order made, 600 .. 200 points.
    for (int row = 0; row < 5; ++row) {
      const Plate& p = kPlates[row];
      QCOMPARE(table->item(row, wb::ClusterTable::IdColumn)->text(), QString::number(row));
      QCOMPARE(table->item(row, wb::ClusterTable::PointsColumn)->text(), QString::number(p.nx * kPlateNy));
      const QString centroid = QStringLiteral("%1, 9.5, 0.0").arg(double(p.x0) + (p.nx - 1) / 2.0, 0, 'f', 1);
      QCOMPARE(table->item(row, wb::ClusterTable::CentroidColumn)->text(), centroid);
      QCOMPARE(table->item(row, wb::ClusterTable::ExtentColumn)->text(),
               QStringLiteral("%1.0 × 19.0 × 0.0").arg(p.nx - 1));
    }
    QVERIFY(!bench->colourBar()->isVisible());

    // Each plate is drawn in the colour of its row's swatch, and the five differ.
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    wb::CloudView* view = window_->view();
    const QImage clustered = view->renderToImage();
    std::vector<QPoint> centres;
    std::vector<QColor> swatches;
    for (int row = 0; row < 5; ++row) {
      const Plate& p = kPlates[row];
      centres.push_back(
          imagePoint(*view, clustered, Eigen::Vector3d(p.x0 + (p.nx - 1) / 2.0, (kPlateNy - 1) / 2.0, 0)));
      const QIcon icon = table->item(row, wb::ClusterTable::IdColumn)->icon();
      swatches.push_back(icon.pixmap(icon.availableSizes().value(0, QSize(12, 12))).toImage().pixelColor(2, 2));
      for (int other = 0; other < row; ++other) QVERIFY(swatches[std::size_t(other)] != swatches.back());
      const PixelsAround n = pixelsAround(clustered, centres.back(), swatches.back());
      QVERIFY2(n.matching >= 10 && n.matching >= 0.9 * n.saturated,
               qPrintable(QStringLiteral("plate %1 (%2): %3").arg(row).arg(swatches.back().name(), describe(n))));
    }

    // Clicking a row highlights that cluster: the others turn dark grey.
    const int colouredBefore = wb::test::countPixels(clustered).coloured;
    const QRect cell = table->visualItemRect(table->item(0, wb::ClusterTable::PointsColumn));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
    QCOMPARE(table->highlighted(), 0);
    const QImage highlighted = view->renderToImage();
    const int colouredAfter = wb::test::countPixels(highlighted).coloured;
    const PixelsAround chosen = pixelsAround(highlighted, centres[0], swatches[0]);
    QVERIFY2(chosen.matching >= 10 && chosen.matching >= 0.9 * chosen.saturated, qPrintable(describe(chosen)));
    for (int row = 1; row < 5; ++row)
      QCOMPARE(pixelsAround(highlighted, centres[std::size_t(row)], swatches[std::size_t(row)]).saturated, 0);
    // Plate 0 holds 600 of the 2000 clustered points.
    QVERIFY2(colouredAfter > 0 && colouredAfter < colouredBefore * 0.6,
             qPrintable(QStringLiteral("%1 -> %2").arg(colouredBefore).arg(colouredAfter)));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_clusters.png"));
    // A second click clears the highlight.
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
    QCOMPARE(table->highlighted(), -1);
    QTRY_COMPARE(wb::test::countPixels(window_->view()->renderToImage()).coloured, colouredBefore);
  }

 private:
  void open(const QString& path) {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
  }

  // Waits until the preview of the panel's current values has landed.
  void waitForPreview(wb::StagePanel* panel) {
    wb::Workbench* bench = window_->workbench();
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && !counts(*window_)->text().isEmpty(), kTimeoutMs);
    QVERIFY2(!panel->property("statusIsError").toBool(), qPrintable(panel->statusText()));
  }

  QTemporaryDir dir_;
  QString mesh_, plates_, cone_;
  nlohmann::json truth_, coneTruth_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(WorkbenchModelsTest)
#include "test_workbench_models.moc"
