#pragma once
// An image with what a page found in it drawn over it (issue 19 item 6): a
// mask as a semi-transparent colour, a polyline with a dot at each vertex,
// chains (polylines each in its own colour, dimmed ones dashed, each with a
// tool tip shown when the cursor is near it; issue 15 item 8) and a
// rectangle, in image pixels. In rectangle drawing mode a left drag draws
// the rectangle (rectangleDrawn) instead of panning. The wheel zooms about the cursor, a drag pans,
// a double click fits the image to the view again (as does a resize until the
// user has zoomed). A QGraphicsView, no OpenCV: the page converts its results.
#include <QColor>
#include <QGraphicsView>
#include <QImage>
#include <QLineF>
#include <QPolygonF>
#include <QRect>
#include <QString>
#include <QVector>
#include <optional>

class QGraphicsPixmapItem;

namespace wb {

// A chain of pixels drawn over the image.
struct ImageChain {
  QPolygonF pixels;  // OpenCV coordinates, in order
  QColor colour;
  QString toolTip;      // shown when the cursor is within a few screen pixels
  bool dimmed = false;  // drawn thin and dashed (a rejected chain)
};

class ImageOverlayView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit ImageOverlayView(QWidget* parent = nullptr);

  // A new image: the overlays go, the view fits it.
  void setImage(const QImage& image);
  // `mask` is Format_Grayscale8 of the image's size, non-zero = set; drawn in `colour` at `opacity`.
  void setMask(const QImage& mask, const QColor& colour = QColor(255, 40, 200), double opacity = 0.45);
  // Pixel coordinates as OpenCV gives them (integers at pixel centres).
  void setPath(const QPolygonF& points, const QColor& colour = QColor(40, 230, 255));
  // An empty rectangle hides it.
  void setRectangle(const QRect& rect, const QColor& colour = QColor(255, 210, 0));
  // Lines across the image (e.g. epipolar lines), in the same pixel coordinates; empty hides them.
  void setLines(const QVector<QLineF>& lines, const QColor& colour = QColor(80, 255, 120));
  // Chains over the image (all replaced); empty hides them.
  void setChains(const QVector<ImageChain>& chains);
  const QVector<ImageChain>& chains() const { return chains_; }
  // The chain nearest the viewport position within `radiusPx` screen pixels, -1 when none.
  int chainAt(const QPoint& viewportPos, double radiusPx = 6) const;
  // While on, a left drag draws a rectangle of whole pixels instead of panning; rectangleDrawn follows the release.
  void setRectangleDrawing(bool on);
  bool isRectangleDrawing() const { return drawing_; }
  // A cross-hair on one pixel (OpenCV coordinates, sub-pixel); nullopt hides it.
  void setMarker(const std::optional<QPointF>& pixel, const QColor& colour = QColor(255, 60, 60));
  // The image, the mask and the overlays gone; `text` shown in their place.
  void clear(const QString& text = QString());
  void setEmptyText(const QString& text);

  const QImage& image() const { return image_; }
  // The mask as given to setMask (null when none is shown).
  const QImage& mask() const { return mask_; }
  // The mask as drawn: ARGB32, transparent where it is not set.
  QImage maskOverlay() const;
  QPolygonF path() const { return path_; }
  QRect rectangle() const { return rect_; }
  QVector<QLineF> lines() const { return lines_; }
  std::optional<QPointF> marker() const { return marker_; }
  // The image position (OpenCV coordinates: pixel (u, v) spans u ± 0.5, v ± 0.5) under the centre of a viewport pixel.
  QPointF pixelAt(const QPoint& viewportPos) const;
  // Image pixels per screen pixel relative to fitting: 1 when fitted.
  double zoomFactor() const { return zoom_; }
  void fitImage();
  // Shows `pixels` (OpenCV coordinates) as large as the view allows, as the wheel would (a double click fits again).
  void zoomTo(const QRectF& pixels);

 signals:
  // A rectangle drawn with the mouse in rectangle drawing mode (whole pixels, clipped to the image).
  void rectangleDrawn(const QRect& rect);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  bool viewportEvent(QEvent* event) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;

 private:
  QImage image_, mask_;
  QPolygonF path_;
  QRect rect_;
  QVector<QLineF> lines_;
  QVector<ImageChain> chains_;
  std::optional<QPointF> marker_;
  bool drawing_ = false;             // rectangle drawing mode
  std::optional<QPoint> dragStart_;  // the pixel a drawing drag started on
  QRect dragRect_;                   // the rectangle being drawn
  QColor linesColour_, markerColour_;
  QColor maskColour_;
  double maskOpacity_ = 0.45;
  QString emptyText_;
  QGraphicsPixmapItem* imageItem_ = nullptr;
  QGraphicsPixmapItem* maskItem_ = nullptr;
  QColor pathColour_, rectColour_;
  double zoom_ = 1;
  bool fitted_ = true;  // follows resizes until the user zooms
};

}  // namespace wb
