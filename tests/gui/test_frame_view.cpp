// The image view of a frame beside the 3-D view (issue 14 item 5), under
// Xvfb in the real main window. The bundled pipe frame is opened through
// MainWindow::openFrame (File > Open frame… without its dialog) from its
// image, the cloud and intrinsics found by name: its organised cloud becomes
// the scan, its image shows in the frame dock. A click on a pixel with depth
// (QTest on the image view's viewport) shows and marks that pixel's point,
// exactly the point the PCD holds at that pixel (read here with
// wb::readCloud); hovering a pixel without depth says "no depth"; a point
// picked in the 3-D view marks the pixel K p / z computes from the YAML's
// camera matrix (read here with cv::FileStorage). A stereo pair made by
// `weldbench-cli simulate narrow-seam --stereo` shows side by side; ticking
// Rectified shows other images with horizontal lines every 40 px across
// both. A folder dropped on the window opens the first frame in it; a folder
// without a frame is refused with a message naming it, and nothing changes. A
// depth image NAME_depth.png is found by name in place of a PCD.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QProcess>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUrl>
#include <QtTest>
#include <cmath>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/io/cloud_io.h"
#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/frame/frame_dock.h"
#include "app/gui/tools/frame/frame_view.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "tests/gui/view_projection.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/image_overlay_view.h"

namespace {

const QString kFrames = QStringLiteral(WB_SOURCE_DIR "/resources/samples/frames");
const QString kPrefix = kFrames + QStringLiteral("/pipe_frame");

// The viewport pixel holding the centre of image pixel (u, v) (scene units are image pixels).
QPoint viewportPos(wb::ImageOverlayView* view, int u, int v) {
  const QPointF at = view->viewportTransform().map(QPointF(u + 0.5, v + 0.5));
  return QPoint(int(std::floor(at.x())), int(std::floor(at.y())));
}

// Four wheel notches in about pixel (u, v) (1.25^4 = 2.4 times the fitted size), so that a screen pixel lies inside
// one image pixel; the pixel stays under the cursor.
void zoomInAbout(wb::ImageOverlayView* view, int u, int v) {
  view->fitImage();
  const QPoint at = viewportPos(view, u, v);
  QWheelEvent wheel(at, view->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 4 * 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(view->viewport(), &wheel);
}

}  // namespace

class FrameViewTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    window_ = std::make_unique<wb::MainWindow>();
    window_->setPersistSettings(false);
    window_->setShowErrorDialogs(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    dock_ = window_->frameDock();
    QVERIFY(dock_ != nullptr);
    frameView_ = dock_->frameView();
    QVERIFY(!dock_->isVisible());  // hidden until a frame is opened
    auto* fileMenu = window_->findChild<QMenu*>(QStringLiteral("fileMenu"));
    QVERIFY(fileMenu->actions().contains(window_->findChild<QAction*>(QStringLiteral("openFrameAction"))));

    // The organised cloud as the PCD holds it: each point by its pixel.
    reference_ = wb::readCloud((kPrefix + QStringLiteral(".pcd")).toStdString());
    QVERIFY(reference_->isOrganised());
    QCOMPARE(reference_->width, 440u);
    for (std::size_t i = 0; i < reference_->size(); ++i) pointOfPixel_[reference_->pixel[i]] = i;
    // The camera matrix as the YAML holds it.
    cv::FileStorage yaml((kPrefix + QStringLiteral(".yaml")).toStdString(), cv::FileStorage::READ);
    QVERIFY(yaml.isOpened());
    yaml["camera_matrix"] >> K_;
    QCOMPARE(K_.rows, 3);
  }
  void cleanupTestCase() { window_.reset(); }

  void opensAFrameFromItsImage() {
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    window_->openFrame(kPrefix + QStringLiteral(".png"));
    QVERIFY(shown.wait(60000));
    QCOMPARE(QFileInfo(shown.first().first().toString()), QFileInfo(kPrefix + QStringLiteral(".pcd")));
    // The frame's points are the scan, as File > Open makes it.
    QCOMPARE(window_->view()->pointCount(), reference_->size());
    QVERIFY(window_->view()->cloud()->isOrganised());
    QVERIFY(dock_->isVisible());
    QVERIFY(frameView_->frame() != nullptr);
    QCOMPARE(frameView_->imageView()->image().size(), QSize(440, 440));
    QVERIFY(dock_->geometry().left() >= window_->view()->geometry().right());  // right of the 3-D view
  }

