#include "app/gui/main_window.h"

#include "algorithms/core/error.h"
#include "app/gui/tools/export/export_dialog.h"
#include "app/gui/tools/frame/frame_files.h"
#include "app/gui/tools/handeye/handeye_page.h"
#include "app/gui/tools/inspection/inspection_page.h"
#include "app/gui/tools/planning/planning_page.h"
#include "app/gui/tools/production/production_page.h"
#include "app/gui/tools/seam/seam_page.h"
#include "app/gui/tools/segment/segment_page.h"
#include "app/gui/tools/ucs/ucs_page.h"

#include <vtkVersion.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>
#include <memory>

#include "algorithms/io/cloud_io.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/document.h"
#include "app/gui/gui_setup.h"
#include "app/gui/language.h"
#include "app/gui/layer_tree.h"
#include "app/gui/session.h"
#include "app/gui/workbench.h"
#include "widgets/retranslate.h"
#include "widgets/save_path.h"
#include "widgets/view/cloud_view.h"

namespace wb {

namespace {

const char* const kRecentFilesKey = "recentFiles";
const char* const kLanguageKey = "language";
const char* const kLastDirKey = "lastOpenDir";
const char* const kFirstStartDoneKey = "firstStartDone";

// Extents under this are probably metres, not millimetres (DESIGN §3).
constexpr float kMetreExtent = 5.0f;

// "Point clouds (*.pcd *.ply ...)", from the extensions the reader knows.
QString fileFilter() {
  QStringList patterns;
  for (const std::string& extension : knownCloudExtensions())
    patterns << QStringLiteral("*") + QString::fromStdString(extension);
  return QCoreApplication::translate("wb::MainWindow", "Point clouds (%1);;All files (*)").arg(patterns.join(' '));
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  view_ = new CloudView(this);
  view_->setObjectName(QStringLiteral("cloudView"));
  setCentralWidget(view_);
  document_ = new Document(this);
  loader_ = new CloudLoader(this);
  undoStack_ = new QUndoStack(this);

  createActions();
  // Picked points and distances (CloudView's picking) in the status bar.
  connect(view_, &CloudView::measurementChanged, this, [this](const QString& text) {
    if (text.isEmpty())
      statusBar()->clearMessage();
    else
      statusBar()->showMessage(text);
  });
  createMenus();
  createInfoPanel();
  createStatusBar();
  createWorkbench();
  createFrameDock();
  session_ = new SessionManager(this, document_, workbench_, view_);
  session_->addToFileMenu(fileMenu_, saveRecipeAction_);
  connect(session_, &SessionManager::scanRestored, this, &MainWindow::showLoadedScan);
  setAcceptDrops(true);

  connect(loader_, &CloudLoader::started, this, &MainWindow::onLoadStarted);
  connect(loader_, &CloudLoader::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &CloudLoader::failed, this, &MainWindow::onLoadFailed);
  connect(loader_, &CloudLoader::cancelled, this, &MainWindow::onLoadCancelled);
  connect(loader_, &CloudLoader::busyChanged, this, &MainWindow::onBusyChanged);
  connect(loader_, &CloudLoader::progressChanged, progressBar_, &QProgressBar::setValue);
  // The library's step names ("reading points") are English; they go into the tooltip only.
  connect(loader_, &CloudLoader::stepChanged, progressBar_, &QProgressBar::setToolTip);

  retranslateUi();
  resize(1280, 800);
}

MainWindow::~MainWindow() = default;

QString MainWindow::currentFile() const { return document_->scanPath(); }
bool MainWindow::scanScaled() const { return document_->scanScaled(); }

void MainWindow::createActions() {
  openAction_ = new QAction(this);
  openAction_->setObjectName(QStringLiteral("openAction"));
  openAction_->setShortcut(QKeySequence::Open);
  connect(openAction_, &QAction::triggered, this, &MainWindow::openDialog);

  openSampleAction_ = new QAction(this);
  openSampleAction_->setObjectName(QStringLiteral("openSampleAction"));
  connect(openSampleAction_, &QAction::triggered, this, &MainWindow::openSample);

  quitAction_ = new QAction(this);
  quitAction_->setObjectName(QStringLiteral("quitAction"));
  quitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
  quitAction_->setMenuRole(QAction::QuitRole);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);

  fitAction_ = new QAction(this);
  fitAction_->setObjectName(QStringLiteral("fitAction"));
  fitAction_->setShortcut(QKeySequence(Qt::Key_F));
  connect(fitAction_, &QAction::triggered, view_, &CloudView::fitView);

  struct ViewAction {
    QAction** action;
    const char* name;
    CloudView::Direction direction;
    int key;
  };
  for (const ViewAction& v :
       {ViewAction{&topAction_, "topViewAction", CloudView::Direction::Top, Qt::Key_1},
        ViewAction{&frontAction_, "frontViewAction", CloudView::Direction::Front, Qt::Key_2},
        ViewAction{&sideAction_, "sideViewAction", CloudView::Direction::Side, Qt::Key_3},
        ViewAction{&isometricAction_, "isometricViewAction", CloudView::Direction::Isometric, Qt::Key_4}}) {
    auto* action = new QAction(this);
    action->setObjectName(QLatin1String(v.name));
    action->setShortcut(QKeySequence(Qt::CTRL | v.key));
    const CloudView::Direction direction = v.direction;
    connect(action, &QAction::triggered, view_, [this, direction] { view_->setViewDirection(direction); });
    *v.action = action;
  }

