// Image regression tests in the manner of F3D's f3dTest.cmake: the real main
// window and each tool page, on the hand-made T-joint, grabbed (the 3-D views
// painted in) and compared with a baseline PNG under tests/gui/baselines/.
// A picture fails when more than kMaxDifferentFraction of its pixels differ
// from the baseline by more than kChannelTolerance in a colour channel; the
// actual picture and a difference image are then written beside the other
// screenshots. Refresh the baselines on purpose with tests/gui/update-baselines
// (WB_UPDATE_BASELINES=1), and look at them before committing.
#include <QDir>
#include <QPainter>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "algorithms/io/cloud_io.h"
#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/planning/planning_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/view/cloud_view.h"

using wb::MainWindow;

namespace {

constexpr int kChannelTolerance = 40;             // of 255: antialiasing and rounding differ a little
constexpr double kMaxDifferentFraction = 0.0004;  // 0.04 % of the picture, ~400 pixels of 1280 x 800: a
                                                  // timing like "2.4 ms" may change, a label may not
constexpr int kLoadTimeoutMs = 60000;
const QString kScanDir = QStringLiteral("/tmp/weldbench-baselines");

struct Comparison {
  bool sameSize = false;
  long long different = 0, total = 0;
  QImage diff;  // differing pixels red on a dimmed copy of the baseline
  double fraction() const { return total ? double(different) / double(total) : 1.0; }
  bool passes() const { return sameSize && fraction() <= kMaxDifferentFraction; }
};

Comparison compareImages(const QImage& actualIn, const QImage& baselineIn) {
  Comparison c;
  const QImage actual = actualIn.convertToFormat(QImage::Format_RGB32);
  const QImage baseline = baselineIn.convertToFormat(QImage::Format_RGB32);
  c.sameSize = actual.size() == baseline.size();
  if (!c.sameSize) return c;
  c.total = qint64(actual.width()) * actual.height();
  c.diff = QImage(actual.size(), QImage::Format_RGB32);
  for (int y = 0; y < actual.height(); ++y) {
    const QRgb* a = reinterpret_cast<const QRgb*>(actual.constScanLine(y));
    const QRgb* b = reinterpret_cast<const QRgb*>(baseline.constScanLine(y));
    QRgb* d = reinterpret_cast<QRgb*>(c.diff.scanLine(y));
    for (int x = 0; x < actual.width(); ++x) {
      const int delta = std::max({std::abs(qRed(a[x]) - qRed(b[x])), std::abs(qGreen(a[x]) - qGreen(b[x])),
                                  std::abs(qBlue(a[x]) - qBlue(b[x]))});
      const bool differs = delta > kChannelTolerance;
      c.different += differs;
      d[x] = differs ? qRgb(255, 0, 0) : qRgb(qRed(b[x]) / 3, qGreen(b[x]) / 3, qBlue(b[x]) / 3);
    }
  }
  return c;
}

QString baselinePath(const QString& name) {
  return QStringLiteral(WB_SOURCE_DIR "/tests/gui/baselines/%1.png").arg(name);
}

bool updating() { return qEnvironmentVariableIsSet("WB_UPDATE_BASELINES"); }

// Compares `image` with the baseline `name` (or writes it when updating).
void checkBaseline(const QImage& image, const QString& name) {
  QVERIFY2(!image.isNull(), qPrintable(name + ": nothing was grabbed"));
  const QString path = baselinePath(name);
  if (updating()) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    QVERIFY2(image.save(path), qPrintable(path + ": cannot write the baseline"));
    qInfo("wrote the baseline %s", qPrintable(path));
    return;
  }
  const QImage baseline(path);
  QVERIFY2(!baseline.isNull(), qPrintable(path + ": no baseline (run tests/gui/update-baselines and look at it)"));
  const Comparison c = compareImages(image, baseline);
  qInfo("%s: %lld pixels differ", qPrintable(name), c.different);
  if (!c.passes()) {
    const QString actualPath = wb::test::saveScreenshot(image, QStringLiteral("baseline_actual_%1.png").arg(name));
    if (!c.diff.isNull()) wb::test::saveScreenshot(c.diff, QStringLiteral("baseline_diff_%1.png").arg(name));
    QFAIL(qPrintable(c.sameSize
                         ? QStringLiteral("%1: %2 of %3 pixels (%4 %) differ from the baseline (at most %5 % may); the "
                                          "picture is %6")
                               .arg(name)
                               .arg(c.different)
                               .arg(c.total)
                               .arg(100.0 * c.fraction(), 0, 'f', 3)
                               .arg(100.0 * kMaxDifferentFraction, 0, 'f', 2)
                               .arg(actualPath)
                         : QStringLiteral("%1: %2x%3, the baseline is %4x%5")
                               .arg(name)
                               .arg(image.width())
                               .arg(image.height())
                               .arg(baseline.width())
                               .arg(baseline.height())));
  }
}

