#include "widgets/view/cloud_view.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkEDLShading.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Eigenvalues>
#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalBlocker>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>

#include "algorithms/geometry/plane_model.h"
#include "widgets/number_text.h"
#include "widgets/view/cloud_colours.h"
#include "widgets/view/cloud_overlay_vtk.h"

namespace wb {

struct CloudGeometry {
  CloudPtr cloud;
  Bounds bounds;
  HeightRange heightRange;
  double fitBounds[6] = {0, 0, 0, 0, 0, 0};  // what fitView frames: the bounds without far outliers
  Indices sample;  // ascending indices of the interaction sample; empty = the sample is the whole cloud
  std::shared_ptr<const std::vector<std::uint8_t>> heightRgb;
  // The principal axes of the points (of the sample), columns by ascending
  // variance; none for fewer than three points or a line.
  bool hasAxes = false;
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d axisVariance = Eigen::Vector3d::Zero();
  vtkSmartPointer<vtkPolyData> full;
  vtkSmartPointer<vtkUnsignedCharArray> fullColours;
  vtkSmartPointer<vtkPolyData> sampled;  // null when the cloud is small enough to draw whole
  vtkSmartPointer<vtkUnsignedCharArray> sampledColours;
};

namespace {

// Points and their colours, no cells: vtkPointGaussianMapper draws every
// point of a polydata without verts, so no index buffer is built or stored.
vtkSmartPointer<vtkPolyData> makePointPolyData(vtkSmartPointer<vtkPoints> points,
                                               vtkSmartPointer<vtkUnsignedCharArray> colours) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->GetPointData()->SetScalars(colours);
  return poly;
}

vtkSmartPointer<vtkUnsignedCharArray> makeColourArray(vtkIdType n) {
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(n);
  return colours;
}

// A uniform random subset of k of the n indices, ascending (Knuth's
// selection sampling). Seeded by n so that one cloud always gets one sample.
Indices randomSample(std::size_t n, std::size_t k) {
  Indices out;
  out.reserve(k);
  std::mt19937_64 rng(0x5eed0000u ^ n);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t needed = k;
  for (std::size_t i = 0; i < n && needed > 0; ++i) {
    if (u(rng) * double(n - i) < double(needed)) {
      out.push_back(static_cast<int>(i));
      --needed;
    }
  }
  return out;
}

// The box that fitView frames: per axis the 0.5th to 99.5th percentile of
// the points (of the sample, when there is one), grown by 5 % a side. A
// handful of far outliers would otherwise shrink the part to a speck.
void robustBounds(const Cloud& cloud, const Indices& sample, double out[6]) {
  const auto& pts = *cloud.points;
  const std::size_t n = sample.empty() ? pts.size() : sample.size();
  std::vector<float> v(n);
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t k = 0; k < n; ++k) {
      const auto& p = pts[sample.empty() ? k : std::size_t(sample[k])];
      v[k] = axis == 0 ? p.x : (axis == 1 ? p.y : p.z);
    }
    const std::size_t lo = n / 200, hi = n - 1 - n / 200;
    std::nth_element(v.begin(), v.begin() + lo, v.end());
    const double a = v[lo];
    std::nth_element(v.begin(), v.begin() + hi, v.end());
    const double b = v[hi];
    const double margin = 0.05 * (b - a);
    out[2 * axis] = a - margin;
    out[2 * axis + 1] = b + margin;
  }
}

// The principal axes of the points (of the sample, when there is one): the
// eigenvectors of their covariance about the middle of their bounds.
void principalAxes(const Cloud& cloud, const Indices& sample, CloudGeometry& g) {
  const auto& pts = *cloud.points;
  const Eigen::Vector3d origin = 0.5 * (g.bounds.min + g.bounds.max).cast<double>();
  geometry::PlaneMoments moments;
  const std::size_t n = sample.empty() ? pts.size() : sample.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = pts[sample.empty() ? k : std::size_t(sample[k])];
    moments.add(Eigen::Vector3d(p.x, p.y, p.z) - origin);
  }
  geometry::PlaneModel plane;
  Eigen::Matrix3d cov;
  if (!geometry::planeFromMoments(moments, plane, nullptr, &cov)) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);  // ascending eigenvalues
  if (eigen.info() != Eigen::Success) return;
  g.axes = eigen.eigenvectors();
  g.axisVariance = eigen.eigenvalues();
  g.hasAxes = true;
}

void gatherColours(const std::vector<std::uint8_t>& rgb, const Indices& sample, vtkUnsignedCharArray* out) {
  auto* dst = out->GetPointer(0);
  for (std::size_t k = 0; k < sample.size(); ++k) std::memcpy(dst + 3 * k, rgb.data() + 3 * std::size_t(sample[k]), 3);
  out->Modified();
}

void copyColours(const std::vector<std::uint8_t>& rgb, vtkUnsignedCharArray* out) {
  std::memcpy(out->GetPointer(0), rgb.data(), rgb.size());
  out->Modified();
}

