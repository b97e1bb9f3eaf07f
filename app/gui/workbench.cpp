#include "app/gui/workbench.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedLayout>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "app/gui/language.h"
#include "app/gui/layer_tree.h"
#include "widgets/charts/cluster_table.h"
#include "widgets/charts/colour_bar.h"
#include "widgets/charts/histogram_widget.h"
#include "widgets/panel_scroll_area.h"
#include "widgets/params/stage_panel.h"
#include "widgets/save_path.h"
#include "widgets/view/cloud_colours.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/crop_box_widget.h"
#include "widgets/view/model_overlay.h"

namespace wb {

namespace {

QString paramTr(const char* text) { return QCoreApplication::translate(WB_PARAM_SCOPE, text); }

constexpr std::uint8_t kRemovedGrey = 110;

// A mask preview's classes: 0 removed (grey), 1 kept (its base colour).
const ClassColours& maskColours() {
  static const ClassColours colours = [] {
    ClassColours c;
    c.rgb[0] = Rgb8{kRemovedGrey, kRemovedGrey, kRemovedGrey};
    c.base[1] = true;
    return c;
  }();
  return colours;
}

// The views bind to what a parameter is (its role), never to a stage's key.
const std::string& roleKey(const StageDecl& decl, ParamRole role) {
  static const std::string none;
  const ParamDecl* p = decl.findRole(role);
  return p ? p->key : none;
}

// Stages that cut a field to a range (pass-through): the range histogram.
bool isRangeStage(const StageDecl& decl) {
  return decl.findRole(ParamRole::RangeField) && decl.findRole(ParamRole::RangeMin) &&
         decl.findRole(ParamRole::RangeMax);
}

// Stages that fit a model with an inlier threshold (ransac_plane, ransac_line,
// ...): the distance histogram, its threshold, the distance colours.
bool isModelStage(const std::string& type) {
  const Stage* stage = builtinStages().find(type);
  return stage && stage->decl().findRole(ParamRole::InlierThreshold);
}
double inlierThreshold(const StageDecl& decl, const nlohmann::json& params) {
  return params[roleKey(decl, ParamRole::InlierThreshold)].get<double>();
}

// The finite values' range of `field` over the cloud; false when it has none.
bool fieldRange(const Cloud& cloud, const std::string& field, double& lo, double& hi) {
  if (!cloud.hasField(field)) return false;
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double v = cloud.field(field, i);
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return lo <= hi;
}

// A stack as tall as its current page: QStackedLayout takes its tallest
// page's height (heightForWidth included), which stretched a short panel
// over the height of the longest one.
class CurrentPageLayout : public QStackedLayout {
 public:
  using QStackedLayout::QStackedLayout;
  QSize sizeHint() const override { return currentWidget() ? currentWidget()->sizeHint() : QSize(); }
  QSize minimumSize() const override { return currentWidget() ? currentWidget()->minimumSizeHint() : QSize(); }
  bool hasHeightForWidth() const override { return currentWidget() && currentWidget()->hasHeightForWidth(); }
  int heightForWidth(int width) const override { return currentWidget() ? currentWidget()->heightForWidth(width) : -1; }
};

class ApplyCommand : public QUndoCommand {
 public:
  ApplyCommand(Workbench* bench, Layer layer, int at) : bench_(bench), layer_(std::move(layer)), at_(at) {
    setText(QCoreApplication::translate("wb::Workbench", "Apply %1").arg(layer_.name));
  }
  void redo() override { bench_->addLayer(layer_, at_); }
  void undo() override { bench_->removeLayer(at_); }

 private:
  Workbench* bench_;
  Layer layer_;
  int at_;
};

class RenameLayerCommand : public QUndoCommand {
 public:
  RenameLayerCommand(Workbench* bench, int at, QString before, QString after)
      : bench_(bench), at_(at), before_(std::move(before)), after_(std::move(after)) {
    setText(QCoreApplication::translate("wb::LayerTree", "Rename layer %1 to %2").arg(before_, after_));
  }
  void redo() override { bench_->renameLayer(at_, after_); }
  void undo() override { bench_->renameLayer(at_, before_); }

 private:
  Workbench* bench_;
  int at_;
  QString before_, after_;
};

class DeleteLayerCommand : public QUndoCommand {
 public:
  DeleteLayerCommand(Workbench* bench, int at) : bench_(bench), at_(at) {
    setText(QCoreApplication::translate("wb::Workbench", "Delete layer %1").arg(bench->layers()[std::size_t(at)].name));
  }
  void redo() override { layer_ = bench_->removeLayer(at_); }
  void undo() override { bench_->addLayer(layer_, at_); }

