#include "widgets/view/crop_box_widget.h"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "widgets/params/stage_panel.h"
#include "widgets/view/cloud_view.h"

namespace wb {

struct CropBoxWidget::Vtk {
  vtkNew<vtkBoxWidget2> widget;
  vtkNew<vtkBoxRepresentation> representation;
  unsigned long interactionTag = 0;
};

CropBoxWidget::CropBoxWidget(CloudView* view) : QObject(view), vtk_(std::make_unique<Vtk>()), view_(view) {
  auto* rep = vtk_->representation.GetPointer();
  rep->SetPlaceFactor(1.0);  // the box exactly where it is placed, not grown
  rep->SetHandleSize(6);
  rep->GetOutlineProperty()->SetColor(1.0, 0.75, 0.2);
  rep->GetOutlineProperty()->SetLineWidth(2);
  rep->GetSelectedOutlineProperty()->SetColor(1.0, 1.0, 0.4);
  rep->GetFaceProperty()->SetOpacity(0.0);  // the points inside stay visible
  rep->GetSelectedFaceProperty()->SetOpacity(0.12);
  vtk_->widget->SetRepresentation(rep);
  vtk_->widget->SetInteractor(view->interactor());
  vtk_->widget->SetCurrentRenderer(view->renderer());
  vtk_->widget->SetPriority(1.0);  // before the camera style
  vtk_->interactionTag = vtk_->widget->AddObserver(vtkCommand::InteractionEvent, this, &CropBoxWidget::onInteraction);
  // A new cloud (or layer) has other bounds to cut a huge box to.
  connect(view, &CloudView::cloudChanged, this, [this] {
    if (panel_) showPanelBox();
  });
}

void CropBoxWidget::setPanel(StagePanel* panel) {
  if (panel == panel_) return;
  disconnect(panelConnection_);
  panel_ = panel;
  minKey_.clear(), maxKey_.clear(), poseKey_.clear();
  if (panel) {
    const StageDecl& decl = panel->decl();
    const ParamDecl *lo = decl.findRole(ParamRole::BoxMin), *hi = decl.findRole(ParamRole::BoxMax),
                    *pose = decl.findRole(ParamRole::BoxPose);
    if (lo && hi && pose) {
      minKey_ = lo->key, maxKey_ = hi->key, poseKey_ = pose->key;
    } else {
      panel_ = nullptr;  // not a box's panel
    }
  }
  if (!panel_) {
    setActive(false);
    return;
  }
  panelConnection_ = connect(panel_, &StagePanel::paramsChanged, this, [this] {
    if (!writing_) showPanelBox();
  });
  showPanelBox();
  setActive(true);
}

void CropBoxWidget::showPanelBox() {
  const nlohmann::json& p = panel_->params();
  auto vec = [](const nlohmann::json& j) {
    return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  };
  Eigen::Matrix4d pose;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) pose(r, c) = p[poseKey_][r][c].get<double>();
  setBox(vec(p[minKey_]), vec(p[maxKey_]), pose);
}

CropBoxWidget::~CropBoxWidget() {
  vtk_->widget->RemoveObserver(vtk_->interactionTag);
  vtk_->widget->SetEnabled(0);
}

void CropBoxWidget::setActive(bool active) {
  if (isActive() == active) return;
  vtk_->widget->SetCurrentRenderer(view_->renderer());
  vtk_->widget->SetEnabled(active ? 1 : 0);
  view_->redraw();
}

bool CropBoxWidget::isActive() const { return vtk_->widget->GetEnabled() != 0; }

vtkBoxWidget2* CropBoxWidget::widget() const { return vtk_->widget; }

vtkBoxRepresentation* CropBoxWidget::representation() const { return vtk_->representation; }