// Trackball camera without VTK's keyboard commands: keys are Qt shortcuts
// here, and VTK's own ('3' stereo, 'w' wireframe, 'r' reset to all points,
// 'e'/'q' exit, ...) would change the view behind the window's back.
class CloudInteractorStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static CloudInteractorStyle* New();
  vtkTypeMacro(CloudInteractorStyle, vtkInteractorStyleTrackballCamera);
  void OnChar() override {}
};
vtkStandardNewMacro(CloudInteractorStyle);

}  // namespace

struct CloudView::Vtk {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  // Overlays drawn on top of the points (Overlay::on_top): a second layer
  // with the same camera, its depth buffer cleared, so markers and frames
  // inside a surface still show.
  vtkNew<vtkRenderer> topRenderer;
  vtkNew<CloudInteractorStyle> style;
  vtkNew<vtkPointGaussianMapper> fullMapper, sampleMapper;
  vtkNew<vtkActor> fullActor, sampleActor;
  vtkNew<vtkAxesActor> axes;
  vtkNew<vtkOrientationMarkerWidget> marker;
  unsigned long startTag = 0, endTag = 0, renderTag = 0;
  // The scale bar: a line with end ticks in display coordinates and its label.
  vtkNew<vtkPoints> scaleBarPoints;
  vtkNew<vtkPolyData> scaleBarLine;
  vtkNew<vtkPolyDataMapper2D> scaleBarMapper;
  vtkNew<vtkActor2D> scaleBarActor;
  vtkNew<vtkTextActor> scaleBarLabel;
  std::map<QString, std::vector<vtkSmartPointer<vtkProp>>> overlays;
  vtkSmartPointer<vtkEDLShading> edl;  // while eye-dome lighting is on
};

CloudView::CloudView(QWidget* parent) : QVTKOpenGLNativeWidget(parent), vtk_(std::make_unique<Vtk>()) {
  // No multisampling: it buys nothing for points and costs a fixed few
  // hundred milliseconds a frame on Mesa's software renderer.
  vtk_->window->SetMultiSamples(0);
  setRenderWindow(vtk_->window);
  vtk_->window->AddRenderer(vtk_->renderer);
  vtk_->renderer->GradientBackgroundOn();
  vtk_->renderer->SetBackground(0.09, 0.10, 0.12);   // bottom
  vtk_->renderer->SetBackground2(0.27, 0.29, 0.33);  // top
  vtk_->window->SetNumberOfLayers(std::max(2, vtk_->window->GetNumberOfLayers()));
  vtk_->topRenderer->SetLayer(1);
  vtk_->topRenderer->SetActiveCamera(vtk_->renderer->GetActiveCamera());
  vtk_->topRenderer->InteractiveOff();  // the interactor moves the points' renderer (and so the shared camera)
  vtk_->window->AddRenderer(vtk_->topRenderer);

  for (auto* mapper : {vtk_->fullMapper.GetPointer(), vtk_->sampleMapper.GetPointer()}) {
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();  // the bytes are the colours; no lookup table
    mapper->ScalarVisibilityOn();
    mapper->SetScaleFactor(0.0);  // plain GL points of the actor's point size, not splats
    mapper->EmissiveOff();
  }
  vtk_->fullActor->SetMapper(vtk_->fullMapper);
  vtk_->sampleActor->SetMapper(vtk_->sampleMapper);
  for (auto* actor : {vtk_->fullActor.GetPointer(), vtk_->sampleActor.GetPointer()}) {
    actor->GetProperty()->LightingOff();  // points have no normals; show the colours as they are
    actor->VisibilityOff();
    vtk_->renderer->AddActor(actor);
  }
  setPointSize(2.0f);

  auto* interactor = vtk_->window->GetInteractor();
  interactor->SetInteractorStyle(vtk_->style);
  vtk_->startTag = vtk_->style->AddObserver(vtkCommand::StartInteractionEvent, this, &CloudView::onStartInteraction);
  vtk_->endTag = vtk_->style->AddObserver(vtkCommand::EndInteractionEvent, this, &CloudView::onEndInteraction);

  // Axes in the lower left corner: which way is x, y, z.
  vtk_->axes->SetTotalLength(1, 1, 1);
  for (auto* caption : {vtk_->axes->GetXAxisCaptionActor2D(), vtk_->axes->GetYAxisCaptionActor2D(),
                        vtk_->axes->GetZAxisCaptionActor2D()}) {
    caption->GetCaptionTextProperty()->ShadowOff();
    caption->GetCaptionTextProperty()->ItalicOff();
    caption->GetCaptionTextProperty()->SetColor(0.9, 0.9, 0.9);
  }
  vtk_->marker->SetOrientationMarker(vtk_->axes);
  vtk_->marker->SetInteractor(interactor);
  vtk_->marker->SetViewport(0.0, 0.0, 0.16, 0.22);
  vtk_->marker->SetEnabled(1);
  vtk_->marker->InteractiveOff();

  // The scale bar follows every render, also those the interactor starts.
  vtk_->scaleBarPoints->SetNumberOfPoints(6);
  vtk_->scaleBarLine->SetPoints(vtk_->scaleBarPoints);
  vtkNew<vtkCellArray> lines;
  for (vtkIdType k = 0; k < 6; k += 2) {
    const vtkIdType ids[2] = {k, k + 1};
    lines->InsertNextCell(2, ids);
  }
  vtk_->scaleBarLine->SetLines(lines);
  vtk_->scaleBarMapper->SetInputData(vtk_->scaleBarLine);
  vtk_->scaleBarActor->SetMapper(vtk_->scaleBarMapper);
  vtk_->scaleBarActor->GetProperty()->SetColor(0.92, 0.92, 0.92);
  vtk_->scaleBarActor->GetProperty()->SetLineWidth(2);
  auto* labelStyle = vtk_->scaleBarLabel->GetTextProperty();
  labelStyle->SetColor(0.92, 0.92, 0.92);
  labelStyle->SetJustificationToCentered();
  labelStyle->SetVerticalJustificationToBottom();
  labelStyle->ShadowOn();
  // In the top layer: eye-dome lighting (a pass of the points' layer) would shade the text.
  vtk_->topRenderer->AddViewProp(vtk_->scaleBarActor);
  vtk_->topRenderer->AddViewProp(vtk_->scaleBarLabel);
  vtk_->renderTag = vtk_->renderer->AddObserver(vtkCommand::StartEvent, this, &CloudView::updateScaleBar);
  setFocusPolicy(Qt::StrongFocus);  // Esc clears the picks

  scaleBarAction_ = new QAction(this);
  scaleBarAction_->setObjectName(QStringLiteral("scaleBarAction"));
  scaleBarAction_->setCheckable(true);
  scaleBarAction_->setChecked(true);
  connect(scaleBarAction_, &QAction::toggled, this, &CloudView::setScaleBarVisible);
  lookAlongNormalAction_ = new QAction(this);
  lookAlongNormalAction_->setObjectName(QStringLiteral("lookAlongNormalAction"));
  lookAlongNormalAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_5));
  lookAlongNormalAction_->setEnabled(false);
  connect(lookAlongNormalAction_, &QAction::triggered, this, &CloudView::lookAlongModelNormal);
  edlAction_ = new QAction(this);
  edlAction_->setObjectName(QStringLiteral("eyeDomeLightingAction"));
  edlAction_->setCheckable(true);
  connect(edlAction_, &QAction::toggled, this, [this](bool on) {
    if (!setEyeDomeLighting(on) && on) {
      const QSignalBlocker block(edlAction_);
      edlAction_->setChecked(false);
      edlAction_->setEnabled(false);
      edlAction_->setToolTip(tr("Eye-dome lighting does not work with this OpenGL driver."));
    }
  });
  retranslate();

  // Wheel zooming ends an interaction at every notch; waiting a moment keeps
  // a series of notches on the fast sample.
  fullCloudTimer_.setSingleShot(true);
  fullCloudTimer_.setInterval(250);
  connect(&fullCloudTimer_, &QTimer::timeout, this, [this] {
    showSample(false);
    render();
  });
}

