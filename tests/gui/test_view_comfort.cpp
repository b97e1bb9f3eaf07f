// View comfort in the real MainWindow under Xvfb (issue 3, item 8): a click
// on a known point of a hand-made grid shows its coordinates in the status
// bar and a marker, a second click the distance to it, Esc clears, a drag
// picks nothing; the scale bar shows a round length that follows the zoom
// and the View menu hides it; the crop box widget follows the crop_box panel
// and a drag of it (moved through its representation) rewrites the panel
// and the preview's count.
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkTransform.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>

#include "algorithms/io/cloud_io.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "tests/gui/view_projection.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/crop_box_widget.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;
// The grid: x = i (0..100), y = j (0..50), z = 0.2 x, 1 mm spacing.
constexpr int kNx = 101, kNy = 51;

// Where `p` appears in the view (widget pixels).
QPointF project(const wb::CloudView& view, const Eigen::Vector3d& p) {
  return wb::test::projectToView(view, p, view.width(), view.height());
}

// Millimetres per device pixel at the focal point, from the camera.
double mmPerPixel(const wb::CloudView& view) {
  const wb::CameraState c = view.camera();
  const Eigen::Vector3d pos(c.position[0], c.position[1], c.position[2]);
  const Eigen::Vector3d focal(c.focalPoint[0], c.focalPoint[1], c.focalPoint[2]);
  const double halfHeight = c.parallel ? c.parallelScale : (focal - pos).norm() * std::tan(c.viewAngleDeg * M_PI / 360);
  return 2 * halfHeight / (view.height() * view.devicePixelRatioF());
}

// The longest of 1, 2, 5 times a power of ten (mm) not longer than `mm`.
double roundDown125(double mm) {
  const double decade = std::pow(10.0, std::floor(std::log10(mm)));
  if (5 * decade <= mm) return 5 * decade;
  if (2 * decade <= mm) return 2 * decade;
  return decade;
}

// Pixels in `area` of the first pick marker's yellow (shaded).
int yellowPixels(const QImage& source, const QRect& area) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = std::max(0, area.top()); y <= std::min(image.height() - 1, area.bottom()); ++y)
    for (int x = std::max(0, area.left()); x <= std::min(image.width() - 1, area.right()); ++x) {
      const QRgb p = image.pixel(x, y);
      if (qRed(p) > 150 && qGreen(p) > 130 && qBlue(p) < 0.45 * qGreen(p) && qRed(p) > 1.3 * qBlue(p) + 60 &&
          std::abs(qRed(p) - qGreen(p)) < 60)
        ++n;
    }
  return n;
}

// Nearly white pixels (the scale bar) in `area`.
int whitePixels(const QImage& source, const QRect& area) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (qRed(p) > 200 && qGreen(p) > 200 && qBlue(p) > 200) ++n;
    }
  return n;
}

QLabel* counts(MainWindow& w) { return w.findChild<QLabel*>(QStringLiteral("previewCounts")); }

// Types a vector into a panel's Vector3 editor, one spin box per component (param_<key>_0 .. 2), as a user would.
void typeVector(wb::StagePanel* panel, const char* key, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) {
    auto* spin = panel->findChild<QDoubleSpinBox*>(QStringLiteral("param_%1_%2").arg(key).arg(k));
    QVERIFY(spin);
    spin->setFocus();
    spin->selectAll();
    QTest::keyClick(spin, Qt::Key_Backspace);
    QTest::keyClicks(spin, QString::number(v[k]));
    QTest::keyClick(spin, Qt::Key_Return);
  }
}

// The panel's vector as numbers ("1, 2, 3").
Eigen::Vector3d vectorIn(const wb::StagePanel& panel, const char* key) {
  const auto& v = panel.params()[key];
  return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-6) {
  return (a - b).cwiseAbs().maxCoeff() <= tol;
}

QString text(const Eigen::Vector3d& v) { return QString("(%1, %2, %3)").arg(v.x()).arg(v.y()).arg(v.z()); }

}  // namespace