  // Ctrl+Z / Ctrl+Shift+Z on every platform (Ctrl+Y too), whatever the platform's default.
  undoAction_ = undoStack_->createUndoAction(this);
  undoAction_->setObjectName(QStringLiteral("undoAction"));
  undoAction_->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z)});
  redoAction_ = undoStack_->createRedoAction(this);
  redoAction_->setObjectName(QStringLiteral("redoAction"));
  redoAction_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});

  saveRecipeAction_ = new QAction(this);
  saveRecipeAction_->setObjectName(QStringLiteral("saveRecipeAction"));
  connect(saveRecipeAction_, &QAction::triggered, this, &MainWindow::saveRecipeDialog);
  // File > Save job…: the T-joint inspection's settings with the workbench's recipe, for run-job and watch.
  saveJobAction_ = new QAction(this);
  saveJobAction_->setObjectName(QStringLiteral("saveJobAction"));
  connect(saveJobAction_, &QAction::triggered, this, [this] {
    if (auto* page = qobject_cast<InspectionPage*>(showInspectionPage())) page->saveJobDialog();
  });

  // File > Save layer as cloud…: the layer selected in the layer tree.
  saveLayerAction_ = new QAction(this);
  saveLayerAction_->setObjectName(QStringLiteral("saveLayerAction"));
  saveLayerAction_->setEnabled(false);
  connect(saveLayerAction_, &QAction::triggered, this, [this] {
    const int selected = workbench_->layerTree()->currentLayer();
    workbench_->saveLayerDialog(selected >= 0 ? selected : document_->shownLayer());
  });
  connect(document_, &Document::layersChanged, saveLayerAction_,
          [this] { saveLayerAction_->setEnabled(!document_->layers().empty()); });
  exportProgramAction_ = new QAction(this);
  exportProgramAction_->setObjectName(QStringLiteral("exportProgramAction"));
  connect(exportProgramAction_, &QAction::triggered, this, &MainWindow::showExportDialog);
  handEyeAction_ = new QAction(this);
  handEyeAction_->setObjectName(QStringLiteral("handEyeAction"));
  connect(handEyeAction_, &QAction::triggered, this, &MainWindow::showHandEyePage);
  planningAction_ = new QAction(this);
  planningAction_->setObjectName(QStringLiteral("planningAction"));
  connect(planningAction_, &QAction::triggered, this, &MainWindow::showPlanningPage);
  saddleAction_ = new QAction(this);
  saddleAction_->setObjectName(QStringLiteral("saddleAction"));
  connect(saddleAction_, &QAction::triggered, this, &MainWindow::showSaddlePage);
  vgrooveAction_ = new QAction(this);
  vgrooveAction_->setObjectName(QStringLiteral("vgrooveAction"));
  connect(vgrooveAction_, &QAction::triggered, this, &MainWindow::showVGroovePage);
  matchAction_ = new QAction(this);
  matchAction_->setObjectName(QStringLiteral("matchAction"));
  connect(matchAction_, &QAction::triggered, this, &MainWindow::showMatchPage);
  segmentAction_ = new QAction(this);
  segmentAction_->setObjectName(QStringLiteral("segmentAction"));
  connect(segmentAction_, &QAction::triggered, this, &MainWindow::showSegmentPage);
  seamAction_ = new QAction(this);
  seamAction_->setObjectName(QStringLiteral("seamAction"));
  connect(seamAction_, &QAction::triggered, this, &MainWindow::showSeamPage);
  ucsAction_ = new QAction(this);
  ucsAction_->setObjectName(QStringLiteral("ucsAction"));
  connect(ucsAction_, &QAction::triggered, this, &MainWindow::showUcsPage);
  inspectionAction_ = new QAction(this);
  inspectionAction_->setObjectName(QStringLiteral("inspectionAction"));
  connect(inspectionAction_, &QAction::triggered, this, &MainWindow::showInspectionPage);
  productionAction_ = new QAction(this);
  productionAction_->setObjectName(QStringLiteral("productionAction"));
  connect(productionAction_, &QAction::triggered, this, &MainWindow::showProductionPage);

  mouseKeysAction_ = new QAction(this);
  mouseKeysAction_->setObjectName(QStringLiteral("mouseKeysAction"));
  connect(mouseKeysAction_, &QAction::triggered, this, &MainWindow::showMouseAndKeys);
  quickStartAction_ = new QAction(this);
  quickStartAction_->setObjectName(QStringLiteral("quickStartAction"));
  quickStartAction_->setEnabled(!quickStartUrl().isEmpty());
  connect(quickStartAction_, &QAction::triggered, this, [this] { QDesktopServices::openUrl(quickStartUrl()); });

  aboutAction_ = new QAction(this);
  aboutAction_->setObjectName(QStringLiteral("aboutAction"));
  aboutAction_->setMenuRole(QAction::AboutRole);
  connect(aboutAction_, &QAction::triggered, this, &MainWindow::showAbout);

  languageGroup_ = new QActionGroup(this);
  languageGroup_->setExclusive(true);
  for (const QString& code : Language::codes()) {
    // Each language in its own name, never translated.
    auto* action = new QAction(Language::nativeName(code), languageGroup_);
    action->setObjectName(QStringLiteral("languageAction_") + code);
    action->setData(code);
    action->setCheckable(true);
    action->setChecked(code == Language::current());
    connect(action, &QAction::triggered, this, [this, code] { setLanguage(code); });
  }
}