CloudView::~CloudView() {
  vtk_->style->RemoveObserver(vtk_->startTag);
  vtk_->style->RemoveObserver(vtk_->endTag);
  vtk_->renderer->RemoveObserver(vtk_->renderTag);
  releaseEyeDomeLighting();
}

std::shared_ptr<CloudGeometry> CloudView::prepare(CloudPtr cloud) {
  if (!cloud) return nullptr;
  auto g = std::make_shared<CloudGeometry>();
  g->cloud = cloud;
  g->bounds = computeBounds(*cloud);
  const std::size_t n = cloud->size();

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  auto* xyz = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
  const auto& pts = *cloud->points;
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * i] = pts[i].x;
    xyz[3 * i + 1] = pts[i].y;
    xyz[3 * i + 2] = pts[i].z;
  }

  if (n > kInteractionSample) g->sample = randomSample(n, kInteractionSample);
  g->heightRange = robustHeightRange(*cloud, g->sample);
  robustBounds(*cloud, g->sample, g->fitBounds);
  principalAxes(*cloud, g->sample, *g);
  g->heightRgb = std::make_shared<const std::vector<std::uint8_t>>(wb::heightColours(*cloud, g->heightRange));

  g->fullColours = makeColourArray(static_cast<vtkIdType>(n));
  copyColours(*g->heightRgb, g->fullColours);
  g->full = makePointPolyData(points, g->fullColours);

  if (!g->sample.empty()) {
    // Its own small copy of the sampled points, so that drawing it touches
    // only those (an index buffer into the full points would not be cheaper
    // for Mesa's vertex stage).
    auto samplePoints = vtkSmartPointer<vtkPoints>::New();
    samplePoints->SetDataTypeToFloat();
    samplePoints->SetNumberOfPoints(static_cast<vtkIdType>(g->sample.size()));
    auto* sxyz = static_cast<vtkFloatArray*>(samplePoints->GetData())->GetPointer(0);
    for (std::size_t k = 0; k < g->sample.size(); ++k)
      std::memcpy(sxyz + 3 * k, xyz + 3 * std::size_t(g->sample[k]), 12);
    g->sampledColours = makeColourArray(static_cast<vtkIdType>(g->sample.size()));
    gatherColours(*g->heightRgb, g->sample, g->sampledColours);
    g->sampled = makePointPolyData(samplePoints, g->sampledColours);
  }
  return g;
}