 private:
  Workbench* bench_;
  Layer layer_;
  int at_;
};

}  // namespace

struct Workbench::Outcome {
  int generation = 0;
  const Stage* stage = nullptr;
  nlohmann::json params;
  CloudPtr cloud;
  StageResult result;
  // Every preview is one byte a point, coloured by the view through a class
  // table: a mask (0 removed, 1 kept: its base colour, the layer's height
  // colours), a cluster id (clusterClasses) or a distance bin (binClasses).
  // Empty: the height colours (a stage that makes new points shows counts only).
  std::vector<std::uint8_t> classes;
  ClassColours classColours;
  std::shared_ptr<const std::vector<std::uint8_t>> base;  // null when no class is `base`
  bool distanceColours = false;                           // classes = distance bins over [colourLo, colourHi] mm
  double colourLo = 0, colourHi = 0;
  Overlay overlay;                     // the fitted models
  std::vector<ClusterStats> clusters;  // when the result has labels
  double ms = 0;
  QString error;
  bool cancelled = false;
};

Workbench::Workbench(CloudView* view, QUndoStack* undo, Document* document, QWidget* parent, bool persist)
    : QWidget(parent),
      view_(view),
      undo_(undo),
      persist_(persist),
      document_(document),
      layers_(document->layers_),
      shown_(document->shownLayer_) {
  setObjectName(QStringLiteral("workbench"));
  auto* outer = new QVBoxLayout(this);
  stageCombo_ = new QComboBox(this);
  stageCombo_->setObjectName(QStringLiteral("stageCombo"));
  outer->addWidget(stageCombo_);
  // The stage's panel and its preview scroll under the stage list when they
  // outgrow the dock; Apply and the layers below stay in sight (issue 21,
  // item 6: a long panel such as RANSAC's put them below the fold).
  auto* scroll = new PanelScrollArea(this);
  scroll->setObjectName(QStringLiteral("stageScroll"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* scrolled = new QWidget(scroll);
  auto* column = new QVBoxLayout(scrolled);
  column->setContentsMargins(0, 0, 0, 0);
  auto* panelHost = new QWidget(this);
  panels_ = new CurrentPageLayout(panelHost);
  panels_->setContentsMargins(0, 0, 0, 0);
  for (const Stage* stage : builtinStages().all()) {
    stageCombo_->addItem(QString(), QString::fromStdString(stage->decl().type));
    auto* panel = new StagePanel(stage->decl(), panelHost, persist_);
    panels_->addWidget(panel);
    panelList_.push_back(panel);
    connect(panel, &StagePanel::paramsChanged, this, [this, panel] {
      if (panel == currentPanel()) onParamsChanged();
    });
    connect(panel, &StagePanel::paramsInvalid, this, [this] {
      // A stale preview must not land after the error message.
      applyRequest_.reset();
      ++generation_;
      previewJobs_.cancel();
      debounce_.stop();
      pending_ = false;
      countsLabel_->clear();
    });
  }
  column->addWidget(panelHost);

  histogram_ = new HistogramWidget(this);
  column->addWidget(histogram_);
  // The distance histogram shows the band (±HistogramWidget::kZoom × the threshold) unless this is checked.
  showAllDistances_ = new QCheckBox(this);
  showAllDistances_->setObjectName(QStringLiteral("showAllDistances"));
  column->addWidget(showAllDistances_);
  connect(showAllDistances_, &QCheckBox::toggled, histogram_, &HistogramWidget::setShowAll);
  suggestButton_ = new QPushButton(this);
  suggestButton_->setObjectName(QStringLiteral("suggestButton"));
  column->addWidget(suggestButton_);
  countsLabel_ = new QLabel(this);
  countsLabel_->setObjectName(QStringLiteral("previewCounts"));
  countsLabel_->setWordWrap(true);
  column->addWidget(countsLabel_);
  // Issue 21 item 5: a long preview (SOR on millions of points) says so and can be cancelled.
  busyRow_ = new QWidget(this);
  busyRow_->setObjectName(QStringLiteral("previewBusyRow"));
  auto* busyLayout = new QHBoxLayout(busyRow_);
  busyLayout->setContentsMargins(0, 0, 0, 0);
  busyBar_ = new QProgressBar(busyRow_);
  busyBar_->setObjectName(QStringLiteral("previewProgress"));
  busyBar_->setTextVisible(false);
  busyLayout->addWidget(busyBar_, 1);
  cancelPreviewButton_ = new QPushButton(busyRow_);
  cancelPreviewButton_->setObjectName(QStringLiteral("cancelPreviewButton"));
  busyLayout->addWidget(cancelPreviewButton_);
  // Not kept in the layout while hidden: a small window needs the height for the panel (at 1024 x 700 the
  // panel's viewport would drop below 180 px). Only a preview of more than kBusyDelayMs shows it.
  busyRow_->hide();  // pinned above Apply (below), in sight however far the panel is scrolled
  busyDelay_.setSingleShot(true);
  busyDelay_.setInterval(kBusyDelayMs);
  connect(&busyDelay_, &QTimer::timeout, this, [this] {
    if (previewJobs_.isBusy()) busyRow_->show();
  });
  connect(&previewJobs_, &JobRunner::progressChanged, this, [this](int permille) {
    // Busy (no progress known) until the stage reports some.
    if (permille > 0 && busyBar_->maximum() == 0) busyBar_->setRange(0, 1000);
    if (busyBar_->maximum() > 0) busyBar_->setValue(permille);
  });
  connect(&previewJobs_, &JobRunner::busyChanged, this, [this](bool busy) {
    if (!busy) previewEnded();
  });
  connect(cancelPreviewButton_, &QPushButton::clicked, this, &Workbench::cancelPreview);
  colourBar_ = new ColourBar(this);
  colourBar_->hide();
  column->addWidget(colourBar_);
  modelLabel_ = new QLabel(this);
  modelLabel_->setObjectName(QStringLiteral("modelValues"));
  modelLabel_->setWordWrap(true);
  modelLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  modelLabel_->hide();
  column->addWidget(modelLabel_);
  clusterTable_ = new ClusterTable(this);
  clusterTable_->setMaximumHeight(180);
  clusterTable_->hide();
  column->addWidget(clusterTable_);
  connect(clusterTable_, &ClusterTable::clusterActivated, this, &Workbench::highlightCluster);
  column->addStretch(1);  // spare height goes here, not into the panels
  scroll->setWidget(scrolled);
  outer->addWidget(scroll, 3);
  outer->addWidget(busyRow_);
  applyButton_ = new QPushButton(this);
  applyButton_->setObjectName(QStringLiteral("applyButton"));
  outer->addWidget(applyButton_);

  layersCaption_ = new QLabel(this);
  outer->addWidget(layersCaption_);
  layerTree_ = new LayerTree(document_, this);
  connect(layerTree_, &LayerTree::layerSelected, this, &Workbench::selectLayer);
  connect(layerTree_, &LayerTree::visibilityChosen, this, &Workbench::setLayerVisible);
  connect(layerTree_, &LayerTree::colouringChosen, this, &Workbench::setLayerColouring);
  connect(layerTree_, &LayerTree::colourChosen, this, &Workbench::setLayerColour);
  connect(layerTree_, &LayerTree::pointSizeChosen, this, &Workbench::setLayerPointSize);
  connect(layerTree_, &LayerTree::deleteRequested, this, &Workbench::deleteLayer);
  connect(layerTree_, &LayerTree::saveRequested, this, &Workbench::saveLayerDialog);
  connect(layerTree_, &LayerTree::renameRequested, this, [this](int at, const QString& before, const QString& name) {
    undo_->push(new RenameLayerCommand(this, at, before, name));
  });
  outer->addWidget(layerTree_, 1);  // a quarter of the spare height, up to its maximum

  debounce_.setSingleShot(true);
  debounce_.setInterval(kPreviewDelayMs);
  connect(&debounce_, &QTimer::timeout, this, &Workbench::startPreview);
  connect(stageCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    countsLabel_->clear();  // the stage before's counts (issue 21 item 5)
    panels_->setCurrentIndex(index);
    panels_->invalidate();
    showModelDetails();  // the old stage's model, colour bar and clusters go
    updateHistogramValues();
    onParamsChanged();
    showCropBox();
  });
  connect(histogram_, &HistogramWidget::rangeEdited, this, [this](double lo, double hi) {
    StagePanel* panel = currentPanel();
    if (!panel || !isRangeStage(panel->decl())) return;
    // In the order that keeps min <= max after each step (validation refuses
    // a range upside down, even for a moment).
    const std::string &minKey = roleKey(panel->decl(), ParamRole::RangeMin),
                      &maxKey = roleKey(panel->decl(), ParamRole::RangeMax);
    if (lo > panel->params()[maxKey].get<double>()) {
      panel->setValue(maxKey, hi);
      panel->setValue(minKey, lo);
    } else {
      panel->setValue(minKey, lo);
      panel->setValue(maxKey, hi);
    }
  });
  connect(histogram_, &HistogramWidget::thresholdEdited, this, [this](double t) {
    StagePanel* panel = currentPanel();
    if (panel && isModelStage(panel->decl().type))
      panel->setValue(roleKey(panel->decl(), ParamRole::InlierThreshold), t);
  });
  connect(suggestButton_, &QPushButton::clicked, this, &Workbench::suggestThreshold);
  connect(applyButton_, &QPushButton::clicked, this, &Workbench::apply);
  cropBox_ = new CropBoxWidget(view_);
  connect(&saveJobs_, &JobRunner::failed, this, [this](const QString& message) {
    // Window-modal, not blocking: the event loop goes on.
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Could not save %1").arg(QFileInfo(savingPath_).fileName()),
                                tr("Could not save the layer to %1.").arg(QDir::toNativeSeparators(savingPath_)),
                                QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("layerSaveErrorBox"));
    box->setInformativeText(message);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    emit layerSaveFailed(savingPath_, message);
  });
  connect(document_, &Document::scanChanged, this,
          [this] { setScan(document_->scan(), QFileInfo(document_->scanPath()).fileName()); });
  retranslate();
  updateHistogramValues();
  showCropBox();
}

void Workbench::showCropBox() {
  StagePanel* panel = currentPanel();
  cropBox_->setPanel(panel && panel->decl().findRole(ParamRole::BoxPose) ? panel : nullptr);
}

double Workbench::lastPreviewMs() const { return last_ ? last_->ms : -1.0; }

Workbench::~Workbench() { previewJobs_.cancelAndWait(); }

void Workbench::retranslate() {
  const auto stages = builtinStages().all();
  for (int i = 0; i < stageCombo_->count() && i < int(stages.size()); ++i)
    stageCombo_->setItemText(i, paramTr(stages[std::size_t(i)]->decl().label));
  showAllDistances_->setText(tr("Show all distances"));
  showAllDistances_->setToolTip(
      tr("Off: the histogram spans %1 times the threshold on each side of the model, the band itself; the points "
         "beyond are counted above it. On: the histogram spans every distance.")
          .arg(HistogramWidget::kZoom));
  cancelPreviewButton_->setText(tr("Cancel"));
  cancelPreviewButton_->setToolTip(tr("Stops the preview; change a value to run it again."));
  busyBar_->setToolTip(tr("Computing the preview"));
  suggestButton_->setText(tr("Suggest threshold"));
  suggestButton_->setToolTip(
      tr("3 × the robust sigma (1.4826 · MAD) of the distances near the plane, or the valley of the histogram "
         "when it is nearer."));
  applyButton_->setText(tr("Apply (new layer)"));
  applyButton_->setToolTip(tr("Makes a new layer from the kept points; the original layer stays."));
  layersCaption_->setText(tr("Layers"));
  if (last_) showCounts(*last_);
}

void Workbench::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

StagePanel* Workbench::currentPanel() const { return qobject_cast<StagePanel*>(panels_->currentWidget()); }

const Stage* Workbench::currentStage() const {
  StagePanel* panel = currentPanel();
  return panel ? builtinStages().find(panel->decl().type) : nullptr;
}

bool Workbench::selectStage(const std::string& type) {
  const int index = stageCombo_->findData(QString::fromStdString(type));
  if (index < 0) return false;
  stageCombo_->setCurrentIndex(index);
  return true;
}

CloudPtr Workbench::workingCloud() const {
  if (shown_ < 0 || shown_ >= int(layers_.size())) return nullptr;
  return layers_[std::size_t(shown_)].cloud;
}

void Workbench::setScan(CloudPtr cloud, const QString& name) {
  undo_->clear();
  layers_.clear();
  shown_ = -1;
  if (cloud) layers_.push_back(Layer{name, cloud, {}, true});
  // Limits, boxes and thresholds of the scan before (and a suggestion made
  // for it) do not belong to this one (issue 21 item 3).
  for (StagePanel* panel : panelList_) {
    panel->forgetUserValues();
    panel->setStatus(QString());
    if (cloud) applyDataDefaults(panel, *cloud);
  }
  // A new scan frames itself (the main window has shown it already when it read the file).
  if (cloud && view_->cloud() != cloud) view_->setCloud(cloud);
  refreshLayerList();
  if (cloud) showLayer(0);
}

bool Workbench::applyDataDefaults(StagePanel* panel, const Cloud& cloud, bool rangeOnly) {
  const StageDecl& decl = panel->decl();
  nlohmann::json values = nlohmann::json::object();
  const nlohmann::json defaults = decl.defaults();
  const nlohmann::json& p = panel->params();
  auto unlessUserSet = [&](ParamRole role, const nlohmann::json& value) {
    const ParamDecl* param = decl.findRole(role);
    if (param && !panel->userSet(param->key)) values[param->key] = value;
  };
  double lo = 0, hi = 0;
  if (isRangeStage(decl) && fieldRange(cloud, p[roleKey(decl, ParamRole::RangeField)].get<std::string>(), lo, hi)) {
    // Both limits or neither: one end of the data's range beside one of the user's is neither's.
    if (!panel->userSet(roleKey(decl, ParamRole::RangeMin)) && !panel->userSet(roleKey(decl, ParamRole::RangeMax))) {
      values[roleKey(decl, ParamRole::RangeMin)] = lo;
      values[roleKey(decl, ParamRole::RangeMax)] = hi;
    }
  }
  if (!rangeOnly) {
    if (decl.findRole(ParamRole::BoxMin) && decl.findRole(ParamRole::BoxMax) && cloud.size() > 0) {
      const std::string &minKey = roleKey(decl, ParamRole::BoxMin), &maxKey = roleKey(decl, ParamRole::BoxMax),
                        &poseKey = roleKey(decl, ParamRole::BoxPose);
      // The box around the data, in the cloud's frame.
      if (!panel->userSet(minKey) && !panel->userSet(maxKey) && (poseKey.empty() || !panel->userSet(poseKey))) {
        const Bounds b = computeBounds(cloud);
        values[minKey] = {double(b.min.x()), double(b.min.y()), double(b.min.z())};
        values[maxKey] = {double(b.max.x()), double(b.max.y()), double(b.max.z())};
        if (!poseKey.empty()) values[poseKey] = defaults[poseKey];
      }
    }
    if (const ParamDecl* t = decl.findRole(ParamRole::InlierThreshold))
      unlessUserSet(ParamRole::InlierThreshold, defaults[t->key]);
  }
  if (values.empty()) return false;
  panel->setDataDefaults(values);
  return true;
}

void Workbench::showLayer(int index) {
  if (index < 0 || index >= int(layers_.size())) return;
  shown_ = index;
  const Layer& layer = layers_[std::size_t(index)];
  const CloudPtr cloud = layer.cloud;
  // A layer is (a part of) the scan the user is looking at: the camera stays
  // where they put it (issue 21 item 4: every Apply lost "look along the normal").
  if (view_->cloud() != cloud) view_->setCloud(cloud, CloudView::Camera::Keep);
  if (view_->pointSize() != layer.pointSize) view_->setPointSize(layer.pointSize);
  // The view's own height colours (made once, with the points): the base of
  // the mask previews and the Height colouring.
  heightColours_ = view_->heightColours();
  last_.reset();
  countsLabel_->clear();  // the counts were of the layer shown before
  showModelDetails();
  showBaseColours();
  layerTree_->setCurrentLayer(index);
  updateHistogramValues();
  emit layerShown();
  emit document_->layersChanged();
  schedulePreview();
}

void Workbench::refreshLayerList() {
  layerTree_->refresh(layers_, shown_);
  emit document_->layersChanged();
}

void Workbench::showBaseColours() {
  if (shown_ < 0 || !view_->cloud() || view_->cloud() != workingCloud()) return;
  const Layer& layer = layers_[std::size_t(shown_)];
  if (layer.colouring == LayerColouring::Single) {
    std::vector<std::uint8_t> rgb(3 * view_->pointCount());
    for (std::size_t k = 0; k < rgb.size(); k += 3) {
      rgb[k] = std::uint8_t(layer.colour.red());
      rgb[k + 1] = std::uint8_t(layer.colour.green());
      rgb[k + 2] = std::uint8_t(layer.colour.blue());
    }
    view_->setPointColours(rgb);
  } else {
    view_->colourByHeight();  // no upload when the view shows them already (a layer just shown)
  }
}

void Workbench::showPreviewColours(const Outcome& outcome) {
  const std::size_t n = view_->pointCount();
  if (outcome.classes.size() != n) {
    view_->colourByHeight();
    return;
  }
  if (outcome.base && outcome.base->size() == 3 * n)
    view_->setPointClasses(outcome.classes, outcome.classColours, *outcome.base);
  else if (!outcome.base)
    view_->setPointClasses(outcome.classes, outcome.classColours, {});
}

void Workbench::insertLayers(int at, const std::vector<Layer>& layers) {
  if (layers.empty()) return;
  at = std::clamp(at, 0, int(layers_.size()));
  layers_.insert(layers_.begin() + at, layers.begin(), layers.end());
  shown_ = at + int(layers.size()) - 1;
  refreshLayerList();
  showLayer(shown_);
}

void Workbench::removeLayers(int at, int count) {
  for (int k = count - 1; k >= 0; --k)
    if (at + k < int(layers_.size())) layers_.erase(layers_.begin() + at + k);
  const int next = std::min(std::max(at - 1, 0), int(layers_.size()) - 1);
  shown_ = next;
  refreshLayerList();
  if (next >= 0) showLayer(next);
}

void Workbench::restoreLayers(std::vector<Layer> layers, int shown) {
  undo_->clear();
  layers_ = std::move(layers);
  shown_ = layers_.empty() ? -1 : std::clamp(shown, 0, int(layers_.size()) - 1);
  refreshLayerList();
  if (shown_ >= 0) showLayer(shown_);
}

void Workbench::deleteLayer(int at) {
  // The scan (layer 0) stays: every recipe starts from it.
  if (at > 0 && at < int(layers_.size())) undo_->push(new DeleteLayerCommand(this, at));
}

void Workbench::selectLayer(int at) {
  if (at < 0 || at >= int(layers_.size())) return;
  if (layers_[std::size_t(at)].visible && at != shown_) showLayer(at);
}

void Workbench::setLayerVisible(int at, bool visible) {
  if (at < 0 || at >= int(layers_.size())) return;
  Layer& layer = layers_[std::size_t(at)];
  if (visible == layer.visible) return;
  layer.visible = visible;
  if (visible) {
    showLayer(at);
  } else if (at == shown_) {
    // The nearest visible layer below, else above; none: an empty view.
    int next = -1;
    for (int k = at - 1; k >= 0 && next < 0; --k)
      if (layers_[std::size_t(k)].visible) next = k;
    for (int k = at + 1; k < int(layers_.size()) && next < 0; ++k)
      if (layers_[std::size_t(k)].visible) next = k;
    if (next >= 0) {
      showLayer(next);
    } else {
      shown_ = -1;
      view_->setCloud(nullptr);
      layerTree_->setCurrentLayer(-1);
      emit layerShown();
    }
  }
  refreshLayerList();
}

void Workbench::setLayerColouring(int at, LayerColouring colouring) {
  if (at < 0 || at >= int(layers_.size())) return;
  layers_[std::size_t(at)].colouring = colouring;
  if (at != shown_) return;
  if (colouring == LayerColouring::Preview) {
    schedulePreview();
  } else {
    showBaseColours();
  }
}

void Workbench::setLayerColour(int at, const QColor& colour) {
  if (at < 0 || at >= int(layers_.size()) || !colour.isValid()) return;
  layers_[std::size_t(at)].colour = colour;
  if (at == shown_ && layers_[std::size_t(at)].colouring == LayerColouring::Single) showBaseColours();
  refreshLayerList();
}

void Workbench::setLayerPointSize(int at, float pixels) {
  if (at < 0 || at >= int(layers_.size())) return;
  layers_[std::size_t(at)].pointSize = pixels;
  if (at == shown_) view_->setPointSize(pixels);
}

void Workbench::addLayer(const Layer& layer, int at) {
  at = std::clamp(at, 0, int(layers_.size()));
  layers_.insert(layers_.begin() + at, layer);
  shown_ = at;
  refreshLayerList();
  showLayer(at);
}

Layer Workbench::removeLayer(int at) {
  Layer removed = layers_[std::size_t(at)];
  layers_.erase(layers_.begin() + at);
  const int next = std::min(std::max(at - 1, 0), int(layers_.size()) - 1);
  shown_ = next;
  refreshLayerList();
  if (next >= 0) showLayer(next);
  return removed;
}

void Workbench::renameLayer(int at, const QString& name) {
  if (at < 0 || at >= int(layers_.size()) || name.trimmed().isEmpty()) return;
  layers_[std::size_t(at)].name = name.trimmed();
  refreshLayerList();
}

void Workbench::onParamsChanged() {
  StagePanel* panel = currentPanel();
  if (!panel) return;
  const nlohmann::json& p = panel->params();
  const StageDecl& decl = panel->decl();
  if (applyRequest_ && (applyRequest_->panel != panel || applyRequest_->params != p)) {
    applyRequest_->panel->setStatus(QString());  // Apply was clicked for other values
    applyRequest_.reset();
  }
  if (isRangeStage(decl)) {
    if (QString::fromStdString(p[roleKey(decl, ParamRole::RangeField)].get<std::string>()) != histogramField_) {
      updateHistogramValues();
      // Another field: its limits start at its data's range, unless the same change set them (a preset).
      const CloudPtr cloud = workingCloud();
      if (cloud && applyDataDefaults(panel, *cloud, true)) return;  // that change came back here
    }
    histogram_->setRange(p[roleKey(decl, ParamRole::RangeMin)].get<double>(),
                         p[roleKey(decl, ParamRole::RangeMax)].get<double>());
  } else if (isModelStage(decl.type)) {
    histogram_->setThreshold(inlierThreshold(decl, p));
  }
  schedulePreview();
}

void Workbench::updateHistogramValues() {
  StagePanel* panel = currentPanel();
  const CloudPtr cloud = workingCloud();
  const std::string type = panel ? panel->decl().type : std::string();
  const bool pass = panel && isRangeStage(panel->decl()), ransac = isModelStage(type);
  histogram_->setVisible(pass || ransac);
  suggestButton_->setVisible(ransac);
  showAllDistances_->setVisible(ransac);
  histogramField_.clear();
  if (!cloud || !(pass || ransac)) return;
  if (pass) {
    QStringList fields;
    for (const std::string& name : cloud->fieldNames()) fields << QString::fromStdString(name);
    const StageDecl& decl = panel->decl();
    const std::string& fieldKey = roleKey(decl, ParamRole::RangeField);
    const std::string &minKey = roleKey(decl, ParamRole::RangeMin), &maxKey = roleKey(decl, ParamRole::RangeMax);
    panel->setSuggestions(fieldKey, fields);
    const std::string field = panel->params()[fieldKey].get<std::string>();
    std::vector<float> values;
    if (cloud->hasField(field)) {
      values.resize(cloud->size());
      for (std::size_t i = 0; i < cloud->size(); ++i) values[i] = cloud->field(field, i);
    }
    histogramField_ = QString::fromStdString(field);
    histogram_->setValues(std::move(values), HistogramWidget::Mode::Range);
    histogram_->setRange(panel->params()[minKey].get<double>(), panel->params()[maxKey].get<double>());
    // The sliders span the field's range, not the declared ±1e6 mm.
    if (!histogram_->bins().empty()) {
      panel->setSliderRange(minKey, histogram_->axisMin(), histogram_->axisMax());
      panel->setSliderRange(maxKey, histogram_->axisMin(), histogram_->axisMax());
    }
  } else {
    histogram_->setThreshold(inlierThreshold(panel->decl(), panel->params()));
    histogram_->setValues(last_ && last_->stage == currentStage() ? last_->result.scalar : std::vector<float>(),
                          HistogramWidget::Mode::Threshold);
  }
}

void Workbench::schedulePreview() {
  if (!workingCloud() || !currentPanel()) return;
  pending_ = true;
  debounce_.start();
}

void Workbench::startPreview() {
  pending_ = false;
  StagePanel* panel = currentPanel();
  const Stage* stage = currentStage();
  const CloudPtr cloud = workingCloud();
  if (!panel || !stage || !cloud || !panel->isValid()) return;
  // A newer request makes the running one stale: starting it cancels that one.
  auto outcome = std::make_shared<Outcome>();
  outcome->generation = ++generation_;
  outcome->stage = stage;
  outcome->params = panel->params();
  outcome->cloud = cloud;
  auto height = heightColours_;
  // The counts shown are of the values before: greyed until the new ones come.
  countsLabel_->setEnabled(false);
  busyBar_->setRange(0, 0);
  busyDelay_.start();
  previewJobs_.start(QString(), [this, outcome, height](Progress& progress) -> JobRunner::Finish {
    QElapsedTimer timer;
    timer.start();
    try {
      const InputPoints input(*outcome->cloud);
      outcome->result = outcome->stage->preview(input, outcome->params, progress);
      outcome->ms = double(timer.nsecsElapsed()) * 1e-6;
      const StageResult& r = outcome->result;
      const std::size_t n = outcome->cloud->size();
      if (r.produced || r.preview_only || !height || height->size() != 3 * n) {
        // New points (voxel centroids): counts only, the height colours stay.
      } else if (!r.labels.empty() && r.labels.size() == n) {
        outcome->classes = clusterClasses(r.labels);
        outcome->classColours = clusterClassColours(Rgb8{kRemovedGrey, kRemovedGrey, kRemovedGrey});
      } else if (isModelStage(outcome->stage->decl().type) && r.scalar.size() == n) {
        // Signed distances over [-3t, 3t] through the height colour map;
        // unsigned ones (lines, circles) over [0, 3t].
        const double t = inlierThreshold(outcome->stage->decl(), outcome->params);
        const bool signedDistance = std::any_of(r.scalar.begin(), r.scalar.end(), [](float d) { return d < 0; });
        const double lo = signedDistance ? -3 * t : 0, hi = 3 * t;
        outcome->distanceColours = true;
        outcome->colourLo = lo;
        outcome->colourHi = hi;
        outcome->classes = binClasses(r.scalar, lo, hi);
        outcome->classColours = heightBinColours();
      } else {
        outcome->classes.assign(n, 0);
        for (int i : r.kept) outcome->classes[std::size_t(i)] = 1;
        outcome->classColours = maskColours();
        outcome->base = height;
      }
      if (!r.produced && !r.preview_only) {
        if (isModelStage(outcome->stage->decl().type))
          outcome->overlay = modelOverlay(*outcome->cloud, r, inlierThreshold(outcome->stage->decl(), outcome->params));
        if (r.labels.size() == n) outcome->clusters = clusterStats(*outcome->cloud, r.labels);
      }
    } catch (const Cancelled&) {
      outcome->cancelled = true;
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    }
    if (outcome->cancelled || !outcome->error.isEmpty() || !outcome->result.preview_only)
      return [this, outcome] { onPreviewDone(outcome); };
    // The counts are shown now; the new points (voxel centroids), which only
    // apply needs, are made behind them in this job, cancelled by a newer preview.
    QMetaObject::invokeMethod(
        this, [this, outcome] { onPreviewDone(outcome); }, Qt::QueuedConnection);
    auto made = std::make_shared<StageResult>();
    QString error;
    try {
      *made = outcome->stage->run(InputPoints(*outcome->cloud), outcome->params, progress);
    } catch (const Cancelled&) {
      made.reset();
    } catch (const std::exception& e) {
      made.reset();
      error = QString::fromStdString(e.what());
    }
    return [this, outcome, made, error] { onPointsMade(outcome, made, error); };
  });
}

void Workbench::cancelPreview() {
  if (!previewJobs_.isBusy()) return;
  ++generation_;  // whatever the job still delivers is dropped
  previewJobs_.cancel();
  debounce_.stop();
  pending_ = false;
  last_.reset();
  applyRequest_.reset();  // an Apply clicked while it ran waited for this preview
  busyRow_->hide();
  countsLabel_->setEnabled(true);
  countsLabel_->setText(tr("Preview cancelled; change a value to run it again."));
}

void Workbench::previewEnded() {
  busyDelay_.stop();
  busyRow_->hide();
  countsLabel_->setEnabled(true);
}

void Workbench::onPointsMade(std::shared_ptr<Outcome> outcome, std::shared_ptr<StageResult> made,
                             const QString& error) {
  if (outcome != last_) return;  // a newer preview (or none) is shown
  if (!error.isEmpty()) {
    applyRequest_.reset();
    if (StagePanel* panel = currentPanel()) panel->setStatus(error, true);
    return;
  }
  if (!made) return;
  made->diagnostics["preview_ms"] = outcome->ms;
  outcome->result = std::move(*made);  // apply now has the points
  applyIfRequested();
  emit previewFinished();
}

void Workbench::applyIfRequested() {
  if (!applyRequest_ || previewBusy()) return;  // a preview_only result: the points are still being made
  const ApplyRequest request = *applyRequest_;
  applyRequest_.reset();
  request.panel->setStatus(QString());
  // Only for what was on the panel when Apply was clicked.
  if (request.panel == currentPanel() && request.cloud == workingCloud() && request.params == request.panel->params())
    apply();
}

// The preview's counts and time, in the UI language and its locale (again after a language change).
void Workbench::showCounts(const Outcome& o) {
  const Outcome* outcome = &o;
  const StageResult& r = outcome->result;
  const QLocale locale = Language::locale();
  auto num = [&](std::size_t v) { return locale.toString(qulonglong(v)); };
  const std::size_t n = outcome->cloud->size(), out = r.pointsOut();
  const QString time = tr("%1 ms").arg(locale.toString(outcome->ms, 'f', 1));
  QString text;
  countsLabel_->setProperty("kept", qulonglong(out));
  const bool makesPoints = r.produced || r.preview_only;
  countsLabel_->setProperty("removed", makesPoints ? QVariant() : QVariant(qulonglong(n - out)));
  countsLabel_->setProperty("inliers", QVariant());
  countsLabel_->setProperty("clusters", QVariant());
  const std::string type = outcome->stage->decl().type;
  countsLabel_->setProperty("models", QVariant());
  if (isModelStage(type)) {
    const std::size_t outliers = r.diagnostics.value("outliers", std::size_t(0));
    countsLabel_->setProperty("inliers", qulonglong(n - outliers));
    text = tr("Inliers %1, outliers %2; keeps %3").arg(num(n - outliers), num(outliers), num(out));
    if (r.model.contains("models")) {
      const std::size_t models = r.model["models"].size();
      countsLabel_->setProperty("models", qulonglong(models));
      if (r.labels.size() == n) text += tr("; %n model(s)", "", int(models));
    }
  } else if (r.diagnostics.contains("count")) {
    const std::size_t clusters = r.diagnostics["count"].get<std::size_t>();
    countsLabel_->setProperty("clusters", qulonglong(clusters));
    text = tr("%1 clusters, %2 points in them, %3 unassigned").arg(num(clusters), num(out), num(n - out));
  } else if (makesPoints) {
    text = tr("%1 points in, %2 out").arg(num(n), num(out));
  } else {
    text = tr("Kept %1, removed %2").arg(num(out), num(n - out));
  }
  countsLabel_->setText(text + QStringLiteral(" · ") + time);
  countsLabel_->setEnabled(true);
}

void Workbench::onPreviewDone(std::shared_ptr<Outcome> outcome) {
  if (outcome->cancelled || outcome->generation != generation_) return;
  StagePanel* panel = currentPanel();
  if (!panel || outcome->stage != currentStage() || outcome->cloud != workingCloud()) return;
  if (!outcome->error.isEmpty()) {
    applyRequest_.reset();
    last_.reset();
    countsLabel_->clear();
    panel->setStatus(outcome->error, true);
    showModelDetails();
    showBaseColours();
    emit previewFinished();
    return;
  }
  last_ = outcome;
  showCounts(*outcome);
  const std::size_t out = outcome->result.pointsOut();
  // Clear only an old error: a note such as the threshold suggestion stays.
  if (out == 0)
    panel->setStatus(tr("The result is empty: no point is kept with these values."), true);
  else if (panel->property("statusIsError").toBool() || panel->statusText().isEmpty())
    panel->setStatus(QString());
  const bool previewColours = layers_[std::size_t(shown_)].colouring == LayerColouring::Preview;
  if (previewColours && view_->cloud() == outcome->cloud) showPreviewColours(*outcome);
  showModelDetails();
  if (isModelStage(outcome->stage->decl().type)) updateHistogramValues();
  applyIfRequested();
  emit previewFinished();
}

void Workbench::suggestThreshold() {
  StagePanel* panel = currentPanel();
  if (!panel || !isModelStage(panel->decl().type)) return;
  if (!last_ || last_->result.scalar.empty()) {
    panel->setStatus(tr("Run a preview first: the suggestion needs the distances to a model."), true);
    return;
  }
  const ThresholdSuggestion s = wb::suggestThreshold(last_->result.scalar);
  if (!s.valid) {
    panel->setStatus(tr("No suggestion: the distances show no noise level (too few points near the model)."), true);
    return;
  }
  panel->setValue(roleKey(panel->decl(), ParamRole::InlierThreshold), s.threshold);
  const QLocale locale = Language::locale();
  panel->setStatus(s.valley > 0 ? tr("Suggested %1 mm (noise sigma %2 mm, valley at %3 mm)")
                                      .arg(locale.toString(s.threshold, 'f', 3), locale.toString(s.sigma, 'f', 3),
                                           locale.toString(s.valley, 'f', 3))
                                : tr("Suggested %1 mm (3 × noise sigma %2 mm)")
                                      .arg(locale.toString(s.threshold, 'f', 3), locale.toString(s.sigma, 'f', 3)));
}

void Workbench::showModelDetails() {
  // The newest preview of the current stage on the shown layer, else nothing.
  const Outcome* o = last_ && last_->stage == currentStage() && last_->cloud == workingCloud() ? last_.get() : nullptr;
  if (o && o->distanceColours) {
    colourBar_->setTitle(tr("Distance to the model"));
    colourBar_->setRange(o->colourLo, o->colourHi, tr("mm"));
  }
  colourBar_->setVisible(o && o->distanceColours);
  const QString models = o ? describeModels(o->result.model) : QString();
  modelLabel_->setText(models);
  modelLabel_->setVisible(!models.isEmpty());
  clusterTable_->setClusters(o ? o->clusters : std::vector<ClusterStats>());
  clusterTable_->setVisible(o && !o->clusters.empty());
  // View > Look along the model normal needs a fitted plane.
  std::optional<Eigen::Vector3d> normal;
  if (o && o->result.model.contains("plane")) {
    const auto& plane = o->result.model["plane"];
    normal = Eigen::Vector3d(plane[0].get<double>(), plane[1].get<double>(), plane[2].get<double>());
  }
  view_->setModelNormal(normal);
  if (o && !o->overlay.empty())
    view_->setOverlay(QString::fromLatin1(kModelOverlay), o->overlay);
  else if (view_->overlayNames().contains(QString::fromLatin1(kModelOverlay)))
    view_->removeOverlay(QString::fromLatin1(kModelOverlay));
}

void Workbench::highlightCluster(int id) {
  if (!last_ || last_->cloud != view_->cloud() || last_->classes.size() != view_->pointCount()) return;
  const std::vector<int>& labels = last_->result.labels;
  if (id < 0 || labels.size() != view_->pointCount()) {
    showPreviewColours(*last_);
    return;
  }
  // The chosen cluster (class 1) in its colour, everything else (class 0) a
  // grey darker than the removed points'.
  std::vector<std::uint8_t> classes(labels.size());
  for (std::size_t k = 0; k < labels.size(); ++k) classes[k] = labels[k] == id ? 1 : 0;
  ClassColours colours;
  colours.rgb[0] = Rgb8{80, 80, 80};
  colours.rgb[1] = clusterRgb(id);
  view_->setPointClasses(classes, colours, {});
}

bool Workbench::apply() {
  StagePanel* panel = currentPanel();
  if (!panel) return false;
  if (!panel->isValid()) return false;  // the status line already says why
  if (previewBusy() && !previewJobs_.isCancelling()) {
    // The preview of these values is on its way (the counts shown may be the
    // previous values'): apply when it lands instead of refusing the click.
    applyRequest_ = ApplyRequest{panel, workingCloud(), panel->params()};
    panel->setStatus(tr("Applying as soon as the preview is ready…"));
    return false;
  }
  if (!last_ || last_->result.preview_only || last_->cloud != workingCloud() || last_->stage != currentStage() ||
      last_->params != panel->params()) {
    panel->setStatus(tr("The preview is not ready yet; apply again when the counts are shown."), true);
    return false;
  }
  const StageResult& r = last_->result;
  if (r.pointsOut() == 0) {
    panel->setStatus(tr("The result is empty: nothing to apply."), true);
    return false;
  }
  const Layer& base = layers_[std::size_t(shown_)];
  Layer layer;
  layer.cloud = r.produced ? CloudPtr(r.produced) : CloudPtr(last_->cloud->subset(r.kept));
  layer.recipe = base.recipe;
  layer.recipe.push_back(RecipeStep{panel->decl().type, panel->params()});
  layer.name =
      tr("%1 (%2 points)").arg(paramTr(panel->decl().label), Language::locale().toString(qulonglong(r.pointsOut())));
  undo_->push(new ApplyCommand(this, layer, int(layers_.size())));
  return true;
}

std::size_t Workbench::shownRecipeStages() const { return shown_ < 0 ? 0 : layers_[std::size_t(shown_)].recipe.size(); }

bool Workbench::saveRecipeTo(const QString& path) {
  StagePanel* panel = currentPanel();
  if (shown_ < 0) return false;
  Recipe recipe;
  recipe.stages = layers_[std::size_t(shown_)].recipe;
  try {
    saveRecipe(recipe, path.toStdString());
  } catch (const std::exception& e) {
    if (panel) panel->setStatus(QString::fromStdString(e.what()), true);
    return false;
  }
  if (panel)
    panel->setStatus(
        tr("Saved the recipe (%1 stages) to %2").arg(recipe.stages.size()).arg(QFileInfo(path).fileName()));
  return true;
}

void Workbench::saveLayerDialog(int at) {
  if (at < 0 || at >= int(layers_.size())) return;
  const QString pcd = tr("PCD, binary (*.pcd)"), ply = tr("PLY, binary (*.ply)");
  QString filter = pcd;
  // "<scan>_<layer>.pcd"; the scan itself (its layer is named after its file) "<scan>_scan.pcd".
  const Layer& layer = layers_[std::size_t(at)];
  const QString part = layer.recipe.empty() ? QStringLiteral("scan") : fileNamePart(layer.name);
  const QString proposed = proposedSavePath(document_->scanPath(), part + QStringLiteral(".pcd"));
  QString path = QFileDialog::getSaveFileName(this, tr("Save layer as cloud"), proposed,
                                              pcd + QStringLiteral(";;") + ply, &filter);
  if (path.isEmpty()) return;
  // The extension typed wins; without one, the chosen filter's.
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != QLatin1String("pcd") && suffix != QLatin1String("ply"))
    path += filter == ply ? QStringLiteral(".ply") : QStringLiteral(".pcd");
  saveLayerTo(at, path);
}

bool Workbench::saveLayerTo(int at, const QString& path) {
  if (at < 0 || at >= int(layers_.size()) || saveJobs_.isBusy()) return false;
  const CloudPtr cloud = layers_[std::size_t(at)].cloud;
  if (!cloud) return false;
  savingPath_ = path;
  const QString name = layers_[std::size_t(at)].name;
  const std::string file = path.toStdString();
  QPointer<Workbench> guard(this);
  saveJobs_.start(QFileInfo(path).fileName(), [guard, cloud, file, path, name](Progress&) -> JobRunner::Finish {
    writeCloud(*cloud, file);  // atomic: a temporary file, then the rename
    return [guard, path, name, n = cloud->size()] {
      if (!guard) return;
      if (StagePanel* panel = guard->currentPanel())
        panel->setStatus(tr("Saved layer %1 (%2 points) to %3")
                             .arg(name, Language::locale().toString(qulonglong(n)), QFileInfo(path).fileName()));
      emit guard->layerSaved(path);
    };
  });
  return true;
}

}  // namespace wb