void MainWindow::createMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->setObjectName(QStringLiteral("fileMenu"));
  fileMenu_->addAction(openAction_);
  fileMenu_->addAction(openSampleAction_);
  recentMenu_ = fileMenu_->addMenu(QString());
  recentMenu_->setObjectName(QStringLiteral("recentMenu"));
  fileMenu_->addSeparator();
  fileMenu_->addAction(saveRecipeAction_);
  fileMenu_->addAction(saveJobAction_);
  fileMenu_->addAction(saveLayerAction_);
  fileMenu_->addAction(exportProgramAction_);
  fileMenu_->addSeparator();
  fileMenu_->addAction(quitAction_);

  editMenu_ = menuBar()->addMenu(QString());
  editMenu_->setObjectName(QStringLiteral("editMenu"));
  editMenu_->addAction(undoAction_);
  editMenu_->addAction(redoAction_);

  viewMenu_ = menuBar()->addMenu(QString());
  viewMenu_->setObjectName(QStringLiteral("viewMenu"));
  viewMenu_->addAction(fitAction_);
  viewMenu_->addSeparator();
  viewMenu_->addAction(topAction_);
  viewMenu_->addAction(frontAction_);
  viewMenu_->addAction(sideAction_);
  viewMenu_->addAction(isometricAction_);
  viewMenu_->addSeparator();
  viewMenu_->addActions(view_->viewActions());

  toolsMenu_ = menuBar()->addMenu(QString());
  toolsMenu_->setObjectName(QStringLiteral("toolsMenu"));
  toolsMenu_->addAction(handEyeAction_);
  toolsMenu_->addAction(planningAction_);
  toolsMenu_->addAction(saddleAction_);
  toolsMenu_->addAction(vgrooveAction_);
  toolsMenu_->addAction(matchAction_);
  toolsMenu_->addAction(segmentAction_);
  toolsMenu_->addAction(seamAction_);
  toolsMenu_->addAction(ucsAction_);
  toolsMenu_->addAction(inspectionAction_);
  toolsMenu_->addAction(productionAction_);

  settingsMenu_ = menuBar()->addMenu(QString());
  settingsMenu_->setObjectName(QStringLiteral("settingsMenu"));
  languageMenu_ = settingsMenu_->addMenu(QString());
  languageMenu_->setObjectName(QStringLiteral("languageMenu"));
  languageMenu_->addActions(languageGroup_->actions());

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->setObjectName(QStringLiteral("helpMenu"));
  helpMenu_->addAction(mouseKeysAction_);
  helpMenu_->addAction(quickStartAction_);
  helpMenu_->addSeparator();
  helpMenu_->addAction(aboutAction_);
}

void MainWindow::createInfoPanel() {
  infoDock_ = new QDockWidget(this);
  infoDock_->setObjectName(QStringLiteral("infoDock"));
  infoDock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  auto* panel = new QWidget(infoDock_);
  auto* outer = new QVBoxLayout(panel);
  auto* form = new QFormLayout;
  form->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  auto makeRow = [&](QLabel*& caption, QLabel*& value, const char* name) {
    caption = new QLabel(panel);
    value = new QLabel(panel);
    value->setObjectName(QLatin1String(name));
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(caption, value);
  };
  makeRow(fileCaption_, fileLabel_, "fileLabel");
  makeRow(pointsCaption_, pointCountLabel_, "pointCountLabel");
  makeRow(boundsCaption_, boundsLabel_, "boundsLabel");
  makeRow(sizeCaption_, sizeLabel_, "sizeLabel");
  makeRow(droppedCaption_, droppedLabel_, "droppedLabel");
  fileLabel_->setWordWrap(true);
  sizeLabel_->setWordWrap(true);
  droppedLabel_->setWordWrap(true);
  // Monospaced digits keep the three bound rows aligned.
  boundsLabel_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  outer->addLayout(form);

  // DESIGN §3: a small extent is probably metres; offer the scaling, never do it silently.
  unitWarning_ = new QFrame(panel);
  unitWarning_->setObjectName(QStringLiteral("unitWarning"));
  unitWarning_->setFrameShape(QFrame::StyledPanel);
  unitWarning_->setStyleSheet(
      QStringLiteral("#unitWarning { background: #fff4ce; border: 1px solid #e0b400; border-radius: 4px; }"
                     "#unitWarning QLabel { color: #3d3000; }"));
  auto* warningLayout = new QVBoxLayout(unitWarning_);
  unitWarningLabel_ = new QLabel(unitWarning_);
  unitWarningLabel_->setObjectName(QStringLiteral("unitWarningLabel"));
  unitWarningLabel_->setWordWrap(true);
  warningLayout->addWidget(unitWarningLabel_);
  auto* buttons = new QHBoxLayout;
  scaleButton_ = new QPushButton(unitWarning_);
  scaleButton_->setObjectName(QStringLiteral("scaleButton"));
  dismissUnitButton_ = new QPushButton(unitWarning_);
  dismissUnitButton_->setObjectName(QStringLiteral("dismissUnitButton"));
  buttons->addWidget(scaleButton_);
  buttons->addWidget(dismissUnitButton_);
  buttons->addStretch();
  warningLayout->addLayout(buttons);
  unitWarning_->hide();
  connect(scaleButton_, &QPushButton::clicked, this, &MainWindow::scaleToMillimetres);
  connect(dismissUnitButton_, &QPushButton::clicked, this, [this] {
    unitWarningDismissed_ = true;
    unitWarning_->hide();
  });
  outer->addWidget(unitWarning_);

  // Above the workbench and no taller than its rows (issue 21, item 6): a
  // column of its own on the left took 300 px of a 1024 px wide window from
  // the 3-D view, and mostly showed empty space.
  panel->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  infoDock_->setWidget(panel);
  addDockWidget(Qt::RightDockWidgetArea, infoDock_);
}

