// The real MainWindow under Xvfb: opening a scan on the worker thread, the
// info panel, a bad file (error shown, previous cloud kept), the metre
// warning and its scaling, cancelling, the language switch, and a
// screenshot of the whole window.
#include <QApplication>
#include <QCheckBox>
#include <QDesktopServices>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUrl>
#include <QtTest>
#include <thread>

#include "algorithms/io/cloud_io.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/gui_setup.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/number_text.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_overlay.h"
#include "widgets/view/cloud_view.h"

using wb::MainWindow;

namespace {

constexpr int kLoadTimeoutMs = 60000;

QString pointCountText(MainWindow& w) { return w.findChild<QLabel*>(QStringLiteral("pointCountLabel"))->text(); }

qulonglong pointCountProperty(MainWindow& w) {
  return w.findChild<QLabel*>(QStringLiteral("pointCountLabel"))->property("pointCount").toULongLong();
}

QMessageBox* errorBox(MainWindow& w) { return w.findChild<QMessageBox*>(QStringLiteral("loadErrorBox")); }

// Takes the URLs QDesktopServices::openUrl would hand to the desktop (no browser starts).
class UrlCatcher : public QObject {
  Q_OBJECT

 public:
  QList<QUrl> urls;

 public slots:
  void open(const QUrl& url) { urls << url; }
};

// Opens the Help menu from the menu bar and clicks `action` in it, with the mouse.
void clickInHelpMenu(MainWindow& w, QAction* action) {
  auto* help = w.findChild<QMenu*>(QStringLiteral("helpMenu"));
  QMenuBar* bar = w.menuBar();
  QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(help->menuAction()).center());
  QTRY_VERIFY(help->isVisible());
  QTest::mouseClick(help, Qt::LeftButton, Qt::NoModifier, help->actionGeometry(action).center());
  QTRY_VERIFY(!help->isVisible());
}

// Chooses a language as the user does: Settings > Language > the language, with the mouse.
void chooseLanguage(MainWindow& w, const QString& code) {
  auto* settings = w.findChild<QMenu*>(QStringLiteral("settingsMenu"));
  auto* language = w.findChild<QMenu*>(QStringLiteral("languageMenu"));
  auto* action = w.findChild<QAction*>(QStringLiteral("languageAction_") + code);
  QMenuBar* bar = w.menuBar();
  QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(settings->menuAction()).center());
  QTRY_VERIFY(settings->isVisible());
  QTest::mouseClick(settings, Qt::LeftButton, Qt::NoModifier,
                    settings->actionGeometry(language->menuAction()).center());
  QTRY_VERIFY(language->isVisible());
  QTest::mouseClick(language, Qt::LeftButton, Qt::NoModifier, language->actionGeometry(action).center());
  QTRY_VERIFY(!settings->isVisible());
  QTRY_COMPARE(wb::Language::current(), code);
  QCoreApplication::processEvents();  // the LanguageChange Qt posts to each window
}

// Replaces a spin box's text as the user does: click, select all, type, Enter.
void typeInto(QAbstractSpinBox* spin, const QString& text) {
  QTest::mouseClick(spin, Qt::LeftButton, Qt::NoModifier, QPoint(8, spin->height() / 2));
  QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(spin, text);
  QTest::keyClick(spin, Qt::Key_Return);
}

