#include "app/gui/session.h"

#include <QAction>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QtConcurrent>
#include <atomic>
#include <cmath>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/language.h"
#include "app/gui/layer_commands.h"
#include "app/gui/main_window.h"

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

const char* colouringName(LayerColouring c) {
  switch (c) {
    case LayerColouring::Height:
      return "height";
    case LayerColouring::Single:
      return "single";
    case LayerColouring::Preview:
      break;
  }
  return "preview";
}

nlohmann::json vec3(const double v[3]) { return nlohmann::json::array({v[0], v[1], v[2]}); }

void readVec3(const nlohmann::json& j, const std::string& key, const std::string& at, double out[3]) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3) throwInput(at, "\"" + key + "\" must be [x, y, z]");
  for (int k = 0; k < 3; ++k) {
    if (!j[key][std::size_t(k)].is_number() || !std::isfinite(j[key][std::size_t(k)].get<double>()))
      throwInput(at, "\"" + key + "\" must hold three finite numbers");
    out[k] = j[key][std::size_t(k)].get<double>();
  }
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

// ---------------------------------------------------------------- the file

nlohmann::json sessionToJson(const SessionData& session, const QString& sessionPath) {
  nlohmann::json layers = nlohmann::json::array();
  for (const SessionLayer& layer : session.layers) {
    Recipe recipe;
    recipe.stages = layer.recipe;
    layers.push_back({{"name", layer.name.toStdString()},
                      {"recipe", recipeToJson(recipe)},
                      {"visible", layer.visible},
                      {"colouring", colouringName(layer.colouring)},
                      {"colour", layer.colour.name().toStdString()},
                      {"point_size_px", layer.pointSize}});
  }
  const QDir dir = QFileInfo(sessionPath).absoluteDir();
  nlohmann::json j = {{"weldbench_session", SessionData::kVersion},
                      {"scan", dir.relativeFilePath(session.scanPath).toStdString()},
                      {"scan_absolute", session.scanPath.toStdString()},
                      {"scan_scale", session.scanScale},
                      {"layers", layers},
                      {"shown_layer", session.shownLayer},
                      {"saved_at", session.savedAt.toStdString()}};
  if (session.hasCamera) {
    const CameraState& c = session.camera;
    j["camera"] = {{"position", vec3(c.position)}, {"focal_point", vec3(c.focalPoint)},
                   {"view_up", vec3(c.viewUp)},    {"view_angle_deg", c.viewAngleDeg},
                   {"parallel", c.parallel},       {"parallel_scale", c.parallelScale}};
  }
  return j;
}

