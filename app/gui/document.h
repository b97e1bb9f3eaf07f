#pragma once
// The open document (issue 13, item 3): the scan, its file and the scale
// applied to it, the layers made from it and the shown layer. The main
// window owns it and sets the scan; the workbench is the one editor of the
// layers (apply, undo, the layer tree's controls); the layer tree, the
// session manager and the tool pages read it and follow its signals. A
// layer's record in a session file is wb::SessionLayer (Qt-free,
// algorithms/recipe/session.h).
#include <QColor>
#include <QObject>
#include <QString>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/recipe/recipe.h"
#include "algorithms/recipe/session.h"

namespace wb {

struct Layer {
  QString name;
  CloudPtr cloud;
  std::vector<RecipeStep> recipe;  // the applied stages that made it from the scan
  bool visible = true;
  LayerColouring colouring = LayerColouring::Preview;
  QColor colour = QColor(235, 235, 235);
  float pointSize = 2.0f;  // pixels
};

class Document : public QObject {
  Q_OBJECT

 public:
  // The factor of a scan scaled from metres to millimetres.
  static constexpr double kMetresToMillimetres = 1000.0;

  explicit Document(QObject* parent = nullptr);

  // The shown scan's file (empty before the first), its points and the scale
  // applied to them since they were read (1, or 1000 from metres).
  QString scanPath() const { return scanPath_; }
  CloudPtr scan() const { return scan_; }
  double scanScale() const { return scanScale_; }
  bool scanScaled() const { return scanScale_ != 1.0; }

  void setScan(const QString& path, CloudPtr scan, double scale);

  // The layers (layer 0 is the scan itself) and the shown one (-1: none).
  const std::vector<Layer>& layers() const { return layers_; }
  int shownLayer() const { return shownLayer_; }

 signals:
  void scanChanged();
  // The layers, or which of them is shown, changed.
  void layersChanged();

 private:
  friend class Workbench;  // the editor of layers_ and shownLayer_
  std::vector<Layer> layers_;
  int shownLayer_ = -1;
  QString scanPath_;
  CloudPtr scan_;
  double scanScale_ = 1.0;
};

}  // namespace wb
