// The V-groove multi-layer planner on the planning page under Xvfb (issue 17
// item 9): the bundled groove scan is loaded in the main window, Tools >
// Groove planning (through the menu, with the keyboard) opens the planning
// page with that planner chosen, a click on Plan runs it on the worker
// thread; the bead count, the poses, the rejected sections and the shown
// section's area are weldbench-cli vgroove's on the same file, the section's
// layout splits that area into equal beads, the slider moved with the keyboard
// shows the CLI's next sections, the saved plan is the CLI's --plan (in the
// camera frame and placed by a hand-eye result and shooting pose), "Seed 003
// values" plans as --preset paper003 does, and a refusal (rules no section
// meets, a scan with no groove) shows the CLI's one-line message and changes
// nothing.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "algorithms/planning/plan.h"
#include "algorithms/planning/vgroove_planner.h"
#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/export/export_dialog.h"
#include "app/gui/tools/planning/planning_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/charts/groove_section_view.h"
#include "widgets/charts/series_chart.h"
#include "widgets/number_text.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"

namespace {

const QString kScan = QStringLiteral(WB_SOURCE_DIR "/resources/samples/vgroove.pcd");
const QString kNotAGroove = QStringLiteral(WB_SOURCE_DIR "/resources/samples/tjoint.pcd");

struct CliRun {
  int exitCode = -1;
  nlohmann::json json;  // null unless it succeeded
  QString error;        // stderr
};

// The real weldbench-cli.
CliRun runCli(const QStringList& args) {
  QProcess cli;
  cli.start(QStringLiteral(WB_CLI_PATH), args);
  CliRun r;
  if (!cli.waitForFinished(180000)) return r;
  r.exitCode = cli.exitCode();
  r.error = QString::fromUtf8(cli.readAllStandardError()).trimmed();
  if (r.exitCode == 0) r.json = nlohmann::json::parse(cli.readAllStandardOutput().toStdString(), nullptr, false);
  return r;
}

QString areaText(const nlohmann::json& section) { return wb::fixedText(section["area_mm2"].get<double>(), 2); }

}  // namespace