void CloudView::setCloud(CloudPtr cloud, Camera camera) { setGeometry(prepare(std::move(cloud)), camera); }

void CloudView::setGeometry(std::shared_ptr<CloudGeometry> geometry, Camera camera) {
  fullCloudTimer_.stop();
  geometry_ = std::move(geometry);
  if (geometry_) {
    vtk_->fullMapper->SetInputData(geometry_->full);
    vtk_->sampleMapper->SetInputData(geometry_->sampled ? geometry_->sampled : geometry_->full);
  } else {
    vtk_->fullMapper->RemoveAllInputConnections(0);
    vtk_->sampleMapper->RemoveAllInputConnections(0);
  }
  showSample(false);
  showingHeight_ = geometry_ != nullptr;  // prepare coloured it by height
  vtk_->fullActor->SetVisibility(geometry_ != nullptr);
  if (!picks_.empty()) clearPicks();  // they belonged to the previous cloud
  if (camera == Camera::Keep && framed_) {
    render();
  } else {
    viewPrincipalAxes();
    framed_ = framed_ || geometry_ != nullptr;
  }
  emit cloudChanged();
}

CloudPtr CloudView::cloud() const { return geometry_ ? geometry_->cloud : nullptr; }

std::size_t CloudView::pointCount() const { return geometry_ ? geometry_->cloud->size() : 0; }

Bounds CloudView::bounds() const { return geometry_ ? geometry_->bounds : Bounds{}; }

std::size_t CloudView::sampleSize() const {
  if (!geometry_) return 0;
  return geometry_->sample.empty() ? geometry_->cloud->size() : geometry_->sample.size();
}

void CloudView::setPointColours(const std::vector<std::uint8_t>& rgb) {
  if (!geometry_) throw std::invalid_argument("CloudView::setPointColours: no cloud is shown");
  if (rgb.size() != 3 * pointCount())
    throw std::invalid_argument("CloudView::setPointColours: expected 3 bytes per point (" +
                                std::to_string(3 * pointCount()) + "), got " + std::to_string(rgb.size()));
  copyColours(rgb, geometry_->fullColours);
  if (geometry_->sampled) gatherColours(rgb, geometry_->sample, geometry_->sampledColours);
  showingHeight_ = false;
  ++colourUploads_;
  showNewColours();
}

void CloudView::setPointClasses(const std::vector<std::uint8_t>& classes, const ClassColours& colours,
                                const std::vector<std::uint8_t>& base_rgb) {
  if (!geometry_) throw std::invalid_argument("CloudView::setPointClasses: no cloud is shown");
  const std::size_t n = pointCount();
  const bool needsBase = std::find(colours.base.begin(), colours.base.end(), true) != colours.base.end();
  if (classes.size() != n || (base_rgb.size() != 3 * n && (needsBase || !base_rgb.empty())))
    throw std::invalid_argument("CloudView::setPointClasses: expected " + std::to_string(n) + " classes and " +
                                std::to_string(3 * n) + " base colour bytes, got " + std::to_string(classes.size()) +
                                " and " + std::to_string(base_rgb.size()));
  colourByClass(classes.data(), n, colours, base_rgb.data(), geometry_->fullColours->GetPointer(0));
  geometry_->fullColours->Modified();
  if (geometry_->sampled) {
    colourByClass(classes.data(), geometry_->sample.size(), colours, base_rgb.data(),
                  geometry_->sampledColours->GetPointer(0), geometry_->sample.data());
    geometry_->sampledColours->Modified();
  }
  showingHeight_ = false;
  ++colourUploads_;
  showNewColours();
}

void CloudView::showNewColours() {
  if (geometry_ && geometry_->sampled) {
    // New colours make VTK rebuild the whole cloud's buffers (about 0.6 s for
    // 2.6 M points on Mesa): previews, which come in series while a slider
    // moves, show on the sample at once and on the whole cloud once they stop.
    showSample(true);
    render();
    if (!interacting_) fullCloudTimer_.start();
    return;
  }
  render();
}

void CloudView::colourByHeight() {
  if (!geometry_ || showingHeight_) return;
  setPointColours(*geometry_->heightRgb);
  showingHeight_ = true;
}

std::shared_ptr<const std::vector<std::uint8_t>> CloudView::heightColours() const {
  return geometry_ ? geometry_->heightRgb : nullptr;
}

void CloudView::fitView() {
  if (geometry_)
    vtk_->renderer->ResetCamera(geometry_->fitBounds);
  else
    vtk_->renderer->ResetCamera();
  render();
}

void CloudView::fitViewTo(const Bounds& box) {
  double b[6] = {box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z()};
  vtk_->renderer->ResetCamera(b);
  // ResetCamera frames the box's bounding sphere with a wide margin.
  vtk_->renderer->GetActiveCamera()->Zoom(1.4);
  render();
}

