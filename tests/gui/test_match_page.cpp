// Match to CAD on the planning page under Xvfb (issue 18 item 6): Tools >
// Match to CAD opens the planning page with the seam matcher chosen; a
// library of two S-shaped model seams (x = A sin(2 pi y / 150), A = 12 and 8)
// and an observation made by hand (60 % of the A = 12 seam, turned 20° and
// moved by (30, -20, 400) mm, with noise) are written as files and set in the
// choosers; a click on Match runs the matcher on the worker thread. The
// chosen model is the A = 12 one, the score table has both models, the
// estimated placement moves the model onto the known truth within 0.1 mm, the
// saved plan's first pose is the truth-moved model's, the Robot frame group
// places it (a hand-eye result and a shooting pose), and a bad library file
// or an unreadable observed seam shows a message naming it and keeps the
// previous result.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "algorithms/core/pose_convention.h"
#include "algorithms/planning/plan.h"
#include "algorithms/planning/seam_model_library.h"
#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/planning/planning_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/charts/colour_bar.h"
#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// x = A sin(2 pi y / 150), y in [-75, 75], z = 0, every 0.5 mm along y.
std::vector<Eigen::Vector3d> sSeam(double amplitude) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= 300; ++i) {
    const double y = -75 + 0.5 * i;
    out.emplace_back(amplitude * std::sin(2 * kPi * y / 150), y, 0);
  }
  return out;
}

nlohmann::json modelJson(const std::string& name, const std::vector<Eigen::Vector3d>& points) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points) pts.push_back({p.x(), p.y(), p.z()});
  // The camera looks along its +z at the part (observed z = 400 lies in
  // front of it) and the part's z is turned only 20° from the camera's: the
  // torch comes from the camera's side, along the part's +z.
  return {{"name", name}, {"points", pts}, {"approach", {0, 0, 1}}};
}

// The truth: the part turned 20° about a tilted axis and moved to (30, -20, 400).
Eigen::Isometry3d truthObservedTModel() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(20 * kPi / 180, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(30, -20, 400);
  return T;
}

// The largest distance between the model's points moved by `a` and by `b`.
double largestGap(const std::vector<Eigen::Vector3d>& model, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  double gap = 0;
  for (const auto& p : model) gap = std::max(gap, (a * p - b * p).norm());
  return gap;
}

}  // namespace

class MatchPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/false));
    // The library: both amplitudes.
    model12_ = sSeam(12);
    const nlohmann::json library = {
        {"version", 1}, {"units", "mm"}, {"models", {modelJson("S150-A12", model12_), modelJson("S150-A8", sSeam(8))}}};
    libraryPath_ = dir_.filePath(QStringLiteral("library.json"));
    std::ofstream(libraryPath_.toStdString()) << library.dump(1);
    // The observation: the first 60 % of the A = 12 seam (y in [-75, 15]), moved by the truth, 0.02 mm noise.
    std::mt19937 rng(4);
    std::normal_distribution<double> noise(0, 0.02);
    const Eigen::Isometry3d truth = truthObservedTModel();
    std::ofstream csv(dir_.filePath(QStringLiteral("observed.csv")).toStdString());
    csv << "x,y,z\n";
    csv.precision(10);
    for (std::size_t i = 0; i <= 180; ++i) {
      const Eigen::Vector3d p = truth * model12_[i] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      csv << p.x() << ',' << p.y() << ',' << p.z() << '\n';
    }
    csv.close();
    observedPath_ = dir_.filePath(QStringLiteral("observed.csv"));
    // A library with an error: a model without points.
    badLibraryPath_ = dir_.filePath(QStringLiteral("bad_library.json"));
    std::ofstream(badLibraryPath_.toStdString()) << R"({"version": 1, "models": [{"name": "empty"}]})";

    window_ = std::make_unique<wb::MainWindow>();
    window_->setPersistSettings(false);
    window_->setShowErrorDialogs(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanupTestCase() { window_.reset(); }

  void opensFromTheToolsMenuWithTheMatcher() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("matchAction"));
    QVERIFY(action != nullptr);
    QCOMPARE(action->text(), QStringLiteral("&Match to CAD…"));
    action->trigger();
    page_ = window_->findChild<wb::PlanningPage*>();
    QVERIFY(page_ != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(page_));
    QCOMPARE(page_->planner(), wb::PlanningPage::Planner::Match);
    QCOMPARE(page_->findChild<QComboBox*>(QStringLiteral("plannerCombo"))->currentIndex(), 3);
    QVERIFY(page_->matchParameters()->isVisible());
    // No scan is needed, but both files are.
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("planButton"));
    QCOMPARE(run->text(), QStringLiteral("Match"));
    QVERIFY(!run->isEnabled());
  }

  void matchesTheObservedSeamToTheRightModel() {
    // Typed into the choosers as a hand would.
    auto* observed = page_->findChild<QLineEdit*>(QStringLiteral("matchObservedEdit"));
    auto* library = page_->findChild<QLineEdit*>(QStringLiteral("matchLibraryEdit"));
    QVERIFY(observed && library);
    QTest::keyClicks(observed, observedPath_);
    QTest::keyClicks(library, libraryPath_);
    QCOMPARE(page_->matchObservedFile(), observedPath_);
    QCOMPARE(page_->matchLibraryFile(), libraryPath_);
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("planButton"));
    QVERIFY(run->isEnabled());
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    QCOMPARE(page_->source(), wb::PlanningPage::Source::Match);
    const wb::SeamMatchResult* r = page_->matchResult();
    QVERIFY(r != nullptr);

    // The chosen model, as the match tab names it; the table has both, the chosen one first in score.
    QCOMPARE(r->model, std::string("S150-A12"));
    QCOMPARE(page_->findChild<QLabel*>(QStringLiteral("matchModelLabel"))->text(), QStringLiteral("Model: S150-A12"));
    auto* tabs = page_->findChild<QTabWidget*>(QStringLiteral("planningTables"));
    QCOMPARE(tabs->currentWidget()->objectName(), QStringLiteral("matchTab"));
    QTableWidget* table = page_->matchScoreTable();
    QCOMPARE(table->rowCount(), 2);
    QCOMPARE(table->item(0, 0)->text(), QStringLiteral("S150-A12"));
    QCOMPARE(table->item(1, 0)->text(), QStringLiteral("S150-A8"));
    QVERIFY(table->item(0, 0)->font().bold());
    QVERIFY(!table->item(1, 0)->font().bold());
    QVERIFY(r->scores[0].score < r->scores[1].score);

    // The estimate against the truth. The S is point-symmetric, (x, y) ->
    // (-x, -y), and so is any stretch of it against its twin on the other
    // half: the truth turned by 180° about the model's z fits the observation
    // exactly as well (with this noise the matcher picks the twin; it counts
    // the twin as the same path welded from the other end and does not warn).
    // Either placement puts the model's points onto the true curve; the
    // plan's first pose is the first model pose moved by the placement found.
    const Eigen::Isometry3d truth = truthObservedTModel();
    const Eigen::Isometry3d estimate = r->model_T_observed.inverse();
    Eigen::Isometry3d twin = Eigen::Isometry3d::Identity();
    twin.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double gap = largestGap(model12_, estimate, truth), twinGap = largestGap(model12_, estimate, truth * twin);
    qInfo("model moved by the estimate against the truth: %.4f mm (against its symmetric twin: %.4f mm)", gap, twinGap);
    QVERIFY2(gap < 0.1 || twinGap < 0.1, qPrintable(QStringLiteral("%1 / %2 mm").arg(gap).arg(twinGap)));
    const bool trueSide = gap < 0.1;
    // The residuals: one per observed point, at the noise.
    QCOMPARE(int(r->residuals_mm.size()), 181);
    QCOMPARE(int(page_->matchObserved().size()), 181);
    QVERIFY(r->rms_mm < 0.1);
    QVERIFY(page_->residualBar()->isVisible());
    QVERIFY(page_->residualBar()->hi() > 0);
    // The candidates, the chosen curve, the residual points and the path are drawn.
    for (const char* name : {"planning_match", "planning_match_points", "planning_path"})
      QVERIFY2(page_->view()->overlayNames().contains(QString::fromLatin1(name)), name);

    // Save plan: its first pose is the model's first pose moved by the truth (or the twin's).
    const QString planPath = dir_.filePath(QStringLiteral("matched_plan.json"));
    QVERIFY(page_->savePlanTo(planPath));
    const wb::Plan saved = wb::loadPlan(planPath.toStdString());
    QCOMPARE(int(saved.welds.size()), 1);
    QCOMPARE(saved.welds[0].poses.size(), model12_.size());
    const Eigen::Vector3d expected = (trueSide ? truth : truth * twin) * model12_.front();
    const double firstGap = (saved.welds[0].poses.front().p - expected).norm();
    QVERIFY2(firstGap < 0.1, qPrintable(QStringLiteral("%1 mm").arg(firstGap)));
    QCOMPARE(QString::fromStdString(saved.frame_name), QStringLiteral("camera"));
    cameraFirst_ = saved.welds[0].poses.front().p;

    page_->resize(1500, 950);
    QTest::qWait(300);
    wb::test::saveScreenshot(page_->renderToImage(), "match_page.png");
  }

  void theRobotFrameGroupPlacesTheMatchedPlan() {
    // Eye-in-hand: a gripper_T_camera made here and a shooting pose in rpy;
    // the shown plan is placed at once, its first pose at base_T_camera times the camera one.
    Eigen::Isometry3d gripper_T_camera = Eigen::Isometry3d::Identity();
    gripper_T_camera.linear() =
        Eigen::AngleAxisd(3 * kPi / 180, Eigen::Vector3d(0.3, -0.4, 0.9).normalized()).toRotationMatrix();
    gripper_T_camera.translation() = Eigen::Vector3d(-12.5, 60.25, 150);
    nlohmann::json m = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 4; ++c) row.push_back(gripper_T_camera.matrix()(r, c));
      m.push_back(row);
    }
    const QString handEye = dir_.filePath(QStringLiteral("handeye.json"));
    std::ofstream(handEye.toStdString()) << nlohmann::json{{"gripper_T_camera", m}, {"method", "test"}}.dump();
    const std::string pose = "650.0,-80.5,420.25,179.0,1.5,-30.0";
    auto* combo = page_->findChild<QComboBox*>(QStringLiteral("frameCombo"));
    combo->setCurrentIndex(combo->findData(QStringLiteral("handeye")));
    page_->findChild<QLineEdit*>(QStringLiteral("handEyeEdit"))->setText(handEye);
    page_->findChild<QLineEdit*>(QStringLiteral("poseEdit"))->setText(QString::fromStdString(pose));
    auto* convention = page_->findChild<QComboBox*>(QStringLiteral("conventionCombo"));
    convention->setCurrentIndex(convention->findText(QStringLiteral("rpy")));
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("base"));
    const QString path = dir_.filePath(QStringLiteral("matched_base_plan.json"));
    QVERIFY(page_->savePlanTo(path));
    const wb::Plan saved = wb::loadPlan(path.toStdString());
    const Eigen::Isometry3d base_T_gripper =
        wb::poseFromText(pose, wb::parsePoseConvention("rpy", "convention"), "pose");
    const double gap = (saved.welds[0].poses.front().p - base_T_gripper * gripper_T_camera * cameraFirst_).norm();
    QVERIFY2(gap < 1e-6, qPrintable(QStringLiteral("%1 mm").arg(gap)));
    combo->setCurrentIndex(combo->findData(QStringLiteral("camera")));
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("camera"));
  }

  void aBadLibraryShowsItsMessageAndKeepsTheResult() {
    const wb::SeamMatchResult* before = page_->matchResult();
    const wb::Plan* planBefore = page_->plan();
    auto* library = page_->findChild<QLineEdit*>(QStringLiteral("matchLibraryEdit"));
    library->clear();
    QTest::keyClicks(library, badLibraryPath_);
    auto* run = page_->findChild<QPushButton*>(QStringLiteral("planButton"));
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    const QString status = page_->statusText();
    QVERIFY2(status.contains(badLibraryPath_), qPrintable(status));
    QVERIFY2(!status.contains(QLatin1Char('\n')), qPrintable(status));
    QCOMPARE(page_->matchResult(), before);
    QCOMPARE(page_->plan(), planBefore);
    QCOMPARE(page_->source(), wb::PlanningPage::Source::Match);
    QCOMPARE(page_->matchScoreTable()->rowCount(), 2);
    QCOMPARE(page_->matchModelText(), QStringLiteral("Model: S150-A12"));

    // An observed seam that cannot be read: the same.
    library->clear();
    QTest::keyClicks(library, libraryPath_);
    auto* observed = page_->findChild<QLineEdit*>(QStringLiteral("matchObservedEdit"));
    observed->clear();
    const QString missing = dir_.filePath(QStringLiteral("no_such_seam.csv"));
    QTest::keyClicks(observed, missing);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(page_->statusText().contains(missing), qPrintable(page_->statusText()));
    QCOMPARE(page_->matchResult(), before);
    QCOMPARE(page_->matchScoreTable()->rowCount(), 2);
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<wb::MainWindow> window_;
  wb::PlanningPage* page_ = nullptr;
  std::vector<Eigen::Vector3d> model12_;
  Eigen::Vector3d cameraFirst_ = Eigen::Vector3d::Zero();  // the saved plan's first pose in the camera frame
  QString libraryPath_, badLibraryPath_, observedPath_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  MatchPageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_match_page.moc"
