// The weld path planning page under Xvfb: a simulated steel mesh (10 / 12 mm
// bars, gaps 1.2, 2.6, 3.4 and 0.8 mm, on both sides of the 2 mm spot/arc
// limit) is loaded in the main window, the page is opened from the Tools
// menu and plans it on the worker thread; the crossing table's gaps and
// processes are checked against the simulator's truth, the path's colours
// must be in the rendered view (and gone when its overlay is hidden), a row
// selects its weld, a cancelled run changes nothing, the plan is saved and exported, a broken plan file and a
// scan without bars show the library's message.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <set>

#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/plan.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/gui_setup.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/cloud_view.h"
#include "widgets/export_dialog.h"
#include "widgets/planning_page.h"

namespace {

Eigen::Vector3d v3(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// "(x, y, z)" as the P column shows it.
bool parsePoint(const QString& text, Eigen::Vector3d& p) {
  QString t = text;
  t.remove('(').remove(')');
  const QStringList parts = t.split(',');
  if (parts.size() != 3) return false;
  bool ok[3];
  for (int k = 0; k < 3; ++k) p[k] = parts[k].trimmed().toDouble(&ok[k]);
  return ok[0] && ok[1] && ok[2];
}

// Pixels within `tol` of `c` in every channel.
int pixelsNear(const QImage& image, const QColor& c, int tol) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      n += std::abs(p.red() - c.red()) <= tol && std::abs(p.green() - c.green()) <= tol &&
           std::abs(p.blue() - c.blue()) <= tol;
    }
  return n;
}

void clickRow(QTableWidget* table, int row) {
  const QRect r = table->visualItemRect(table->item(row, 0));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, r.center());
}

}  // namespace

class PlanningPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/false));
    sim_ = wb::simulate("mesh", {{"seed", 5}, {"gaps_mm", "1.2,2.6,3.4,0.8"}, {"spacing_mm", 0.4}, {"noise_mm", 0.1}});
    scanPath_ = dir_.filePath(QStringLiteral("mesh.pcd"));
    wb::writePcd(*sim_.cloud, scanPath_.toStdString());

    window_ = std::make_unique<wb::MainWindow>();
    window_->setPersistSettings(false);
    window_->setShowErrorDialogs(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    window_->openFile(scanPath_);
    QVERIFY(shown.wait(60000));
  }
  void cleanupTestCase() { window_.reset(); }

  void opensFromTheToolsMenu() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("planningAction"));
    QVERIFY(action != nullptr);
    QCOMPARE(action->text(), QStringLiteral("&Plan weld paths…"));
    action->trigger();
    page_ = window_->findChild<wb::PlanningPage*>();
    QVERIFY(page_ != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(page_));
    // The page plans on the scan the main window shows.
    QTRY_VERIFY_WITH_TIMEOUT(page_->scan() != nullptr, 30000);
    QCOMPARE(page_->scan()->size(), sim_.cloud->size());
    const QString scanText = page_->findChild<QLabel*>(QStringLiteral("scanLabel"))->text();
    QVERIFY2(scanText.contains("mesh.pcd"), qPrintable(scanText));
  }

  void plansTheMeshAgainstTheTruth() {
    auto* planButton = page_->findChild<QPushButton*>(QStringLiteral("planButton"));
    QVERIFY(planButton->isEnabled());
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(planButton, Qt::LeftButton);
    QVERIFY(page_->isRunning());
    QVERIFY(!planButton->isEnabled());
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    QVERIFY(planButton->isEnabled());

    const nlohmann::json& truth = sim_.truth;
    auto* crossings = page_->findChild<QTableWidget*>(QStringLiteral("crossingTable"));
    QCOMPARE(crossings->rowCount(), int(truth["crossings"].size()));
    QCOMPARE(crossings->horizontalHeaderItem(3)->text(), QStringLiteral("Gap (mm)"));
    QCOMPARE(crossings->horizontalHeaderItem(4)->text(), QStringLiteral("Process"));
    QCOMPARE(crossings->horizontalHeaderItem(6)->text(), QStringLiteral("P (mm)"));
    std::set<int> matched;
    int spot = 0, arc = 0;
    for (int row = 0; row < crossings->rowCount(); ++row) {
      Eigen::Vector3d P;
      QVERIFY2(parsePoint(crossings->item(row, 6)->text(), P), qPrintable(crossings->item(row, 6)->text()));
      // The truth crossing this row is: the one whose P is nearest.
      int best = -1;
      double bestDistance = 1e300;
      for (int t = 0; t < int(truth["crossings"].size()); ++t) {
        const double d = (v3(truth["crossings"][t]["P"]) - P).norm();
        if (d < bestDistance) bestDistance = d, best = t;
      }
      const auto& t = truth["crossings"][best];
      QVERIFY2(bestDistance < 0.3 + 0.01, qPrintable(QString("row %1: P off by %2 mm").arg(row).arg(bestDistance)));
      matched.insert(best);
      bool ok = false;
      const double gap = crossings->item(row, 3)->text().toDouble(&ok);
      QVERIFY(ok);
      const double trueGap = t["gap_mm"].get<double>();
      QVERIFY2(std::abs(gap - trueGap) <= 0.1,
               qPrintable(QString("row %1: gap %2 mm, truth %3 mm").arg(row).arg(gap).arg(trueGap)));
      const QString process = crossings->item(row, 4)->text();
      QCOMPARE(process, QString::fromStdString(t["process"].get<std::string>()));
      spot += process == "spot";
      arc += process == "arc";
    }
    QCOMPARE(int(matched.size()), crossings->rowCount());  // every truth crossing once
    QCOMPARE(spot, 2);                                     // 1.2 and 0.8 mm
    QCOMPARE(arc, 2);                                      // 2.6 and 3.4 mm

    // The welds: one per crossing, in the same order and process; a spot weld is one pose.
    auto* welds = page_->findChild<QTableWidget*>(QStringLiteral("weldTable"));
    QCOMPARE(welds->rowCount(), crossings->rowCount());
    for (int row = 0; row < welds->rowCount(); ++row) {
      QCOMPARE(welds->item(row, 2)->text(), crossings->item(row, 4)->text());
      if (welds->item(row, 2)->text() == "spot") {
        QCOMPARE(welds->item(row, 3)->text(), QStringLiteral("1"));
      } else {
        QVERIFY(welds->item(row, 3)->text().toInt() >= 3);  // H1, E1, G1 (and back)
        QVERIFY(welds->item(row, 4)->text().toDouble() > 0);
      }
    }
    const QString status = page_->statusText();
    QVERIFY2(status.contains("4 crossings: 2 spot, 2 arc"), qPrintable(status));
  }

  void cancelKeepsThePlan() {
    // Cancel right after the start: the planner checks before every bar it
    // fits, and the background plane alone takes far longer than a click.
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("planButton")), Qt::LeftButton);
    auto* cancelButton = page_->findChild<QPushButton*>(QStringLiteral("cancelButton"));
    QVERIFY(cancelButton->isEnabled());
    QTest::mouseClick(cancelButton, Qt::LeftButton);
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(page_->statusText().startsWith("Cancelled"), qPrintable(page_->statusText()));
    QVERIFY(!cancelButton->isEnabled());
    // Nothing changed: the plan of this scan stays.
    QCOMPARE(page_->source(), wb::PlanningPage::Source::Mesh);
    QCOMPARE(page_->findChild<QTableWidget*>(QStringLiteral("crossingTable"))->rowCount(), 4);
  }

  void drawsThePathInItsColours() {
    QTest::qWait(200);
    wb::CloudView* view = page_->view();
    QVERIFY(view->overlayNames().contains("planning_path"));
    QVERIFY(view->overlayNames().contains("planning_bars"));
    const QImage image = view->renderToImage();
    const int spotPx = pixelsNear(image, wb::PlanningPage::spotColour(), 24);
    const int arcPx = pixelsNear(image, wb::PlanningPage::arcColour(), 24);
    QVERIFY2(spotPx > 30 && arcPx > 30, qPrintable(QString("spot %1 px, arc %2 px").arg(spotPx).arg(arcPx)));
    // Those pixels are the path's: without it they are (almost) gone.
    view->setOverlayVisible("planning_path", false);
    const QImage bare = view->renderToImage();
    view->setOverlayVisible("planning_path", true);
    QVERIFY2(pixelsNear(bare, wb::PlanningPage::spotColour(), 24) < spotPx / 5, "spot colour without the path");
    QVERIFY2(pixelsNear(bare, wb::PlanningPage::arcColour(), 24) < arcPx / 5, "arc colour without the path");
    const QString path = wb::test::saveScreenshot(page_->renderToImage(), "planning_page.png");
    QVERIFY(QFile::exists(path));
  }

  void selectingARowHighlightsItsWeld() {
    auto* crossings = page_->findChild<QTableWidget*>(QStringLiteral("crossingTable"));
    auto* welds = page_->findChild<QTableWidget*>(QStringLiteral("weldTable"));
    wb::CloudView* view = page_->view();
    const QImage before = view->renderToImage();
    clickRow(crossings, 1);
    QCOMPARE(page_->highlightedWeld(), 1);
    QVERIFY(view->overlayNames().contains("planning_highlight"));
    QCOMPARE(welds->selectionModel()->selectedRows().value(0).row(), 1);
    const QImage after = view->renderToImage();
    int changed = 0;
    for (int y = 0; y < after.height(); ++y)
      for (int x = 0; x < after.width(); ++x) changed += after.pixel(x, y) != before.pixel(x, y);
    QVERIFY2(changed > 50, qPrintable(QString("%1 pixels changed").arg(changed)));
    wb::test::saveScreenshot(page_->renderToImage(), "planning_page_selected.png");
    // The other table selects the same weld back.
    auto* tabs = page_->findChild<QTabWidget*>(QStringLiteral("planningTables"));
    tabs->setCurrentWidget(welds);
    clickRow(welds, 3);
    QCOMPARE(page_->highlightedWeld(), 3);
    QCOMPARE(crossings->selectionModel()->selectedRows().value(0).row(), 3);
    tabs->setCurrentWidget(crossings);
  }

  void savesAndExportsThePlan() {
    const QString planPath = dir_.filePath(QStringLiteral("plan.json"));
    QVERIFY(page_->savePlanTo(planPath));
    const wb::Plan plan = wb::loadPlan(planPath.toStdString());
    auto* crossings = page_->findChild<QTableWidget*>(QStringLiteral("crossingTable"));
    QCOMPARE(int(plan.welds.size()), crossings->rowCount());
    for (int k = 0; k < int(plan.welds.size()); ++k)
      QCOMPARE(QString(wb::weldProcessName(plan.welds[std::size_t(k)].process)), crossings->item(k, 4)->text());
    // Nothing but the plan (and the scan) was written: no temporary file left.
    QCOMPARE(QDir(dir_.path()).entryList({"*.tmp*"}, QDir::Files).size(), 0);

    auto* exportButton = page_->findChild<QPushButton*>(QStringLiteral("exportProgramButton"));
    QVERIFY(exportButton->isEnabled());
    QTest::mouseClick(exportButton, Qt::LeftButton);
    auto* dialog = page_->findChild<wb::ExportDialog*>();
    QVERIFY(dialog != nullptr);
    QVERIFY(dialog->isVisible());
    QVERIFY2(dialog->canSave(), qPrintable(dialog->statusText()));
    QVERIFY(dialog->fileCount() >= 1);
    QVERIFY(!dialog->programText().isEmpty());
    dialog->close();
  }

  void aBrokenPlanFileShowsItsMessage() {
    const QString broken = dir_.filePath(QStringLiteral("broken.json"));
    std::ofstream(broken.toStdString()) << "{\"units\": \"mm\", \"welds\": [";
    const wb::Plan* before = page_->plan();
    QVERIFY(!page_->openPlanFile(broken));
    const QString status = page_->statusText();
    QVERIFY2(status.contains("broken.json") && status.contains("not valid JSON"), qPrintable(status));
    // Nothing changed: the planned mesh and its tables stay.
    QCOMPARE(page_->plan(), before);
    QCOMPARE(page_->source(), wb::PlanningPage::Source::Mesh);
    QCOMPARE(page_->findChild<QTableWidget*>(QStringLiteral("crossingTable"))->rowCount(), 4);
    wb::test::saveScreenshot(page_->renderToImage(), "planning_page_broken_plan.png");
  }

  void opensAPlanFile() {
    QVERIFY(page_->openPlanFile(dir_.filePath(QStringLiteral("plan.json"))));
    QCOMPARE(page_->source(), wb::PlanningPage::Source::PlanFile);
    QVERIFY2(page_->statusText().contains("plan.json: 4 welds"), qPrintable(page_->statusText()));
    QCOMPARE(page_->findChild<QTableWidget*>(QStringLiteral("weldTable"))->rowCount(), 4);
    QCOMPARE(page_->findChild<QTableWidget*>(QStringLiteral("crossingTable"))->rowCount(), 0);
    QVERIFY(page_->view()->overlayNames().contains("planning_path"));
    QVERIFY(!page_->view()->overlayNames().contains("planning_bars"));
  }

  void aScanWithoutBarsShowsTheMessage() {
    auto flat = wb::test::makeGrid(300, 300, 0.4f, 0.0f);
    flat->source = "flat.pcd";
    page_->setScan(flat);
    QTRY_VERIFY_WITH_TIMEOUT(page_->scan() && page_->scan()->size() == 300u * 300u, 30000);
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("planButton")), Qt::LeftButton);
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    const QString status = page_->statusText();
    QVERIFY2(status.contains("flat.pcd") && status.contains("no bars found"), qPrintable(status));
    // No numbers beside the message.
    QCOMPARE(page_->findChild<QTableWidget*>(QStringLiteral("crossingTable"))->rowCount(), 0);
    QCOMPARE(page_->findChild<QTableWidget*>(QStringLiteral("weldTable"))->rowCount(), 0);
    QVERIFY(!page_->view()->overlayNames().contains("planning_path"));
    QVERIFY(!page_->findChild<QPushButton*>(QStringLiteral("savePlanButton"))->isEnabled());
    wb::test::saveScreenshot(page_->renderToImage(), "planning_page_no_bars.png");
  }

  void opensAScanFile() {
    QSignalSpy loaded(page_, &wb::PlanningPage::scanLoaded);
    page_->openScanFile(dir_.filePath(QStringLiteral("missing.pcd")));
    QVERIFY(loaded.wait(30000));
    QCOMPARE(loaded.takeFirst().at(0).toBool(), false);
    QVERIFY2(page_->statusText().contains("missing.pcd"), qPrintable(page_->statusText()));
    QCOMPARE(page_->scan()->size(), 300u * 300u);  // the shown scan stays
    page_->openScanFile(scanPath_);
    QVERIFY(loaded.wait(30000));
    QCOMPARE(loaded.takeFirst().at(0).toBool(), true);
    QCOMPARE(page_->scan()->size(), sim_.cloud->size());
    QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("planButton"))->isEnabled());
  }

 private:
  QTemporaryDir dir_;
  wb::SimulatedScan sim_;
  QString scanPath_;
  std::unique_ptr<wb::MainWindow> window_;
  wb::PlanningPage* page_ = nullptr;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  PlanningPageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_planning_page.moc"