  void clickingAPixelShowsItsPoint() {
    // A pixel with depth near the image's centre.
    const int w = int(reference_->width);
    int u = -1, v = 220;
    for (int du = 0; du < 200 && u < 0; ++du)
      if (pointOfPixel_.count(std::uint32_t(v * w + 220 + du))) u = 220 + du;
    QVERIFY(u >= 0);
    const pcl::PointXYZ expected = (*reference_->points)[pointOfPixel_.at(std::uint32_t(v * w + u))];
    zoomInAbout(frameView_->imageView(), u, v);
    QVERIFY(frameView_->imageView()->zoomFactor() > 2);
    QVERIFY(frameView_->imageView()->transform().m11() > 1);
    QSignalSpy clicked(frameView_, &wb::FrameView::pointClicked);
    QTest::mouseClick(frameView_->imageView()->viewport(), Qt::LeftButton, {},
                      viewportPos(frameView_->imageView(), u, v));
    QCOMPARE(clicked.count(), 1);
    QCOMPARE(frameView_->shownPixel(), std::optional<QPoint>(QPoint(u, v)));
    QVERIFY(frameView_->shownPoint().has_value());
    QCOMPARE(frameView_->shownPoint()->x(), expected.x);
    QCOMPARE(frameView_->shownPoint()->y(), expected.y);
    QCOMPARE(frameView_->shownPoint()->z(), expected.z);
    const QString text = frameView_->readoutText();
    QVERIFY2(text.contains(QStringLiteral("x %1, y %2, z %3 mm")
                               .arg(expected.x, 0, 'f', 2)
                               .arg(expected.y, 0, 'f', 2)
                               .arg(expected.z, 0, 'f', 2)),
             qPrintable(text));
    QCOMPARE(frameView_->markedPixel(), std::optional<QPointF>(QPointF(u, v)));
    // The point is marked in the 3-D view.
    QVERIFY(window_->view()->overlayNames().contains(QLatin1String(wb::FrameDock::kPixelOverlay)));
  }

