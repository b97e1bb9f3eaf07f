// The T-joint inspection page under Xvfb, against the scan simulator's truth:
// opened from the main window's Tools menu on a loaded scan whose legs vary
// along the weld, run on the worker thread, the slice scrubbed with the
// keyboard on the slider and the spin box, the displayed h and b checked
// against the truth at each slice's position; verdict badges for a weld that
// passes every ISO 5817 level and for one that fails B (asymmetry) but
// passes C; the chart's limit lines from a nominal throat typed in; HTML and
// PDF reports written; a scan of one plate shows the library's message and
// no numbers. Screenshots are saved to be looked at.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/gui_setup.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/inspection/inspection_page.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/view/cloud_view.h"

namespace {

constexpr int kTimeoutMs = 120000;

Eigen::Vector3d v3(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// The simulator's per-slice truth, interpolated at a point's position along its joint line.
struct Truth {
  Eigen::Vector3d p, d;
  std::vector<double> s, h, b;
  explicit Truth(const nlohmann::json& t) {
    p = v3(t["joint_line"]["point"]);
    d = v3(t["joint_line"]["direction"]).normalized();
    for (const auto& sl : t["slices"]) {
      s.push_back(sl["s_mm"].get<double>());
      h.push_back(sl["leg_height_mm"].get<double>());
      b.push_back(sl["leg_width_mm"].get<double>());
    }
  }
  double at(const std::vector<double>& v, const Eigen::Vector3d& q) const {
    const double x = std::clamp((q - p).dot(d), s.front(), s.back());
    std::size_t k = 1;
    while (k + 1 < s.size() && s[k] < x) ++k;
    const double f = (x - s[k - 1]) / (s[k] - s[k - 1]);
    return v[k - 1] + f * (v[k] - v[k - 1]);
  }
};

// "6.123 mm" -> 6.123; NaN when the label shows no number.
double shownMm(const QLabel* label) {
  bool ok = false;
  const double v = label->text().section(' ', 0, 0).toDouble(&ok);
  return ok ? v : std::nan("");
}

// A small T-joint scan with the simulator's truth; the scene stays small so that the test is quick.
wb::SimulatedScan simulateTJoint(int seed, const nlohmann::json& shape) {
  nlohmann::json o = {{"seed", seed},          {"spacing_mm", 0.3}, {"weld_length_mm", 80.0},  {"base_width_mm", 80.0},
                      {"rib_height_mm", 40.0}, {"noise_mm", 0.03},  {"outlier_fraction", 0.01}};
  o.update(shape);
  return wb::simulate("tjoint", o);
}

}  // namespace

class InspectionPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/false));

    // Legs varying along the weld: h 5 -> 6.5 mm, b 6 -> 5 mm, slight convexity.
    // Every ISO 5817 level passes, by hand from the truth: asymmetry |h - b| <= 1.5 mm
    // against B's 1.5 + 0.15 a (a >= 3.84 mm: 2.08 mm); convexity 0.2 mm against
    // 1 + 0.1 x face width (>= 7.8 mm: 1.78 mm); the toe angles of a circular face of
    // sagitta 0.2 over a 7.8-8.2 mm chord are about 122-124 deg, over B's 110 deg.
    varying_ = simulateTJoint(6101, {{"leg_height_mm", 5.0},
                                     {"leg_height_end_mm", 6.5},
                                     {"leg_width_mm", 6.0},
                                     {"leg_width_end_mm", 5.0},
                                     {"convexity_mm", 0.2}});
    varyingPath_ = dir_.filePath(QStringLiteral("varying_legs.pcd"));
    wb::writePcd(*varying_.cloud, varyingPath_.toStdString());
    // Unequal legs h 8, b 5.5 mm: asymmetry 2.5 mm, throat 8 x 5.5 / sqrt(8^2 + 5.5^2)
    // = 4.532 mm; ISO 5817 512 allows 1.5 + 0.15 x 4.532 = 2.18 mm at B (fail) and
    // 2 + 0.15 x 4.532 = 2.68 mm at C (pass), 2 + 0.2 x 4.532 = 2.91 mm at D (pass).
    unequal_ = simulateTJoint(6102, {{"leg_height_mm", 8.0}, {"leg_width_mm", 5.5}, {"convexity_mm", 0.2}});
    unequalPath_ = dir_.filePath(QStringLiteral("unequal_legs.pcd"));
    wb::writePcd(*unequal_.cloud, unequalPath_.toStdString());
    // One plate only: nothing to measure.
    auto plate = std::make_shared<wb::Cloud>();
    std::mt19937_64 rng(7);
    std::normal_distribution<float> noise(0.f, 0.02f);
    for (float x = 0; x < 100; x += 0.3f)
      for (float y = 0; y < 80; y += 0.3f) plate->points->push_back(pcl::PointXYZ(x, y, noise(rng)));
    onePlatePath_ = dir_.filePath(QStringLiteral("one_plate.pcd"));
    wb::writePcd(*plate, onePlatePath_.toStdString());
  }

  void opensFromTheToolsMenuAndScrubsAlongTheWeld() {
    wb::MainWindow window;
    window.setPersistSettings(false);
    window.setShowErrorDialogs(false);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy shown(&window, &wb::MainWindow::cloudShown);
    window.openFile(varyingPath_);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);

    auto* action = window.findChild<QAction*>(QStringLiteral("inspectionAction"));
    QVERIFY(action != nullptr);
    QVERIFY(!action->text().isEmpty());
    action->trigger();
    auto* page = window.findChild<wb::InspectionPage*>();
    QVERIFY(page != nullptr);
    page->resize(1500, 950);
    QVERIFY(QTest::qWaitForWindowExposed(page));
    QVERIFY(page->scan() == window.view()->cloud());
    QVERIFY2(page->findChild<QLabel*>("scanLabel")->text().contains("varying_legs.pcd"),
             qPrintable(page->findChild<QLabel*>("scanLabel")->text()));

    QSignalSpy done(page, &wb::InspectionPage::finished);
    QTest::mouseClick(page->findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(page->isRunning());
    QVERIFY(done.wait(kTimeoutMs));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    const wb::TJointResult* r = page->result();
    QVERIFY(r != nullptr);
    const int n = int(r->slices.size());
    QVERIFY2(n >= 70, qPrintable(QString::number(n)));  // one a mm along 80 mm of weld

    // Scrub: Home, two page steps, a slice typed into the spin box, End minus one.
    auto* slider = page->findChild<QSlider*>("sliceSlider");
    auto* spin = page->findChild<QSpinBox*>("sliceSpin");
    auto* hLabel = page->findChild<QLabel*>("value_h");
    auto* bLabel = page->findChild<QLabel*>("value_b");
    QVERIFY(slider && spin && hLabel && bLabel);
    const Truth truth(varying_.truth);
    // The spin box and the label count slices from 1 and say the same number.
    QCOMPARE(spin->minimum(), 1);
    QCOMPARE(spin->maximum(), n);
    const QRegularExpression sliceOf(QStringLiteral("slice (\\d+) of (\\d+)"));
    auto checkShown = [&](const char* what) {
      const int i = slider->value();
      QCOMPARE(spin->value(), i + 1);
      const QString labelText = page->findChild<QLabel*>("sliceLabel")->text();
      const QRegularExpressionMatch m = sliceOf.match(labelText);
      QVERIFY2(m.hasMatch(), qPrintable(labelText));
      QCOMPARE(m.captured(1).toInt(), spin->value());
      QCOMPARE(m.captured(2).toInt(), n);
      const wb::TJointSlice& s = r->slices[std::size_t(i)];
      QVERIFY2(s.valid, qPrintable(QString("%1: slice %2 not measured: %3").arg(what).arg(i).arg(s.problem.c_str())));
      const double h = shownMm(hLabel), b = shownMm(bLabel);
      const double th = truth.at(truth.h, s.root), tb = truth.at(truth.b, s.root);
      const QString msg = QString("%1 (slice %2, s %3): shown h %4 b %5, truth h %6 b %7")
                              .arg(what)
                              .arg(i)
                              .arg(s.s_mm)
                              .arg(hLabel->text(), bLabel->text())
                              .arg(th)
                              .arg(tb);
      QVERIFY2(std::abs(h - th) <= 0.15, qPrintable(msg));
      QVERIFY2(std::abs(b - tb) <= 0.15, qPrintable(msg));
      QVERIFY2(page->findChild<QLabel*>("sliceLabel")->text().contains(QString::number(s.s_mm, 'f', 1)),
               qPrintable(page->findChild<QLabel*>("sliceLabel")->text()));
    };
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_Home);
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(slider->value(), 1);
    checkShown("near the start");
    if (QTest::currentTestFailed()) return;  // a QVERIFY in the lambda left only the lambda
    QTest::keyClick(slider, Qt::Key_PageUp);
    QTest::keyClick(slider, Qt::Key_PageUp);
    QCOMPARE(slider->value(), 1 + 2 * slider->pageStep());
    checkShown("two page steps");
    if (QTest::currentTestFailed()) return;  // a QVERIFY in the lambda left only the lambda
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QString::number(n * 2 / 3));
    QTest::keyClick(spin, Qt::Key_Enter);
    QCOMPARE(slider->value(), n * 2 / 3 - 1);  // the label's "slice n * 2 / 3 of n"
    checkShown("typed into the spin box");
    if (QTest::currentTestFailed()) return;  // a QVERIFY in the lambda left only the lambda
    QTest::keyClick(spin, Qt::Key_Up);
    QCOMPARE(slider->value(), n * 2 / 3);
    checkShown("one up in the spin box");
    if (QTest::currentTestFailed()) return;  // a QVERIFY in the lambda left only the lambda
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_End);
    QTest::keyClick(slider, Qt::Key_Left);
    QCOMPARE(slider->value(), n - 2);
    checkShown("near the end");
    if (QTest::currentTestFailed()) return;  // a QVERIFY in the lambda left only the lambda
    // The legs really vary along the weld: the scrubbed values differ as the truth does.
    QVERIFY(std::abs(truth.at(truth.h, r->slices[std::size_t(n - 2)].root) - truth.at(truth.h, r->slices[1].root)) >
            1.2);

    // Every level passes, so the required one (C, the declared default) does.
    QVERIFY2(page->findChild<QLabel*>("headlineBadge")->text().contains("PASS"),
             qPrintable(page->findChild<QLabel*>("headlineBadge")->text()));
    for (int i = 0; i < 3; ++i) {
      const QString text = page->findChild<QLabel*>(QString("levelBadge%1").arg(i))->text();
      QVERIFY2(text == QString("%1: pass").arg(QChar('B' + i)), qPrintable(text));
    }
    const QString angle = page->findChild<QLabel*>("angleLabel")->text();
    const QRegularExpressionMatch m = QRegularExpression("Welding angle ([0-9.]+)").match(angle);
    QVERIFY2(m.hasMatch(), qPrintable(angle));
    QVERIFY2(std::abs(m.captured(1).toDouble() - varying_.truth["angle_deg"].get<double>()) < 0.05, qPrintable(angle));

    // The 3D view: planes and root line, and the slice plane, drawn over the scan.
    auto* view = page->findChild<wb::CloudView*>("inspectionView");
    QVERIFY(view->overlayNames().contains("planes") && view->overlayNames().contains("slice"));
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_PageDown);
    const QImage withSlice = view->renderToImage();
    view->setOverlayVisible("slice", false);
    const QImage withoutSlice = view->renderToImage();
    view->setOverlayVisible("slice", true);
    int changed = 0;
    for (int y = 0; y < withSlice.height(); ++y)
      for (int x = 0; x < withSlice.width(); ++x) {
        const QRgb a = withSlice.pixel(x, y), b = withoutSlice.pixel(x, y);
        changed += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b)) > 60;
      }
    QVERIFY2(changed > 200, qPrintable(QString("slice plane pixels %1").arg(changed)));

    // The cross-section is drawn: its profile points (blue) and legs (red).
    QTest::qWait(100);
    const QImage shot = page->renderToImage();
    auto* section = page->findChild<QWidget*>("crossSection");
    const auto px = wb::test::countPixels(shot, QRect(section->mapTo(page, QPoint(0, 0)), section->size()));
    QVERIFY2(px.blue > 100 && px.red > 50, qPrintable(QString("blue %1 red %2").arg(px.blue).arg(px.red)));
    QVERIFY(QFile::exists(wb::test::saveScreenshot(shot, "inspection_page.png")));

    // Reports.
    const QString html = dir_.filePath("report.html"), pdf = dir_.filePath("report.pdf");
    page->exportHtml(html);
    page->exportPdf(pdf);
    QFile h(html), p(pdf);
    QVERIFY(h.open(QIODevice::ReadOnly) && p.open(QIODevice::ReadOnly));
    const QByteArray htmlBytes = h.readAll(), pdfBytes = p.readAll();
    QVERIFY(htmlBytes.startsWith("<!DOCTYPE html>"));
    QVERIFY(htmlBytes.contains("varying_legs.pcd") && htmlBytes.contains("</html>"));
    QVERIFY(pdfBytes.startsWith("%PDF-"));
    QVERIFY(pdfBytes.trimmed().endsWith("%%EOF"));
    QVERIFY(pdfBytes.size() > 20000);
    // Kept beside the screenshots, to be rendered (pdftoppm, a browser) and looked at.
    QFile::remove(QString(WB_GUI_SCREENSHOT_DIR) + "/inspection_report.pdf");
    QVERIFY(QFile::copy(pdf, QString(WB_GUI_SCREENSHOT_DIR) + "/inspection_report.pdf"));
    QFile::remove(QString(WB_GUI_SCREENSHOT_DIR) + "/inspection_report.html");
    QVERIFY(QFile::copy(html, QString(WB_GUI_SCREENSHOT_DIR) + "/inspection_report.html"));
    // A folder that does not exist: a message naming the file, and nothing written.
    const QString nowhere = dir_.filePath("missing/report.pdf");
    QVERIFY_EXCEPTION_THROWN(page->exportPdf(nowhere), std::exception);
    QVERIFY(!QFile::exists(nowhere));
  }

  void gradesAFailAtBAndAPassAtC() {
    wb::InspectionPage page;
    page.resize(1500, 950);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy loaded(&page, &wb::InspectionPage::scanLoaded);
    page.openScan(unequalPath_);
    QVERIFY(loaded.wait(kTimeoutMs));
    QCOMPARE(loaded.takeFirst().at(0).toBool(), true);
    QSignalSpy done(&page, &wb::InspectionPage::finished);
    QTest::mouseClick(page.findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(kTimeoutMs));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);

    const QString b = page.findChild<QLabel*>("levelBadge0")->text();
    const QString bReason = page.findChild<QLabel*>("levelReason0")->text();
    QVERIFY2(b == "B: fail", qPrintable(b));
    QVERIFY2(bReason.contains("asymmetry") && bReason.contains("(512)"), qPrintable(bReason));
    QVERIFY2(page.findChild<QLabel*>("levelBadge1")->text() == "C: pass",
             qPrintable(page.findChild<QLabel*>("levelBadge1")->text()));
    QVERIFY2(page.findChild<QLabel*>("levelBadge2")->text() == "D: pass",
             qPrintable(page.findChild<QLabel*>("levelBadge2")->text()));
    QVERIFY(page.findChild<QLabel*>("headlineBadge")->text().contains("PASS"));  // C required

    // Level B required, chosen on the combo box with the keyboard: the weld fails.
    auto* level = page.findChild<QComboBox*>("levelBox");
    level->setFocus();
    QTest::keyClick(level, Qt::Key_Up);
    QCOMPARE(level->currentText(), QString("B"));
    const QString headline = page.findChild<QLabel*>("headlineBadge")->text();
    QVERIFY2(headline.contains("Level B") && headline.contains("FAIL"), qPrintable(headline));
    QVERIFY(page.findChild<QLabel*>("headlineReason")->toolTip().contains("asymmetry"));
    QVERIFY(page.findChild<QLabel*>("value_verdict")->text().contains("fail"));

    // A nominal throat typed in draws ISO 5817's throat limits at level B:
    // a max = 4.5 + min(1 + 0.15 x 4.5, 3) = 6.175 mm; a min = 4.5 - 0.1 mm
    // ("not permitted" beyond the 0.1 mm measurement tolerance).
    QVERIFY(page.chartLimits().empty());
    auto* throat = page.findChild<QDoubleSpinBox*>("nominalThroatSpin");
    throat->setFocus();
    throat->selectAll();
    QTest::keyClicks(throat, "4.5");
    QTest::keyClick(throat, Qt::Key_Enter);
    QCOMPARE(throat->value(), 4.5);
    const auto limits = page.chartLimits();
    QCOMPARE(int(limits.size()), 3);
    QCOMPARE(limits[0].value_mm, 4.5);
    QVERIFY(std::abs(limits[1].value_mm - 6.175) < 1e-9);
    QVERIFY(std::abs(limits[2].value_mm - 4.4) < 1e-9);
    QTest::qWait(100);
    QVERIFY(QFile::exists(wb::test::saveScreenshot(page.renderToImage(), "inspection_fail_b.png")));
  }

  // Issue 22 item 1: the page's settings saved as a production job; the real run-job with it records exactly what
  // the page measured on the same scan (the mean throat over the slices, the verdict at the level), and a job the
  // CLI would refuse (no part type) is refused on the page without a file.
  void savesAJobThatRunJobRuns() {
    wb::InspectionPage page;
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy loaded(&page, &wb::InspectionPage::scanLoaded);
    page.openScan(unequalPath_);
    QVERIFY(loaded.wait(kTimeoutMs));
    page.setLevel(QStringLiteral("B"));
    page.setSliceStep(2.0);
    page.setNominalThroat(4.5);
    QSignalSpy done(&page, &wb::InspectionPage::finished);
    QTest::mouseClick(page.findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(kTimeoutMs));
    QVERIFY(done.takeFirst().at(0).toBool());
    QVERIFY(page.result() && page.grades());

    const QString job = dir_.filePath(QStringLiteral("station.json"));
    QVERIFY(page.findChild<QPushButton*>("saveJobButton") != nullptr);
    QVERIFY_EXCEPTION_THROWN(page.saveJob(job, QString(), QStringLiteral("cell-1"), QStringLiteral("r.sqlite")),
                             wb::InputError);
    QVERIFY(!QFile::exists(job));
    page.saveJob(job, QStringLiteral("bracket-8x5"), QStringLiteral("cell-1"), QStringLiteral("records.sqlite"));
    QVERIFY(QFile::exists(job));

    QProcess cli;
    cli.start(QStringLiteral(WB_CLI_PATH),
              {QStringLiteral("run-job"), job, unequalPath_, QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY(cli.waitForFinished(kTimeoutMs));
    QCOMPARE(cli.exitCode(), 0);
    const auto summary = nlohmann::json::parse(cli.readAllStandardOutput().toStdString());
    QCOMPARE(summary["recorded"].get<int>(), 1);
    // The page fails B on this weld (asymmetry, test above): so does the record.
    QCOMPARE(QString::fromStdString(summary["scans"][0]["verdict"].get<std::string>()), QStringLiteral("fail"));
    const std::string report = summary["scans"][0]["report"].get<std::string>();
    std::ifstream in(report.substr(0, report.rfind('.')) + ".json");
    QVERIFY(in.good());
    const nlohmann::json recorded = nlohmann::json::parse(in);
    QCOMPARE(recorded["slices"].size(), page.result()->slices.size());
    QCOMPARE(recorded["throat_mm"].get<double>(), page.result()->summary.at("throat_mm").mean);

    // With the workbench's recipe beside it (File > Save job… passes the shown layer's): named relative to the job,
    // and run first by run-job. A recipe that keeps no point of the scan makes that scan fail, so the recipe is run.
    QFile recipe(dir_.filePath(QStringLiteral("station2_recipe.json")));
    QVERIFY(recipe.open(QIODevice::WriteOnly));
    recipe.write(R"({"version": 1, "stages": [{"type": "pass_through", "field": "z", "min": 1000, "max": 2000}]})");
    recipe.close();
    const QString job2 = dir_.filePath(QStringLiteral("station2.json"));
    page.saveJob(job2, QStringLiteral("bracket-8x5"), QStringLiteral("cell-2"), QStringLiteral("records.sqlite"),
                 QStringLiteral("station2_recipe.json"));
    QFile saved(job2);
    QVERIFY(saved.open(QIODevice::ReadOnly));
    QCOMPARE(nlohmann::json::parse(saved.readAll().toStdString())["options"]["recipe"], "station2_recipe.json");
    QProcess cli2;
    cli2.start(QStringLiteral(WB_CLI_PATH),
               {QStringLiteral("run-job"), job2, unequalPath_, QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY(cli2.waitForFinished(kTimeoutMs));
    const auto summary2 = nlohmann::json::parse(cli2.readAllStandardOutput().toStdString());
    QCOMPARE(summary2["failed"].get<int>(), 1);  // the recipe left no points: the scan failed, the job ran
  }

  // Issue 21 item 2, 4: the verdicts, the passing reason and ISO 5817's imperfection names are shown in the UI
  // language, also on a page that was open (with its result) when the language changed.
  void verdictsFollowTheLanguage() {
    wb::InspectionPage page;
    page.resize(1500, 950);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy loaded(&page, &wb::InspectionPage::scanLoaded);
    page.openScan(unequalPath_);
    QVERIFY(loaded.wait(kTimeoutMs));
    QSignalSpy done(&page, &wb::InspectionPage::finished);
    QTest::mouseClick(page.findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(kTimeoutMs));
    auto text = [&](const char* name) { return page.findChild<QLabel*>(name)->text(); };
    QCOMPARE(text("levelBadge1"), QStringLiteral("C: pass"));
    QVERIFY2(text("levelReason1").contains("every check within its limits"), qPrintable(text("levelReason1")));

    QVERIFY(wb::Language::apply(QStringLiteral("de")));
    QTRY_COMPARE(text("levelBadge0"), QStringLiteral("B: nicht bestanden"));
    QCOMPARE(text("levelBadge1"), QStringLiteral("C: bestanden"));
    QVERIFY2(text("levelReason0").contains(QStringLiteral("Ungleichschenkligkeit")) &&
                 text("levelReason0").contains("(512)"),
             qPrintable(text("levelReason0")));
    QVERIFY2(text("levelReason1").contains(QStringLiteral("jede Prüfung innerhalb ihrer Grenzen")),
             qPrintable(text("levelReason1")));
    QVERIFY2(text("headlineBadge").contains(QStringLiteral("BESTANDEN")), qPrintable(text("headlineBadge")));
    QVERIFY2(!text("headlineBadge").contains(QStringLiteral("PASS")), qPrintable(text("headlineBadge")));

    QVERIFY(wb::Language::apply(QStringLiteral("zh_CN")));
    QTRY_COMPARE(text("levelBadge1"), QStringLiteral("C: 合格"));
    QVERIFY2(text("levelReason1").contains(QStringLiteral("所有检查均在限值内")), qPrintable(text("levelReason1")));

    QVERIFY(wb::Language::apply(QStringLiteral("en")));
    QTRY_COMPARE(text("levelBadge1"), QStringLiteral("C: pass"));
  }

  void onePlateShowsTheMessageAndNoNumbers() {
    wb::InspectionPage page;
    page.resize(1500, 950);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy loaded(&page, &wb::InspectionPage::scanLoaded);
    page.openScan(onePlatePath_);
    QVERIFY(loaded.wait(kTimeoutMs));
    QSignalSpy done(&page, &wb::InspectionPage::finished);
    QTest::mouseClick(page.findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(kTimeoutMs));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    const QString status = page.statusText();
    QVERIFY2(status.contains("one_plate.pcd") && status.contains("only one plane"), qPrintable(status));
    QVERIFY(page.result() == nullptr);
    QCOMPARE(page.findChild<QLabel*>("value_h")->text(), QString("–"));
    QCOMPARE(page.findChild<QLabel*>("value_b")->text(), QString("–"));
    QVERIFY(!page.findChild<QLabel*>("levelBadge0")->isVisible());
    QVERIFY(page.findChild<QLabel*>("headlineBadge")->text().contains("not graded"));
    QVERIFY(!page.findChild<QPushButton*>("exportPdfButton")->isEnabled());
    QVERIFY_EXCEPTION_THROWN(page.exportHtml(dir_.filePath("none.html")), std::exception);
    QVERIFY(!QFile::exists(dir_.filePath("none.html")));
    QVERIFY(QFile::exists(wb::test::saveScreenshot(page.renderToImage(), "inspection_one_plate.png")));

    // A file that is not a scan: its message, and the scan shown before stays.
    QFile bad(dir_.filePath("broken.pcd"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("this is not a point cloud\n");
    bad.close();
    const wb::CloudPtr before = page.scan();
    page.openScan(dir_.filePath("broken.pcd"));
    QVERIFY(loaded.wait(kTimeoutMs));
    QCOMPARE(loaded.last().at(0).toBool(), false);
    QVERIFY2(page.statusText().contains("broken.pcd"), qPrintable(page.statusText()));
    QVERIFY(page.scan() == before);
  }

  void theSeed002PipelineRunsForComparison() {
    wb::InspectionPage page;
    page.resize(1500, 950);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setScan(unequal_.cloud, QStringLiteral("unequal"));
    auto* method = page.findChild<QComboBox*>("methodBox");
    method->setFocus();
    QTest::keyClick(method, Qt::Key_Down);
    QCOMPARE(method->currentData().toString(), QString("paper"));
    QSignalSpy done(&page, &wb::InspectionPage::finished);
    QTest::mouseClick(page.findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QVERIFY(done.wait(kTimeoutMs));
    // Seed 002's fixed ranges keep a stretch of this scan; it measures the toes but no face.
    QCOMPARE(done.first().at(0).toBool(), true);
    QCOMPARE(page.result()->method, std::string("paper"));
    QVERIFY(std::isfinite(shownMm(page.findChild<QLabel*>("value_h"))));
    QCOMPARE(page.findChild<QLabel*>("value_convexity")->text(), QString("not measured"));
    QVERIFY(QFile::exists(wb::test::saveScreenshot(page.renderToImage(), "inspection_paper.png")));
  }

  // Issue 21 item 5: Run, Cancel and the status line say "running" from the
  // click to the turn of the event loop in which the result is shown, and at
  // no turn one thing while the others say another; the time given is the
  // wait from Run to the result (the test's own clock around it, give or take
  // the rounding and the click's delivery), with the inspection's own time beside it.
  void runStateAndTimeAreTheJobs() {
    wb::InspectionPage page;
    page.resize(1500, 950);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setScan(varying_.cloud, QStringLiteral("varying"));
    auto* run = page.findChild<QPushButton*>("runButton");
    auto* cancel = page.findChild<QPushButton*>("cancelButton");
    auto* h = page.findChild<QLabel*>("value_h");
    QVERIFY(run && cancel && h);
    QVERIFY(run->isEnabled() && !cancel->isEnabled());
    const QRegularExpression running(QStringLiteral("^Inspecting"));

    // What each turn of the event loop shows, sampled by a 0 ms timer, until the run has ended.
    struct Seen {
      bool runEnabled, cancelEnabled, saysRunning, resultShown;
    };
    std::vector<Seen> seen;
    auto look = [&] {
      seen.push_back({run->isEnabled(), cancel->isEnabled(), page.statusText().contains(running),
                      page.result() != nullptr && std::isfinite(shownMm(h))});
    };
    QTimer everyTurn;
    everyTurn.setInterval(0);
    connect(&everyTurn, &QTimer::timeout, &page, look);
    // At the finished signal, in the turn the result appears.
    bool atFinish = false;
    Seen whenFinished{};
    qint64 elapsedAtFinish = 0;
    QElapsedTimer clock;
    connect(&page, &wb::InspectionPage::finished, this, [&] {
      elapsedAtFinish = clock.nsecsElapsed();
      atFinish = true;
      look();
      whenFinished = seen.back();
    });

    // From the click, i.e. its release (the button paints itself pressed before that, and again on the release).
    connect(run, &QPushButton::released, this, [&] { clock.start(); });
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(clock.isValid());
    // Right after the click, while it runs.
    QVERIFY(page.isRunning());
    QVERIFY(!run->isEnabled());
    QVERIFY(cancel->isEnabled());
    QVERIFY2(page.statusText().contains(running), qPrintable(page.statusText()));
    everyTurn.start();
    QTRY_VERIFY_WITH_TIMEOUT(atFinish, kTimeoutMs);
    everyTurn.stop();
    const double testMs = double(elapsedAtFinish) / 1e6;

    QVERIFY(whenFinished.resultShown);
    QVERIFY(whenFinished.runEnabled);
    QVERIFY(!whenFinished.cancelEnabled);
    QVERIFY2(!whenFinished.saysRunning, qPrintable(page.statusText()));
    QVERIFY(!page.isRunning());
    QVERIFY(seen.size() >= 2);
    int runningTurns = 0;
    for (const Seen& s : seen) {
      const bool runningState = !s.runEnabled && s.cancelEnabled && s.saysRunning && !s.resultShown;
      const bool doneState = s.runEnabled && !s.cancelEnabled && !s.saysRunning && s.resultShown;
      QVERIFY2(runningState || doneState, qPrintable(QStringLiteral("a turn with Run %1, Cancel %2, %3, result %4")
                                                         .arg(s.runEnabled ? "enabled" : "disabled")
                                                         .arg(s.cancelEnabled ? "enabled" : "disabled")
                                                         .arg(s.saysRunning ? "running" : "not running")
                                                         .arg(s.resultShown ? "shown" : "not shown")));
      runningTurns += runningState;
    }
    QVERIFY(runningTurns >= 1);

    // "... in 1234 ms (the inspection itself 456 ms)."
    const QString status = page.statusText();
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral(" in (\\d+) ms \\(the inspection itself (\\d+) ms\\)")).match(status);
    QVERIFY2(m.hasMatch(), qPrintable(status));
    const double shownMs = m.captured(1).toDouble(), inspectionMs = m.captured(2).toDouble();
    const QString times = QStringLiteral("%1 (the test measured %2 ms)").arg(status).arg(testMs, 0, 'f', 1);
    qInfo("%s; %d turns sampled", qPrintable(times), int(seen.size()));
    // The page's clock starts just after the test's and stops just before it; the page rounds up.
    QVERIFY2(shownMs >= testMs - 2 && shownMs <= testMs + 1, qPrintable(times));
    QVERIFY2(inspectionMs <= shownMs, qPrintable(times));
  }

  void cancelStopsTheRun() {
    wb::InspectionPage page;
    page.show();
    page.setScan(varying_.cloud, QStringLiteral("varying"));
    QSignalSpy done(&page, &wb::InspectionPage::finished);
    QTest::mouseClick(page.findChild<QPushButton*>("runButton"), Qt::LeftButton);
    QTest::mouseClick(page.findChild<QPushButton*>("cancelButton"), Qt::LeftButton);
    QVERIFY(done.wait(kTimeoutMs));
    // The run may have ended before the click reached it; either way the page is idle and usable.
    QVERIFY(!page.isRunning());
    QVERIFY(page.findChild<QPushButton*>("runButton")->isEnabled());
    if (!done.first().at(0).toBool()) QVERIFY2(page.statusText().contains("Cancelled"), qPrintable(page.statusText()));
  }

 private:
  QTemporaryDir dir_;
  wb::SimulatedScan varying_, unequal_;
  QString varyingPath_, unequalPath_, onePlatePath_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  InspectionPageTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_inspection_page.moc"