// Lets queued work (layouts, a page's first render) finish.
void settle() {
  for (int i = 0; i < 5; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(50);
  }
}

}  // namespace

class BaselineTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    // The pages print the scan's path: a fixed one, so that every clone draws the same text.
    QVERIFY(QDir().mkpath(kScanDir));
    scan_ = QDir(kScanDir).filePath(QStringLiteral("tjoint.pcd"));
    try {
      wb::writePcd(*wb::test::makeTJoint(), scan_.toStdString());
    } catch (const std::exception& e) {
      QFAIL(e.what());
    }
    window_ = std::make_unique<MainWindow>();
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(scan_);
    QVERIFY(shown.wait(kLoadTimeoutMs));
    settle();
  }

  // The comparison itself: a picture against itself passes; a 30 x 30
  // square painted over it (0.09 % of 1280 x 800) fails; a size change fails.
  void theComparisonCatchesAChange() {
    const QImage image = window_->grabWindowImage();
    QVERIFY(compareImages(image, image).passes());
    QImage changed = image.copy();
    QPainter(&changed).fillRect(QRect(100, 100, 30, 30), Qt::magenta);
    const Comparison c = compareImages(changed, image);
    QVERIFY(!c.passes());
    QCOMPARE(c.different, 900LL);
    QVERIFY(!compareImages(image.copy(0, 0, 100, 100), image).passes());
  }

  void mainWindowViews_data() {
    QTest::addColumn<int>("direction");
    QTest::addColumn<QString>("name");
    QTest::newRow("isometric") << int(wb::CloudView::Direction::Isometric) << "main_window_isometric";
    QTest::newRow("top") << int(wb::CloudView::Direction::Top) << "main_window_top";
    QTest::newRow("front") << int(wb::CloudView::Direction::Front) << "main_window_front";
    QTest::newRow("side") << int(wb::CloudView::Direction::Side) << "main_window_side";
  }
  void mainWindowViews() {
    QFETCH(int, direction);
    QFETCH(QString, name);
    auto* view = window_->findChild<wb::CloudView*>();
    QVERIFY(view);
    view->setViewDirection(wb::CloudView::Direction(direction));
    settle();
    checkBaseline(window_->grabWindowImage(), name);
  }

  void toolPages_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("hand-eye") << "page_handeye";
    QTest::newRow("planning") << "page_planning";
    QTest::newRow("ucs") << "page_ucs";
    QTest::newRow("inspection") << "page_inspection";
  }
  void toolPages() {
    QFETCH(QString, name);
    QWidget* page = name == QLatin1String("page_handeye")    ? window_->showHandEyePage()
                    : name == QLatin1String("page_planning") ? static_cast<QWidget*>(window_->showPlanningPage())
                    : name == QLatin1String("page_ucs")      ? window_->showUcsPage()
                                                             : window_->showInspectionPage();
    QVERIFY(page);
    page->resize(1280, 800);
    QVERIFY(QTest::qWaitForWindowExposed(page));
    settle();
    checkBaseline(wb::grabWithViews(page), name);
    page->close();
  }

  void cleanupTestCase() { window_.reset(); }

 private:
  QTemporaryDir dir_;
  QString scan_;
  std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  BaselineTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_baselines.moc"
