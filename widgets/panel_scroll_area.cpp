#include "widgets/panel_scroll_area.h"

#include <QEvent>
#include <QScrollBar>
#include <algorithm>

namespace wb {

PanelScrollArea::PanelScrollArea(QWidget* parent) : QScrollArea(parent) {}

QSize PanelScrollArea::minimumSizeHint() const {
  QSize size = QScrollArea::minimumSizeHint();
  if (widget()) size.setWidth(widget()->minimumSizeHint().width() + barWidth());
  return size;
}

QSize PanelScrollArea::sizeHint() const {
  QSize size = QScrollArea::sizeHint();
  if (widget()) size.setWidth(std::max(size.width(), widget()->sizeHint().width() + barWidth()));
  return size;
}

bool PanelScrollArea::eventFilter(QObject* watched, QEvent* event) {
  // A new stage panel or language changes the panel's width: ask the layout again.
  if (watched == widget() && event->type() == QEvent::LayoutRequest) updateGeometry();
  return QScrollArea::eventFilter(watched, event);
}

int PanelScrollArea::barWidth() const { return verticalScrollBar()->sizeHint().width() + 2 * frameWidth(); }

}  // namespace wb