void MainWindow::createWorkbench() {
  workbenchDock_ = new QDockWidget(this);
  workbenchDock_->setObjectName(QStringLiteral("workbenchDock"));
  // Not floatable: its float button sat right above the panel's scroll bar, and one click
  // meant for the bar's arrow undocked the panel (issue 21 item 4). It still moves between the sides.
  workbenchDock_->setFeatures(QDockWidget::DockWidgetMovable);
  // The workbench scrolls its stage panel itself, between the stage list and Apply.
  workbench_ = new Workbench(view_, undoStack_, document_, workbenchDock_);
  workbenchDock_->setWidget(workbench_);
  addDockWidget(Qt::RightDockWidgetArea, workbenchDock_);  // under the Scan dock
  connect(workbench_, &Workbench::layerShown, this, [this] { updateInfo(); });
}

void MainWindow::saveRecipeDialog() {
  // In the scan's folder, "<scan>_recipe.json" proposed.
  const QString proposed = proposedSavePath(currentFile(), QStringLiteral("recipe.json"));
  QString path = QFileDialog::getSaveFileName(this, tr("Save recipe"), proposed, tr("Recipes (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  if (workbench_->saveRecipeTo(path))
    statusBar()->showMessage(tr("Saved the recipe to %1").arg(QFileInfo(path).fileName()), 5000);
}

void MainWindow::createStatusBar() {
  progressBar_ = new QProgressBar(this);
  progressBar_->setObjectName(QStringLiteral("loadProgress"));
  progressBar_->setRange(0, 1000);
  progressBar_->setMaximumWidth(220);
  progressBar_->setTextVisible(true);
  progressBar_->setFormat(QStringLiteral("%p%"));
  progressBar_->hide();
  cancelButton_ = new QToolButton(this);
  cancelButton_->setObjectName(QStringLiteral("cancelLoadButton"));
  cancelButton_->hide();
  connect(cancelButton_, &QToolButton::clicked, loader_, &CloudLoader::cancel);
  statusBar()->addPermanentWidget(progressBar_);
  statusBar()->addPermanentWidget(cancelButton_);
}

void MainWindow::retranslateUi() {
  fileMenu_->setTitle(tr("&File"));
  openAction_->setText(tr("&Open…"));
  openSampleAction_->setText(tr("Open &sample"));
  recentMenu_->setTitle(tr("&Recent files"));
  quitAction_->setText(tr("&Quit"));
  saveRecipeAction_->setText(tr("Save &recipe…"));
  saveJobAction_->setText(tr("Save &job…"));
  saveJobAction_->setToolTip(
      tr("The T-joint inspection's settings and this recipe as a production job for "
         "weldbench-cli run-job and watch"));
  saveLayerAction_->setText(tr("Save &layer as cloud…"));
  saveLayerAction_->setToolTip(tr("Writes the selected layer's points with the scan's fields as a PCD or PLY file"));
  exportProgramAction_->setText(tr("&Export robot program…"));
  handEyeAction_->setText(tr("&Hand-eye calibration…"));
  planningAction_->setText(tr("&Plan weld paths…"));
  saddleAction_->setText(tr("Pipe &intersection…"));
  vgrooveAction_->setText(tr("&Groove planning…"));
  matchAction_->setText(tr("&Match to CAD…"));
  segmentAction_->setText(tr("&Find weld seam in image…"));
  segmentAction_->setToolTip(
      tr("The segmentation network on a camera image: the weld's mask, its skeleton and, "
         "with the frame's cloud, the seam's 3-D points"));
  seamAction_->setText(tr("S&eam from images…"));
  seamAction_->setToolTip(
      tr("The seam of a camera frame: edges and edge chains in the image, lifted to 3-D through the frame's "
         "organised cloud, and the B-spline through them"));
  ucsAction_->setText(tr("&User frame from cone blocks…"));
  inspectionAction_->setText(tr("&T-joint inspection…"));
  productionAction_->setText(tr("P&roduction records…"));
  productionAction_->setToolTip(
      tr("Control charts of the inspections a production job recorded: trends, run rules and capability"));
  toolsMenu_->setTitle(tr("&Tools"));
  editMenu_->setTitle(tr("&Edit"));
  workbenchDock_->setWindowTitle(tr("Workbench"));
  viewMenu_->setTitle(tr("&View"));
  fitAction_->setText(tr("&Fit"));
  topAction_->setText(tr("&Top"));
  frontAction_->setText(tr("F&ront"));
  sideAction_->setText(tr("&Side"));
  isometricAction_->setText(tr("&Isometric"));
  settingsMenu_->setTitle(tr("&Settings"));
  languageMenu_->setTitle(tr("&Language"));
  helpMenu_->setTitle(tr("&Help"));
  aboutAction_->setText(tr("&About WeldBench"));
  mouseKeysAction_->setText(tr("&Mouse and keys…"));
  quickStartAction_->setText(tr("&Quick start"));
  quickStartAction_->setToolTip(
      quickStartAction_->isEnabled()
          ? tr("Opens the README: %1").arg(quickStartUrl().toLocalFile())
          : tr("The README is not installed. Looked in:\n%1").arg(readmeCandidates().join('\n')));
  if (session_) session_->retranslate();

  infoDock_->setWindowTitle(tr("Scan"));
  fileCaption_->setText(tr("File:"));
  pointsCaption_->setText(tr("Points:"));
  boundsCaption_->setText(tr("Bounds (mm):"));
  sizeCaption_->setText(tr("Size (mm):"));
  droppedCaption_->setText(tr("Dropped:"));
  scaleButton_->setText(tr("Scale ×1000"));
  dismissUnitButton_->setText(tr("Keep as is"));
  cancelButton_->setText(tr("Cancel"));
  cancelButton_->setToolTip(tr("Stop loading"));
  for (QAction* action : languageGroup_->actions())
    action->setChecked(action->data().toString() == Language::current());
  updateInfo();
  updateRecentMenu();
  updateWindowTitle();
  // The status line follows: a message that came from tr() as it is in the new language, any other (with numbers
  // or file names in it) cleared rather than left in the language before.
  if (!loader_->isBusy()) {
    bool found = false;
    const QString message = retranslated(statusBar()->currentMessage(), &found);
    statusBar()->showMessage(!view_->cloud() ? tr("Open a scan (File > Open…) or drop a file here.")
                                             : (found ? message : QString()));
  }
}

void MainWindow::updateInfo() {
  const QLocale locale = Language::locale();
  const CloudPtr cloud = view_->cloud();
  if (!cloud) {
    fileLabel_->setText(tr("No scan loaded"));
    fileLabel_->setToolTip(QString());
    pointCountLabel_->setText(QStringLiteral("–"));
    pointCountLabel_->setProperty("pointCount", QVariant());
    boundsLabel_->setText(QStringLiteral("–"));
    sizeLabel_->setText(QStringLiteral("–"));
    droppedLabel_->setText(QStringLiteral("–"));
    unitWarning_->hide();
    return;
  }
  const QFileInfo info(currentFile());
  fileLabel_->setText(scanScaled() ? tr("%1 (scaled ×1000)").arg(info.fileName()) : info.fileName());
  fileLabel_->setToolTip(QDir::toNativeSeparators(info.absoluteFilePath()));

  const std::size_t n = view_->pointCount();
  pointCountLabel_->setText(n == 1 ? tr("1 point") : tr("%1 points").arg(locale.toString(qulonglong(n))));
  pointCountLabel_->setProperty("pointCount", qulonglong(n));

  const Bounds b = view_->bounds();
  // Two decimals for millimetres; a cloud in metres needs four to say anything.
  const int decimals = b.extent() < kMetreExtent ? 4 : 2;
  auto num = [&](float v) { return locale.toString(double(v), 'f', decimals); };
  const char* axes[] = {"x", "y", "z"};
  QStringList rows;
  int width = 0;
  for (int k = 0; k < 3; ++k) width = std::max({width, int(num(b.min[k]).size()), int(num(b.max[k]).size())});
  for (int k = 0; k < 3; ++k)
    rows
        << QStringLiteral("%1 %2 … %3").arg(QLatin1String(axes[k])).arg(num(b.min[k]), width).arg(num(b.max[k]), width);
  boundsLabel_->setText(rows.join('\n'));
  const Eigen::Vector3f size = b.max - b.min;
  sizeLabel_->setText(QStringLiteral("%1 × %2 × %3").arg(num(size.x()), num(size.y()), num(size.z())));
  droppedLabel_->setText(cloud->dropped == 0
                             ? tr("no NaN/Inf points")
                             : tr("%1 NaN/Inf points").arg(locale.toString(qulonglong(cloud->dropped))));

  const bool metres = !scanScaled() && b.extent() < kMetreExtent;
  if (metres)
    unitWarningLabel_->setText(tr("The scan is only %1 units across: it is probably in metres. Scale it by 1000 to "
                                  "millimetres?")
                                   .arg(locale.toString(double(b.extent()), 'g', 3)));
  unitWarning_->setVisible(metres && !unitWarningDismissed_);
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList files = QSettings().value(kRecentFilesKey).toStringList();
  int number = 1;
  for (const QString& path : files) {
    const QString label = QStringLiteral("&%1 %2").arg(number++).arg(QFileInfo(path).fileName());
    QAction* action = recentMenu_->addAction(label);
    action->setToolTip(path);
    action->setStatusTip(path);
    connect(action, &QAction::triggered, this, [this, path] { openFileAsking(path); });
  }
  if (files.isEmpty()) {
    recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    return;
  }
  recentMenu_->addSeparator();
  QAction* clear = recentMenu_->addAction(tr("&Clear list"));
  connect(clear, &QAction::triggered, this, [this] {
    if (persistSettings_) QSettings().remove(kRecentFilesKey);
    updateRecentMenu();
  });
}

void MainWindow::updateWindowTitle() {
  if (currentFile().isEmpty())
    setWindowTitle(QStringLiteral("WeldBench"));
  else
    setWindowTitle(tr("%1 — WeldBench").arg(QFileInfo(currentFile()).fileName()));
}

void MainWindow::addRecentFile(const QString& path) {
  if (!persistSettings_) return;
  QSettings settings;
  QStringList files = settings.value(kRecentFilesKey).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue(kRecentFilesKey, files);
  settings.setValue(kLastDirKey, QFileInfo(absolute).absolutePath());
  updateRecentMenu();
}

void MainWindow::setLanguage(const QString& code) {
  if (!Language::apply(code)) {
    statusBar()->showMessage(tr("The translation for %1 is missing.").arg(Language::nativeName(code)), 5000);
    return;
  }
  if (persistSettings_) QSettings().setValue(kLanguageKey, Language::current());
  // Qt sends LanguageChange to every widget; changeEvent retranslates.
}

void MainWindow::openFile(const QString& path) {
  pendingJob_ = PendingJob::File;
  loader_->load(path);
}

bool MainWindow::openFileAsking(const QString& path) {
  if (!confirmDropLayers(path)) {
    statusBar()->showMessage(tr("%1 not opened; the layers of %2 stay.")
                                 .arg(QFileInfo(path).fileName(), QFileInfo(currentFile()).fileName()),
                             10000);
    return false;
  }
  openFile(path);
  return true;
}

bool MainWindow::confirmDropLayers(const QString& path) {
  // Layer 0 is the scan itself; the others would go with it.
  const int dropped = int(document_->layers().size()) - 1;
  if (dropped <= 0) return true;
  const QString opened = QFileInfo(path).fileName(), current = QFileInfo(currentFile()).fileName();
  const QString question =
      dropped == 1
          ? tr("Open %1 and drop the 1 layer of %2?").arg(opened, current)
          : tr("Open %1 and drop the %2 layers of %3?").arg(opened, Language::locale().toString(dropped), current);
  QMessageBox box(QMessageBox::Question, tr("Open another scan"), question, QMessageBox::Yes | QMessageBox::Cancel,
                  this);
  box.setObjectName(QStringLiteral("dropLayersBox"));
  box.setInformativeText(
      tr("Applied stages and recipe results are not kept with the new scan. Save them first "
         "(File > Save layer as cloud…, or a session) to keep them."));
  box.setDefaultButton(QMessageBox::Cancel);
  return box.exec() == QMessageBox::Yes;
}

void MainWindow::openSample() {
  const QString sample = findSampleScan();
  if (sample.isEmpty()) {
    const QString message =
        tr("The sample scan tjoint.pcd is not installed. Looked in:\n%1").arg(sampleScanCandidates().join('\n'));
    onLoadFailed(QStringLiteral("tjoint.pcd"), message);
    return;
  }
  openFileAsking(sample);
}

bool MainWindow::openStartupScan(const QString& scanArgument) {
  QSettings settings;
  const bool firstStart = !settings.value(kFirstStartDoneKey, false).toBool();
  if (persistSettings_) settings.setValue(kFirstStartDoneKey, true);
  if (!scanArgument.isEmpty()) {
    openFile(scanArgument);
    return true;
  }
  if (!firstStart) return false;
  openSample();
  return true;
}

void MainWindow::openDialog() {
  const QString dir = QSettings().value(kLastDirKey).toString();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open scan"), dir, fileFilter());
  if (!path.isEmpty()) openFileAsking(path);
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About WeldBench"),
                     tr("<h3>WeldBench %1</h3><p>A calibration and inspection workbench for robotic welding "
                        "cells.</p><p>Lengths in millimetres, angles in degrees.</p><p>Qt %2, VTK %3</p>")
                         .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion()),
                              QString::fromLatin1(vtkVersion::GetVTKVersion())));
}

