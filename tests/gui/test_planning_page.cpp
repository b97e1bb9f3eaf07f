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
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <array>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "algorithms/export/exporter.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/plan.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/gui_setup.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/export/export_dialog.h"
#include "app/gui/tools/planning/planning_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/view/cloud_view.h"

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

// Acts on the next modal dialog of type T once it is shown: it opens inside
// a nested event loop, so this polls from timers until it has acted or the
// watch returned goes out of scope (a dialog that must not come, or a test
// that failed early: the action's references are gone then).
struct ModalWatch {
  std::shared_ptr<bool> on = std::make_shared<bool>(true);
  ~ModalWatch() { *on = false; }
};
template <class T>
void pollModal(std::function<void(T*)> act, std::shared_ptr<bool> on) {
  QTimer::singleShot(100, [act, on] {
    if (!*on) return;
    if (auto* d = qobject_cast<T*>(QApplication::activeModalWidget())) {
      *on = false;
      act(d);
      return;
    }
    pollModal<T>(act, on);
  });
}
template <class T>
[[nodiscard]] std::unique_ptr<ModalWatch> onModal(std::function<void(T*)> act) {
  auto watch = std::make_unique<ModalWatch>();
  pollModal<T>(std::move(act), watch->on);
  return watch;
}

// Qt's own file dialog under Xvfb: the name typed into its file name box, then
// Enter. Its completer is switched off first: its list pops up as the model of
// /tmp loads (when is a race), takes keys and the Return, and picks a directory.
bool typeFileName(QFileDialog* d, const QString& path) {
  auto* name = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
  if (!name) {
    d->reject();  // fail, not hang in its event loop
    return false;
  }
  name->setCompleter(nullptr);
  name->clear();
  QTest::keyClicks(name, path);
  QTest::keyClick(name, Qt::Key_Return);
  // Still open: the Return came before the dialog was ready for it (its model
  // of the folder loads on a thread); accept the same name as Return does.
  // Still open after that: reject, so the test fails instead of hanging.
  QPointer<QFileDialog> dialog(d);
  QTimer::singleShot(500, [dialog, path] {
    if (!dialog || !dialog->isVisible()) return;
    dialog->selectFile(path);
    static_cast<QDialog*>(dialog.data())->accept();  // QFileDialog::accept, public through QDialog
  });
  QTimer::singleShot(5000, [dialog] {
    if (dialog && dialog->isVisible()) dialog->reject();
  });
  return name->text() == path;
}

// Selects the item whose data (or text) is `value` with the arrow keys, as a user does.
bool chooseByKeys(QComboBox* combo, const QString& value, bool byText = false) {
  if (!combo) return false;
  combo->setFocus();
  auto current = [&] { return byText ? combo->currentText() : combo->currentData().toString(); };
  QTest::keyClick(combo, Qt::Key_Home);
  for (int i = 0; i < combo->count() && current() != value; ++i) QTest::keyClick(combo, Qt::Key_Down);
  return current() == value;
}

QStringList readLines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll()).split(QRegularExpression("\r?\n"));
}

// Every FRAME and E6POS of a KRL .dat: name -> X, Y, Z, A, B, C as printed.
std::map<std::string, std::array<double, 6>> krlFrames(const QString& dat) {
  static const QRegularExpression decl(
      R"(^DECL (?:FRAME|E6POS) (\w+)=\{X ([-\d.]+),Y ([-\d.]+),Z ([-\d.]+),A ([-\d.]+),B ([-\d.]+),C ([-\d.]+))");
  std::map<std::string, std::array<double, 6>> out;
  for (const QString& line : readLines(dat)) {
    const auto m = decl.match(line);
    if (!m.hasMatch()) continue;
    std::array<double, 6> v{};
    for (int i = 0; i < 6; ++i) v[std::size_t(i)] = m.captured(i + 2).toDouble();
    out[m.captured(1).toStdString()] = v;
  }
  return out;
}

