// The real MainWindow under Xvfb: opening a scan on the worker thread, the
// info panel, a bad file (error shown, previous cloud kept), the metre
// warning and its scaling, cancelling, the language switch, and a
// screenshot of the whole window.
#include <QApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUrl>
#include <QtTest>
#include <thread>

#include "algorithms/io/cloud_io.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/gui_setup.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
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