QUrl MainWindow::quickStartUrl() const {
  const QString readme = findReadme();
  return readme.isEmpty() ? QUrl() : QUrl::fromLocalFile(readme);
}

QMessageBox* MainWindow::showMouseAndKeys() {
  if (!mouseKeysBox_) {
    mouseKeysBox_ = new QMessageBox(this);
    mouseKeysBox_->setObjectName(QStringLiteral("mouseKeysBox"));
    mouseKeysBox_->setIcon(QMessageBox::NoIcon);
    mouseKeysBox_->setStandardButtons(QMessageBox::Close);
    mouseKeysBox_->setTextFormat(Qt::RichText);
    mouseKeysBox_->setAttribute(Qt::WA_DeleteOnClose);
  }
  // The view's trackball camera (vtkInteractorStyleTrackballCamera) and its point picking (CloudView).
  const std::pair<QString, QString> mouse[] = {
      {tr("Left drag"), tr("Rotate")},
      {tr("Shift + left drag, or middle drag"), tr("Pan")},
      {tr("Right drag, or the wheel"), tr("Zoom")},
      {tr("Ctrl + left drag"), tr("Roll about the viewing direction")},
      {tr("Ctrl + Shift + left drag"), tr("Zoom")},
      {tr("Click a point"), tr("Its coordinates; a second click adds the distance")},
      {tr("Esc"), tr("Clears the picked points")},
  };
  auto row = [](const QString& what, const QString& does) {
    return QStringLiteral("<tr><td style=\"padding-right:16px\"><b>%1</b></td><td>%2</td></tr>")
        .arg(what.toHtmlEscaped(), does.toHtmlEscaped());
  };
  QString html = QStringLiteral("<h3>%1</h3><table>").arg(tr("In the 3-D view").toHtmlEscaped());
  for (const auto& [what, does] : mouse) html += row(what, does);
  html += QStringLiteral("</table><h3>%1</h3><table>").arg(tr("Shortcuts").toHtmlEscaped());
  // The shortcuts as the menus have them now, so the list cannot drift from them.
  std::function<void(const QList<QAction*>&)> addShortcuts = [&](const QList<QAction*>& actions) {
    for (QAction* action : actions) {
      if (action->menu()) {
        addShortcuts(action->menu()->actions());
        continue;
      }
      QStringList keys;
      for (const QKeySequence& key : action->shortcuts()) keys << key.toString(QKeySequence::NativeText);
      if (keys.isEmpty()) continue;
      QString text = action->text();
      text.remove(QRegularExpression(QStringLiteral("\\(&.\\)"))).remove(QLatin1Char('&'));  // also a trailing "(&F)"
      html += row(keys.join(tr(" or ")), text);
    }
  };
  addShortcuts(menuBar()->actions());
  html += QStringLiteral("</table>");
  mouseKeysBox_->setWindowTitle(tr("Mouse and keys"));
  mouseKeysBox_->setText(html);
  mouseKeysBox_->show();
  mouseKeysBox_->raise();
  return mouseKeysBox_;
}