// Runs the real weldbench-cli; true when it exits 0.
bool runCli(const QStringList& args) {
  QProcess cli;
  cli.start(QStringLiteral(WB_CLI_PATH), args);
  if (!cli.waitForFinished(180000)) return false;
  if (cli.exitCode() != 0) qWarning("weldbench-cli: %s", cli.readAllStandardError().constData());
  return cli.exitStatus() == QProcess::NormalExit && cli.exitCode() == 0;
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

  // ---- The robot frame (issue 21) ----

  void theFrameLabelSaysCamera() {
    auto* combo = page_->findChild<QComboBox*>(QStringLiteral("frameCombo"));
    QVERIFY2(combo != nullptr, "no robot frame choice on the page");
    QCOMPARE(combo->currentData().toString(), QStringLiteral("camera"));
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("camera"));
    const QString text = page_->planFrameText();
    QVERIFY2(text.contains("camera frame") && text.contains("wrong place"), qPrintable(text));
    wb::test::saveScreenshot(page_->renderToImage(), "planning_page_camera_frame.png");
  }

  void exportingACameraPlanAsksFirst() {
    auto* dialog = openExportDialog();
    QVERIFY(dialog != nullptr);
    QVERIFY(chooseByKeys(dialog->findChild<QComboBox*>(QStringLiteral("formatCombo")), QStringLiteral("krl")));
    QVERIFY2(dialog->warnings().contains(QString::fromStdString(wb::cameraFrameWarning())),
             qPrintable(dialog->warnings().join('\n')));
    auto* save = dialog->findChild<QPushButton*>(QStringLiteral("saveProgramButton"));
    QTemporaryDir out;

    // No (the default): nothing is written, no file dialog opens.
    bool asked = false, defaultIsNo = false, fileDialog = false;
    const auto question = onModal<QMessageBox>([&](QMessageBox* box) {
      asked = true;
      defaultIsNo = box->defaultButton() == box->button(QMessageBox::No);
      QTest::mouseClick(box->button(QMessageBox::No), Qt::LeftButton);
    });
    auto noFileDialog = onModal<QFileDialog>([&](QFileDialog* d) {
      fileDialog = true;
      d->reject();
    });
    QTest::mouseClick(save, Qt::LeftButton);
    QTRY_VERIFY2_WITH_TIMEOUT(asked, "no confirmation for a plan in the camera frame", 60000);
    QVERIFY(defaultIsNo);
    QTest::qWait(1200);  // a file dialog would have opened by now
    noFileDialog.reset();
    QVERIFY(!fileDialog);
    QCOMPARE(QDir(out.path()).entryList(QDir::Files).size(), 0);

    // Yes: the file dialog, then a program whose header carries the warning.
    const QString path = out.filePath(QStringLiteral("WELDBENCH.src"));
    asked = false;
    bool saved = false;
    const auto yesQuestion = onModal<QMessageBox>([&](QMessageBox* box) {
      asked = true;
      QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
    });
    const auto fileDialogWatch = onModal<QFileDialog>([&](QFileDialog* d) { saved = typeFileName(d, path); });
    QTest::mouseClick(save, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(asked, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(saved, 60000);
    QTRY_VERIFY(QFile::exists(path));
    const QStringList header = readLines(path).mid(0, 8);
    QVERIFY2(header.filter("; WARNING: the plan is in the camera frame").size() == 1, qPrintable(header.join('\n')));
    QVERIFY(
        readLines(out.filePath(QStringLiteral("WELDBENCH.dat"))).filter("WARNING: the plan is in the camera").size() ==
        1);
    dialog->close();
  }

  void aHandEyeFramePlansAsTheCliDoes() {
    // Eye-in-hand: gripper_T_camera built here, exactly rigid, written with every digit.
    Eigen::Isometry3d gripper_T_camera = Eigen::Isometry3d::Identity();
    gripper_T_camera.linear() =
        Eigen::AngleAxisd(1.3 * M_PI / 180, Eigen::Vector3d(0.3, -0.2, 0.9).normalized()).toRotationMatrix();
    gripper_T_camera.translation() = Eigen::Vector3d(-40.7215, 115.447, -126.3277);
    nlohmann::json m = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 4; ++c) row.push_back(gripper_T_camera.matrix()(r, c));
      m.push_back(row);
    }
    const QString handEye = dir_.filePath(QStringLiteral("handeye.json"));
    std::ofstream(handEye.toStdString()) << nlohmann::json{{"gripper_T_camera", m}, {"method", "test"}}.dump();
    // Seed 000's shooting posture, rpy: R = Rz(20.09)·Ry(3.37)·Rx(-174.76).
    const QString pose = QStringLiteral("-272.08,647.67,419.28,-174.76,3.37,20.09");
    Eigen::Isometry3d base_T_gripper = Eigen::Isometry3d::Identity();
    base_T_gripper.linear() = (Eigen::AngleAxisd(20.09 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(3.37 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-174.76 * M_PI / 180, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    base_T_gripper.translation() = Eigen::Vector3d(-272.08, 647.67, 419.28);

    // Choose it as a user does: the combo by keys, the file and the pose typed, the convention by keys.
    auto* combo = page_->findChild<QComboBox*>(QStringLiteral("frameCombo"));
    QVERIFY(combo != nullptr);
    QVERIFY(chooseByKeys(combo, QStringLiteral("handeye")));
    auto* file = page_->findChild<QLineEdit*>(QStringLiteral("handEyeEdit"));
    auto* poseEdit = page_->findChild<QLineEdit*>(QStringLiteral("poseEdit"));
    QVERIFY(file && poseEdit && file->isVisible() && poseEdit->isVisible());
    QTest::mouseClick(file, Qt::LeftButton);
    QTest::keyClicks(file, handEye);
    // Without the pose the calibration is not used, and the label says why.
    QVERIFY2(page_->planFrameText().contains("shooting pose"), qPrintable(page_->planFrameText()));
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("camera"));
    QTest::mouseClick(poseEdit, Qt::LeftButton);
    QTest::keyClicks(poseEdit, pose);
    QVERIFY(chooseByKeys(page_->findChild<QComboBox*>(QStringLiteral("conventionCombo")), QStringLiteral("rpy"),
                         /*byText=*/true));
    // The shown plan is placed at once; planning again keeps the frame.
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("base"));
    QSignalSpy done(page_, &wb::PlanningPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("planButton")), Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    QCOMPARE(QString::fromStdString(page_->plan()->frame_name), QStringLiteral("base"));
    const QString text = page_->planFrameText();
    QVERIFY2(text.contains("\"base\"") && text.contains("handeye.json") && !text.contains("wrong place"),
             qPrintable(text));
    QTest::qWait(200);
    const QImage shot = page_->renderToImage();
    wb::test::saveScreenshot(shot, "planning_page_robot_frame.png");
    shot.save(QStringLiteral("/tmp/wt-frame-planning.png"));

    // Export KRL through the dialog: no confirmation, no camera warning.
    auto* dialog = openExportDialog();
    QVERIFY(dialog != nullptr);
    QVERIFY(chooseByKeys(dialog->findChild<QComboBox*>(QStringLiteral("formatCombo")), QStringLiteral("krl")));
    QVERIFY(!dialog->warnings().contains(QString::fromStdString(wb::cameraFrameWarning())));
    QTemporaryDir gui, cli;
    const QString guiSrc = gui.filePath(QStringLiteral("WELDBENCH.src"));
    bool asked = false, saved = false;
    auto noQuestion = onModal<QMessageBox>([&](QMessageBox* box) {
      asked = true;
      box->reject();
    });
    const auto fileDialogWatch = onModal<QFileDialog>([&](QFileDialog* d) { saved = typeFileName(d, guiSrc); });
    QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("saveProgramButton")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(saved, 60000);
    QTRY_VERIFY(QFile::exists(guiSrc));
    noQuestion.reset();
    QVERIFY2(!asked, "a confirmation for a plan in the robot base");
    dialog->close();

    // The real command line on the same scan: mesh --hand-eye --pose --convention, then export.
    const QString planPath = cli.filePath(QStringLiteral("P.json"));
    QVERIFY(runCli({"mesh", scanPath_, "--hand-eye", handEye, "--pose", pose, "--convention", "rpy", "--plan", planPath,
                    "--json", cli.filePath("mesh.json")}));
    const QString cliSrc = cli.filePath(QStringLiteral("WELDBENCH.src"));
    QVERIFY(runCli({"export", planPath, "--format", "krl", "-o", cliSrc}));

    // Every pose (approach, weld poses, retreat) and the base equal the command line's, to the printed 0.001.
    const auto mine = krlFrames(gui.filePath(QStringLiteral("WELDBENCH.dat")));
    const auto theirs = krlFrames(cli.filePath(QStringLiteral("WELDBENCH.dat")));
    QVERIFY(mine.size() > 10);
    QCOMPARE(mine.size(), theirs.size());
    for (const auto& [name, v] : mine) {
      QVERIFY2(theirs.count(name), qPrintable(QString::fromStdString(name)));
      for (std::size_t i = 0; i < 6; ++i)
        QVERIFY2(std::abs(v[i] - theirs.at(name)[i]) <= 0.001 + 1e-9, qPrintable(QString("%1[%2]: %3 vs %4")
                                                                                     .arg(QString::fromStdString(name))
                                                                                     .arg(i)
                                                                                     .arg(v[i])
                                                                                     .arg(theirs.at(name)[i])));
    }
    for (const char* header : {"WARNING", "camera frame"}) QVERIFY(readLines(guiSrc).filter(header).isEmpty());
    // And independently: weld k's first pose is base_T_gripper · gripper_T_camera · (its path's first point in the
    // scan).
    const wb::MeshResult* mesh = page_->meshResult();
    QVERIFY(mesh != nullptr);
    for (std::size_t k = 0; k < mesh->crossings.size(); ++k) {
      const Eigen::Vector3d want = base_T_gripper * gripper_T_camera * mesh->crossings[k].path.front();
      const auto& got = mine.at("XW" + std::to_string(k + 1) + "P1");
      QVERIFY2((Eigen::Vector3d(got[0], got[1], got[2]) - want).norm() <= 0.0005 * std::sqrt(3.0) + 1e-9,
               qPrintable(QString("weld %1").arg(k + 1)));
    }
    const auto& base = mine.at("WB_BASE");
    for (double b : base) QVERIFY(std::abs(b) < 1e-9);  // $BASE: the robot base itself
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
  wb::ExportDialog* openExportDialog() {
    auto* button = page_->findChild<QPushButton*>(QStringLiteral("exportProgramButton"));
    if (!button || !button->isEnabled()) return nullptr;
    QTest::mouseClick(button, Qt::LeftButton);
    auto* dialog = page_->findChild<wb::ExportDialog*>();
    return dialog && dialog->isVisible() ? dialog : nullptr;
  }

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
