#include "app/gui/session.h"

#include <QAction>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <cmath>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/language.h"
#include "app/gui/layer_commands.h"
#include "widgets/save_path.h"

#ifdef Q_OS_UNIX
#include <cerrno>
#include <csignal>
#endif

// Outside any namespace, as Q_INIT_RESOURCE requires; the presets are
// compiled into this static library (app/gui/CMakeLists.txt).
static void initPresetResources() { Q_INIT_RESOURCE(presets); }

namespace wb {

namespace {

const char* const kLastSessionDirKey = "lastSessionDir";
const char* const kLastRecipeDirKey = "lastRecipeDir";

QString paramTr(const char* text) { return QCoreApplication::translate(WB_PARAM_SCOPE, text); }

// The name apply gives a layer, so that a recipe's chain reads the same.
QString layerName(const std::string& type, std::size_t points) {
  const Stage* stage = builtinStages().find(type);
  return QCoreApplication::translate("wb::Workbench", "%1 (%2 points)")
      .arg(stage ? paramTr(stage->decl().label) : QString::fromStdString(type),
           Language::locale().toString(qulonglong(points)));
}

bool pidAlive(qint64 pid) {
#ifdef Q_OS_UNIX
  if (pid <= 0 || pid == QCoreApplication::applicationPid()) return false;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
#else
  (void)pid;
  return false;  // no cheap check: treat an old marker as a crash
#endif
}

}  // namespace

// ---------------------------------------------------------------- the manager

SessionManager::SessionManager(QMainWindow* window, Document* document, Workbench* bench, CloudView* view)
    : QObject(window), window_(window), document_(document), bench_(bench), view_(view) {
  setObjectName(QStringLiteral("sessionManager"));
  initPresetResources();

  openRecipeAction_ = new QAction(this);
  openRecipeAction_->setObjectName(QStringLiteral("openRecipeAction"));
  connect(openRecipeAction_, &QAction::triggered, this, &SessionManager::openRecipeDialog);
  openSessionAction_ = new QAction(this);
  openSessionAction_->setObjectName(QStringLiteral("openSessionAction"));
  connect(openSessionAction_, &QAction::triggered, this, &SessionManager::openSessionDialog);
  saveSessionAction_ = new QAction(this);
  saveSessionAction_->setObjectName(QStringLiteral("saveSessionAction"));
  saveSessionAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  connect(saveSessionAction_, &QAction::triggered, this, &SessionManager::saveSessionDialog);
  presetsMenu_ = new QMenu(window);
  presetsMenu_->setObjectName(QStringLiteral("presetsMenu"));
  presetsMenu_->setToolTipsVisible(true);  // the descriptions
  loadPresets();

  progressBar_ = new QProgressBar(window);
  progressBar_->setObjectName(QStringLiteral("sessionProgress"));
  progressBar_->setRange(0, 1000);
  progressBar_->setMaximumWidth(200);
  progressBar_->setFormat(QStringLiteral("%p%"));
  progressBar_->hide();
  cancelButton_ = new QToolButton(window);
  cancelButton_->setObjectName(QStringLiteral("cancelSessionJob"));
  cancelButton_->hide();
  connect(cancelButton_, &QToolButton::clicked, this, &SessionManager::cancel);
  window->statusBar()->addPermanentWidget(progressBar_);
  window->statusBar()->addPermanentWidget(cancelButton_);
  connect(&jobs_, &JobRunner::progressChanged, progressBar_, &QProgressBar::setValue);
  connect(&jobs_, &JobRunner::busyChanged, this, [this](bool busy) {
    progressBar_->setVisible(busy);
    cancelButton_->setVisible(busy);
  });
  connect(&jobs_, &JobRunner::finished, this, [this] { emit jobFinished(true); });
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& message) {
    showMessage(message, true);
    emit jobFinished(false);
  });
  connect(&jobs_, &JobRunner::cancelled, this, [this] {
    showMessage(tr("%1 cancelled; nothing changed.").arg(jobs_.what()), false);
    emit jobFinished(false);
  });

  recoveryBar_ = new QToolBar(window);
  recoveryBar_->setObjectName(QStringLiteral("recoveryBar"));
  recoveryBar_->setMovable(false);
  recoveryBar_->setFloatable(false);
  recoveryBar_->setStyleSheet(QStringLiteral("QToolBar#recoveryBar { background: #fff3c4; }"));
  recoveryLabel_ = new QLabel(recoveryBar_);
  recoveryLabel_->setObjectName(QStringLiteral("recoveryLabel"));
  recoveryLabel_->setStyleSheet(QStringLiteral("color: #3a2f00; padding: 0 8px;"));
  recoveryBar_->addWidget(recoveryLabel_);
  recoverAction_ = recoveryBar_->addAction(QString());
  recoverAction_->setObjectName(QStringLiteral("recoverAction"));
  discardAction_ = recoveryBar_->addAction(QString());
  discardAction_->setObjectName(QStringLiteral("discardRecoveryAction"));
  connect(recoverAction_, &QAction::triggered, this, [this] {
    recoveryBar_->hide();
    openSession(recoveryPath());
  });
  connect(discardAction_, &QAction::triggered, this, [this] {
    recoveryBar_->hide();
    QFile::remove(recoveryPath());
    showMessage(tr("The autosaved session was discarded."), false);
  });
  window->addToolBar(Qt::TopToolBarArea, recoveryBar_);
  recoveryBar_->hide();

  autosaveTimer_.setInterval(kAutosaveIntervalMs);
  connect(&autosaveTimer_, &QTimer::timeout, this, &SessionManager::autosaveNow);
  autosaveSoon_.setSingleShot(true);
  autosaveSoon_.setInterval(0);
  connect(&autosaveSoon_, &QTimer::timeout, this, &SessionManager::autosaveNow);
  retranslate();
}

