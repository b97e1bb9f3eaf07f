#pragma once
// The WeldBench main window: the cloud view in the centre, a scan info panel,
// File / View / Settings / Help menus, loading on a worker thread with a
// progress bar and a Cancel button in the status bar.
#include <QImage>
#include <QMainWindow>
#include <QPointer>
#include <QString>
#include <QStringList>

#include "algorithms/core/cloud.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QFrame;
class QLabel;
class QMenu;
class QMessageBox;
class QProgressBar;
class QPushButton;
class QToolButton;
class QUndoStack;
class QUrl;

namespace wb {

class CloudLoader;
class CloudView;
class Document;
class Workbench;
class ExportDialog;
class FrameDock;
class PlanningPage;
class SessionManager;
struct LoadedCloud;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // File > Export robot program…: the export dialog (created once, non-modal).
  ExportDialog* showExportDialog();
  // Tools > Hand-eye calibration…: the hand-eye page in its own window.
  QWidget* showHandEyePage();
  // Tools > Plan weld paths…: the planning page in its own window, on the shown scan.
  PlanningPage* showPlanningPage();
  // The planning page with the pipe-intersection planner chosen (Tools > Pipe intersection).
  PlanningPage* showSaddlePage();
  // The planning page with the V-groove multi-layer planner chosen (Tools > Groove planning).
  PlanningPage* showVGroovePage();
  // The planning page with the seam matcher chosen (Tools > Match to CAD): an
  // observed seam against a library of CAD model seams.
  PlanningPage* showMatchPage();
  // Tools > Find weld seam in image…: the segmentation network's page in its own window.
  QWidget* showSegmentPage();
  // Tools > Seam from images…: the mono + depth seam page in its own window, offered the frame shown here.
  QWidget* showSeamPage();
  // Tools > User frame from cone blocks…: the UCS page in its own window, offered the loaded scan.
  QWidget* showUcsPage();
  // Tools > T-joint inspection…: the inspection page on the shown scan, in its own window.
  QWidget* showInspectionPage();
  QWidget* showProductionPage();
  static constexpr int kMaxRecentFiles = 8;

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Starts loading a scan; the shown cloud stays until the new one is ready,
  // and stays for good if the file is bad.
  void openFile(const QString& path);
  // What File > Open, Open sample, Recent files and a drop do: when the
  // current scan has layers beyond the scan itself (applied stages, a
  // recipe's results), first asks "Open … and drop the N layers of …?"
  // (Yes/Cancel); Cancel keeps everything. False when the user cancelled.
  bool openFileAsking(const QString& path);
  // File > Open frame… (app/gui/main_window_frame.cpp): a frame's image, cloud or depth image and intrinsics found
  // by name from any of them or their folder (asked for when missing); the frame's organised cloud becomes the scan
  // as File > Open would make it, and its image is shown in the frame dock. A stereo pair (stereo.yaml, left.png,
  // right.png) is shown in the dock only.
  void openFrame(const QString& path);
  FrameDock* frameDock() const { return frameDock_; }
  // The bundled sample T-joint scan (see findSampleScan).
  void openSample();
  // At start-up: opens `scanArgument` when given; otherwise the sample scan,
  // but only on the first start (QSettings "firstStartDone"). Returns true
  // when it started loading something.
  bool openStartupScan(const QString& scanArgument);

  CloudView* view() const { return view_; }
  CloudLoader* loader() const { return loader_; }
  Workbench* workbench() const { return workbench_; }
  QUndoStack* undoStack() const { return undoStack_; }
  // The scan, its file and its scale (app/gui/document.h).
  Document* document() const { return document_; }
  QString currentFile() const;
  // Recipes, presets, sessions, autosave and recovery (app/gui/session.h).
  SessionManager* session() const { return session_; }
  // The shown scan was scaled from metres to millimetres.
  bool scanScaled() const;
  // Shows a scan loaded elsewhere (a session) as if File > Open had loaded it.
  void showLoadedScan(const LoadedCloud& result, bool scaled);

  // The window as the user sees it, with the OpenGL content of the view
  // (QWidget::grab alone does not capture it reliably).
  QImage grabWindowImage();

  // Off for --screenshot runs: no recent-file or language settings are written.
  void setPersistSettings(bool persist) { persistSettings_ = persist; }
  // Help > Quick start opens this (the README, found by findReadme); empty when there is none.
  QUrl quickStartUrl() const;
  // Help > Mouse and keys…: the 3-D view's mouse controls and the window's shortcuts (non-modal).
  QMessageBox* showMouseAndKeys();

  // Off for --screenshot runs: a failed load is only reported by loadFailed.
  void setShowErrorDialogs(bool show) { showErrorDialogs_ = show; }

