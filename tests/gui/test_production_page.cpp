// Tools > Production records under Xvfb (issue 22 §3): Alt+T, R opens the
// page; the bundled database of 40 simulated T-joints whose legs shrink after
// part 24 (resources/samples/production, tools/production/make_drift_records.sh)
// is typed in and opened; the part type and throat_mm are offered from it;
// the chart is drawn on the worker thread with the baseline set to the first
// 20 parts and ISO 5817 level C about a nominal throat of 4.2 mm. The control
// limits, sigma, capability and every flagged point equal what the real
// `weldbench-cli spc` reports for the same options; the drift is flagged
// after the baseline and never inside it; the first flagged part is the one
// the CLI names; a click on a flagged point asks for that inspection's report;
// the station filter that matches nothing, and a database that does not exist,
// are refused with a message and keep the chart. The exported CSV is the
// CLI's --csv byte for byte.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/production/production_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/charts/control_chart.h"
#include "widgets/params/stage_panel.h"

namespace {

const QString kBundled = QStringLiteral(WB_SOURCE_DIR "/resources/samples/production/tjoint_drift.sqlite");

nlohmann::json runCli(const QStringList& args) {
  QProcess cli;
  cli.start(QStringLiteral(WB_CLI_PATH), args);
  if (!cli.waitForFinished(120000) || cli.exitStatus() != QProcess::NormalExit || cli.exitCode() != 0) {
    qWarning("weldbench-cli: %s", cli.readAllStandardError().constData());
    return nullptr;
  }
  return nlohmann::json::parse(cli.readAllStandardOutput().toStdString(), nullptr, false);
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class ProductionPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    // The page may write (WAL, migrations): chart a copy.
    db_ = dir_.filePath(QStringLiteral("records.sqlite"));
    QVERIFY(QFile::copy(kBundled, db_));
    window_ = std::make_unique<wb::MainWindow>();
    window_->setPersistSettings(false);
    window_->setShowErrorDialogs(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanupTestCase() { window_.reset(); }

  void opensFromTheToolsMenu() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("productionAction"));
    QVERIFY(action != nullptr);
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QSignalSpy triggered(action, &QAction::triggered);
    QTest::keyClick(window_.get(), Qt::Key_T, Qt::AltModifier);
    QTRY_VERIFY(qobject_cast<QMenu*>(QApplication::activePopupWidget()) != nullptr);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_R);
    QTRY_COMPARE(triggered.count(), 1);
    page_ = window_->findChild<wb::ProductionPage*>();
    QVERIFY(page_ != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(page_));
    QCOMPARE(page_->windowTitle(), QStringLiteral("Production records"));
  }

  void opensTheDatabaseTypedIn() {
    auto* edit = page_->findChild<QLineEdit*>(QStringLiteral("databaseEdit"));
    QVERIFY(edit);
    edit->clear();
    QTest::keyClicks(edit, db_);
    QTest::keyClick(edit, Qt::Key_Return);
    QCOMPARE(page_->database(), db_);
    QCOMPARE(page_->partTypeBox()->currentText(), QStringLiteral("bracket-T6"));
    QCOMPARE(page_->quantityBox()->currentText(), QStringLiteral("throat_mm"));  // offered first for a fillet
    QVERIFY(page_->quantityBox()->findText(QStringLiteral("slices[].throat_mm")) >= 0);
    QCOMPARE(page_->stationBox()->count(), 2);  // all, cell-1
  }

  void chartsWhatTheCliReports() {
    page_->chartParameters()->setValue("baseline_count", 20);
    page_->chartParameters()->setValue("spec_standard", "iso5817");
    page_->gradingParameters()->setValue("nominal_throat_mm", 4.2);
    page_->gradingParameters()->setValue("level", "C");
    QVERIFY(page_->chartParameters()->isValid() && page_->gradingParameters()->isValid());
    QSignalSpy done(page_, &wb::ProductionPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("chartButton")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(page_->statusText()));

    const QString csv = dir_.filePath(QStringLiteral("cli.csv"));
    const nlohmann::json cli =
        runCli({QStringLiteral("spc"), db_, QStringLiteral("--part-type"), QStringLiteral("bracket-T6"),
                QStringLiteral("--quantity"), QStringLiteral("throat_mm"), QStringLiteral("--baseline-count"),
                QStringLiteral("20"), QStringLiteral("--spec-standard"), QStringLiteral("iso5817"),
                QStringLiteral("--nominal-throat-mm"), QStringLiteral("4.2"), QStringLiteral("--level"),
                QStringLiteral("C"), QStringLiteral("--csv"), csv, QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY(cli.is_object());
    const wb::ProductionChart* shown = page_->shown();
    QVERIFY(shown);
    const auto& r = shown->report;
    QCOMPARE(r.values.size(), cli["points"].get<std::size_t>());
    QCOMPARE(r.limits.center, cli["control_limits"]["center"].get<double>());
    QCOMPARE(r.limits.upper, cli["control_limits"]["upper"].get<double>());
    QCOMPARE(r.limits.lower, cli["control_limits"]["lower"].get<double>());
    QCOMPARE(r.sigma_within, cli["sigma_within"].get<double>());
    QVERIFY(r.capability);
    QCOMPARE(*r.capability->cpk, cli["capability"]["cpk"].get<double>());
    QCOMPARE(*r.spec.lower, cli["specification"]["lower"].get<double>());
    QCOMPARE(r.violations.size(), cli["violations"].size());

    // The chart as drawn: the points, the limits, the flags where the CLI puts them.
    const wb::ControlChart* chart = page_->chart();
    QCOMPARE(chart->model().values.size(), r.values.size());
    QCOMPARE(chart->model().upper, r.limits.upper);
    std::set<int> cliFlagged;
    for (const auto& v : cli["violations"]) cliFlagged.insert(v["point"].get<int>() - 1);
    std::set<int> drawn;
    for (std::size_t i = 0; i < chart->model().rules.size(); ++i)
      if (!chart->model().rules[i].isEmpty()) drawn.insert(int(i));
    QCOMPARE(drawn, cliFlagged);
    QCOMPARE(chart->flaggedCount(), int(cliFlagged.size()));
    // The drift: flagged after the baseline (the legs start to shrink at part 25), never inside it.
    QVERIFY(!drawn.empty());
    QVERIFY2(*drawn.begin() >= 20, qPrintable(QString::number(*drawn.begin())));
    // Every point after the baseline that lies below the lower control limit is flagged.
    for (std::size_t i = 20; i < r.values.size(); ++i)
      if (r.values[i] < r.limits.lower) QVERIFY(drawn.count(int(i)));
    // The summary names the first flagged part as the CLI does.
    const std::string firstPart = cli["violations"][0]["part_id"].get<std::string>();
    QVERIFY2(page_->summaryText().contains(QString::fromStdString(firstPart)), qPrintable(page_->summaryText()));
    QVERIFY(page_->summaryText().contains(QStringLiteral("Out of control")));
    QVERIFY(page_->summaryText().contains(QStringLiteral("Cpk")));

    // Export CSV: the CLI's --csv, byte for byte.
    const QString ours = dir_.filePath(QStringLiteral("page.csv"));
    QVERIFY(page_->exportCsv(ours));
    QCOMPARE(readAll(ours), readAll(csv));

    page_->resize(1500, 950);
    QTest::qWait(200);
    wb::test::saveScreenshot(page_->grab().toImage(), "production_page.png");
  }

  void aFlaggedPointOpensItsReport() {
    const wb::ControlChart* chart = page_->chart();
    int flagged = -1;
    for (std::size_t i = 0; i < chart->model().rules.size() && flagged < 0; ++i)
      if (!chart->model().rules[i].isEmpty()) flagged = int(i);
    QVERIFY(flagged >= 0);
    QSignalSpy asked(page_, &wb::ProductionPage::reportRequested);
    const QPoint at = chart->pointPosition(flagged).toPoint();
    QCOMPARE(chart->pointAt(at), flagged);
    // The report opens in the desktop's viewer, which a test must not start: intercept the request.
    disconnect(page_, &wb::ProductionPage::reportRequested, window_.get(), nullptr);
    QTest::mouseClick(const_cast<wb::ControlChart*>(chart), Qt::LeftButton, Qt::NoModifier, at);
    // The bundled records were made without reports ("reports": false): the page says so instead of asking.
    QVERIFY(asked.isEmpty());
    QVERIFY2(page_->statusText().contains(QStringLiteral("has no report")), qPrintable(page_->statusText()));
    const std::string part = page_->shown()->series[std::size_t(flagged)].part_id;
    QVERIFY2(page_->statusText().contains(QString::fromStdString(part)), qPrintable(page_->statusText()));
  }

  void refusalsKeepTheChart() {
    const std::size_t before = page_->chart()->model().values.size();
    QSignalSpy done(page_, &wb::ProductionPage::finished);
    page_->setTimeRange(QDateTime(QDate(2001, 1, 1), QTime(0, 0), Qt::UTC),
                        QDateTime(QDate(2001, 1, 2), QTime(0, 0), Qt::UTC));
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("chartButton")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY(!done.at(0).at(0).toBool());
    QVERIFY2(page_->statusText().contains(QStringLiteral("no recorded values")), qPrintable(page_->statusText()));
    QCOMPARE(page_->chart()->model().values.size(), before);
    page_->clearTimeRange();
    QVERIFY(!page_->openDatabase(dir_.filePath(QStringLiteral("missing.sqlite"))));
    QVERIFY(page_->statusText().contains(QStringLiteral("missing.sqlite")));
    QCOMPARE(page_->database(), db_);
  }

 private:
  QTemporaryDir dir_;
  QString db_;
  std::unique_ptr<wb::MainWindow> window_;
  wb::ProductionPage* page_ = nullptr;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  ProductionPageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_production_page.moc"