SessionData parseSession(const std::string& text, const QString& sessionPath) {
  const std::string source = sessionPath.toStdString();
  const nlohmann::json j = parseJson(text, source);
  if (!j.is_object() || !j.contains("weldbench_session"))
    throwInput(source, "not a WeldBench session (no \"weldbench_session\" key)");
  if (!j["weldbench_session"].is_number_integer() || j["weldbench_session"].get<int>() != SessionData::kVersion)
    throwInput(source, "unsupported session version " + j["weldbench_session"].dump() + " (expected 1)");
  SessionData s;
  if (!j.contains("scan") || !j["scan"].is_string() || j["scan"].get<std::string>().empty())
    throwInput(source, "missing \"scan\" (the scan's file)");
  // The path beside the session first (the folder may have moved), then the absolute one.
  const QDir dir = QFileInfo(sessionPath).absoluteDir();
  const QString relative = dir.absoluteFilePath(QString::fromStdString(j["scan"].get<std::string>()));
  const QString absolute = j.contains("scan_absolute") && j["scan_absolute"].is_string()
                               ? QString::fromStdString(j["scan_absolute"].get<std::string>())
                               : QString();
  s.scanPath = QFileInfo::exists(relative) || absolute.isEmpty() ? relative : absolute;
  if (!QFileInfo::exists(s.scanPath)) throwInput(source, "the scan " + s.scanPath.toStdString() + " does not exist");
  if (j.contains("scan_scale")) {
    if (!j["scan_scale"].is_number() || !(j["scan_scale"].get<double>() > 0))
      throwInput(source, "\"scan_scale\" must be a number > 0");
    s.scanScale = j["scan_scale"].get<double>();
  }
  if (!j.contains("layers") || !j["layers"].is_array() || j["layers"].empty())
    throwInput(source, "missing \"layers\" (at least the scan)");
  std::size_t n = 0;
  for (const auto& l : j["layers"]) {
    const std::string at = source + ": layer " + std::to_string(++n);
    if (!l.is_object()) throwInput(at, "is not a JSON object");
    SessionLayer layer;
    if (!l.contains("name") || !l["name"].is_string() || l["name"].get<std::string>().empty())
      throwInput(at, "has no \"name\"");
    layer.name = QString::fromStdString(l["name"].get<std::string>());
    if (!l.contains("recipe")) throwInput(at, "has no \"recipe\"");
    layer.recipe = parseRecipe(l["recipe"].dump(), at, builtinStages()).stages;
    if (n == 1 && !layer.recipe.empty()) throwInput(at, "must be the scan itself (a recipe with no stages)");
    if (n > 1 && layer.recipe.empty()) throwInput(at, "has an empty recipe (only the first layer is the scan)");
    if (l.contains("visible")) {
      if (!l["visible"].is_boolean()) throwInput(at, "\"visible\" must be true or false");
      layer.visible = l["visible"].get<bool>();
    }
    if (l.contains("colouring")) {
      const std::string c = l["colouring"].is_string() ? l["colouring"].get<std::string>() : std::string();
      if (c == "preview")
        layer.colouring = LayerColouring::Preview;
      else if (c == "height")
        layer.colouring = LayerColouring::Height;
      else if (c == "single")
        layer.colouring = LayerColouring::Single;
      else
        throwInput(at, "\"colouring\" must be one of preview, height, single");
    }
    if (l.contains("colour")) {
      const QColor colour(QString::fromStdString(l["colour"].is_string() ? l["colour"].get<std::string>() : ""));
      if (!colour.isValid()) throwInput(at, "\"colour\" must be a colour such as \"#e0e0e0\"");
      layer.colour = colour;
    }
    if (l.contains("point_size_px")) {
      if (!l["point_size_px"].is_number() || l["point_size_px"].get<double>() < 1 ||
          l["point_size_px"].get<double>() > 10)
        throwInput(at, "\"point_size_px\" must be in [1, 10]");
      layer.pointSize = l["point_size_px"].get<float>();
    }
    s.layers.push_back(std::move(layer));
  }
  if (j.contains("shown_layer")) {
    if (!j["shown_layer"].is_number_integer() || j["shown_layer"].get<long long>() < 0 ||
        j["shown_layer"].get<long long>() >= static_cast<long long>(s.layers.size()))
      throwInput(source, "\"shown_layer\" must be a layer index in [0, " + std::to_string(s.layers.size() - 1) + "]");
    s.shownLayer = j["shown_layer"].get<int>();
  }
  if (j.contains("camera")) {
    const auto& c = j["camera"];
    const std::string at = source + ": camera";
    if (!c.is_object()) throwInput(at, "is not a JSON object");
    readVec3(c, "position", at, s.camera.position);
    readVec3(c, "focal_point", at, s.camera.focalPoint);
    readVec3(c, "view_up", at, s.camera.viewUp);
    const double dx = s.camera.position[0] - s.camera.focalPoint[0], dy = s.camera.position[1] - s.camera.focalPoint[1],
                 dz = s.camera.position[2] - s.camera.focalPoint[2];
    if (dx * dx + dy * dy + dz * dz <= 0) throwInput(at, "the position equals the focal point");
    if (c.contains("view_angle_deg")) {
      if (!c["view_angle_deg"].is_number() || !(c["view_angle_deg"].get<double>() > 0) ||
          !(c["view_angle_deg"].get<double>() < 180))
        throwInput(at, "\"view_angle_deg\" must be in (0, 180)");
      s.camera.viewAngleDeg = c["view_angle_deg"].get<double>();
    }
    if (c.contains("parallel") && c["parallel"].is_boolean()) s.camera.parallel = c["parallel"].get<bool>();
    if (c.contains("parallel_scale") && c["parallel_scale"].is_number() && c["parallel_scale"].get<double>() > 0)
      s.camera.parallelScale = c["parallel_scale"].get<double>();
    s.hasCamera = true;
  }
  if (j.contains("saved_at") && j["saved_at"].is_string())
    s.savedAt = QString::fromStdString(j["saved_at"].get<std::string>());
  return s;
}

