#pragma once
// The workbench's layer tree (issue 3, item 5): each layer under the layer
// it was made from (the longest earlier recipe that starts its own), so a
// recipe's chain reads top to bottom. A check box shows or hides a layer, the
// name is edited in place (undoable), and the row below sets the shown
// layer's colouring (stage preview, height, single colour), point size and
// deletes it (undoable). It reads the document's layers and asks for every
// change by a signal (the workbench, the layers' editor, makes it).
#include <QColor>
#include <QWidget>
#include <vector>

#include "algorithms/recipe/session.h"

class QAction;
class QComboBox;
class QMenu;
class QPushButton;
class QSpinBox;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace wb {

class Document;
struct Layer;

class LayerTree : public QWidget {
  Q_OBJECT

 public:
  LayerTree(const Document* document, QWidget* parent);

  // Rebuilds the tree from the layers; `current` is selected.
  void refresh(const std::vector<Layer>& layers, int current);
  void setCurrentLayer(int layer);
  // The layer whose controls the row below shows (the selected one); -1 when none.
  int currentLayer() const;

  QTreeWidget* tree() const { return tree_; }
  // The right-click menu on a layer (Save layer as cloud…, Delete).
  QMenu* contextMenu() const { return contextMenu_; }
  QTreeWidgetItem* itemOf(int layer) const;
  // The index of `layer`'s parent in the tree, -1 at the top.
  static int parentOf(const std::vector<Layer>& layers, int layer);

 signals:
  void layerSelected(int layer);
  void visibilityChosen(int layer, bool visible);
  void colouringChosen(int layer, wb::LayerColouring colouring);
  void colourChosen(int layer, const QColor& colour);
  void pointSizeChosen(int layer, float pixels);
  void deleteRequested(int layer);
  // Save layer as cloud… from the context menu.
  void saveRequested(int layer);
  // An undoable rename from `before` to `name`.
  void renameRequested(int layer, const QString& before, const QString& name);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void updateControls();
  void onItemChanged(QTreeWidgetItem* item, int column);

  const Document* document_;
  QTreeWidget* tree_ = nullptr;
  QComboBox* colouring_ = nullptr;
  QToolButton* colourButton_ = nullptr;
  QSpinBox* pointSize_ = nullptr;
  QPushButton* deleteButton_ = nullptr;
  QMenu* contextMenu_ = nullptr;
  QAction* saveAction_ = nullptr;
  QAction* deleteAction_ = nullptr;
  int menuLayer_ = -1;                   // the layer the context menu was opened on
  std::vector<QTreeWidgetItem*> items_;  // by layer index
  bool updating_ = false;
};

}  // namespace wb