 signals:
  // A loaded cloud is now shown (after a file load or the metre-to-mm scaling).
  void cloudShown(const QString& path);
  // Loading failed; `message` names the file and the problem. The previous cloud stays.
  void loadFailed(const QString& path, const QString& message);

 protected:
  void changeEvent(QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  enum class PendingJob { File, Scale };

  void createActions();
  void createMenus();
  void createInfoPanel();
  void createStatusBar();
  void createWorkbench();
  void createFrameDock();
  void openFrameDialog();
  void saveRecipeDialog();
  // The question of openFileAsking; true to go on.
  bool confirmDropLayers(const QString& path);
  void retranslateUi();
  void updateInfo();
  void updateRecentMenu();
  void updateWindowTitle();
  void addRecentFile(const QString& path);
  void setLanguage(const QString& code);

  void openDialog();
  void showAbout();
  void scaleToMillimetres();
  void onLoadStarted(const QString& what);
  void onLoaded(const LoadedCloud& result);
  // Shows a loaded scan (scaled: from metres); `newFile` for a file just opened (not a rescaled scan).
  void showScan(const LoadedCloud& result, bool scaled, bool newFile);
  void onLoadFailed(const QString& what, const QString& message);
  void onLoadCancelled(const QString& what);
  void onBusyChanged(bool busy);

  CloudView* view_ = nullptr;
  Document* document_ = nullptr;
  CloudLoader* loader_ = nullptr;
  Workbench* workbench_ = nullptr;
  SessionManager* session_ = nullptr;
  QDockWidget* workbenchDock_ = nullptr;
  FrameDock* frameDock_ = nullptr;
  QUndoStack* undoStack_ = nullptr;
  QMenu* editMenu_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QAction* saveRecipeAction_ = nullptr;
  QAction* saveJobAction_ = nullptr;
  QAction* saveLayerAction_ = nullptr;
  QAction* exportProgramAction_ = nullptr;
  QAction* handEyeAction_ = nullptr;
  QAction* planningAction_ = nullptr;
  QAction* saddleAction_ = nullptr;
  QAction* vgrooveAction_ = nullptr;
  QAction* matchAction_ = nullptr;
  QAction* segmentAction_ = nullptr;
  QWidget* segmentWindow_ = nullptr;
  QAction* seamAction_ = nullptr;
  QWidget* seamWindow_ = nullptr;
  QMenu* toolsMenu_ = nullptr;
  ExportDialog* exportDialog_ = nullptr;
  QWidget* handEyeWindow_ = nullptr;
  PlanningPage* planningWindow_ = nullptr;
  QAction* ucsAction_ = nullptr;
  QWidget* ucsWindow_ = nullptr;
  QAction* inspectionAction_ = nullptr;
  QWidget* inspectionWindow_ = nullptr;
  QAction* productionAction_ = nullptr;
  QWidget* productionWindow_ = nullptr;

  QMenu* fileMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* settingsMenu_ = nullptr;
  QMenu* languageMenu_ = nullptr;
  QMenu* helpMenu_ = nullptr;
  QAction* openAction_ = nullptr;
  QAction* openSampleAction_ = nullptr;
  QAction* quitAction_ = nullptr;
  QAction* fitAction_ = nullptr;
  QAction* topAction_ = nullptr;
  QAction* frontAction_ = nullptr;
  QAction* sideAction_ = nullptr;
  QAction* isometricAction_ = nullptr;
  QAction* aboutAction_ = nullptr;
  QAction* mouseKeysAction_ = nullptr;
  QAction* quickStartAction_ = nullptr;
  QPointer<QMessageBox> mouseKeysBox_;
  QActionGroup* languageGroup_ = nullptr;

  QDockWidget* infoDock_ = nullptr;
  QLabel* fileCaption_ = nullptr;
  QLabel* pointsCaption_ = nullptr;
  QLabel* boundsCaption_ = nullptr;
  QLabel* sizeCaption_ = nullptr;
  QLabel* droppedCaption_ = nullptr;
  QLabel* fileLabel_ = nullptr;
  QLabel* pointCountLabel_ = nullptr;
  QLabel* boundsLabel_ = nullptr;
  QLabel* sizeLabel_ = nullptr;
  QLabel* droppedLabel_ = nullptr;
  QFrame* unitWarning_ = nullptr;
  QLabel* unitWarningLabel_ = nullptr;
  QPushButton* scaleButton_ = nullptr;
  QPushButton* dismissUnitButton_ = nullptr;

  QProgressBar* progressBar_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
  QPointer<QMessageBox> errorBox_;

  QString loadingWhat_;  // the file being loaded, for messages
  PendingJob pendingJob_ = PendingJob::File;
  bool unitWarningDismissed_ = false;
  bool persistSettings_ = true;
  bool showErrorDialogs_ = true;
};

}  // namespace wb
