// The hand-eye page under Xvfb: the convention preview decodes the first
// pose, a simulated eye-in-hand set with one corrupted pose calibrates on the
// worker thread, the residual table flags that pose, the result matches the
// simulator's truth, bad input shows its message, and a screenshot is saved.
// Issue 21 item 9, driven with the mouse and keys: the warnings name the
// page's controls (no CLI flags), a changed input clears the result and
// disables Save, the 3-D caption fits a narrow view, grid and intrinsics are
// off unless the observations are images, and the result is shown as
// X, Y, Z and angles per robot vendor, checked against a transform made by hand.
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <functional>

#include "app/gui/gui_setup.h"
#include "app/gui/tools/handeye/handeye_page.h"
#include "tests/gui/gui_test_support.h"
#include "tests/unit/calibration/handeye_sim.h"

namespace {

// Quaternion pose CSV written by the test itself.
void writeQuatCsv(const QString& path, const wb::calib::PoseList& poses) {
  std::ofstream out(path.toStdString());
  out << "x,y,z,qw,qx,qy,qz\n";
  char buf[256];
  for (const auto& p : poses) {
    const Eigen::Quaterniond q(p.linear());
    std::snprintf(buf, sizeof buf, "%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f\n", p.translation().x(), p.translation().y(),
                  p.translation().z(), q.w(), q.x(), q.y(), q.z());
    out << buf;
  }
}

template <class W>
W* child(QObject* parent, const char* name) {
  W* w = parent->findChild<W*>(QString::fromLatin1(name));
  if (!w) qWarning("no child %s", name);
  return w;
}

// A button found by its (English) text, so that the test does not depend on object names.
QPushButton* buttonWithText(QWidget* parent, const QString& text) {
  for (auto* b : parent->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

// Picks `index` of a combo box with the keyboard: focus it, Home, then Down.
void pickWithKeys(QComboBox* box, int index) {
  box->setFocus(Qt::OtherFocusReason);
  QTest::keyClick(box, Qt::Key_Home);
  for (int i = 0; i < index; ++i) QTest::keyClick(box, Qt::Key_Down);
}

double cellValue(QTableWidget* table, int row, int column) {
  auto* item = table->item(row, column);
  if (!item) return std::nan("");
  bool ok = false;
  const double v = item->text().toDouble(&ok);
  return ok ? v : std::nan("");
}

}  // namespace

class HandEyePageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    std::mt19937 rng(41);
    sim_ = wb::calib::sim::industrial(rng, wb::calib::HandEyeSetup::kEyeInHand, 16, wb::calib::PoseNoise{});
    sim_.data.camera_T_target[4] =
        sim_.data.camera_T_target[4] * wb::calib::makePose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 9, 0));
    writeQuatCsv(dir_.filePath("robot.csv"), sim_.data.base_T_gripper);
    writeQuatCsv(dir_.filePath("target.csv"), sim_.data.camera_T_target);
    page_ = std::make_unique<wb::HandEyePage>();
    page_->resize(1400, 900);
    page_->show();
    QVERIFY(QTest::qWaitForWindowExposed(page_.get()));
  }
  void cleanupTestCase() { page_.reset(); }

  void previewDecodesTheFirstPose() {
    page_->setRobotFile(dir_.filePath("robot.csv"));
    const QString text = page_->posePreview();
    QVERIFY2(text.contains("16 poses read as quat"), qPrintable(text));
    const Eigen::Vector3d t = sim_.data.base_T_gripper[0].translation();
    QVERIFY2(text.contains(QString::number(t.x(), 'f', 2)), qPrintable(text));
    // The flange of the simulated cell looks down: z axis near (0, 0, -1).
    QVERIFY2(text.contains("flange z axis"), qPrintable(text));
  }

  void calibratesAndFlagsTheBadPose() {
    page_->setSetup(wb::calib::HandEyeSetup::kEyeInHand);
    page_->setTargetFile(dir_.filePath("target.csv"));
    QSignalSpy done(page_.get(), &wb::HandEyePage::finished);
    page_->run();
    QVERIFY(page_->isRunning());
    QVERIFY(done.wait(60000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    const auto* r = page_->result();
    QVERIFY(r != nullptr);
    QVERIFY(wb::calib::sim::rotationErrorDeg(r->hand_eye, sim_.truth.hand_eye) < 0.1);
    QVERIFY(wb::calib::sim::translationErrorMm(r->hand_eye, sim_.truth.hand_eye) < 1.0);
    auto* table = page_->findChild<QTableWidget*>("residualTable");
    QVERIFY(table != nullptr);
    QCOMPARE(table->rowCount(), 16);
    for (int row = 0; row < 16; ++row) {
      const bool outlier = table->item(row, 4)->text() == "yes";
      QCOMPARE(outlier, row == 4);
      QCOMPARE(table->item(row, 0)->text(), QString::number(row + 1));
      if (outlier) QVERIFY(table->item(row, 2)->background().color().red() > 200);
    }
    const QString summary = page_->findChild<QLabel*>("summaryLabel")->text();
    QVERIFY2(summary.contains("gripper_T_camera") && summary.contains("1 outliers"), qPrintable(summary));
    QTest::qWait(200);
    const QImage shot = page_->renderToImage();
    const QString path = wb::test::saveScreenshot(shot, "handeye_page.png");
    QVERIFY(QFile::exists(path));
    // The 3D view shows the frames: coloured axes over the grey background.
    auto* view = page_->findChild<QWidget*>("framesView");
    const QRect area(view->mapTo(page_.get(), QPoint(0, 0)), view->size());
    const auto px = wb::test::countPixels(shot, area);
    QVERIFY2(px.coloured > 500, qPrintable(QString("coloured %1").arg(px.coloured)));
    // Save and export.
    page_->saveJson(dir_.filePath("he.json"));
    QVERIFY(QFile::exists(dir_.filePath("he.json")));
    QCOMPARE(page_->exportFrames(dir_.filePath("cell")).size(), 5);
  }

  void badInputShowsTheMessage() {
    std::ofstream(dir_.filePath("bad.csv").toStdString()) << "x,y,z,qx,qy,qz\n1,2,3,0,0,0\n";
    page_->setRobotFile(dir_.filePath("bad.csv"));
    QVERIFY2(page_->posePreview().contains("names no pose columns"), qPrintable(page_->posePreview()));
    QSignalSpy done(page_.get(), &wb::HandEyePage::finished);
    page_->run();
    QVERIFY(done.wait(30000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(page_->lastError().contains("bad.csv: the header"), qPrintable(page_->lastError()));
    // The robot file changed: the old result is gone, the failed run left none.
    QVERIFY(page_->result() == nullptr);
  }

  // Item 9.1: the wrong setup gives warnings; they name the page's own
  // controls, not the CLI's flags.
  void warningsNameThePageControls() {
    page_->setRobotFile(dir_.filePath("robot.csv"));
    page_->setTargetFile(dir_.filePath("target.csv"));
    auto* setup = child<QComboBox>(page_.get(), "setupBox");
    QVERIFY(setup);
    pickWithKeys(setup, 1);  // eye-to-hand, for data taken eye-in-hand
    QCOMPARE(setup->currentIndex(), 1);
    QVERIFY(calibrate());
    const QString warnings = child<QLabel>(page_.get(), "warningsLabel")->text();
    QVERIFY2(!warnings.isEmpty(), "the wrong setup should warn");
    QVERIFY2(!warnings.contains("--"), qPrintable(warnings));
    QVERIFY2(warnings.contains("setup"), qPrintable(warnings));
    pickWithKeys(setup, 0);
    // A robot file with a,b,c columns and no convention: the message asks for the page's box.
    std::ofstream(dir_.filePath("abc.csv").toStdString()) << "x,y,z,a,b,c\n1,2,3,0,0,0\n";
    auto* robot = child<QLineEdit>(page_.get(), "robotEdit");
    robot->setFocus(Qt::OtherFocusReason);
    robot->selectAll();
    QTest::keyClicks(robot, dir_.filePath("abc.csv"));
    QTest::keyClick(robot, Qt::Key_Return);
    const QString preview = page_->posePreview();
    QVERIFY2(preview.contains("need a rotation convention") && !preview.contains("--"), qPrintable(preview));
    page_->setRobotFile(dir_.filePath("robot.csv"));
  }

  // Item 9.2: after any input changes, the result is cleared and Save and
  // Export are off until the next run.
  void changedInputClearsTheResult() {
    auto* save = buttonWithText(page_.get(), QStringLiteral("Save JSON…"));
    auto* exportButton = buttonWithText(page_.get(), QStringLiteral("Export frames…"));
    auto* summary = child<QLabel>(page_.get(), "summaryLabel");
    auto* table = child<QTableWidget>(page_.get(), "residualTable");
    QVERIFY(save && exportButton && summary && table);
    page_->setRobotFile(dir_.filePath("robot.csv"));
    page_->setTargetFile(dir_.filePath("target.csv"));
    struct Change {
      const char* what;
      std::function<void()> act;
    };
    const std::vector<Change> changes = {
        {"setup", [&] { pickWithKeys(child<QComboBox>(page_.get(), "setupBox"), 1); }},
        {"convention", [&] { pickWithKeys(child<QComboBox>(page_.get(), "conventionBox"), 1); }},
        {"observation kind", [&] { pickWithKeys(child<QComboBox>(page_.get(), "targetKindBox"), 2); }},
        {"robot file",
         [&] {
           auto* e = child<QLineEdit>(page_.get(), "robotEdit");
           e->setFocus(Qt::OtherFocusReason);
           QTest::keyClick(e, Qt::Key_End);
           QTest::keyClick(e, Qt::Key_Backspace);
         }},
        {"observation file",
         [&] {
           auto* e = child<QLineEdit>(page_.get(), "targetEdit");
           e->setFocus(Qt::OtherFocusReason);
           QTest::keyClick(e, Qt::Key_End);
           QTest::keyClicks(e, QStringLiteral("x"));
         }},
        // Grid and intrinsics are off for pose CSVs (item 9.4); the page's setters still change them.
        {"grid", [&] { page_->setGrid(QStringLiteral("modified:10x10:25.0")); }},
        {"intrinsics", [&] { page_->setIntrinsics(QStringLiteral("550,550,320,240")); }},
        {"skip undetected", [&] { child<QCheckBox>(page_.get(), "skipUndetectedBox")->toggle(); }},
    };
    for (const auto& change : changes) {
      // Restore the good inputs and calibrate.
      page_->setSetup(wb::calib::HandEyeSetup::kEyeInHand);
      page_->setConvention("auto");
      page_->setRobotFile(dir_.filePath("robot.csv"));
      page_->setTargetFile(dir_.filePath("target.csv"));
      QVERIFY2(calibrate(), change.what);
      QVERIFY2(save->isEnabled() && exportButton->isEnabled(), change.what);
      QVERIFY2(table->rowCount() == 16, change.what);
      change.act();
      QVERIFY2(page_->result() == nullptr, change.what);
      QVERIFY2(!save->isEnabled(), change.what);
      QVERIFY2(!exportButton->isEnabled(), change.what);
      QVERIFY2(table->rowCount() == 0, change.what);
      QVERIFY2(!summary->text().contains("gripper_T_camera"), qPrintable(summary->text()));
    }
    page_->setTargetFile(dir_.filePath("target.csv"));
    page_->setGrid(QStringLiteral("modified:10x10:25.4"));
    page_->setIntrinsics(QString());
    page_->setSkipUndetected(false);
  }

  // Item 9.4: grid and intrinsics apply to images only.
  void gridAndIntrinsicsOnlyForImages() {
    auto* kind = child<QComboBox>(page_.get(), "targetKindBox");
    auto* grid = child<QLineEdit>(page_.get(), "gridEdit");
    auto* intrinsics = child<QLineEdit>(page_.get(), "intrinsicsEdit");
    QVERIFY(kind && grid && intrinsics);
    for (int k : {1, 0, 2, 1, 0}) {
      pickWithKeys(kind, k);
      QCOMPARE(kind->currentIndex(), k);
      const bool images = k == 1;
      QCOMPARE(grid->isEnabled(), images);
      QCOMPARE(intrinsics->isEnabled(), images);
    }
    // Typing into the disabled grid field does nothing.
    const QString before = grid->text();
    QTest::mouseClick(grid, Qt::LeftButton);
    QTest::keyClicks(grid, QStringLiteral("junk"));
    QCOMPARE(grid->text(), before);
  }

  // Item 9.3: the caption of the 3-D view is shown whole, also in a narrow window.
  void captionFitsANarrowView() {
    page_->setTargetFile(dir_.filePath("target.csv"));
    QVERIFY(calibrate());
    page_->resize(1000, 760);
    QTest::qWait(200);
    auto* caption = child<QLabel>(page_.get(), "framesCaption");
    QVERIFY(caption);
    QVERIFY2(caption->text().contains("base (large)"), qPrintable(caption->text()));
    QVERIFY(caption->isVisible());
    // The whole text fits the label (wrapped if it must), and the label the page.
    const int needed = caption->heightForWidth(caption->width());
    QVERIFY2(needed <= caption->height(),
             qPrintable(QString("needs %1 px, has %2").arg(needed).arg(caption->height())));
    QVERIFY2(caption->fontMetrics().horizontalAdvance(caption->text()) > caption->width(),
             "the narrow view should make the caption wrap");
    const QRect inPage(caption->mapTo(page_.get(), QPoint(0, 0)), caption->size());
    QVERIFY(page_->rect().contains(inPage));
    wb::test::saveScreenshot(page_->renderToImage(), "handeye_page_narrow.png");
    page_->resize(1400, 900);
    QTest::qWait(100);
  }

  // Item 9.5: the result as the pendants take it. gripper_T_camera is made by
  // hand: R = Rz(30°)·Ry(20°)·Rx(10°), t = (10, 20, 30) mm, so KUKA's
  // A, B, C = 30, 20, 10, Fanuc's W, P, R = 10, 20, 30.
  void resultAsPendantValues() {
    const double kDeg = M_PI / 180;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const wb::calib::Pose X = wb::calib::makePose(R, Eigen::Vector3d(10, 20, 30));
    const wb::calib::Pose Z = sim_.truth.world;
    wb::calib::PoseList targets;
    for (const auto& A : sim_.data.base_T_gripper) targets.push_back(X.inverse() * A.inverse() * Z);
    writeQuatCsv(dir_.filePath("target_x.csv"), targets);
    page_->setSetup(wb::calib::HandEyeSetup::kEyeInHand);
    page_->setConvention("auto");
    page_->setRobotFile(dir_.filePath("robot.csv"));
    page_->setTargetFile(dir_.filePath("target_x.csv"));
    QVERIFY(calibrate());
    auto* vendor = child<QComboBox>(page_.get(), "pendantBox");
    auto* table = child<QTableWidget>(page_.get(), "pendantTable");
    QVERIFY(vendor && table);
    QCOMPARE(table->rowCount(), 2);  // the tool (gripper_T_camera) and the frame (base_T_target)
    QVERIFY2(table->item(0, 0)->text().contains("gripper_T_camera"), qPrintable(table->item(0, 0)->text()));
    QVERIFY2(table->item(1, 0)->text().contains("base_T_target"), qPrintable(table->item(1, 0)->text()));
    auto expectRow = [&](const std::vector<double>& want, const QStringList& heads, double tol) {
      for (int k = 0; k < int(want.size()); ++k) {
        const double got = cellValue(table, 0, k + 1);
        if (!(std::abs(got - want[k]) <= tol))
          return QString("%1 column %2: %3, want %4").arg(vendor->currentText()).arg(k + 1).arg(got).arg(want[k]);
        if (!table->horizontalHeaderItem(k + 1)->text().startsWith(heads[k]))
          return QString("header %1 '%2', want %3")
              .arg(k + 1)
              .arg(table->horizontalHeaderItem(k + 1)->text(), heads[k]);
      }
      return QString();
    };
    const int kuka = vendor->findText("KUKA", Qt::MatchStartsWith);
    const int fanuc = vendor->findText("Fanuc", Qt::MatchStartsWith);
    const int abb = vendor->findText("ABB", Qt::MatchStartsWith);
    const int ur = vendor->findText("UR", Qt::MatchStartsWith);
    QVERIFY(kuka >= 0 && fanuc >= 0 && abb >= 0 && ur >= 0);
    pickWithKeys(vendor, kuka);
    QString bad = expectRow({10, 20, 30, 30, 20, 10}, {"X", "Y", "Z", "A", "B", "C"}, 2e-3);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    pickWithKeys(vendor, fanuc);
    bad = expectRow({10, 20, 30, 10, 20, 30}, {"X", "Y", "Z", "W", "P", "R"}, 2e-3);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    // ABB: q = qz(30°)·qy(20°)·qx(10°), each q(a) = (cos a/2, sin a/2 · axis), multiplied out by hand.
    const double cz = std::cos(15 * kDeg), sz = std::sin(15 * kDeg), cy = std::cos(10 * kDeg), sy = std::sin(10 * kDeg),
                 cx = std::cos(5 * kDeg), sx = std::sin(5 * kDeg);
    const double qw = cz * cy * cx + sz * sy * sx, qx = cz * cy * sx - sz * sy * cx, qy = cz * sy * cx + sz * cy * sx,
                 qz = sz * cy * cx - cz * sy * sx;
    pickWithKeys(vendor, abb);
    bad = expectRow({10, 20, 30, qw, qx, qy, qz}, {"X", "Y", "Z", "q1", "q2", "q3", "q4"}, 2e-5);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    // UR: metres; rotation vector = angle · axis, the angle from the trace, the axis from R - R^T.
    const double angle = std::acos((R.trace() - 1) / 2);
    const Eigen::Vector3d axis =
        Eigen::Vector3d(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)) / (2 * std::sin(angle));
    pickWithKeys(vendor, ur);
    bad = expectRow({0.010, 0.020, 0.030, angle * axis.x(), angle * axis.y(), angle * axis.z()},
                    {"X", "Y", "Z", "RX", "RY", "RZ"}, 2e-5);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    // A number is copied with the mouse and Ctrl+C, as the pendant wants it; a whole row as one line.
    pickWithKeys(vendor, kuka);
    const QRect cell = table->visualItemRect(table->item(0, 4));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
    QTest::keyClick(table, Qt::Key_C, Qt::ControlModifier);
    QCOMPARE(QApplication::clipboard()->text().toDouble(), table->item(0, 4)->text().toDouble());
    QVERIFY(std::abs(QApplication::clipboard()->text().toDouble() - 30) < 2e-3);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier,
                      table->visualItemRect(table->item(0, 1)).center());
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::ShiftModifier,
                      table->visualItemRect(table->item(0, 6)).center());
    QTest::keyClick(table, Qt::Key_C, Qt::ControlModifier);
    const QStringList copied = QApplication::clipboard()->text().split(QLatin1Char('\t'));
    QCOMPARE(copied.size(), 6);
    QVERIFY2(std::abs(copied[0].toDouble() - 10) < 2e-3 && std::abs(copied[5].toDouble() - 10) < 2e-3,
             qPrintable(copied.join(" | ")));
    QTest::qWait(200);
    wb::test::saveScreenshot(page_->renderToImage(), "handeye_page_pendant.png");
    // A changed input empties the table too.
    pickWithKeys(child<QComboBox>(page_.get(), "setupBox"), 1);
    QCOMPARE(table->rowCount(), 0);
    page_->setSetup(wb::calib::HandEyeSetup::kEyeInHand);
  }

 private:
  bool calibrate() {
    QSignalSpy done(page_.get(), &wb::HandEyePage::finished);
    QTest::mouseClick(buttonWithText(page_.get(), QStringLiteral("Calibrate")), Qt::LeftButton);
    if (!done.wait(60000)) return false;
    return done.takeFirst().at(0).toBool();
  }

  QTemporaryDir dir_;
  wb::calib::sim::Simulated sim_;
  std::unique_ptr<wb::HandEyePage> page_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  HandEyePageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_handeye_page.moc"
