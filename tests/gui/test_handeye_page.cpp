// The hand-eye page under Xvfb: the convention preview decodes the first
// pose, a simulated eye-in-hand set with one corrupted pose calibrates on the
// worker thread, the residual table flags that pose, the result matches the
// simulator's truth, bad input shows its message, and a screenshot is saved.
#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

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
    QVERIFY(page_->result() != nullptr);  // the previous result stays
  }

 private:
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
