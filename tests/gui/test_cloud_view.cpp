// CloudView on its own: the cloud is shown (not a black or empty view),
// previews recolour it, the camera views work, and the decimated sample is
// drawn only while the camera moves.
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "app/gui/gui_setup.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/charts/cluster_table.h"
#include "widgets/view/cloud_colours.h"
#include "widgets/view/cloud_view.h"

using wb::CloudView;

class CloudViewTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    view_ = std::make_unique<CloudView>();
    view_->resize(800, 600);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
  }
  void cleanupTestCase() { view_.reset(); }

  void heightColourMapEnds() {
    // The ends of the map are the documented blue and red; the middle is green.
    const wb::Rgb8 lo = wb::heightColour(0), mid = wb::heightColour(0.5f), hi = wb::heightColour(1);
    QCOMPARE(int(lo.b), 255);
    QVERIFY(lo.r < 60);
    QCOMPARE(int(hi.r), 240);
    QVERIFY(hi.b < 60);
    QVERIFY(mid.g > mid.r && mid.g > mid.b);
    QCOMPARE(int(wb::heightColour(-3).b), int(lo.b));  // clamped
  }

  void showsCloud() {
    QSignalSpy changed(view_.get(), &CloudView::cloudChanged);
    view_->setCloud(wb::test::makeTJoint());
    QCOMPARE(changed.count(), 1);
    QCOMPARE(view_->pointCount(), wb::test::kTJointPoints);
    const wb::Bounds b = view_->bounds();
    QCOMPARE(b.min.x(), 0.0f);
    QCOMPARE(b.max.x(), 120.0f);
    QCOMPARE(b.max.y(), 80.0f);
    QCOMPARE(b.max.z(), 50.0f);
    QCOMPARE(view_->sampleSize(), CloudView::kInteractionSample);

    view_->setViewDirection(CloudView::Direction::Isometric);
    const QImage image = view_->renderToImage();
    wb::test::saveScreenshot(image, QStringLiteral("cloud_view_isometric.png"));
    QCOMPARE(image.size(), view_->size() * view_->devicePixelRatioF());
    const auto px = wb::test::countPixels(image);
    // The plate and the rib fill a good part of the view, in both ends of the height colours.
    QVERIFY2(px.coloured > px.total / 10, qPrintable(QString("coloured %1 of %2").arg(px.coloured).arg(px.total)));
    QVERIFY2(px.blue > 1000, qPrintable(QString("blue %1").arg(px.blue)));
    QVERIFY2(px.red > 100, qPrintable(QString("red %1").arg(px.red)));
  }

  void previewRecolours() {
    std::vector<std::uint8_t> red(3 * view_->pointCount(), 0);
    for (std::size_t i = 0; i < view_->pointCount(); ++i) red[3 * i] = 230;
    view_->setPointColours(red);
    auto px = wb::test::countPixels(view_->renderToImage());
    QVERIFY2(px.blue < 200, qPrintable(QString("blue %1").arg(px.blue)));  // the z axis of the axes marker is blue
    QVERIFY(px.red > px.total / 10);
    view_->colourByHeight();
    px = wb::test::countPixels(view_->renderToImage());
    QVERIFY(px.blue > 1000);
    QVERIFY_EXCEPTION_THROWN(view_->setPointColours(std::vector<std::uint8_t>(5)), std::invalid_argument);
  }

  void classesRecolour() {
    // One byte a point through a class table: class 7 red, class 1 the base
    // colours given (all blue here), other classes unused.
    const std::size_t n = view_->pointCount();
    wb::ClassColours colours;
    colours.rgb[7] = wb::Rgb8{230, 0, 0};
    colours.rgb[1] = wb::Rgb8{0, 255, 0};  // not shown: class 1 takes the base colours
    colours.base[1] = true;
    std::vector<std::uint8_t> blue(3 * n, 0);
    for (std::size_t i = 0; i < n; ++i) blue[3 * i + 2] = 230;
    view_->setPointClasses(std::vector<std::uint8_t>(n, 7), colours, blue);
    auto px = wb::test::countPixels(view_->renderToImage());
    QVERIFY2(px.blue < 200, qPrintable(QString("blue %1").arg(px.blue)));  // the axes marker's z axis
    QVERIFY2(px.red > px.total / 10, qPrintable(QString("red %1 of %2").arg(px.red).arg(px.total)));
    view_->setPointClasses(std::vector<std::uint8_t>(n, 1), colours, blue);
    px = wb::test::countPixels(view_->renderToImage());
    QVERIFY2(px.red < 200, qPrintable(QString("red %1").arg(px.red)));
    QVERIFY2(px.blue > px.total / 10, qPrintable(QString("blue %1 of %2").arg(px.blue).arg(px.total)));
    // The table itself, point by point: the base colour of its own point, gathered or not.
    const std::uint8_t classes[3] = {7, 1, 1};
    const std::uint8_t base[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    std::uint8_t out[9] = {};
    wb::colourByClass(classes, 3, colours, base, out);
    const std::uint8_t expected[9] = {230, 0, 0, 4, 5, 6, 7, 8, 9};
    QVERIFY(std::equal(out, out + 9, expected));
    const int gather[2] = {2, 0};
    wb::colourByClass(classes, 2, colours, base, out, gather);
    const std::uint8_t gathered[6] = {7, 8, 9, 230, 0, 0};
    QVERIFY(std::equal(out, out + 6, gathered));
    // Distances into 256 bins over [-3, 3] mm (bin width 6 / 256 mm): the ends,
    // the middle, beyond the ends and NaN by hand.
    const std::vector<std::uint8_t> bins =
        wb::binClasses({-3.0f, -2.99f, 0.0f, 0.01f, 2.99f, 3.0f, 7.0f, -7.0f, std::nanf("")}, -3.0, 3.0);
    QCOMPARE(bins, std::vector<std::uint8_t>({0, 0, 128, 128, 255, 255, 255, 0, 0}));
    QCOMPARE(int(wb::heightBinColours().rgb[0].b), int(wb::heightColour(0.5f / 256).b));
    QCOMPARE(int(wb::heightBinColours().rgb[255].r), int(wb::heightColour(255.5f / 256).r));
    // Cluster ids: unassigned 0, id k 1 + k % 255, so ids 0 and 255 share a colour.
    QCOMPARE(wb::clusterClasses({-1, 0, 1, 254, 255, 300}), std::vector<std::uint8_t>({0, 1, 2, 255, 1, 46}));
    QCOMPARE(wb::clusterColour(255).rgb(), wb::clusterColour(0).rgb());
    const wb::ClassColours clusters = wb::clusterClassColours(wb::Rgb8{110, 110, 110});
    QCOMPARE(int(clusters.rgb[0].g), 110);
    QCOMPARE(qRgb(clusters.rgb[46].r, clusters.rgb[46].g, clusters.rgb[46].b), wb::clusterColour(300).rgb());
    QVERIFY_EXCEPTION_THROWN(view_->setPointClasses(std::vector<std::uint8_t>(5), colours, blue),
                             std::invalid_argument);
    QVERIFY_EXCEPTION_THROWN(
        view_->setPointClasses(std::vector<std::uint8_t>(n), colours, std::vector<std::uint8_t>(5)),
        std::invalid_argument);
    view_->colourByHeight();
  }

  void topViewSeesThePlate() {
    view_->setViewDirection(CloudView::Direction::Top);
    const QImage image = view_->renderToImage();
    wb::test::saveScreenshot(image, QStringLiteral("cloud_view_top.png"));
    // From above, the 120 x 80 plate (blue, z = 0) fills about half the width
    // and height of the view (the camera fits the bounding sphere).
    const auto px = wb::test::countPixels(image);
    QVERIFY2(px.blue > px.total / 6, qPrintable(QString("blue %1 of %2").arg(px.blue).arg(px.total)));
  }

  void sampleWhileCameraMoves() {
    view_->setViewDirection(CloudView::Direction::Isometric);
    QVERIFY(!view_->isShowingSample());
    const QPoint centre(view_->width() / 2, view_->height() / 2);
    auto send = [&](QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons buttons) {
      QMouseEvent event(type, at, view_->mapToGlobal(at), button, buttons, Qt::NoModifier);
      QApplication::sendEvent(view_.get(), &event);
    };
    send(QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
    QVERIFY(view_->isShowingSample());
    QElapsedTimer timer;
    timer.start();
    for (int k = 1; k <= 5; ++k) send(QEvent::MouseMove, centre + QPoint(8 * k, 3 * k), Qt::NoButton, Qt::LeftButton);
    const double sampleMs = timer.elapsed() / 5.0;
    QVERIFY(view_->isShowingSample());
    send(QEvent::MouseButtonRelease, centre + QPoint(40, 15), Qt::LeftButton, Qt::NoButton);
    // The whole cloud comes back a moment after the camera stops.
    QTRY_VERIFY_WITH_TIMEOUT(!view_->isShowingSample(), 5000);
    timer.restart();
    view_->renderToImage();
    qInfo("frame: %.1f ms with the %zu-point sample while moving, %lld ms for all %zu points at rest", sampleMs,
          view_->sampleSize(), static_cast<long long>(timer.elapsed()), view_->pointCount());
  }

  void vtkKeysDoNothing() {
    // VTK's own keys ('3' red-blue stereo, 'w' wireframe, 'r' camera reset)
    // are off: keys belong to the window's shortcuts.
    view_->setViewDirection(CloudView::Direction::Isometric);
    const auto before = wb::test::countPixels(view_->renderToImage());
    for (char key : {'3', 'w', 'r', 's'}) QTest::keyClick(view_.get(), key);
    const auto after = wb::test::countPixels(view_->renderToImage());
    QCOMPARE(after.coloured, before.coloured);
    QCOMPARE(after.blue, before.blue);
  }

  void overlaysDrawAndGo() {
    // A grey plane seen from the top, a large magenta marker at its centre:
    // the centre pixel turns magenta; removing the overlay brings the plane back.
    view_->setCloud(wb::test::makeGrid(100, 100, 1.0f, 0.0f));
    std::vector<std::uint8_t> grey(3 * view_->pointCount(), 128);
    view_->setPointColours(grey);
    view_->setViewDirection(CloudView::Direction::Top);
    view_->setPointSize(8.0f);  // no background between the grid's points
    auto centrePixel = [&] {
      const QImage image = view_->renderToImage();
      return image.pixelColor(image.width() / 2, image.height() / 2);
    };
    const QColor before = centrePixel();
    QVERIFY2(std::abs(before.red() - 128) < 10 && std::abs(before.green() - 128) < 10, qPrintable(before.name()));

    wb::Overlay overlay;
    wb::Overlay::Marker marker;
    marker.centre = Eigen::Vector3d(49.5, 49.5, 1.0);
    marker.radius_mm = 10.0;
    marker.colour = QColor(255, 0, 255);
    overlay.markers.push_back(marker);
    wb::Overlay::Frame frame;
    frame.length_mm = 30;
    frame.label = "F";
    overlay.frames.push_back(frame);
    view_->setOverlay("test", overlay);
    QCOMPARE(view_->overlayNames(), QStringList{"test"});
    const QColor on = centrePixel();
    QVERIFY2(on.red() > 150 && on.blue() > 150 && on.green() < 100, qPrintable(on.name()));
    wb::test::saveScreenshot(view_->renderToImage(), "cloud_view_overlay.png");

    view_->setOverlayVisible("test", false);
    QVERIFY(std::abs(centrePixel().green() - 128) < 10);
    view_->setOverlayVisible("test", true);
    view_->removeOverlay("test");
    QVERIFY(view_->overlayNames().isEmpty());
    QVERIFY(std::abs(centrePixel().green() - 128) < 10);
    view_->setPointSize(2.0f);
  }

  void smallCloudNeedsNoSample() {
    view_->setCloud(wb::test::makeGrid(100, 50, 1.0f));
    QCOMPARE(view_->pointCount(), std::size_t(5000));
    QCOMPARE(view_->sampleSize(), std::size_t(5000));
    view_->setCloud(nullptr);
    QCOMPARE(view_->pointCount(), std::size_t(0));
    const auto px = wb::test::countPixels(view_->renderToImage());
    QVERIFY2(px.blue < 200, qPrintable(QString("blue %1").arg(px.blue)));  // only the axes marker
  }

  // The height colours are made once, with the points, and shared: on a
  // 101 x 51 grid with z = 0.2 x (5151 points, all of them the sample) the
  // robust range is the 1st and 99th percentile of z by hand: 51 points per
  // column, so the 52nd lowest z is at x = 1 (0.2 mm) and the 52nd highest at
  // x = 99 (19.8 mm). x = 50 (z = 10) is then the middle of the map, x <= 1
  // its blue end and x >= 99 its red end. Showing them again uploads nothing.
  void heightColoursMadeOnceAndShared() {
    view_->setCloud(wb::test::makeGrid(101, 51, 1.0f, 0.2f));
    const int uploads = view_->colourUploads();
    const auto height = view_->heightColours();
    QVERIFY(height);
    QCOMPARE(height->size(), 3 * view_->pointCount());
    const wb::Rgb8 lo = wb::heightColour(0), hi = wb::heightColour(1);
    const auto& pts = *view_->cloud()->points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::uint8_t* c = height->data() + 3 * i;
      if (pts[i].x <= 1.0f) QVERIFY(c[0] == lo.r && c[1] == lo.g && c[2] == lo.b);
      if (pts[i].x >= 99.0f) QVERIFY(c[0] == hi.r && c[1] == hi.g && c[2] == hi.b);
      // Through the map's 1024-entry table: index floor(0.5 * 1023) = 511 of 1023, i.e. (60, 220, 90).
      if (pts[i].x == 50.0f) QVERIFY2(c[0] == 60 && c[1] == 220 && c[2] == 90, qPrintable(QString::number(i)));
    }
    view_->colourByHeight();  // already shown: nothing to do
    QCOMPARE(view_->colourUploads(), uploads);
    // In the view from above, the middle column (x = 50 +- 1 mm, z = 9.8 .. 10.2) is that green.
    view_->setViewDirection(CloudView::Direction::Top);
    const QImage image = view_->renderToImage().convertToFormat(QImage::Format_RGB32);
    int green = 0, other = 0;
    for (int y = image.height() / 2 - 5; y <= image.height() / 2 + 5; ++y)
      for (int x = image.width() / 2 - 5; x <= image.width() / 2 + 5; ++x) {
        const QRgb p = image.pixel(x, y);
        if (std::max({qRed(p), qGreen(p), qBlue(p)}) - std::min({qRed(p), qGreen(p), qBlue(p)}) < 60) continue;
        const bool near =
            std::abs(qRed(p) - 60) <= 12 && std::abs(qGreen(p) - 220) <= 12 && std::abs(qBlue(p) - 90) <= 12;
        (near ? green : other)++;
      }
    QVERIFY2(green >= 5 && other == 0, qPrintable(QStringLiteral("%1 green, %2 other").arg(green).arg(other)));
    view_->setPointColours(std::vector<std::uint8_t>(3 * view_->pointCount(), 200));
    QCOMPARE(view_->colourUploads(), uploads + 1);
    view_->colourByHeight();
    view_->colourByHeight();
    QCOMPARE(view_->colourUploads(), uploads + 2);
  }

 private:
  std::unique_ptr<CloudView> view_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  CloudViewTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_cloud_view.moc"
