#pragma once
// The 3D view of a point cloud (DESIGN §2 "preview by recolouring"): the
// points go to VTK once per cloud; colours live in a separate per-point RGB
// array so that a preview rewrites only the colours.
//
// Drawing on Mesa's software renderer costs about 0.33 µs a point a frame
// (DESIGN §6), so while the camera moves the view draws a fixed random sample
// of the cloud (chosen once per cloud, so it does not shimmer) and the whole
// cloud again shortly after the interaction ends.
#include <QVTKOpenGLNativeWidget.h>

#include <QAction>
#include <QImage>
#include <QList>
#include <QStringList>
#include <QTimer>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "algorithms/core/camera_state.h"
#include "algorithms/core/cloud.h"
#include "widgets/view/cloud_colours.h"
#include "widgets/view/cloud_overlay.h"

class vtkRenderer;

namespace wb {

// The VTK geometry of one cloud (points, vertex cells, colours, the
// interaction sample). Built by CloudView::prepare, on any thread.
struct CloudGeometry;

// Where the camera is (CameraState, algorithms/core/camera_state.h), so
// that a session can put it back (mm, degrees).

class CloudView : public QVTKOpenGLNativeWidget {
  Q_OBJECT

 public:
  // Points drawn while the camera moves (at most). Measured by gui_frames
  // (Mesa llvmpipe, 1280x800): a frame costs ~30 ms plus ~0.33 µs a point,
  // so 60,000 points drew at 55 ms, 25,000 at 36-40 ms; at 25,000 a preview
  // on the T-joint still reads (kept and removed parts, the bead).
  static constexpr std::size_t kInteractionSample = 25000;

  enum class Direction { Top, Front, Side, Isometric };

  explicit CloudView(QWidget* parent = nullptr);
  ~CloudView() override;

  // Builds the VTK arrays for `cloud` (copies the points, colours them by
  // height, draws the interaction sample). Touches no OpenGL state, so a
  // loader calls it on its worker thread and hands the result to setGeometry.
  static std::shared_ptr<CloudGeometry> prepare(CloudPtr cloud);

  // What a new cloud does to the camera: Frame fits it to the cloud on its
  // principal axes (a new scan, see viewPrincipalAxes); Keep leaves it where the user put it
  // (a layer of the scan shown: an Apply, an undo, another layer chosen), and
  // frames only when the view has shown no cloud yet.
  enum class Camera { Frame, Keep };
  // Shows a cloud (null clears the view).
  void setCloud(CloudPtr cloud, Camera camera = Camera::Frame);
  void setGeometry(std::shared_ptr<CloudGeometry> geometry, Camera camera = Camera::Frame);
  CloudPtr cloud() const;

  std::size_t pointCount() const;
  Bounds bounds() const;  // of the shown cloud; zero when empty

  // Per-point colours for previews: 3 bytes (R, G, B) per point, exactly
  // 3 * pointCount() bytes (std::invalid_argument otherwise). Rewrites only
  // the colour array; the points stay where they are.
  void setPointColours(const std::vector<std::uint8_t>& rgb);
  // The same by class (a mask, a label, a distance bin): one byte per point,
  // pointCount() bytes, coloured through `colours` (base classes take
  // `base_rgb`, 3 bytes per point, e.g. heightColours(); it may be empty when
  // no class is `base`) straight into VTK's colour arrays
  // (std::invalid_argument on other sizes).
  void setPointClasses(const std::vector<std::uint8_t>& classes, const ClassColours& colours,
                       const std::vector<std::uint8_t>& base_rgb);
  // Back to the height colours computed when the cloud was prepared; nothing
  // to do (no upload, no frame) when they are what the view shows.
  void colourByHeight();
  // The height colours prepare made (3 bytes per point, over the robust z
  // range of the interaction sample), shared so that a preview's base colours
  // are these and not a second computation; null without a cloud.
  std::shared_ptr<const std::vector<std::uint8_t>> heightColours() const;
  // How many times the colours were written to VTK since the view was made
  // (setPointColours, setPointClasses, colourByHeight), for tests.
  int colourUploads() const { return colourUploads_; }

  // Resets the camera to frame the cloud (all but the farthest 0.5 % of the
  // points along each axis, so that a few outliers do not shrink the part).
  void fitView();
  // Resets the camera to frame `box` closely (e.g. a planned path and the
  // part it is on), looking from the current direction.
  void fitViewTo(const Bounds& box);
  void setViewDirection(Direction direction);
  // The first view of a new cloud, on the principal axes of its points (issue
  // 21 item 10: a Kinect scan in its camera's frame opened edge-on). A mostly
  // flat cloud (variance along its smallest axis under kFlatVarianceRatio of
  // the middle one's) is seen face on, along its normal, with its largest
  // axis across the screen; another (a T-joint, a pipe) gets the isometric
  // view (1, -1, 1) of the principal axes, each signed and named after the
  // world axis it lies most along (that axis itself within 2 degrees), so
  // that an axis-aligned part looks as it does in View > Isometric. Each axis
  // points to the positive side of its world axis (a plate on a table is seen
  // from above).
  void viewPrincipalAxes();
  static constexpr double kFlatVarianceRatio = 0.1;
  // Looks at the cloud from `towardsViewer` (from the focal point to the
  // camera, any length) with `up` upwards on screen, then fits the view:
  // e.g. into the cone blocks along their axes.
  void setViewFrom(const Eigen::Vector3d& towardsViewer, const Eigen::Vector3d& up);
  // Looks at `focal` from the direction `from` (focal + from points to the
  // camera), `up` upwards on screen, framing a sphere of `radiusMm` about it
  // (e.g. a weld seen from its open side). The view keeps it until fitView.
  void lookAt(const Eigen::Vector3d& focal, const Eigen::Vector3d& from, const Eigen::Vector3d& up, double radiusMm);
  void setPointSize(float pixels);
  float pointSize() const;
  CameraState camera() const;
  void setCamera(const CameraState& camera);

