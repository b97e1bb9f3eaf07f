// Recipes, presets, the layer tree and sessions in the real MainWindow under
// Xvfb: the seed 002 preset run from the Presets menu against weldbench-cli
// running the same file, undo/redo of its chain, rename and delete in the
// tree with undo, per-stage presets, a session saved, cleared and opened, a
// crash (an autosave left behind with its marker) recovered from the bar in a
// new window, and broken sessions and recipes refused with their messages.
#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QHelpEvent>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QToolTip>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "app/gui/language.h"
#include "app/gui/layer_tree.h"
#include "app/gui/main_window.h"
#include "app/gui/session.h"
#include "app/gui/workbench.h"
#include "tests/gui/gui_test_settings.h"
#include "tests/gui/gui_test_support.h"
#include "widgets/params/stage_panel.h"
#include "widgets/params/stage_presets.h"
#include "widgets/view/cloud_view.h"

using wb::MainWindow;

namespace {

constexpr int kTimeoutMs = 120000;

QString presetFile(const char* name) { return QStringLiteral(WB_SOURCE_DIR "/resources/presets/") + name; }

// Picks `text` from a combo box's list with the mouse, as the operator does.
void pickFromCombo(QComboBox* combo, const QString& text) {
  const int index = combo->findText(text);
  QVERIFY2(index >= 0, qPrintable(text));
  combo->showPopup();
  QAbstractItemView* view = combo->view();
  QTRY_VERIFY(view->isVisible());
  const QRect rect = view->visualRect(view->model()->index(index, 0));
  QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
  QTRY_VERIFY(!view->isVisible());
}

void clickTreeItem(QTreeWidget* tree, QTreeWidgetItem* item) {
  tree->scrollToItem(item);
  const QRect rect = tree->visualItemRect(item);
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center() + QPoint(20, 0));
}

int pixelsNear(const QImage& source, QRgb colour, int tolerance) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - qRed(colour)) <= tolerance && std::abs(qGreen(p) - qGreen(colour)) <= tolerance &&
          std::abs(qBlue(p) - qBlue(colour)) <= tolerance)
        ++n;
    }
  return n;
}

struct LayerSummary {
  QString name;
  std::size_t points;
  bool operator==(const LayerSummary& o) const { return name == o.name && points == o.points; }
};

std::vector<LayerSummary> summary(const wb::Workbench* bench) {
  std::vector<LayerSummary> out;
  for (const wb::Layer& layer : bench->layers()) out.push_back({layer.name, layer.cloud->size()});
  return out;
}

}  // namespace

class SessionTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    // Never the user's files: QSettings in a temporary folder, autosaves in Qt's test location.
    QVERIFY(dir_.isValid());
    QVERIFY(wb::test::useTemporarySettings(dir_.path(), /*firstStartDone=*/true));
    QStandardPaths::setTestModeEnabled(true);
    QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).removeRecursively();
    QVERIFY(wb::Language::apply(QStringLiteral("en")));

    scan_ = dir_.filePath(QStringLiteral("tjoint.pcd"));
    wb::writePcd(*wb::test::makeTJoint(), scan_.toStdString());
    grid_ = dir_.filePath(QStringLiteral("grid.pcd"));
    wb::writePcd(*wb::test::makeGrid(41, 21, 1.0f, 0.2f), grid_.toStdString());

    window_ = makeWindow();
    open(scan_);
  }

  void cleanupTestCase() { window_.reset(); }

  void presetFromTheMenuMatchesTheCli() {
    wb::Workbench* bench = window_->workbench();
    QCOMPARE(int(bench->layers().size()), 1);
    // The Presets menu lists the bundled files with their descriptions.
    auto* presets = window_->findChild<QMenu*>(QStringLiteral("presetsMenu"));
    QVERIFY(presets);
    QAction* seed002 = window_->findChild<QAction*>(QStringLiteral("presetAction_seed002_tjoint"));
    QVERIFY(seed002);
    QVERIFY(presets->actions().contains(seed002));
    QVERIFY(seed002->text().startsWith(QStringLiteral("Seed 002")));
    QVERIFY2(seed002->toolTip().contains(QStringLiteral("region growing")), qPrintable(seed002->toolTip()));

    QSignalSpy done(window_->session(), &wb::SessionManager::jobFinished);
    seed002->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kTimeoutMs);
    QCOMPARE(done.at(0).at(0).toBool(), true);

    // The CLI on the same file: one layer per stage with the CLI's counts.
    const QJsonObject cli = runCli(presetFile("seed002_tjoint.json"));
    const QJsonArray stages = cli.value("stages").toArray();
    QCOMPARE(stages.size(), 5);
    QCOMPARE(int(bench->layers().size()), 1 + stages.size());
    for (int k = 0; k < stages.size(); ++k) {
      const QJsonObject stage = stages[k].toObject();
      const wb::Layer& layer = bench->layers()[std::size_t(k + 1)];
      const auto points = qulonglong(stage.value("points_out").toDouble());
      QCOMPARE(qulonglong(layer.cloud->size()), points);
      QCOMPARE(QString::fromStdString(layer.recipe.back().type), stage.value("type").toString());
      const char* label = wb::builtinStages().find(stage.value("type").toString().toStdString())->decl().label;
      QCOMPARE(layer.name,
               QStringLiteral("%1 (%2 points)").arg(QLatin1String(label), QLocale(QLocale::English).toString(points)));
    }
    QCOMPARE(qulonglong(bench->layers().back().cloud->size()), qulonglong(cli.value("points_out").toDouble()));
    QCOMPARE(bench->shownLayer(), 5);
    QCOMPARE(window_->view()->pointCount(), bench->layers().back().cloud->size());
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && !window_->findChild<QLabel*>("previewCounts")->text().isEmpty(),
                             kTimeoutMs);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("session_preset_chain.png"));

    // The tree shows the chain: each layer under the one it was made from.
    QTreeWidget* tree = bench->layerTree()->tree();
    QCOMPARE(tree->topLevelItemCount(), 1);
    for (int k = 1; k < 6; ++k) QCOMPARE(bench->layerTree()->itemOf(k)->parent(), bench->layerTree()->itemOf(k - 1));
    QCOMPARE(bench->layerTree()->itemOf(5)->text(1),
             QLocale(QLocale::English).toString(qulonglong(bench->layers()[5].cloud->size())));

    // One Ctrl+Z takes the recipe back, Ctrl+Shift+Z brings the same chain again.
    const auto before = summary(bench);
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(int(bench->layers().size()), 1);
    QCOMPARE(window_->view()->pointCount(), wb::test::kTJointPoints);
    QCOMPARE(tree->topLevelItemCount(), 1);
    QCOMPARE(tree->topLevelItem(0)->childCount(), 0);
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(summary(bench) == before);
    QCOMPARE(window_->view()->pointCount(), bench->layers().back().cloud->size());
  }

  void deepLayerShowsItsFullNameInItsTooltip() {
    wb::Workbench* bench = window_->workbench();
    QCOMPARE(int(bench->layers().size()), 6);
    QTreeWidget* tree = bench->layerTree()->tree();
    QTreeWidgetItem* deepest = bench->layerTree()->itemOf(5);
    const QString name = bench->layers()[5].name;
    // The mouse rests on the deepest layer's name: the tooltip shows it whole.
    tree->scrollToItem(deepest);
    const QRect rect = tree->visualItemRect(deepest);
    const QPoint at = rect.center() + QPoint(20, 0);
    QTest::mouseMove(tree->viewport(), at);
    QHelpEvent hover(QEvent::ToolTip, at, tree->viewport()->mapToGlobal(at));
    QApplication::sendEvent(tree->viewport(), &hover);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().startsWith(name + QLatin1Char('\n')), qPrintable(QToolTip::text()));
    QVERIFY2(QToolTip::text().contains(QStringLiteral("Recipe: ")), qPrintable(QToolTip::text()));
    QToolTip::hideText();
  }

  void renameAndDeleteInTheTreeWithUndo() {
    wb::Workbench* bench = window_->workbench();
    QTreeWidget* tree = bench->layerTree()->tree();
    QCOMPARE(int(bench->layers().size()), 6);
    const QString oldName = bench->layers()[4].name;
    // Rename in place: F2 on the selected row, type, Enter.
    clickTreeItem(tree, bench->layerTree()->itemOf(4));
    QCOMPARE(bench->shownLayer(), 4);
    tree->setFocus();
    QTest::keyClick(tree, Qt::Key_F2);
    QLineEdit* editor = nullptr;
    QTRY_VERIFY((editor = qobject_cast<QLineEdit*>(QApplication::focusWidget())) != nullptr);
    editor->selectAll();
    QTest::keyClicks(editor, QStringLiteral("Voxels 1 mm"));
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE(bench->layers()[4].name, QStringLiteral("Voxels 1 mm"));
    QCOMPARE(bench->layerTree()->itemOf(4)->text(0), QStringLiteral("Voxels 1 mm"));
    window_->undoStack()->undo();
    QCOMPARE(bench->layers()[4].name, oldName);
    QCOMPARE(bench->layerTree()->itemOf(4)->text(0), oldName);
    window_->undoStack()->redo();
    QCOMPARE(bench->layers()[4].name, QStringLiteral("Voxels 1 mm"));

    // Delete the last layer with the button; undo brings it back with its points.
    const auto before = summary(bench);
    clickTreeItem(tree, bench->layerTree()->itemOf(5));
    QCOMPARE(bench->layerTree()->currentLayer(), 5);
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("deleteLayerButton")), Qt::LeftButton);
    QCOMPARE(int(bench->layers().size()), 5);
    QCOMPARE(bench->layerTree()->itemOf(5), nullptr);
    window_->undoStack()->undo();
    QVERIFY(summary(bench) == before);
    // Space on the selected row hides it (the layer above is shown) and shows it again.
    clickTreeItem(tree, bench->layerTree()->itemOf(5));
    QCOMPARE(bench->shownLayer(), 5);
    tree->setFocus();
    QTest::keyClick(tree, Qt::Key_Space);
    QTRY_VERIFY(!bench->layers()[5].visible);
    QCOMPARE(bench->shownLayer(), 4);
    QCOMPARE(window_->view()->pointCount(), before[4].points);
    QCOMPARE(bench->layerTree()->itemOf(5)->checkState(0), Qt::Unchecked);
    clickTreeItem(tree, bench->layerTree()->itemOf(5));
    QTest::keyClick(tree, Qt::Key_Space);
    QTRY_VERIFY(bench->layers()[5].visible);
    QCOMPARE(bench->shownLayer(), 5);
    QCOMPARE(window_->view()->pointCount(), before[5].points);
    // The scan itself cannot be deleted.
    clickTreeItem(tree, bench->layerTree()->itemOf(0));
    QVERIFY(!window_->findChild<QPushButton*>(QStringLiteral("deleteLayerButton"))->isEnabled());
  }

  void colouringAndPointSize() {
    wb::Workbench* bench = window_->workbench();
    clickTreeItem(bench->layerTree()->tree(), bench->layerTree()->itemOf(1));
    QCOMPARE(bench->shownLayer(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    window_->findChild<QAction*>(QStringLiteral("topViewAction"))->trigger();
    const QRgb single = qRgb(235, 235, 235);
    const int before = pixelsNear(window_->view()->renderToImage(), single, 4);
    pickFromCombo(window_->findChild<QComboBox*>(QStringLiteral("layerColouring")), QStringLiteral("Single colour"));
    QCOMPARE(bench->layers()[1].colouring, wb::LayerColouring::Single);
    const int after = pixelsNear(window_->view()->renderToImage(), single, 4);
    QVERIFY2(after > before + 2000, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
    // Bigger points cover more of the view in the same colour.
    auto* size = window_->findChild<QSpinBox*>(QStringLiteral("layerPointSize"));
    size->setFocus();
    for (int k = 0; k < 3; ++k) QTest::keyClick(size, Qt::Key_Up);
    QCOMPARE(bench->layers()[1].pointSize, 5.0f);
    QCOMPARE(window_->view()->pointSize(), 5.0f);
    const int bigger = pixelsNear(window_->view()->renderToImage(), single, 4);
    QVERIFY2(bigger > after, qPrintable(QStringLiteral("%1 -> %2").arg(after).arg(bigger)));
    pickFromCombo(window_->findChild<QComboBox*>(QStringLiteral("layerColouring")), QStringLiteral("Height"));
    QVERIFY(pixelsNear(window_->view()->renderToImage(), single, 4) < after / 4);
    // Shown again in Height colouring, the layer keeps the colours the view
    // made with its points: no colour upload, neither on showing nor from its preview.
    clickTreeItem(bench->layerTree()->tree(), bench->layerTree()->itemOf(2));
    QCOMPARE(bench->shownLayer(), 2);
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    const int uploads = window_->view()->colourUploads();
    clickTreeItem(bench->layerTree()->tree(), bench->layerTree()->itemOf(1));
    QCOMPARE(bench->shownLayer(), 1);
    QCOMPARE(window_->view()->pointCount(), bench->layers()[1].cloud->size());
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy(), kTimeoutMs);
    QCOMPARE(window_->view()->colourUploads(), uploads);
  }

  void stagePresetsSavedAndPicked() {
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("voxel_grid"));
    wb::StagePanel* panel = bench->currentPanel();
    auto* combo = panel->findChild<QComboBox*>(QStringLiteral("presetCombo"));
    auto* save = panel->findChild<QToolButton*>(QStringLiteral("savePresetButton"));
    QVERIFY(combo && save);
    panel->setValue("leaf_mm", 0.5);
    combo->lineEdit()->clear();
    QTest::keyClicks(combo->lineEdit(), QStringLiteral("fine"));
    QTest::mouseClick(save, Qt::LeftButton);
    panel->setValue("leaf_mm", 3.0);
    combo->lineEdit()->clear();
    QTest::keyClicks(combo->lineEdit(), QStringLiteral("coarse"));
    QTest::mouseClick(save, Qt::LeftButton);
    QCOMPARE(combo->count(), 2);
    QCOMPARE(combo->itemText(0), QStringLiteral("coarse"));
    QCOMPARE(combo->itemText(1), QStringLiteral("fine"));
    pickFromCombo(combo, QStringLiteral("fine"));
    QCOMPARE(panel->params()["leaf_mm"].get<double>(), 0.5);
    QCOMPARE(panel->statusText(), QStringLiteral("Preset \"fine\""));
    // Kept in QSettings: a new panel of the same stage lists them.
    wb::StagePanel again(panel->decl(), nullptr, true);
    QCOMPARE(again.findChild<wb::StagePresetBar*>()->presetNames(), QStringList({"coarse", "fine"}));
    // A preset edited into something invalid is refused with its reason; the values stay.
    QSettings().setValue("stagePresets/voxel_grid/broken", QStringLiteral("{\"leaf_mm\": -1}"));
    QVERIFY(!again.findChild<wb::StagePresetBar*>()->applyPreset(QStringLiteral("broken")));
    QVERIFY2(again.statusText().contains(QStringLiteral("leaf_mm")), qPrintable(again.statusText()));
    QCOMPARE(again.params()["leaf_mm"].get<double>(), 0.5);
  }

  void sessionSavedClearedAndOpened() {
    wb::Workbench* bench = window_->workbench();
    clickTreeItem(bench->layerTree()->tree(), bench->layerTree()->itemOf(3));
    QCOMPARE(bench->shownLayer(), 3);
    window_->findChild<QAction*>(QStringLiteral("frontViewAction"))->trigger();
    const wb::CameraState camera = window_->view()->camera();
    const auto before = summary(bench);
    const QString path = dir_.filePath(QStringLiteral("work.wbsession.json"));
    QVERIFY(window_->session()->saveSession(path));
    QVERIFY(QFile::exists(path));
    QCOMPARE(QDir(dir_.path()).entryList({QStringLiteral("*.tmp*")}, QDir::Files), QStringList());

    // Clear: another scan, one layer.
    open(grid_);
    QCOMPARE(int(bench->layers().size()), 1);

    QSignalSpy done(window_->session(), &wb::SessionManager::jobFinished);
    QVERIFY(window_->session()->openSession(path));
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kTimeoutMs);
    QVERIFY(done.at(0).at(0).toBool());
    QVERIFY(summary(bench) == before);
    QCOMPARE(bench->layers()[1].colouring, wb::LayerColouring::Height);
    QCOMPARE(bench->layers()[1].pointSize, 5.0f);
    QCOMPARE(bench->shownLayer(), 3);
    QCOMPARE(window_->view()->pointCount(), before[3].points);
    QCOMPARE(window_->currentFile(), QFileInfo(scan_).absoluteFilePath());
    const wb::CameraState restored = window_->view()->camera();
    for (int k = 0; k < 3; ++k) {
      QVERIFY(std::abs(restored.position[k] - camera.position[k]) < 1e-6);
      QVERIFY(std::abs(restored.focalPoint[k] - camera.focalPoint[k]) < 1e-6);
      QVERIFY(std::abs(restored.viewUp[k] - camera.viewUp[k]) < 1e-9);
    }
    // A fresh history: nothing to undo.
    QCOMPARE(window_->undoStack()->count(), 0);
    QCOMPARE(bench->layerTree()->itemOf(5)->parent(), bench->layerTree()->itemOf(4));
  }

  void brokenSessionsAndRecipesChangeNothing() {
    wb::Workbench* bench = window_->workbench();
    const auto before = summary(bench);
    const int undoCount = window_->undoStack()->count();
    auto write = [&](const QString& name, const QByteArray& text) {
      const QString path = dir_.filePath(name);
      QFile f(path);
      f.open(QIODevice::WriteOnly | QIODevice::Truncate);
      f.write(text);
      return path;
    };
    auto refusedNow = [&](bool started, const QString& file, const QString& part) {
      QVERIFY(!started);
      const QString message = window_->statusBar()->currentMessage();
      QVERIFY2(message.contains(file) && message.contains(part), qPrintable(message));
    };
    // Sessions: truncated JSON, a missing scan, a layer whose recipe has a threshold of 0.
    refusedNow(window_->session()->openSession(write("cut.wbsession.json", "{\"weldbench_session\": 1, \"scan\": ")),
               "cut.wbsession.json", "not valid JSON");
    refusedNow(window_->session()->openSession(write(
                   "gone.wbsession.json", "{\"weldbench_session\": 1, \"scan\": \"nowhere.pcd\", \"layers\": []}")),
               "gone.wbsession.json", "does not exist");
    const QByteArray zero =
        "{\"weldbench_session\": 1, \"scan\": \"tjoint.pcd\", \"layers\": ["
        "{\"name\": \"Scan\", \"recipe\": {\"version\": 1, \"stages\": []}},"
        "{\"name\": \"Plane\", \"recipe\": {\"version\": 1, \"stages\": "
        "[{\"type\": \"ransac_plane\", \"distance_mm\": 0}]}}]}";
    refusedNow(window_->session()->openSession(write("zero.wbsession.json", zero)), "zero.wbsession.json",
               "distance_mm");
    QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("layer 2")));
    QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("current session stays")));

    // Recipes: an unknown stage and a threshold <= 0 are refused before running...
    refusedNow(window_->session()->openRecipe(
                   write("unknown.json", "{\"version\": 1, \"stages\": [{\"type\": \"smooth_everything\"}]}")),
               "unknown.json", "unknown stage type 'smooth_everything'");
    refusedNow(window_->session()->openRecipe(write(
                   "negative.json", "{\"version\": 1, \"stages\": [{\"type\": \"voxel_grid\", \"leaf_mm\": -1}]}")),
               "negative.json", "leaf_mm");
    // ... a field the cloud lacks and a crop that leaves nothing fail while running, naming the stage.
    auto failsRunning = [&](const QString& file, const QByteArray& text, const QString& part) {
      QSignalSpy done(window_->session(), &wb::SessionManager::jobFinished);
      QVERIFY(window_->session()->openRecipe(write(file, text)));
      QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kTimeoutMs);
      QCOMPARE(done.at(0).at(0).toBool(), false);
      const QString message = window_->statusBar()->currentMessage();
      QVERIFY2(message.contains(file) && message.contains(part), qPrintable(message));
    };
    failsRunning("intensity.json",
                 "{\"version\": 1, \"stages\": [{\"type\": \"voxel_grid\", \"leaf_mm\": 2},"
                 "{\"type\": \"pass_through\", \"field\": \"intensity\", \"min\": 0, \"max\": 1}]}",
                 "stage 2 (pass_through)");
    QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("intensity")));
    failsRunning("empty.json",
                 "{\"version\": 1, \"stages\": [{\"type\": \"pass_through\", \"field\": \"z\", \"min\": 500, "
                 "\"max\": 600}]}",
                 "stage 1 (pass_through) left no points");

    QVERIFY(summary(bench) == before);
    QCOMPARE(window_->undoStack()->count(), undoCount);
    for (QMessageBox* box : window_->findChildren<QMessageBox*>()) QVERIFY(!box->isVisible());
  }

  void crashLeavesAnAutosaveThatTheNextStartRecovers() {
    window_->session()->startAutosave();
    QVERIFY(QFile::exists(window_->session()->markerPath()));
    wb::Workbench* bench = window_->workbench();
    // An undoable change autosaves.
    bench->undoStack()->push(new QUndoCommand(QStringLiteral("nothing")));
    QTRY_VERIFY(QFile::exists(window_->session()->autosavePath()));
    const auto before = summary(bench);
    const int shown = bench->shownLayer();
    // The crash: the window goes away without closing, the marker stays.
    window_.reset();

    window_ = makeWindow();
    QVERIFY(!window_->session()->recoveryBar()->isVisible());
    window_->session()->startAutosave();
    QToolBar* bar = window_->session()->recoveryBar();
    QTRY_VERIFY(bar->isVisible());
    const QString text = window_->findChild<QLabel*>(QStringLiteral("recoveryLabel"))->text();
    QVERIFY2(text.contains(QStringLiteral("tjoint.pcd")) && text.contains(QStringLiteral("6 layers")),
             qPrintable(text));
    // No modal dialog at start-up.
    QVERIFY(QApplication::activeModalWidget() == nullptr);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("session_recovery.png"));

    QSignalSpy done(window_->session(), &wb::SessionManager::jobFinished);
    QAction* recover = window_->findChild<QAction*>(QStringLiteral("recoverAction"));
    QTest::mouseClick(bar->widgetForAction(recover), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kTimeoutMs);
    QVERIFY(done.at(0).at(0).toBool());
    QVERIFY(!bar->isVisible());
    QVERIFY(summary(window_->workbench()) == before);
    QCOMPARE(window_->workbench()->shownLayer(), shown);
    QVERIFY(!QFile::exists(window_->session()->recoveryPath()));

    // A clean exit removes the autosave and the marker.
    QVERIFY(QFile::exists(window_->session()->autosavePath()));
    const QString autosave = window_->session()->autosavePath(), marker = window_->session()->markerPath();
    window_->close();
    QVERIFY(!QFile::exists(autosave));
    QVERIFY(!QFile::exists(marker));
  }

  void layerTreeAfterThreeApplies() {
    window_->show();  // closed by the clean exit above
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    open(grid_);
    wb::Workbench* bench = window_->workbench();
    QVERIFY(bench->selectStage("pass_through"));
    wb::StagePanel* panel = bench->currentPanel();
    auto applyNow = [&] {
      QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && bench->currentPanel()->isValid(), kTimeoutMs);
      QVERIFY2(bench->apply(), qPrintable(bench->currentPanel()->statusText()));
    };
    panel->setValue("field", "x");
    panel->setValue("min", 5.0);
    panel->setValue("max", 35.0);
    applyNow();
    panel->setValue("field", "y");
    panel->setValue("min", 2.0);
    panel->setValue("max", 18.0);
    applyNow();
    QVERIFY(bench->selectStage("voxel_grid"));
    bench->currentPanel()->setValue("leaf_mm", 2.0);
    applyNow();
    QCOMPARE(int(bench->layers().size()), 4);
    // Hand counts: x in [5, 35] is 31 columns, y in [2, 18] 17 rows of the 41 x 21 grid.
    QCOMPARE(bench->layers()[1].cloud->size(), std::size_t(31 * 21));
    QCOMPARE(bench->layers()[2].cloud->size(), std::size_t(31 * 17));
    QCOMPARE(bench->layerTree()->itemOf(3)->parent(), bench->layerTree()->itemOf(2));
    QTRY_VERIFY_WITH_TIMEOUT(!bench->previewBusy() && !window_->findChild<QLabel*>("previewCounts")->text().isEmpty(),
                             kTimeoutMs);
    wb::test::saveScreenshot(window_->grabWindowImage(), QStringLiteral("layer_tree_three_applies.png"));
  }

 private:
  std::unique_ptr<MainWindow> makeWindow() {
    auto window = std::make_unique<MainWindow>();
    window->setShowErrorDialogs(false);
    window->resize(1500, 950);
    window->show();
    [&] { QVERIFY(QTest::qWaitForWindowExposed(window.get())); }();
    return window;
  }

  void open(const QString& path) {
    QSignalSpy shown(window_.get(), &MainWindow::cloudShown);
    window_->openFile(path);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, kTimeoutMs);
  }

  QJsonObject runCli(const QString& recipe) {
    QProcess cli;
    cli.start(QStringLiteral(WB_CLI_PATH),
              {QStringLiteral("filter"), scan_, QStringLiteral("--recipe"), recipe, QStringLiteral("-o"),
               dir_.filePath(QStringLiteral("cli_out.pcd")), QStringLiteral("--json"), QStringLiteral("-")});
    if (!cli.waitForFinished(kTimeoutMs) || cli.exitCode() != 0) {
      qWarning("%s", cli.readAllStandardError().constData());
      return {};
    }
    return QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
  }

  QTemporaryDir dir_;
  QString scan_, grid_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(SessionTest)
#include "test_session.moc"