void CropBoxWidget::setBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& cloud_T_box) {
  pose_ = cloud_T_box;
  Eigen::Vector3d lo = min, hi = max;
  const Bounds cloudBounds = view_->bounds();
  if (view_->pointCount() > 0) {
    // The cloud's bounds in the box frame (their corners' extent), grown by 5 %.
    const Eigen::Matrix3d Rt = cloud_T_box.topLeftCorner<3, 3>().transpose();
    const Eigen::Vector3d t = cloud_T_box.topRightCorner<3, 1>();
    Eigen::Vector3d cmin = Eigen::Vector3d::Constant(1e300), cmax = Eigen::Vector3d::Constant(-1e300);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c((k & 1) ? cloudBounds.max.x() : cloudBounds.min.x(),
                              (k & 2) ? cloudBounds.max.y() : cloudBounds.min.y(),
                              (k & 4) ? cloudBounds.max.z() : cloudBounds.min.z());
      const Eigen::Vector3d q = Rt * (c - t);
      cmin = cmin.cwiseMin(q);
      cmax = cmax.cwiseMax(q);
    }
    const Eigen::Vector3d margin = 0.05 * (cmax - cmin) + Eigen::Vector3d::Constant(1.0);
    cmin -= margin;
    cmax += margin;
    for (int a = 0; a < 3; ++a) {
      // Cut only where the box reaches past the grown cloud, and never to nothing.
      if (lo[a] < cmin[a]) lo[a] = std::min(cmin[a], hi[a]);
      if (hi[a] > cmax[a]) hi[a] = std::max(cmax[a], lo[a]);
    }
  }
  double bounds[6] = {lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z()};
  auto* rep = vtk_->representation.GetPointer();
  rep->PlaceWidget(bounds);
  vtkNew<vtkTransform> transform;
  vtkNew<vtkMatrix4x4> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, cloud_T_box(r, c));
  transform->SetMatrix(m);
  rep->SetTransform(transform);  // relative to the placed box: its frame becomes cloud_T_box
  view_->redraw();
}

void CropBoxWidget::currentBox(Eigen::Vector3d& min, Eigen::Vector3d& max, Eigen::Matrix4d& cloud_T_box) const {
  // The representation's first eight points are the corners, x fastest
  // within each z face: 0 (lo,lo,lo), 1 (hi,lo,lo), 3 (lo,hi,lo), 4 (lo,lo,hi), 6 (hi,hi,hi).
  vtkNew<vtkPolyData> poly;
  vtk_->representation->GetPolyData(poly);
  auto corner = [&](int k) {
    double p[3];
    poly->GetPoints()->GetPoint(k, p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  const Eigen::Vector3d p0 = corner(0), p6 = corner(6);
  Eigen::Matrix3d axes;
  axes.col(0) = (corner(1) - p0).normalized();
  axes.col(1) = (corner(3) - p0).normalized();
  axes.col(2) = (corner(4) - p0).normalized();
  // The nearest rotation (the box stays rectangular; this only removes rounding).
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(axes, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  // A box only moved or stretched keeps the rotation it had, exactly.
  const Eigen::Matrix3d R0 = pose_.topLeftCorner<3, 3>();
  if ((R - R0).cwiseAbs().maxCoeff() < 1e-9) R = R0;
  const Eigen::Vector3d t = pose_.topRightCorner<3, 1>();
  cloud_T_box = Eigen::Matrix4d::Identity();
  cloud_T_box.topLeftCorner<3, 3>() = R;
  cloud_T_box.topRightCorner<3, 1>() = t;
  const Eigen::Vector3d a = R.transpose() * (p0 - t), b = R.transpose() * (p6 - t);
  min = a.cwiseMin(b);
  max = a.cwiseMax(b);
}

void CropBoxWidget::onInteraction() {
  Eigen::Vector3d min, max;
  Eigen::Matrix4d pose;
  currentBox(min, max, pose);
  emit boxEdited(min, max, pose);
  if (!panel_) return;
  // Hundredths of a millimetre are plenty for a drag, and keep the panel readable.
  auto mm = [](double v) { return std::round(v * 100) / 100; };
  nlohmann::json poseJson = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) row.push_back(std::abs(pose(r, c)) < 1e-12 ? 0.0 : pose(r, c));
    poseJson.push_back(row);
  }
  writing_ = true;
  panel_->setParams({{minKey_, {mm(min.x()), mm(min.y()), mm(min.z())}},
                     {maxKey_, {mm(max.x()), mm(max.y()), mm(max.z())}},
                     {poseKey_, poseJson}});
  writing_ = false;
}

}  // namespace wb