void MainWindow::scaleToMillimetres() {
  const CloudPtr cloud = view_->cloud();
  if (!cloud) return;
  pendingJob_ = PendingJob::Scale;
  unitWarning_->hide();
  loader_->run(currentFile(), [cloud](Progress& progress) -> std::shared_ptr<const Cloud> {
    auto scaled = std::make_shared<Cloud>(*cloud);  // attributes and the dropped count stay
    scaled->points.reset(new pcl::PointCloud<pcl::PointXYZ>(*cloud->points));
    const std::size_t n = scaled->size();
    for (std::size_t i = 0; i < n; ++i) {
      if ((i & 0xfffff) == 0) {
        progress.checkCancelled();
        progress.setProgress(double(i) / double(n));
      }
      auto& p = (*scaled->points)[i];
      p.x *= 1000.0f;
      p.y *= 1000.0f;
      p.z *= 1000.0f;
    }
    return scaled;
  });
}

void MainWindow::onLoadStarted(const QString& what) {
  loadingWhat_ = what;
  statusBar()->showMessage(pendingJob_ == PendingJob::Scale
                               ? tr("Scaling %1 to millimetres…").arg(QFileInfo(what).fileName())
                               : tr("Loading %1…").arg(QFileInfo(what).fileName()));
}

void MainWindow::onLoaded(const LoadedCloud& result) {
  const bool file = pendingJob_ == PendingJob::File;
  showScan(result, !file, file);
}