void CloudView::setViewDirection(Direction direction) {
  // Camera position relative to the focal point, and the view-up vector:
  // z up for the side views, y up for the top view.
  double dir[3] = {0, 0, 1}, up[3] = {0, 1, 0};
  switch (direction) {
    case Direction::Top:
      break;
    case Direction::Front:
      dir[1] = -1, dir[2] = 0, up[1] = 0, up[2] = 1;
      break;
    case Direction::Side:
      dir[0] = 1, dir[2] = 0, up[1] = 0, up[2] = 1;
      break;
    case Direction::Isometric:
      dir[0] = 1, dir[1] = -1, dir[2] = 1, up[1] = 0, up[2] = 1;
      break;
  }
  auto* camera = vtk_->renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(dir);
  camera->SetViewUp(up);
  fitView();
}

void CloudView::viewPrincipalAxes() {
  if (!geometry_ || !geometry_->hasAxes) {
    setViewDirection(Direction::Isometric);
    return;
  }
  // Columns: the smallest, middle and largest axis, each signed along the
  // world axis it lies most along, and that axis itself when within
  // kSnapDeg of it (a part scanned square to the axes: the sample's noise
  // would tilt its view by a fraction of a degree).
  constexpr double kSnapDeg = 2.0;
  Eigen::Matrix3d a = geometry_->axes;
  Eigen::Index world[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    a.col(k).cwiseAbs().maxCoeff(&world[k]);
    if (a(world[k], k) < 0) a.col(k) = -a.col(k);
    if (a(world[k], k) > std::cos(kSnapDeg * M_PI / 180)) a.col(k) = Eigen::Vector3d::Unit(world[k]);
  }
  const Eigen::Vector3d& variance = geometry_->axisVariance;
  if (variance(0) < kFlatVarianceRatio * variance(1)) {
    setViewFrom(a.col(0), a.col(1));  // face on; the middle axis up, so the largest runs across
    return;
  }
  if (world[0] == world[1] || world[1] == world[2] || world[0] == world[2]) {
    setViewDirection(Direction::Isometric);  // two axes between the same world axes: no naming
    return;
  }
  Eigen::Vector3d along[3];  // the principal axis named after world x, y, z
  for (int k = 0; k < 3; ++k) along[world[k]] = a.col(k);
  setViewFrom(along[0] - along[1] + along[2], along[2]);  // as Direction::Isometric: from (1, -1, 1), z up
}

void CloudView::setViewFrom(const Eigen::Vector3d& towardsViewer, const Eigen::Vector3d& up) {
  if (towardsViewer.norm() <= 0 || up.cross(towardsViewer).norm() <= 1e-9 * up.norm() * towardsViewer.norm()) return;
  auto* camera = vtk_->renderer->GetActiveCamera();
  const Eigen::Vector3d dir = towardsViewer.normalized();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(dir.x(), dir.y(), dir.z());
  camera->SetViewUp(up.x(), up.y(), up.z());
  fitView();
}

void CloudView::lookAt(const Eigen::Vector3d& focal, const Eigen::Vector3d& from, const Eigen::Vector3d& up,
                       double radiusMm) {
  auto* camera = vtk_->renderer->GetActiveCamera();
  const Eigen::Vector3d position = focal + from.normalized();
  camera->SetFocalPoint(focal.x(), focal.y(), focal.z());
  camera->SetPosition(position.x(), position.y(), position.z());
  camera->SetViewUp(up.x(), up.y(), up.z());
  const double r = std::max(radiusMm, 1e-3);
  const double bounds[6] = {focal.x() - r, focal.x() + r, focal.y() - r, focal.y() + r, focal.z() - r, focal.z() + r};
  vtk_->renderer->ResetCamera(bounds);  // keeps the direction, sets the distance and clipping range
  render();
}

void CloudView::setPointSize(float pixels) {
  vtk_->fullActor->GetProperty()->SetPointSize(pixels);
  vtk_->sampleActor->GetProperty()->SetPointSize(pixels);
  render();
}

float CloudView::pointSize() const { return vtk_->fullActor->GetProperty()->GetPointSize(); }

CameraState CloudView::camera() const {
  CameraState state;
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  camera->GetPosition(state.position);
  camera->GetFocalPoint(state.focalPoint);
  camera->GetViewUp(state.viewUp);
  state.viewAngleDeg = camera->GetViewAngle();
  state.parallel = camera->GetParallelProjection() != 0;
  state.parallelScale = camera->GetParallelScale();
  return state;
}

void CloudView::setCamera(const CameraState& state) {
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  camera->SetPosition(state.position);
  camera->SetFocalPoint(state.focalPoint);
  camera->SetViewUp(state.viewUp);
  camera->SetViewAngle(state.viewAngleDeg);
  camera->SetParallelProjection(state.parallel ? 1 : 0);
  camera->SetParallelScale(state.parallelScale);
  render();
}

QImage CloudView::renderToImage() {
  fullCloudTimer_.stop();
  showSample(false);
  render();  // the switch to the whole cloud is drawn now, not the last frame's sample
  return grabFramebuffer();
}

void CloudView::setOverlay(const QString& name, const Overlay& overlay) {
  auto& props = vtk_->overlays[name];
  for (auto& prop : props) {
    vtk_->renderer->RemoveViewProp(prop);
    vtk_->topRenderer->RemoveViewProp(prop);
  }
  props = makeOverlayProps(overlay);
  vtkRenderer* target = overlay.on_top ? vtk_->topRenderer.GetPointer() : vtk_->renderer.GetPointer();
  for (auto& prop : props) target->AddViewProp(prop);
  render();
}