class ViewComfortTest : public QObject {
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
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(grid_);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
    view_ = window_->view();
  }

  void cleanupTestCase() { window_.reset(); }

  void clickPicksAPointAndASecondGivesTheDistance() {
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    view_->renderToImage();
    QStatusBar* status = window_->statusBar();

    // Grid point i = 30, j = 20: (30, 20, 6).
    const Eigen::Vector3d a(30, 20, 6), b(80, 40, 16);
    const QPoint atA = project(*view_, a).toPoint();
    const QRect aroundA(atA * view_->devicePixelRatioF() - QPoint(12, 12), QSize(25, 25));
    const int yellowBefore = yellowPixels(view_->renderToImage(), aroundA);
    QTest::mouseClick(view_, Qt::LeftButton, Qt::NoModifier, atA);
    const QRegularExpression pointText(QStringLiteral("^Point \\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\\) mm$"));
    QRegularExpressionMatch m = pointText.match(status->currentMessage());
    QVERIFY2(m.hasMatch(), qPrintable(status->currentMessage()));
    // Within the 1 mm spacing of the grid (z = 0.2 x follows x).
    QVERIFY2(std::abs(m.captured(1).toDouble() - a.x()) <= 1.0, qPrintable(m.captured(0)));
    QVERIFY2(std::abs(m.captured(2).toDouble() - a.y()) <= 1.0, qPrintable(m.captured(0)));
    QVERIFY2(std::abs(m.captured(3).toDouble() - a.z()) <= 0.2, qPrintable(m.captured(0)));
    QVERIFY(view_->overlayNames().contains(QLatin1String(wb::CloudView::kPickOverlay)));
    const int yellowAfter = yellowPixels(view_->renderToImage(), aroundA);
    QVERIFY2(yellowAfter > yellowBefore + 8, qPrintable(QString("%1 -> %2").arg(yellowBefore).arg(yellowAfter)));

    // The second point: the distance and its components, by hand
    // dx 50, dy 20, dz 10, |d| = sqrt(3000) = 54.77 mm.
    QTest::mouseClick(view_, Qt::LeftButton, Qt::NoModifier, project(*view_, b).toPoint());
    const QRegularExpression distanceText(
        QStringLiteral("^Distance ([-0-9.]+) mm \\(dx ([-0-9.]+), dy ([-0-9.]+), dz ([-0-9.]+) mm\\)$"));
    m = distanceText.match(status->currentMessage());
    QVERIFY2(m.hasMatch(), qPrintable(status->currentMessage()));
    QVERIFY2(std::abs(m.captured(1).toDouble() - std::sqrt(3000.0)) <= 1.5, qPrintable(m.captured(0)));
    QVERIFY2(std::abs(m.captured(2).toDouble() - 50) <= 1.0, qPrintable(m.captured(0)));
    QVERIFY2(std::abs(m.captured(3).toDouble() - 20) <= 1.0, qPrintable(m.captured(0)));
    QVERIFY2(std::abs(m.captured(4).toDouble() - 10) <= 0.4, qPrintable(m.captured(0)));
    QCOMPARE(int(view_->pickedPoints().size()), 2);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("view_pick_distance.png"));

    // Esc forgets both.
    view_->setFocus();
    QTest::keyClick(view_, Qt::Key_Escape);
    QVERIFY(view_->pickedPoints().empty());
    QVERIFY(status->currentMessage().isEmpty());
    QVERIFY(!view_->overlayNames().contains(QLatin1String(wb::CloudView::kPickOverlay)));
    QCOMPARE(yellowPixels(view_->renderToImage(), aroundA), yellowBefore);
  }

  void dragRotatesAndPicksNothing() {
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    const QPoint from = project(*view_, Eigen::Vector3d(50, 25, 10)).toPoint();
    QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, from);
    for (int k = 1; k <= 5; ++k) {
      QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(8 * k, 0)), Qt::LeftButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(view_, &move);
    }
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, from + QPoint(40, 0));
    QVERIFY(view_->pickedPoints().empty());
    // A click on empty background picks nothing either.
    QTest::mouseClick(view_, Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
    QVERIFY(view_->pickedPoints().empty());
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
  }

  void scaleBarFollowsTheZoom() {
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    const QImage before = view_->renderToImage();
    // The bar is a 1-2-5 length at most 130 px long, for the camera's scale.
    const double mmPx = mmPerPixel(*view_);
    const double expected = roundDown125(130 * mmPx);
    QCOMPARE(view_->scaleBarText(), QStringLiteral("%1 mm").arg(expected));
    QVERIFY(std::abs(view_->scaleBarLengthPx() - expected / mmPx) < 0.5);

    // Zooming in 4x (the camera 4x closer) gives a bar for a quarter of the millimetres per pixel.
    wb::CameraState camera = view_->camera();
    for (int k = 0; k < 3; ++k)
      camera.position[k] = camera.focalPoint[k] + (camera.position[k] - camera.focalPoint[k]) / 4;
    view_->setCamera(camera);
    const QString zoomedText = view_->scaleBarText();
    QCOMPARE(zoomedText, QStringLiteral("%1 mm").arg(roundDown125(130 * mmPx / 4)));
    QVERIFY(zoomedText != QStringLiteral("%1 mm").arg(expected));

    // The mouse wheel zooms out again: a longer bar length, consistent with the camera.
    for (int k = 0; k < 6; ++k) {
      QWheelEvent wheel(QPointF(view_->width() / 2, view_->height() / 2),
                        view_->mapToGlobal(QPoint(view_->width() / 2, view_->height() / 2)), QPoint(), QPoint(0, -120),
                        Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(view_, &wheel);
    }
    view_->renderToImage();
    QVERIFY2(view_->scaleBarLengthMm() > roundDown125(130 * mmPx / 4), qPrintable(view_->scaleBarText()));
    QCOMPARE(view_->scaleBarText(), QStringLiteral("%1 mm").arg(roundDown125(130 * mmPerPixel(*view_))));

    // The View menu toggle hides it: fewer white pixels in the lower right corner.
    const QImage shown = view_->renderToImage();
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("view_scale_bar.png"));
    const QRect corner(shown.width() - 200, shown.height() - 60, 200, 60);
    QAction* toggle = window_->findChild<QAction*>(QStringLiteral("scaleBarAction"));
    QVERIFY(toggle && toggle->isCheckable() && toggle->isChecked());
    const int whiteShown = whitePixels(shown, corner);
    toggle->trigger();
    QVERIFY(!view_->scaleBarVisible());
    const int whiteHidden = whitePixels(view_->renderToImage(), corner);
    QVERIFY2(whiteShown > whiteHidden + 100, qPrintable(QString("%1 vs %2").arg(whiteShown).arg(whiteHidden)));
    toggle->trigger();
    QVERIFY(view_->scaleBarVisible());
    Q_UNUSED(before);
  }

  void cropBoxWidgetFollowsThePanelAndWritesItBack() {
    auto* bench = window_->findChild<wb::Workbench*>();
    QVERIFY(bench);
    wb::CropBoxWidget* box = bench->cropBoxWidget();
    QVERIFY(box && !box->isActive());
    auto* combo = bench->findChild<QComboBox*>(QStringLiteral("stageCombo"));
    combo->setCurrentIndex(combo->findData(QStringLiteral("crop_box")));
    QVERIFY(box->isActive());
    wb::StagePanel* panel = bench->currentPanel();
    QCOMPARE(QString::fromStdString(panel->decl().type), QStringLiteral("crop_box"));

    // The panel's box, in the view: z up to 25 mm is cut to the grid's z
    // range 0..20 grown by 5 % + 1 mm = 22 mm (the handles stay in reach).
    typeVector(panel, "max", Eigen::Vector3d(60, 30, 25));
    typeVector(panel, "min", Eigen::Vector3d(10, 5, -1));
    QVERIFY(near(vectorIn(*panel, "min"), Eigen::Vector3d(10, 5, -1)));
    QVERIFY(near(vectorIn(*panel, "max"), Eigen::Vector3d(60, 30, 25)));
    double* b = box->representation()->GetBounds();
    QVERIFY2(near(Eigen::Vector3d(b[0], b[2], b[4]), Eigen::Vector3d(10, 5, -1)) &&
                 near(Eigen::Vector3d(b[1], b[3], b[5]), Eigen::Vector3d(60, 30, 22)),
             qPrintable(QString("%1 %2 %3 %4 %5 %6").arg(b[0]).arg(b[1]).arg(b[2]).arg(b[3]).arg(b[4]).arg(b[5])));
    // Kept by hand: x 10..60 (51 columns) times y 5..30 (26 rows).
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), qulonglong(51 * 26), kTimeoutMs);
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("view_crop_box.png"));

    // A face dragged: the box now x 20..40, y 10..35, z -1..22.
    double stretched[6] = {20, 40, 10, 35, -1, 22};
    box->representation()->PlaceWidget(stretched);
    box->widget()->InvokeEvent(vtkCommand::InteractionEvent);
    QVERIFY2(near(vectorIn(*panel, "min"), Eigen::Vector3d(20, 10, -1)), qPrintable(text(vectorIn(*panel, "min"))));
    QVERIFY2(near(vectorIn(*panel, "max"), Eigen::Vector3d(40, 35, 22)), qPrintable(text(vectorIn(*panel, "max"))));
    // 21 columns times 26 rows.
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), qulonglong(21 * 26), kTimeoutMs);

    // Rotated by 90 degrees about z around its centre (30, 22.5): in the
    // cloud it spans x 17.5..42.5, y 12.5..32.5. The pose becomes Rz(90)
    // with the old translation (0); in the box frame q = (y, -x, z).
    vtkNew<vtkTransform> turn;
    turn->Translate(30, 22.5, 0);
    turn->RotateZ(90);
    turn->Translate(-30, -22.5, 0);
    box->representation()->SetTransform(turn);
    box->widget()->InvokeEvent(vtkCommand::InteractionEvent);
    QVERIFY2(near(vectorIn(*panel, "min"), Eigen::Vector3d(12.5, -42.5, -1), 0.011),
             qPrintable(text(vectorIn(*panel, "min"))));
    QVERIFY2(near(vectorIn(*panel, "max"), Eigen::Vector3d(32.5, -17.5, 22), 0.011),
             qPrintable(text(vectorIn(*panel, "max"))));
    const auto& pose = panel->params()["pose"];
    const double expectedPose[4][4] = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        QVERIFY2(std::abs(pose[r][c].get<double>() - expectedPose[r][c]) < 1e-9, pose.dump().c_str());
    // x 18..42 (25 columns) times y 13..32 (20 rows).
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), qulonglong(25 * 20), kTimeoutMs);

    // The panel edited again moves the box: back to no rotation (the pose's R, its rotation about z, typed 0).
    auto* yaw = panel->findChild<QDoubleSpinBox*>(QStringLiteral("param_pose_5"));
    QVERIFY(yaw);
    QCOMPARE(yaw->value(), 90.0);
    yaw->setFocus();
    yaw->selectAll();
    QTest::keyClick(yaw, Qt::Key_Backspace);
    QTest::keyClicks(yaw, QStringLiteral("0"));
    QTest::keyClick(yaw, Qt::Key_Return);
    typeVector(panel, "min", Eigen::Vector3d(0, 0, -1));
    typeVector(panel, "max", Eigen::Vector3d(50, 10, 21));
    b = box->representation()->GetBounds();
    QVERIFY2(near(Eigen::Vector3d(b[0], b[2], b[4]), Eigen::Vector3d(0, 0, -1)) &&
                 near(Eigen::Vector3d(b[1], b[3], b[5]), Eigen::Vector3d(50, 10, 21)),
             qPrintable(QString("%1 %2 %3 %4 %5 %6").arg(b[0]).arg(b[1]).arg(b[2]).arg(b[3]).arg(b[4]).arg(b[5])));
    QTRY_COMPARE_WITH_TIMEOUT(counts(*window_)->property("kept").toULongLong(), qulonglong(51 * 11), kTimeoutMs);

    // Another stage hides the box.
    combo->setCurrentIndex(combo->findData(QStringLiteral("pass_through")));
    QVERIFY(!box->isActive());
  }

  void lookAlongTheFittedPlaneNormal() {
    // A plane tilted by about 20 degrees, z = 0.3 x - 0.2 y, on a 1 mm grid,
    // and a few points well off it. Its normal, by hand: (0.3, -0.2, -1) up to sign.
    auto cloud = std::make_shared<wb::Cloud>();
    for (int i = 0; i < 60; ++i)
      for (int j = 0; j < 40; ++j) cloud->points->push_back(pcl::PointXYZ(i, j, 0.3f * i - 0.2f * j));
    for (int k = 0; k < 50; ++k) cloud->points->push_back(pcl::PointXYZ(k, (k * 7) % 40, 30.0f + (k % 5)));
    cloud->points->width = std::uint32_t(cloud->points->size());
    cloud->points->height = 1;
    const QString path = dir_.filePath(QStringLiteral("tilted.pcd"));
    wb::writePcd(*cloud, path.toStdString());
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);

    auto* bench = window_->findChild<wb::Workbench*>();
    auto* combo = bench->findChild<QComboBox*>(QStringLiteral("stageCombo"));
    QAction* look = window_->findChild<QAction*>(QStringLiteral("lookAlongNormalAction"));
    QVERIFY(look);
    combo->setCurrentIndex(combo->findData(QStringLiteral("pass_through")));
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QVERIFY(!look->isEnabled());  // no plane in a pass-through preview

    combo->setCurrentIndex(combo->findData(QStringLiteral("ransac_plane")));
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && look->isEnabled(), kTimeoutMs);
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    look->trigger();
    const wb::CameraState c = view_->camera();
    const Eigen::Vector3d viewDir = Eigen::Vector3d(c.focalPoint[0] - c.position[0], c.focalPoint[1] - c.position[1],
                                                    c.focalPoint[2] - c.position[2])
                                        .normalized();
    const Eigen::Vector3d normal = Eigen::Vector3d(0.3, -0.2, -1).normalized();
    const double angleDeg = std::acos(std::min(1.0, std::abs(viewDir.dot(normal)))) * 180 / M_PI;
    QVERIFY2(angleDeg < 1.0, qPrintable(QString("%1 degrees").arg(angleDeg)));
    // From the top, the camera stays above the plane (the normal's side with +z).
    QVERIFY(viewDir.z() < 0);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("view_look_along_normal.png"));

    combo->setCurrentIndex(combo->findData(QStringLiteral("pass_through")));
    QTRY_VERIFY_WITH_TIMEOUT(!look->isEnabled(), kTimeoutMs);
  }

  void eyeDomeLightingShadesAFlatColour() {
    const QString path = dir_.filePath(QStringLiteral("tjoint.pcd"));
    wb::writePcd(*wb::test::makeTJoint(), path.toStdString());
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
    auto* bench = window_->findChild<wb::Workbench*>();
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    // One flat colour: without shading the plate and the rib are one blot.
    view_->setPointColours(std::vector<std::uint8_t>(3 * view_->pointCount(), 200));
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    const QImage flat = view_->renderToImage().convertToFormat(QImage::Format_RGB32);
    wb::test::saveScreenshot(flat, QStringLiteral("view_edl_off.png"));

    QAction* edl = window_->findChild<QAction*>(QStringLiteral("eyeDomeLightingAction"));
    QVERIFY(edl && edl->isCheckable() && !edl->isChecked());
    edl->trigger();
    if (!edl->isEnabled()) QSKIP("eye-dome lighting is not supported by this OpenGL driver (the fallback worked)");
    QVERIFY(view_->eyeDomeLighting());
    const QImage shaded = view_->renderToImage().convertToFormat(QImage::Format_RGB32);
    wb::test::saveScreenshot(shaded, QStringLiteral("view_edl_on.png"));

    // The points' flat grey (200) is darkened at depth steps: many pixels
    // that were the flat grey are now clearly darker but not background.
    int flatGrey = 0, darkened = 0;
    for (int y = 0; y < flat.height(); ++y)
      for (int x = 0; x < flat.width(); ++x) {
        const QRgb a = flat.pixel(x, y), b = shaded.pixel(x, y);
        if (qRed(a) != 200 || qGreen(a) != 200 || qBlue(a) != 200) continue;
        ++flatGrey;
        if (qRed(b) < 170 && qRed(b) == qGreen(b) && qGreen(b) == qBlue(b)) ++darkened;
      }
    QVERIFY2(flatGrey > 10000, qPrintable(QString("flat grey pixels %1").arg(flatGrey)));
    QVERIFY2(darkened > flatGrey / 50, qPrintable(QString("darkened %1 of %2").arg(darkened).arg(flatGrey)));

    edl->trigger();
    QVERIFY(!view_->eyeDomeLighting());
    QCOMPARE(view_->renderToImage().convertToFormat(QImage::Format_RGB32), flat);
  }

 private:
  QTemporaryDir dir_;
  QString grid_;
  std::unique_ptr<MainWindow> window_;
  wb::CloudView* view_ = nullptr;
};

QTEST_MAIN(ViewComfortTest)
#include "test_view_comfort.moc"