void MainWindow::showScan(const LoadedCloud& result, bool scaled, bool newFile) {
  if (newFile) {
    unitWarningDismissed_ = false;
    addRecentFile(result.path);
  }
  view_->setGeometry(result.geometry);
  // The workbench follows: one layer "Scan", the undo history cleared.
  document_->setScan(result.path, view_->cloud(), scaled ? Document::kMetresToMillimetres : 1.0);
  updateInfo();
  updateWindowTitle();
  statusBar()->showMessage(tr("Loaded %1 in %2 s")
                               .arg(QFileInfo(result.path).fileName())
                               .arg(Language::locale().toString(result.seconds, 'f', 2)),
                           10000);
  emit cloudShown(result.path);
}

void MainWindow::showLoadedScan(const LoadedCloud& result, bool scaled) {
  pendingJob_ = PendingJob::File;
  showScan(result, scaled, true);
}

void MainWindow::onLoadFailed(const QString& what, const QString& message) {
  const QString name = QFileInfo(what).fileName();
  statusBar()->showMessage(tr("Could not open %1: %2").arg(name, message));
  if (showErrorDialogs_) {
    // Window-modal and not blocking: the event loop (and a running test) goes on.
    // One box, kept and reused: a second error replaces the text of the first.
    if (!errorBox_) {
      errorBox_ = new QMessageBox(QMessageBox::Warning, QString(), QString(), QMessageBox::Ok, this);
      errorBox_->setObjectName(QStringLiteral("loadErrorBox"));
    }
    errorBox_->setWindowTitle(tr("Could not open %1").arg(name));
    errorBox_->setText(tr("Could not open %1.").arg(name));
    errorBox_->setInformativeText(message + QStringLiteral("\n\n") +
                                  (view_->cloud() ? tr("The scan shown before stays open.") : QString()));
    errorBox_->open();
  }
  emit loadFailed(what, message);
}

void MainWindow::onLoadCancelled(const QString& what) {
  statusBar()->showMessage(tr("Loading %1 cancelled").arg(QFileInfo(what).fileName()), 5000);
}

void MainWindow::onBusyChanged(bool busy) {
  progressBar_->setVisible(busy);
  cancelButton_->setVisible(busy);
  if (busy) progressBar_->setValue(0);
}

QImage MainWindow::grabWindowImage() { return grabWithViews(this); }

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QMainWindow::changeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  event->acceptProposedAction();
  // The question (if any) after the drop has ended, not inside it.
  const QString path = urls.first().toLocalFile();
  QMetaObject::invokeMethod(
      this,
      [this, path] {
        if (QFileInfo(path).isDir())
          openFrame(path);  // a folder holding a frame or a stereo pair
        else
          openFileAsking(path);
      },
      Qt::QueuedConnection);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  loader_->cancel();
  session_->finishCleanly();
  QMainWindow::closeEvent(event);
}

}  // namespace wb