SessionManager::~SessionManager() { jobs_.cancelAndWait(); }

void SessionManager::addToFileMenu(QMenu* file, QAction* before) {
  file->insertAction(before, openSessionAction_);
  file->insertAction(before, saveSessionAction_);
  file->insertSeparator(before);
  file->insertAction(before, openRecipeAction_);
  file->insertMenu(before, presetsMenu_);
}

void SessionManager::retranslate() {
  openRecipeAction_->setText(tr("Open re&cipe…"));
  openRecipeAction_->setToolTip(tr("Runs a recipe file on the shown layer, one new layer per stage"));
  openSessionAction_->setText(tr("Open sess&ion…"));
  saveSessionAction_->setText(tr("Save session…"));
  presetsMenu_->setTitle(tr("&Presets"));
  cancelButton_->setText(tr("Cancel"));
  recoverAction_->setText(tr("Recover"));
  discardAction_->setText(tr("Discard"));
  // Preset names come from the files (English, as written in the papers' recipes).
}

void SessionManager::loadPresets() {
  const QDir dir(QStringLiteral(":/presets"));
  for (const QString& file : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
    const QString path = dir.filePath(file);
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) continue;
    nlohmann::json j;
    try {
      j = parseJson(f.readAll().toStdString(), path.toStdString());
    } catch (const InputError&) {
      // A broken preset is still listed under its file name; opening it says what is wrong.
    }
    QString name = QFileInfo(file).completeBaseName(), description;
    if (j.is_object() && j.contains("name") && j["name"].is_string())
      name = QString::fromStdString(j["name"].get<std::string>());
    if (j.is_object() && j.contains("description") && j["description"].is_string())
      description = QString::fromStdString(j["description"].get<std::string>());
    QAction* action = presetsMenu_->addAction(name);
    action->setObjectName(QStringLiteral("presetAction_") + QFileInfo(file).completeBaseName());
    action->setData(path);
    action->setToolTip(description.isEmpty() ? name : description);
    action->setStatusTip(description);
    connect(action, &QAction::triggered, this, [this, path] { openRecipe(path); });
  }
}

void SessionManager::showMessage(const QString& text, bool error) {
  lastMessage_ = text;
  // Errors stay until the next message; notes go after a while.
  window_->statusBar()->showMessage(text, error ? 0 : 10000);
}

void SessionManager::cancel() { jobs_.cancel(); }

void SessionManager::startJob(const QString& what, std::function<Finish(Progress&)> work) {
  progressBar_->setValue(0);
  showMessage(tr("Running %1…").arg(what), false);
  jobs_.start(what, std::move(work));
}

// ---------------------------------------------------------------- recipes