std::vector<CloudPtr> runRecipeSteps(CloudPtr base, const std::vector<RecipeStep>& steps, const std::string& source,
                                     Progress& progress) {
  std::vector<CloudPtr> out;
  CloudPtr current = std::move(base);
  const std::size_t n = steps.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = source + ": stage " + std::to_string(i + 1) + " (" + steps[i].type + ")";
    Recipe one;
    one.stages = {steps[i]};
    SubProgress sub(progress, double(i) / double(n), double(i + 1) / double(n));
    RecipeRun run;
    try {
      run = runRecipe(one, current, builtinStages(), sub);
    } catch (const InputError& e) {
      throwInput(at, e.what());
    }
    // The CLI's wording for the same case (weldbench-cli filter).
    if (!run.cloud || run.cloud->empty()) throwInput(at, "left no points; nothing changed");
    current = run.cloud;
    out.push_back(current);
  }
  return out;
}

// ---------------------------------------------------------------- the manager

// Progress of the running job, read by the GUI thread's timer.
class SessionManager::JobProgress : public Progress {
 public:
  void setProgress(double fraction) override { permille_.store(int(std::clamp(fraction, 0.0, 1.0) * 1000)); }
  bool isCancelled() const override { return cancelled_.load(); }
  void cancel() { cancelled_.store(true); }
  int permille() const { return permille_.load(); }
  QString what;

 private:
  std::atomic<bool> cancelled_{false};
  std::atomic<int> permille_{0};
};

