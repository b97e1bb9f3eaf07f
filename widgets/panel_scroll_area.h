#pragma once
// A vertical-only scroll area at least as wide as its panel plus the scroll bar.
// QScrollArea's hints leave the bar out, so when the panel was taller than the
// area the bar covered its right edge (longer German labels clipped the buttons
// and spin boxes). Used for the workbench dock and the tool pages' parameter panels.
#include <QScrollArea>

namespace wb {

class PanelScrollArea : public QScrollArea {
 public:
  explicit PanelScrollArea(QWidget* parent = nullptr);
  QSize minimumSizeHint() const override;
  QSize sizeHint() const override;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  int barWidth() const;
};

}  // namespace wb
