#pragma once
// One cross-section of a V-groove as the groove planner saw it (seed 003
// §2.2, algorithms/planning/vgroove_planner.h), drawn with QPainter in the
// section's 2-D frame (x across, left negative; z up from the plates' top
// surface) at equal scale on both axes: the profile's points (grey dots),
// the four fitted lines (plate tops, bevels), the feature points Pt1..Pt4
// marked and labelled, and the section's bead layout (bead_layout.h) as
// polygons coloured by layer, each with its number in welding order and its
// area in mm². A grid in mm gives the scale.
#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

#include "algorithms/planning/bead_layout.h"
#include "algorithms/planning/vgroove_planner.h"

namespace wb {

class GrooveSectionView : public QWidget {
  Q_OBJECT

 public:
  explicit GrooveSectionView(QWidget* parent = nullptr);

  // The section and the beads of each layer (root first); the layout is
  // computed here (layoutBeads on the section's Pt1..Pt4). A layout the
  // section cannot take is not drawn and layoutError() says why.
  void setSection(const GrooveSection& section, const std::vector<int>& beads_per_layer);
  void clear();
  void setEmptyText(const QString& text);

  bool hasSection() const { return has_; }
  const GrooveSection& section() const { return section_; }
  const BeadLayout& layout() const { return layout_; }
  QString layoutError() const { return layoutError_; }

  // The colour of a layer's beads (from 1), here and in the 3-D view.
  static QColor layerColour(int layer);

  QSize sizeHint() const override { return {520, 300}; }
  QSize minimumSizeHint() const override { return {280, 180}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  GrooveSection section_;
  BeadLayout layout_;
  QString layoutError_;
  QString empty_;
  bool has_ = false;
};

}  // namespace wb