namespace wb {

ExportDialog* MainWindow::showExportDialog() {
  if (!exportDialog_) exportDialog_ = new ExportDialog(this);
  exportDialog_->show();
  exportDialog_->raise();
  return exportDialog_;
}

QWidget* MainWindow::showHandEyePage() {
  if (!handEyeWindow_) {
    // A separate top-level window: the technician works with it beside the scan.
    handEyeWindow_ = new HandEyePage(this);
    handEyeWindow_->setWindowFlag(Qt::Window);
    handEyeWindow_->resize(1200, 800);
  }
  handEyeWindow_->setWindowTitle(tr("Hand-eye calibration"));
  handEyeWindow_->show();
  handEyeWindow_->raise();
  return handEyeWindow_;
}

PlanningPage* MainWindow::showSaddlePage() {
  PlanningPage* page = showPlanningPage();
  page->setPlanner(PlanningPage::Planner::Saddle);
  return page;
}

PlanningPage* MainWindow::showVGroovePage() {
  PlanningPage* page = showPlanningPage();
  page->setPlanner(PlanningPage::Planner::VGroove);
  return page;
}

PlanningPage* MainWindow::showMatchPage() {
  PlanningPage* page = showPlanningPage();
  page->setPlanner(PlanningPage::Planner::Match);
  return page;
}

PlanningPage* MainWindow::showPlanningPage() {
  if (!planningWindow_) {
    // Its own window, like the hand-eye page; it plans on the scan shown here and follows it.
    planningWindow_ = new PlanningPage(this);
    planningWindow_->setWindowFlag(Qt::Window);
    planningWindow_->resize(1500, 950);
    planningWindow_->setScan(view_->cloud());  // the shown layer
    connect(document_, &Document::scanChanged, planningWindow_,
            [this] { planningWindow_->setScan(document_->scan()); });
  }
  planningWindow_->setWindowTitle(tr("Weld path planning"));
  planningWindow_->show();
  planningWindow_->raise();
  return planningWindow_;
}

QWidget* MainWindow::showSegmentPage() {
  if (!segmentWindow_) {
    // Its own window beside the scan, like the hand-eye page; it reads its own files.
    auto* page = new SegmentPage(this);
    segmentWindow_ = page;
    page->setWindowFlag(Qt::Window);
    page->resize(1500, 950);
    // A seam drawn here belongs to the cloud it was drawn over.
    connect(this, &MainWindow::cloudShown, this,
            [this] { view_->removeOverlay(QLatin1String(SegmentPage::kSeamOverlay)); });
    // The seam over its frame's cloud here: the cloud opened (as File > Open would) unless it is shown.
    connect(page, &SegmentPage::mainViewRequested, this, [this, page](const QString& cloudPath) {
      const Overlay seam = page->seamOverlay();
      if (QFileInfo(currentFile()) == QFileInfo(cloudPath)) {
        view_->setOverlay(QLatin1String(SegmentPage::kSeamOverlay), seam);
      } else {
        if (!openFileAsking(cloudPath)) return;
        auto once = std::make_shared<QMetaObject::Connection>();
        *once = connect(this, &MainWindow::cloudShown, this, [this, once, seam, cloudPath](const QString& shown) {
          disconnect(*once);
          if (QFileInfo(shown) == QFileInfo(cloudPath))
            view_->setOverlay(QLatin1String(SegmentPage::kSeamOverlay), seam);
        });
      }
      raise();
      activateWindow();
    });
  }
  segmentWindow_->setWindowTitle(tr("Find weld seam in image"));
  segmentWindow_->show();
  segmentWindow_->raise();
  return segmentWindow_;
}

QWidget* MainWindow::showSeamPage() {
  auto* page = qobject_cast<SeamPage*>(seamWindow_);
  if (!page) {
    // Its own window beside the scan, like the segment page; it reads its own files.
    page = new SeamPage(this);
    seamWindow_ = page;
    page->setWindowFlag(Qt::Window);
    page->resize(1500, 950);
    // "Make plan…": the pipe-intersection planner on the frame's cloud with the seam from the images.
    connect(page, &SeamPage::planRequested, this,
            [this, page](const QString&, const std::vector<Eigen::Vector3d>& seam) {
              const SeamPageResult* r = page->result();
              if (!r || !r->cloud) return;
              PlanningPage* planning = showSaddlePage();
              planning->setScan(r->cloud);
              planning->setObservedSeam(seam, QFileInfo(r->imagePath).fileName());
            });
  }
  // Offered the frame shown here, unless the page has a frame of its own or is busy.
  if (page->imageFile().isEmpty() && !page->isRunning() && !currentFile().isEmpty()) {
    try {
      const FrameFiles files = findFrameFiles(currentFile());
      if (!files.isStereo() && !files.image.isEmpty() && QFileInfo(files.cloud) == QFileInfo(currentFile()) &&
          !files.intrinsics.isEmpty()) {
        page->setImageFile(files.image);
        page->setCloudFile(files.cloud);
        page->setIntrinsicsFile(files.intrinsics);
      }
    } catch (const InputError&) {
      // Not a frame: the page starts empty.
    }
  }
  page->setWindowTitle(tr("Seam from images"));
  page->show();
  page->raise();
  return page;
}

QWidget* MainWindow::showUcsPage() {
  if (!ucsWindow_) {
    ucsWindow_ = new UcsPage(this);
    ucsWindow_->setWindowFlag(Qt::Window);
    ucsWindow_->resize(1500, 950);
  }
  static_cast<UcsPage*>(ucsWindow_)->offerLoadedScan(view_->cloud());
  ucsWindow_->setWindowTitle(tr("User frame from cone blocks"));
  ucsWindow_->show();
  ucsWindow_->raise();
  return ucsWindow_;
}

QWidget* MainWindow::showProductionPage() {
  if (!productionWindow_) {
    auto* page = new ProductionPage(this);
    productionWindow_ = page;
    page->setWindowFlag(Qt::Window);
    page->resize(1500, 950);
    // A chart point's report (HTML, JSON or PDF) in the desktop's viewer.
    connect(page, &ProductionPage::reportRequested, this,
            [](const QString& path) { QDesktopServices::openUrl(QUrl::fromLocalFile(path)); });
  }
  productionWindow_->setWindowTitle(tr("Production records"));
  productionWindow_->show();
  productionWindow_->raise();
  return productionWindow_;
}

QWidget* MainWindow::showInspectionPage() {
  auto* page = qobject_cast<InspectionPage*>(inspectionWindow_);
  if (!page) {
    // Its own window beside the scan, like the hand-eye page.
    page = new InspectionPage(this);
    page->setWindowFlag(Qt::Window);
    page->resize(1500, 950);
    inspectionWindow_ = page;
    // A job saved there runs the recipe of the layer shown here first, when it has stages.
    page->setJobRecipeSource(
        [this](const QString& path) { return workbench_->shownRecipeStages() > 0 && workbench_->saveRecipeTo(path); });
  }
  // Opened on the scan shown now (unless the page is busy or has it already).
  const CloudPtr cloud = view_->cloud();
  if (cloud && cloud != page->scan() && !page->isRunning()) page->setScan(cloud, QFileInfo(currentFile()).fileName());
  page->setWindowTitle(tr("T-joint inspection"));
  page->show();
  page->raise();
  return page;
}

}  // namespace wb
