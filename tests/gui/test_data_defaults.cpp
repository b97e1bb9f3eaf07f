// Defaults that follow the data (issue 21 item 3), in the real MainWindow
// under Xvfb, driven by keys and mouse: the pass-through limits start at the
// scan's range of the chosen field (not at ±1e6 mm), follow a field change,
// keep what the user typed while the scan stays (another stage, another
// layer), follow a new scan and are not remembered across a restart; the
// crop box starts around the scan; the RANSAC threshold and its "Suggested"
// note belong to the scan they were made for (a new scan, the ×1000 scaling).
// Expected values are the hand-made grids' own ranges.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/params/stage_panel.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;

double value(const wb::StagePanel* panel, const char* key) { return panel->params()[key].get<double>(); }

// `v` is the limit `expected` rounded outwards by at most the spin box's 0.01 mm.
bool lowerLimitOf(double v, double expected) { return v <= expected + 1e-9 && v > expected - 0.011; }
bool upperLimitOf(double v, double expected) { return v >= expected - 1e-9 && v < expected + 0.011; }

}  // namespace

class DataDefaultsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    // Grid A: x 0..100, y 0..50, z = 0.2 x (0..20). Grid B: x 0..20, y 0..10, z = 0.5 x (0..10).
    gridA_ = dir_.filePath(QStringLiteral("a.pcd"));
    wb::writePcd(*wb::test::makeGrid(101, 51, 1.0f, 0.2f), gridA_.toStdString());
    gridB_ = dir_.filePath(QStringLiteral("b.pcd"));
    wb::writePcd(*wb::test::makeGrid(41, 21, 0.5f, 0.5f), gridB_.toStdString());
    // Grid A in metres: x 0..0.1 (the window offers to scale it).
    metres_ = dir_.filePath(QStringLiteral("metres.pcd"));
    wb::writePcd(*wb::test::makeGrid(101, 51, 0.001f, 0.2f), metres_.toStdString());
    window_ = std::make_unique<MainWindow>();
    window_->setShowErrorDialogs(false);
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanupTestCase() { window_.reset(); }

  void passThroughLimitsFollowTheData() {
    open(gridA_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("pass_through"));
    wb::StagePanel* panel = bench->currentPanel();
    QCOMPARE(QString::fromStdString(panel->params()["field"].get<std::string>()), QStringLiteral("z"));
    // z's range on grid A, not the declared ±1e6 mm.
    QVERIFY2(lowerLimitOf(value(panel, "min"), 0.0) && upperLimitOf(value(panel, "max"), 20.0),
             panel->params().dump().c_str());

    // The field x from its drop-down, by keys: the limits become x's range.
    chooseField(panel, 1);
    QTRY_COMPARE(QString::fromStdString(panel->params()["field"].get<std::string>()), QStringLiteral("x"));
    QVERIFY2(lowerLimitOf(value(panel, "min"), 0.0) && upperLimitOf(value(panel, "max"), 100.0),
             panel->params().dump().c_str());

    // Type 30 into the minimum: x >= 30 keeps 71 of the 101 columns.
    typeInto(panel, "min", QStringLiteral("30"));
    QCOMPARE(value(panel, "min"), 30.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTRY_COMPARE_WITH_TIMEOUT(counts()->property("kept").toULongLong(), qulonglong(71 * 51), kTimeoutMs);

    // The user's value stays while the scan does: another stage and back, an applied layer.
    QVERIFY(bench->selectStage("voxel_grid"));
    QVERIFY(bench->selectStage("pass_through"));
    QCOMPARE(value(panel, "min"), 30.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QVERIFY(bench->apply());
    QCOMPARE(int(bench->layers().size()), 2);
    QCOMPARE(value(panel, "min"), 30.0);

    // A new scan: its own range of the chosen field (x 0..20), not the 30 typed for grid A.
    open(gridB_);
    QCOMPARE(QString::fromStdString(panel->params()["field"].get<std::string>()), QStringLiteral("x"));
    QVERIFY2(lowerLimitOf(value(panel, "min"), 0.0) && upperLimitOf(value(panel, "max"), 20.0),
             panel->params().dump().c_str());
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTRY_COMPARE_WITH_TIMEOUT(counts()->property("kept").toULongLong(), qulonglong(41 * 21), kTimeoutMs);

    // Back to z: z's range on grid B (0..10), although the user typed a limit for x before.
    typeInto(panel, "max", QStringLiteral("15"));
    QCOMPARE(value(panel, "max"), 15.0);
    chooseField(panel, 3);
    QTRY_COMPARE(QString::fromStdString(panel->params()["field"].get<std::string>()), QStringLiteral("z"));
    QVERIFY2(lowerLimitOf(value(panel, "min"), 0.0) && upperLimitOf(value(panel, "max"), 10.0),
             panel->params().dump().c_str());
  }

  void limitsAreNotRememberedAcrossARestart() {
    // A persisting panel, as the window makes them: the field is remembered, the limits of the last scan are not.
    const wb::Stage* stage = wb::builtinStages().find("pass_through");
    QVERIFY(stage);
    {
      wb::StagePanel panel(stage->decl(), nullptr, true);
      panel.setValue("field", "intensity");
      panel.setValue("min", 30.0);
      panel.setValue("max", 40.0);
      QCOMPARE(value(&panel, "min"), 30.0);
    }
    wb::StagePanel again(stage->decl(), nullptr, true);
    QCOMPARE(QString::fromStdString(again.params()["field"].get<std::string>()), QStringLiteral("intensity"));
    const nlohmann::json defaults = stage->decl().defaults();
    QCOMPARE(value(&again, "min"), defaults["min"].get<double>());
    QCOMPARE(value(&again, "max"), defaults["max"].get<double>());
    again.setValue("field", "z");  // for the windows of the other tests
  }

  void cropBoxStartsAroundTheScan() {
    open(gridA_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("crop_box"));
    const nlohmann::json p = bench->currentPanel()->params();
    const double lo[3] = {0, 0, 0}, hi[3] = {100, 50, 20};
    for (int k = 0; k < 3; ++k) {
      QVERIFY2(lowerLimitOf(p["min"][k].get<double>(), lo[k]), p.dump().c_str());
      QVERIFY2(upperLimitOf(p["max"][k].get<double>(), hi[k]), p.dump().c_str());
    }
    // Every point is inside: the box starts as "keep all", to be narrowed.
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTRY_COMPARE_WITH_TIMEOUT(counts()->property("kept").toULongLong(), qulonglong(101 * 51), kTimeoutMs);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("crop_box_panel.png"));
  }

  void ransacThresholdBelongsToItsScan() {
    open(gridA_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("ransac_plane"));
    wb::StagePanel* panel = bench->currentPanel();
    const double declared = wb::builtinStages().find("ransac_plane")->decl().defaults()["distance_mm"].get<double>();
    QCOMPARE(value(panel, "distance_mm"), declared);
    typeInto(panel, "distance_mm", QStringLiteral("0.25"));
    QCOMPARE(value(panel, "distance_mm"), 0.25);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    // "Suggest threshold" on this exact plane finds no noise: its note is in the status line.
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("suggestButton")), Qt::LeftButton);
    QVERIFY(!panel->statusText().isEmpty());
    // Another scan: the declared threshold again and no note of grid A.
    open(gridB_);
    QCOMPARE(value(panel, "distance_mm"), declared);
    QVERIFY2(panel->statusText().isEmpty(), qPrintable(panel->statusText()));

    // A metre scan, the threshold set for it, then scaled ×1000: the threshold is the declared one again.
    open(metres_);
    typeInto(panel, "distance_mm", QStringLiteral("0.05"));
    QCOMPARE(value(panel, "distance_mm"), 0.05);
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    auto* scale = window_->findChild<QPushButton*>(QStringLiteral("scaleButton"));
    QVERIFY(scale && scale->isVisible());
    QTest::mouseClick(scale, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
    QCOMPARE(value(panel, "distance_mm"), declared);
  }

 private:
  QLabel* counts() { return window_->findChild<QLabel*>(QStringLiteral("previewCounts")); }

  void open(const QString& path) {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
  }

  // The Field's drop-down opened with its arrow, the `downs`-th field (x, y, z) taken by keys.
  void chooseField(wb::StagePanel* panel, int downs) {
    auto* edit = qobject_cast<QLineEdit*>(panel->editor("field"));
    QVERIFY(edit);
    edit->findChild<QAction*>(QStringLiteral("suggestions_field"))->trigger();
    QMenu* menu = nullptr;
    QTRY_VERIFY((menu = edit->findChild<QMenu*>(QStringLiteral("suggestionsMenu"))) && menu->isVisible());
    for (int k = 0; k < downs; ++k) QTest::keyClick(menu, Qt::Key_Down);
    QTest::keyClick(menu, Qt::Key_Return);
  }

  // Click into a spin box, select its text, type `text`, Enter.
  void typeInto(wb::StagePanel* panel, const char* key, const QString& text) {
    auto* spin = qobject_cast<QDoubleSpinBox*>(panel->editor(key));
    QVERIFY(spin);
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::mouseClick(spin, Qt::LeftButton, Qt::NoModifier, QPoint(spin->width() / 3, spin->height() / 2));
    QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Return);
  }

  QTemporaryDir dir_;
  QString gridA_, gridB_, metres_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(DataDefaultsTest)
#include "test_data_defaults.moc"
