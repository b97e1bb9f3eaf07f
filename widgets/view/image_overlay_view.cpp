#include "widgets/view/image_overlay_view.h"

#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmap>
#include <QResizeEvent>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace wb {

namespace {

constexpr double kWheelStep = 1.25;  // zoom per wheel notch
constexpr double kMinZoom = 0.25, kMaxZoom = 64;

}  // namespace

ImageOverlayView::ImageOverlayView(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  setBackgroundBrush(QColor(40, 42, 48));
  setDragMode(QGraphicsView::ScrollHandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setRenderHint(QPainter::Antialiasing, true);
  setViewportUpdateMode(QGraphicsView::FullViewportUpdate);  // the overlays are drawn in the foreground
  imageItem_ = scene()->addPixmap(QPixmap());
  imageItem_->setTransformationMode(Qt::FastTransformation);  // zoomed in, the pixels stay pixels
  maskItem_ = scene()->addPixmap(QPixmap());
  maskItem_->setTransformationMode(Qt::FastTransformation);
  maskItem_->setZValue(1);
}

void ImageOverlayView::setImage(const QImage& image) {
  image_ = image;
  mask_ = QImage();
  path_.clear();
  rect_ = QRect();
  lines_.clear();
  chains_.clear();
  marker_.reset();
  dragStart_.reset();
  dragRect_ = QRect();
  imageItem_->setPixmap(QPixmap::fromImage(image));
  maskItem_->setPixmap(QPixmap());
  scene()->setSceneRect(QRectF(QPointF(0, 0), QSizeF(image.size())));
  fitted_ = true;
  fitImage();
  viewport()->update();
}

QImage ImageOverlayView::maskOverlay() const {
  if (mask_.isNull()) return QImage();
  QImage overlay(mask_.size(), QImage::Format_ARGB32);
  overlay.fill(Qt::transparent);
  const QRgb set = qRgba(maskColour_.red(), maskColour_.green(), maskColour_.blue(),
                         std::clamp(int(std::lround(255 * maskOpacity_)), 0, 255));
  // Premultiplication is left to QPixmap: ARGB32 is straight alpha.
  for (int y = 0; y < mask_.height(); ++y) {
    const uchar* in = mask_.constScanLine(y);
    auto* out = reinterpret_cast<QRgb*>(overlay.scanLine(y));
    for (int x = 0; x < mask_.width(); ++x)
      if (in[x]) out[x] = set;
  }
  return overlay;
}

void ImageOverlayView::setMask(const QImage& mask, const QColor& colour, double opacity) {
  mask_ = mask.isNull() ? QImage() : mask.convertToFormat(QImage::Format_Grayscale8);
  maskColour_ = colour;
  maskOpacity_ = opacity;
  maskItem_->setPixmap(mask_.isNull() ? QPixmap() : QPixmap::fromImage(maskOverlay()));
  viewport()->update();
}

void ImageOverlayView::setPath(const QPolygonF& points, const QColor& colour) {
  path_ = points;
  pathColour_ = colour;
  viewport()->update();
}

void ImageOverlayView::setRectangle(const QRect& rect, const QColor& colour) {
  rect_ = rect;
  rectColour_ = colour;
  viewport()->update();
}

void ImageOverlayView::setLines(const QVector<QLineF>& lines, const QColor& colour) {
  lines_ = lines;
  linesColour_ = colour;
  viewport()->update();
}

void ImageOverlayView::setChains(const QVector<ImageChain>& chains) {
  chains_ = chains;
  viewport()->update();
}

int ImageOverlayView::chainAt(const QPoint& viewportPos, double radiusPx) const {
  if (image_.isNull()) return -1;
  const QPointF p = pixelAt(viewportPos);
  const double scale = std::max(1e-9, transform().m11());  // screen pixels per image pixel
  const double r = radiusPx / scale;
  int best = -1;
  double bestD2 = r * r;
  for (int k = 0; k < chains_.size(); ++k)
    for (const QPointF& q : chains_[k].pixels) {
      const QPointF d = q - p;
      const double d2 = d.x() * d.x() + d.y() * d.y();
      if (d2 <= bestD2) bestD2 = d2, best = k;
    }
  return best;
}

void ImageOverlayView::setRectangleDrawing(bool on) {
  drawing_ = on;
  dragStart_.reset();
  dragRect_ = QRect();
  setDragMode(on ? QGraphicsView::NoDrag : QGraphicsView::ScrollHandDrag);
  viewport()->setCursor(on ? Qt::CrossCursor : Qt::OpenHandCursor);
  viewport()->update();
}

void ImageOverlayView::mousePressEvent(QMouseEvent* event) {
  if (drawing_ && event->button() == Qt::LeftButton && !image_.isNull()) {
    const QPointF p = pixelAt(event->pos());
    dragStart_ = QPoint(int(std::lround(p.x())), int(std::lround(p.y())));
    dragRect_ = QRect();
    event->accept();
    return;
  }
  QGraphicsView::mousePressEvent(event);
}

void ImageOverlayView::mouseMoveEvent(QMouseEvent* event) {
  if (drawing_ && dragStart_) {
    const QPointF p = pixelAt(event->pos());
    const QPoint q(int(std::lround(p.x())), int(std::lround(p.y())));
    dragRect_ = QRect(*dragStart_, q).normalized() & QRect(QPoint(0, 0), image_.size());
    viewport()->update();
    event->accept();
    return;
  }
  QGraphicsView::mouseMoveEvent(event);
}

void ImageOverlayView::mouseReleaseEvent(QMouseEvent* event) {
  if (drawing_ && dragStart_ && event->button() == Qt::LeftButton) {
    mouseMoveEvent(event);
    const QRect drawn = dragRect_;
    dragStart_.reset();
    dragRect_ = QRect();
    viewport()->update();
    event->accept();
    if (!drawn.isEmpty()) emit rectangleDrawn(drawn);
    return;
  }
  QGraphicsView::mouseReleaseEvent(event);
}

bool ImageOverlayView::viewportEvent(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const int k = chainAt(help->pos());
    if (k >= 0 && !chains_[k].toolTip.isEmpty())
      QToolTip::showText(help->globalPos(), chains_[k].toolTip, viewport());
    else
      QToolTip::hideText();
    return true;
  }
  return QGraphicsView::viewportEvent(event);
}

