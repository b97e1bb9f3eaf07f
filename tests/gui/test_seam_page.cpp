// Tools > Seam from images under Xvfb (issue 15 item 8). A pipe frame is
// rendered by the real `weldbench-cli simulate pipe --frame` (2.15 MP, 0.15 mm
// pixels: the bundled pipe frame's 0.5 mm pixels give no groove the seam test
// accepts, which is the refusal case below) and opened through the main
// window (File > Open frame… without its dialog); Alt+T, E opens the page,
// which is offered that frame. A click on "Find the seam" runs it on the
// worker thread; the seam chains, the chains in the ROI and the fit RMS the
// page shows, its CSV and its hand-off to the pipe-intersection planner, are
// those of the real `weldbench-cli seam --json -` (and `saddle --seam`) on the
// same files and options: the whole image, a rectangle drawn with the mouse,
// the grey-level rule (on the image, and on the view rendered at high exposure: --roi-image; one of another size
// is refused as the CLI refuses it), and the paper001 method; and on a stereo pair (seed 004's S seam rendered by
// simulate narrow-seam --stereo) with the default and paper004 methods against seam --left --right --stereo. A rejected
// chain's tool tip says why. Moving the upper gradient threshold redraws the edges (the preview's edges are
// findSeamEdges' for the final value, however many values the slider passed through). A run cancelled keeps the shown
// seam. An ROI outside the image, an ROI without a chain and the bundled frame (no seam) are refused with the CLI's
// reason, and the shown seam stays.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QHelpEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QToolButton>
#include <QToolTip>
#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "algorithms/vision/frame_io.h"
#include "algorithms/vision/seam_lift.h"
#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/planning/planning_page.h"
#include "app/gui/tools/seam/seam_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/charts/series_chart.h"
#include "widgets/number_text.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/image_overlay_view.h"