void CloudView::removeOverlay(const QString& name) {
  auto it = vtk_->overlays.find(name);
  if (it == vtk_->overlays.end()) return;
  for (auto& prop : it->second) {
    vtk_->renderer->RemoveViewProp(prop);
    vtk_->topRenderer->RemoveViewProp(prop);
  }
  vtk_->overlays.erase(it);
  render();
}

void CloudView::clearOverlays() {
  for (auto& [name, props] : vtk_->overlays)
    for (auto& prop : props) {
      vtk_->renderer->RemoveViewProp(prop);
      vtk_->topRenderer->RemoveViewProp(prop);
    }
  vtk_->overlays.clear();
  render();
}

void CloudView::setOverlayVisible(const QString& name, bool visible) {
  auto it = vtk_->overlays.find(name);
  if (it == vtk_->overlays.end()) return;
  for (auto& prop : it->second) prop->SetVisibility(visible);
  render();
}

QStringList CloudView::overlayNames() const {
  QStringList names;
  for (const auto& entry : vtk_->overlays) names << entry.first;
  return names;
}

void CloudView::onStartInteraction() {
  interacting_ = true;
  fullCloudTimer_.stop();
  showSample(true);
}

void CloudView::onEndInteraction() {
  interacting_ = false;
  if (showingSample_) fullCloudTimer_.start();
}

void CloudView::showSample(bool sample) {
  const bool haveCloud = geometry_ != nullptr;
  // A cloud small enough to draw whole needs no switching.
  if (!haveCloud || !geometry_->sampled) sample = false;
  showingSample_ = sample;
  vtk_->sampleActor->SetVisibility(haveCloud && sample);
  vtk_->fullActor->SetVisibility(haveCloud && !sample);
}

bool CloudView::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::LeftButton) {
        pressed_ = true;
        pressPos_ = mouse->pos();
      }
      break;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton || !pressed_) break;
      pressed_ = false;
      // A click, not a drag: the trackball's rotation ends first, then the pick.
      if ((mouse->pos() - pressPos_).manhattanLength() <= 3) {
        const bool handled = QVTKOpenGLNativeWidget::event(event);
        pickAt(mouse->pos());
        return handled;
      }
      break;
    }
    case QEvent::KeyPress:
      if (static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape && !picks_.empty()) {
        clearPicks();
        return true;
      }
      break;
    default:
      break;
  }
  return QVTKOpenGLNativeWidget::event(event);
}

bool CloudView::pickAt(const QPoint& widgetPos) {
  if (!geometry_ || geometry_->cloud->empty()) return false;
  // No render here: the projection needs only the camera and the window
  // size (drawing 5 M points on Mesa would take over a second).
  const int* size = vtk_->renderer->GetSize();
  const double width = size[0], height = size[1];
  if (width <= 0 || height <= 0) return false;
  const double dpr = devicePixelRatioF();
  // VTK's display coordinates: device pixels from the lower left corner.
  const double cx = widgetPos.x() * dpr, cy = height - widgetPos.y() * dpr;
  const double tolPx = std::max(4.0, double(pointSize()) + 2.0) * dpr;

  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  double m[16], v[16];
  vtkMatrix4x4::DeepCopy(m,
                         camera->GetCompositeProjectionTransformMatrix(vtk_->renderer->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::DeepCopy(v, camera->GetViewTransformMatrix());

  // One pass over all points in C++ (a few ms for millions): those within
  // tolPx of the cursor on screen, with their depth from the camera.
  struct Candidate {
    std::size_t index;
    double screenDist2, depth;
  };
  std::vector<Candidate> candidates;
  const auto& pts = *geometry_->cloud->points;
  const double tol2 = tolPx * tolPx;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double x = pts[i].x, y = pts[i].y, z = pts[i].z;
    const double w = m[12] * x + m[13] * y + m[14] * z + m[15];
    if (w <= 0) continue;  // behind the camera
    const double sx = ((m[0] * x + m[1] * y + m[2] * z + m[3]) / w + 1) * 0.5 * width;
    const double sy = ((m[4] * x + m[5] * y + m[6] * z + m[7]) / w + 1) * 0.5 * height;
    const double d2 = (sx - cx) * (sx - cx) + (sy - cy) * (sy - cy);
    if (d2 > tol2) continue;
    const double depth = -(v[8] * x + v[9] * y + v[10] * z + v[11]);
    if (depth <= 0 && !camera->GetParallelProjection()) continue;
    candidates.push_back({i, d2, depth});
  }
  if (candidates.empty()) return false;

  // The front-most surface under the cursor, then the point nearest the
  // cursor on it: a ray through a part passes near its back wall too.
  double front = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) front = std::min(front, c.depth);
  const double mmPerPx = camera->GetParallelProjection()
                             ? 2 * camera->GetParallelScale() / height
                             : 2 * front * std::tan(camera->GetViewAngle() * M_PI / 360) / height;
  const Bounds& b = geometry_->bounds;
  const double slack = 4 * tolPx * mmPerPx + 0.005 * (b.max - b.min).cast<double>().norm();
  const Candidate* best = nullptr;
  for (const auto& c : candidates)
    if (c.depth <= front + slack && (!best || c.screenDist2 < best->screenDist2)) best = &c;

  if (picks_.size() >= 2) picks_.clear();
  const auto& p = pts[best->index];
  picks_.emplace_back(p.x, p.y, p.z);
  updatePickOverlay();
  emit measurementChanged(measurementText());
  return true;
}

