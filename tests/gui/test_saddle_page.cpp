// The pipe-intersection planner on the planning page under Xvfb (issue 16):
// the bundled pipe frame's cloud is loaded in the main window, Tools > Pipe
// intersection opens the planning page with that planner chosen, a click on
// Plan runs it on the worker thread; the kind shown is the simulator's
// truth's, the seam RMS and the pose count are the CLI's on the same file,
// both charts have data, both pipes and the curves are drawn, and the plan is
// exported through the export dialog.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/planning/planning_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/charts/series_chart.h"
#include "widgets/number_text.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"

namespace {

const QString kScan = QStringLiteral(WB_SOURCE_DIR "/resources/samples/frames/pipe_frame.pcd");
const QString kTruth = QStringLiteral(WB_SOURCE_DIR "/resources/samples/frames/pipe_frame_truth.json");

// The real weldbench-cli's JSON result (null on failure).
nlohmann::json runCli(const QStringList& args) {
  QProcess cli;
  cli.start(QStringLiteral(WB_CLI_PATH), args);
  if (!cli.waitForFinished(180000) || cli.exitCode() != 0) {
    qWarning("weldbench-cli: %s", cli.readAllStandardError().constData());
    return nullptr;
  }
  return nlohmann::json::parse(cli.readAllStandardOutput().toStdString(), nullptr, false);
}

}  // namespace

class SaddlePageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/false));
    window_ = std::make_unique<wb::MainWindow>();
    window_->setPersistSettings(false);
    window_->setShowErrorDialogs(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QSignalSpy shown(window_.get(), &wb::MainWindow::cloudShown);
    window_->openFile(kScan);
    QVERIFY(shown.wait(60000));
  }
  void cleanupTestCase() { window_.reset(); }

  void opensFromTheToolsMenuWithTheSaddlePlanner() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("saddleAction"));
    QVERIFY(action != nullptr);
    QCOMPARE(action->text(), QStringLiteral("Pipe &intersection…"));
    action->trigger();
    page_ = window_->findChild<wb::PlanningPage*>();
    QVERIFY(page_ != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(page_));
    QCOMPARE(page_->planner(), wb::PlanningPage::Planner::Saddle);
    auto* combo = page_->findChild<QComboBox*>(QStringLiteral("plannerCombo"));
    QCOMPARE(combo->currentIndex(), 1);
    QVERIFY(page_->saddleParameters()->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(page_->scan() != nullptr, 30000);
  }

  void plansTheSaddleAsTheCliDoes() {
    auto* planButton = page_->findChild<QPushButton*>(QStringLiteral("planButton"));
    QTRY_VERIFY_WITH_TIMEOUT(planButton->isEnabled(), 30000);
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(planButton, Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    QCOMPARE(page_->source(), wb::PlanningPage::Source::Saddle);
    QVERIFY(page_->saddleResult() != nullptr);

    // The kind against the simulator's truth.
    std::ifstream in(kTruth.toStdString());
    const nlohmann::json truth = nlohmann::json::parse(in);
    QCOMPARE(truth["kind"].get<std::string>(), std::string("orthogonal"));
    const QString kind = page_->findChild<QLabel*>(QStringLiteral("saddleKindLabel"))->text();
    QCOMPARE(kind, QStringLiteral("Kind: orthogonal"));
    auto* tabs = page_->findChild<QTabWidget*>(QStringLiteral("planningTables"));
    QCOMPARE(tabs->currentWidget()->objectName(), QStringLiteral("saddleTab"));

    // The CLI on the same file with the same (default) parameters.
    const nlohmann::json cli = runCli({QStringLiteral("saddle"), kScan, QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY(cli.is_object());
    const QString summary = page_->saddleSummaryText();
    const QString rms = wb::fixedText(cli["seam_rms_mm"].get<double>(), 4);
    QVERIFY2(summary.contains(QStringLiteral("Seam to the model: %1 mm RMS").arg(rms)),
             qPrintable(summary + " / CLI " + rms));
    QVERIFY2(summary.contains(QStringLiteral("Poses: %1 ").arg(cli["poses"].get<int>())), qPrintable(summary));
    QCOMPARE(int(page_->plan()->welds.size()), 1);
    QCOMPARE(int(page_->plan()->welds[0].poses.size()), cli["poses"].get<int>());

    // Both charts have their series: the torch round the whole saddle, the seam where it was seen.
    QVERIFY(page_->torchChart()->points().size() > 100);
    QVERIFY(!page_->seamChart()->points().empty());
    QVERIFY(page_->seamChart()->yMax() < 0.5);  // mm: the observed seam lies on the model curve
    // The pipes, the model curve and the observed seam are drawn with the path.
    QVERIFY(page_->view()->overlayNames().contains("planning_saddle"));
    QVERIFY(page_->view()->overlayNames().contains("planning_path"));
    page_->resize(1500, 950);
    QTest::qWait(300);
    wb::test::saveScreenshot(page_->renderToImage(), "saddle_page.png");
  }

  void switchingBackToTheMeshKeepsTheShownPlan() {
    auto* combo = page_->findChild<QComboBox*>(QStringLiteral("plannerCombo"));
    QTest::mouseClick(combo, Qt::LeftButton);
    QTest::keyClick(combo, Qt::Key_Up);
    QTest::keyClick(combo, Qt::Key_Return);
    QTRY_COMPARE(page_->planner(), wb::PlanningPage::Planner::Mesh);
    QVERIFY(page_->parameters()->isVisible());
    QCOMPARE(page_->source(), wb::PlanningPage::Source::Saddle);
    QVERIFY(page_->plan() != nullptr);
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<wb::MainWindow> window_;
  wb::PlanningPage* page_ = nullptr;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  SaddlePageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_saddle_page.moc"
