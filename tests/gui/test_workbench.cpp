// The operator workbench in the real MainWindow under Xvfb: a pass-through
// handle dragged on the histogram (counts against a hand count of a grid,
// grey pixels where points are removed), a RANSAC threshold dragged and
// suggested (plate over a table 2 mm below), the distance histogram zoomed to
// a 0.06 mm band with points 5-75 mm off counted beyond it and "Show all
// distances" (issue 21 item 8), bad values in the status line, apply +
// undo/redo, and the recipe round trip GUI -> file -> weldbench-cli.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QCompleter>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QProgressBar>
#include <QProxyStyle>
#include <QPushButton>
#include <QScopeGuard>
#include <QSemaphore>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStyleOptionMenuItem>
#include <QTemporaryDir>
#include <QThreadPool>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/charts/histogram_widget.h"
#include "widgets/job_runner.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;
// The grid: x = i (0..100), y = j (0..50), z = 0.2 x, 1 mm spacing.
constexpr int kNx = 101, kNy = 51;
// The points of the post above the fine plate.
constexpr int kPost = 150;

QLabel* counts(MainWindow& w) { return w.findChild<QLabel*>(QStringLiteral("previewCounts")); }

// Pixels of the removed-point grey (110, 110, 110).
int greyPixels(const QImage& source) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - 110) <= 3 && std::abs(qGreen(p) - 110) <= 3 && std::abs(qBlue(p) - 110) <= 3) ++n;
    }
  return n;
}

void drag(QWidget* w, int fromX, int toX) {
  const int y = w->height() / 2;
  QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, QPoint(fromX, y));
  for (int k = 1; k <= 5; ++k) {
    QMouseEvent move(QEvent::MouseMove, QPointF(fromX + (toX - fromX) * k / 5, y), Qt::LeftButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(w, &move);
  }
  QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, QPoint(toX, y));
}

// Records how each menu item is drawn: a check box (NonExclusive) or a radio button (Exclusive).
class MenuItemRecorder : public QProxyStyle {
 public:
  QList<QStyleOptionMenuItem::CheckType> checkTypes;
  QStringList texts;
  void drawControl(ControlElement element, const QStyleOption* option, QPainter* painter,
                   const QWidget* widget) const override {
    if (element == CE_MenuItem)
      if (const auto* item = qstyleoption_cast<const QStyleOptionMenuItem*>(option)) {
        auto* self = const_cast<MenuItemRecorder*>(this);
        self->checkTypes << item->checkType;
        self->texts << item->text;
      }
    QProxyStyle::drawControl(element, option, painter, widget);
  }
};

}  // namespace

class WorkbenchTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));

    grid_ = dir_.filePath(QStringLiteral("grid.pcd"));
    wb::writePcd(*wb::test::makeGrid(kNx, kNy, 1.0f, 0.2f), grid_.toStdString());

    // A plate (z in {-0.1 .. 0.1}, 80 x 60 points) and a table 2 mm below it
    // beside the plate (x 80..119, 60 x 40 = 2400 points).
    auto cloud = std::make_shared<wb::Cloud>();
    for (int i = 0; i < 80; ++i)
      for (int j = 0; j < 60; ++j)
        cloud->points->push_back(pcl::PointXYZ(i, j, 0.05f * float((i * 7 + j * 3) % 5 - 2)));
    for (int i = 80; i < 120; ++i)
      for (int j = 0; j < 60; ++j) cloud->points->push_back(pcl::PointXYZ(i, j, -2.0f));
    cloud->points->width = std::uint32_t(cloud->points->size());
    cloud->points->height = 1;
    plate_ = dir_.filePath(QStringLiteral("plate.pcd"));
    wb::writePcd(*cloud, plate_.toStdString());

    // A fine plate, 80 x 60 points with a noise of |z| <= 0.03 mm (0.003 times the sum of two
    // patterns of 0 .. 10, less 10: a triangle as noise looks), and a post of 150 points 5 .. 75 mm above it.
    auto fine = std::make_shared<wb::Cloud>();
    for (int i = 0; i < 80; ++i)
      for (int j = 0; j < 60; ++j)
        fine->points->push_back(pcl::PointXYZ(i, j, 0.003f * float((i * 7 + j * 3) % 11 + (i * 3 + j * 5) % 11 - 10)));
    for (int k = 0; k < kPost; ++k) fine->points->push_back(pcl::PointXYZ(40, 70, 5.0f + 70.0f * k / (kPost - 1)));
    fine->points->width = std::uint32_t(fine->points->size());
    fine->points->height = 1;
    finePlate_ = dir_.filePath(QStringLiteral("fine_plate.pcd"));
    wb::writePcd(*fine, finePlate_.toStdString());

    auto two = std::make_shared<wb::Cloud>();
    two->points->push_back(pcl::PointXYZ(0, 0, 0));
    two->points->push_back(pcl::PointXYZ(1, 0, 0));
    two->points->width = 2;
    two->points->height = 1;
    two_ = dir_.filePath(QStringLiteral("two.pcd"));
    wb::writePcd(*two, two_.toStdString());

    window_ = std::make_unique<MainWindow>();
    window_->setShowErrorDialogs(false);
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanupTestCase() { window_.reset(); }

  void panelIsGeneratedFromTheDeclaration() {
    const wb::Stage* stage = wb::builtinStages().find("ransac_plane");
    QVERIFY(stage);
    wb::StagePanel panel(stage->decl(), nullptr, false);
    // One editor per declared parameter, of the declared kind.
    QVERIFY(qobject_cast<QDoubleSpinBox*>(panel.editor("distance_mm")));
    QCOMPARE(qobject_cast<QDoubleSpinBox*>(panel.editor("distance_mm"))->suffix(), QStringLiteral(" mm"));
    QVERIFY(panel.slider("distance_mm"));
    QVERIFY(qobject_cast<QSpinBox*>(panel.editor("max_iterations")));
    QVERIFY(qobject_cast<QComboBox*>(panel.editor("keep")));
    QCOMPARE(qobject_cast<QComboBox*>(panel.editor("keep"))->count(), 2);
    // A Vector3: a spin box per component (issue 21 item 10), its value the declared default.
    QCOMPARE(panel.editor("viewpoint")->findChildren<QDoubleSpinBox*>().size(), 3);
    QCOMPARE(panel.params()["distance_mm"].get<double>(), 1.0);  // the declared default
    QSignalSpy changed(&panel, &wb::StagePanel::paramsChanged);
    panel.setValue("distance_mm", 2.5);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(QJsonDocument::fromJson(changed.at(0).at(0).toString().toUtf8()).object().value("distance_mm").toDouble(),
             2.5);
    // 0 is outside (0, 1000]: one message in the status line, the last valid set stays.
    panel.setValue("distance_mm", 0.0);
    QVERIFY(!panel.isValid());
    QVERIFY2(panel.statusText().contains(QStringLiteral("distance_mm")), qPrintable(panel.statusText()));
    QCOMPARE(panel.params()["distance_mm"].get<double>(), 2.5);
    // A value of the wrong type (a hand-edited session) is refused with a message, not dropped silently.
    panel.setValue("distance_mm", 1.5);
    panel.setParams({{"distance_mm", "abc"}});
    QCOMPARE(panel.params()["distance_mm"].get<double>(), 1.5);
    QVERIFY2(panel.statusText().contains(QStringLiteral("\"abc\"")), qPrintable(panel.statusText()));
  }

  void valuesPersist() {
    const wb::Stage* stage = wb::builtinStages().find("voxel_grid");
    QVERIFY(stage);
    const std::string key = stage->decl().params.front().key;
    {
      wb::StagePanel panel(stage->decl(), nullptr, true);
      panel.setValue(key, 3.0);
    }
    wb::StagePanel again(stage->decl(), nullptr, true);
    QCOMPARE(again.params()[key].get<double>(), 3.0);
  }

  void passThroughHandleDrag() {
    open(grid_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("pass_through"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("field", "z");
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), qulonglong(kNx * kNy), kTimeoutMs);
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    const int greyBefore = greyPixels(window_->view()->renderToImage());

    // The limits start at the grid's z range, 0 .. 0.2 (kNx - 1) mm, rounded outwards to the
    // spin box's 0.01 mm (issue 21 item 3), not at the declared ±1e6 mm.
    const double zTop = 0.2 * (kNx - 1);
    QVERIFY2(panel->params()["min"].get<double>() <= 0 && panel->params()["min"].get<double>() > -0.011,
             panel->params().dump().c_str());
    QVERIFY2(panel->params()["max"].get<double>() >= zTop - 1e-6 && panel->params()["max"].get<double>() < zTop + 0.011,
             panel->params().dump().c_str());
    // Drag the min handle to z = 8 mm.
    wb::HistogramWidget* histogram = bench->histogram();
    drag(histogram, histogram->xOf(panel->params()["min"].get<double>()), histogram->xOf(8.0));
    const double lo = panel->params()["min"].get<double>();
    QVERIFY2(std::fabs(lo - 8.0) < 0.5, qPrintable(QString::number(lo)));
    QCOMPARE(histogram->rangeLo(), lo);
    // Hand count: the grid's z = 0.2 i (as the float the grid was made with) >= lo.
    qulonglong expected = 0;
    for (int i = 0; i < kNx; ++i)
      if (0.2f * 1.0f * float(i) >= float(lo)) expected += kNy;
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), expected, kTimeoutMs);
    QCOMPARE(counts(*window_)->property("removed").toULongLong(), qulonglong(kNx * kNy) - expected);
    QVERIFY(counts(*window_)->text().contains(QStringLiteral(" ms")));
    // Removed points are drawn grey, a large part of the view now.
    const QImage image = window_->view()->renderToImage();
    const int greyAfter = greyPixels(image);
    QVERIFY2(greyAfter > greyBefore + 1000, qPrintable(QStringLiteral("%1 -> %2").arg(greyBefore).arg(greyAfter)));
    // The points were not re-uploaded: the same cloud is shown.
    QCOMPARE(window_->view()->pointCount(), std::size_t(kNx * kNy));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_histogram.png"));
  }

  void fieldIsPickedFromTheCloudsFields() {
    open(grid_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("pass_through"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("field", "z");
    // The grid was opened again: its limits start at its z range (issue 21 item 3); cut at 8 mm.
    const double minOnZ = 8.0;
    panel->setValue("min", minOnZ);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    const qulonglong keptOnZ = counts(*window_)->property("kept").toULongLong();
    QVERIFY(keptOnZ < qulonglong(kNx * kNy));
    auto* edit = qobject_cast<QLineEdit*>(panel->editor("field"));
    QVERIFY(edit && edit->completer());
    // The drop-down lists the cloud's own fields (the grid has x, y, z only).
    QStringList offered;
    for (int i = 0; i < edit->completer()->model()->rowCount(); ++i)
      offered << edit->completer()->model()->index(i, 0).data().toString();
    QCOMPARE(offered, QStringList({QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")}));
    // Open the list with the arrow and take "y" with the keyboard.
    edit->findChild<QAction*>(QStringLiteral("suggestions_field"))->trigger();
    QMenu* menu = nullptr;
    QTRY_VERIFY((menu = edit->findChild<QMenu*>(QStringLiteral("suggestionsMenu"))) && menu->isVisible());
    QCOMPARE(menu->actions().size(), 3);
    QVERIFY(menu->actions().at(2)->isChecked());  // the current field, z
    // One field of the list: drawn as radio buttons (an exclusive choice), not as check boxes.
    {
      MenuItemRecorder recorder;
      menu->setStyle(&recorder);
      const auto restore = qScopeGuard([menu] { menu->setStyle(nullptr); });
      menu->repaint();
      const QStringList fields{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
      QTRY_VERIFY(
          std::all_of(fields.begin(), fields.end(), [&](const QString& f) { return recorder.texts.contains(f); }));
      QVERIFY(!recorder.checkTypes.isEmpty());
      for (const auto type : recorder.checkTypes) QCOMPARE(type, QStyleOptionMenuItem::Exclusive);
    }
    QTest::keyClick(menu, Qt::Key_Down);
    QTest::keyClick(menu, Qt::Key_Down);
    QTest::keyClick(menu, Qt::Key_Return);
    QTRY_COMPARE(QString::fromStdString(panel->params()["field"].get<std::string>()), QStringLiteral("y"));
    // The histogram now shows y: the grid's y runs over 0 .. kNy - 1 = 50 mm, the axis
    // 5 % beyond (z would end at 0.2 (kNx - 1) = 20 mm).
    QTRY_VERIFY(bench->histogram()->axisMax() >= kNy - 1 && bench->histogram()->axisMax() <= 1.1 * (kNy - 1));
    // Back to z, with its preview shown: z's limits start again at its range (issue 21 item 3), so every point is
    // kept. Then 8 mm again for the tests after this one.
    panel->setValue("field", "z");
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && bench->histogram()->axisMax() < 0.3 * kNx, kTimeoutMs);
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), qulonglong(kNx * kNy), kTimeoutMs);
    panel->setValue("min", minOnZ);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), keptOnZ, kTimeoutMs);
  }

  void applyUndoRedoAndRecipeRoundTrip() {
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("pass_through"));
    const qulonglong kept = counts(*window_)->property("kept").toULongLong();
    QVERIFY(kept > 0 && kept < qulonglong(kNx * kNy));
    QVERIFY(bench->apply());
    QCOMPARE(int(bench->layers().size()), 2);
    QCOMPARE(window_->view()->pointCount(), std::size_t(kept));
    // Shortcuts fire only in the active window.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QCOMPARE(window_->findChild<QAction*>(QStringLiteral("undoAction"))->shortcut(),
             QKeySequence(QStringLiteral("Ctrl+Z")));
    QCOMPARE(window_->findChild<QAction*>(QStringLiteral("redoAction"))->shortcut(),
             QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(int(bench->layers().size()), 1);
    QCOMPARE(window_->view()->pointCount(), std::size_t(kNx * kNy));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(int(bench->layers().size()), 2);
    QCOMPARE(window_->view()->pointCount(), std::size_t(kept));

    // Two more applies: a second pass-through on x, then a voxel grid of 2 mm.
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("field", "x");
    panel->setValue("min", 10.0);
    panel->setValue("max", 90.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QVERIFY(bench->apply());
    QVERIFY(bench->selectStage("voxel_grid"));
    bench->currentPanel()->setValue(bench->currentPanel()->decl().params.front().key, 2.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && !counts(*window_)->text().isEmpty(), kTimeoutMs);
    QVERIFY(bench->apply());
    QCOMPARE(int(bench->layers().size()), 4);
    QCOMPARE(bench->layers().back().recipe.size(), std::size_t(3));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_layers.png"));

    const QString recipe = dir_.filePath(QStringLiteral("recipe.json"));
    QVERIFY(bench->saveRecipeTo(recipe));
    const QString out = dir_.filePath(QStringLiteral("out.pcd"));
    QProcess cli;
    cli.start(QStringLiteral(WB_CLI_PATH), {QStringLiteral("filter"), grid_, QStringLiteral("--recipe"), recipe,
                                            QStringLiteral("-o"), out, QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY(cli.waitForFinished(kTimeoutMs));
    QCOMPARE(cli.exitCode(), 0);
    const QJsonObject j = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
    QCOMPARE(qulonglong(j.value("points_out").toDouble()), qulonglong(bench->layers().back().cloud->size()));

    // Undo all three applies: back to the scan alone.
    for (int k = 0; k < 3; ++k) window_->undoStack()->undo();
    QCOMPARE(int(bench->layers().size()), 1);
    QCOMPARE(window_->view()->pointCount(), std::size_t(kNx * kNy));
  }

  void ransacThresholdDragAndSuggest() {
    open(plate_);
    const qulonglong plate = 80 * 60, table = 40 * 60;
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_plane"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("distance_mm", 0.5);
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("inliers").toULongLong(), plate, kTimeoutMs);

    // Drag the +threshold line out to about 3 mm: the table is within it. The axis spans
    // ±4 x 0.5 = ±2 mm, so the first drag ends at its edge; on release the axis zooms out
    // to ±4 t and the second drag reaches 3 mm.
    wb::HistogramWidget* histogram = bench->histogram();
    QTRY_VERIFY_WITH_TIMEOUT(!histogram->bins().empty(), kTimeoutMs);
    QCOMPARE(histogram->axisMax(), 2.0);
    drag(histogram, histogram->xOf(0.5), histogram->xOf(2.0));
    const double edge = panel->params()["distance_mm"].get<double>();
    QVERIFY2(std::fabs(edge - 2.0) < 0.05, qPrintable(QString::number(edge)));
    QCOMPARE(histogram->axisMax(), 4 * edge);
    drag(histogram, histogram->xOf(edge), histogram->xOf(3.0));
    const double t = panel->params()["distance_mm"].get<double>();
    QVERIFY2(t > 2.05, qPrintable(QString::number(t)));
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("inliers").toULongLong(), plate + table, kTimeoutMs);

    // Back to a tight threshold, then "suggest": the noise of the plate (|z| <= 0.1) and the valley before the table.
    panel->setValue("distance_mm", 0.3);
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("inliers").toULongLong(), plate, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    window_->findChild<QPushButton*>(QStringLiteral("suggestButton"))->click();
    const double suggested = panel->params()["distance_mm"].get<double>();
    QVERIFY2(suggested > 0.1 && suggested < 2.0, qPrintable(QString::number(suggested)));
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("inliers").toULongLong(), plate, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    // The suggestion's note outlives the preview it triggered.
    QVERIFY2(panel->statusText().startsWith(QStringLiteral("Suggested")), qPrintable(panel->statusText()));
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    const wb::test::PixelCounts c = wb::test::countPixels(window_->view()->renderToImage());
    QVERIFY2(c.coloured > 1000, qPrintable(QString::number(c.coloured)));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_ransac.png"));

    // A threshold of 0: one message in the status line, no dialog.
    panel->setValue("distance_mm", 0.0);
    QVERIFY(!panel->isValid());
    QVERIFY(panel->statusText().contains(QStringLiteral("distance_mm")));
    QVERIFY(window_->findChildren<QMessageBox*>().isEmpty() || !window_->findChild<QMessageBox*>()->isVisible());
    panel->setValue("distance_mm", 0.5);
    QVERIFY(panel->isValid());
  }

  void ransacHistogramZoomsToTheBand() {
    open(finePlate_);
    const qulonglong plate = 80 * 60;
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_plane"));
    wb::StagePanel* panel = bench->currentPanel();
    auto* spin = qobject_cast<QDoubleSpinBox*>(panel->editor("distance_mm"));
    QVERIFY(spin);
    // The threshold typed as a hand does: click, select all, 0.06, Return.
    QTest::mouseClick(spin->childAt(spin->rect().center()), Qt::LeftButton);
    QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(spin, QStringLiteral("0.06"));
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(panel->params()["distance_mm"].get<double>(), 0.06);
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("inliers").toULongLong(), plate, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);

    // The axis spans the band: ±4 x 0.06 = ±0.24 mm, not the post's 75 mm. The plate's
    // points (|z| <= 0.03) are on it, the post's 150 (5 mm and more off) counted beyond.
    wb::HistogramWidget* histogram = bench->histogram();
    QTRY_VERIFY_WITH_TIMEOUT(!histogram->bins().empty(), kTimeoutMs);
    QCOMPARE(histogram->axisMin(), -0.24);
    QCOMPARE(histogram->axisMax(), 0.24);
    QCOMPARE(histogram->outsideCount(), std::size_t(kPost));
    int onAxis = 0;
    for (int b : histogram->bins()) onAxis += b;
    QCOMPARE(onAxis, int(plate));
    QVERIFY2(histogram->outsideText().startsWith(QStringLiteral("150 point")) &&
                 histogram->outsideText().contains(QStringLiteral("±0.24 mm")),
             qPrintable(histogram->outsideText()));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_ransac_band.png"));

    // "Show all distances", clicked: the axis spans the post (75 mm and 5 % more), nothing is beyond it.
    auto* showAll = window_->findChild<QCheckBox*>(QStringLiteral("showAllDistances"));
    QVERIFY(showAll && showAll->isVisible() && !showAll->isChecked());
    QTest::mouseClick(showAll, Qt::LeftButton, Qt::NoModifier, QPoint(8, showAll->height() / 2));
    QVERIFY(showAll->isChecked());
    QVERIFY2(histogram->axisMax() >= 75.0 && histogram->axisMax() <= 1.06 * 75.0,
             qPrintable(QString::number(histogram->axisMax())));
    QCOMPARE(histogram->outsideCount(), std::size_t(0));
    QVERIFY(histogram->outsideText().isEmpty());
    QTest::mouseClick(showAll, Qt::LeftButton, Qt::NoModifier, QPoint(8, showAll->height() / 2));
    QVERIFY(!showAll->isChecked());
    QCOMPARE(histogram->axisMax(), 0.24);

    // The arrow key on the threshold: 0.06 -> 0.065 (a 1-2-5 step of a tenth of it), the band follows.
    QTest::keyClick(spin, Qt::Key_Up);
    QCOMPARE(panel->params()["distance_mm"].get<double>(), 0.065);
    QCOMPARE(histogram->axisMax(), 4 * 0.065);

    // The +threshold line dragged to 0.2 mm: the axis stays while dragging, then spans ±4 t.
    drag(histogram, histogram->xOf(0.065), histogram->xOf(0.2));
    const double t = panel->params()["distance_mm"].get<double>();
    QVERIFY2(std::fabs(t - 0.2) < 0.01, qPrintable(QString::number(t)));
    QCOMPARE(histogram->axisMax(), 4 * t);
    QCOMPARE(histogram->outsideCount(), std::size_t(kPost));
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("inliers").toULongLong(), plate, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);

    // A slow drag: the preview of the new threshold finishes while the button is still down;
    // the axis stays under the mouse (±0.8 mm) until the release, then spans ±4 x 0.1.
    const double axis = histogram->axisMax();
    const int y = histogram->height() / 2;
    QTest::mousePress(histogram, Qt::LeftButton, Qt::NoModifier, QPoint(histogram->xOf(t), y));
    QMouseEvent move(QEvent::MouseMove, QPointF(histogram->xOf(0.1), y), Qt::LeftButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(histogram, &move);
    const double held = panel->params()["distance_mm"].get<double>();
    QVERIFY2(std::fabs(held - 0.1) < 0.01, qPrintable(QString::number(held)));
    QSignalSpy previewed(bench, &wb::Workbench::previewFinished);
    QTRY_VERIFY_WITH_TIMEOUT(previewed.count() > 0 && !bench->previewBusy(), kTimeoutMs);
    QCOMPARE(histogram->axisMax(), axis);
    QTest::mouseRelease(histogram, Qt::LeftButton, Qt::NoModifier, QPoint(histogram->xOf(0.1), y));
    QCOMPARE(histogram->axisMax(), 4 * panel->params()["distance_mm"].get<double>());
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
  }

  void badInputShowsInTheStatusLine() {
    open(two_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_plane"));
    wb::StagePanel* panel = bench->currentPanel();
    QTRY_VERIFY_WITH_TIMEOUT(panel->property("dummy").isNull() && !bench->previewBusy() &&
                                 panel->statusText().contains(QStringLiteral("ransac_plane")),
                             kTimeoutMs);
    // An empty result: a pass-through that keeps nothing says so, apply refuses.
    QVERIFY(bench->selectStage("pass_through"));
    bench->currentPanel()->setValue("field", "z");
    bench->currentPanel()->setValue("min", 5.0);
    bench->currentPanel()->setValue("max", 6.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && counts(*window_)->property("kept").toULongLong() == 0 &&
                                 !counts(*window_)->text().isEmpty(),
                             kTimeoutMs);
    QVERIFY(bench->currentPanel()->statusText().contains(QStringLiteral("empty")));
    QVERIFY(!bench->apply());
    QCOMPARE(int(bench->layers().size()), 1);
  }

  void voxelPreviewCountsThenApplyMakesCentroids() {
    open(grid_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("voxel_grid"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("leaf_mm", 2.0);
    // Hand count: the grid's points (i, j, 0.2 i), i < 101, j < 51, in 2 mm voxels: x pairs
    // i = 2a, 2a + 1 (51 of them), y pairs (26); both points of an x pair share z's
    // voxel (0.1 i = 0.2a and 0.2a + 0.1 have the same floor): 51 x 26 voxels.
    const qulonglong voxels = 51 * 26;
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), voxels, kTimeoutMs);
    QVERIFY(!counts(*window_)->property("removed").isValid());
    QVERIFY2(counts(*window_)->text().startsWith(QStringLiteral("5,151 points in, 1,326 out")),
             qPrintable(counts(*window_)->text()));
    // The centroids, made behind the counts, are what apply takes.
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("applyButton")), Qt::LeftButton);
    QCOMPARE(int(bench->layers().size()), 2);
    const wb::Cloud& made = *bench->layers().back().cloud;
    QCOMPARE(made.size(), std::size_t(voxels));
    // PCL's order, x fastest: first the voxel of (0, 0, 0), (0, 1, 0), (1, 0, 0.2), (1, 1, 0.2).
    QVERIFY(std::fabs((*made.points)[0].x - 0.5f) < 1e-4f && std::fabs((*made.points)[0].y - 0.5f) < 1e-4f &&
            std::fabs((*made.points)[0].z - 0.1f) < 1e-4f);
    QCOMPARE(window_->view()->pointCount(), std::size_t(voxels));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("workbench_voxel_applied.png"));
    window_->undoStack()->undo();
    QCOMPARE(int(bench->layers().size()), 1);
  }

  // Issue 21 item 5: a preview that takes long shows a progress bar and Cancel, its stale counts are
  // greyed at once, another stage's counts are cleared at once, and a cancelled preview lands nothing.
  void previewShowsItsWorkAndCancels() {
    open(grid_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("statistical_outlier"));
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QLabel* label = counts(*window_);
    QTRY_VERIFY(label->text().startsWith(QStringLiteral("Kept")));
    auto* row = window_->findChild<QWidget*>(QStringLiteral("previewBusyRow"));
    QVERIFY(row && !row->isVisible());

    // Every worker of the pool held: the next preview waits as a long one would (no clock involved).
    QThreadPool& pool = wb::JobRunner::pool();
    const int workers = pool.maxThreadCount();
    QSemaphore holding, release;
    for (int k = 0; k < workers; ++k)
      pool.start([&holding, &release] {
        holding.release();
        release.acquire();
      });
    auto unhold = qScopeGuard([&release, workers] { release.release(workers); });
    QTRY_COMPARE(holding.available(), workers);

    // A changed value: the counts shown are of the values before, greyed until the new ones come.
    bench->currentPanel()->setValue("k", bench->currentPanel()->params()["k"].get<int>() + 1);
    QTRY_VERIFY(bench->previewBusy() && !label->isEnabled());
    QVERIFY(label->text().startsWith(QStringLiteral("Kept")));
    // Another stage chosen in the list: SOR's counts go at once.
    auto* combo = window_->findChild<QComboBox*>(QStringLiteral("stageCombo"));
    combo->setCurrentIndex(combo->findData(QStringLiteral("radius_outlier")));
    QVERIFY2(label->text().isEmpty(), qPrintable(label->text()));
    // The preview still runs: its progress bar and Cancel appear.
    QTRY_VERIFY_WITH_TIMEOUT(row->isVisible(), kTimeoutMs);
    QVERIFY(window_->findChild<QProgressBar*>(QStringLiteral("previewProgress"))->isVisible());
    auto* cancel = window_->findChild<QPushButton*>(QStringLiteral("cancelPreviewButton"));
    QVERIFY(cancel->isVisible() && cancel->isEnabled());
    QTest::mouseClick(cancel, Qt::LeftButton);
    QVERIFY(!row->isVisible());
    QVERIFY2(label->text().contains(QStringLiteral("cancelled")), qPrintable(label->text()));
    QVERIFY(label->isEnabled());
    QVERIFY(!bench->apply());  // nothing to apply from a cancelled preview

    // The pool free again: the cancelled job winds down and lands nothing.
    unhold.dismiss();
    release.release(workers);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTest::qWait(2 * wb::Workbench::kPreviewDelayMs);
    QVERIFY2(label->text().contains(QStringLiteral("cancelled")), qPrintable(label->text()));
    // A value changed runs the preview again.
    bench->currentPanel()->setValue("min_neighbors", 1);
    QTRY_VERIFY_WITH_TIMEOUT(label->text().startsWith(QStringLiteral("Kept")), kTimeoutMs);
    QVERIFY(!row->isVisible());
  }

 private:
  void open(const QString& path) {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
  }

  QTemporaryDir dir_;
  QString grid_, plate_, finePlate_, two_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(WorkbenchTest)
#include "test_workbench.moc"