void CloudView::clearPicks() {
  picks_.clear();
  removeOverlay(QString::fromLatin1(kPickOverlay));
  emit measurementChanged(QString());
}

QString CloudView::measurementText() const {
  auto mm = [](double value) { return fixedText(value, 2); };
  if (picks_.size() == 1) {
    const Eigen::Vector3d& p = picks_[0];
    return tr("Point (%1, %2, %3) mm").arg(mm(p.x()), mm(p.y()), mm(p.z()));
  }
  if (picks_.size() == 2) {
    const Eigen::Vector3d d = picks_[1] - picks_[0];
    return tr("Distance %1 mm (dx %2, dy %3, dz %4 mm)").arg(mm(d.norm()), mm(d.x()), mm(d.y()), mm(d.z()));
  }
  return QString();
}

void CloudView::updatePickOverlay() {
  Overlay overlay;
  overlay.on_top = true;  // a picked point lies in the surface, where the points would hide a marker
  const Bounds& b = geometry_->bounds;
  const double radius = std::max(0.05, 0.006 * (b.max - b.min).cast<double>().norm());
  const QColor colours[2] = {QColor(255, 230, 40), QColor(255, 80, 220)};
  for (std::size_t k = 0; k < picks_.size(); ++k) overlay.markers.push_back({picks_[k], radius, colours[k]});
  if (picks_.size() == 2) {
    Overlay::Polyline line;
    line.points = picks_;
    line.colour = QColor(255, 255, 255);
    overlay.polylines.push_back(line);
    Overlay::Label label;
    label.position = 0.5 * (picks_[0] + picks_[1]);
    label.text = tr("%1 mm").arg(fixedText((picks_[1] - picks_[0]).norm(), 2));
    overlay.labels.push_back(label);
  }
  setOverlay(QString::fromLatin1(kPickOverlay), overlay);
}

vtkRenderer* CloudView::renderer() const { return vtk_->renderer; }

QList<QAction*> CloudView::viewActions() const { return {lookAlongNormalAction_, scaleBarAction_, edlAction_}; }

void CloudView::releaseEyeDomeLighting() {
  // The pass's framebuffers and textures go with the GL context current (VTK
  // complains when a pass holding them is destroyed).
  if (!vtk_->edl) return;
  vtk_->window->MakeCurrent();
  vtk_->edl->ReleaseGraphicsResources(vtk_->window);
  vtk_->renderer->SetPass(nullptr);
  vtk_->edl = nullptr;
}

bool CloudView::setEyeDomeLighting(bool on) {
  auto* renderer = vtkOpenGLRenderer::SafeDownCast(vtk_->renderer);
  if (!renderer) return !on;
  if (on == edlOn_) return true;
  if (!on) {
    releaseEyeDomeLighting();
    edlOn_ = false;
    if (edlAction_->isChecked()) {
      const QSignalBlocker block(edlAction_);
      edlAction_->setChecked(false);
    }
    render();
    return true;
  }
  vtkNew<vtkRenderStepsPass> steps;
  vtk_->edl = vtkSmartPointer<vtkEDLShading>::New();
  vtkEDLShading* edl = vtk_->edl;
  edl->SetDelegatePass(steps);
  renderer->SetPass(edl);
  // A trial frame: an error from the pass (an incomplete framebuffer, a
  // shader that does not compile) puts the plain drawing back.
  bool failed = false;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&failed);
  onError->SetCallback(
      [](vtkObject*, unsigned long, void* failedFlag, void*) { *static_cast<bool*>(failedFlag) = true; });
  const unsigned long tagPass = edl->AddObserver(vtkCommand::ErrorEvent, onError);
  const unsigned long tagWindow = vtk_->window->AddObserver(vtkCommand::ErrorEvent, onError);
  edlOn_ = true;
  render();
  edl->RemoveObserver(tagPass);
  vtk_->window->RemoveObserver(tagWindow);
  if (failed) {
    releaseEyeDomeLighting();
    edlOn_ = false;
    render();
    return false;
  }
  if (!edlAction_->isChecked()) {
    const QSignalBlocker block(edlAction_);
    edlAction_->setChecked(true);
  }
  return true;
}

void CloudView::setModelNormal(const std::optional<Eigen::Vector3d>& normal) {
  modelNormal_ = normal && normal->norm() > 0 ? std::optional<Eigen::Vector3d>(normal->normalized()) : std::nullopt;
  lookAlongNormalAction_->setEnabled(modelNormal_.has_value());
}