// Magenta pixels (an overlay label's colour here; neither the background nor the height colours have it).
int magentaPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.red() > 180 && c.blue() > 180 && c.green() < 90) ++n;
    }
  return n;
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/false));

    tjoint_ = dir_.filePath(QStringLiteral("tjoint.pcd"));
    metres_ = dir_.filePath(QStringLiteral("tjoint_metres.pcd"));
    try {
      wb::writePcd(*wb::test::makeTJoint(), tjoint_.toStdString());
      wb::writePcd(*wb::test::makeTJoint(0.001f), metres_.toStdString());
    } catch (const std::exception& e) {
      QFAIL(qPrintable(QStringLiteral("cannot write the test scans: %1").arg(e.what())));
    }
    // A hand-written ascii PCD with two non-finite points among five.
    nans_ = dir_.filePath(QStringLiteral("nans.pcd"));
    QFile nans(nans_);
    QVERIFY(nans.open(QIODevice::WriteOnly));
    nans.write(
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 5\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\nDATA ascii\n0 0 0\nnan 1 1\n10 20 30\n1 nan 2\n5 5 5\n");
    nans.close();
    bad_ = dir_.filePath(QStringLiteral("broken.pcd"));
    QFile bad(bad_);
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("this is not a point cloud\n");
    bad.close();

    window_ = std::make_unique<MainWindow>();
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanupTestCase() { window_.reset(); }

  void firstStartOpensTheSample() {
    const QString sample = wb::findSampleScan();
    QVERIFY2(!sample.isEmpty(), "resources/samples/tjoint.pcd is not there");
    // The expected count from the file's own header ("POINTS n").
    QFile file(sample);
    QVERIFY(file.open(QIODevice::ReadOnly));
    qulonglong expected = 0;
    while (!file.atEnd()) {
      const QByteArray line = file.readLine().trimmed();
      if (line.startsWith("POINTS ")) expected = line.mid(7).toULongLong();
      if (line.startsWith("DATA")) break;
    }
    QVERIFY(expected > 0);

    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    QVERIFY(window_->openStartupScan(QString()));  // settings were cleared: a first start
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kLoadTimeoutMs);
    QCOMPARE(shown.at(0).at(0).toString(), sample);
    QCOMPARE(pointCountProperty(*window_) + window_->view()->cloud()->dropped, expected);
    // Not on the second start.
    QVERIFY(!window_->openStartupScan(QString()));
  }

  void opensScan() {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    QSignalSpy busy(window_->loader(), &wb::CloudLoader::busyChanged);
    window_->openFile(tjoint_);
    // Loading runs on a worker thread: the call returns at once and the
    // progress bar shows while it runs.
    QCOMPARE(busy.count(), 1);
    QVERIFY(window_->findChild<QProgressBar*>(QStringLiteral("loadProgress"))->isVisibleTo(window_.get()));
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kLoadTimeoutMs);
    QVERIFY(!window_->findChild<QProgressBar*>(QStringLiteral("loadProgress"))->isVisibleTo(window_.get()));

    QCOMPARE(pointCountProperty(*window_), qulonglong(wb::test::kTJointPoints));
    QCOMPARE(pointCountText(*window_), QStringLiteral("218,601 points"));
    QCOMPARE(window_->view()->pointCount(), wb::test::kTJointPoints);
    const QString bounds = window_->findChild<QLabel*>(QStringLiteral("boundsLabel"))->text();
    QVERIFY2(bounds.contains(QStringLiteral("x   0.00 … 120.00")), qPrintable(bounds));
    QVERIFY2(bounds.contains(QStringLiteral("y   0.00 …  80.00")), qPrintable(bounds));
    QVERIFY2(bounds.contains(QStringLiteral("z   0.00 …  50.00")), qPrintable(bounds));
    QCOMPARE(window_->findChild<QLabel*>(QStringLiteral("sizeLabel"))->text(),
             QStringLiteral("120.00 × 80.00 × 50.00"));
    QCOMPARE(window_->findChild<QLabel*>(QStringLiteral("fileLabel"))->text(), QStringLiteral("tjoint.pcd"));
    QVERIFY(!window_->findChild<QWidget*>(QStringLiteral("unitWarning"))->isVisibleTo(window_.get()));
    QVERIFY(window_->windowTitle().contains(QStringLiteral("tjoint.pcd")));
    // It went into the recent files, and into the menu.
    QCOMPARE(QSettings().value("recentFiles").toStringList().value(0), QFileInfo(tjoint_).absoluteFilePath());
    auto* recent = window_->findChild<QMenu*>(QStringLiteral("recentMenu"));
    QVERIFY(!recent->actions().isEmpty());
    QCOMPARE(recent->actions().first()->text(), QStringLiteral("&1 tjoint.pcd"));
  }

  void dropOpensFile() {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(tjoint_)});
    const QPoint at = window_->view()->geometry().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kLoadTimeoutMs);
    QCOMPARE(shown.at(0).at(0).toString(), tjoint_);
    QCOMPARE(pointCountProperty(*window_), qulonglong(wb::test::kTJointPoints));
  }

  void screenshotShowsTheCloud() {
    window_->view()->setViewDirection(wb::CloudView::Direction::Isometric);
    const QImage image = window_->grabWindowImage();
    wb::test::saveScreenshot(image, QStringLiteral("main_window.png"));
    QCOMPARE(image.size(), window_->size());
    const QRect viewRect(window_->view()->mapTo(window_.get(), QPoint(0, 0)), window_->view()->size());
    const auto inView = wb::test::countPixels(image, viewRect);
    QVERIFY2(inView.coloured > inView.total / 10,
             qPrintable(QString("coloured %1 of %2").arg(inView.coloured).arg(inView.total)));
    QVERIFY(inView.blue > 1000);
  }

  void badFileKeepsTheCloud() {
    QSignalSpy failed(window_.get(), &MainWindow::loadFailed);
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(bad_);
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, kLoadTimeoutMs);
    QCOMPARE(shown.count(), 0);
    const QString message = failed.at(0).at(1).toString();
    QVERIFY2(message.contains(QStringLiteral("broken.pcd")), qPrintable(message));
    QMessageBox* box = errorBox(*window_);
    QVERIFY(box);
    QTRY_VERIFY(box->isVisible());
    QVERIFY(box->text().contains(QStringLiteral("broken.pcd")));
    QVERIFY(box->informativeText().contains(message));
    box->accept();
    // The previous cloud is still shown and described.
    QCOMPARE(window_->view()->pointCount(), wb::test::kTJointPoints);
    QCOMPARE(pointCountProperty(*window_), qulonglong(wb::test::kTJointPoints));
    QCOMPARE(window_->currentFile(), tjoint_);

    window_->openFile(dir_.filePath(QStringLiteral("missing.pcd")));
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 2, kLoadTimeoutMs);
    QVERIFY(failed.at(1).at(1).toString().contains(QStringLiteral("missing.pcd")));
    QTRY_VERIFY(errorBox(*window_) && errorBox(*window_)->isVisible());
    errorBox(*window_)->accept();
    QCOMPARE(window_->view()->pointCount(), wb::test::kTJointPoints);
  }

  void countsDroppedPoints() {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(nans_);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kLoadTimeoutMs);
    QCOMPARE(pointCountProperty(*window_), qulonglong(3));
    QCOMPARE(window_->findChild<QLabel*>(QStringLiteral("droppedLabel"))->text(), QStringLiteral("2 NaN/Inf points"));
  }

  void metreScanOffersScaling() {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(metres_);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kLoadTimeoutMs);
    auto* warning = window_->findChild<QWidget*>(QStringLiteral("unitWarning"));
    QVERIFY(warning->isVisibleTo(window_.get()));
    // Offered, not done: the cloud is still in metres.
    QCOMPARE(window_->view()->bounds().max.x(), 0.12f);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("main_window_metres.png"));
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("scaleButton")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 2, kLoadTimeoutMs);
    QCOMPARE(window_->view()->pointCount(), wb::test::kTJointPoints);
    QVERIFY(qAbs(window_->view()->bounds().max.x() - 120.0f) < 1e-3f);
    QVERIFY(qAbs(window_->view()->bounds().max.z() - 50.0f) < 1e-3f);
    QVERIFY(!warning->isVisibleTo(window_.get()));
    QVERIFY(window_->findChild<QLabel*>(QStringLiteral("fileLabel"))->text().contains(QStringLiteral("×1000")));
  }

  void cancelKeepsTheCloud() {
    const std::size_t before = window_->view()->pointCount();
    QSignalSpy cancelled(window_->loader(), &wb::CloudLoader::cancelled);
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    // A job that runs until it is cancelled.
    window_->loader()->run(QStringLiteral("slow job"), [](wb::Progress& progress) -> std::shared_ptr<const wb::Cloud> {
      for (;;) {
        progress.checkCancelled();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
    auto* cancel = window_->findChild<QWidget*>(QStringLiteral("cancelLoadButton"));
    QTRY_VERIFY(cancel->isVisible());
    QTest::mouseClick(cancel, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, kLoadTimeoutMs);
    QCOMPARE(shown.count(), 0);
    QCOMPARE(window_->view()->pointCount(), before);
    QVERIFY(!cancel->isVisible());
  }

  void helpListsMouseAndKeysAndOpensTheQuickStart() {
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    auto* help = window_->findChild<QMenu*>(QStringLiteral("helpMenu"));
    auto* mouseKeys = window_->findChild<QAction*>(QStringLiteral("mouseKeysAction"));
    auto* quickStart = window_->findChild<QAction*>(QStringLiteral("quickStartAction"));
    QVERIFY(help && mouseKeys && quickStart);
    QVERIFY(help->actions().contains(mouseKeys) && help->actions().contains(quickStart));
    QCOMPARE(mouseKeys->text(), QStringLiteral("&Mouse and keys…"));
    QCOMPARE(quickStart->text(), QStringLiteral("&Quick start"));

    // Help > Mouse and keys…: the trackball's drags, picking, and the menus' shortcuts.
    clickInHelpMenu(*window_, mouseKeys);
    if (QTest::currentTestFailed()) return;
    QMessageBox* box = nullptr;
    QTRY_VERIFY((box = window_->findChild<QMessageBox*>(QStringLiteral("mouseKeysBox"))) && box->isVisible());
    const QString text = box->text();
    for (const char* expected :
         {"<b>Left drag</b></td><td>Rotate", "<b>Shift + left drag, or middle drag</b></td><td>Pan",
          "<b>Right drag, or the wheel</b></td><td>Zoom", "<b>Ctrl + left drag</b></td><td>Roll",
          "<b>Esc</b></td><td>Clears the picked points", "<b>F</b></td><td>Fit", "<b>Ctrl+1</b></td><td>Top",
          "<b>Ctrl+4</b></td><td>Isometric", "<b>Ctrl+5</b></td><td>Look along", "<b>Ctrl+Z</b></td><td>Undo",
          "<b>Ctrl+Shift+Z or Ctrl+Y</b></td><td>Redo", "<b>Ctrl+O</b></td><td>Open"})
      QVERIFY2(text.contains(QLatin1String(expected)), qPrintable(QStringLiteral("%1 not in\n%2").arg(expected, text)));
    wb::test::saveScreenshot(box->grab().toImage(), QStringLiteral("help_mouse_and_keys.png"));
    QTest::mouseClick(box->button(QMessageBox::Close), Qt::LeftButton);
    QTRY_VERIFY(!window_->findChild<QMessageBox*>(QStringLiteral("mouseKeysBox")));

    // Help > Quick start: the README of the source tree (no installed copy beside the test).
    UrlCatcher catcher;
    QDesktopServices::setUrlHandler(QStringLiteral("file"), &catcher, "open");
    const QString readme = QDir::cleanPath(QStringLiteral(WB_SOURCE_DIR "/README.md"));
    QVERIFY(quickStart->isEnabled());
    QCOMPARE(window_->quickStartUrl(), QUrl::fromLocalFile(readme));
    clickInHelpMenu(*window_, quickStart);
    QDesktopServices::unsetUrlHandler(QStringLiteral("file"));
    QCOMPARE(catcher.urls, QList<QUrl>({QUrl::fromLocalFile(readme)}));
  }

  void switchesLanguage() {
    auto* fileMenu = window_->findChild<QMenu*>(QStringLiteral("fileMenu"));
    auto* settingsMenu = window_->findChild<QMenu*>(QStringLiteral("settingsMenu"));
    QCOMPARE(fileMenu->title(), QStringLiteral("&File"));
    // Qt posts LanguageChange to the windows: the titles change once the event loop runs.
    window_->findChild<QAction*>(QStringLiteral("languageAction_de"))->trigger();
    QTRY_COMPARE(fileMenu->title(), QStringLiteral("&Datei"));
    QCOMPARE(settingsMenu->title(), QStringLiteral("&Einstellungen"));
    QCOMPARE(pointCountText(*window_), QStringLiteral("218.601 Punkte"));  // German digit grouping
    QCOMPARE(QSettings().value("language").toString(), QStringLiteral("de"));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("main_window_de.png"));

    window_->findChild<QAction*>(QStringLiteral("languageAction_zh_CN"))->trigger();
    QTRY_COMPARE(fileMenu->title(), QStringLiteral("文件(&F)"));
    QCOMPARE(pointCountText(*window_), QStringLiteral("218,601 个点"));
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("main_window_zh_CN.png"));
    // The shortcut list names the actions without their mnemonics, "(&F)" included.
    QMessageBox* keys = window_->showMouseAndKeys();
    QVERIFY2(keys->text().contains(QStringLiteral("<b>F</b></td><td>适应窗口</td>")), qPrintable(keys->text()));
    QVERIFY2(keys->text().contains(QStringLiteral("<b>Left drag</b>")) == false, qPrintable(keys->text()));
    keys->close();

    window_->findChild<QAction*>(QStringLiteral("languageAction_en"))->trigger();
    QTRY_COMPARE(fileMenu->title(), QStringLiteral("&File"));
    QCOMPARE(pointCountText(*window_), QStringLiteral("218,601 points"));
  }

  // Issue 21 item 2, 1: "5,5" typed in a German spin box is 5.5 (and "5.5" too), never 55; the spin boxes were made
  // in English, before the switch, and follow it.
  void germanSpinBoxReadsTheDecimalComma() {
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("voxel_grid"));
    auto* leaf = qobject_cast<QDoubleSpinBox*>(bench->currentPanel()->editor("leaf_mm"));
    QVERIFY(leaf);
    QWidget* ucs = window_->showUcsPage();
    QVERIFY(QTest::qWaitForWindowExposed(ucs));
    auto* angle = ucs->findChild<QDoubleSpinBox*>(QStringLiteral("angleSpin"));
    auto* fix = ucs->findChild<QCheckBox*>(QStringLiteral("fixAngleCheck"));
    QTest::mouseClick(fix, Qt::LeftButton, Qt::NoModifier, QPoint(8, fix->height() / 2));
    QTRY_VERIFY(angle->isEnabled());
    window_->activateWindow();
    QTRY_VERIFY(window_->isActiveWindow());

    chooseLanguage(*window_, QStringLiteral("de"));
    QCOMPARE(leaf->locale().decimalPoint(), QChar(','));
    QCOMPARE(angle->locale().decimalPoint(), QChar(','));
    typeInto(leaf, QStringLiteral("5,5"));
    QCOMPARE(leaf->value(), 5.5);
    QVERIFY2(leaf->text().startsWith(QStringLiteral("5,5")), qPrintable(leaf->text()));
    typeInto(leaf, QStringLiteral("0.75"));  // the point is taken as the decimal mark, not a group separator
    QCOMPARE(leaf->value(), 0.75);
    QVERIFY2(leaf->text().startsWith(QStringLiteral("0,75")), qPrintable(leaf->text()));

    ucs->activateWindow();
    QTRY_VERIFY(ucs->isActiveWindow());
    typeInto(angle, QStringLiteral("30,5"));
    QCOMPARE(angle->value(), 30.5);
    QCOMPARE(angle->text(), QStringLiteral("30,50 °"));
    typeInto(angle, QStringLiteral("31.5"));
    QCOMPARE(angle->value(), 31.5);
    window_->activateWindow();
    QTRY_VERIFY(window_->isActiveWindow());
    chooseLanguage(*window_, QStringLiteral("en"));
    QCOMPARE(angle->text(), QStringLiteral("31.50 °"));
    typeInto(angle, QStringLiteral("32,5"));  // in English the comma is the decimal mark too, never 325
    QCOMPARE(angle->value(), 32.5);
    ucs->close();
  }

  // Issue 21 item 2, 2: one decimal mark in one window. After the switch the workbench's labels, the 3-D view's
  // texts and a tool page's spin boxes all write commas.
  void germanNumbersUseTheComma() {
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("voxel_grid"));
    auto* leaf = qobject_cast<QDoubleSpinBox*>(bench->currentPanel()->editor("leaf_mm"));
    QWidget* inspection = window_->showInspectionPage();
    QVERIFY(QTest::qWaitForWindowExposed(inspection));
    window_->activateWindow();
    chooseLanguage(*window_, QStringLiteral("de"));
    typeInto(leaf, QStringLiteral("1,5"));
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kLoadTimeoutMs);
    // The workbench's counts and timing.
    auto* countsLabel = bench->findChild<QLabel*>(QStringLiteral("previewCounts"));
    QTRY_VERIFY2(countsLabel->text().contains(QStringLiteral(" ms")), qPrintable(countsLabel->text()));
    const QString counts = countsLabel->text();
    QVERIFY2(QRegularExpression(QStringLiteral("\\d,\\d ms")).match(counts).hasMatch(), qPrintable(counts));
    // The 3-D view's scale bar and the tool page's spin boxes (made in English).
    int spins = 0;
    for (auto* spin : inspection->findChildren<QDoubleSpinBox*>()) {
      if (spin->decimals() == 0 || spin->text() == spin->specialValueText()) continue;
      ++spins;
      QVERIFY2(spin->text().contains(QLatin1Char(',')) && !spin->text().contains(QLatin1Char('.')),
               qPrintable(spin->objectName() + QStringLiteral(": ") + spin->text()));
    }
    QVERIFY(spins > 0);
    QCOMPARE(wb::fixedText(-0.001, 2), QStringLiteral("0,00"));
    QCOMPARE(wb::fixedText(3.3249, 2), QStringLiteral("3,32"));
    QCOMPARE(wb::fixedText(12345.5, 1), QStringLiteral("12345,5"));  // no group separator, as in the spin boxes
    inspection->close();
    chooseLanguage(*window_, QStringLiteral("en"));
    QCOMPARE(wb::fixedText(3.3249, 2), QStringLiteral("3.32"));
  }

  // Issue 21 item 2, 3: a tool page open while the language changes is re-translated.
  void openToolPageFollowsTheLanguage() {
    QWidget* ucs = window_->showUcsPage();
    QVERIFY(QTest::qWaitForWindowExposed(ucs));
    auto* run = ucs->findChild<QPushButton*>(QStringLiteral("runButton"));
    auto* fix = ucs->findChild<QCheckBox*>(QStringLiteral("fixAngleCheck"));
    QCOMPARE(run->text(), QStringLiteral("Calibrate"));
    window_->activateWindow();
    chooseLanguage(*window_, QStringLiteral("de"));
    QCOMPARE(fix->text(), QStringLiteral("Gefertigten Halbwinkel festhalten bei"));
    chooseLanguage(*window_, QStringLiteral("zh_CN"));
    QCOMPARE(run->text(), QStringLiteral("标定"));
    QCOMPARE(fix->text(), QStringLiteral("将加工半角固定为"));
    chooseLanguage(*window_, QStringLiteral("en"));
    QCOMPARE(run->text(), QStringLiteral("Calibrate"));
    QCOMPARE(fix->text(), QStringLiteral("Fix the machined half-angle at"));
    ucs->close();
  }

  // Issue 21 item 2, 5: the status line follows the switch (its message is re-translated or cleared, never left
  // in the language before).
  void statusLineFollowsTheLanguage() {
    // Through the actions, not the menu: hovering a menu's actions shows their (empty) status tips, which clears the
    // message before the switch.
    auto choose = [&](const char* code) {
      window_->findChild<QAction*>(QStringLiteral("languageAction_") + code)->trigger();
      QTRY_COMPARE(wb::Language::current(), QString::fromLatin1(code));
      QCoreApplication::processEvents();
    };
    window_->statusBar()->showMessage(QCoreApplication::translate("wb::MainWindow", "Keep as is"));
    choose("de");
    QCOMPARE(window_->statusBar()->currentMessage(), QStringLiteral("So lassen"));
    choose("zh_CN");
    QCOMPARE(window_->statusBar()->currentMessage(), QStringLiteral("保持不变"));
    window_->statusBar()->showMessage(QStringLiteral("Loaded tjoint.pcd in 0,50 s"));
    choose("en");
    QVERIFY2(window_->statusBar()->currentMessage().isEmpty(), qPrintable(window_->statusBar()->currentMessage()));
  }

  // Issue 21 item 2, 6: Chinese text in the 3-D view's labels is drawn (VTK's own fonts have no CJK glyphs, and
  // "root line" vanished); back in English the Latin label is drawn as before.
  void viewLabelsDrawChinese() {
    wb::CloudView* view = window_->view();
    auto labelled = [&](const QString& text) {
      wb::Overlay o;
      wb::Overlay::Label label;
      label.position = Eigen::Vector3d(60, 40, 25);
      label.text = text;
      label.colour = QColor(255, 0, 255);
      label.font_px = 28;
      o.labels.push_back(label);
      o.on_top = true;
      view->setOverlay(QStringLiteral("localeTestLabel"), o);
      return magentaPixels(view->renderToImage());
    };
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    const int none = labelled(QString());
    const int latin = labelled(QStringLiteral("root line"));
    QVERIFY2(latin > none + 50, qPrintable(QStringLiteral("%1 %2").arg(none).arg(latin)));
    chooseLanguage(*window_, QStringLiteral("zh_CN"));
    const int chinese = labelled(QStringLiteral("根部线"));
    QVERIFY2(chinese > none + 50, qPrintable(QStringLiteral("%1 %2").arg(none).arg(chinese)));
    chooseLanguage(*window_, QStringLiteral("en"));
    QCOMPARE(labelled(QStringLiteral("root line")), latin);  // the Latin font again, pixel for pixel
    view->setOverlay(QStringLiteral("localeTestLabel"), wb::Overlay());
  }

  // The README's screenshots of the workbench in German and Chinese, 1280 x 800: a voxel grid previewed on the scan.
  void screenshotsInGermanAndChinese() {
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("voxel_grid"));
    window_->findChild<QAction*>(QStringLiteral("isometricViewAction"))->trigger();
    for (const QString& code : {QStringLiteral("de"), QStringLiteral("zh_CN")}) {
      chooseLanguage(*window_, code);
      typeInto(qobject_cast<QDoubleSpinBox*>(bench->currentPanel()->editor("leaf_mm")),
               code == QLatin1String("de") ? QStringLiteral("1,2") : QStringLiteral("1.2"));
      QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kLoadTimeoutMs);
      QTest::qWait(200);
      // The counts shown before the switch follow it (the value typed was the same: no new preview in Chinese).
      const QString counts = bench->findChild<QLabel*>(QStringLiteral("previewCounts"))->text();
      QVERIFY2(counts.contains(code == QLatin1String("de") ? QStringLiteral("Punkte hinein") : QStringLiteral("输入")),
               qPrintable(counts));
      const QImage image = window_->grabWindowImage();
      QCOMPARE(image.size() / image.devicePixelRatio(), QSize(1280, 800));
      wb::test::saveScreenshot(image, QStringLiteral("workbench_%1.png").arg(code));
    }
    chooseLanguage(*window_, QStringLiteral("en"));
  }

  void translatesStageLabels() {
    // The stage declarations' labels are in the translations (context wb::Params).
    QVERIFY(wb::Language::apply(QStringLiteral("de")));
    QCOMPARE(QCoreApplication::translate("wb::Params", "Pass-through"), QStringLiteral("Durchlassfilter"));
    QVERIFY(wb::Language::apply(QStringLiteral("en")));
    QCOMPARE(QCoreApplication::translate("wb::Params", "Pass-through"), QStringLiteral("Pass-through"));
  }

 private:
  QTemporaryDir dir_;
  QString tjoint_, metres_, nans_, bad_;
  std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  MainWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_main_window.moc"
