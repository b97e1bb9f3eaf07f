// Issue 21's leftovers, the GUI as a new user finds it, in the real
// MainWindow under Xvfb and driven by mouse and keys.
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeWidget>
#include <QtTest>
#include <cmath>

#include "algorithms/io/cloud_io.h"
#include "app/gui/layer_tree.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;
// The grid: x = i (0..100), y = j (0..50), z = 0.2 x, 1 mm spacing.
constexpr int kNx = 101, kNy = 51;

QLabel* counts(MainWindow& w) { return w.findChild<QLabel*>(QStringLiteral("previewCounts")); }

bool sameCamera(const wb::CameraState& a, const wb::CameraState& b) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(a.position[k] - b.position[k]) > 1e-6 || std::abs(a.focalPoint[k] - b.focalPoint[k]) > 1e-6 ||
        std::abs(a.viewUp[k] - b.viewUp[k]) > 1e-6)
      return false;
  return a.parallel == b.parallel && std::abs(a.parallelScale - b.parallelScale) < 1e-6;
}

// Pixels of the removed points' grey (110, 110, 110) and of clear colours (the kept points).
struct Shares {
  int grey = 0, coloured = 0;
};
Shares shares(const QImage& source) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  Shares s;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - 110) <= 3 && std::abs(qGreen(p) - 110) <= 3 && std::abs(qBlue(p) - 110) <= 3) ++s.grey;
      if (std::max({qRed(p), qGreen(p), qBlue(p)}) - std::min({qRed(p), qGreen(p), qBlue(p)}) > 60) ++s.coloured;
    }
  return s;
}

// A click where a hand would click: on whatever widget is at `pos` of `w`.
void clickAt(QWidget* w, const QPoint& pos) {
  QWidget* target = w->childAt(pos);
  if (!target) target = w;
  QTest::mouseClick(target, Qt::LeftButton, Qt::NoModifier, target->mapFrom(w, pos));
}

// A left drag with the mouse, in steps.
void drag(QWidget* w, const QPoint& from, const QPoint& to) {
  QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, from);
  for (int k = 1; k <= 6; ++k) {
    QMouseEvent move(QEvent::MouseMove, QPointF(from + (to - from) * k / 6), Qt::LeftButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(w, &move);
  }
  QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, to);
}

}  // namespace

class FirstUseTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    grid_ = dir_.filePath(QStringLiteral("grid.pcd"));
    wb::writePcd(*wb::test::makeGrid(kNx, kNy, 1.0f, 0.2f), grid_.toStdString());
    window_ = std::make_unique<MainWindow>();
    window_->setShowErrorDialogs(false);
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }

  void cleanupTestCase() { window_.reset(); }

  // Item 4: every Apply reset the camera (and lost "look along the normal").
  void applyUndoRedoAndLayerChoiceKeepTheCamera() {
    open(grid_);
    wb::Workbench* bench = window_->workbench();
    wb::CloudView* view = window_->view();
    // The user turns the view with the mouse.
    const QPoint from(view->width() / 2, view->height() / 2);
    drag(view, from, from + QPoint(60, 35));
    view->renderToImage();
    const wb::CameraState turned = view->camera();
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    QVERIFY2(!sameCamera(view->camera(), turned), "the drag did not turn the view");
    view->setCamera(turned);

    selectStage("pass_through");
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("field", "x");
    panel->setValue("min", 10.0);
    panel->setValue("max", 60.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && !counts(*window_)->text().isEmpty(), kTimeoutMs);
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("applyButton")), Qt::LeftButton);
    QCOMPARE(int(bench->layers().size()), 2);
    QCOMPARE(view->pointCount(), std::size_t(51 * kNy));  // x 10..60
    QVERIFY2(sameCamera(view->camera(), turned), "Apply moved the camera");

    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(int(bench->layers().size()), 1);
    QCOMPARE(view->pointCount(), std::size_t(kNx * kNy));
    QVERIFY2(sameCamera(view->camera(), turned), "Undo moved the camera");
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(int(bench->layers().size()), 2);
    QVERIFY2(sameCamera(view->camera(), turned), "Redo moved the camera");

    // The scan's layer clicked in the layer tree.
    QTreeWidget* tree = bench->layerTree()->tree();
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier,
                      tree->visualItemRect(bench->layerTree()->itemOf(0)).center());
    QCOMPARE(bench->shownLayer(), 0);
    QCOMPARE(view->pointCount(), std::size_t(kNx * kNy));
    QVERIFY2(sameCamera(view->camera(), turned), "choosing a layer moved the camera");
  }

  // Item 4: the first click on Apply after a field chosen from the list was lost:
  // the preview of the new field was still on its way, and Apply refused.
  void firstApplyClickAfterChoosingAFieldApplies() {
    open(grid_);
    wb::Workbench* bench = window_->workbench();
    selectStage("pass_through");
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("field", "z");
    panel->setValue("min", -1000.0);
    panel->setValue("max", 30.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && !counts(*window_)->text().isEmpty(), kTimeoutMs);
    auto* edit = qobject_cast<QLineEdit*>(panel->editor("field"));
    QVERIFY(edit);
    // A click into the field first (to see what it takes), then the arrow at its end.
    QTest::mouseClick(edit, Qt::LeftButton, Qt::NoModifier, QPoint(10, edit->height() / 2));
    QToolButton* arrow = nullptr;
    for (QToolButton* b : edit->findChildren<QToolButton*>())
      if (b->defaultAction() && b->defaultAction()->objectName() == QLatin1String("suggestions_field")) arrow = b;
    QVERIFY(arrow && arrow->isVisible());
    QTest::mouseClick(arrow, Qt::LeftButton);
    QMenu* menu = nullptr;
    QTRY_VERIFY((menu = edit->findChild<QMenu*>(QStringLiteral("suggestionsMenu"))) && menu->isVisible());
    QAction* y = nullptr;
    for (QAction* a : menu->actions())
      if (a->text() == QLatin1String("y")) y = a;
    QVERIFY(y);
    QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier, menu->actionGeometry(y).center());
    QCOMPARE(QString::fromStdString(panel->params()["field"].get<std::string>()), QStringLiteral("y"));
    // Straight on to Apply, as a hand does: the preview of y has not landed yet
    // (the counts still show z's).
    QVERIFY(bench->previewBusy());
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("applyButton")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && !bench->applyPending(), kTimeoutMs);
    QVERIFY2(!panel->property("statusIsError").toBool(), qPrintable(panel->statusText()));
    QCOMPARE(int(bench->layers().size()), 2);
    const wb::Layer& layer = bench->layers().back();
    QCOMPARE(QString::fromStdString(layer.recipe.back().params["field"].get<std::string>()), QStringLiteral("y"));
    // The limits start at y's range when the field becomes y (issue 21 item 3): 0 .. kNy - 1, every row.
    QVERIFY2(layer.recipe.back().params["min"].get<double>() <= 0 &&
                 layer.recipe.back().params["max"].get<double>() >= kNy - 1,
             layer.recipe.back().params.dump().c_str());
    QCOMPARE(layer.cloud->size(), std::size_t(kNx * kNy));
  }

  // Item 4: the dock's float button sat right above the scroll bar's arrow,
  // and one click meant for the arrow undocked the panel.
  void aClickAtTheTopOfTheScrollBarDoesNotFloatTheDock() {
    open(grid_);
    auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("workbenchDock"));
    QVERIFY(dock && !dock->isFloating());
    // The workbench scrolls its stage panel itself (the dock holds the workbench, issue 21 item 6).
    auto* scroll = dock->findChild<QScrollArea*>(QStringLiteral("stageScroll"));
    QVERIFY(scroll);
    // A window short enough that the panel scrolls.
    window_->resize(1500, 600);
    QTRY_VERIFY(scroll->verticalScrollBar()->isVisible());
    QScrollBar* bar = scroll->verticalScrollBar();
    const QPoint barTop = bar->mapTo(dock, QPoint(bar->width() / 2, 0));
    // The title bar's right end, just above the bar: where the float button was.
    const QPoint title(barTop.x(), scroll->mapTo(dock, QPoint()).y() / 2);
    auto* floatButton = dock->findChild<QAbstractButton*>(QStringLiteral("qt_dockwidget_floatbutton"));
    QVERIFY(!floatButton || !floatButton->isVisible());
    clickAt(dock, title);
    QVERIFY2(!dock->isFloating(), "a click at the top of the dock, over the scroll bar, undocked it");
    QTest::mouseDClick(dock, Qt::LeftButton, Qt::NoModifier, QPoint(dock->width() / 3, title.y()));
    QTest::qWait(50);  // a dock floats on the double click's release, in an event of its own
    QVERIFY2(!dock->isFloating(), "a double click on the title undocked it");
    // The bar's own arrow still scrolls.
    const int before = bar->value();
    QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, QPoint(bar->width() / 2, bar->height() - 4));
    QTRY_VERIFY(bar->value() > before);
    QVERIFY(!dock->isFloating());
    window_->resize(1500, 950);
  }

  // Item 10: the Kinect scan opened edge-on. A plate tilted out of every
  // world plane, 500 mm off the origin as in a depth camera's frame, opens
  // seen along its normal with its long side across the screen.
  void aTiltedPlateOpensFaceOn() {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(25 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(35 * M_PI / 180, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(-15 * M_PI / 180, Eigen::Vector3d::UnitY()))
                                  .toRotationMatrix();
    const Eigen::Vector3d offset(40, -30, 500);
    auto cloud = std::make_shared<wb::Cloud>();
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 80; ++j) {
        // 200 x 80 mm, 0.3 mm of deterministic roughness.
        const double bump = 0.3 * std::sin(0.7 * i) * std::cos(1.3 * j);
        const Eigen::Vector3d p = R * Eigen::Vector3d(i - 100.0, j - 40.0, bump) + offset;
        cloud->points->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
      }
    cloud->points->width = std::uint32_t(cloud->points->size());
    cloud->points->height = 1;
    const QString path = dir_.filePath(QStringLiteral("tilted_plate.pcd"));
    wb::writePcd(*cloud, path.toStdString());
    open(path);

    const wb::CameraState c = window_->view()->camera();
    const Eigen::Vector3d viewDir = (Eigen::Vector3d(c.focalPoint[0], c.focalPoint[1], c.focalPoint[2]) -
                                     Eigen::Vector3d(c.position[0], c.position[1], c.position[2]))
                                        .normalized();
    const Eigen::Vector3d normal = R.col(2), longSide = R.col(0);
    const double offNormalDeg = std::acos(std::min(1.0, std::abs(viewDir.dot(normal)))) * 180 / M_PI;
    QVERIFY2(offNormalDeg < 3.0,
             qPrintable(QString("the view is %1 degrees off the plate's normal").arg(offNormalDeg)));
    // The long side across the screen: square to the view's up.
    Eigen::Vector3d up(c.viewUp[0], c.viewUp[1], c.viewUp[2]);
    up = (up - up.dot(viewDir) * viewDir).normalized();
    const double tiltDeg = std::asin(std::min(1.0, std::abs(up.dot(longSide)))) * 180 / M_PI;
    QVERIFY2(tiltDeg < 3.0, qPrintable(QString("the long side is %1 degrees off the horizontal").arg(tiltDeg)));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("first_use_tilted_plate.png"));
  }

  // Item 10: the sample drawn while the camera is dragged left out the grey
  // removed points, so the look changed when the view came to rest.
  void theDragSampleShowsTheRemovedPointsGrey() {
    const QString path = dir_.filePath(QStringLiteral("tjoint.pcd"));
    wb::writePcd(*wb::test::makeTJoint(), path.toStdString());
    open(path);
    wb::Workbench* bench = window_->workbench();
    wb::CloudView* view = window_->view();
    QVERIFY(view->pointCount() > wb::CloudView::kInteractionSample);
    // The base plate (z = 0) removed: grey; the rib kept in its height colours.
    selectStage("pass_through");
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("field", "z");
    panel->setValue("min", 1.0);
    panel->setValue("max", 1000.0);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && counts(*window_)->property("kept").toULongLong() == 321 * 197,
                             kTimeoutMs);
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    const Shares rest = shares(view->renderToImage());
    wb::test::saveScreenshot(view->renderToImage(), QStringLiteral("first_use_drag_rest.png"));

    // A drag under way: press and move, not yet released.
    const QPoint from(view->width() / 2, view->height() / 2);
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, from);
    for (int k = 1; k <= 3; ++k) {
      QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(k, 0)), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(view, &move);
    }
    QVERIFY(view->isShowingSample());
    const QImage dragged = view->grabFramebuffer();
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, from + QPoint(3, 0));
    wb::test::saveScreenshot(dragged, QStringLiteral("first_use_drag_sample.png"));
    const Shares moving = shares(dragged);
    // The same look: the removed grey is about the same share of the drawn points
    // (the sample is uniform, so it thins both alike).
    const double restShare = double(rest.grey) / (rest.grey + rest.coloured);
    const double movingShare = double(moving.grey) / std::max(1, moving.grey + moving.coloured);
    QVERIFY2(moving.grey > 1000 && std::abs(movingShare - restShare) < 0.15,
             qPrintable(QString("grey %1 of %2 point pixels while dragging, %3 of %4 at rest")
                            .arg(moving.grey)
                            .arg(moving.grey + moving.coloured)
                            .arg(rest.grey)
                            .arg(rest.grey + rest.coloured)));
  }

 private:
  // The stage chosen in the workbench's combo box with the mouse and keys.
  void selectStage(const char* type) {
    auto* combo = window_->workbench()->findChild<QComboBox*>(QStringLiteral("stageCombo"));
    const int index = combo->findData(QString::fromLatin1(type));
    QVERIFY(index >= 0);
    combo->setFocus();
    while (combo->currentIndex() < index) QTest::keyClick(combo, Qt::Key_Down);
    while (combo->currentIndex() > index) QTest::keyClick(combo, Qt::Key_Up);
    QCOMPARE(combo->currentIndex(), index);
  }

  void open(const QString& path) {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
  }

  QTemporaryDir dir_;
  QString grid_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(FirstUseTest)
#include "test_first_use.moc"