  void hoveringAPixelWithoutDepthSaysSo() {
    const int w = int(reference_->width);
    int u = -1, v = -1;
    for (int i = 0; i < w * int(reference_->height) && u < 0; ++i)
      if (!pointOfPixel_.count(std::uint32_t(i))) u = i % w, v = i / w;
    QVERIFY2(u >= 0, "the pipe frame has depth everywhere");
    zoomInAbout(frameView_->imageView(), u, v);
    // A move with no button held, as the mouse sends it (QTest::mouseMove only moves the cursor under Xvfb).
    const QPoint at = viewportPos(frameView_->imageView(), u, v);
    QMouseEvent move(QEvent::MouseMove, at, frameView_->imageView()->viewport()->mapToGlobal(at), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(frameView_->imageView()->viewport(), &move);
    QTRY_COMPARE(frameView_->shownPixel(), std::optional<QPoint>(QPoint(u, v)));
    QVERIFY(!frameView_->shownPoint().has_value());
    QCOMPARE(frameView_->readoutText(), QStringLiteral("u %1, v %2: no depth").arg(u).arg(v));
  }

  void pickingA3DPointMarksItsPixel() {
    wb::CloudView* view = window_->view();
    view->setViewDirection(wb::CloudView::Direction::Isometric);
    // A point of the cloud a quarter of the way in, picked where it shows.
    const pcl::PointXYZ target = (*reference_->points)[reference_->size() / 4];
    const QPointF at =
        wb::test::projectToView(*view, Eigen::Vector3d(target.x, target.y, target.z), view->width(), view->height());
    QVERIFY(view->pickAt(at.toPoint()));
    const Eigen::Vector3d p = view->pickedPoints().back();
    const double fx = K_.at<double>(0, 0), fy = K_.at<double>(1, 1), cx = K_.at<double>(0, 2), cy = K_.at<double>(1, 2);
    const QPointF expected(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
    QVERIFY(frameView_->markedPixel().has_value());
    const QPointF marked = *frameView_->markedPixel();
    QVERIFY2(std::abs(marked.x() - expected.x()) <= 0.5 && std::abs(marked.y() - expected.y()) <= 0.5,
             qPrintable(QStringLiteral("marked (%1, %2), K p / z (%3, %4)")
                            .arg(marked.x())
                            .arg(marked.y())
                            .arg(expected.x())
                            .arg(expected.y())));
    QVERIFY(frameView_->readoutText().startsWith(QStringLiteral("3-D point (")));

    // The window as the README shows it: the image with its marked pixel beside the 3-D view.
    frameView_->imageView()->fitImage();
    frameView_->clickPixel(int(std::lround(expected.x())), int(std::lround(expected.y())));
    QTest::qWait(50);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("frame_view.png"));
  }

  void anotherScanTakesTheImageAway() {
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    window_->openFile(kPrefix + QStringLiteral(".pcd"));  // File > Open: the cloud alone
    QVERIFY(shown.wait(60000));
    QVERIFY(!dock_->isVisible());
    QVERIFY(frameView_->frame() == nullptr);
    QVERIFY(!window_->view()->overlayNames().contains(QLatin1String(wb::FrameDock::kPixelOverlay)));
  }

  void aDroppedFolderOpensItsFrame() {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(kFrames)});
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    QSignalSpy failed(window_.get(), &wb::MainWindow::loadFailed);
    const QPoint at(200, 200);
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    QVERIFY2(shown.wait(60000), failed.isEmpty() ? "" : qPrintable(failed.first().at(1).toString()));
    // The first frame by name.
    QCOMPARE(QFileInfo(shown.first().first().toString()),
             QFileInfo(kFrames + QStringLiteral("/curved-vgroove_frame.pcd")));
    QVERIFY(dock_->isVisible());
    QVERIFY(frameView_->frame() != nullptr);
  }

  void aFolderWithoutAFrameIsRefused() {
    QTemporaryDir empty;
    QVERIFY(empty.isValid());
    QFile(empty.filePath(QStringLiteral("lonely.png"))).open(QIODevice::WriteOnly);
    const auto frame = frameView_->frame();
    const std::size_t points = window_->view()->pointCount();
    QSignalSpy failed(window_.get(), &wb::MainWindow::loadFailed);
    window_->openFrame(empty.path());
    QCOMPARE(failed.count(), 1);
    const QString message = failed.first().at(1).toString();
    QVERIFY2(message.contains(empty.path()) && message.contains(QStringLiteral("holds no frame")), qPrintable(message));
    QCOMPARE(frameView_->frame(), frame);
    QCOMPARE(window_->view()->pointCount(), points);
  }

  void aDepthImageFoundByName() {
    // The pipe frame with a 16-bit depth image (whole millimetres) in place of its PCD: NAME_depth.png.
    const QString depthDir = dir_.filePath(QStringLiteral("depth"));
    QVERIFY(QDir().mkpath(depthDir));
    QVERIFY(QFile::copy(kPrefix + QStringLiteral(".png"), depthDir + QStringLiteral("/d.png")));
    QVERIFY(QFile::copy(kPrefix + QStringLiteral(".yaml"), depthDir + QStringLiteral("/d.yaml")));
    const int w = int(reference_->width), h = int(reference_->height);
    cv::Mat depth(h, w, CV_16UC1, cv::Scalar(0));
    for (std::size_t i = 0; i < reference_->size(); ++i)
      depth.at<std::uint16_t>(int(reference_->pixel[i]) / w, int(reference_->pixel[i]) % w) =
          std::uint16_t(std::lround((*reference_->points)[i].z));
    QVERIFY(cv::imwrite((depthDir + QStringLiteral("/d_depth.png")).toStdString(), depth));
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    window_->openFrame(depthDir + QStringLiteral("/d.png"));
    QVERIFY(shown.wait(60000));
    QCOMPARE(QFileInfo(shown.first().first().toString()), QFileInfo(depthDir + QStringLiteral("/d_depth.png")));
    QCOMPARE(window_->view()->pointCount(), reference_->size());
    // The point at a pixel is the depth back-projected through K by hand (no distortion): x = (u - cx) z / fx.
    const std::size_t i = reference_->size() / 3;
    const int u = int(reference_->pixel[i]) % w, v = int(reference_->pixel[i]) / w;
    const double z = depth.at<std::uint16_t>(v, u);
    const auto p = frameView_->pointAt(u, v);
    QVERIFY(p.has_value());
    QVERIFY(std::abs(p->x() - (u - K_.at<double>(0, 2)) * z / K_.at<double>(0, 0)) < 1e-3);
    QVERIFY(std::abs(p->y() - (v - K_.at<double>(1, 2)) * z / K_.at<double>(1, 1)) < 1e-3);
    QCOMPARE(double(p->z()), z);
  }

  void stereoPairRectifiedWithEpipolarLines() {
    const QString pair = dir_.filePath(QStringLiteral("pair"));
    QVERIFY(QDir().mkpath(pair));
    QProcess cli;
    cli.start(QStringLiteral(WB_CLI_PATH),
              {QStringLiteral("simulate"), QStringLiteral("narrow-seam"), QStringLiteral("--stereo"), pair + "/"});
    QVERIFY(cli.waitForFinished(180000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    const std::size_t points = window_->view()->pointCount();
    window_->openFrame(pair + QStringLiteral("/stereo.yaml"));
    QTRY_VERIFY_WITH_TIMEOUT(frameView_->isStereo(), 60000);
    QCOMPARE(window_->view()->pointCount(), points);  // a pair is not a scan: the scan stays
    const QImage raw = frameView_->imageView()->image();
    const cv::Size size(667, 1133);  // the simulator's image, from stereo.yaml
    QCOMPARE(raw.size(), QSize(2 * size.width, size.height));
    QCOMPARE(frameView_->epipolarLineCount(), 0);
    QVERIFY(frameView_->rectifiedBox()->isVisible());

    QTest::mouseClick(frameView_->rectifiedBox(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(frameView_->showsRectified(), 60000);
    const QImage rectified = frameView_->imageView()->image();
    QCOMPARE(rectified.size(), raw.size());
    // The cameras converge by 6 degrees: remapped, both halves change.
    QVERIFY(rectified.copy(0, 0, size.width, size.height) != raw.copy(0, 0, size.width, size.height));
    QVERIFY(rectified.copy(size.width, 0, size.width, size.height) != raw.copy(size.width, 0, size.width, size.height));
    // Horizontal lines across both images every 40 px, from 20 px down.
    const QVector<QLineF> lines = frameView_->imageView()->lines();
    QCOMPARE(lines.size(), int(std::ceil((size.height - 20) / 40.0)));
    for (int k = 0; k < lines.size(); ++k) {
      QCOMPARE(lines[k].y1(), 20.0 + 40 * k);
      QCOMPARE(lines[k].y2(), lines[k].y1());
      QVERIFY(lines[k].x1() <= 0 && lines[k].x2() >= 2 * size.width - 1);
    }
    QVERIFY(!frameView_->progressBar()->isVisible());  // the job has ended
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("frame_view_stereo.png"));

    QTest::mouseClick(frameView_->rectifiedBox(), Qt::LeftButton);
    QVERIFY(!frameView_->showsRectified());
    QCOMPARE(frameView_->imageView()->image(), raw);
    QCOMPARE(frameView_->epipolarLineCount(), 0);

    // A calibration with no baseline cannot be rectified: a message naming it, the raw pair stays.
    const QString bad = dir_.filePath(QStringLiteral("bad"));
    QVERIFY(QDir().mkpath(bad));
    for (const QString& name : {QStringLiteral("left.png"), QStringLiteral("right.png")})
      QVERIFY(QFile::copy(pair + "/" + name, bad + "/" + name));
    QFile in(pair + QStringLiteral("/stereo.yaml"));
    QVERIFY(in.open(QIODevice::ReadOnly));
    QString yaml = QString::fromUtf8(in.readAll());
    const int t = yaml.indexOf(QStringLiteral("\nT: "));
    QVERIFY(t > 0);
    const int open = yaml.indexOf('[', t), close = yaml.indexOf(']', t);
    yaml.replace(open, close - open + 1, QStringLiteral("[ 0., 0., 0. ]"));
    QFile out(bad + QStringLiteral("/stereo.yaml"));
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(yaml.toUtf8());
    out.close();
    frameView_->clear();
    window_->openFrame(bad);  // the folder
    QTRY_VERIFY_WITH_TIMEOUT(frameView_->isStereo(), 60000);
    const QImage badRaw = frameView_->imageView()->image();
    QSignalSpy failed(window_.get(), &wb::MainWindow::loadFailed);
    QTest::mouseClick(frameView_->rectifiedBox(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 60000);
    const QString message = failed.first().at(1).toString();
    QVERIFY2(message.contains(bad + QStringLiteral("/stereo.yaml")) && message.contains(QStringLiteral("baseline")),
             qPrintable(message));
    QVERIFY(!frameView_->rectifiedBox()->isChecked());
    QVERIFY(!frameView_->showsRectified());
    QCOMPARE(frameView_->imageView()->image(), badRaw);
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<wb::MainWindow> window_;
  wb::FrameDock* dock_ = nullptr;
  wb::FrameView* frameView_ = nullptr;
  std::shared_ptr<wb::Cloud> reference_;
  std::map<std::uint32_t, std::size_t> pointOfPixel_;
  cv::Mat K_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  FrameViewTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_frame_view.moc"
