// The main window at common screen sizes (issue 21, item 6): 1024 x 700,
// 1280 x 800 and 1920 x 1080, each with the bundled sample scan open and the
// RANSAC plane stage chosen. The 3-D view keeps most of the width, the Scan
// dock is as tall as its content and no wider than the workbench beside it,
// and the workbench's Apply (new layer) button and the layer list are in
// sight without scrolling: their whole rectangle lies inside every widget
// around them (a scroll area's viewport among them) and inside the window,
// while the stage's long panel scrolls above them. A screenshot of each size
// is saved to be looked at. Run on an Xvfb screen of 1920 x 1200 so that the
// largest window fits on it.
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include "app/gui/gui_setup.h"
#include "app/gui/layer_tree.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/view/cloud_view.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;

// The part of `widget` the user sees, in window coordinates: its rectangle
// clipped by each widget around it (a scroll area's viewport clips what has
// scrolled away) and by the window.
QRect visibleInWindow(const QWidget* widget) {
  QRect visible = widget->rect();
  const QWidget* w = widget;
  while (!w->isWindow()) {
    visible.translate(w->pos());
    w = w->parentWidget();
    visible &= w->rect();
  }
  return visible;
}

// True when all of `widget` is in sight (shown, not clipped by anything around it).
bool wholly(const QWidget* widget, QString* why) {
  const QRect full(widget->mapTo(widget->window(), QPoint(0, 0)), widget->size());
  const QRect seen = visibleInWindow(widget);
  *why = QStringLiteral("%1: %2,%3 %4x%5 of which %6x%7 in sight (window %8x%9)")
             .arg(widget->objectName())
             .arg(full.x())
             .arg(full.y())
             .arg(full.width())
             .arg(full.height())
             .arg(seen.width())
             .arg(seen.height())
             .arg(widget->window()->width())
             .arg(widget->window()->height());
  return widget->isVisible() && !full.isEmpty() && seen == full;
}

void settle() {
  for (int i = 0; i < 5; ++i) {
    QCoreApplication::processEvents();
    QTest::qWait(50);
  }
}

}  // namespace

class LayoutTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    QVERIFY2(!wb::findSampleScan().isEmpty(), "resources/samples/tjoint.pcd is not there");
  }

  void atCommonSizes_data() {
    QTest::addColumn<QSize>("size");
    // The least share of the window's width the 3-D view keeps.
    QTest::addColumn<double>("viewShare");
    QTest::newRow("1024x700") << QSize(1024, 700) << 0.5;
    QTest::newRow("1280x800") << QSize(1280, 800) << 0.6;
    QTest::newRow("1920x1080") << QSize(1920, 1080) << 0.7;
  }
  void atCommonSizes() {
    QFETCH(QSize, size);
    QFETCH(double, viewShare);

    MainWindow window;
    window.setPersistSettings(false);
    window.setShowErrorDialogs(false);
    window.showNormal();
    window.resize(size);
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy shown(&window, &MainWindow::cloudShown);
    window.openSample();
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
    wb::Workbench* bench = window.workbench();
    QVERIFY(bench->selectStage("ransac_plane"));
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    settle();
    QCOMPARE(window.size(), size);

    // The 3-D view keeps most of the width.
    const double share = double(window.view()->width()) / window.width();
    QVERIFY2(share >= viewShare, qPrintable(QStringLiteral("the view is %1 px of %2 (%3 %, at least %4 % wanted)")
                                                .arg(window.view()->width())
                                                .arg(window.width())
                                                .arg(100 * share, 0, 'f', 0)
                                                .arg(100 * viewShare, 0, 'f', 0)));

    // The Scan dock as tall as its content: no empty band below it, no row cut off.
    auto* scanDock = window.findChild<QDockWidget*>(QStringLiteral("infoDock"));
    QVERIFY(scanDock && scanDock->widget());
    const QSize content = scanDock->widget()->size(), needed = scanDock->widget()->sizeHint();
    QVERIFY2(std::abs(content.height() - needed.height()) <= 4,
             qPrintable(QStringLiteral("the Scan dock's panel is %1 px high for %2 px of content")
                            .arg(content.height())
                            .arg(needed.height())));
    auto* workbenchDock = window.findChild<QDockWidget*>(QStringLiteral("workbenchDock"));
    QVERIFY(workbenchDock);
    QVERIFY2(scanDock->width() <= std::max(needed.width() + 4, workbenchDock->width()),
             qPrintable(QStringLiteral("the Scan dock is %1 px wide for %2 px of content")
                            .arg(scanDock->width())
                            .arg(needed.width())));

    // Apply and the layer list in sight, whatever the length of the stage's panel, which scrolls above them.
    auto* apply = bench->findChild<QPushButton*>(QStringLiteral("applyButton"));
    QVERIFY(apply);
    QString why;
    for (const QWidget* widget : {static_cast<QWidget*>(apply), static_cast<QWidget*>(bench->layerTree()->tree()),
                                  bench->findChild<QWidget*>(QStringLiteral("stageCombo"))})
      QVERIFY2(wholly(widget, &why), qPrintable(why));
    // The panel is taller than the space left for it at these sizes: it scrolls, and its scroll area is not a sliver.
    auto* scroll = bench->findChild<QScrollArea*>(QStringLiteral("stageScroll"));
    QVERIFY(scroll);
    QVERIFY(scroll->verticalScrollBar()->maximum() > 0);
    QVERIFY2(scroll->viewport()->height() >= 180, qPrintable(QString::number(scroll->viewport()->height())));

    const QString name = QStringLiteral("layout_%1x%2.png").arg(size.width()).arg(size.height());
    wb::test::saveScreenshot(window.grabWindowImage(), name);
  }

  // A long file name wraps in the Scan panel, which grows by the lines it takes: no row is cut off.
  void aLongFileNameWraps() {
    const QString path = dir_.filePath(
        QStringLiteral("scan of the T-joint from station three of the welding line on the morning shift.pcd"));
    QVERIFY(QFile::copy(wb::findSampleScan(), path));
    MainWindow window;
    window.setPersistSettings(false);
    window.setShowErrorDialogs(false);
    window.showNormal();
    window.resize(1024, 700);
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy shown(&window, &MainWindow::cloudShown);
    window.openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
    settle();
    auto* file = window.findChild<QLabel*>(QStringLiteral("fileLabel"));
    auto* dropped = window.findChild<QLabel*>(QStringLiteral("droppedLabel"));
    QVERIFY(file && dropped);
    QCOMPARE(file->text(), QFileInfo(path).fileName());
    QVERIFY2(file->height() >= file->heightForWidth(file->width()),
             qPrintable(QStringLiteral("%1 px for %2").arg(file->height()).arg(file->heightForWidth(file->width()))));
    QString why;
    for (const QWidget* widget : {static_cast<QWidget*>(file), static_cast<QWidget*>(dropped)})
      QVERIFY2(wholly(widget, &why), qPrintable(why));
    wb::test::saveScreenshot(window.grabWindowImage(), QStringLiteral("layout_long_name.png"));
  }

 private:
  QTemporaryDir dir_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  LayoutTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_layouts.moc"