class VGroovePageTest : public QObject {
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
    cli_ = runCli({QStringLiteral("vgroove"), kScan, QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY2(cli_.json.is_object(), qPrintable(cli_.error));
    QVERIFY(cli_.json["sections"].size() >= 10);
  }
  void cleanupTestCase() { window_.reset(); }

  void opensFromTheToolsMenuWithTheGroovePlanner() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("vgrooveAction"));
    QVERIFY(action != nullptr);
    QCOMPARE(action->text(), QStringLiteral("&Groove planning…"));
    // Alt+T opens Tools, G its "Groove planning…".
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QSignalSpy triggered(action, &QAction::triggered);
    QTest::keyClick(window_.get(), Qt::Key_T, Qt::AltModifier);
    QTRY_VERIFY(qobject_cast<QMenu*>(QApplication::activePopupWidget()) != nullptr);
    QCOMPARE(QApplication::activePopupWidget()->objectName(), QStringLiteral("toolsMenu"));
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_G);
    QTRY_COMPARE(triggered.count(), 1);
    page_ = window_->findChild<wb::PlanningPage*>();
    QVERIFY(page_ != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(page_));
    QCOMPARE(page_->planner(), wb::PlanningPage::Planner::VGroove);
    auto* combo = page_->findChild<QComboBox*>(QStringLiteral("plannerCombo"));
    QCOMPARE(combo->currentIndex(), 2);
    QCOMPARE(combo->currentText(), QStringLiteral("Groove (V-groove multi-layer)"));
    QVERIFY(page_->vgrooveParameters()->isVisible());
    QVERIFY(!page_->saddleParameters()->isVisible());
    QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("seedPresetButton"))->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(page_->scan() != nullptr, 30000);
  }

  void plansTheGrooveAsTheCliDoes() {
    planAndWait(true);
    QCOMPARE(page_->source(), wb::PlanningPage::Source::VGroove);
    QVERIFY(page_->vgrooveResult() != nullptr);
    auto* tabs = page_->findChild<QTabWidget*>(QStringLiteral("planningTables"));
    QCOMPARE(tabs->currentWidget()->objectName(), QStringLiteral("grooveTab"));

    // Beads, layers, poses, rejected sections: the CLI's.
    const nlohmann::json& cli = cli_.json;
    const int beads = cli["beads"].get<int>();
    const int layers = int(cli["beads_per_layer"].size());
    QStringList counts;
    for (const auto& c : cli["beads_per_layer"]) counts << QString::number(c.get<int>());
    const QString summary = page_->grooveSummaryText();
    QVERIFY2(summary.contains(QStringLiteral("Beads per layer (root first): %1, %2 beads in %3 layers")
                                  .arg(counts.join(QStringLiteral(", ")))
                                  .arg(beads)
                                  .arg(layers)),
             qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Poses: %1 ").arg(cli["poses"].get<int>())), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("%1 rejected").arg(cli["rejected_sections"].get<int>())),
             qPrintable(summary));
    QVERIFY2(summary.contains(cli["warnings"].empty()
                                  ? QStringLiteral("Warnings: none")
                                  : QStringLiteral("Warnings: %1 (listed under the view)").arg(cli["warnings"].size())),
             qPrintable(summary));
    QCOMPARE(int(page_->plan()->welds.size()), beads);

    // The section shown: the CLI's section of that index, its area split into equal beads.
    const nlohmann::json& sections = cli["sections"];
    const int n = int(sections.size());
    const int k = page_->grooveSection();
    QVERIFY(k >= 0 && k < n);
    checkSectionShown(k);
    const wb::BeadLayout& layout = page_->sectionView()->layout();
    QCOMPARE(int(layout.beads.size()), beads);
    const double area = sections[std::size_t(k)]["area_mm2"].get<double>();
    double sum = 0;
    for (const wb::Bead& b : layout.beads) {
      QVERIFY2(std::abs(b.area_mm2 - area / beads) < 1e-6, qPrintable(QString::number(b.area_mm2)));
      sum += b.area_mm2;
    }
    QVERIFY(std::abs(sum - area) < 1e-6);

    // The charts along the seam: one point a section, the area chart the CLI's areas.
    for (wb::SeriesChart* c : {page_->widthChart(), page_->depthChart(), page_->areaChart(), page_->speedChart()})
      QCOMPARE(int(c->points().size()), n);
    for (int i = 0; i < n; ++i) {
      QVERIFY(std::abs(page_->areaChart()->points()[std::size_t(i)].y() -
                       sections[std::size_t(i)]["area_mm2"].get<double>()) < 1e-6);
      QVERIFY(std::abs(page_->depthChart()->points()[std::size_t(i)].y() -
                       sections[std::size_t(i)]["depth_mm"].get<double>()) < 1e-6);
    }
    // The centreline and the beads' paths in the 3-D view.
    QVERIFY(page_->view()->overlayNames().contains("planning_vgroove"));
    QVERIFY(page_->view()->overlayNames().contains("planning_path"));
    // The README's picture (resources/screenshots/vgroove_page.png is a copy of it).
    QVERIFY(!wb::test::saveScreenshot(page_->renderToImage(), "vgroove_page.png").isEmpty());
  }

  void theSliderFollowsTheKeyboard() {
    auto* slider = page_->findChild<QSlider*>(QStringLiteral("sectionSlider"));
    auto* spin = page_->findChild<QSpinBox*>(QStringLiteral("sectionSpin"));
    QVERIFY(slider != nullptr && spin != nullptr);
    const int n = int(cli_.json["sections"].size());
    page_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(page_));
    QVERIFY(slider->isVisible() && slider->isEnabled());
    slider->setFocus();
    QTRY_VERIFY(slider->hasFocus());
    const int k = page_->grooveSection();
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(page_->grooveSection(), k + 1);
    QCOMPARE(spin->value(), k + 2);
    checkSectionShown(k + 1);
    QTest::keyClick(slider, Qt::Key_Home);
    QCOMPARE(page_->grooveSection(), 0);
    checkSectionShown(0);
    QTest::keyClick(slider, Qt::Key_End);
    QCOMPARE(page_->grooveSection(), n - 1);
    checkSectionShown(n - 1);
    // The spin box moves the slider too.
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QString::number(n / 3));
    QTest::keyClick(spin, Qt::Key_Enter);
    QCOMPARE(slider->value(), n / 3);
    checkSectionShown(n / 3 - 1);

    page_->setGrooveSection(n / 2);
    page_->resize(1500, 950);
    QTest::qWait(400);
    wb::test::saveScreenshot(page_->renderToImage(), "vgroove_page.png");
  }

  void savesTheCliPlan() {
    const QString saved = dir_.filePath(QStringLiteral("page_plan.json"));
    const QString byCli = dir_.filePath(QStringLiteral("cli_plan.json"));
    QVERIFY(page_->savePlanTo(saved));
    const CliRun run = runCli({QStringLiteral("vgroove"), kScan, QStringLiteral("--plan"), byCli,
                               QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.error));
    comparePlans(wb::loadPlan(saved.toStdString()), wb::loadPlan(byCli.toStdString()));
    QVERIFY(page_->showExportDialog() != nullptr);
    page_->showExportDialog()->close();
  }

  void aHandEyeFramePlacesTheGrooveAsTheCliDoes() {
    // Eye-in-hand: a gripper_T_camera made here, and a shooting pose in rpy.
    Eigen::Isometry3d gripper_T_camera = Eigen::Isometry3d::Identity();
    gripper_T_camera.linear() =
        Eigen::AngleAxisd(2.1 * M_PI / 180, Eigen::Vector3d(0.2, 0.5, -0.8).normalized()).toRotationMatrix();
    gripper_T_camera.translation() = Eigen::Vector3d(31.5, -87.25, 140.125);
    nlohmann::json m = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 4; ++c) row.push_back(gripper_T_camera.matrix()(r, c));
      m.push_back(row);
    }
    const QString handEye = dir_.filePath(QStringLiteral("handeye.json"));
    std::ofstream(handEye.toStdString()) << nlohmann::json{{"gripper_T_camera", m}, {"method", "test"}}.dump();
    const QString pose = QStringLiteral("412.5,-120.25,655.0,179.5,-2.25,35.75");
    auto* combo = page_->findChild<QComboBox*>(QStringLiteral("frameCombo"));
    combo->setCurrentIndex(combo->findData(QStringLiteral("handeye")));
    page_->findChild<QLineEdit*>(QStringLiteral("handEyeEdit"))->setText(handEye);
    page_->findChild<QLineEdit*>(QStringLiteral("poseEdit"))->setText(pose);
    auto* convention = page_->findChild<QComboBox*>(QStringLiteral("conventionCombo"));
    convention->setCurrentIndex(convention->findText(QStringLiteral("rpy")));
    // The shown groove plan is placed at once.
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("base"));
    const QString saved = dir_.filePath(QStringLiteral("page_base_plan.json"));
    const QString byCli = dir_.filePath(QStringLiteral("cli_base_plan.json"));
    QVERIFY(page_->savePlanTo(saved));
    const CliRun run = runCli({QStringLiteral("vgroove"), kScan, QStringLiteral("--hand-eye"), handEye,
                               QStringLiteral("--pose"), pose, QStringLiteral("--convention"), QStringLiteral("rpy"),
                               QStringLiteral("--plan"), byCli, QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.error));
    comparePlans(wb::loadPlan(saved.toStdString()), wb::loadPlan(byCli.toStdString()));
    combo->setCurrentIndex(combo->findData(QStringLiteral("camera")));
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("camera"));
  }

  void aRefusalChangesNothing() {
    // Rules no section meets: the planner's message, the groove plan stays.
    const wb::Plan* shown = page_->plan();
    const QString label = page_->grooveSectionText();
    page_->vgrooveParameters()->setValue("min_depth_mm", 25.0);
    planAndWait(false);
    const CliRun run = runCli({QStringLiteral("vgroove"), kScan, QStringLiteral("--min-depth-mm"), QStringLiteral("25"),
                               QStringLiteral("--json"), QStringLiteral("-")});
    QCOMPARE(run.exitCode, 2);
    const QString message = run.error.section(QStringLiteral("vgroove: "), 1);
    QVERIFY(!message.isEmpty());
    QVERIFY2(page_->statusText().contains(message), qPrintable(page_->statusText() + " / CLI " + message));
    QVERIFY(!page_->statusText().contains(QLatin1Char('\n')));
    QCOMPARE(page_->plan(), shown);
    QCOMPARE(page_->source(), wb::PlanningPage::Source::VGroove);
    QCOMPARE(page_->grooveSectionText(), label);
    page_->vgrooveParameters()->resetToDefaults();

    // A scan with no groove: its plan is gone with the scan, the refusal adds nothing.
    QSignalSpy loaded(page_, &wb::PlanningPage::scanLoaded);
    page_->openScanFile(kNotAGroove);
    QVERIFY(loaded.wait(60000));
    QCOMPARE(page_->source(), wb::PlanningPage::Source::None);
    planAndWait(false);
    const CliRun tjoint =
        runCli({QStringLiteral("vgroove"), kNotAGroove, QStringLiteral("--json"), QStringLiteral("-")});
    QCOMPARE(tjoint.exitCode, 2);
    const QString refusal = tjoint.error.section(QStringLiteral("vgroove: "), 1);
    QVERIFY(refusal.contains(QStringLiteral("no groove")));
    QCOMPARE(page_->statusText(), QStringLiteral("No groove plan: %1").arg(refusal));
    QVERIFY(page_->plan() == nullptr);
    QCOMPARE(page_->source(), wb::PlanningPage::Source::None);
    QCOMPARE(page_->grooveSection(), -1);
    QVERIFY(!page_->sectionView()->hasSection());
    QVERIFY(page_->grooveSectionText().isEmpty());
    QVERIFY(page_->areaChart()->points().empty());
  }

  void seed003ValuesPlanAsThePresetDoes() {
    QSignalSpy loaded(page_, &wb::PlanningPage::scanLoaded);
    page_->openScanFile(kScan);
    QVERIFY(loaded.wait(60000));
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("seedPresetButton")), Qt::LeftButton);
    const nlohmann::json params = page_->vgrooveParameters()->params();
    const nlohmann::json preset = wb::vgroovePaperPreset();
    for (const auto& [key, value] : preset.items()) QVERIFY2(params[key] == value, key.c_str());
    planAndWait(true);
    const CliRun run = runCli({QStringLiteral("vgroove"), kScan, QStringLiteral("--preset"), QStringLiteral("paper003"),
                               QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY2(run.json.is_object(), qPrintable(run.error));
    QCOMPARE(int(page_->vgrooveResult()->beads.size()), run.json["beads"].get<int>());
    QCOMPARE(int(page_->vgrooveResult()->rejected), run.json["rejected_sections"].get<int>());
    QCOMPARE(page_->vgrooveResult()->method, std::string("paper003"));
    QVERIFY2(page_->grooveSummaryText().contains(
                 QStringLiteral("Warnings: %1 (listed under the view)").arg(run.json["warnings"].size())),
             qPrintable(page_->grooveSummaryText()));
    const int k = page_->grooveSection();
    QVERIFY2(page_->grooveSectionText().contains(
                 QStringLiteral("area %1 mm²").arg(areaText(run.json["sections"][std::size_t(k)]))),
             qPrintable(page_->grooveSectionText()));
    // A section outside seed 003's rules says so: its label gives the CLI's reason.
    const nlohmann::json& sections = run.json["sections"];
    for (std::size_t i = 0; i < sections.size(); ++i) {
      if (sections[i]["status"] != "filled") continue;
      page_->setGrooveSection(int(i));
      const QString reason = QString::fromStdString(sections[i]["reason"].get<std::string>());
      QVERIFY2(page_->grooveSectionText().endsWith(QStringLiteral(" (rejected: %1)").arg(reason)),
               qPrintable(page_->grooveSectionText() + " / " + reason));
      QTest::qWait(200);
      wb::test::saveScreenshot(page_->renderToImage(), "vgroove_page_seed003_rejected.png");
      break;
    }
  }

 private:
  // Welds, ids, layers, every pose's position, orientation and speed.
  static void comparePlans(const wb::Plan& a, const wb::Plan& b) {
    QCOMPARE(a.frame_name, b.frame_name);
    QCOMPARE(a.welds.size(), b.welds.size());
    for (std::size_t w = 0; w < a.welds.size(); ++w) {
      QCOMPARE(a.welds[w].id, b.welds[w].id);
      QCOMPARE(a.welds[w].layer, b.welds[w].layer);
      QCOMPARE(a.welds[w].poses.size(), b.welds[w].poses.size());
      for (std::size_t i = 0; i < a.welds[w].poses.size(); ++i) {
        QVERIFY((a.welds[w].poses[i].p - b.welds[w].poses[i].p).norm() < 1e-6);
        QVERIFY(a.welds[w].poses[i].q.angularDistance(b.welds[w].poses[i].q) < 1e-6);
        QVERIFY(std::abs(a.welds[w].poses[i].v - b.welds[w].poses[i].v) < 1e-6);
      }
    }
  }

  void planAndWait(bool expectOk) {
    auto* planButton = page_->findChild<QPushButton*>(QStringLiteral("planButton"));
    QTRY_VERIFY_WITH_TIMEOUT(planButton->isEnabled(), 30000);
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(planButton, Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), expectOk);
  }

  // The label, the view and the result at section k (from 0) against the CLI's section k.
  void checkSectionShown(int k) {
    const nlohmann::json& sections = cli_.json["sections"];
    const nlohmann::json& s = sections[std::size_t(k)];
    const QString expected = QStringLiteral("section %1 of %2, s = %3 mm, area %4 mm², %5 beads")
                                 .arg(k + 1)
                                 .arg(sections.size())
                                 .arg(wb::fixedText(s["s_mm"].get<double>(), 1))
                                 .arg(areaText(s))
                                 .arg(cli_.json["beads"].get<int>());
    QVERIFY2(page_->grooveSectionText().startsWith(expected),
             qPrintable(page_->grooveSectionText() + " / " + expected));
    QVERIFY(page_->sectionView()->hasSection());
    QVERIFY(std::abs(page_->sectionView()->section().area_mm2 - s["area_mm2"].get<double>()) < 1e-6);
    QVERIFY(std::abs(page_->sectionView()->layout().area_mm2 - s["area_mm2"].get<double>()) < 1e-6);
    QVERIFY(!page_->sectionView()->section().profile.empty());
    // The charts mark where the section lies along the seam.
    QVERIFY(std::abs(page_->areaChart()->marker() - s["s_mm"].get<double>()) < 1e-9);
  }

  QTemporaryDir dir_;
  std::unique_ptr<wb::MainWindow> window_;
  wb::PlanningPage* page_ = nullptr;
  CliRun cli_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  VGroovePageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_vgroove_page.moc"
