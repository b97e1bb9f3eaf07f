#pragma once
// Recipes and sessions in the GUI (issue 3, items 6 and 7).
//
// Recipes: File > Open recipe… and the Presets menu (the papers' recipes,
// bundled as Qt resources under :/presets from resources/presets/*.json) run
// a recipe on the shown layer on a worker thread, one layer per step, added
// as one undoable command. A bad recipe gives the recipe code's message in
// the status line and changes nothing.
//
// Sessions: a JSON file with the scan's path, every layer as its recipe from
// the scan (re-run on open, with progress), the shown layer and the camera,
// written atomically. The file and the re-running are Qt-free
// (algorithms/recipe/session.h); this is the menu, the job and the autosave. Autosaved every minute and after every
// undoable change into QStandardPaths::AppDataLocation; a marker file says a run is going on, so the next start can
// tell a crash from a clean exit and offers the autosave in a bar at the top of the window (never a modal dialog at
// start-up).
#include <QColor>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/core/progress.h"
#include "algorithms/recipe/recipe.h"
#include "algorithms/recipe/session.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/document.h"
#include "app/gui/workbench.h"
#include "widgets/job_runner.h"
#include "widgets/view/cloud_view.h"

class QAction;
class QLabel;
class QMainWindow;
class QMenu;
class QProgressBar;
class QToolBar;
class QToolButton;

namespace wb {

class SessionManager : public QObject {
  Q_OBJECT

 public:
  static constexpr int kAutosaveIntervalMs = 60000;

  // Its bars and messages go into `window`; it saves `document` (the scan and
  // its layers) with the camera of `view`, and adds a recipe's layers through
  // `bench` (one undoable command).
  SessionManager(QMainWindow* window, Document* document, Workbench* bench, CloudView* view);
  ~SessionManager() override;

  // Puts Open/Save session, Open recipe and Presets into `file` before `before`.
  void addToFileMenu(QMenu* file, QAction* before);
  void retranslate();

  // Runs the recipe file on the shown layer; false when it cannot start
  // (bad file, nothing shown, busy): the reason is in the status line.
  bool openRecipe(const QString& path);
  QMenu* presetsMenu() const { return presetsMenu_; }

  bool saveSession(const QString& path);
  // Validates the file, then loads the scan and re-runs the layers on a
  // worker thread; the current session stays until that has succeeded.
  bool openSession(const QString& path);
  SessionData currentSession() const;

  // Autosave and crash recovery (the application calls this at start-up;
  // tests call it in QStandardPaths' test mode).
  void startAutosave();
  void autosaveNow();
  // A clean exit: removes the autosave and the marker.
  void finishCleanly();
  QString autosavePath() const;
  QString markerPath() const;
  QString recoveryPath() const;
  QToolBar* recoveryBar() const { return recoveryBar_; }

  bool isBusy() const { return jobs_.isBusy(); }
  void cancel();
  // The last message shown in the status line (also for tests).
  QString lastMessage() const { return lastMessage_; }

 signals:
  // A recipe or session job has ended; `ok` false when it failed or was cancelled.
  void jobFinished(bool ok);
  // An opened session's scan, to be shown as if File > Open had loaded it;
  // its layers and camera follow at once (connect directly).
  void scanRestored(const wb::LoadedCloud& scan, bool scaled);

 private:
  using Finish = JobRunner::Finish;
  void showMessage(const QString& text, bool error);
  void startJob(const QString& what, std::function<Finish(Progress&)> work);
  void loadPresets();
  void openRecipeDialog();
  void openSessionDialog();
  void saveSessionDialog();
  void offerRecovery();
  QString dataDir() const;

  QMainWindow* window_;
  Document* document_;
  QPointer<Workbench> bench_;
  CloudView* view_;
  JobRunner jobs_;
  QTimer autosaveTimer_;
  QTimer autosaveSoon_;  // coalesces the autosaves after undoable changes
  bool autosaving_ = false;
  QString lastMessage_;

  QAction* openRecipeAction_ = nullptr;
  QAction* openSessionAction_ = nullptr;
  QAction* saveSessionAction_ = nullptr;
  QMenu* presetsMenu_ = nullptr;
  QProgressBar* progressBar_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
  QToolBar* recoveryBar_ = nullptr;
  QLabel* recoveryLabel_ = nullptr;
  QAction* recoverAction_ = nullptr;
  QAction* discardAction_ = nullptr;
};

}  // namespace wb