void ImageOverlayView::setMarker(const std::optional<QPointF>& pixel, const QColor& colour) {
  marker_ = pixel;
  markerColour_ = colour;
  viewport()->update();
}

QPointF ImageOverlayView::pixelAt(const QPoint& viewportPos) const {
  // Scene units are image pixels with the image's corner at 0, 0; mapToScene(QPoint) maps a pixel's corner.
  const QTransform toScene = viewportTransform().inverted();
  return toScene.map(QPointF(viewportPos) + QPointF(0.5, 0.5)) - QPointF(0.5, 0.5);
}

void ImageOverlayView::clear(const QString& text) {
  setImage(QImage());
  if (!text.isNull()) emptyText_ = text;
}

void ImageOverlayView::setEmptyText(const QString& text) {
  emptyText_ = text;
  viewport()->update();
}

void ImageOverlayView::fitImage() {
  resetTransform();
  zoom_ = 1;
  if (image_.isNull()) return;
  fitInView(sceneRect(), Qt::KeepAspectRatio);
}

void ImageOverlayView::zoomTo(const QRectF& pixels) {
  if (image_.isNull() || pixels.isEmpty()) return;
  fitImage();
  const QRectF view = viewport()->rect();
  const double fitted = transform().m11();  // screen pixels per image pixel when fitted
  const double wanted = std::min(view.width() / pixels.width(), view.height() / pixels.height());
  const double next = std::clamp(wanted / std::max(1e-9, fitted), kMinZoom, kMaxZoom);
  scale(next, next);
  zoom_ = next;
  fitted_ = false;
  centerOn(pixels.center());
}

