// The UCS page under Xvfb, driven through its controls: a simulated scene of
// four cone blocks (known apexes) and taught points made from a chosen
// base_T_ucs and the simulator's camera pose; the scan path and the taught
// file are typed in, the taught preview shows the rows, the fourth block is
// a checkpoint, the calibration runs on the worker thread, the cone table
// matches the simulator's apexes, the residual table is small, the apex
// markers are drawn, the result is saved through the Save button's dialog
// and read back; a scan with a block missing shows the library's refusal and
// no numbers; nearly collinear blocks show the warning.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <fstream>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/ucs/ucs_page.h"
#include "calibration/ucs/ucs_calibration.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/view/cloud_view.h"

namespace {

using wb::kPi;

Eigen::Vector3d vec(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}
Eigen::Isometry3d pose(const nlohmann::json& j) {
  Eigen::Isometry3d t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = j[r][c].get<double>();
  return t;
}

// Blocks of 16 mm radius, 12 mm deep 45 degree cones, 0.25 mm spacing, seen
// from a randomly rolled camera (the scan is in the camera frame).
nlohmann::json sceneParams(const std::string& positions, int count) {
  return {{"seed", 21},           {"noise_mm", 0.05},      {"spacing_mm", 0.25},
          {"half_angle_deg", 45}, {"block_radius_mm", 16}, {"block_height_mm", 25},
          {"cone_depth_mm", 12},  {"count", count},        {"positions", positions},
          {"random_pose", true}};
}

// A user frame on the robot's table, chosen by hand.
Eigen::Isometry3d chosenBaseTUcs() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(35 * kPi / 180, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(1.5 * kPi / 180, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(820, -240, 415);
  return t;
}

// The robot's three-point user frame of PA, PB, PC (DESIGN §3), written out
// here: origin PA, X towards PB, Z = (PB - PA) x (PC - PA), Y = Z x X.
Eigen::Isometry3d vendorFrame(const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, const Eigen::Vector3d& pc) {
  const Eigen::Vector3d x = (pb - pa).normalized(), z = (pb - pa).cross(pc - pa).normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = pa;
  return t;
}

// Removes every point within a block's radius + 2 mm of its axis (the block taken away).
std::shared_ptr<wb::Cloud> withoutBlock(const wb::SimulatedScan& s, int block) {
  auto cloud = std::make_shared<wb::Cloud>(*s.cloud);
  cloud->points.reset(new pcl::PointCloud<pcl::PointXYZ>);
  const auto& c = s.truth["cones"][std::size_t(block)];
  const Eigen::Vector3d a = vec(c["apex"]), u = vec(c["axis"]);
  const double r = c["radius_mm"].get<double>() + 2;
  for (const auto& p : *s.cloud->points) {
    const Eigen::Vector3d w = p.getVector3fMap().cast<double>() - a;
    if ((w - w.dot(u) * u).norm() > r) cloud->points->push_back(p);
  }
  return cloud;
}

int countNear(const QImage& image, const QRect& area, const QColor& colour, int tolerance) {
  int n = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) <= tolerance && std::abs(c.green() - colour.green()) <= tolerance &&
          std::abs(c.blue() - colour.blue()) <= tolerance)
        ++n;
    }
  return n;
}

double cell(QTableWidget* table, int row, int column) {
  bool ok = false;
  const double v = table->item(row, column)->text().toDouble(&ok);
  if (!ok) qWarning("cell (%d, %d) is not a number: %s", row, column, qPrintable(table->item(row, column)->text()));
  return ok ? v : 1e300;
}

}  // namespace

class UcsPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    sim_ = wb::simulate("cones", sceneParams("-40,-25;45,-20;5,35;-45,32", 4));
    for (const auto& c : sim_.truth["cones"]) apex_.push_back(vec(c["apex"]));
    QCOMPARE(apex_.size(), std::size_t(4));
    wb::writePcd(*sim_.cloud, dir_.filePath("blocks.pcd").toStdString());
    // The taught points: the technician's PA, PB, PC are the simulator's
    // blocks 2, 0, 1 (the page must match them by their triangle), then the
    // fourth block, touched exactly (the residuals are the apexes' errors).
    baseTCamera_ = chosenBaseTUcs() * pose(sim_.truth["camera_T_ucs"]).inverse();
    std::ofstream csv(dir_.filePath("taught.csv").toStdString());
    csv << "name,x,y,z\n";
    const char* names[] = {"PA", "PB", "PC", "P4"};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d t = baseTCamera_ * apex_[std::size_t(order_[k])];
      taught_.push_back(t);
      csv << names[k] << QString::asprintf(",%.6f,%.6f,%.6f\n", t.x(), t.y(), t.z()).toStdString();
    }
    csv.close();
    baseTUcs_ = vendorFrame(taught_[0], taught_[1], taught_[2]);
    page_ = std::make_unique<wb::UcsPage>();
    page_->resize(1500, 950);
    page_->show();
    QVERIFY(QTest::qWaitForWindowExposed(page_.get()));
  }
  void cleanupTestCase() { page_.reset(); }

  void loadsTheInputsThroughTheControls() {
    auto* scanEdit = page_->findChild<QLineEdit*>("scanEdit");
    QVERIFY(scanEdit);
    QSignalSpy loaded(page_.get(), &wb::UcsPage::scanLoaded);
    // A file that is not there: its name and the problem, in the page.
    QTest::keyClicks(scanEdit, dir_.filePath("nothere.pcd"));
    QTest::keyClick(scanEdit, Qt::Key_Return);
    QVERIFY(loaded.wait(30000));
    QCOMPARE(loaded.takeFirst().at(0).toBool(), false);
    auto* error = page_->findChild<QLabel*>("errorLabel");
    QVERIFY2(error->isVisible() && error->text().contains("nothere.pcd"), qPrintable(error->text()));
    QVERIFY(page_->scan() == nullptr);
    scanEdit->clear();
    QTest::keyClicks(scanEdit, dir_.filePath("blocks.pcd"));
    QTest::keyClick(scanEdit, Qt::Key_Return);
    QVERIFY(loaded.wait(30000));
    QCOMPARE(loaded.takeFirst().at(0).toBool(), true);
    QCOMPARE(page_->view()->pointCount(), sim_.cloud->size());
    const QString info = page_->findChild<QLabel*>("scanInfo")->text();
    QVERIFY2(info.contains(QString::number(sim_.cloud->size()) + " points"), qPrintable(info));

    // A bad taught file names itself and the problem.
    std::ofstream(dir_.filePath("bad.csv").toStdString()) << "x,y\n1,2\n";
    auto* taughtEdit = page_->findChild<QLineEdit*>("taughtEdit");
    QTest::keyClicks(taughtEdit, dir_.filePath("bad.csv"));
    QTest::keyClick(taughtEdit, Qt::Key_Return);
    QVERIFY2(page_->taughtPreview().contains("bad.csv"), qPrintable(page_->taughtPreview()));

    taughtEdit->clear();
    QTest::keyClicks(taughtEdit, dir_.filePath("taught.csv"));
    QTest::keyClick(taughtEdit, Qt::Key_Return);
    const QString preview = page_->taughtPreview();
    QVERIFY2(preview.contains("4 point(s) read from taught.csv"), qPrintable(preview));
    // Rows as written: PA first, with its coordinates to 0.01 mm.
    const QString pa = QString("PA (%1, %2, %3) mm, line 2")
                           .arg(taught_[0].x(), 0, 'f', 2)
                           .arg(taught_[0].y(), 0, 'f', 2)
                           .arg(taught_[0].z(), 0, 'f', 2);
    QVERIFY2(preview.contains(pa), qPrintable(preview + "\nwanted " + pa));
    QVERIFY2(preview.contains("P4 ("), qPrintable(preview));

    auto* blocks = page_->findChild<QSpinBox*>("blocksSpin");
    blocks->setFocus();
    blocks->selectAll();
    QTest::keyClicks(blocks, "4");
    QCOMPARE(blocks->value(), 4);
    auto* checkpoints = page_->findChild<QCheckBox*>("checkpointsCheck");
    QTest::mouseClick(checkpoints, Qt::LeftButton, {}, QPoint(8, checkpoints->height() / 2));
    QVERIFY(checkpoints->isChecked());
  }

  void cancelStopsTheRun() {
    QSignalSpy done(page_.get(), &wb::UcsPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>("runButton"), Qt::LeftButton);
    auto* cancel = page_->findChild<QPushButton*>("cancelButton");
    QVERIFY(cancel->isEnabled());
    QTest::mouseClick(cancel, Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(page_->lastError().contains("Cancelled"), qPrintable(page_->lastError()));
    QVERIFY(page_->findChild<QPushButton*>("runButton")->isEnabled());
  }

  void calibratesAndShowsTheTables() {
    QSignalSpy done(page_.get(), &wb::UcsPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(page_->isRunning());
    QVERIFY(done.wait(120000));
    QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(page_->lastError()));
    QCOMPARE(page_->findChild<QProgressBar*>("progress")->value(), 1000);

    // The cone table: the taught names, in taught order, on the simulator's apexes.
    auto* cones = page_->findChild<QTableWidget*>("coneTable");
    QCOMPARE(cones->rowCount(), 4);
    const char* names[] = {"PA", "PB", "PC", "P4"};
    for (int k = 0; k < 4; ++k) {
      QCOMPARE(cones->item(k, 0)->text(), QString(names[k]));
      const Eigen::Vector3d shown(cell(cones, k, 1), cell(cones, k, 2), cell(cones, k, 3));
      const double error = (shown - apex_[std::size_t(order_[k])]).norm();
      QVERIFY2(error < 0.1, qPrintable(QString("%1: apex %2 mm from the truth").arg(names[k]).arg(error)));
      QVERIFY(std::abs(cell(cones, k, 5) - 45.0) < 0.5);  // the simulated half-angle
      QVERIFY(cell(cones, k, 6) < 0.1);                   // RMS near the 0.05 mm noise
    }

    // The residual table: PA, PB, PC fitted, P4 a checkpoint, all small, then the summary row.
    auto* residuals = page_->findChild<QTableWidget*>("residualTable");
    QCOMPARE(residuals->rowCount(), 5);
    for (int k = 0; k < 4; ++k) {
      QCOMPARE(residuals->item(k, 0)->text(), QString(names[k]));
      QCOMPARE(residuals->item(k, 1)->text(), k < 3 ? QString("fit") : QString("checkpoint"));
      for (int c = 8; c <= 10; ++c) QVERIFY2(std::abs(cell(residuals, k, c)) < 0.1, qPrintable(names[k]));
      QVERIFY2(cell(residuals, k, 11) < 0.15, qPrintable(names[k]));
      // The robot's coordinates in the user frame: the taught point in the frame of the taught PA, PB, PC.
      const Eigen::Vector3d robotUcs = baseTUcs_.inverse() * taught_[std::size_t(k)];
      for (int a = 0; a < 3; ++a) QVERIFY(std::abs(cell(residuals, k, 5 + a) - robotUcs(a)) < 0.01);
    }
    QCOMPARE(residuals->item(4, 0)->text(), QString("Checkpoints"));
    QVERIFY(cell(residuals, 4, 11) < 0.15);

    // base_T_camera against the truth, and the transforms shown.
    const auto* r = page_->result();
    QVERIFY(r && r->has_robot);
    QVERIFY((r->base_T_camera.translation() - baseTCamera_.translation()).norm() < 0.5);
    const QString transforms = page_->findChild<QPlainTextEdit*>("transformsText")->toPlainText();
    for (const char* name : {"camera_T_ucs", "base_T_ucs", "base_T_camera"})
      QVERIFY2(transforms.contains(name), qPrintable(transforms));
    QVERIFY2(page_->warningsText().isEmpty(), qPrintable(page_->warningsText()));

    // The drawing: cones and frame overlays, apex markers in their colour.
    QVERIFY(page_->view()->overlayNames().contains(wb::UcsPage::kConesOverlay));
    QVERIFY(page_->view()->overlayNames().contains(wb::UcsPage::kFrameOverlay));
    QTest::qWait(200);
    const QImage shot = page_->renderToImage();
    wb::test::saveScreenshot(shot, "ucs_page.png");
    auto* view = page_->view();
    const QRect area(view->mapTo(page_.get(), QPoint(0, 0)), view->size());
    const int magenta = countNear(shot, area, wb::UcsPage::kApexColour, 70);
    QVERIFY2(magenta > 40, qPrintable(QString("apex marker pixels %1").arg(magenta)));
    view->setOverlayVisible(wb::UcsPage::kConesOverlay, false);
    const QImage without = page_->renderToImage();
    view->setOverlayVisible(wb::UcsPage::kConesOverlay, true);
    const int left = countNear(without, area, wb::UcsPage::kApexColour, 70);
    QVERIFY2(left * 10 < magenta, qPrintable(QString("magenta without the markers %1").arg(left)));
  }

  void savesThroughTheDialogAndReadsBack() {
    const QString path = dir_.filePath("ucs.json");
    // The Save button opens a file dialog: fill it in as a user would.
    bool filled = false;
    QString startFolder, startName;
    QTimer::singleShot(300, [&] {
      auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
      if (!dialog) return;
      // Qt's own dialog under Xvfb: type the name into its file name box and press Enter.
      auto* name = dialog->findChild<QLineEdit*>("fileNameEdit");
      if (!name) return;
      // Where it started (issue 21, item 7): beside the scan, its name proposed.
      startFolder = dialog->directory().absolutePath();
      startName = name->text();
      name->clear();
      QTest::keyClicks(name, path);
      QTest::keyClick(name, Qt::Key_Return);
      filled = true;
    });
    QTest::mouseClick(page_->findChild<QPushButton*>("saveButton"), Qt::LeftButton);
    QTRY_VERIFY(filled);
    QCOMPARE(startFolder, QDir(dir_.path()).absolutePath());
    QCOMPARE(startName, QStringLiteral("blocks_ucs.json"));
    QVERIFY(QFile::exists(path));
    std::ifstream in(path.toStdString());
    const nlohmann::json j = nlohmann::json::parse(in);
    const wb::ucs::SavedUcs saved = wb::ucs::parseUcsResult(j, "ucs.json");
    QVERIFY(saved.has_robot);
    QVERIFY((saved.base_T_camera.matrix() - page_->result()->base_T_camera.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY((saved.base_T_ucs.matrix() - baseTUcs_.matrix()).cwiseAbs().maxCoeff() < 1e-6);
    QCOMPARE(j["cones"].size(), std::size_t(4));
    QCOMPARE(j["cones"][0]["label"].get<std::string>(), std::string("PA"));
    QVERIFY((vec(j["cones"][1]["apex"]) - apex_[std::size_t(order_[1])]).norm() < 0.1);
    QCOMPARE(j["residuals_mm"].size(), std::size_t(4));
    QVERIFY(j.contains("checkpoints"));
    QCOMPARE(j["file"].get<std::string>(), dir_.filePath("blocks.pcd").toStdString());
    QCOMPARE(j["robot"].get<std::string>(), dir_.filePath("taught.csv").toStdString());
    // No temporary file left beside it.
    QCOMPARE(QDir(dir_.path()).entryList({"ucs.json*"}, QDir::Files).size(), 1);
  }

  void fixedHalfAngleAndThePapersZRule() {
    auto* fix = page_->findChild<QCheckBox*>("fixAngleCheck");
    QTest::mouseClick(fix, Qt::LeftButton, {}, QPoint(8, fix->height() / 2));
    auto* angle = page_->findChild<QDoubleSpinBox*>("angleSpin");
    QVERIFY(angle->isEnabled());
    angle->setFocus();
    angle->selectAll();
    QTest::keyClicks(angle, "45");
    QCOMPARE(angle->value(), 45.0);
    auto* zRule = page_->findChild<QComboBox*>("zRuleBox");
    auto* help = page_->findChild<QLabel*>("zRuleHelp");
    QVERIFY2(help->text().contains("(PB−PA) × (PC−PA)"), qPrintable(help->text()));
    zRule->setFocus();
    QTest::keyClick(zRule, Qt::Key_Down);
    QCOMPARE(zRule->currentData().toString(), QString("paper"));
    QVERIFY2(help->text().contains("(PC−PA) × (PB−PA)"), qPrintable(help->text()));

    QSignalSpy done(page_.get(), &wb::UcsPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(page_->lastError()));
    auto* cones = page_->findChild<QTableWidget*>("coneTable");
    QCOMPARE(cones->rowCount(), 4);
    for (int k = 0; k < 4; ++k) {
      QCOMPARE(cones->item(k, 5)->text(), QString("45.000"));  // held at the machined value
      const Eigen::Vector3d shown(cell(cones, k, 1), cell(cones, k, 2), cell(cones, k, 3));
      QVERIFY((shown - apex_[std::size_t(order_[k])]).norm() < 0.1);
    }
    // The paper's Z: the user frame's Z runs into the table, and the page says so.
    QVERIFY2(page_->warningsText().contains("Z points away from the cone openings"), qPrintable(page_->warningsText()));
    const Eigen::Matrix3d vendor = baseTUcs_.linear(), paper = page_->result()->base_T_ucs.linear();
    QVERIFY((paper.col(0) - vendor.col(0)).norm() < 1e-6);  // the file holds 6 decimals
    QVERIFY((paper.col(2) + vendor.col(2)).norm() < 1e-6);

    QTest::mouseClick(fix, Qt::LeftButton, {}, QPoint(8, fix->height() / 2));
    QTest::keyClick(zRule, Qt::Key_Up);
    QCOMPARE(zRule->currentData().toString(), QString("vendor"));
  }

  void aMissingBlockIsRefusedWithoutNumbers() {
    auto cloud = withoutBlock(sim_, order_[3]);
    wb::writePcd(*cloud, dir_.filePath("block_missing.pcd").toStdString());
    auto* scanEdit = page_->findChild<QLineEdit*>("scanEdit");
    scanEdit->clear();
    QSignalSpy loaded(page_.get(), &wb::UcsPage::scanLoaded);
    QTest::keyClicks(scanEdit, dir_.filePath("block_missing.pcd"));
    QTest::keyClick(scanEdit, Qt::Key_Return);
    QVERIFY(loaded.wait(30000));
    QSignalSpy done(page_.get(), &wb::UcsPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    auto* error = page_->findChild<QLabel*>("errorLabel");
    QVERIFY(error->isVisible());
    QVERIFY2(error->text().contains("block_missing.pcd: found 3 cone blocks, expected 4"), qPrintable(error->text()));
    QCOMPARE(page_->findChild<QTableWidget*>("coneTable")->rowCount(), 0);
    QCOMPARE(page_->findChild<QTableWidget*>("residualTable")->rowCount(), 0);
    QVERIFY(page_->findChild<QPlainTextEdit*>("transformsText")->toPlainText().isEmpty());
    QVERIFY(page_->result() == nullptr);
    QVERIFY(!page_->findChild<QPushButton*>("saveButton")->isEnabled());
    QVERIFY(!page_->view()->overlayNames().contains(wb::UcsPage::kConesOverlay));
    QTest::qWait(100);
    wb::test::saveScreenshot(page_->renderToImage(), "ucs_page_block_missing.png");
  }

  void theToolsMenuOpensThePage() {
    wb::MainWindow window;
    window.setPersistSettings(false);
    window.setShowErrorDialogs(false);
    auto* action = window.findChild<QAction*>("ucsAction");
    QVERIFY(action);
    QVERIFY(window.findChild<QMenu*>("toolsMenu")->actions().contains(action));
    action->trigger();
    auto* page = window.findChild<wb::UcsPage*>();
    QVERIFY(page);
    QTRY_VERIFY(page->isVisible());
    page->close();
  }

  void nearlyCollinearBlocksAreFlagged() {
    // Three blocks whose triangle is 14 mm high over a 122 mm side: calibrated, with the warning.
    nlohmann::json params = sceneParams("-60,0;62,0;5,14", 3);
    params["fov_width_mm"] = 200;  // the whole row in view at any camera roll
    params["fov_height_mm"] = 200;
    const auto flat = wb::simulate("cones", params);
    wb::writePcd(*flat.cloud, dir_.filePath("flat.pcd").toStdString());
    auto* scanEdit = page_->findChild<QLineEdit*>("scanEdit");
    scanEdit->clear();
    QSignalSpy loaded(page_.get(), &wb::UcsPage::scanLoaded);
    QTest::keyClicks(scanEdit, dir_.filePath("flat.pcd"));
    QTest::keyClick(scanEdit, Qt::Key_Return);
    QVERIFY(loaded.wait(30000));
    auto* taughtEdit = page_->findChild<QLineEdit*>("taughtEdit");
    taughtEdit->clear();
    QTest::keyClick(taughtEdit, Qt::Key_Return);  // camera side only
    QVERIFY2(page_->taughtPreview().contains("no taught points"), qPrintable(page_->taughtPreview()));
    auto* blocks = page_->findChild<QSpinBox*>("blocksSpin");
    blocks->setFocus();
    blocks->selectAll();
    QTest::keyClicks(blocks, "3");
    QSignalSpy done(page_.get(), &wb::UcsPage::finished);
    QTest::mouseClick(page_->findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(120000));
    QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(page_->lastError()));
    const QString warnings = page_->warningsText();
    QVERIFY2(warnings.contains("the apexes PA, PB, PC are nearly in a line"), qPrintable(warnings));
    QVERIFY(page_->findChild<QLabel*>("warningsLabel")->isVisible());
    QCOMPARE(page_->findChild<QTableWidget*>("coneTable")->rowCount(), 3);
    QCOMPARE(page_->findChild<QTableWidget*>("residualTable")->rowCount(), 0);
    QTest::qWait(100);
    wb::test::saveScreenshot(page_->renderToImage(), "ucs_page_collinear.png");
  }

 private:
  QTemporaryDir dir_;
  wb::SimulatedScan sim_;
  std::vector<Eigen::Vector3d> apex_;  // truth, scan frame
  const int order_[4] = {2, 0, 1, 3};  // taught point k is the simulator's block order_[k]
  Eigen::Isometry3d baseTCamera_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d baseTUcs_ = Eigen::Isometry3d::Identity();  // the taught frame
  std::vector<Eigen::Vector3d> taught_;
  std::unique_ptr<wb::UcsPage> page_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  UcsPageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_ucs_page.moc"
