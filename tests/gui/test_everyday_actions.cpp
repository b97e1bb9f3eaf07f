// Issue 21, item 7, "Missing everyday actions", in the real MainWindow under
// Xvfb, driven with the mouse and keys: a layer saved as a cloud from the
// layer's context menu (PLY) and from File (PCD), read back with the
// project's reader (its points and the scan's fields); a failed save names
// the file; opening another scan over applied layers asks first (Cancel keeps
// them, Yes drops them); and the save dialogs start in the scan's folder with
// a proposed name (the helper, File > Save recipe…, File > Save session…, the
// T-joint report).
#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <functional>
#include <memory>

#include "algorithms/io/cloud_io.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/document.h"
#include "app/gui/gui_setup.h"
#include "app/gui/layer_tree.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/inspection/inspection_page.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/params/stage_panel.h"
#include "widgets/save_path.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;
// The plate: x = i (0..49), y = j (0..39) mm, z = 0.1 x, with intensity,
// colour and normals on every point.
constexpr int kNx = 50, kNy = 40;

std::shared_ptr<wb::Cloud> makePlateWithFields() {
  auto cloud = std::make_shared<wb::Cloud>();
  for (int i = 0; i < kNx; ++i)
    for (int j = 0; j < kNy; ++j) {
      cloud->points->push_back(pcl::PointXYZ(float(i), float(j), 0.1f * float(i)));
      cloud->intensity.push_back(float(100 * i + j));
      cloud->rgb.push_back(std::uint32_t((i * 5) << 16 | (j * 6) << 8 | 7));
      cloud->normals.emplace_back(0.0f, -0.0995037f, 0.995037f);
    }
  cloud->points->width = std::uint32_t(cloud->points->size());
  cloud->points->height = 1;
  return cloud;
}

// Acts on the next modal dialog of type T (a nested event loop runs it): polls
// from timers until it has acted or the watch returned goes out of scope.
struct ModalWatch {
  std::shared_ptr<bool> on = std::make_shared<bool>(true);
  ~ModalWatch() { *on = false; }
};
template <class T>
void pollModal(std::function<void(T*)> act, std::shared_ptr<bool> on) {
  QTimer::singleShot(100, [act, on] {
    if (!*on) return;
    if (auto* d = qobject_cast<T*>(QApplication::activeModalWidget()); d && d->isVisible()) {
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

// What a save or open dialog shows when it opens: its folder and the name in its name box.
struct DialogStart {
  bool seen = false;
  QString folder;
  QString name;
};
DialogStart readStart(QFileDialog* d) {
  DialogStart s;
  s.seen = true;
  s.folder = d->directory().absolutePath();
  if (auto* edit = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))) s.name = edit->text();
  return s;
}

// Qt's own file dialog under Xvfb: a name typed into its file name box, then
// Enter (the completer off: its list takes the Return as the folder loads).
void typeFileName(QFileDialog* d, const QString& path) {
  auto* name = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
  if (!name) {
    d->reject();
    return;
  }
  name->setCompleter(nullptr);
  name->clear();
  QTest::keyClicks(name, path);
  QTest::keyClick(name, Qt::Key_Return);
  // Still open (the Return came before its folder model was ready): accept as Return does.
  QPointer<QFileDialog> dialog(d);
  QTimer::singleShot(500, [dialog, path] {
    if (!dialog || !dialog->isVisible()) return;
    dialog->selectFile(path);
    static_cast<QDialog*>(dialog.data())->accept();
  });
  QTimer::singleShot(5000, [dialog] {
    if (dialog && dialog->isVisible()) dialog->reject();
  });
}

// Opens the menu bar's `menu` with the mouse and clicks `action` in it.
void clickInMenu(MainWindow& w, const char* menu, QAction* action) {
  auto* m = w.findChild<QMenu*>(QLatin1String(menu));
  QMenuBar* bar = w.menuBar();
  QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(m->menuAction()).center());
  QTRY_VERIFY(m->isVisible());
  QTest::mouseClick(m, Qt::LeftButton, Qt::NoModifier, m->actionGeometry(action).center());
}

}  // namespace

class EverydayActionsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    // The scans in their own folder, away from the working directory and the home folder.
    QVERIFY(QDir(dir_.path()).mkpath(QStringLiteral("scans")));
    scans_ = QDir(dir_.filePath(QStringLiteral("scans"))).absolutePath();
    plate_ = QDir(scans_).filePath(QStringLiteral("plate.pcd"));
    other_ = QDir(scans_).filePath(QStringLiteral("other.pcd"));
    tjoint_ = QDir(scans_).filePath(QStringLiteral("tjoint.pcd"));
    try {
      wb::writePcd(*makePlateWithFields(), plate_.toStdString());
      wb::writePcd(*wb::test::makeGrid(20, 10, 1.0f), other_.toStdString());
      const nlohmann::json o = {{"seed", 6101},          {"spacing_mm", 0.3},     {"weld_length_mm", 60.0},
                                {"base_width_mm", 60.0}, {"rib_height_mm", 30.0}, {"noise_mm", 0.03},
                                {"leg_height_mm", 5.0},  {"leg_width_mm", 5.0}};
      wb::writePcd(*wb::simulate("tjoint", o).cloud, tjoint_.toStdString());
    } catch (const std::exception& e) {
      QFAIL(e.what());
    }
    window_ = std::make_unique<MainWindow>();
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanupTestCase() { window_.reset(); }

  // ---- Save dialogs start in the scan's folder: the helper ----

  void proposedSavePathIsBesideTheScan() {
    QCOMPARE(wb::proposedSavePath(QDir(scans_).filePath("cones.pcd"), "ucs.json"),
             QDir(scans_).filePath("cones_ucs.json"));
    QCOMPARE(wb::proposedSavePath(QDir(scans_).filePath("tjoint.pcd"), "report.html"),
             QDir(scans_).filePath("tjoint_report.html"));
    // Only the last extension goes.
    QCOMPARE(wb::proposedSavePath(QDir(scans_).filePath("scan.v2.ply"), "plan.json"),
             QDir(scans_).filePath("scan.v2_plan.json"));
    QCOMPARE(wb::proposedSaveFolder(plate_), scans_);
    // No scan, or a description instead of a file: the home folder.
    QCOMPARE(wb::proposedSavePath(QString(), "plan.json"), QDir::home().filePath("plan.json"));
    QCOMPARE(wb::proposedSavePath("synthetic T-joint", "plan.json"), QDir::home().filePath("plan.json"));
    QCOMPARE(wb::proposedSaveFolder(QString()), QDir::homePath());
    QCOMPARE(wb::fileNamePart("Voxel grid (1,326 points)"), QString("Voxel_grid_1_326_points"));
    QCOMPARE(wb::fileNamePart("Scan"), QString("Scan"));
    QCOMPARE(wb::fileNamePart(" /// "), QString("layer"));
  }

  // ---- Save layer as cloud ----

  void savesALayerFromItsContextMenuAsPly() {
    open(plate_);
    wb::Workbench* bench = window_->workbench();
    QCOMPARE(int(bench->layers().size()), 1);
    // A pass-through over x in [10, 29.5]: columns 10..29, 20 x 40 points.
    QVERIFY(bench->selectStage("pass_through"));
    wb::StagePanel* panel = bench->currentPanel();
    panel->setValue("field", "x");
    panel->setValue("min", 10.0);
    panel->setValue("max", 29.5);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("applyButton")), Qt::LeftButton);
    QCOMPARE(int(bench->layers().size()), 2);
    const wb::Layer layer = bench->layers()[1];
    QCOMPARE(layer.cloud->size(), std::size_t(20 * kNy));

    // Right-click the layer in the tree: its menu, Save layer as cloud…
    QTreeWidget* tree = bench->layerTree()->tree();
    QTreeWidgetItem* item = bench->layerTree()->itemOf(1);
    QVERIFY(item);
    const QPoint at = tree->visualItemRect(item).center();
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, tree->viewport()->mapToGlobal(at));
    QApplication::sendEvent(tree->viewport(), &event);
    QMenu* menu = bench->layerTree()->contextMenu();
    QVERIFY(menu);
    QTRY_VERIFY(menu->isVisible());
    auto* save = menu->findChild<QAction*>(QStringLiteral("saveLayerContextAction"));
    QVERIFY(save && save->isEnabled());
    QCOMPARE(save->text(), QStringLiteral("Save layer as cloud…"));

    const QString path = QDir(scans_).filePath(QStringLiteral("kept.ply"));
    QSignalSpy saved(bench, &wb::Workbench::layerSaved);
    DialogStart start;
    auto watch = onModal<QFileDialog>([&](QFileDialog* d) {
      start = readStart(d);
      typeFileName(d, path);
    });
    QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier, menu->actionGeometry(save).center());
    QTRY_VERIFY_WITH_TIMEOUT(start.seen, kTimeoutMs);
    // It starts beside the scan, with the scan's and the layer's name.
    QCOMPARE(start.folder, scans_);
    QVERIFY2(start.name.startsWith("plate_Pass") && start.name.endsWith(".pcd") && !start.name.contains(' ') &&
                 !start.name.contains('('),
             qPrintable(start.name));
    QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 1, kTimeoutMs);
    QCOMPARE(saved.at(0).at(0).toString(), path);

    // The project's reader: the layer's points, the scan's fields, the values of each point.
    const auto back = wb::readCloud(path.toStdString());
    QCOMPARE(back->size(), layer.cloud->size());
    QVERIFY(back->hasIntensity() && back->hasRgb() && back->hasNormals());
    for (std::size_t k : {std::size_t(0), back->size() / 2, back->size() - 1}) {
      QCOMPARE((*back->points)[k].x, (*layer.cloud->points)[k].x);
      QCOMPARE(back->intensity[k], layer.cloud->intensity[k]);
      QCOMPARE(back->rgb[k], layer.cloud->rgb[k]);
      QVERIFY((back->normals[k] - layer.cloud->normals[k]).norm() < 1e-6f);
    }
    // Written atomically: no temporary file beside it.
    QCOMPARE(QDir(scans_).entryList({"kept.ply*"}, QDir::Files).size(), 1);
  }

  void savesTheSelectedLayerFromTheFileMenuAsPcd() {
    wb::Workbench* bench = window_->workbench();
    QCOMPARE(int(bench->layers().size()), 2);
    auto* action = window_->findChild<QAction*>(QStringLiteral("saveLayerAction"));
    QVERIFY(action && action->isEnabled());
    // The scan itself, selected with a click in the tree.
    QTreeWidget* tree = bench->layerTree()->tree();
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier,
                      tree->visualItemRect(bench->layerTree()->itemOf(0)).center());
    QCOMPARE(bench->layerTree()->currentLayer(), 0);

    // Typed without an extension: the chosen filter's (PCD) is added.
    const QString typed = QDir(scans_).filePath(QStringLiteral("whole"));
    QSignalSpy saved(bench, &wb::Workbench::layerSaved);
    DialogStart start;
    auto watch = onModal<QFileDialog>([&](QFileDialog* d) {
      start = readStart(d);
      typeFileName(d, typed);
    });
    clickInMenu(*window_, "fileMenu", action);
    QTRY_VERIFY_WITH_TIMEOUT(start.seen, kTimeoutMs);
    QCOMPARE(start.folder, scans_);
    QCOMPARE(start.name, QStringLiteral("plate_scan.pcd"));
    QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 1, kTimeoutMs);
    const QString path = typed + QStringLiteral(".pcd");
    QCOMPARE(saved.at(0).at(0).toString(), path);
    const auto back = wb::readCloud(path.toStdString());
    QCOMPARE(back->size(), std::size_t(kNx * kNy));
    QVERIFY(back->hasIntensity() && back->hasRgb() && back->hasNormals());
    // A binary PCD.
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.readAll().contains("\nDATA binary\n"));
  }

  void aFailedSaveNamesTheFile() {
    wb::Workbench* bench = window_->workbench();
    // A folder that is a file: the write must fail.
    const QString path = plate_ + QStringLiteral("/x.pcd");
    QSignalSpy failed(bench, &wb::Workbench::layerSaveFailed);
    QVERIFY(bench->saveLayerTo(1, path));
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, kTimeoutMs);
    QMessageBox* box = nullptr;
    QTRY_VERIFY((box = bench->findChild<QMessageBox*>(QStringLiteral("layerSaveErrorBox"))) && box->isVisible());
    QVERIFY2(box->text().contains(QDir::toNativeSeparators(path)), qPrintable(box->text()));
    QTest::mouseClick(box->button(QMessageBox::Ok), Qt::LeftButton);
    QTRY_VERIFY(!bench->findChild<QMessageBox*>(QStringLiteral("layerSaveErrorBox")));
    QVERIFY(!QFileInfo::exists(path));
    QCOMPARE(int(bench->layers().size()), 2);  // nothing else changed
  }

  // ---- The save dialogs of the main window start beside the scan ----

  void saveRecipeStartsBesideTheScan() {
    auto* action = window_->findChild<QAction*>(QStringLiteral("saveRecipeAction"));
    QVERIFY(action);
    DialogStart start;
    auto watch = onModal<QFileDialog>([&](QFileDialog* d) {
      start = readStart(d);
      d->reject();
    });
    clickInMenu(*window_, "fileMenu", action);
    QTRY_VERIFY_WITH_TIMEOUT(start.seen, kTimeoutMs);
    QCOMPARE(start.folder, scans_);
    QCOMPARE(start.name, QStringLiteral("plate_recipe.json"));
  }

  void saveSessionStartsBesideTheScan() {
    QAction* action = nullptr;
    for (QAction* a : window_->findChild<QMenu*>(QStringLiteral("fileMenu"))->actions())
      if (a->objectName() == QLatin1String("saveSessionAction")) action = a;
    QVERIFY(action);
    DialogStart start;
    auto watch = onModal<QFileDialog>([&](QFileDialog* d) {
      start = readStart(d);
      d->reject();
    });
    clickInMenu(*window_, "fileMenu", action);
    QTRY_VERIFY_WITH_TIMEOUT(start.seen, kTimeoutMs);
    QCOMPARE(start.folder, scans_);
    QCOMPARE(start.name, QStringLiteral("plate_session.wbsession.json"));
  }

  // ---- Ask before a new scan drops the layers ----

  void openingAnotherScanAsksBeforeDroppingTheLayers() {
    wb::Workbench* bench = window_->workbench();
    QCOMPARE(int(bench->layers().size()), 2);
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);

    // File > Open…, the other scan typed into the dialog, then the question: Cancel.
    QString question;
    bool opened = false;
    auto dialogWatch = onModal<QFileDialog>([&](QFileDialog* d) {
      opened = true;
      typeFileName(d, other_);
    });
    auto boxWatch = onModal<QMessageBox>([&](QMessageBox* box) {
      question = box->text();
      QTest::mouseClick(box->button(QMessageBox::Cancel), Qt::LeftButton);
    });
    auto* openAction = window_->findChild<QAction*>(QStringLiteral("openAction"));
    QVERIFY(openAction);
    clickInMenu(*window_, "fileMenu", openAction);
    QTRY_VERIFY_WITH_TIMEOUT(opened, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(!question.isEmpty(), kTimeoutMs);
    QCOMPARE(question, QStringLiteral("Open other.pcd and drop the 1 layer of plate.pcd?"));
    QTest::qWait(200);
    QCOMPARE(shown.count(), 0);
    QVERIFY(!window_->loader()->isBusy());
    QCOMPARE(int(bench->layers().size()), 2);
    QCOMPARE(window_->currentFile(), plate_);
    QCOMPARE(window_->undoStack()->count(), 1);  // the apply can still be undone

    // The same again, Yes: the other scan, one layer.
    question.clear();
    opened = false;
    dialogWatch = onModal<QFileDialog>([&](QFileDialog* d) {
      opened = true;
      typeFileName(d, other_);
    });
    boxWatch = onModal<QMessageBox>([&](QMessageBox* box) {
      question = box->text();
      QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
    });
    clickInMenu(*window_, "fileMenu", openAction);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
    QVERIFY(!question.isEmpty());
    QCOMPARE(window_->currentFile(), other_);
    QCOMPARE(int(bench->layers().size()), 1);

    // Only the scan: no question (a watch for a box that must not come).
    bool asked = false;
    boxWatch = onModal<QMessageBox>([&](QMessageBox* box) {
      asked = true;
      box->reject();
    });
    auto* sample = window_->findChild<QAction*>(QStringLiteral("openSampleAction"));
    QVERIFY(sample);
    sample->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 2, kTimeoutMs);
    QVERIFY(!asked);
  }

  // ---- The T-joint report starts beside its scan ----

  void reportExportStartsBesideTheScan() {
    open(tjoint_);
    auto* page = qobject_cast<wb::InspectionPage*>(window_->showInspectionPage());
    QVERIFY(page);
    QVERIFY(QTest::qWaitForWindowExposed(page));
    QSignalSpy done(page, &wb::InspectionPage::finished);
    QTest::mouseClick(page->findChild<QPushButton*>(QStringLiteral("runButton")), Qt::LeftButton);
    QVERIFY(done.wait(kTimeoutMs));
    QVERIFY(done.takeFirst().at(0).toBool());
    for (const char* button : {"exportHtmlButton", "exportPdfButton"}) {
      auto* b = page->findChild<QPushButton*>(QLatin1String(button));
      QVERIFY2(b && b->isEnabled(), button);
      DialogStart start;
      auto watch = onModal<QFileDialog>([&](QFileDialog* d) {
        start = readStart(d);
        d->reject();
      });
      QTest::mouseClick(b, Qt::LeftButton);
      QTRY_VERIFY_WITH_TIMEOUT(start.seen, kTimeoutMs);
      QCOMPARE(start.folder, scans_);
      QCOMPARE(start.name, QString::fromLatin1(button) == QLatin1String("exportHtmlButton")
                               ? QStringLiteral("tjoint_report.html")
                               : QStringLiteral("tjoint_report.pdf"));
    }
    page->close();
  }

 private:
  void open(const QString& path) {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
  }

  QTemporaryDir dir_;
  QString scans_, plate_, other_, tjoint_;
  std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  EverydayActionsTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_everyday_actions.moc"