  // Named overlays drawn over the cloud (fitted models, frames, paths, labels;
  // see cloud_overlay.h). Setting a name again replaces that overlay; they
  // stay when the cloud changes. fitView frames the cloud, not the overlays.
  void setOverlay(const QString& name, const Overlay& overlay);
  void removeOverlay(const QString& name);
  void clearOverlays();
  void setOverlayVisible(const QString& name, bool visible);
  QStringList overlayNames() const;

  // True while the camera is moving and the sample is drawn instead of the cloud.
  bool isShowingSample() const { return showingSample_; }
  std::size_t sampleSize() const;

  // Renders the view now and returns what it shows (the OpenGL content, which
  // QWidget::grab does not capture reliably).
  QImage renderToImage();

  // Point picking: a left click that does not drag picks the front-most cloud
  // point under the cursor (within a few pixels), marks it, and reports its
  // coordinates; a second pick adds the distance and a line between the two;
  // a third starts again. Esc (or clearPicks) forgets them.
  // pickAt does what a click at `widgetPos` (widget coordinates) does; false
  // when no point is near enough.
  bool pickAt(const QPoint& widgetPos);
  void clearPicks();
  const std::vector<Eigen::Vector3d>& pickedPoints() const { return picks_; }
  // What the picks say ("Point (x, y, z) mm", or the distance with dx, dy, dz); empty without picks.
  QString measurementText() const;
  static constexpr const char* kPickOverlay = "pick";

  // A scale bar in the lower right corner: a round length (1, 2 or 5 times a
  // power of ten, in mm) at the depth of the focal point, updated as the
  // camera zooms.
  void setScaleBarVisible(bool visible);
  bool scaleBarVisible() const;
  double scaleBarLengthMm() const { return scaleBarMm_; }
  double scaleBarLengthPx() const { return scaleBarPx_; }  // device pixels
  QString scaleBarText() const;

  // "Look along the model normal": the normal of the fitted plane of the
  // current preview (any length; none disables the action). The camera then
  // looks along it from the side it is on, with the current up kept as far
  // as possible, and fits the view.
  void setModelNormal(const std::optional<Eigen::Vector3d>& normal);
  bool lookAlongModelNormal();  // false without a normal

  // Eye-dome lighting (VTK's vtkEDLShading render pass on the points'
  // layer): darkens each point by the depth steps around it, so that shapes
  // read on a flat colour. False, with the view unchanged, when the pass
  // fails on this OpenGL (VTK reports an error while it draws).
  bool setEyeDomeLighting(bool on);
  bool eyeDomeLighting() const { return edlOn_; }

  // The view's own toggles for the View menu (scale bar, ...), translated by
  // the view itself; the window only lists them.
  QList<QAction*> viewActions() const;

  // For tools drawn in the view (the crop box widget): the points' renderer,
  // and a redraw after they change what it shows.
  vtkRenderer* renderer() const;
  void redraw() { render(); }

 signals:
  void cloudChanged();
  // The picks changed: measurementText(), for the status bar.
  void measurementChanged(const QString& text);

 protected:
  bool event(QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void releaseEyeDomeLighting();
  void updatePickOverlay();
  void updateScaleBar();
  void onStartInteraction();
  void onEndInteraction();
  void showSample(bool sample);
  void showNewColours();  // after the colour arrays changed
  void render();

  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
  std::shared_ptr<CloudGeometry> geometry_;
  QTimer fullCloudTimer_;  // draws the whole cloud a moment after the camera stops
  bool showingSample_ = false;
  bool framed_ = false;       // the camera was fitted to a cloud at least once
  bool interacting_ = false;  // the camera is being moved
  QAction* scaleBarAction_ = nullptr;
  QAction* lookAlongNormalAction_ = nullptr;
  QAction* edlAction_ = nullptr;
  bool edlOn_ = false;
  std::optional<Eigen::Vector3d> modelNormal_;
  std::vector<Eigen::Vector3d> picks_;
  QPoint pressPos_;
  bool pressed_ = false;
  double scaleBarMm_ = 0, scaleBarPx_ = 0;
  bool showingHeight_ = false;  // the colour arrays hold the height colours
  int colourUploads_ = 0;
};

// What `widget` shows, the OpenGL content of every CloudView inside it
// painted in (QWidget::grab leaves those views blank or stale): for
// screenshots and the image regression tests.
QImage grabWithViews(QWidget* widget);

}  // namespace wb
