// Tools > Find weld seam in image under Xvfb (issue 19 item 6): Alt+T, F
// opens the segmentation page; the bundled pipe frame's image is typed
// into the image field (its PREFIX.pcd and PREFIX.yaml are proposed), a click
// on Find the weld runs the network on the worker thread. The mask the page
// shows (the image view's mask, and the result's) is pixel for pixel the mask
// the real `weldbench-cli segment` writes for the same image, frame and
// parameters, and the ROI, mask size, confidence and skeleton samples are the
// CLI's. Show in the main window opens the frame's cloud there with the seam
// over it. A model file that is not a network, and an image that does not
// exist, show a message naming the file and leave the shown result as it was.
//
// The comparison runs twice, at two mask probabilities: the default (0.5) when
// some pixel reaches it, otherwise the largest value on a 0.01 grid that some
// pixel reaches; and the median of the network's probability over this image
// (to the panel's 0.001), which cuts the image into two large parts whatever
// the network says. (The untrained placeholder network of this branch gives
// every pixel 0.563-0.566: its mask at 0.5 is the whole image, and only the
// median run has a structured mask, a skeleton and 3-D seam points.) Should a
// run find no weld, the CLI must refuse it too, with the same message.
#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/vision/frame_io.h"
#include "algorithms/vision/weld_segmenter.h"
#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/segment/segment_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/image_overlay_view.h"

namespace {

const QString kPrefix = QStringLiteral(WB_SOURCE_DIR "/resources/samples/frames/pipe_frame");

// The real weldbench-cli's JSON result (null on failure; the error goes to the log).
nlohmann::json runCli(const QStringList& args) {
  QProcess cli;
  cli.start(QStringLiteral(WB_CLI_PATH), args);
  if (!cli.waitForFinished(180000) || cli.exitStatus() != QProcess::NormalExit || cli.exitCode() != 0) {
    qWarning("weldbench-cli: %s", cli.readAllStandardError().constData());
    return nullptr;
  }
  return nlohmann::json::parse(cli.readAllStandardOutput().toStdString(), nullptr, false);
}

// weldSegmenterDecl()'s mask probability (the CLI's --weld-probability).
const std::string kProbabilityKey = "weld_probability";

}  // namespace

class SegmentPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(wb::vision::weldSegmenterDecl().find(kProbabilityKey) != nullptr);
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/false));
    window_ = std::make_unique<wb::MainWindow>();
    window_->setPersistSettings(false);
    window_->setShowErrorDialogs(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));

    // The probability to compare at (see the top of the file).
    const cv::Mat image = wb::vision::readImage((kPrefix + QStringLiteral(".png")).toStdString());
    const cv::Mat p = wb::vision::WeldSegmenter().segment(image).probability;
    double lo = 0, hi = 0;
    cv::minMaxLoc(p, &lo, &hi);
    probability_ = hi >= 0.5 ? 0.5 : std::max(0.01, std::floor((hi - 1e-6) * 100) / 100);
    std::vector<float> values(p.begin<float>(), p.end<float>());
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    median_ = std::clamp(std::round(double(values[values.size() / 2]) * 1000) / 1000, 0.01, 0.99);
    qInfo("network probability over the image: %.4f to %.4f; comparing at %.2f and at the median %.3f", lo, hi,
          probability_, median_);
    QVERIFY2(hi >= 0.01, "the network gives no pixel a probability of 0.01 or more");
  }
  void cleanupTestCase() { window_.reset(); }

  void opensFromTheToolsMenu() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("segmentAction"));
    QVERIFY(action != nullptr);
    QCOMPARE(action->text(), QStringLiteral("&Find weld seam in image…"));
    auto* tools = window_->findChild<QMenu*>(QStringLiteral("toolsMenu"));
    QVERIFY(tools->actions().contains(action));
    // Alt+T opens Tools, F its "Find weld seam in image…".
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QSignalSpy triggered(action, &QAction::triggered);
    QTest::keyClick(window_.get(), Qt::Key_T, Qt::AltModifier);
    QTRY_VERIFY(qobject_cast<QMenu*>(QApplication::activePopupWidget()) != nullptr);
    QCOMPARE(QApplication::activePopupWidget()->objectName(), QStringLiteral("toolsMenu"));
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_F);
    QTRY_COMPARE(triggered.count(), 1);
    page_ = window_->findChild<wb::SegmentPage*>();
    QVERIFY(page_ != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(page_));
    QCOMPARE(page_->windowTitle(), QStringLiteral("Find weld seam in image"));
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("segmentRunButton"));
    QVERIFY(run && !run->isEnabled());  // no image yet
    QVERIFY(page_->result() == nullptr);
  }

  void proposesTheFrameBesideTheImage() {
    auto* image = page_->findChild<QLineEdit*>(QStringLiteral("segmentImageEdit"));
    QTest::keyClicks(image, kPrefix + QStringLiteral(".png"));
    QCOMPARE(page_->imageFile(), kPrefix + QStringLiteral(".png"));
    QCOMPARE(page_->cloudFile(), kPrefix + QStringLiteral(".pcd"));
    QCOMPARE(page_->intrinsicsFile(), kPrefix + QStringLiteral(".yaml"));
    QVERIFY(page_->modelFile().isEmpty());  // the shipped network
    QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("segmentRunButton"))->isEnabled());
  }

  void showsTheMaskTheCliWrites() { compareWithCli(probability_); }
  void showsTheMaskTheCliWritesAtTheMedianProbability() {
    compareWithCli(median_);
    if (QTest::currentTestFailed()) return;
    page_->resize(1500, 950);
    QTest::qWait(300);
    wb::test::saveScreenshot(page_->renderToImage(), "segment_page.png");
  }

 private:
  // One run of the page and of the CLI at mask probability `probability`, compared.
  void compareWithCli(double probability) {
    page_->segmenterParameters()->setValue(kProbabilityKey, probability);
    QCOMPARE(page_->segmenterParameters()->params()[kProbabilityKey].get<double>(), probability);
    QVERIFY(page_->segmenterParameters()->isValid());
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("segmentRunButton"));
    QSignalSpy done(page_, &wb::SegmentPage::finished);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(page_->isRunning() || !done.isEmpty());  // the event loop goes on while the network runs
    QVERIFY(done.wait(120000));
    const bool ok = done.takeFirst().at(0).toBool();
    const QString maskPath = dir_.filePath(QStringLiteral("cli_mask_%1.png").arg(probability));
    const QStringList args = {QStringLiteral("segment"),
                              kPrefix + QStringLiteral(".png"),
                              QStringLiteral("--cloud"),
                              kPrefix + QStringLiteral(".pcd"),
                              QStringLiteral("--intrinsics"),
                              kPrefix + QStringLiteral(".yaml"),
                              QStringLiteral("--weld-probability"),
                              QString::number(probability, 'g', 17),
                              QStringLiteral("-o"),
                              maskPath,
                              QStringLiteral("--json"),
                              QStringLiteral("-")};
    if (!ok) {
      // Only "no weld" may fail, and then the CLI refuses it too.
      const QString status = page_->statusText();
      QVERIFY2(status.contains(QStringLiteral("the network found no weld")), qPrintable(status));
      QProcess cli;
      cli.start(QStringLiteral(WB_CLI_PATH), args);
      QVERIFY(cli.waitForFinished(180000));
      QVERIFY(cli.exitCode() != 0);
      QVERIFY2(QString::fromUtf8(cli.readAllStandardError()).contains(QStringLiteral("the network found no weld")),
               "the CLI found a weld where the page found none");
      qInfo("no weld at %.3f, in both", probability);
      return;
    }
    const wb::SegmentResult* r = page_->result();
    QVERIFY(r != nullptr);
    QVERIFY(r->withFrame);

    // The CLI on the same files and parameters.
    const nlohmann::json cli = runCli(args);
    QVERIFY(cli.is_object());
    const cv::Mat cliMask = cv::imread(maskPath.toStdString(), cv::IMREAD_UNCHANGED);
    QVERIFY(!cliMask.empty());
    QCOMPARE(cliMask.type(), CV_8UC1);

    // The mask the image view shows, pixel for pixel the CLI's; the result's too.
    const QImage shown = page_->imageView()->mask();
    QCOMPARE(shown.width(), cliMask.cols);
    QCOMPARE(shown.height(), cliMask.rows);
    std::size_t differ = 0, set = 0, overlayDiffers = 0;
    const QImage overlay = page_->imageView()->maskOverlay();
    for (int y = 0; y < cliMask.rows; ++y)
      for (int x = 0; x < cliMask.cols; ++x) {
        const int expected = cliMask.at<std::uint8_t>(y, x);
        set += expected != 0;
        if (shown.constScanLine(y)[x] != expected) ++differ;
        if (r->segmentation.mask.at<std::uint8_t>(y, x) != expected) ++differ;
        if ((qAlpha(overlay.pixel(x, y)) != 0) != (expected != 0)) ++overlayDiffers;
      }
    QCOMPARE(differ, std::size_t(0));
    QCOMPARE(overlayDiffers, std::size_t(0));
    QCOMPARE(set, cli["mask_pixels"].get<std::size_t>());
    QVERIFY(set > 0);
    qInfo("at %.3f: %zu mask pixels of %d, the same in both; %zu skeleton samples, %zu with a depth", probability, set,
          cliMask.cols * cliMask.rows, r->skeleton.samples.size(), r->skeleton.points.size());

    // The numbers: ROI, size, confidence, the skeleton's samples, the 3-D points.
    const auto& roi = cli["roi"];
    QCOMPARE(r->segmentation.roi, cv::Rect(roi[0].get<int>(), roi[1].get<int>(), roi[2].get<int>(), roi[3].get<int>()));
    QCOMPARE(page_->imageView()->rectangle(),
             QRect(roi[0].get<int>(), roi[1].get<int>(), roi[2].get<int>(), roi[3].get<int>()));
    QCOMPARE(r->segmentation.mask_pixels, cli["mask_pixels"].get<std::size_t>());
    QCOMPARE(r->segmentation.confidence, cli["confidence"].get<double>());
    const QString summary = page_->summaryText();
    QVERIFY2(summary.contains(QStringLiteral("ROI: x %1, y %2, %3 × %4 px")
                                  .arg(roi[0].get<int>())
                                  .arg(roi[1].get<int>())
                                  .arg(roi[2].get<int>())
                                  .arg(roi[3].get<int>())),
             qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Mask: %1 pixels").arg(set)), qPrintable(summary));
    const auto& samples = cli["skeleton_points"];
    QCOMPARE(r->skeleton.samples.size(), samples.size());
    QCOMPARE(page_->imageView()->path().size(), int(samples.size()));
    for (std::size_t i = 0; i < samples.size(); ++i) {
      QCOMPARE(r->skeleton.samples[i].x, samples[i][0].get<double>());
      QCOMPARE(r->skeleton.samples[i].y, samples[i][1].get<double>());
    }
    QCOMPARE(r->skeleton.points.size(), cli["points"].get<std::size_t>());
    QCOMPARE(r->roiPoints, cli["roi_points"].get<std::size_t>());
    // The frame in 3-D with the seam's points over it, when the skeleton has them.
    QVERIFY(page_->view()->isVisible());
    QVERIFY(page_->view()->pointCount() > 0);
    QCOMPARE(page_->view()->overlayNames().contains(QStringLiteral("segment_seam")), r->skeleton.points.size() >= 2);
  }

 private slots:

  // Show in the main window: the frame's cloud opened there, the seam's 3-D samples drawn over it.
  void showsTheSeamInTheMainWindow() {
    auto* button = page_->findChild<QPushButton*>(QStringLiteral("segmentMainViewButton"));
    QVERIFY(button != nullptr);
    const wb::SegmentResult* r = page_->result();
    QCOMPARE(button->isEnabled(), r->skeleton.points.size() >= 2);
    if (!button->isEnabled()) QSKIP("this network's mask gives no 3-D seam on the pipe frame");
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(shown.wait(60000));
    QCOMPARE(QFileInfo(window_->currentFile()), QFileInfo(kPrefix + QStringLiteral(".pcd")));
    QTRY_VERIFY(window_->view()->overlayNames().contains(QStringLiteral("segment_seam")));
    // Asked again with the cloud shown: no second load, the seam stays.
    QTest::mouseClick(button, Qt::LeftButton);
    QTest::qWait(200);
    QCOMPARE(shown.count(), 1);
    QVERIFY(window_->view()->overlayNames().contains(QStringLiteral("segment_seam")));
    wb::test::saveScreenshot(window_->grabWindowImage(), "segment_main_window.png");
  }

  void aBadModelShowsItsMessageAndKeepsTheResult() {
    const wb::SegmentResult* before = page_->result();
    const QImage maskBefore = page_->imageView()->mask();
    const QString summaryBefore = page_->summaryText();
    const QString bad = dir_.filePath(QStringLiteral("not_a_network.onnx"));
    std::ofstream(bad.toStdString()) << "this is not an ONNX network\n";
    auto* model = page_->findChild<QLineEdit*>(QStringLiteral("segmentModelEdit"));
    QTest::keyClicks(model, bad);
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("segmentRunButton"));
    QSignalSpy done(page_, &wb::SegmentPage::finished);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    auto* status = page_->findChild<QLabel*>(QStringLiteral("segmentStatus"));
    QVERIFY2(page_->statusText().contains(bad), qPrintable(page_->statusText()));
    QVERIFY2(!page_->statusText().contains(QLatin1Char('\n')), qPrintable(page_->statusText()));
    QCOMPARE(status->property("tone").toInt(), 2);  // an error
    QCOMPARE(page_->result(), before);
    QCOMPARE(page_->imageView()->mask(), maskBefore);
    QCOMPARE(page_->summaryText(), summaryBefore);

    // An image that does not exist: the same (its frame fields are left as they are).
    model->clear();
    auto* image = page_->findChild<QLineEdit*>(QStringLiteral("segmentImageEdit"));
    image->clear();
    page_->setCloudFile(QString());
    page_->setIntrinsicsFile(QString());
    const QString missing = dir_.filePath(QStringLiteral("no_such_image.png"));
    QTest::keyClicks(image, missing);
    QVERIFY(page_->cloudFile().isEmpty());
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(page_->statusText().contains(missing), qPrintable(page_->statusText()));
    QCOMPARE(page_->result(), before);
    QCOMPARE(page_->imageView()->mask(), maskBefore);
  }

  // The page follows a language switch, and its results are written in the new language at the next run
  // (screenshots segment_page_de.png and segment_page_zh_CN.png beside the others, to be looked at).
  void followsTheLanguage() {
    page_->setImageFile(kPrefix + QStringLiteral(".png"));
    QCOMPARE(page_->cloudFile(), kPrefix + QStringLiteral(".pcd"));
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("segmentRunButton"));
    const struct {
      const char* code;
      QString runText, legend, summary;
    } languages[] = {{"de", QStringLiteral("Naht finden"), QStringLiteral("Nahtmaske"), QStringLiteral("Konfidenz: ")},
                     {"zh_CN", QStringLiteral("查找焊缝"), QStringLiteral("焊缝掩膜"), QStringLiteral("置信度：")}};
    auto* legend = page_->findChild<QLabel*>(QStringLiteral("segmentLegend"));
    for (const auto& l : languages) {
      window_->findChild<QAction*>(QStringLiteral("languageAction_") + QLatin1String(l.code))->trigger();
      QTRY_COMPARE(run->text(), l.runText);
      // The legend (made with arg()) and the shown result's numbers follow at once.
      QVERIFY2(legend->text().contains(l.legend), qPrintable(legend->text()));
      QVERIFY2(page_->summaryText().startsWith(l.summary), qPrintable(page_->summaryText()));
      QSignalSpy done(page_, &wb::SegmentPage::finished);
      QTest::mouseClick(run, Qt::LeftButton);
      QVERIFY(done.wait(60000));
      QCOMPARE(done.takeFirst().at(0).toBool(), true);
      QVERIFY2(page_->summaryText().startsWith(l.summary), qPrintable(page_->summaryText()));
      QTest::qWait(300);
      wb::test::saveScreenshot(page_->renderToImage(), QStringLiteral("segment_page_%1.png").arg(l.code));
    }
    window_->findChild<QAction*>(QStringLiteral("languageAction_en"))->trigger();
    QTRY_COMPARE(run->text(), QStringLiteral("Find the weld"));
    QVERIFY(page_->summaryText().startsWith(QStringLiteral("Confidence: ")));
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<wb::MainWindow> window_;
  wb::SegmentPage* page_ = nullptr;
  double probability_ = 0.5, median_ = 0.5;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  SegmentPageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_segment_page.moc"