SessionManager::SessionManager(MainWindow* window) : QObject(window), window_(window) {
  setObjectName(QStringLiteral("sessionManager"));
  initPresetResources();
  pool_.setMaxThreadCount(1);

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
  progressTimer_.setInterval(100);
  connect(&progressTimer_, &QTimer::timeout, this, [this] {
    if (job_) progressBar_->setValue(job_->permille());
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

SessionManager::~SessionManager() {
  cancel();
  pool_.waitForDone();
}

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

void SessionManager::cancel() {
  if (job_) job_->cancel();
}

void SessionManager::startJob(const QString& what, std::function<Finish(Progress&)> work) {
  auto progress = std::make_shared<JobProgress>();
  progress->what = what;
  job_ = progress;
  progressBar_->setValue(0);
  progressBar_->show();
  cancelButton_->show();
  progressTimer_.start();
  showMessage(tr("Running %1…").arg(what), false);
  QtConcurrent::run(&pool_, [this, progress, work = std::move(work)] {
    Finish finish;
    QString error;
    bool cancelled = false;
    try {
      finish = work(*progress);
    } catch (const Cancelled&) {
      cancelled = true;
    } catch (const std::bad_alloc&) {
      error = progress->what + QStringLiteral(": not enough memory");
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, progress, finish, error, cancelled] {
          if (job_ == progress) {
            job_.reset();
            progressTimer_.stop();
            progressBar_->hide();
            cancelButton_->hide();
          }
          if (cancelled) {
            showMessage(tr("%1 cancelled; nothing changed.").arg(progress->what), false);
          } else if (!error.isEmpty()) {
            showMessage(error, true);
          } else if (finish) {
            finish();
          }
          emit jobFinished(!cancelled && error.isEmpty());
        },
        Qt::QueuedConnection);
  });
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
    showMessage(tr("%1: wait for %2 to finish (or cancel it).").arg(source, job_->what), true);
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
  Workbench* bench = window_->workbench();
  const int shown = bench->shownLayer();
  if (shown < 0) {
    showMessage(tr("%1: no layer is shown to run the recipe on; open a scan first.").arg(source), true);
    return false;
  }
  const Layer base = bench->layers()[std::size_t(shown)];
  QPointer<Workbench> guard(bench);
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
  s.scanPath = QFileInfo(window_->currentFile()).absoluteFilePath();
  s.scanScale = window_->scanScaled() ? 1000.0 : 1.0;
  for (const Layer& layer : window_->workbench()->layers())
    s.layers.push_back(
        SessionLayer{layer.name, layer.recipe, layer.visible, layer.colouring, layer.colour, layer.pointSize});
  s.shownLayer = std::max(0, window_->workbench()->shownLayer());
  s.hasCamera = true;
  s.camera = window_->view()->camera();
  s.savedAt = QDateTime::currentDateTime().toString(Qt::ISODate);
  return s;
}

bool SessionManager::saveSession(const QString& path) {
  const QString name = QFileInfo(path).fileName();
  if (window_->currentFile().isEmpty() || window_->workbench()->layers().empty()) {
    showMessage(tr("%1: no scan is open; there is no session to save.").arg(name), true);
    return false;
  }
  try {
    writeFileAtomically(path.toStdString(), sessionToJson(currentSession(), path).dump(2) + "\n");
  } catch (const std::exception& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  showMessage(tr("Saved the session to %1").arg(name), false);
  return true;
}

void SessionManager::saveSessionDialog() {
  const QString dir =
      QSettings().value(kLastSessionDirKey, QFileInfo(window_->currentFile()).absolutePath()).toString();
  QString path = QFileDialog::getSaveFileName(window_, tr("Save session"), dir,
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
    showMessage(tr("%1: wait for %2 to finish (or cancel it).").arg(name, job_->what), true);
    return false;
  }
  SessionData session;
  try {
    session = parseSession(readFile(path.toStdString()), path);
  } catch (const std::exception& e) {
    showMessage(tr("%1 The current session stays.").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  QPointer<MainWindow> guard(window_);
  startJob(name, [this, guard, session, path](Progress& progress) -> Finish {
    // The scan, then each layer from the layer whose recipe starts it (most
    // recipes extend another), so shared steps run once.
    SubProgress reading(progress, 0.0, 0.3);
    std::shared_ptr<Cloud> scan = readCloud(session.scanPath.toStdString(), {}, reading);
    if (scan->empty()) throwInput(session.scanPath.toStdString(), "no points");
    if (session.scanScale != 1.0) {
      auto& pts = *scan->points;
      for (auto& p : pts.points) {
        p.x = float(p.x * session.scanScale);
        p.y = float(p.y * session.scanScale);
        p.z = float(p.z * session.scanScale);
      }
    }
    const std::size_t n = session.layers.size();
    std::vector<CloudPtr> clouds(n);
    clouds[0] = scan;
    for (std::size_t i = 1; i < n; ++i) {
      const auto& recipe = session.layers[i].recipe;
      std::size_t from = 0, done = 0;
      for (std::size_t k = 1; k < i; ++k) {
        const auto& r = session.layers[k].recipe;
        if (r.size() > done && r.size() <= recipe.size() &&
            std::equal(r.begin(), r.end(), recipe.begin(), [](const RecipeStep& a, const RecipeStep& b) {
              return a.type == b.type && a.params == b.params;
            }))
          from = k, done = r.size();
      }
      SubProgress sub(progress, 0.3 + 0.6 * double(i - 1) / double(n), 0.3 + 0.6 * double(i) / double(n));
      const std::vector<RecipeStep> rest(recipe.begin() + std::ptrdiff_t(done), recipe.end());
      const std::string at = path.toStdString() + ": layer " + std::to_string(i + 1);
      clouds[i] = rest.empty() ? clouds[from] : runRecipeSteps(clouds[from], rest, at, sub).back();
    }
    progress.checkCancelled();
    LoadedCloud loaded;
    loaded.path = session.scanPath;
    loaded.cloud = scan;
    loaded.geometry = CloudView::prepare(scan);
    return [this, guard, session, path, loaded, clouds] {
      if (!guard) return;
      guard->showLoadedScan(loaded, session.scanScale != 1.0);
      std::vector<Layer> layers;
      for (std::size_t i = 0; i < session.layers.size(); ++i) {
        const SessionLayer& s = session.layers[i];
        layers.push_back(Layer{s.name, clouds[i], s.recipe, s.visible, s.colouring, s.colour, s.pointSize});
      }
      guard->workbench()->restoreLayers(std::move(layers), session.shownLayer);
      if (session.hasCamera) guard->view()->setCamera(session.camera);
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
  connect(window_->undoStack(), &QUndoStack::indexChanged, &autosaveSoon_, qOverload<>(&QTimer::start),
          Qt::UniqueConnection);
  // A recovery file that was neither recovered nor discarded is offered again.
  if (QFile::exists(recoveryPath())) offerRecovery();
}

void SessionManager::offerRecovery() {
  QString what = QFileInfo(recoveryPath()).fileName();
  try {
    const SessionData s = parseSession(readFile(recoveryPath().toStdString()), recoveryPath());
    const QDateTime saved = QDateTime::fromString(s.savedAt, Qt::ISODate);
    what = tr("%1 with %2 layers, saved %3")
               .arg(QFileInfo(s.scanPath).fileName())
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
  if (!autosaving_ || window_->currentFile().isEmpty() || window_->workbench()->layers().empty()) return;
  try {
    writeFileAtomically(autosavePath().toStdString(), sessionToJson(currentSession(), autosavePath()).dump(2) + "\n");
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
