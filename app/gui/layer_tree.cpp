#include "app/gui/layer_tree.h"

#include <QColorDialog>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPixmap>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "app/gui/document.h"
#include "app/gui/language.h"

namespace wb {

namespace {

constexpr int kLayerRole = Qt::UserRole;

bool isPrefix(const std::vector<RecipeStep>& a, const std::vector<RecipeStep>& b) {
  if (a.size() >= b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].type != b[k].type || a[k].params != b[k].params) return false;
  return true;
}

}  // namespace

LayerTree::LayerTree(const Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName(QStringLiteral("layerTreePanel"));
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName(QStringLiteral("layerTree"));
  tree_->setColumnCount(2);
  tree_->setIndentation(12);  // a five-step recipe still fits the dock
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  // Between 80 and 220 px, as much as the space left for it gives: the view's
  // own 192 px hint took that space from the stage panel above it in a low window.
  tree_->setMinimumHeight(80);
  tree_->setMaximumHeight(220);
  tree_->setSizePolicy(tree_->sizePolicy().horizontalPolicy(), QSizePolicy::Ignored);
  outer->addWidget(tree_);

  auto* row = new QHBoxLayout;
  colouring_ = new QComboBox(this);
  colouring_->setObjectName(QStringLiteral("layerColouring"));
  for (int k = 0; k < 3; ++k) colouring_->addItem(QString());
  colourButton_ = new QToolButton(this);
  colourButton_->setObjectName(QStringLiteral("layerColourButton"));
  pointSize_ = new QSpinBox(this);
  pointSize_->setObjectName(QStringLiteral("layerPointSize"));
  pointSize_->setRange(1, 10);
  deleteButton_ = new QPushButton(this);
  deleteButton_->setObjectName(QStringLiteral("deleteLayerButton"));
  row->addWidget(colouring_, 1);
  row->addWidget(colourButton_);
  row->addWidget(pointSize_);
  row->addWidget(deleteButton_);
  outer->addLayout(row);

  connect(tree_, &QTreeWidget::itemChanged, this, &LayerTree::onItemChanged);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (updating_ || !item) return;
    emit layerSelected(item->data(0, kLayerRole).toInt());
    updateControls();
  });
  connect(colouring_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    const int layer = currentLayer();
    if (layer >= 0) emit colouringChosen(layer, LayerColouring(index));
    updateControls();
  });
  connect(pointSize_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int pixels) {
    const int layer = currentLayer();
    if (!updating_ && layer >= 0) emit pointSizeChosen(layer, float(pixels));
  });
  connect(colourButton_, &QToolButton::clicked, this, [this] {
    const int layer = currentLayer();
    if (layer < 0) return;
    // Window-modal but not blocking: the event loop goes on.
    auto* dialog = new QColorDialog(document_->layers()[std::size_t(layer)].colour, this);
    dialog->setObjectName(QStringLiteral("layerColourDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QColorDialog::colorSelected, this, [this, layer](const QColor& colour) {
      emit colourChosen(layer, colour);
      emit colouringChosen(layer, LayerColouring::Single);
      updateControls();
    });
    dialog->open();
  });
  connect(deleteButton_, &QPushButton::clicked, this, [this] { emit deleteRequested(currentLayer()); });

  // Right-click on a layer: the menu opens on it (it becomes the selected one).
  contextMenu_ = new QMenu(this);
  contextMenu_->setObjectName(QStringLiteral("layerContextMenu"));
  saveAction_ = contextMenu_->addAction(QString());
  saveAction_->setObjectName(QStringLiteral("saveLayerContextAction"));
  deleteAction_ = contextMenu_->addAction(QString());
  deleteAction_->setObjectName(QStringLiteral("deleteLayerContextAction"));
  connect(saveAction_, &QAction::triggered, this, [this] {
    if (menuLayer_ >= 0) emit saveRequested(menuLayer_);
  });
  connect(deleteAction_, &QAction::triggered, this, [this] {
    if (menuLayer_ > 0) emit deleteRequested(menuLayer_);
  });
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(tree_, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
    QTreeWidgetItem* item = tree_->itemAt(pos);
    if (!item) return;
    menuLayer_ = item->data(0, kLayerRole).toInt();
    if (menuLayer_ < 0 || menuLayer_ >= int(document_->layers().size())) return;
    if (tree_->currentItem() != item) tree_->setCurrentItem(item);  // selects and shows it, as a left click does
    deleteAction_->setEnabled(menuLayer_ > 0);
    // Not exec(): the event loop (and a test driving the menu) goes on.
    contextMenu_->popup(tree_->viewport()->mapToGlobal(pos));
  });
  retranslate();
  updateControls();
}

int LayerTree::parentOf(const std::vector<Layer>& layers, int layer) {
  int best = -1;
  for (int k = 0; k < layer; ++k)
    if (isPrefix(layers[std::size_t(k)].recipe, layers[std::size_t(layer)].recipe) &&
        (best < 0 || layers[std::size_t(k)].recipe.size() >= layers[std::size_t(best)].recipe.size()))
      best = k;
  return best;
}