bool CloudView::lookAlongModelNormal() {
  if (!modelNormal_) return false;
  const CameraState c = camera();
  const Eigen::Vector3d towardsViewer(c.position[0] - c.focalPoint[0], c.position[1] - c.focalPoint[1],
                                      c.position[2] - c.focalPoint[2]);
  // From the side of the plane the camera is on: no jump to under the part.
  const Eigen::Vector3d n = towardsViewer.dot(*modelNormal_) < 0 ? Eigen::Vector3d(-*modelNormal_) : *modelNormal_;
  Eigen::Vector3d up(c.viewUp[0], c.viewUp[1], c.viewUp[2]);
  up -= up.dot(n) * n;
  if (up.norm() < 1e-3) {  // looking along the old up: take the world axis least along the normal
    Eigen::Index axis = 0;
    n.cwiseAbs().minCoeff(&axis);
    up = Eigen::Vector3d::Unit(axis) - n(axis) * n;
  }
  setViewFrom(n, up.normalized());
  return true;
}

void CloudView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QVTKOpenGLNativeWidget::changeEvent(event);
}

void CloudView::retranslate() {
  scaleBarAction_->setText(tr("Scale &bar"));
  lookAlongNormalAction_->setText(tr("Look along the model &normal"));
  edlAction_->setText(tr("&Eye-dome lighting"));
  lookAlongNormalAction_->setToolTip(tr("Looks along the normal of the fitted plane of the current preview."));
  if (!picks_.empty()) {
    updatePickOverlay();
    emit measurementChanged(measurementText());
  }
}

void CloudView::setScaleBarVisible(bool visible) {
  if (scaleBarAction_->isChecked() != visible) scaleBarAction_->setChecked(visible);  // re-enters once
  vtk_->scaleBarActor->SetVisibility(visible);
  vtk_->scaleBarLabel->SetVisibility(visible);
  render();
}

bool CloudView::scaleBarVisible() const { return vtk_->scaleBarActor->GetVisibility() != 0; }

QString CloudView::scaleBarText() const {
  if (scaleBarMm_ <= 0) return QString();
  return tr("%1 mm").arg(numberText(scaleBarMm_, 6));
}

void CloudView::updateScaleBar() {
  const int* size = vtk_->renderer->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return;
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  // Millimetres per device pixel in the plane of the focal point.
  const double mmPerPx = camera->GetParallelProjection()
                             ? 2 * camera->GetParallelScale() / size[1]
                             : 2 * camera->GetDistance() * std::tan(camera->GetViewAngle() * M_PI / 360) / size[1];
  if (!(mmPerPx > 0) || !std::isfinite(mmPerPx)) return;
  const double dpr = devicePixelRatioF();
  // The longest round length that fits in about 130 pixels.
  const double maxMm = 130 * dpr * mmPerPx;
  const double decade = std::pow(10.0, std::floor(std::log10(maxMm)));
  double length = decade;
  for (double f : {2.0, 5.0})
    if (f * decade <= maxMm) length = f * decade;
  scaleBarMm_ = length;
  scaleBarPx_ = length / mmPerPx;
  const double margin = 16 * dpr, tick = 5 * dpr;
  const double x1 = size[0] - margin, x0 = x1 - scaleBarPx_, y = margin;
  vtkPoints* p = vtk_->scaleBarPoints;
  p->SetPoint(0, x0, y, 0);
  p->SetPoint(1, x1, y, 0);
  p->SetPoint(2, x0, y - tick, 0);
  p->SetPoint(3, x0, y + tick, 0);
  p->SetPoint(4, x1, y - tick, 0);
  p->SetPoint(5, x1, y + tick, 0);
  p->Modified();
  vtk_->scaleBarLine->Modified();
  const QString scaleText = scaleBarText();
  vtk_->scaleBarLabel->SetInput(scaleText.toUtf8().constData());
  setTextFont(vtk_->scaleBarLabel->GetTextProperty(), scaleText);
  vtk_->scaleBarLabel->GetTextProperty()->SetFontSize(int(std::lround(14 * dpr)));
  vtk_->scaleBarLabel->SetDisplayPosition(int(std::lround(0.5 * (x0 + x1))), int(std::lround(y + tick + 2 * dpr)));
}

void CloudView::render() {
  // One camera for both layers: its clipping range must hold the points and the overlays on top.
  double b[6], top[6];
  vtk_->renderer->ComputeVisiblePropBounds(b);
  vtk_->topRenderer->ComputeVisiblePropBounds(top);
  if (top[0] <= top[1]) {
    if (b[0] > b[1]) std::copy(top, top + 6, b);
    for (int k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], top[2 * k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], top[2 * k + 1]);
    }
  }
  if (b[0] <= b[1])
    vtk_->renderer->ResetCameraClippingRange(b);
  else
    vtk_->renderer->ResetCameraClippingRange();
  vtk_->window->Render();
}

QImage grabWithViews(QWidget* widget) {
  // Texts set just now may not be laid out yet; the picture should show the current state.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  QImage image = widget->grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  for (CloudView* view : widget->findChildren<CloudView*>()) {
    if (!view->isVisibleTo(widget)) continue;
    const QImage viewImage = view->renderToImage();
    if (viewImage.isNull()) continue;
    const QRect target(view->mapTo(widget, QPoint(0, 0)), view->size() * image.devicePixelRatio());
    painter.drawImage(target, viewImage);
  }
  return image;
}

}  // namespace wb