void SessionManager::openRecipeDialog() {
  const QString dir = QSettings().value(kLastRecipeDirKey).toString();
  const QString path =
      QFileDialog::getOpenFileName(window_, tr("Open recipe"), dir, tr("Recipes (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QSettings().setValue(kLastRecipeDirKey, QFileInfo(path).absolutePath());
  openRecipe(path);
}

bool SessionManager::openRecipe(const QString& path) {
  // A resource path names the preset by its file; a file by its name.
  const QString source = QFileInfo(path).fileName();
  if (isBusy()) {
    showMessage(tr("%1: wait for %2 to finish (or cancel it).").arg(source, jobs_.what()), true);
    return false;
  }
  Recipe recipe;
  try {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throwInput(source.toStdString(), "cannot open the file");
    recipe = parseRecipe(f.readAll().toStdString(), source.toStdString(), builtinStages());
  } catch (const std::exception& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  if (recipe.stages.empty()) {
    showMessage(tr("%1: the recipe has no stages; nothing to run.").arg(source), true);
    return false;
  }
  const int shown = document_->shownLayer();
  if (shown < 0) {
    showMessage(tr("%1: no layer is shown to run the recipe on; open a scan first.").arg(source), true);
    return false;
  }
  const Layer base = document_->layers()[std::size_t(shown)];
  QPointer<Workbench> guard(bench_);
  startJob(source, [this, guard, base, recipe, source](Progress& progress) -> Finish {
    const std::vector<CloudPtr> clouds = runRecipeSteps(base.cloud, recipe.stages, source.toStdString(), progress);
    return [this, guard, base, recipe, source, clouds] {
      if (!guard) return;
      std::vector<Layer> layers;
      std::vector<RecipeStep> chain = base.recipe;
      for (std::size_t k = 0; k < clouds.size(); ++k) {
        chain.push_back(recipe.stages[k]);
        Layer layer;
        layer.cloud = clouds[k];
        layer.recipe = chain;
        layer.name = layerName(recipe.stages[k].type, clouds[k]->size());
        layer.pointSize = base.pointSize;
        layers.push_back(std::move(layer));
      }
      guard->undoStack()->push(new AddLayersCommand(guard, layers, int(guard->layers().size()), source));
      showMessage(tr("Ran %1: %2 stages, %3 points left")
                      .arg(source)
                      .arg(clouds.size())
                      .arg(Language::locale().toString(qulonglong(clouds.back()->size()))),
                  false);
    };
  });
  return true;
}

// ---------------------------------------------------------------- sessions

SessionData SessionManager::currentSession() const {
  SessionData s;
  s.scanPath = QFileInfo(document_->scanPath()).absoluteFilePath().toStdString();
  s.scanScale = document_->scanScaled() ? Document::kMetresToMillimetres : 1.0;
  for (const Layer& layer : document_->layers())
    s.layers.push_back(SessionLayer{layer.name.toStdString(), layer.recipe, layer.visible, layer.colouring,
                                    layer.colour.name().toStdString(), layer.pointSize});
  s.shownLayer = std::max(0, document_->shownLayer());
  s.hasCamera = true;
  s.camera = view_->camera();
  s.savedAt = QDateTime::currentDateTime().toString(Qt::ISODate).toStdString();
  return s;
}

bool SessionManager::saveSession(const QString& path) {
  const QString name = QFileInfo(path).fileName();
  if (document_->scanPath().isEmpty() || document_->layers().empty()) {
    showMessage(tr("%1: no scan is open; there is no session to save.").arg(name), true);
    return false;
  }
  try {
    writeFileAtomically(path.toStdString(), sessionToJson(currentSession(), path.toStdString()).dump(2) + "\n");
  } catch (const std::exception& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  showMessage(tr("Saved the session to %1").arg(name), false);
  return true;
}

void SessionManager::saveSessionDialog() {
  // In the scan's folder, "<scan>_session.wbsession.json" proposed.
  const QString proposed = proposedSavePath(document_->scanPath(), QStringLiteral("session.wbsession.json"));
  QString path = QFileDialog::getSaveFileName(window_, tr("Save session"), proposed,
                                              tr("WeldBench sessions (*.wbsession.json *.json);;All files (*)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".wbsession.json");
  QSettings().setValue(kLastSessionDirKey, QFileInfo(path).absolutePath());
  saveSession(path);
}

void SessionManager::openSessionDialog() {
  const QString dir = QSettings().value(kLastSessionDirKey).toString();
  const QString path = QFileDialog::getOpenFileName(window_, tr("Open session"), dir,
                                                    tr("WeldBench sessions (*.wbsession.json *.json);;All files (*)"));
  if (path.isEmpty()) return;
  QSettings().setValue(kLastSessionDirKey, QFileInfo(path).absolutePath());
  openSession(path);
}

bool SessionManager::openSession(const QString& path) {
  const QString name = QFileInfo(path).fileName();
  if (isBusy()) {
    showMessage(tr("%1: wait for %2 to finish (or cancel it).").arg(name, jobs_.what()), true);
    return false;
  }
  SessionData session;
  try {
    session = parseSession(readFile(path.toStdString()), path.toStdString());
  } catch (const std::exception& e) {
    showMessage(tr("%1 The current session stays.").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  QPointer<Workbench> guard(bench_);
  startJob(name, [this, guard, session, path](Progress& progress) -> Finish {
    SubProgress reading(progress, 0.0, 0.3);
    std::shared_ptr<Cloud> scan = readCloud(session.scanPath, {}, reading);
    if (scan->empty()) throwInput(session.scanPath, "no points");
    if (session.scanScale != 1.0) {
      auto& pts = *scan->points;
      for (auto& p : pts.points) {
        p.x = float(p.x * session.scanScale);
        p.y = float(p.y * session.scanScale);
        p.z = float(p.z * session.scanScale);
      }
    }
    SubProgress layers(progress, 0.3, 0.9);
    const std::vector<CloudPtr> clouds = rerunSessionLayers(scan, session, path.toStdString(), layers);
    LoadedCloud loaded;
    loaded.path = QString::fromStdString(session.scanPath);
    loaded.cloud = scan;
    loaded.geometry = CloudView::prepare(scan);
    return [this, guard, session, path, loaded, clouds] {
      if (!guard) return;
      emit scanRestored(loaded, session.scanScale != 1.0);
      std::vector<Layer> layers;
      for (std::size_t i = 0; i < session.layers.size(); ++i) {
        const SessionLayer& s = session.layers[i];
        layers.push_back(Layer{QString::fromStdString(s.name), clouds[i], s.recipe, s.visible, s.colouring,
                               QColor(QString::fromStdString(s.colour)), s.pointSize});
      }
      guard->restoreLayers(std::move(layers), session.shownLayer);
      if (session.hasCamera) view_->setCamera(session.camera);
      if (path == recoveryPath()) {
        QFile::remove(path);
        autosaveNow();  // the recovered session is the autosave now
      }
      showMessage(tr("Opened the session %1: %2 layers").arg(QFileInfo(path).fileName()).arg(session.layers.size()),
                  false);
    };
  });
  return true;
}

// ---------------------------------------------------------------- autosave

QString SessionManager::dataDir() const { return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation); }
QString SessionManager::autosavePath() const { return dataDir() + QStringLiteral("/autosave.wbsession.json"); }
QString SessionManager::markerPath() const { return dataDir() + QStringLiteral("/autosave.running"); }
QString SessionManager::recoveryPath() const { return dataDir() + QStringLiteral("/recovery.wbsession.json"); }

void SessionManager::startAutosave() {
  QDir().mkpath(dataDir());
  // A marker left by a run that is gone: that run crashed, its autosave is worth offering.
  if (QFile::exists(markerPath())) {
    QFile marker(markerPath());
    const qint64 pid = marker.open(QIODevice::ReadOnly) ? marker.readAll().trimmed().toLongLong() : 0;
    marker.close();
    if (pidAlive(pid)) {
      // Another WeldBench is running and autosaving here; this one leaves its files alone.
      showMessage(tr("Another WeldBench is running; this window does not autosave."), false);
      return;
    }
    if (QFile::exists(autosavePath())) {
      QFile::remove(recoveryPath());
      QFile::rename(autosavePath(), recoveryPath());
    }
  }
  try {
    writeFileAtomically(markerPath().toStdString(), std::to_string(QCoreApplication::applicationPid()) + "\n");
  } catch (const std::exception& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return;
  }
  autosaving_ = true;
  autosaveTimer_.start();
  connect(bench_->undoStack(), &QUndoStack::indexChanged, &autosaveSoon_, qOverload<>(&QTimer::start),
          Qt::UniqueConnection);
  // A recovery file that was neither recovered nor discarded is offered again.
  if (QFile::exists(recoveryPath())) offerRecovery();
}

void SessionManager::offerRecovery() {
  QString what = QFileInfo(recoveryPath()).fileName();
  try {
    const SessionData s = parseSession(readFile(recoveryPath().toStdString()), recoveryPath().toStdString());
    const QDateTime saved = QDateTime::fromString(QString::fromStdString(s.savedAt), Qt::ISODate);
    what = tr("%1 with %2 layers, saved %3")
               .arg(QFileInfo(QString::fromStdString(s.scanPath)).fileName())
               .arg(s.layers.size())
               .arg(Language::locale().toString(saved, QLocale::ShortFormat));
  } catch (const std::exception& e) {
    // Offered all the same: Recover then says what is wrong with it.
    what = QString::fromStdString(e.what());
  }
  recoveryLabel_->setText(
      tr("WeldBench did not exit cleanly last time. Recover the autosaved session (%1)?").arg(what));
  recoveryBar_->show();
}

void SessionManager::autosaveNow() {
  if (!autosaving_ || document_->scanPath().isEmpty() || document_->layers().empty()) return;
  try {
    writeFileAtomically(autosavePath().toStdString(),
                        sessionToJson(currentSession(), autosavePath().toStdString()).dump(2) + "\n");
  } catch (const std::exception& e) {
    showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), true);
  }
}

void SessionManager::finishCleanly() {
  if (!autosaving_) return;
  autosaving_ = false;
  autosaveTimer_.stop();
  autosaveSoon_.stop();
  QFile::remove(autosavePath());
  QFile::remove(markerPath());
}

}  // namespace wb