void LayerTree::refresh(const std::vector<Layer>& layers, int current) {
  updating_ = true;
  tree_->clear();
  items_.assign(layers.size(), nullptr);
  const QLocale locale = Language::locale();
  for (int k = 0; k < int(layers.size()); ++k) {
    const Layer& layer = layers[std::size_t(k)];
    const int parent = parentOf(layers, k);
    auto* item = parent >= 0 ? new QTreeWidgetItem(items_[std::size_t(parent)]) : new QTreeWidgetItem(tree_);
    item->setData(0, kLayerRole, k);
    item->setText(0, layer.name);
    item->setText(1, locale.toString(qulonglong(layer.cloud ? layer.cloud->size() : 0)));
    item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
    item->setCheckState(0, layer.visible ? Qt::Checked : Qt::Unchecked);
    QStringList steps;
    for (const RecipeStep& step : layer.recipe) steps << QString::fromStdString(step.type);
    // The full name first: a deep layer's name is cut off by its indentation.
    item->setToolTip(0, layer.name + QLatin1Char('\n') +
                            (steps.isEmpty() ? tr("The scan as loaded") : tr("Recipe: %1").arg(steps.join(" → "))));
    items_[std::size_t(k)] = item;
  }
  tree_->expandAll();
  if (current >= 0 && current < int(items_.size())) tree_->setCurrentItem(items_[std::size_t(current)]);
  updating_ = false;
  updateControls();
}

void LayerTree::setCurrentLayer(int layer) {
  updating_ = true;
  if (layer >= 0 && layer < int(items_.size()))
    tree_->setCurrentItem(items_[std::size_t(layer)]);
  else
    tree_->setCurrentItem(nullptr);
  updating_ = false;
  updateControls();
}

int LayerTree::currentLayer() const {
  QTreeWidgetItem* item = tree_->currentItem();
  if (!item) return -1;
  const int layer = item->data(0, kLayerRole).toInt();
  return layer >= 0 && layer < int(document_->layers().size()) ? layer : -1;
}

QTreeWidgetItem* LayerTree::itemOf(int layer) const {
  return layer >= 0 && layer < int(items_.size()) ? items_[std::size_t(layer)] : nullptr;
}

void LayerTree::onItemChanged(QTreeWidgetItem* item, int column) {
  if (updating_ || column != 0) return;
  const int at = item->data(0, kLayerRole).toInt();
  if (at < 0 || at >= int(document_->layers().size())) return;
  const Layer& layer = document_->layers()[std::size_t(at)];
  const QString name = item->text(0).trimmed();
  const bool visible = item->checkState(0) == Qt::Checked;
  // The tree is rebuilt by what follows; not from inside its own signal.
  if (name != layer.name) {
    if (name.isEmpty()) {
      QMetaObject::invokeMethod(
          this, [this] { refresh(document_->layers(), document_->shownLayer()); }, Qt::QueuedConnection);
      return;
    }
    const QString before = layer.name;
    QMetaObject::invokeMethod(
        this, [this, at, before, name] { emit renameRequested(at, before, name); }, Qt::QueuedConnection);
  } else if (visible != layer.visible) {
    QMetaObject::invokeMethod(
        this, [this, at, visible] { emit visibilityChosen(at, visible); }, Qt::QueuedConnection);
  }
}

void LayerTree::updateControls() {
  const int layer = currentLayer();
  const bool have = layer >= 0;
  colouring_->setEnabled(have);
  pointSize_->setEnabled(have);
  colourButton_->setEnabled(have);
  deleteButton_->setEnabled(layer > 0);
  if (!have) return;
  const Layer& l = document_->layers()[std::size_t(layer)];
  const bool was = updating_;
  updating_ = true;
  colouring_->setCurrentIndex(int(l.colouring));
  pointSize_->setValue(int(l.pointSize + 0.5f));
  QPixmap swatch(14, 14);
  swatch.fill(l.colour);
  colourButton_->setIcon(QIcon(swatch));
  updating_ = was;
}

void LayerTree::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void LayerTree::retranslate() {
  tree_->setHeaderLabels({tr("Layer"), tr("Points")});
  // The order follows LayerColouring.
  colouring_->setItemText(0, tr("Stage preview"));
  colouring_->setItemText(1, tr("Height"));
  colouring_->setItemText(2, tr("Single colour"));
  colouring_->setToolTip(tr("How the selected layer's points are coloured"));
  colourButton_->setToolTip(tr("The single colour of the selected layer"));
  pointSize_->setSuffix(tr(" px"));
  pointSize_->setToolTip(tr("Point size of the selected layer"));
  deleteButton_->setText(tr("Delete"));
  deleteButton_->setToolTip(tr("Deletes the selected layer (Ctrl+Z brings it back); the scan stays."));
  saveAction_->setText(tr("Save layer as cloud…"));
  saveAction_->setToolTip(tr("Writes the layer's points with the scan's fields as a PCD or PLY file"));
  deleteAction_->setText(tr("Delete layer"));
  if (!items_.empty()) refresh(document_->layers(), document_->shownLayer());
}

}  // namespace wb