namespace {

const QString kBundled = QStringLiteral(WB_SOURCE_DIR "/resources/samples/frames/pipe_frame");

struct CliRun {
  int exitCode = -1;
  QString stderrText;
  nlohmann::json json;
};

CliRun runCli(const QStringList& args) {
  CliRun r;
  QProcess cli;
  cli.start(QStringLiteral(WB_CLI_PATH), args);
  if (!cli.waitForFinished(180000) || cli.exitStatus() != QProcess::NormalExit) return r;
  r.exitCode = cli.exitCode();
  r.stderrText = QString::fromUtf8(cli.readAllStandardError());
  if (r.exitCode == 0)
    r.json = nlohmann::json::parse(cli.readAllStandardOutput().toStdString(), nullptr, false);
  else
    qInfo("weldbench-cli: %s", qPrintable(r.stderrText.trimmed()));
  return r;
}

// The --roi the CLI takes for the page's ROI.
QString roiArgument(const QRect& r) {
  return QStringLiteral("%1,%2,%3,%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

void sendMouse(QWidget* target, QEvent::Type type, const QPoint& pos, Qt::MouseButtons buttons) {
  QMouseEvent event(type, pos, target->mapToGlobal(pos), Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(target, &event);
}

}  // namespace

class SeamPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    prefix_ = dir_.filePath(QStringLiteral("pipe"));
    const CliRun sim =
        runCli({QStringLiteral("simulate"), QStringLiteral("pipe"), QStringLiteral("--seed"), QStringLiteral("1"),
                QStringLiteral("--frame"), prefix_, QStringLiteral("--json"), QStringLiteral("-")});
    QCOMPARE(sim.exitCode, 0);
    // The same view at high exposure, for the grey-level rule's --roi-image.
    const CliRun bright =
        runCli({QStringLiteral("simulate"), QStringLiteral("pipe"), QStringLiteral("--seed"), QStringLiteral("1"),
                QStringLiteral("--exposure"), QStringLiteral("2.5"), QStringLiteral("--frame"),
                dir_.filePath(QStringLiteral("bright")), QStringLiteral("--json"), QStringLiteral("-")});
    QCOMPARE(bright.exitCode, 0);
    // A stereo pair of seed 004's S seam (827 x 1133 each), as the CLI's tests render it.
    QVERIFY(QDir(dir_.path()).mkpath(QStringLiteral("pair")));
    const CliRun pair = runCli({QStringLiteral("simulate"), QStringLiteral("narrow-seam"), QStringLiteral("--path"),
                                QStringLiteral("s_curve"), QStringLiteral("--seed"), QStringLiteral("3"),
                                QStringLiteral("--stereo"), dir_.filePath(QStringLiteral("pair")) + QLatin1Char('/'),
                                QStringLiteral("--json"), QStringLiteral("-")});
    QCOMPARE(pair.exitCode, 0);
    window_ = std::make_unique<wb::MainWindow>();
    window_->setPersistSettings(false);
    window_->setShowErrorDialogs(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    window_->openFrame(prefix_ + QStringLiteral(".png"));
    QVERIFY(shown.wait(120000));
  }
  void cleanupTestCase() { window_.reset(); }

  void opensFromTheToolsMenuWithTheShownFrame() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("seamAction"));
    QVERIFY(action != nullptr);
    QCOMPARE(action->text(), QStringLiteral("S&eam from images…"));
    QVERIFY(window_->findChild<QMenu*>(QStringLiteral("toolsMenu"))->actions().contains(action));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QSignalSpy triggered(action, &QAction::triggered);
    QTest::keyClick(window_.get(), Qt::Key_T, Qt::AltModifier);
    QTRY_VERIFY(qobject_cast<QMenu*>(QApplication::activePopupWidget()) != nullptr);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_E);
    QTRY_COMPARE(triggered.count(), 1);
    page_ = window_->findChild<wb::SeamPage*>();
    QVERIFY(page_ != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(page_));
    QCOMPARE(page_->windowTitle(), QStringLiteral("Seam from images"));
    QCOMPARE(page_->imageFile(), prefix_ + QStringLiteral(".png"));
    QCOMPARE(page_->cloudFile(), prefix_ + QStringLiteral(".pcd"));
    QCOMPARE(page_->intrinsicsFile(), prefix_ + QStringLiteral(".yaml"));
    QVERIFY(page_->result() == nullptr);
    QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("seamRunButton"))->isEnabled());
    QVERIFY(!page_->findChild<QPushButton*>(QStringLiteral("seamSaveButton"))->isEnabled());
    // The preview of the frame's edges comes without a click.
    QTRY_VERIFY_WITH_TIMEOUT(page_->previewCount() > 0 && !page_->isPreviewing(), 60000);
    QVERIFY(cv::countNonZero(page_->previewEdges()) > 1000);
    QVERIFY(page_->previewChainCount() > 0);
    QCOMPARE(std::size_t(page_->imageView()->chains().size()), page_->previewChainCount());
    QCOMPARE(page_->imageView()->image().width(), 1467);
  }

  void findsWhatTheCliFindsOnTheWholeImage() {
    page_->setRoiMode(wb::SeamPage::RoiMode::WholeImage);
    compareWithCli({});
  }

  void findsWhatTheCliFindsInADrawnRectangle() {
    // Draw over the seam (the visible seam's true pixels and 25 px round them) with the mouse.
    QTest::mouseClick(page_->drawRoiButton(), Qt::LeftButton);
    QVERIFY(page_->imageView()->isRectangleDrawing());
    QCOMPARE(page_->roiMode(), wb::SeamPage::RoiMode::Drawn);
    // Nothing drawn yet: the preview says what to do, and a run would refuse.
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing() && page_->previewText().startsWith(QStringLiteral(
                                                           "Draw the region of interest on the image first")),
                             30000);
    QWidget* viewport = page_->imageView()->viewport();
    const QPoint from = page_->imageView()->mapFromScene(QPointF(508.5, 716.5));
    const QPoint to = page_->imageView()->mapFromScene(QPointF(957.5, 939.5));
    QSignalSpy drawn(page_->imageView(), &wb::ImageOverlayView::rectangleDrawn);
    sendMouse(viewport, QEvent::MouseButtonPress, from, Qt::LeftButton);
    sendMouse(viewport, QEvent::MouseMove, (from + to) / 2, Qt::LeftButton);
    sendMouse(viewport, QEvent::MouseMove, to, Qt::LeftButton);
    sendMouse(viewport, QEvent::MouseButtonRelease, to, Qt::NoButton);
    QCOMPARE(drawn.count(), 1);
    QVERIFY(!page_->imageView()->isRectangleDrawing());  // back to panning
    const QRect roi = page_->roi();
    qInfo("drawn ROI %d,%d %dx%d", roi.x(), roi.y(), roi.width(), roi.height());
    // Within a screen pixel's worth of image pixels of the corners dragged over.
    const double perScreenPixel = 1 / page_->imageView()->transform().m11();
    QVERIFY(std::abs(roi.left() - 508) <= perScreenPixel + 1 && std::abs(roi.top() - 716) <= perScreenPixel + 1);
    QVERIFY(std::abs(roi.right() - 957) <= perScreenPixel + 1 && std::abs(roi.bottom() - 939) <= perScreenPixel + 1);
    QCOMPARE(page_->imageView()->rectangle(), roi);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    compareWithCli({QStringLiteral("--roi"), roiArgument(roi)});
    if (QTest::currentTestFailed()) return;
    drawnRoi_ = roi;

    // The rejected chains are grey, dashed, and say why when hovered.
    const wb::SeamPageResult* r = page_->result();
    QVERIFY(!r->seam.rejected_chains.empty());
    const auto chains = page_->imageView()->chains();
    int rejected = -1;
    for (int k = 0; k < chains.size(); ++k)
      if (chains[k].dimmed) rejected = k;
    QVERIFY(rejected >= 0);
    QVERIFY2(chains[rejected].toolTip.startsWith(QStringLiteral("rejected: only ")),
             qPrintable(chains[rejected].toolTip));
    QVERIFY(chains[rejected].toolTip.contains(QStringLiteral("a seam chain needs 30 %")));
    const QPointF pixel = chains[rejected].pixels[chains[rejected].pixels.size() / 2];
    const QPoint at = page_->imageView()->mapFromScene(pixel + QPointF(0.5, 0.5));
    const int under = page_->imageView()->chainAt(at);
    QVERIFY(under >= 0);
    QHelpEvent help(QEvent::ToolTip, at, viewport->mapToGlobal(at));
    QApplication::sendEvent(viewport, &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QCOMPARE(QToolTip::text(), chains[under].toolTip);
    QToolTip::hideText();

    // The 3-D seam over the frame's cloud.
    QVERIFY(page_->view()->cloud() != nullptr);
    QVERIFY(page_->view()->overlayNames().contains(QStringLiteral("seam_from_images")));
    page_->resize(1500, 950);
    QTest::qWait(300);
    wb::test::saveScreenshot(page_->renderToImage(), "seam_page.png");
  }

  void findsWhatTheCliFindsWithTheDeepestPixelMethod() {
    QVERIFY(!drawnRoi_.isEmpty());
    auto* method = qobject_cast<QComboBox*>(page_->seamParameters()->editor("method"));
    QVERIFY(method != nullptr);
    const int paper001 = method->findData(QStringLiteral("paper001"));
    method->setCurrentIndex(paper001 >= 0 ? paper001 : 1);
    QCOMPARE(page_->seamParameters()->params()["method"].get<std::string>(), std::string("paper001"));
    compareWithCli(
        {QStringLiteral("--roi"), roiArgument(drawnRoi_), QStringLiteral("--method"), QStringLiteral("paper001")});
    QVERIFY(page_->summaryText().contains(QStringLiteral("(paper001)")));
    method->setCurrentIndex(method->findText(QStringLiteral("Default")));
    QCOMPARE(page_->seamParameters()->params()["method"].get<std::string>(), std::string("default"));
  }

  void findsWhatTheCliFindsWithTheGreyRule() {
    page_->setRoiMode(wb::SeamPage::RoiMode::GreyRule);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing() && !page_->roi().isEmpty(), 30000);
    compareWithCli({QStringLiteral("--roi"), QStringLiteral("grey")});
    if (QTest::currentTestFailed()) return;
    QCOMPARE(roiArgument(page_->roi()), roiArgument(QRect(cli_["roi"][0].get<int>(), cli_["roi"][1].get<int>(),
                                                          cli_["roi"][2].get<int>(), cli_["roi"][3].get<int>())));
    const QRect onImage = page_->roi();

    // On the view taken at high exposure (--roi-image): another region, the CLI's.
    const QString bright = dir_.filePath(QStringLiteral("bright.png"));
    page_->setRoiImageFile(bright);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing() && page_->roi() != onImage, 30000);
    compareWithCli({QStringLiteral("--roi"), QStringLiteral("grey"), QStringLiteral("--roi-image"), bright});
    if (QTest::currentTestFailed()) return;
    QCOMPARE(roiArgument(page_->roi()), roiArgument(QRect(cli_["roi"][0].get<int>(), cli_["roi"][1].get<int>(),
                                                          cli_["roi"][2].get<int>(), cli_["roi"][3].get<int>())));
    // One of another size is refused, as the CLI refuses it.
    const QString small = kBundled + QStringLiteral(".png");
    page_->setRoiImageFile(small);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    const CliRun cli =
        runCli(cliArgs({QStringLiteral("--roi"), QStringLiteral("grey"), QStringLiteral("--roi-image"), small}));
    QCOMPARE(cli.exitCode, 2);
    QVERIFY(cli.stderrText.contains(QStringLiteral("is 440 x 440 but")));
    runExpectingRefusal(cli, page_->result());
    page_->setRoiImageFile(QString());
  }

  void movingAThresholdRedrawsTheEdges() {
    page_->setRoiMode(wb::SeamPage::RoiMode::WholeImage);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    const int before = cv::countNonZero(page_->previewEdges());
    const int previews = page_->previewCount();
    QSlider* slider = page_->seamParameters()->slider("high_gradient");
    QVERIFY(slider != nullptr);
    // A drag: the slider passes through many values before the first preview is back.
    slider->setFocus();
    const int start = slider->value();
    for (int i = 1; i <= 25; ++i) slider->setValue(start + i * std::max(1, slider->maximum() / 2000));
    QVERIFY(page_->isPreviewing());
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    const int after = cv::countNonZero(page_->previewEdges());
    qInfo("edge pixels %d -> %d, %d previews for 25 slider values", before, after, page_->previewCount() - previews);
    QVERIFY(after < before);                         // a higher upper threshold keeps fewer edges
    QVERIFY(page_->previewReusedGradients());        // the smoothing and the image stayed: only the thresholds moved
    QVERIFY(page_->previewCount() - previews < 25);  // later values replaced earlier ones while a preview ran
    // The edges shown are the library's for the values the panel holds now (the latest).
    wb::vision::EdgeOptions e;
    wb::vision::ChainOptions c;
    wb::vision::edgeChainOptionsFrom(page_->seamParameters()->params(), e, c);
    const cv::Mat image = wb::vision::readImage((prefix_ + QStringLiteral(".png")).toStdString());
    const wb::vision::SeamEdges expected = wb::vision::findSeamEdges(image, e, c);
    QCOMPARE(cv::countNonZero(expected.map.edges != page_->previewEdges()), 0);
    QCOMPARE(page_->previewChainCount(), expected.chains.size());
    QCOMPARE(std::size_t(page_->imageView()->chains().size()), expected.chains.size());
    page_->seamParameters()->resetToDefaults();
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    QCOMPARE(cv::countNonZero(page_->previewEdges()), before);
  }

  void cancelsARunAndKeepsTheShownSeam() {
    const wb::SeamPageResult* shown = page_->result();
    QVERIFY(shown != nullptr);
    const QString summary = page_->summaryText();
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("seamRunButton"));
    auto* cancel = page_->findChild<QPushButton*>(QStringLiteral("seamCancelButton"));
    QVERIFY(!cancel->isEnabled());
    QSignalSpy done(page_, &wb::SeamPage::finished);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(page_->isRunning());
    QVERIFY(cancel->isEnabled() && !run->isEnabled());
    QTest::mouseClick(cancel, Qt::LeftButton);  // before the frame is read: the job stops at its next check
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QCOMPARE(page_->statusText(), QStringLiteral("Cancelled; the shown seam is unchanged."));
    QCOMPARE(page_->result(), shown);
    QCOMPARE(page_->summaryText(), summary);
    QVERIFY(run->isEnabled() && !cancel->isEnabled());
  }

  void refusesAnRoiOutsideTheImage() {
    const wb::SeamPageResult* shown = page_->result();
    QVERIFY(shown != nullptr);
    const double rms = shown->seam.fit.rms_mm;
    const QString summary = page_->summaryText();
    page_->setRoi(QRect(1400, 1400, 200, 200));
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    QVERIFY2(page_->previewText().contains(QStringLiteral("is not inside the 1467 × 1467 image")),
             qPrintable(page_->previewText()));
    QSignalSpy done(page_, &wb::SeamPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("seamRunButton")), Qt::LeftButton);
    QTRY_COMPARE(done.count(), 1);
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(page_->statusText().contains(QStringLiteral("x 1400, y 1400, 200 × 200 px is not inside the 1467 × 1467 "
                                                         "image; nothing was changed")),
             qPrintable(page_->statusText()));
    QCOMPARE(page_->result(), shown);
    QCOMPARE(page_->result()->seam.fit.rms_mm, rms);
    QCOMPARE(page_->summaryText(), summary);
    // The CLI refuses it too.
    const CliRun cli = runCli(cliArgs({QStringLiteral("--roi"), QStringLiteral("1400,1400,200,200")}));
    QCOMPARE(cli.exitCode, 2);
    QVERIFY(cli.stderrText.contains(QStringLiteral("not inside the 1467 x 1467 image")));
  }

  void refusesAnRoiWithoutAChainAsTheCliDoes() {
    const wb::SeamPageResult* shown = page_->result();
    page_->setRoi(QRect(0, 0, 60, 60));  // the background table's corner: no edge there
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    QCOMPARE(page_->previewChainCount(), std::size_t(0));
    const CliRun cli = runCli(cliArgs({QStringLiteral("--roi"), QStringLiteral("0,0,60,60")}));
    QCOMPARE(cli.exitCode, 2);
    runExpectingRefusal(cli, shown);
  }

  void refusesTheBundledFrameAsTheCliDoes() {
    // Its 0.5 mm pixels: the pipe's grooves are too few pixels across for the seam test at the defaults.
    const wb::SeamPageResult* shown = page_->result();
    page_->setRoiMode(wb::SeamPage::RoiMode::WholeImage);
    page_->setImageFile(kBundled + QStringLiteral(".png"));
    page_->setCloudFile(kBundled + QStringLiteral(".pcd"));
    page_->setIntrinsicsFile(kBundled + QStringLiteral(".yaml"));
    QTRY_VERIFY_WITH_TIMEOUT(page_->imageView()->image().width() == 440 && !page_->isPreviewing(), 30000);
    const CliRun cli =
        runCli({QStringLiteral("seam"), QStringLiteral("--image"), kBundled + QStringLiteral(".png"),
                QStringLiteral("--cloud"), kBundled + QStringLiteral(".pcd"), QStringLiteral("--intrinsics"),
                kBundled + QStringLiteral(".yaml"), QStringLiteral("-o"), dir_.filePath(QStringLiteral("no.csv"))});
    QCOMPARE(cli.exitCode, 2);
    QVERIFY(cli.stderrText.contains(QStringLiteral("no seam in the region of interest")));
    runExpectingRefusal(cli, shown);
    QVERIFY(!QFile::exists(dir_.filePath(QStringLiteral("no.csv"))));
  }

  void savesTheSeamAndHandsItToThePlanner() {
    // Back to the rendered frame and the drawn rectangle.
    page_->setImageFile(prefix_ + QStringLiteral(".png"));
    page_->setCloudFile(prefix_ + QStringLiteral(".pcd"));
    page_->setIntrinsicsFile(prefix_ + QStringLiteral(".yaml"));
    page_->setRoi(drawnRoi_);
    QTRY_VERIFY_WITH_TIMEOUT(page_->imageView()->image().width() == 1467 && !page_->isPreviewing(), 30000);
    compareWithCli({QStringLiteral("--roi"), roiArgument(drawnRoi_)});
    if (QTest::currentTestFailed()) return;
    const QString csv = dir_.filePath(QStringLiteral("page_seam.csv"));
    QVERIFY(page_->saveSeamTo(csv));
    QFile saved(csv), cliCsv(cliOutput_);
    QVERIFY(saved.open(QIODevice::ReadOnly) && cliCsv.open(QIODevice::ReadOnly));
    const QByteArray bytes = saved.readAll();
    QVERIFY(bytes.startsWith("x,y,z\n"));
    QCOMPARE(bytes, cliCsv.readAll());  // the CLI's -o file, byte for byte
    // A folder is not a file: refused with a message, nothing written.
    QVERIFY(!page_->saveSeamTo(dir_.path()));
    QVERIFY(!page_->statusText().isEmpty());

    // Make plan: the pipe-intersection planner on the frame's cloud with this seam, as saddle --seam.
    auto* plan = page_->findChild<QPushButton*>(QStringLiteral("seamPlanButton"));
    QVERIFY(plan->isEnabled());
    QTest::mouseClick(plan, Qt::LeftButton);
    auto* planning = window_->findChild<wb::PlanningPage*>();
    QVERIFY(planning != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(planning));
    QCOMPARE(planning->planner(), wb::PlanningPage::Planner::Saddle);
    QCOMPARE(planning->observedSeam().size(), page_->result()->seam.points.size());
    auto* planButton = planning->findChild<QPushButton*>(QStringLiteral("planButton"));
    QTRY_VERIFY_WITH_TIMEOUT(planButton->isEnabled() && planning->scan() == page_->result()->cloud, 60000);
    QSignalSpy planned(planning, &wb::PlanningPage::finished);
    QTest::mouseClick(planButton, Qt::LeftButton);
    QVERIFY(planned.wait(120000));
    QCOMPARE(planned.takeFirst().at(0).toBool(), true);
    QVERIFY(planning->saddleResult() != nullptr);
    const CliRun saddle = runCli({QStringLiteral("saddle"), prefix_ + QStringLiteral(".pcd"), QStringLiteral("--seam"),
                                  csv, QStringLiteral("--json"), QStringLiteral("-")});
    QCOMPARE(saddle.exitCode, 0);
    const double cliRms = saddle.json["seam_rms_mm"].get<double>();
    qInfo("saddle seam RMS: page %.9f, CLI %.9f mm", planning->saddleResult()->seam_rms_mm, cliRms);
    // The page hands over the points themselves, the CLI reads them from the CSV's 6 decimals (±0.5e-6 mm each).
    QVERIFY(std::abs(planning->saddleResult()->seam_rms_mm - cliRms) <= 5e-6);
    QVERIFY(planning->saddleSummaryText().contains(
        QStringLiteral("Seam to the model: %1 mm RMS").arg(wb::fixedText(cliRms, 4))));
  }

  void findsWhatTheCliFindsOnAStereoPair() {
    page_->setRoiMode(wb::SeamPage::RoiMode::WholeImage);
    auto* sourceCombo = page_->findChild<QComboBox*>(QStringLiteral("seamSourceCombo"));
    QVERIFY(sourceCombo != nullptr);
    sourceCombo->setCurrentIndex(1);
    QCOMPARE(page_->source(), wb::SeamPage::Source::StereoPair);
    QVERIFY(page_->stereoParameters()->isVisible() && !page_->seamParameters()->isVisible());
    // Typing the left image proposes the right image and the calibration beside it.
    const QString left = dir_.filePath(QStringLiteral("pair/left.png")),
                  right = dir_.filePath(QStringLiteral("pair/right.png")),
                  stereo = dir_.filePath(QStringLiteral("pair/stereo.yaml"));
    auto* leftEdit = page_->findChild<QLineEdit*>(QStringLiteral("seamLeftEdit"));
    QVERIFY(leftEdit != nullptr && leftEdit->isVisible());
    QTest::keyClicks(leftEdit, left);
    QCOMPARE(page_->findChild<QLineEdit*>(QStringLiteral("seamRightEdit"))->text(), right);
    QCOMPARE(page_->findChild<QLineEdit*>(QStringLiteral("seamStereoEdit"))->text(), stereo);
    QTRY_VERIFY_WITH_TIMEOUT(page_->imageView()->image().width() == 827 && !page_->isPreviewing(), 60000);
    const QStringList pairArgs = {QStringLiteral("seam"),
                                  QStringLiteral("--left"),
                                  left,
                                  QStringLiteral("--right"),
                                  right,
                                  QStringLiteral("--stereo"),
                                  stereo,
                                  QStringLiteral("-o"),
                                  cliOutput_,
                                  QStringLiteral("--json"),
                                  QStringLiteral("-")};
    auto* method = qobject_cast<QComboBox*>(page_->stereoParameters()->editor("method"));
    QVERIFY(method != nullptr);
    for (const QString& name : {QStringLiteral("paper004"), QStringLiteral("default")}) {
      method->setCurrentIndex(method->findData(name));
      QCOMPARE(QString::fromStdString(page_->stereoParameters()->params()["method"].get<std::string>()), name);
      QSignalSpy done(page_, &wb::SeamPage::finished);
      QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("seamRunButton")), Qt::LeftButton);
      QVERIFY(done.wait(120000));
      QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(page_->statusText()));
      const CliRun cli = runCli(pairArgs + QStringList{QStringLiteral("--method"), name});
      QCOMPARE(cli.exitCode, 0);
      const wb::SeamPageResult* r = page_->result();
      QVERIFY(r != nullptr && r->stereo);
      const std::size_t chains = cli.json["chains"].size(), matches = cli.json["matches"].get<std::size_t>();
      const double rms = cli.json["fit_rms_mm"].get<double>();
      qInfo("stereo %s: %zu seam chains of %zu, %zu matches, fit RMS %.6f mm", qPrintable(name), chains,
            cli.json["candidate_chains"].get<std::size_t>(), matches, rms);
      const QString summary = page_->summaryText();
      QVERIFY2(summary.contains(QStringLiteral("Seam chains: %1 of %2 chains in the region")
                                    .arg(wb::SeamPage::chainCountText(chains))
                                    .arg(cli.json["candidate_chains"].get<std::size_t>())),
               qPrintable(summary));
      QVERIFY2(summary.contains(QStringLiteral("Fit RMS: %1 mm").arg(wb::SeamPage::rmsText(rms))), qPrintable(summary));
      QVERIFY2(summary.contains(QStringLiteral("Matches: %1 of %2 chain pixels")
                                    .arg(matches)
                                    .arg(cli.json["match_candidates"].get<std::size_t>())),
               qPrintable(summary));
      QCOMPARE(r->seam.chains.size(), chains);
      QCOMPARE(r->seam.fit.rms_mm, rms);
      QCOMPARE(r->stereoSeam.matches, matches);
      QCOMPARE(r->seam.points.size(), cli.json["points"].get<std::size_t>());
      // Drawn over the rectified left image (the chains' pixels), with the residuals charted.
      QCOMPARE(page_->imageView()->image().size(), QSize(827, 1133));
      QCOMPARE(std::size_t(page_->imageView()->chains().size()), chains);
      QCOMPARE(page_->residualChart()->points().size(), r->seam.fitted.size());
      QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("seamSaveButton"))->isEnabled());
      QVERIFY(!page_->findChild<QPushButton*>(QStringLiteral("seamPlanButton"))->isEnabled());  // no cloud to plan on
      QVERIFY(page_->summaryText().contains(QStringLiteral("(%1)").arg(name)));
    }
    page_->resize(1500, 950);
    QTest::qWait(300);
    wb::test::saveScreenshot(page_->renderToImage(), "seam_page_stereo.png");

    // A region without the seam is refused with the CLI's reason; the shown seam stays.
    page_->setRoi(QRect(0, 0, 40, 40));
    QTRY_VERIFY_WITH_TIMEOUT(!page_->isPreviewing(), 30000);
    const CliRun cli = runCli(pairArgs + QStringList{QStringLiteral("--roi"), QStringLiteral("0,0,40,40")});
    QCOMPARE(cli.exitCode, 2);
    QVERIFY(cli.stderrText.contains(QStringLiteral("no seam in the region of interest")));
    runExpectingRefusal(cli, page_->result());
  }

 private:
  QStringList cliArgs(const QStringList& extra) const {
    QStringList args = {QStringLiteral("seam"),    QStringLiteral("--image"), page_->imageFile(),
                        QStringLiteral("--cloud"), page_->cloudFile(),        QStringLiteral("--intrinsics"),
                        page_->intrinsicsFile(),   QStringLiteral("-o"),      cliOutput_,
                        QStringLiteral("--json"),  QStringLiteral("-")};
    return args + extra;
  }

  // One run of the page and of the CLI with the same files and `extra` options, compared.
  void compareWithCli(const QStringList& extra) {
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("seamRunButton"));
    QVERIFY(run->isEnabled());
    QSignalSpy done(page_, &wb::SeamPage::finished);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(page_->isRunning() || !done.isEmpty());  // the event loop goes on while the seam is found
    QVERIFY(done.wait(120000));
    QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(page_->statusText()));
    const CliRun cli = runCli(cliArgs(extra));
    QCOMPARE(cli.exitCode, 0);
    QVERIFY(cli.json.is_object());
    cli_ = cli.json;
    const wb::SeamPageResult* r = page_->result();
    QVERIFY(r != nullptr);
    const std::size_t chains = cli.json["chains"].size();
    const double rms = cli.json["fit_rms_mm"].get<double>();
    qInfo("%s: %zu seam chains of %zu, fit RMS %.6f mm", qPrintable(extra.join(QLatin1Char(' '))), chains,
          cli.json["candidate_chains"].get<std::size_t>(), rms);
    // What the page shows: the CLI's numbers.
    const QString summary = page_->summaryText();
    QVERIFY2(summary.contains(QStringLiteral("Seam chains: %1 of %2 chains in the region")
                                  .arg(wb::SeamPage::chainCountText(chains))
                                  .arg(cli.json["candidate_chains"].get<std::size_t>())),
             qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Fit RMS: %1 mm").arg(wb::SeamPage::rmsText(rms))), qPrintable(summary));
    // And behind the text, the same numbers exactly (the same library call on the same inputs).
    QCOMPARE(r->seam.chains.size(), chains);
    QCOMPARE(r->seam.fit.rms_mm, rms);
    QCOMPARE(r->seam.points.size(), cli.json["points"].get<std::size_t>());
    QCOMPARE(r->seam.interpolated, cli.json["interpolated"].get<std::size_t>());
    const auto& roi = cli.json["roi"];
    const cv::Rect searched = r->roi.empty() ? cv::Rect(0, 0, 1467, 1467) : r->roi;
    QCOMPARE(searched, cv::Rect(roi[0].get<int>(), roi[1].get<int>(), roi[2].get<int>(), roi[3].get<int>()));
    // Every chain in the ROI drawn: the seam's and the rejected.
    QCOMPARE(r->seam.chains.size() + r->seam.rejected_chains.size(), cli.json["candidate_chains"].get<std::size_t>());
    QCOMPARE(std::size_t(page_->imageView()->chains().size()), cli.json["candidate_chains"].get<std::size_t>());
    // The residual chart: one point per fitted point, their RMS the fit's.
    const auto& points = page_->residualChart()->points();
    QCOMPARE(points.size(), r->seam.fitted.size());
    double ss = 0;
    for (const QPointF& p : points) ss += p.y() * p.y();
    QVERIFY(std::abs(std::sqrt(ss / double(points.size())) - rms) < 1e-9);
    QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("seamSaveButton"))->isEnabled());
  }

  // A run that the CLI refused (`cli`) is refused by the page with the same reason; `shown` stays.
  void runExpectingRefusal(const CliRun& cli, const wb::SeamPageResult* shown) {
    const double rms = shown->seam.fit.rms_mm;
    const QString summary = page_->summaryText();
    QSignalSpy done(page_, &wb::SeamPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("seamRunButton")), Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    // The CLI's line is "weldbench-cli seam: FILE: reason"; the page shows "FILE: reason (the shown seam is
    // unchanged)".
    QString reason = cli.stderrText.trimmed();
    reason = reason.mid(reason.indexOf(QStringLiteral(": ")) + 2);
    QVERIFY2(page_->statusText().startsWith(reason), qPrintable(page_->statusText() + " / CLI: " + reason));
    QVERIFY(page_->statusText().endsWith(QStringLiteral("(the shown seam is unchanged)")));
    QCOMPARE(page_->result(), shown);
    QCOMPARE(page_->result()->seam.fit.rms_mm, rms);
    QCOMPARE(page_->summaryText(), summary);
  }

  QTemporaryDir dir_;
  QString prefix_;
  QString cliOutput_ = dir_.filePath(QStringLiteral("cli_seam.csv"));
  std::unique_ptr<wb::MainWindow> window_;
  wb::SeamPage* page_ = nullptr;
  QRect drawnRoi_;
  nlohmann::json cli_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  SeamPageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_seam_page.moc"
