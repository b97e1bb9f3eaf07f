#pragma once
// The crop box as an interactive box in the 3D view (issue 3, item 3): a
// vtkBoxWidget2 whose faces, corners and rotation handle the operator drags.
// It holds no box of its own: attached to the crop_box stage's panel, it
// shows the panel's values and writes each drag back into the panel (the one
// source of truth), whose change then runs the live preview.
#include <Eigen/Core>
#include <QMetaObject>
#include <QObject>
#include <QPointer>
#include <memory>

class vtkBoxRepresentation;
class vtkBoxWidget2;

namespace wb {

class CloudView;
class StagePanel;

class CropBoxWidget : public QObject {
  Q_OBJECT

 public:
  explicit CropBoxWidget(CloudView* view);
  ~CropBoxWidget() override;

  // Ties the box to a crop box panel (its two Vector3 parameters are the
  // box's min and max, its Matrix4 the pose, in declaration order) and shows
  // it; null hides the box and lets go of the panel.
  void setPanel(StagePanel* panel);
  StagePanel* panel() const { return panel_; }

  // Shows (enables) or hides the box in the view.
  void setActive(bool active);
  bool isActive() const;

  // Places the box: [min, max] in the box frame, cloud_T_box its pose (rigid).
  // A box far larger than the cloud (the stage's ±1e6 mm default) is shown
  // cut to the cloud's bounds grown by 5 %, so that its handles are in reach.
  void setBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& cloud_T_box);

  // The box the widget shows now, in the terms of the crop_box stage: the
  // rotation from the widget and the translation of the last setBox pose, so
  // that a box that was only moved or stretched keeps its pose.
  void currentBox(Eigen::Vector3d& min, Eigen::Vector3d& max, Eigen::Matrix4d& cloud_T_box) const;

  // For tests, which move the box through the representation and then
  // invoke vtkCommand::InteractionEvent on the widget as a drag would.
  vtkBoxWidget2* widget() const;
  vtkBoxRepresentation* representation() const;

 signals:
  // The operator dragged the box (emitted while dragging).
  void boxEdited(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& cloud_T_box);

 private:
  void onInteraction();
  void showPanelBox();

  QPointer<StagePanel> panel_;
  QMetaObject::Connection panelConnection_;
  std::string minKey_, maxKey_, poseKey_;
  bool writing_ = false;  // the panel change comes from a drag: the box is already there

  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
  CloudView* view_;
  Eigen::Matrix4d pose_ = Eigen::Matrix4d::Identity();  // of the last setBox
};

}  // namespace wb