void ImageOverlayView::wheelEvent(QWheelEvent* event) {
  if (image_.isNull()) return;
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0) return;
  const double factor = std::pow(kWheelStep, notches);
  const double next = std::clamp(zoom_ * factor, kMinZoom, kMaxZoom);
  if (next == zoom_) return;
  scale(next / zoom_, next / zoom_);  // about the cursor (AnchorUnderMouse)
  zoom_ = next;
  fitted_ = false;
  event->accept();
}

void ImageOverlayView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (fitted_) fitImage();
}

void ImageOverlayView::mouseDoubleClickEvent(QMouseEvent* event) {
  fitted_ = true;
  fitImage();
  event->accept();
}

void ImageOverlayView::drawForeground(QPainter* painter, const QRectF& rect) {
  QGraphicsView::drawForeground(painter, rect);
  if (image_.isNull()) {
    if (emptyText_.isEmpty()) return;
    painter->save();
    painter->resetTransform();
    painter->setPen(QColor(200, 200, 210));
    painter->drawText(viewport()->rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, emptyText_);
    painter->restore();
    return;
  }
  painter->save();
  // Scene units are image pixels; OpenCV's pixel (u, v) is the square [u, u + 1) x [v, v + 1).
  if (!rect_.isEmpty()) {
    QPen pen(rectColour_, 2, Qt::DashLine);
    pen.setCosmetic(true);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    painter->drawRect(QRectF(rect_));
  }
  // Dimmed chains first, so that the others lie over them.
  for (int pass = 0; pass < 2; ++pass)
    for (const ImageChain& c : chains_) {
      if (c.dimmed != (pass == 0) || c.pixels.isEmpty()) continue;
      QPen pen(c.colour, c.dimmed ? 2 : 2.5, c.dimmed ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
      pen.setCosmetic(true);
      painter->setPen(pen);
      painter->drawPolyline(c.pixels.translated(0.5, 0.5));
    }
  if (!dragRect_.isEmpty()) {
    QPen pen(rectColour_.isValid() ? rectColour_ : QColor(255, 210, 0), 1.5, Qt::DotLine);
    pen.setCosmetic(true);
    painter->setPen(pen);
    painter->setBrush(QColor(255, 210, 0, 30));
    painter->drawRect(QRectF(dragRect_));
  }
  if (!path_.isEmpty()) {
    const QPolygonF centres = path_.translated(0.5, 0.5);
    QPen line(pathColour_, 2);
    line.setCosmetic(true);
    painter->setPen(line);
    painter->drawPolyline(centres);
    QPen dots(pathColour_.lighter(130), 6, Qt::SolidLine, Qt::RoundCap);
    dots.setCosmetic(true);
    painter->setPen(dots);
    painter->drawPoints(centres);
  }
  if (!lines_.isEmpty()) {
    QPen pen(linesColour_, 1);
    pen.setCosmetic(true);
    painter->setPen(pen);
    painter->drawLines(lines_);
  }
  if (marker_) {
    // A ring and a cross of a fixed size on screen about the pixel's centre.
    const QPointF centre = *marker_ + QPointF(0.5, 0.5);
    const double r = 8 / std::max(1e-9, transform().m11());  // 8 screen pixels in image pixels
    QPen halo(QColor(0, 0, 0, 160), 4);
    halo.setCosmetic(true);
    QPen pen(markerColour_, 2);
    pen.setCosmetic(true);
    for (const QPen& p : {halo, pen}) {
      painter->setPen(p);
      painter->setBrush(Qt::NoBrush);
      painter->drawEllipse(centre, r, r);
      painter->drawLine(centre - QPointF(2 * r, 0), centre - QPointF(r / 2, 0));
      painter->drawLine(centre + QPointF(r / 2, 0), centre + QPointF(2 * r, 0));
      painter->drawLine(centre - QPointF(0, 2 * r), centre - QPointF(0, r / 2));
      painter->drawLine(centre + QPointF(0, r / 2), centre + QPointF(0, 2 * r));
    }
  }
  painter->restore();
}

}  // namespace wb
